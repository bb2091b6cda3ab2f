"""NURBS curves: rational B-splines, weights, homogeneous coordinates, exact conics.

A NURBS curve of degree ``p`` with control points ``P_i``, weights ``w_i > 0``
and knots ``t`` is (The NURBS Book, eq. 4.1-4.3)::

    C(u) = sum_i N_{i,p}(u) w_i P_i / sum_i N_{i,p}(u) w_i = sum_i R_{i,p}(u) P_i

with the rational basis ``R_{i,p} = N_{i,p} w_i / sum_j N_{j,p} w_j``. In
homogeneous coordinates it is a polynomial B-spline: the control points
``P_i^w = (w_i P_i, w_i)`` (one more coordinate) give a :class:`BSplineCurve`
``C^w(u) = (A(u), W(u))``, and ``C(u) = A(u) / W(u)`` (eq. 4.5). The two classic
slips are leaving the weights out of the numerator and forgetting to divide
back; both are avoided by computing only through ``C^w``.

Conics are exact: a circular arc of angle ``theta <= 90`` degrees is a quadratic
rational Bezier segment whose middle weight is ``cos(theta / 2)`` (for a quarter
circle ``sqrt(2)/2`` exactly, never ``0.707``). :func:`circle` is the 9-point
circle of The NURBS Book, Ex. 7.2; :func:`arc` follows A7.1.

Parameters outside the domain raise ``ValueError``, as for
:class:`advgraphics.bspline.BSplineCurve`.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from advgraphics.bspline import BSplineCurve, _parameters, basis_functions
from advgraphics.knots import as_knot_vector, check_degree
from advgraphics.validation import as_finite_array, check_positive

__all__ = ["NURBSCurve", "arc", "circle", "rational_basis"]


def _weights(weights: Any, n: int) -> np.ndarray:
    w = as_finite_array(weights, "weights", ndim=1)
    if len(w) != n:
        raise ValueError(
            f"weight count must match the control points: {len(w)} weights, {n} points"
        )
    bad = np.flatnonzero(~(w > 0))
    if bad.size:
        raise ValueError(f"weights must be > 0; weights[{bad[0]}] = {w[bad[0]]}")
    # A subnormal weight makes sum_j N_{j,p}(u) w_j underflow to 0 (and C(u) = 0/0).
    tiny = np.flatnonzero(w < np.finfo(float).tiny)
    if tiny.size:
        raise ValueError(
            f"weights must be at least {np.finfo(float).tiny:.3g} (normal floats); "
            f"weights[{tiny[0]}] = {w[tiny[0]]}"
        )
    return w


def rational_basis(knots: Any, weights: Any, degree: Any, u: Any) -> np.ndarray:
    """The rational basis functions R_{i,p}(u) = N_{i,p}(u) w_i / sum_j N_{j,p}(u) w_j.

    Parameters
    ----------
    knots : array_like, shape (n + p + 1,)
    weights : array_like, shape (n,)
        Positive.
    degree : int
    u : float or array_like, shape (N,)
        Parameters in the domain ``[t_p, t_n]`` (outside it the denominator can
        vanish).

    Returns
    -------
    ndarray, shape (N, n) (shape (n,) for a scalar ``u``)
        Non-negative, summing to one on the domain (The NURBS Book, eq. 4.2).
    """
    p = check_degree(degree)
    t = as_knot_vector(knots, p)
    n = len(t) - p - 1
    w = _weights(weights, n)
    uu, scalar = _parameters(u)
    a, b = t[p], t[n]
    if n < p + 1:
        raise ValueError(f"degree {p} needs at least {p + 1} weights, got {n}")
    if not a < b:
        raise ValueError(f"the domain [t_p, t_n] = [{a}, {b}] has zero width")
    if uu.size and (uu.min() < a or uu.max() > b):
        bad = uu[(uu < a) | (uu > b)][0]
        raise ValueError(f"parameter u = {bad} outside the domain [{a}, {b}]")
    Nw = basis_functions(t, p, uu) * w
    R = Nw / Nw.sum(axis=1, keepdims=True)
    return R[0] if scalar else R


class NURBSCurve:
    """A NURBS curve ``C(u) = sum_i R_{i,p}(u) P_i`` on ``[t_p, t_n]``.

    Parameters
    ----------
    control_points : array_like, shape (n, dim)
        Euclidean control points ``P_i`` (finite).
    weights : array_like, shape (n,)
        ``w_i > 0``.
    knots : array_like, shape (n + p + 1,)
    degree : int

    Attributes
    ----------
    control_points : ndarray, shape (n, dim)
    weights : ndarray, shape (n,)
    knots : ndarray, shape (n + p + 1,)
    degree : int
    domain : (float, float)
    homogeneous : BSplineCurve
        ``C^w`` with control points ``(w_i P_i, w_i)``, shape (n, dim + 1).

    Notes
    -----
    All weights equal gives back the polynomial B-spline curve (the common
    factor cancels). Raising ``w_i`` pulls the curve towards ``P_i``.
    """

    def __init__(self, control_points: Any, weights: Any, knots: Any, degree: Any):
        p = check_degree(degree)
        P = np.array(as_finite_array(control_points, "control_points"), dtype=float)
        if P.ndim != 2 or P.shape[1] < 1:
            raise ValueError(f"control_points must have shape (n, dim), got {P.shape}")
        w = np.array(_weights(weights, P.shape[0]))
        with np.errstate(over="ignore"):
            wP = P * w[:, None]
        if not np.all(np.isfinite(wP)):
            raise ValueError("weights times control_points overflow: w_i P_i is too large")
        Pw = np.hstack([wP, w[:, None]])
        self.homogeneous = BSplineCurve(Pw, knots, p)  # validates knots and counts
        P.setflags(write=False)
        w.setflags(write=False)
        self.control_points = P
        self.weights = w
        self.knots = self.homogeneous.knots
        self.degree = p
        self.domain = self.homogeneous.domain

    def __repr__(self) -> str:
        n, dim = self.control_points.shape
        return f"NURBSCurve(degree={self.degree}, n_control={n}, dim={dim}, domain={self.domain})"

    @property
    def dim(self) -> int:
        """Dimension of the (Euclidean) control points."""
        return self.control_points.shape[1]

    def __call__(self, u: Any) -> np.ndarray:
        """Points ``C(u) = A(u) / W(u)``.

        Parameters
        ----------
        u : float or array_like, shape (N,)
            In the domain.

        Returns
        -------
        ndarray, shape (N, dim) (shape (dim,) for a scalar ``u``)
        """
        H = self.homogeneous(u)
        return H[..., :-1] / self._denominator(H)

    def _denominator(self, H: np.ndarray) -> np.ndarray:
        """W(u), the last homogeneous coordinate, checked to be > 0 as it is exactly."""
        W = H[..., -1:]
        if np.any(W <= 0):
            # The polynomial (power) form of C^w cancels when the weights span ~16 orders
            # of magnitude; W(u) >= min w_i > 0 in exact arithmetic.
            w = self.weights
            raise ValueError(
                "W(u) = sum_i N_i(u) w_i rounded to <= 0: the weights span too many orders "
                f"of magnitude (from {w.min():.3g} to {w.max():.3g}) for the polynomial form"
            )
        return W

    def tangent(self, u: Any) -> np.ndarray:
        """The derivative ``C'(u) = (A'(u) - W'(u) C(u)) / W(u)`` (The NURBS Book, eq. 4.8).

        Returns
        -------
        ndarray, shape (N, dim) (shape (dim,) for a scalar ``u``)
        """
        H = self.homogeneous(u)
        dH = self.homogeneous.derivative()(u)
        W = self._denominator(H)
        C = H[..., :-1] / W
        return (dH[..., :-1] - dH[..., -1:] * C) / W

    def de_boor(self, u: Any) -> list[np.ndarray]:
        """De Boor's triangle in homogeneous space, each point projected back (divided by w)."""
        return [level[:, :-1] / level[:, -1:] for level in self.homogeneous.de_boor(u)]

    def insert_knot(self, u: Any, times: Any = 1) -> NURBSCurve:
        """Knot insertion on ``C^w`` (The NURBS Book, A5.1): the same curve, more points.

        Returns
        -------
        NURBSCurve
            With ``times`` more control points and weights; the new weights are the
            last homogeneous coordinate, the new points ``w_i P_i / w_i``.
        """
        refined = self.homogeneous.insert_knot(u, times)
        Pw = refined.control_points
        w = Pw[:, -1]
        return NURBSCurve(Pw[:, :-1] / w[:, None], w, refined.knots, self.degree)


