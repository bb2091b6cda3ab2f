"""Subdivision curves: Chaikin, Lane–Riesenfeld and the Dyn–Levin–Gregory 4-point scheme.

A subdivision scheme maps a polygon of control points to a denser polygon by fixed
local rules (masks); the curve is the limit of repeating it. Every scheme here takes
``points`` as an ``(n, dim)`` array and returns an ``(m, dim)`` array, one level at a
time with whole-array numpy operations (no per-point Python loops).

Besides the floating-point schemes, the module builds the schemes' *subdivision
matrices* exactly (sympy rationals) so that the limit masks can be derived by
eigen-analysis rather than typed in:

- :func:`subdivision_matrix` -- the ``2n x n`` matrix of one closed level;
- :func:`local_subdivision_matrix` -- the square matrix on the invariant
  neighbourhood of a knot;
- :func:`limit_mask`, :func:`tangent_mask` -- its left eigenvectors for the
  eigenvalues 1 and 1/2, normalised;
- :func:`limit_points` -- the limit positions (and :func:`limit_tangents`) of a polygon.

Sources: Chaikin (1974); Lane & Riesenfeld (1980), the doubling-and-averaging
algorithm; Dyn, Levin & Gregory (1987), the 4-point scheme.
"""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np
import sympy as sp

from advgraphics.validation import as_finite_array, check_count

__all__ = [
    "chaikin",
    "four_point",
    "greville_parameters",
    "lane_riesenfeld",
    "limit_mask",
    "limit_points",
    "limit_tangents",
    "local_subdivision_matrix",
    "refinement_mask",
    "subdivision_matrix",
    "tangent_mask",
    "two_scale_relation",
]

#: Largest magnitude accepted for a coordinate: the schemes' weighted sums (the 4-point
#: scheme's ghost points 4 P_0 - 6 P_1 + 4 P_2 - P_3, say) then stay far from overflow.
COORDINATE_LIMIT = 1e300

#: The 4-point scheme is C1 exactly for 0 < w < W_C1_BOUND (Dyn, Levin & Gregory 1987).
W_C1_BOUND = (np.sqrt(5.0) - 1.0) / 8.0


def _as_polygon(points: Any, minimum: int, closed: bool, scheme: str) -> np.ndarray:
    pts = as_finite_array(points, "points")
    if pts.ndim != 2 or pts.shape[1] < 1:
        raise ValueError(f"points must have shape (n, dim), got {pts.shape}")
    if pts.size and np.abs(pts).max() > COORDINATE_LIMIT:
        raise ValueError(
            f"points has a coordinate larger than {COORDINATE_LIMIT:g} in magnitude; "
            "the subdivision masks' sums would overflow"
        )
    if not isinstance(closed, bool | np.bool_):
        raise TypeError(f"closed must be True or False, got {closed!r}")
    kind = "closed" if closed else "open"
    if len(pts) < minimum:
        raise ValueError(
            f"too few points: {scheme} on an {kind} polygon needs at least {minimum}, "
            f"got {len(pts)}"
        )
    return pts


# ---------------------------------------------------------------------------
# Chaikin's corner cutting
# ---------------------------------------------------------------------------


def _chaikin_step(p: np.ndarray, closed: bool, keep_ends: bool) -> np.ndarray:
    """One level of Chaikin: each edge (P_i, P_i+1) -> 3/4 P_i + 1/4 P_i+1, 1/4 P_i + 3/4 P_i+1."""
    a = p if closed else p[:-1]  # edge starts
    b = np.roll(p, -1, axis=0) if closed else p[1:]  # edge ends
    out = np.empty((2 * len(a), p.shape[1]), dtype=p.dtype)
    out[0::2] = 0.75 * a + 0.25 * b
    out[1::2] = 0.25 * a + 0.75 * b
    if keep_ends:
        # Clamped quadratic B-spline refined at span midpoints (knot insertion):
        # the first and last edges give the end point and the edge midpoint.
        out[0] = p[0]
        out[1] = 0.5 * (p[0] + p[1])
        out[-2] = 0.5 * (p[-2] + p[-1])
        out[-1] = p[-1]
    return out


