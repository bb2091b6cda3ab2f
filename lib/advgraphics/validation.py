"""Input validation shared by every module: checked once, at the boundary.

Each function raises :class:`ValueError` (or :class:`TypeError` for a value of the
wrong kind) with a message that names the argument and the problem, so that bad
input never travels on into an ``IndexError``, a ``ZeroDivisionError``, a
floating-point warning or a silent NaN deep inside an algorithm.
"""

from __future__ import annotations

import numbers
from typing import Any

import numpy as np

__all__ = [
    "NotAnIntegerError",
    "as_finite_array",
    "as_number",
    "as_points",
    "check_count",
    "check_positive",
]


class NotAnIntegerError(TypeError, ValueError):
    """A count (degree, levels, index) that is not an integer.

    It is both: a value of the wrong kind (``TypeError``, as scipy and The NURBS Book's
    conventions want for a degree of 2.5) and a bad value for the argument
    (``ValueError``, which is what a caller catching bad input expects).
    """


def as_finite_array(value: Any, name: str, *, ndim: int | None = None) -> np.ndarray:
    """``value`` as a float array with no NaN or inf.

    Parameters
    ----------
    value : array_like
        Anything ``np.asarray(value, dtype=float)`` accepts.
    name : str
        The argument's name, used in error messages.
    ndim : int, optional
        Required number of dimensions.

    Returns
    -------
    ndarray of float64

    Raises
    ------
    ValueError
        If ``value`` is not numeric, has the wrong number of dimensions, or holds
        NaN or inf.
    """
    if value is None:  # np.asarray(None, dtype=float) is NaN, which would mislead
        raise ValueError(f"{name} must be an array of numbers, got None")
    try:
        arr = np.asarray(value, dtype=float)
    except (TypeError, ValueError) as exc:
        raise ValueError(f"{name} must be an array of numbers ({exc})") from None
    if ndim is not None and arr.ndim != ndim:
        raise ValueError(f"{name} must be {ndim}-dimensional, got shape {arr.shape}")
    if not np.all(np.isfinite(arr)):
        bad = "NaN" if np.any(np.isnan(arr)) else "inf"
        raise ValueError(f"{name} contains {bad}; every value must be finite")
    return arr


def as_points(value: Any, name: str = "points", *, dims: tuple[int, ...] = (2, 3)) -> np.ndarray:
    """``value`` as an (n, dim) float array of finite points, dim in ``dims``.

    Raises
    ------
    ValueError
        If the shape is not (n, dim) with dim in ``dims``, or a value is not finite.
    """
    arr = as_finite_array(value, name)
    if arr.ndim != 2 or arr.shape[1] not in dims:
        wanted = " or ".join(f"(n, {d})" for d in dims)
        raise ValueError(f"{name} must have shape {wanted}, got {arr.shape}")
    return arr


def check_count(value: Any, name: str, *, minimum: int = 0) -> int:
    """``value`` as an int ``>= minimum`` (levels, degrees, multiplicities).

    Raises
    ------
    NotAnIntegerError
        (a ``TypeError`` and a ``ValueError``) if ``value`` is not an integer
        (``True``/``False`` and ``2.0`` included).
    ValueError
        If ``value < minimum``.
    """
    if isinstance(value, bool) or not isinstance(value, numbers.Integral):
        raise NotAnIntegerError(f"{name} must be an integer, got {value!r}")
    if value < minimum:
        raise ValueError(f"{name} must be at least {minimum}, got {value}")
    return int(value)


def as_number(value: Any, name: str) -> float:
    """``value`` as a float, refusing what ``float`` takes but is not a number here.

    Raises
    ------
    ValueError
        If ``value`` is a string (``"1"``), bytes, a bool, or anything ``float`` cannot
        convert. NaN and inf pass: the caller decides whether they are allowed.
    """
    if isinstance(value, str | bytes | bool | np.bool_):
        raise ValueError(f"{name} must be a number, got {value!r}")
    try:
        return float(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a number, got {value!r}") from None


def check_positive(value: Any, name: str) -> float:
    """``value`` as a finite float ``> 0`` (radii, weights taken one at a time).

    Raises
    ------
    ValueError
        If ``value`` is not a finite number greater than zero (a string such as
        ``"1"`` and ``True`` are not numbers here, even though ``float`` takes them).
    """
    x = as_number(value, name)
    if not np.isfinite(x) or x <= 0:
        raise ValueError(f"{name} must be a finite number > 0, got {value!r}")
    return x
