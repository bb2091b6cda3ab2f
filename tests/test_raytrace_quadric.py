"""advgraphics.raytrace.quadric and Transformed: the matrix form, the inverse-transpose rule."""

from __future__ import annotations

import mpmath
import numpy as np
import pytest
from raytrace_reference import quadric_roots

from advgraphics.raytrace import (
    Box,
    Cone,
    Cylinder,
    Part,
    Quadric,
    Sphere,
    Torus,
    Transformed,
    intersect,
    intersect_cone,
    intersect_cylinder,
    intersect_quadric,
    intersect_sphere,
)

ELLIPSOID = np.diag([1.0, 4.0, 0.25, -1.0])  # x² + 4y² + z²/4 <= 1
HYPERBOLOID_2 = np.diag(
    [-1.0, -1.0, 1.0, -1.0]
)  # z² - x² - y² >= 1: two sheets (solid <= 0 between)
PARABOLOID = np.array(
    [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 0, -0.5], [0, 0, -0.5, 0.0]]
)  # x²+y² <= z


@pytest.mark.parametrize("Q", [ELLIPSOID, HYPERBOLOID_2, PARABOLOID])
def test_random_rays_agree_with_the_quadratic_formula_at_50_digits(Q):
    rng = np.random.default_rng(1)
    E = rng.uniform(-3, 3, size=(200, 3))
    D = rng.normal(size=(200, 3))
    hit = intersect_quadric(E, D, Q)
    for k in range(len(E)):
        roots = [t for t in quadric_roots(E[k], D[k], Q) if t >= 0]
        if not roots:
            assert hit.t[k] == np.inf
        else:
            assert mpmath.almosteq(
                mpmath.mpf(float(hit.t[k])), min(roots), rel_eps=1e-10, abs_eps=1e-12
            )


def test_normals_are_the_gradient_pointing_out():
    rng = np.random.default_rng(2)
    E = rng.uniform(-3, 3, size=(300, 3))
    D = rng.normal(size=(300, 3))
    hit = intersect_quadric(E, D, ELLIPSOID)
    ok = np.isfinite(hit.t)
    P = E[ok] + hit.t[ok, None] * D[ok]
    g = P * [1, 4, 0.25]
    np.testing.assert_allclose(
        hit.normal[ok], g / np.linalg.norm(g, axis=1, keepdims=True), atol=1e-9
    )
    F = lambda p: p @ np.diag([1, 4, 0.25]) @ p - 1  # noqa: E731
    for p, n in zip(P[:20], hit.normal[ok][:20], strict=False):
        assert F(p + 1e-6 * n) > 0  # out of the solid


def test_the_sphere_cylinder_and_cone_are_special_cases():
    rng = np.random.default_rng(3)
    E = rng.uniform(-3, 3, size=(300, 3))
    D = rng.normal(size=(300, 3))
    sphere = np.diag([1.0, 1.0, 1.0, -0.81])
    np.testing.assert_allclose(
        intersect_quadric(E, D, sphere).t, intersect_sphere(E, D, radius=0.9).t, rtol=1e-9
    )
    # the infinite cylinder x² + y² <= 1 meets any non-vertical ray: compare with a tall closed one
    tall = intersect_cylinder(E, D, 1.0, -1e6, 1e6).t
    np.testing.assert_allclose(
        intersect_quadric(E, D, np.diag([1.0, 1.0, 0.0, -1.0])).t, tall, rtol=1e-8
    )
    # the cone cut by z in [0, h]: equal wherever the quadric's hit lies in that slab
    q = intersect_quadric(E, D, np.diag([1.0, 1.0, -0.25, 0.0]))
    zq = E[:, 2] + np.where(np.isfinite(q.t), q.t, 0) * D[:, 2]
    c = intersect_cone(E, D, 1.0, 2.0)
    both = np.isfinite(q.t) & (zq > 0.01) & (zq < 1.99) & (E[:, 2] > 0) & (E[:, 2] < 2)
    np.testing.assert_allclose(q.t[both], c.t[both], rtol=1e-9)