def chaikin(points: Any, levels: int = 1, closed: bool = False, *, keep_ends: bool = False):
    """Chaikin's corner-cutting scheme.

    Every edge :math:`(P_i, P_{i+1})` of the polygon is replaced by the two points

    .. math:: Q_i = \\tfrac34 P_i + \\tfrac14 P_{i+1}, \\qquad
              R_i = \\tfrac14 P_i + \\tfrac34 P_{i+1},

    the two-scale relation of the uniform quadratic B-spline, so the limit is that
    B-spline (Chaikin 1974; Lane & Riesenfeld 1980, degree 2).

    Parameters
    ----------
    points : array_like, shape (n, dim)
        Control polygon; ``n >= 3``.
    levels : int
        Number of subdivision steps, ``>= 0``.
    closed : bool
        Treat the polygon as closed (the edge from the last point to the first is
        cut too). The limit is then the periodic uniform quadratic B-spline.
    keep_ends : bool
        Open polygons only. Plain Chaikin cuts the ends away: its limit runs from
        the midpoint of the first edge to the midpoint of the last. With
        ``keep_ends=True`` the first and last edges are instead split at their
        midpoints with the end points kept (knot insertion on the *clamped*
        quadratic B-spline), so the limit interpolates both end points.

    Returns
    -------
    ndarray, shape (m, dim)
        ``m = 2^L n`` (closed) or ``m = 2^L (n - 2) + 2`` (open), L = levels.

    Raises
    ------
    ValueError
        Too few points, negative levels, NaN/inf, ``keep_ends`` with ``closed``.
    TypeError
        Non-integer levels.
    """
    levels = check_count(levels, "levels")
    pts = _as_polygon(points, 3, closed, "Chaikin")
    if not isinstance(keep_ends, bool | np.bool_):
        raise TypeError(f"keep_ends must be True or False, got {keep_ends!r}")
    if keep_ends and closed:
        raise ValueError("keep_ends applies to open polygons only; a closed one has no ends")
    for _ in range(levels):
        pts = _chaikin_step(pts, closed, keep_ends)
    return pts


# ---------------------------------------------------------------------------
# Lane–Riesenfeld: duplicate, then rounds of midpoint averaging
# ---------------------------------------------------------------------------


