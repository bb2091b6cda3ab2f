"""Measuring floating-point results against exact arithmetic (mpmath), for the numerics chapter.

Every float is a rational number, so a float computation can be compared with the exact
answer *for the same float inputs*: these helpers evaluate in ``digits``-digit arithmetic
(60 by default, far beyond the 16 of a double). The discriminant of the ray and the
infinite cylinder is given in its two float forms and exactly.
"""

from __future__ import annotations

from typing import Any

import mpmath
import numpy as np

from advgraphics.raytrace.rays import as_rays, check_radius

__all__ = [
    "discriminant_closest_approach",
    "discriminant_exact",
    "discriminant_textbook",
    "position_error",
    "relative_error",
]


def relative_error(value: Any, exact: Any, *, digits: int = 60) -> float:
    """|value - exact| / |exact|, evaluated with ``digits`` digits (``exact`` non-zero).

    ``exact`` may be an mpmath number, an int, or a decimal string such as ``"0.1"``
    (read at ``digits`` digits, so not rounded to a double first).
    """
    with mpmath.workdps(digits):
        exact = mpmath.mpf(exact)
        if exact == 0:
            raise ValueError("exact must be non-zero for a relative error")
        return float(abs((mpmath.mpf(float(value)) - exact) / exact))


def position_error(E: Any, D: Any, t: float, point: Any, *, digits: int = 60) -> float:
    """|E + tD - point| for one ray, with E + tD evaluated exactly (only t's error counts).

    ``np.inf`` for ``t = inf`` (a miss where the exact answer hits).
    """
    if not np.isfinite(t):
        return float("inf")
    E_, D_, shape = as_rays(E, D)
    if shape != ():
        raise ValueError("position_error takes one ray, shape (3,)")
    with mpmath.workdps(digits):
        tt = mpmath.mpf(float(t))
        P = [
            mpmath.mpf(float(e)) + tt * mpmath.mpf(float(d))
            for e, d in zip(E_[0], D_[0], strict=True)
        ]
        q = [mpmath.mpf(v) for v in point]
        return float(mpmath.sqrt(sum((p - v) ** 2 for p, v in zip(P, q, strict=True))))


def _xy(E: Any, D: Any, radius: Any) -> tuple[np.ndarray, ...]:
    E_, D_, shape = as_rays(E, D)
    r = check_radius(radius)
    return E_[:, 0], E_[:, 1], D_[:, 0], D_[:, 1], r, shape


def discriminant_textbook(E: Any, D: Any, radius: float = 1.0) -> np.ndarray:
    """b² - 4ac of the ray and x² + y² = r², as the exam computes it (shape (...))."""
    xE, yE, xD, yD, r, shape = _xy(E, D, radius)
    a = xD * xD + yD * yD
    b = 2 * (xE * xD + yE * yD)
    c = xE * xE + yE * yE - r * r
    return (b * b - 4 * a * c).reshape(shape)


def discriminant_closest_approach(E: Any, D: Any, radius: float = 1.0) -> np.ndarray:
    """The same number as 4a (r - l)(r + l), l = |x_E y_D - y_E x_D| / √a (a > 0)."""
    xE, yE, xD, yD, r, shape = _xy(E, D, radius)
    a = xD * xD + yD * yD
    if np.any(a == 0):
        raise ValueError(
            "the closest-approach form needs x_D² + y_D² > 0 (not parallel to the axis)"
        )
    l = np.abs(xE * yD - yE * xD) / np.sqrt(a)
    return (4 * a * (r - l) * (r + l)).reshape(shape)


def discriminant_exact(E: Any, D: Any, radius: float = 1.0, *, digits: int = 60) -> Any:
    """b² - 4ac for one ray in ``digits``-digit arithmetic on the exact float inputs."""
    xE, yE, xD, yD, r, shape = _xy(E, D, radius)
    if shape != ():
        raise ValueError("discriminant_exact takes one ray, shape (3,)")
    with mpmath.workdps(digits):
        xe, ye, xd, yd, rr = (
            mpmath.mpf(float(v[0] if np.ndim(v) else v)) for v in (xE, yE, xD, yD, r)
        )
        return 4 * (rr**2 * (xd**2 + yd**2) - (xe * yd - ye * xd) ** 2)