def test_unbounded_and_degenerate_lines():
    # inside between the sheets of the hyperboloid: the whole line x = y = 0 crosses at z = ±1
    assert intersect_quadric([0, 0, 0], [0, 0, 1], HYPERBOLOID_2).t == 1.0
    # a ray along the paraboloid's axis from inside never leaves: a miss
    assert intersect_quadric([0, 0, 1], [0, 0, 1], PARABOLOID).t == np.inf
    # a = 0 (parallel to the axis of the paraboloid) from outside: one root
    assert intersect_quadric([0.5, 0, -1], [0, 0, 1], PARABOLOID).t == pytest.approx(1.25)
    # a line lying in the double plane x² = 0 (F = 0 along it): on the surface for every
    # t, so the smallest t >= t_min on it is t_min itself
    assert intersect_quadric([0, 0, 0], [0, 1, 0], np.diag([1.0, 0, 0, 0])).t == 0.0
    assert intersect_quadric([0, 3, 0], [0, 1, 0], np.diag([1.0, 0, 0, 0]), t_min=2).t == 2.0
    # crossing it, the one point x = 0 (a zero-length interval) is the hit
    assert intersect_quadric([-1, 0, 0], [1, 0, 0], np.diag([1.0, 0, 0, 0])).t == 1.0


def test_a_ruling_of_the_unit_cylinder_hits_at_t_min():
    Q = np.diag([1.0, 1.0, 0.0, -1.0])  # x² + y² = 1 (infinite)
    hit = intersect_quadric([1, 0, -3], [0, 0, 2], Q, t_min=0.5)
    assert hit.t == 0.5 and np.array_equal(hit.normal, [1, 0, 0]) and hit.part == Part.SIDE
    # the same line at a scale where (E, D) is not moved exactly: still recognised exactly
    assert intersect_quadric([0, -1, 1e6], [0, 0, -3], Q, t_min=0.25).t == 0.25
    # a line of the hyperboloid of one sheet x² + y² - z² = 1: (1, t, t)
    H1 = np.diag([1.0, 1.0, -1.0, -1.0])
    hit = intersect_quadric([1, 0, 0], [0, 1, 1], H1, t_min=0.0)
    assert hit.t == 0.0 and np.array_equal(hit.normal, [1, 0, 0])
    # just off that line (x = 1 + 2^-40): F = 2^-39 + 2^-80 > 0 all along it, a miss
    assert intersect_quadric([1 + 2**-40, 0, 0], [0, 1, 1], H1).t == np.inf


def test_bad_quadrics():
    with pytest.raises(ValueError, match="symmetric"):
        intersect_quadric([0, 0, 0], [0, 0, 1], np.triu(np.ones((4, 4))))
    with pytest.raises(ValueError, match="4x4"):
        intersect_quadric([0, 0, 0], [0, 0, 1], np.eye(3))
    with pytest.raises(ValueError, match="non-zero A or b"):
        intersect_quadric([0, 0, 0], [0, 0, 1], np.diag([0, 0, 0, 1.0]))


# ----------------------------------------------------------------------------------------
# Transformed: rays into object space, normals by the inverse transpose


def _affine(rng):
    M = np.eye(4)
    M[:3, :3] = rng.normal(size=(3, 3)) + 2 * np.eye(3)
    M[:3, 3] = rng.normal(size=3)
    return M


def test_a_transformed_sphere_is_the_quadric_m_inverse_transpose_q_m_inverse():
    rng = np.random.default_rng(4)
    for _ in range(5):
        M = _affine(rng)
        Minv = np.linalg.inv(M)
        Q = Minv.T @ np.diag([1.0, 1.0, 1.0, -1.0]) @ Minv
        E = rng.uniform(-4, 4, size=(200, 3))
        D = rng.normal(size=(200, 3))
        a = intersect(Transformed(Sphere(), M), E, D)
        b = intersect(Quadric(Q), E, D)
        np.testing.assert_allclose(a.t, b.t, rtol=1e-8)
        ok = np.isfinite(a.t)
        np.testing.assert_allclose(
            a.normal[ok], b.normal[ok], atol=1e-7
        )  # independent: the gradient


def test_translation_and_uniform_scale_are_a_moved_sphere():
    M = np.diag([2.0, 2.0, 2.0, 1.0])
    M[:3, 3] = [1, -1, 3]
    rng = np.random.default_rng(5)
    E, D = rng.uniform(-5, 5, size=(100, 3)), rng.normal(size=(100, 3))
    np.testing.assert_allclose(
        intersect(Transformed(Sphere(), M), E, D).t,
        intersect(Sphere((1, -1, 3), 2.0), E, D).t,
        rtol=1e-12,
    )