def _lr_step(p: np.ndarray, degree: int, closed: bool) -> np.ndarray:
    """Duplicate every point, then ``degree`` rounds of averaging neighbours.

    Works on float arrays and on object arrays of sympy numbers (exact), since it only
    adds and halves. For closed polygons each averaging round moves the polygon half
    a new step forward; the result is rotated back so that for odd degree new point
    ``2i`` is the vertex point of old point ``i`` and for even degree new points
    ``2i, 2i+1`` lie on old edge ``(i, i+1)``.
    """
    q = np.repeat(p, 2, axis=0)
    for _ in range(degree):
        if closed:
            q = (q + np.roll(q, -1, axis=0)) / 2
        else:
            q = (q[:-1] + q[1:]) / 2
    if closed:
        # After d rounds point k is centred at old position k/2 + (d-1)/4; rolling by
        # (d-1)//2 centres new point 2i on old point i (odd d), or new points 2i, 2i+1
        # at i + 1/4, i + 3/4 on old edge (i, i+1) (even d).
        q = np.roll(q, (degree - 1) // 2, axis=0)
    return q


def lane_riesenfeld(points: Any, degree: int, levels: int = 1, closed: bool = False):
    """Lane–Riesenfeld subdivision of any degree: uniform B-spline refinement.

    One level doubles every control point and then replaces the sequence by the
    midpoints of neighbours, ``degree`` times (Lane & Riesenfeld 1980).
    Degree 1 inserts edge midpoints (the polygon itself is the limit), degree 2 is
    Chaikin's (3/4, 1/4), degree 3 gives the cubic B-spline rules

    .. math:: E_i = \\tfrac12 (P_i + P_{i+1}), \\qquad
              V_i = \\tfrac18 (P_{i-1} + 6 P_i + P_{i+1}).

    The limit is the uniform B-spline of degree ``degree`` with the points as
    control points (periodic when ``closed``).

    Parameters
    ----------
    points : array_like, shape (n, dim)
        Control polygon; ``n >= degree + 1`` if open, ``n >= 3`` if closed.
    degree : int
        Number of averaging rounds, ``>= 1``.
    levels : int
        Number of subdivision steps, ``>= 0``.
    closed : bool
        Closed polygon (periodic B-spline).

    Returns
    -------
    ndarray, shape (m, dim)
        Closed: ``m = 2^L n``; open: each level maps n points to ``2n - degree``.
    """
    degree = check_count(degree, "degree")
    if degree < 1:
        raise ValueError(f"degree must be at least 1, got {degree}")
    levels = check_count(levels, "levels")
    pts = _as_polygon(
        points, 3 if closed else degree + 1, closed, f"Lane–Riesenfeld of degree {degree}"
    )
    for _ in range(levels):
        pts = _lr_step(pts, degree, closed)
    return pts


def greville_parameters(n: int, degree: int, levels: int = 0, closed: bool = False) -> np.ndarray:
    """The B-spline parameter of every point of a Lane–Riesenfeld polygon.

    The limit of :func:`lane_riesenfeld` on n points is
    :math:`c(t) = \\sum_j P_j N(t - j)` with N the uniform B-spline of degree d on
    [0, d + 1] (indices mod n when closed). Control point j "belongs" to the
    parameter :math:`j + (d + 1)/2`, the centre of its basis function (its Greville
    abscissa). After L levels point k belongs to

    .. math:: t_k = k\\,2^{-L} + c_L + \\frac{d + 1}{2},

    with :math:`c_L = \\tfrac{d - 1}{2}(1 - 2^{-L})` for open polygons (each level
    drops the first half-step of each averaging round) and :math:`c_L = 0` (odd d) or
    :math:`\\tfrac12 (1 - 2^{-L})` (even d) for closed ones. The distance
    :math:`|P^{(L)}_k - c(t_k)|` is O(4^-L): a measure of how far level L is from the
    limit curve.

    Returns
    -------
    ndarray, shape (m,)
        m = number of points after ``levels`` levels. Closed: reduced to [0, n) + (d+1)/2.
    """
    n = check_count(n, "n", minimum=3)
    degree = check_count(degree, "degree")
    if degree < 1:
        raise ValueError(f"degree must be at least 1, got {degree}")
    levels = check_count(levels, "levels")
    if not isinstance(closed, bool | np.bool_):
        raise TypeError(f"closed must be True or False, got {closed!r}")
    h = 2.0**-levels
    if closed:
        m = n * 2**levels
        c = 0.0 if degree % 2 else 0.5 * (1 - h)
    else:
        if n < degree + 1:
            raise ValueError(
                f"too few points: an open polygon of degree {degree} needs {degree + 1}"
            )
        m = n
        for _ in range(levels):
            m = 2 * m - degree
        c = 0.5 * (degree - 1) * (1 - h)
    return np.arange(m) * h + c + (degree + 1) / 2


# ---------------------------------------------------------------------------
# The Dyn–Levin–Gregory 4-point scheme (interpolating)
# ---------------------------------------------------------------------------


def _four_point_step(p: np.ndarray, w: float, closed: bool) -> np.ndarray:
    if closed:
        ext = np.concatenate([p[-1:], p, p[:2]])
    else:
        # Ghost points by cubic extrapolation, so the end rule also reproduces cubics.
        first = 4 * p[0] - 6 * p[1] + 4 * p[2] - p[3]
        last = 4 * p[-1] - 6 * p[-2] + 4 * p[-3] - p[-4]
        ext = np.concatenate([first[None], p, last[None]])
    # ext[k] = P_{k-1}; new point on edge (P_i, P_i+1) uses P_{i-1}, P_i, P_{i+1}, P_{i+2}.
    new = (0.5 + w) * (ext[1:-2] + ext[2:-1]) - w * (ext[:-3] + ext[3:])
    out = np.empty((len(p) + len(new), p.shape[1]), dtype=p.dtype)
    out[0::2] = p
    out[1::2] = new
    return out


def four_point(points: Any, levels: int = 1, w: float = 1 / 16, closed: bool = False):
    """The Dyn–Levin–Gregory 4-point interpolating scheme.

    Old points are kept; on each edge :math:`(P_i, P_{i+1})` a new point

    .. math:: E_i = -w P_{i-1} + (\\tfrac12 + w)(P_i + P_{i+1}) - w P_{i+2}

    is inserted (Dyn, Levin & Gregory 1987). ``w = 1/16`` reproduces cubic
    polynomials; the limit is C1 for ``0 < w < (sqrt(5) - 1) / 8``. On open polygons
    the missing neighbour at each end is a ghost point extrapolated by the cubic
    through the four end points, so cubics are reproduced up to the ends.

    Parameters
    ----------
    points : array_like, shape (n, dim)
        Polygon to interpolate; ``n >= 4``.
    levels : int
        Number of subdivision steps, ``>= 0``.
    w : float
        Tension parameter (finite; any real value is accepted so that the loss of
        smoothness outside the C1 range can be shown).
    closed : bool
        Closed polygon.

    Returns
    -------
    ndarray, shape (m, dim)
        Closed: ``m = 2^L n``; open: each level maps n points to ``2n - 1``.
    """
    levels = check_count(levels, "levels")
    if isinstance(w, bool) or not isinstance(w, numbers.Real) or not np.isfinite(w):
        raise ValueError(f"w must be a finite real number, got {w!r}")
    pts = _as_polygon(points, 4, closed, "the 4-point scheme")
    for _ in range(levels):
        pts = _four_point_step(pts, float(w), closed)
    return pts


# ---------------------------------------------------------------------------
# Exact subdivision matrices and limit masks (sympy)
# ---------------------------------------------------------------------------


def refinement_mask(degree: int) -> list[sp.Rational]:
    """The two-scale (refinement) coefficients of the uniform B-spline of degree d.

    :math:`N(t) = \\sum_{k=0}^{d+1} m_k N(2t - k)` with :math:`m_k = \\binom{d+1}{k} / 2^d`:
    (1, 3, 3, 1)/4 for the quadratic (Chaikin's masks (3/4, 1/4) are its even and odd
    entries), (1, 4, 6, 4, 1)/8 for the cubic (the rules (1, 6, 1)/8 and (4, 4)/8).
    Lane & Riesenfeld (1980): d rounds of averaging after doubling multiply by
    :math:`((1 + z)/2)^d (1 + z)`.
    """
    degree = check_count(degree, "degree")
    if degree < 1:
        raise ValueError(f"degree must be at least 1, got {degree}")
    return [sp.Rational(sp.binomial(degree + 1, k), 2**degree) for k in range(degree + 2)]


def _branch_at(expr: sp.Expr, t: sp.Symbol, point: sp.Rational) -> sp.Expr:
    """The polynomial piece of a (folded) Piecewise that holds at ``point``."""
    if not isinstance(expr, sp.Piecewise):
        return expr
    for value, condition in expr.args:
        if bool(condition.subs(t, point)):
            return value
    raise ValueError(
        f"no branch holds at t = {point}"
    )  # pragma: no cover - Piecewise ends with True


def two_scale_relation(degree: int, mask: Any = None, t: sp.Symbol | None = None):
    """Check :math:`N(t) = \\sum_k m_k N(2t - k)` piece by piece, exactly (sympy).

    N is the uniform B-spline of degree d on the knots 0, 1, ..., d + 1, built by
    :func:`advgraphics.symbolic.basis_piecewise` (the lectures' N_{1,d+1}). Both
    sides are polynomials on every half-unit interval [j/2, (j+1)/2); the relation
    holds if and only if the two polynomials agree on every one of them.

    Parameters
    ----------
    degree : int
        ``>= 1``.
    mask : sequence, optional
        Coefficients to test (default :func:`refinement_mask`); a wrong mask gives
        non-zero differences.
    t : sympy.Symbol, optional

    Returns
    -------
    list of (a, b, left, right)
        For each interval [a, b): the polynomial piece of N(t) and of the sum,
        expanded. The relation holds iff ``left == right`` on every row.
    """
    from advgraphics.symbolic import basis_piecewise  # the B-spline part of the library

    degree = check_count(degree, "degree")
    if degree < 1:
        raise ValueError(f"degree must be at least 1, got {degree}")
    t = sp.Symbol("t") if t is None else t
    masks = refinement_mask(degree) if mask is None else [sp.nsimplify(m) for m in mask]
    for k, m in enumerate(masks):
        if m.has(sp.nan, sp.oo, -sp.oo, sp.zoo):
            raise ValueError(f"mask[{k}] = {m} is not a finite number")
    N = basis_piecewise(list(range(degree + 2)), 0, degree, t)
    halves = [N.subs(t, 2 * t - k) for k in range(len(masks))]
    rows = []
    for j in range(2 * (degree + 1)):
        a, b = sp.Rational(j, 2), sp.Rational(j + 1, 2)
        mid = (a + b) / 2
        # Pick each term's polynomial piece separately (folding the whole sum into one
        # Piecewise grows exponentially with the degree).
        right = sum(m * _branch_at(h, t, mid) for m, h in zip(masks, halves, strict=True))
        rows.append((a, b, sp.expand(_branch_at(N, t, mid)), sp.expand(right)))
    return rows


def _exact_identity(n: int) -> np.ndarray:
    eye = np.empty((n, n), dtype=object)
    for i in range(n):
        for j in range(n):
            eye[i, j] = sp.Integer(int(i == j))
    return eye


def subdivision_matrix(degree: int, n: int) -> sp.Matrix:
    """The exact ``2n x n`` matrix S of one closed Lane–Riesenfeld level.

    New points are ``S @ P`` for a closed polygon P of n points. Column j is the
    scheme applied (in rational arithmetic) to the unit polygon e_j.

    Parameters
    ----------
    degree : int
        Lane–Riesenfeld degree (2: Chaikin, 3: cubic B-spline).
    n : int
        Number of points of the closed polygon, ``>= 3``.
    """
    degree = check_count(degree, "degree")
    if degree < 1:
        raise ValueError(f"degree must be at least 1, got {degree}")
    n = check_count(n, "n", minimum=3)
    return sp.Matrix(_lr_step(_exact_identity(n), degree, closed=True))


def _local_window(degree: int) -> tuple[sp.Matrix, int]:
    """The invariant neighbourhood of the central knot of a large closed polygon.

    Returns the square local matrix and the offset of its first control point
    relative to the knot's point (odd degree) or the knot's edge start (even degree).
    """
    n = 4 * degree + 12
    S = subdivision_matrix(degree, n)
    support = [{c for c in range(n) if S[r, c] != 0} for r in range(2 * n)]
    centre = n // 2
    # Windows centred on point `centre` (odd degree) or edge (centre, centre+1)
    # (even degree), grown until the rows supported inside are as many as its
    # columns: then S maps the window's points to new points around the same knot.
    k = degree
    while True:
        first = centre - (k - 1) // 2 if degree % 2 else centre - k // 2 + 1
        cols = list(range(first, first + k))
        rows = [r for r in range(2 * n) if support[r] <= set(cols)]
        if len(rows) == k:
            return S.extract(rows, cols), first - centre
        k += 2


def local_subdivision_matrix(degree: int) -> sp.Matrix:
    """The square subdivision matrix on the invariant neighbourhood of a knot.

    For odd degree the knot sits at a control point, for even degree at the middle of
    a control edge. The neighbourhood is the smallest centred run of control points
    whose new points around the same knot depend on nothing else, so that
    :math:`S^k` can be studied on it alone. Degree 3 gives

    .. math:: \\begin{pmatrix} 1/2 & 1/2 & 0 \\\\ 1/8 & 3/4 & 1/8 \\\\ 0 & 1/2 & 1/2
              \\end{pmatrix},

    degree 2 (Chaikin) gives ((3/4, 1/4), (1/4, 3/4)).

    Returns
    -------
    sympy.Matrix, shape (k, k)
    """
    degree = check_count(degree, "degree")
    if degree < 1:
        raise ValueError(f"degree must be at least 1, got {degree}")
    return _local_window(degree)[0]


def _trim(mask: sp.Matrix) -> sp.Matrix:
    """Drop the zero entries at both ends of a symmetric or antisymmetric mask."""
    vals = list(mask)
    while len(vals) > 1 and vals[0] == 0 and vals[-1] == 0:
        vals = vals[1:-1]
    return sp.Matrix([vals])


def _left_eigenvector(M: sp.Matrix, value: sp.Expr) -> sp.Matrix:
    null = (M.T - value * sp.eye(M.shape[0])).nullspace()
    if len(null) != 1:
        raise ValueError(f"eigenvalue {value} is not simple for this scheme")
    return null[0].T


def limit_mask(degree: int) -> sp.Matrix:
    """The limit-position mask: left eigenvector of eigenvalue 1, summing to 1.

    If l is the left eigenvector of the local subdivision matrix S for its dominant
    eigenvalue 1, then :math:`l S^k P = l P` for every k, while :math:`S^k P`
    shrinks onto the limit point; so the limit point at the knot is l P. Degree 3
    gives (1, 4, 1)/6, degree 2 gives (1/2, 1/2). Zero weights at both ends of the
    neighbourhood are dropped.

    Returns
    -------
    sympy.Matrix, shape (1, k)
        Weights on the k control points around the knot, centred on it.
    """
    left = _left_eigenvector(local_subdivision_matrix(degree), sp.Integer(1))
    return _trim(left / sum(left))


def tangent_mask(degree: int) -> sp.Matrix:
    """The limit-tangent mask: left eigenvector of the subdominant eigenvalue 1/2.

    Normalised so that it maps the control points ``P_j = j`` to 1: it gives the
    derivative of the limit curve with respect to the parameter in which the control
    points are one unit apart. Degree 3 gives (-1/2, 0, 1/2), degree 2 (-1, 1).

    Returns
    -------
    sympy.Matrix, shape (1, k)
        The same length and centring as :func:`limit_mask`.
    """
    degree = check_count(degree, "degree")
    if degree < 2:
        raise ValueError(f"a tangent mask needs degree at least 2, got {degree}")
    left = _left_eigenvector(local_subdivision_matrix(degree), sp.Rational(1, 2))
    left = _trim(left)
    ramp = sp.Matrix(range(left.shape[1]))
    return left / (left * ramp)[0, 0]


def _apply_mask(points: Any, degree: int, closed: bool, mask: sp.Matrix) -> np.ndarray:
    degree = check_count(degree, "degree")
    if degree < 1:
        raise ValueError(f"degree must be at least 1, got {degree}")
    pts = _as_polygon(points, 3 if closed else degree + 1, closed, f"degree {degree} limit")
    weights = np.array([float(m) for m in mask])
    n, k = len(pts), len(weights)
    if closed:
        # Odd degree: centred on point i; even degree: on edge (i, i+1).
        start = -((k - 1) // 2) if degree % 2 else -(k // 2 - 1)
        idx = (np.arange(n)[:, None] + start + np.arange(k)) % n
    else:
        idx = np.arange(n - k + 1)[:, None] + np.arange(k)
    return np.einsum("k,mkd->md", weights, pts[idx])


def limit_points(points: Any, degree: int, closed: bool = False) -> np.ndarray:
    """Points of the Lane–Riesenfeld limit curve at its knots, by :func:`limit_mask`.

    Odd degree: one point per control point (closed; for open polygons one per
    control point with a full mask, ``n - k + 1`` of them). Even degree: one per
    control edge. Applied to the output of :func:`lane_riesenfeld` this moves every
    point of a subdivided polygon onto the limit curve.

    Returns
    -------
    ndarray, shape (m, dim)
    """
    return _apply_mask(points, degree, closed, limit_mask(degree))


def limit_tangents(points: Any, degree: int, closed: bool = False) -> np.ndarray:
    """Derivatives of the limit curve at the knots of :func:`limit_points`.

    With respect to the parameter in which the given control points are one unit
    apart: after L levels of subdivision the points are 2^-L apart, so divide by 2^L
    for the derivative in the original parameter.

    Returns
    -------
    ndarray, shape (m, dim)
    """
    return _apply_mask(points, degree, closed, tangent_mask(degree))
