"""The closed finite cylinder x² + y² = r², zmin ≤ z ≤ zmax, with both caps.

Two implementations of the same answer:

- :func:`intersect_cylinder_five_step` -- the exam's five-step algorithm, one ray at a
  time in plain Python, with the textbook quadratic formula. Deliberately
  straightforward: it is the reference the fast version is tested and timed against.
- :func:`intersect_cylinder` -- all rays at once with numpy, numerically careful
  (stable roots, a discriminant without cancellation) and organised so that no work
  is wasted: the closed cylinder is the intersection of the infinite solid cylinder
  (an interval of t from the quadratic) and the slab zmin ≤ z ≤ zmax (an interval of
  t from the two cap planes). The ray enters where the later of the two intervals
  starts and leaves where the earlier one ends, so the caps are never tested
  separately and a miss of either interval rejects the ray.

Both handle every fiddly case of the exam question: z_D = 0 (no cap candidates, no
division), a ray parallel to the axis (a = 0: only caps), a tangent ray (disc = 0 counts),
an origin inside (the exit point is the hit), candidates behind the origin or closer
than ``t_min`` (rejected), rays through the rim (non-strict comparisons; a tie goes to
the side) and the smallest valid t winning.
"""

from __future__ import annotations

import math
from typing import Any

import numpy as np

from advgraphics.raytrace.rays import COORDINATE_LIMIT, Hit, Part, as_rays, check_coordinate

__all__ = [
    "CHUNK",
    "check_cylinder",
    "cylinder_intervals",
    "intersect_cylinder",
    "intersect_cylinder_five_step",
]

#: Rays processed per numpy pass: small enough that the temporaries stay in the CPU
#: cache, large enough that numpy's per-call overhead is negligible.
CHUNK = 4096

# A cap plane is computed only when it is nearer than this along a unit direction;
# beyond it the plane counts as "at infinity" (±inf). Coordinates are at most 1e100,
# so no hit can be that far away, and the quotient can never overflow.
_FAR = 1e300


def check_cylinder(radius: Any, zmin: Any, zmax: Any, t_min: Any) -> tuple[float, ...]:
    """Validate the cylinder's parameters and ``t_min``; return them as floats.

    Raises
    ------
    ValueError
        If ``radius <= 0``, ``zmin > zmax``, ``t_min < 0``, or a value is not a finite
        number of magnitude at most :data:`~advgraphics.raytrace.rays.COORDINATE_LIMIT`
        (radius: between 1 / COORDINATE_LIMIT and COORDINATE_LIMIT).
    """
    r = check_coordinate(radius, "radius")
    if r <= 0:
        raise ValueError(f"radius must be > 0, got {radius!r}")
    if r < 1.0 / COORDINATE_LIMIT:
        raise ValueError(f"radius must be at least {1 / COORDINATE_LIMIT:g}, got {radius!r}")
    z0 = check_coordinate(zmin, "zmin")
    z1 = check_coordinate(zmax, "zmax")
    if z0 > z1:
        raise ValueError(f"zmin must be <= zmax, got zmin={zmin!r} > zmax={zmax!r}")
    tm = check_coordinate(t_min, "t_min")
    if tm < 0:
        raise ValueError(f"t_min must be >= 0 (rays start at t = 0), got {t_min!r}")
    return r, z0, z1, tm


