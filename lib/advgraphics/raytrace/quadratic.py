"""Real roots of a t² + b t + c = 0: the textbook formula and the stable one.

The textbook formula t = (-b ± √(b² - 4ac)) / 2a subtracts nearly equal numbers in one
of its two roots whenever |4ac| << b²: for a ray that starts near a surface, the root
for that surface (the small one) loses about log10(b² / |4ac|) / 2 digits, sometimes
all of them. The stable pair q = -(b + sign(b) √disc) / 2, t = q / a and t = c / q
(Press et al., *Numerical Recipes*, 5.6; Goldberg 1991) only ever adds numbers of one
sign. Neither helps with the discriminant itself, whose cancellation for far origins
is removed geometrically (see :mod:`advgraphics.raytrace.cylinder`).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from advgraphics.validation import as_finite_array

__all__ = ["roots_stable", "roots_textbook"]


def _coefficients(a: Any, b: Any, c: Any) -> tuple[np.ndarray, ...]:
    a = as_finite_array(a, "a")
    b = as_finite_array(b, "b")
    c = as_finite_array(c, "c")
    try:
        a, b, c = np.broadcast_arrays(a, b, c)
    except ValueError:
        raise ValueError(
            f"a, b, c of shapes {a.shape}, {b.shape}, {c.shape} do not match"
        ) from None
    if np.any(a == 0):
        raise ValueError("a must be non-zero (a = 0 is a linear equation, not a quadratic)")
    with np.errstate(over="ignore", invalid="ignore"):
        disc = b * b - 4 * a * c
    if not np.all(np.isfinite(disc)):
        raise ValueError("b² - 4ac overflows a float for these coefficients")
    if np.any(disc < 0):
        raise ValueError("b² - 4ac < 0: no real roots")
    return a, b, c, disc


def roots_textbook(a: Any, b: Any, c: Any) -> tuple[np.ndarray, np.ndarray]:
    """(t1, t2) = ((-b - √disc) / 2a, (-b + √disc) / 2a), disc = b² - 4ac.

    Parameters
    ----------
    a, b, c : array_like, broadcastable
        Coefficients, a ≠ 0 and b² - 4ac >= 0.

    Raises
    ------
    ValueError
        If a = 0, the discriminant is negative, a value is not finite, or b² - 4ac
        or a root overflows.
    """
    a, b, _, disc = _coefficients(a, b, c)
    s = np.sqrt(disc)
    with np.errstate(over="ignore"):
        roots = (-b - s) / (2 * a), (-b + s) / (2 * a)
    return _finite_roots(roots)


def _finite_roots(roots: tuple[np.ndarray, np.ndarray]) -> tuple[np.ndarray, np.ndarray]:
    if not (np.all(np.isfinite(roots[0])) and np.all(np.isfinite(roots[1]))):
        raise ValueError("a root overflows a float (|root| > 1.8e308; a is too small)")
    return roots


def roots_stable(a: Any, b: Any, c: Any) -> tuple[np.ndarray, np.ndarray]:
    """The same roots, (smaller, larger), from q = -(b + sign(b) √disc) / 2: q / a and c / q.

    Raises
    ------
    ValueError
        As for :func:`roots_textbook`.
    """
    a, b, c, disc = _coefficients(a, b, c)
    q = -(b + np.copysign(np.sqrt(disc), b)) / 2
    with np.errstate(over="ignore"):
        r1 = q / a
        # q = 0 only if b = 0 and disc = 0, hence c = 0: the double root 0, which r1 holds
        r2 = np.divide(c, q, out=np.array(r1, dtype=float), where=q != 0)
    return _finite_roots((np.minimum(r1, r2), np.maximum(r1, r2)))
