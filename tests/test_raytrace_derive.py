"""advgraphics.raytrace.derive: the sympy substitution against numbers and known forms."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp

from advgraphics.raytrace import derive
from advgraphics.raytrace.derive import (
    SURFACES,
    cylinder_discriminant_identity,
    discriminant,
    quadratic_coefficients,
    substitute_ray,
)


@pytest.mark.parametrize("name", sorted(SURFACES))
def test_coefficients_reproduce_the_substituted_equation(name):
    """a t² + b t + c equals F(E + tD) at random numbers (independent of the collecting)."""
    F = SURFACES[name]
    a, b, c = quadratic_coefficients(F)
    rng = np.random.default_rng(len(name))
    free = sorted((substitute_ray(F).free_symbols | {derive.t}), key=str)
    for _ in range(5):
        values = {s: sp.Rational(int(rng.integers(-9, 10)), int(rng.integers(1, 5))) for s in free}
        lhs = (a * derive.t**2 + b * derive.t + c).subs(values)
        P = [derive.E[i] + derive.t * derive.D[i] for i in range(3)]
        direct = F.subs(dict(zip((derive.x, derive.y, derive.z), P, strict=True))).subs(values)
        assert sp.simplify(lhs - direct) == 0


def test_cylinder_coefficients_are_the_lecture_ones():
    a, b, c = quadratic_coefficients(SURFACES["infinite cylinder"])
    xE, yE, _ = derive.E
    xD, yD, _ = derive.D
    assert sp.expand(a - (xD**2 + yD**2)) == 0
    assert sp.expand(b - 2 * (xE * xD + yE * yD)) == 0
    assert sp.expand(c - (xE**2 + yE**2 - derive.r**2)) == 0


def test_plane_is_linear_and_sphere_leading_coefficient_is_D_squared():
    a, b, _ = quadratic_coefficients(SURFACES["plane"])
    assert a == 0 and sp.expand(b - derive.n.dot(derive.D)) == 0
    a, _, _ = quadratic_coefficients(SURFACES["sphere"])
    assert sp.expand(a - derive.D.dot(derive.D)) == 0


def test_cone_degenerates_along_its_surface_lines():
    """The cone's a vanishes for directions along the cone (x_D² + y_D² = k² z_D²)."""
    a, _, _ = quadratic_coefficients(SURFACES["cone"])
    xD, yD, zD = derive.D
    assert sp.simplify(a.subs({xD: derive.k * zD, yD: 0})) == 0


def test_discriminant_identity_holds_and_is_checked_numerically():
    textbook, stable, equal = cylinder_discriminant_identity()
    assert equal
    f = sp.lambdify([*derive.E, *derive.D, derive.r], textbook - stable)
    rng = np.random.default_rng(0)
    assert abs(f(*rng.integers(-5, 6, 7).astype(object))) == 0  # exact in integers


def test_discriminant_expands():
    a, b, c = sp.symbols("a b c")
    assert discriminant(a, b, c) == b**2 - 4 * a * c


def test_not_a_quadric():
    with pytest.raises(ValueError, match="not a quadric: degree 4"):
        quadratic_coefficients(derive.x**4 - 1)


def test_quadratic_coefficients_rejects_what_is_not_a_polynomial():
    x = derive.x
    for implicit in (sp.sin(x), 1 / x, sp.sqrt(x)):
        with pytest.raises(ValueError, match="not a polynomial in t"):
            quadratic_coefficients(implicit)
    with pytest.raises(TypeError, match="implicit must be a sympy expression"):
        quadratic_coefficients("x**2")
    assert quadratic_coefficients(5) == (0, 0, 5)