def cylinder_intervals(ox, oy, oz, dx, dy, dz, r, zmin, zmax):
    """Entry and exit of unit-direction rays through the closed solid cylinder.

    The no-checks kernel of :func:`intersect_cylinder` (the caller validates and
    normalises): all arguments are 1-d float arrays of one length, ``(dx, dy, dz)`` unit.

    Returns
    -------
    t_in, t_out : ndarray, shape (n,)
        The line is inside the solid for ``t_in <= t <= t_out``; ``t_in > t_out`` (or
        both infinite) where it misses. Units of the unit direction.
    part_in, part_out : ndarray of int8, shape (n,)
        The :class:`Part` through which the line enters / leaves.
    vx, vy, half : ndarray, shape (n,)
        The line's closest approach (vx, vy) to the axis and the half chord in t: the
        side is crossed at (vx, vy) ∓ half (dx, dy), the radial directions of the
        normals at entry and exit (accurate even where the hit point itself is
        rounded, as for a thin cylinder seen from far away).

    Notes
    -----
    Infinite cylinder: substituting the ray gives a t² + 2β t + c = 0 with
    a = dx² + dy², β = dx ox + dy oy, c = ox² + oy² - r². The discriminant β² - ac
    cancels catastrophically for far origins and thin cylinders; it equals
    a (r - l)(r + l) with l the distance of the line from the axis at its closest
    approach v = o - (β/a) d, which has no cancellation (Pharr, Jakob & Humphreys,
    *Physically Based Rendering*, 4th ed., 6.3.2). The roots come from the stable pair
    q = -(β + sign(β) √disc), t = q/a and t = c/q (no subtraction of near-equal values).
    Slab: along z the ray enters the cap plane it meets first (zmin when going up) and
    leaves through the other one.
    """
    inf = np.inf
    # --- the infinite solid cylinder x² + y² <= r²: an interval [lo, hi] of t
    a = dx * dx + dy * dy
    beta = dx * ox + dy * oy
    c = ox * ox + oy * oy - r * r
    side = a > 0  # a = 0: the ray is parallel to the axis and never crosses the side
    a_safe = np.where(side, a, 1.0)
    f = beta / a_safe  # closest approach to the axis at t = -f
    vx = ox - f * dx
    vy = oy - f * dy
    l = np.sqrt(vx * vx + vy * vy)
    disc = a * (r - l) * (r + l)
    root = np.sqrt(np.maximum(disc, 0.0))  # disc < 0 lanes are misses, rejected below
    half = root / a_safe
    q = -(beta + np.copysign(root, beta))
    t_a = q / a_safe
    # q = 0 only for a double root at t = 0 (then t_a is that root) or a rejected lane.
    t_b = np.divide(c, q, out=t_a.copy(), where=q != 0)
    lo = np.where(side, np.minimum(t_a, t_b), -inf)
    hi = np.where(side, np.maximum(t_a, t_b), inf)
    misses_tube = np.where(side, disc < 0, c > 0)

    # --- the slab zmin <= z <= zmax: an interval [s_in, s_out] of t
    up = dz >= 0  # -0.0 counts as up; dz = 0 is handled by the _FAR test below
    n_in = np.where(up, zmin, zmax) - oz
    n_out = np.where(up, zmax, zmin) - oz
    adz = np.abs(dz)
    sdz = np.where(up, adz, -adz)  # dz with -0.0 turned into +0.0
    # A plane farther than _FAR (a parallel plane, dz = 0, included) is at ±inf: -inf if
    # the origin is already on the slab's side of it, +inf if the ray never gets there.
    s_in = np.where(np.where(up, n_in <= 0, n_in >= 0), -inf, inf)
    s_out = np.where(np.where(up, n_out >= 0, n_out <= 0), inf, -inf)
    reach = adz * _FAR
    np.divide(n_in, sdz, out=s_in, where=np.abs(n_in) < reach)
    np.divide(n_out, sdz, out=s_out, where=np.abs(n_out) < reach)

    # --- both at once: enter at the later start, leave at the earlier end
    t_in = np.maximum(lo, s_in)
    t_out = np.minimum(hi, s_out)
    t_in[misses_tube] = inf
    cap_in = np.where(up, np.int8(Part.BOTTOM), np.int8(Part.TOP))
    cap_out = np.where(up, np.int8(Part.TOP), np.int8(Part.BOTTOM))
    part_in = np.where(s_in > lo, cap_in, np.int8(Part.SIDE))  # a tie (rim) goes to the side
    part_out = np.where(s_out < hi, cap_out, np.int8(Part.SIDE))
    return t_in, t_out, part_in, part_out, vx, vy, half