def _center(center: Any) -> np.ndarray:
    c = as_finite_array(center, "center", ndim=1)
    if c.shape != (2,):
        raise ValueError(f"center must be a 2D point (x, y), got shape {c.shape}")
    return c


def circle(center: Any = (0.0, 0.0), radius: Any = 1.0) -> NURBSCurve:
    """The exact full circle: quadratic NURBS with 9 control points (The NURBS Book, Ex. 7.2).

    Control points are the corners and edge midpoints of the square around the
    circle, starting at ``(cx + r, cy)`` and going counter-clockwise; weights
    ``1, sqrt(2)/2, 1, sqrt(2)/2, ...``; knots
    ``[0, 0, 0, 1/4, 1/4, 1/2, 1/2, 3/4, 3/4, 1, 1, 1]``. Every point is at
    distance ``radius`` from ``center`` up to rounding (~1e-16 relative).

    Parameters
    ----------
    center : (float, float)
    radius : float
        ``> 0``.

    Returns
    -------
    NURBSCurve
        Degree 2, domain ``(0, 1)``; ``u = 1/4`` is the top of the circle.
    """
    c = _center(center)
    r = check_positive(radius, "radius")
    square = np.array(
        [[1, 0], [1, 1], [0, 1], [-1, 1], [-1, 0], [-1, -1], [0, -1], [1, -1], [1, 0]], dtype=float
    )
    s = np.sqrt(2.0) / 2.0  # cos(45 degrees), the middle weight of a quarter arc
    weights = np.array([1, s, 1, s, 1, s, 1, s, 1])
    knots = np.array([0, 0, 0, 0.25, 0.25, 0.5, 0.5, 0.75, 0.75, 1, 1, 1])
    return NURBSCurve(c + r * square, weights, knots, 2)


