"""General quadrics [P, 1]ᵀ Q [P, 1] = 0 in one matrix form: rays, solids, normals.

Every quadric surface -- sphere, ellipsoid, cylinder, cone, paraboloid, hyperboloid,
pair of planes -- is the zero set of F(P) = [P, 1]ᵀ Q [P, 1] with a symmetric 4x4 matrix

    Q = [[A, b], [bᵀ, q]],   F(P) = Pᵀ A P + 2 bᵀ P + q.

The solid is F <= 0 and the outward normal is the gradient ∇F = 2 (A P + b). Along a
ray P = E + sD the equation is the quadratic a s² + 2β s + c = 0 with a = Dᵀ A D,
β = Dᵀ (A E + b), c = F(E). What the one form gains: one intersector and one normal
formula for every quadric, and transforms for free (an affine map M turns Q into
M⁻ᵀ Q M⁻¹, again a quadric).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from advgraphics.raytrace.intervals import REACH, Intervals, clip_reach
from advgraphics.raytrace.rays import Hit, Part, clip_reach_in_place, hits_from_kernel, lines_near
from advgraphics.validation import as_finite_array

__all__ = [
    "check_quadric",
    "intersect_quadric",
    "lines_in_quadric",
    "quadratic_intervals",
    "quadric_gradient",
    "quadric_intervals",
    "stable_roots",
]


def check_quadric(Q: Any) -> np.ndarray:
    """``Q`` as a symmetric 4x4 float matrix scaled to max |Q_ij| = 1.

    Scaling by a positive number changes neither the surface, nor the solid F <= 0, nor
    the direction of the gradient; it keeps F(E) finite for every accepted origin.

    Raises
    ------
    ValueError
        If Q is not 4x4, not finite, not symmetric (to 1e-12 of its largest entry), or
        has A = 0 and b = 0 (F constant: no surface).
    """
    M = as_finite_array(Q, "Q")
    if M.shape != (4, 4):
        raise ValueError(f"Q must be a 4x4 matrix, got shape {M.shape}")
    scale = float(np.max(np.abs(M)))
    if scale == 0 or not np.any(M[:3, :]):
        raise ValueError("Q must have a non-zero A or b block (F = constant has no surface)")
    M = M / scale
    if np.max(np.abs(M - M.T)) > 1e-12:
        raise ValueError("Q must be symmetric")
    return (M + M.T) / 2


def stable_roots(a: np.ndarray, beta: np.ndarray, c: np.ndarray, disc: np.ndarray):
    """The real roots of a s² + 2β s + c = 0 where disc = β² - ac >= 0, shape (n,) each.

    Returns
    -------
    q, r1, r2 : ndarray, shape (n,)
        q = -(β + sign(β) √disc) (sign(0) = +1) and the roots r1 <= r2, the stable pair
        q / a and c / q sorted. A quotient beyond :data:`REACH` is ±inf (never a valid hit);
        one a hair past it by rounding is left for the caller's
        :func:`~advgraphics.raytrace.rays.clip_reach_in_place`.

    Notes
    -----
    Neither quotient subtracts near-equal values. a = 0 (a ray parallel to an asymptotic
    direction) needs no special formula: q / a is then ±inf and c / q the one finite
    root. β = 0 = c (q = 0) is the double root s = 0.
    """
    q = -(beta + np.copysign(np.sqrt(disc), beta))
    with np.errstate(divide="ignore", over="ignore", invalid="ignore"):  # out of reach:
        r_a, r_b = q / a, c / q  # replaced below
    # out of reach (a = 0, q = 0, or nearly): ±inf, with the sign of a tiny a > 0 for a = 0
    far = ~(np.abs(q) < np.abs(a) * REACH)
    if far.any():
        r_a[far] = np.copysign(np.inf, q[far]) * np.where(a[far] < 0, -1.0, 1.0)
    far = ~(np.abs(c) < np.abs(q) * REACH)
    if far.any():
        r_b[far] = np.copysign(np.inf, c[far]) * np.where(q[far] < 0, -1.0, 1.0)
    double = (q == 0) & (c == 0) & (a != 0)  # β = 0 = c: a double root at s = 0
    if double.any():
        r_a[double] = r_b[double] = 0.0
    return q, np.minimum(r_a, r_b), np.maximum(r_a, r_b)


def quadratic_intervals(a: np.ndarray, beta: np.ndarray, c: np.ndarray):
    """Where a s² + 2β s + c <= 0: up to two intervals per ray, shape (n,) each.

    Returns
    -------
    lo1, hi1, lo2, hi2 : ndarray, shape (n,)
        Sorted intervals (-inf and inf for unbounded ends), an empty one as (inf, inf).

    Notes
    -----
    The roots are :func:`stable_roots`. a = 0 gives the half-line (-inf, -c/2β] or
    [-c/2β, inf). For a > 0 the solid part is [r1, r2]; for a < 0 it is
    (-inf, r1] ∪ [r2, inf), or everything if there are no real roots.
    """
    disc = beta * beta - a * c
    real = disc >= 0
    q, r1, r2 = stable_roots(a, beta, c, np.where(real, disc, 0.0))
    r1, r2 = clip_reach_in_place(r1), clip_reach_in_place(r2)
    bowl = a >= 0
    lo1 = np.where(bowl, r1, -np.inf)
    hi1 = np.where(bowl, r2, r1)
    lo2 = np.where(bowl, np.inf, r2)
    hi2 = np.full_like(a, np.inf)
    # no real roots: nothing (a >= 0) or, a < 0, F < 0 on the whole line; q = 0 = a (so
    # β = 0 too): F is the constant c along the line (a line in the surface if c = 0),
    # solid everywhere (c <= 0) or nowhere
    const = (q == 0) & (a == 0)
    odd = np.flatnonzero(~real | const)
    if len(odd):
        whole = np.where(const[odd], c[odd] <= 0, a[odd] < 0)
        lo1[odd] = np.where(whole, -np.inf, np.inf)
        hi1[odd] = lo2[odd] = np.inf
    return lo1, hi1, lo2, hi2


def first_root(a, beta, c, disc, t0, inv_len, tm):
    """The first boundary point at or after ``tm`` of the solid a s² + 2β s + c <= 0, for
    rays with real roots (disc = β² - ac >= 0), shape (n,) each: (t, s, entry).

    The boundary points are the roots r1 <= r2 (:func:`stable_roots`), t = (t0 + s) / |D|
    (``inv_len`` = 1 / |D|): the first at or after ``tm`` is the hit, as
    :meth:`~advgraphics.raytrace.intervals.Intervals.first_hit` reads it off the intervals
    of :func:`quadratic_intervals` (a tie goes to r1). r1 is an entry where a >= 0 (the
    bowl [r1, r2]), r2 where a < 0 ((-inf, r1] ∪ [r2, inf)). No root where F is constant
    along the line (a = 0 = β). ``t`` is inf for a miss; ``s`` is the root's s.
    """
    q, r1, r2 = stable_roots(a, beta, c, disc)
    varies = (q != 0) | (a != 0)  # else F is the constant c along the line: no point
    t1 = clip_reach_in_place(r1 + t0) * inv_len
    t2 = clip_reach_in_place(r2 + t0) * inv_len
    use1 = varies & (t1 >= tm) & (t1 < np.inf)
    use2 = varies & ~use1 & (t2 >= tm) & (t2 < np.inf)
    t = np.where(use1, t1, np.where(use2, t2, np.inf))
    return t, np.where(use1, r1, r2), (a >= 0) == use1


def lines_in_quadric(
    E: np.ndarray, D: np.ndarray, Q: np.ndarray, a: np.ndarray | None = None
) -> np.ndarray:
    """Which rays E + tD, shape (n, 3), lie in the surface F = 0 (exactly, for these floats).

    A line lies in the quadric when F(E + tD) = a t² + 2β t + c vanishes identically:
    a = Dᵀ A D = 0, β = Dᵀ (A E + b) = 0, c = F(E) = 0. A float filter keeps the rays
    with |a| within 1e-11 of zero on the unit direction (rounding of a is below
    3.4e-15 there, as |Q_ij| <= 1 and |d| = 1), which random rays essentially never
    pass; those few are decided in exact rational arithmetic on the given floats
    (a Python loop over them only, with c = F(E) first and once per distinct origin:
    a line whose origin is off the surface cannot lie in it).

    ``a``, shape (n,), may be passed when the caller has it (dᵀ A d on the unit
    directions).

    Returns
    -------
    ndarray of bool, shape (n,)
    """
    from fractions import Fraction

    if a is None:
        length = np.sqrt(np.einsum("ij,ij->i", D, D))
        d = D / length[:, None]
        a = np.einsum("ij,ij->i", d, d @ Q[:3, :3].T)
    found = np.zeros(len(E), bool)
    candidates = np.flatnonzero(np.abs(a) <= 1e-11)
    if len(candidates) == 0:
        return found
    q = [[Fraction(float(v)) for v in row] for row in Q]
    terms = [(i, j, q[i][j]) for i in range(4) for j in range(4) if q[i][j]]

    def form(x, y):  # xᵀ Q y, exactly (the zero terms skipped)
        return sum(w * x[i] * y[j] for i, j, w in terms if x[i] and y[j])

    def exact(v, w):
        return [Fraction(float(c)) for c in v] + [Fraction(w)]

    # c = F(E) first, once per distinct origin (a camera's rays share one): a line whose
    # origin is off the surface cannot lie in it
    origins, which = np.unique(E[candidates], axis=0, return_inverse=True)
    on_surface = np.array([form(exact(o, 1), exact(o, 1)) == 0 for o in origins])
    for k in candidates[on_surface[which.reshape(-1)]]:
        e, dd = exact(E[k], 1), exact(D[k], 0)
        found[k] = form(dd, dd) == 0 and form(dd, e) == 0
    return found


def quadric_gradient(Q: np.ndarray, P: np.ndarray) -> np.ndarray:
    """∇F / 2 = A P + b at points P, shape (n, 3)."""
    return P @ Q[:3, :3].T + Q[:3, 3]


def _unit_normals(Q, o, d, s, facing):
    """Unit gradient at o + s d; where it vanishes (a cone's apex) or s is infinite,
    ``facing`` (-d at an entry, +d at an exit) stands in."""
    finite = np.isfinite(s)
    P = o + np.where(finite, s, 0.0)[:, None] * d
    g = quadric_gradient(Q, P)
    norm = np.sqrt(np.einsum("ij,ij->i", g, g))
    ok = finite & (norm > 0)
    return np.where(ok[:, None], g / np.where(ok, norm, 1.0)[:, None], facing)


def quadric_intervals(
    E: np.ndarray, D: np.ndarray, Q: np.ndarray, center: Any = (0.0, 0.0, 0.0)
) -> Intervals:
    """Inside intervals (F <= 0) of rays E + tD, shape (n, 3), for a checked ``Q``.

    The origin is first moved along the ray to the point nearest ``center`` (a point
    near the shape): E' = E + t0 D with t0 = (center - E)·D / |D|². The coefficients
    are then those of a nearby origin, so a far origin loses no digits to c = F(E)
    being huge, and s = t - t0 is found to the accuracy of a near one. t is in the units
    of D; two slots per ray.
    """
    length = np.sqrt(np.einsum("ij,ij->i", D, D))
    d = D / length[:, None]
    t0 = np.einsum("ij,ij->i", np.asarray(center, float) - E, d)
    o = E + t0[:, None] * d
    A, b = Q[:3, :3], Q[:3, 3]
    Ad = d @ A.T
    a = np.einsum("ij,ij->i", d, Ad)
    beta = np.einsum("ij,ij->i", Ad, o) + d @ b
    c = np.einsum("ij,ij->i", o, o @ A.T) + 2 * (o @ b) + Q[3, 3]
    lo1, hi1, lo2, hi2 = quadratic_intervals(a, beta, c)
    n = len(E)
    t_in = np.stack([lo1, lo2], axis=1)
    t_out = np.stack([hi1, hi2], axis=1)
    n_in = np.stack([_unit_normals(Q, o, d, s, -d) for s in (lo1, lo2)], axis=1)
    n_out = np.stack([_unit_normals(Q, o, d, s, d) for s in (hi1, hi2)], axis=1)
    side = np.full((n, 2), Part.SIDE, np.int8)
    # back to the caller's origin and units: t = (t0 + s) / |D|
    t_in = clip_reach(t_in + t0[:, None])
    t_out = clip_reach(t_out + t0[:, None])
    return Intervals(t_in, t_out, n_in, n_out, side, side).scaled(1.0 / length)


def intersect_quadric(origins: Any, directions: Any, Q: Any, t_min: float = 0.0) -> Hit:
    """Nearest intersection of rays with the quadric [P, 1]ᵀ Q [P, 1] = 0.

    Parameters
    ----------
    origins, directions : array_like, shape (3,) or (..., 3)
        Rays E + tD.
    Q : array_like, shape (4, 4)
        Symmetric; the solid is where [P, 1]ᵀ Q [P, 1] <= 0.
    t_min : float
        Smallest accepted t, >= 0.

    Returns
    -------
    Hit
        ``normal`` is the unit gradient of F (pointing out of the solid); at a point
        where the gradient vanishes (a cone's apex) it is -D/|D| (facing the ray) at an
        entry and D/|D| at an exit. ``part`` is ``Part.SIDE``. The hit is the smallest
        t >= t_min at which P(t) lies on the surface: from inside the solid the exit; a
        line lying in the surface (F = 0 along it: a ruling of a cylinder, cone or
        hyperboloid of one sheet, a line of a plane pair) hits at t = t_min, with the
        unit gradient there (-D/|D| where it vanishes); an origin on the surface hits at
        t = 0 with t_min = 0.

    Notes
    -----
    The discriminant β² - ac is formed directly: for the quadrics of the book, with
    origins first moved next to the shape (see :func:`quadric_intervals`), its
    cancellation costs digits only for near-tangent rays, where the hit itself is
    ill-conditioned. The sphere and the cylinder have dedicated intersectors with the
    closest-approach form, which avoids even that.
    """
    return hits_from_kernel(_first_hit, (check_quadric(Q),), origins, directions, t_min)


def _first_hit(E, D, Q, tm):
    """The nearest hit of checked rays, shape (m, 3): the coefficients, roots and intervals
    of :func:`quadric_intervals`, computed on rows of coordinates (shape (3, m), so that
    A d and A o are matrix products), the roots only for the rays with real ones and the
    normal only at the hits."""
    m = len(E)
    A, b, q = Q[:3, :3], Q[:3, 3], Q[3, 3]
    o, d, t0, length = lines_near(E, D)  # from the point of the line nearest the origin
    Ad = A @ d
    a = np.einsum("im,im->m", d, Ad)
    beta = np.einsum("im,im->m", Ad, o) + b @ d
    c = np.einsum("im,im->m", o, A @ o) + 2 * (b @ o) + q
    disc = beta * beta - a * c
    k = np.flatnonzero(disc >= 0)  # only a line with real roots meets the surface
    tk, sk, entry = first_root(a[k], beta[k], c[k], disc[k], t0[k], 1.0 / length[k], tm)
    hit = tk < np.inf
    k, s, entry = k[hit], sk[hit], entry[hit]
    t = np.full(m, np.inf)
    t[k] = tk[hit]
    # the unit gradient at the hit; -d at an entry, +d at an exit where it vanishes (an apex)
    dk = d[:, k]
    g = A @ (o[:, k] + s * dk) + b[:, None]
    g_len = np.sqrt(np.einsum("im,im->m", g, g))
    normal = np.zeros((m, 3))
    with np.errstate(divide="ignore", invalid="ignore"):  # 0 at an apex: below
        for j in range(3):
            normal[k, j] = g[j] / g_len
    apex = np.flatnonzero(g_len == 0)
    if len(apex):
        facing = np.where(entry[apex], -1.0, 1.0)
        for j in range(3):
            normal[k[apex], j] = facing * dk[j, apex]
    part = np.zeros(m, np.int8)
    part[k] = Part.SIDE
    # a line lying in the surface is on it for every t: the book's convention gives
    # max(t_min, -inf) = t_min (the intervals alone see (-inf, inf), no boundary point)
    line = lines_in_quadric(E, D, Q, a)
    if line.any():
        k = np.flatnonzero(line)
        lk = np.sqrt(np.einsum("ij,ij->i", D[k], D[k]))
        dk = D[k] / lk[:, None]
        t[k] = tm
        normal[k] = _unit_normals(Q, E[k], dk, np.full(len(k), tm) * lk, -dk)
        part[k] = Part.SIDE
    return t, normal, part