def _intersect_chunk(E, D, r, zmin, zmax, t_min, t_out, n_out, p_out):
    ox, oy, oz = E[:, 0], E[:, 1], E[:, 2]
    length = np.sqrt(np.einsum("ij,ij->i", D, D))
    d = D / length[:, None]
    dx, dy, dz = d[:, 0], d[:, 1], d[:, 2]
    t_in, t_exit, part_in, part_exit, vx, vy, half = cylinder_intervals(
        ox, oy, oz, dx, dy, dz, r, zmin, zmax
    )
    crosses = t_in <= t_exit
    # Back to the caller's units of t (direction as given, not unit) before comparing.
    T_in = t_in / length
    T_exit = t_exit / length
    use_in = crosses & (T_in >= t_min)
    use_exit = crosses & ~use_in & (T_exit >= t_min)  # origin inside (or in front of t_min)
    found = use_in | use_exit
    t_out[:] = np.where(use_in, T_in, np.where(use_exit, T_exit, np.inf))
    part = np.where(use_in, part_in, np.where(use_exit, part_exit, np.int8(Part.MISS)))
    p_out[:] = part
    # Outward normal: radial on the side, ∓z on the caps. The side point in the xy-plane
    # is (vx, vy) ∓ half (dx, dy) (entry / exit), of length r: never zero.
    h = np.where(use_in, -half, half)
    nx = vx + h * dx
    ny = vy + h * dy
    on_side = part == Part.SIDE
    rho = np.where(on_side, np.hypot(nx, ny), 1.0)
    n_out[:, 0] = np.where(on_side, nx / rho, 0.0)
    n_out[:, 1] = np.where(on_side, ny / rho, 0.0)
    n_out[:, 2] = np.where(part == Part.TOP, 1.0, np.where(part == Part.BOTTOM, -1.0, 0.0))
    n_out[~found] = 0.0


def intersect_cylinder(
    origins: Any,
    directions: Any,
    radius: float = 1.0,
    zmin: float = 0.0,
    zmax: float = 1.0,
    t_min: float = 0.0,
) -> Hit:
    """Nearest intersection of rays with the closed cylinder x² + y² = r², zmin ≤ z ≤ zmax.

    The cylinder is closed by the caps z = zmin and z = zmax (discs of radius r); its
    axis is the z-axis. For another axis or position see
    :func:`advgraphics.raytrace.transform.intersect_cylinder_between`.

    Parameters
    ----------
    origins : array_like, shape (3,) or (..., 3)
        Ray origins E.
    directions : array_like, shape (3,) or (..., 3)
        Ray directions D, any non-zero length; leading shape equal to that of
        ``origins`` or broadcastable with it.
    radius : float
        r > 0.
    zmin, zmax : float
        Cap heights, zmin <= zmax (equal: a flat disc with a rim of height zero).
    t_min : float
        Smallest accepted t, >= 0. A small positive value stops secondary rays from
        hitting the surface they start on ("shadow acne").

    Returns
    -------
    Hit
        ``t`` (``np.inf`` for a miss; hit point E + tD), unit outward ``normal`` and
        ``part`` (:class:`Part`). For one ray ``t`` is a float and ``part`` a ``Part``.

    Raises
    ------
    ValueError
        For a zero-length direction, NaN or inf in a ray, ``radius <= 0``,
        ``zmin > zmax``, ``t_min < 0``, shapes that are not 3-vectors or do not match.

    Notes
    -----
    The hit is the smallest t >= t_min where P(t) lies on the surface: the entry into
    the solid if that is at or after ``t_min``, else the exit (an origin inside the
    cylinder sees the inside of the wall or cap it leaves through). See
    :func:`cylinder_intervals` for the numerics. Computed for all rays at once, in
    chunks of :data:`CHUNK`; no Python loop per ray.

    References
    ----------
    Exam algorithm: Cambridge Advanced Graphics, Paper 9 Question 6 (d). Stable
    intersection: Pharr, Jakob & Humphreys, *Physically Based Rendering*, 4th ed., 6.3.
    """
    r, z0, z1, tm = check_cylinder(radius, zmin, zmax, t_min)
    E, D, shape = as_rays(origins, directions)
    n = len(E)
    t = np.empty(n)
    normal = np.empty((n, 3))
    part = np.empty(n, dtype=np.int8)
    for s in range(0, n, CHUNK):
        e = slice(s, s + CHUNK)
        _intersect_chunk(E[e], D[e], r, z0, z1, tm, t[e], normal[e], part[e])
    if shape == ():
        return Hit(float(t[0]), normal[0], Part(int(part[0])))
    return Hit(t.reshape(shape), normal.reshape((*shape, 3)), part.reshape(shape))