def arc(center: Any, radius: Any, start: Any, sweep: Any) -> NURBSCurve:
    """An exact circular arc as a quadratic NURBS curve (The NURBS Book, A7.1).

    The arc is split into ``ceil(sweep / 90 degrees)`` equal pieces of angle
    ``d``; each is a rational quadratic Bezier segment with end weights 1 and
    middle weight ``cos(d / 2)``, its middle control point where the end
    tangents meet (at distance ``radius / cos(d / 2)`` from the centre).

    Parameters
    ----------
    center : (float, float)
    radius : float
        ``> 0``.
    start : float
        Start angle in radians.
    sweep : float
        Angle swept counter-clockwise, ``0 < sweep <= 2 pi``.

    Returns
    -------
    NURBSCurve
        Degree 2, ``2 * pieces + 1`` control points, domain ``(0, 1)``, knots of
        multiplicity 2 between pieces.
    """
    c = _center(center)
    r = check_positive(radius, "radius")
    start = float(as_finite_array(start, "start", ndim=0))
    sweep = float(as_finite_array(sweep, "sweep", ndim=0))
    if not 0 < sweep <= 2 * np.pi:
        raise ValueError(f"sweep must be in (0, 2 pi], got {sweep}")
    # A7.1's comparisons (no tolerance): up to 90 degrees per piece
    pieces = 1 if sweep <= np.pi / 2 else 2 if sweep <= np.pi else 3 if sweep <= 1.5 * np.pi else 4
    d = sweep / pieces
    # a quarter arc's middle weight is sqrt(2)/2 itself, not cos() of a rounded angle
    w_mid = np.sqrt(2.0) / 2.0 if d == np.pi / 2 else np.cos(d / 2)
    ends = start + d * np.arange(pieces + 1)
    mids = start + d * (np.arange(pieces) + 0.5)
    points = np.empty((2 * pieces + 1, 2))
    points[0::2] = c + r * np.column_stack([np.cos(ends), np.sin(ends)])
    points[1::2] = c + (r / w_mid) * np.column_stack([np.cos(mids), np.sin(mids)])
    weights = np.ones(2 * pieces + 1)
    weights[1::2] = w_mid
    inner = np.repeat(np.arange(1, pieces) / pieces, 2)
    knots = np.concatenate([[0, 0, 0], inner, [1, 1, 1]])
    return NURBSCurve(points, weights, knots, 2)