def test_mirror_matrices_keep_normals_outward():
    M = np.diag([-1.0, 1.0, 1.0, 1.0])
    hit = intersect(Transformed(Cone(1, 2), M), [3.0, 0, 1], [-1, 0, 0])
    assert hit.t == pytest.approx(2.5) and hit.normal[0] > 0


@pytest.mark.parametrize(
    "matrix, message",
    [
        (np.diag([1.0, 1.0, 0.0, 1.0]), "singular"),
        (np.ones((3, 3)), "4x4"),
        (np.vstack([np.eye(4)[:3], [0, 0, 1, 1]]), "affine"),
    ],
)
def test_bad_matrices(matrix, message):
    with pytest.raises(ValueError, match=message):
        Transformed(Sphere(), matrix)


@pytest.mark.parametrize(
    "make, error, message",
    [
        (lambda: Sphere("abc", -2), ValueError, "center"),
        (lambda: Sphere((0, 0, 0), -2), ValueError, "radius must be > 0"),
        (lambda: Box((0, 0, 0), (0, 1, 1)), ValueError, "coordinate 0"),
        (lambda: Cylinder((0, 0, 0), (0, 0, 0), 1), ValueError, "base and top must differ"),
        (lambda: Torus(1, 2), ValueError, "minor must be < major"),
        (lambda: Transformed("sphere", np.eye(4)), TypeError, "shape must be"),
        (lambda: intersect(object(), [0, 0, 0], [0, 0, 1]), TypeError, "shape must be"),
    ],
)
def test_shapes_validate_when_made(make, error, message):
    with pytest.raises(error, match=message):
        make()


def test_lines_in_quadric_decides_exactly_on_the_given_floats():
    """Rulings of x² + y² − z² = 1 and generators of x² + y² = 1 lie in the surface; a ray
    at another slope does not, nor one whose origin is off the surface by less than floats
    can see (1e-300 away: F(E) = 1e-600; at the floats 0.6, 0.8: F(E) ≈ 1e-17 exactly)."""
    from fractions import Fraction

    from advgraphics.raytrace.quadric import lines_in_quadric

    hyperboloid = np.diag([1.0, 1.0, -1.0, -1.0])
    E = np.array([[1.0, 0, 0], [1.0, 0, 0], [1.0, 0, 0], [0.5, 0, 0]])
    D = np.array([[0, 1.0, 1.0], [0, -2.0, 2.0], [0, 1.0, 0.5], [0, 1.0, 1.0]])
    assert lines_in_quadric(E, D, hyperboloid).tolist() == [True, True, False, False]
    cylinder = np.diag([1.0, 1.0, 0.0, -1.0])
    E = np.array([[1.0, 0, 5], [1.0, 1e-300, 0], [0.6, 0.8, 0], [0.6, 0.8, 0]])
    D = np.array([[0, 0, -3.0], [0, 0, 1.0], [0, 0, 1.0], [1e-300, 0, 1.0]])
    assert lines_in_quadric(E, D, cylinder).tolist() == [True, False, False, False]
    assert 0.6**2 + 0.8**2 == 1 and Fraction(0.6) ** 2 + Fraction(0.8) ** 2 != 1


def test_lines_in_quadric_from_one_origin_as_a_camera_casts_them():
    """Many rays from one origin on the hyperboloid: exactly its two rulings there lie in it."""
    from advgraphics.raytrace.quadric import lines_in_quadric

    hyperboloid = np.diag([1.0, 1.0, -1.0, -1.0])
    rng = np.random.default_rng(5)
    D = np.vstack([rng.normal(size=(500, 3)), [[0, 1.0, 1.0], [0, 1.0, -1.0], [0, 3.0, 3.0]]])
    D[:200, 1:] = [1.0, 1.0 + 1e-12]  # near a ruling, within the float filter, not on it
    E = np.tile([1.0, 0, 0], (len(D), 1))
    found = lines_in_quadric(E, D, hyperboloid)
    assert np.flatnonzero(found).tolist() == [500, 501, 502]