def intersect_cylinder_five_step(
    E: Any,
    D: Any,
    radius: float = 1.0,
    zmin: float = 0.0,
    zmax: float = 1.0,
    t_min: float = 0.0,
) -> Hit:
    """One ray against the closed cylinder by the exam's five steps, as stated.

    The straightforward reference for :func:`intersect_cylinder` (which tests and the
    benchmark compare against): plain Python floats, the textbook root
    (-b ± √(b² - 4ac)) / 2a, every candidate t1..t4 computed and checked.

    1. Substitute the ray into x² + y² = r²: a t² + b t + c = 0 with a = x_D² + y_D²,
       b = 2(x_E x_D + y_E y_D), c = x_E² + y_E² - r². Real roots t1 <= t2 if
       a ≠ 0 and b² - 4ac >= 0 (a = 0: the ray is parallel to the axis, no roots).
    2. Keep t_i (i = 1, 2) if zmin <= z_E + t_i z_D <= zmax.
    3. If z_D ≠ 0: t3 = (zmin - z_E)/z_D, t4 = (zmax - z_E)/z_D; keep t_i (i = 3, 4) if
       (x_E + t_i x_D)² + (y_E + t_i y_D)² <= r².
    4. Reject the t_i < t_min (t_min = 0: behind the origin).
    5. The smallest remaining t_i is the hit (the first listed on a tie: the side before
       a cap, the cap the ray meets first before the other); none: a miss.

    Parameters
    ----------
    E, D : array_like, shape (3,)
        One ray; D non-zero.
    radius, zmin, zmax, t_min : float
        As for :func:`intersect_cylinder`.

    Returns
    -------
    Hit
        With ``t`` a float, ``normal`` shape (3,), ``part`` a :class:`Part`.

    Notes
    -----
    Exact in exact arithmetic; in floating point the textbook root and b² - 4ac lose
    digits for far origins, thin cylinders and origins near the surface (see the
    numerics chapter). Cambridge Advanced Graphics, Paper 9 Question 6 (d).
    """
    r, z0, z1, tm = check_cylinder(radius, zmin, zmax, t_min)
    E_, D_, shape = as_rays(E, D)
    if shape != ():
        raise ValueError(f"the five-step version takes one ray, shape (3,), got {shape} rays")
    xE, yE, zE = (float(v) for v in E_[0])
    xD, yD, zD = (float(v) for v in D_[0])
    candidates: list[tuple[float, Part]] = []
    # (1) the infinite cylinder
    a = xD * xD + yD * yD
    b = 2.0 * (xE * xD + yE * yD)
    c = xE * xE + yE * yE - r * r
    if a != 0.0:
        disc = b * b - 4.0 * a * c
        if disc >= 0.0:
            s = math.sqrt(disc)
            for ti in ((-b - s) / (2.0 * a), (-b + s) / (2.0 * a)):
                # (2) on the finite cylinder?
                if z0 <= zE + ti * zD <= z1:
                    candidates.append((ti, Part.SIDE))
    # (3) the caps
    if zD != 0.0:
        caps = ((z0, Part.BOTTOM), (z1, Part.TOP))
        for z_cap, cap in caps if zD > 0 else caps[::-1]:  # the one met first listed first
            ti = (z_cap - zE) / zD
            x, y = xE + ti * xD, yE + ti * yD
            if x * x + y * y <= r * r:
                candidates.append((ti, cap))
    # (4) in front of the origin (and of t_min)
    candidates = [(ti, part) for ti, part in candidates if ti >= tm]
    # (5) the nearest
    if not candidates:
        return Hit(math.inf, np.zeros(3), Part.MISS)
    ti, part = min(candidates, key=lambda tp: tp[0])
    if part == Part.SIDE:
        x, y = xE + ti * xD, yE + ti * yD
        rho = math.hypot(x, y)
        normal = np.array([x / rho, y / rho, 0.0])
    else:
        normal = np.array([0.0, 0.0, 1.0 if part == Part.TOP else -1.0])
    return Hit(ti, normal, part)
