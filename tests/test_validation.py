"""advgraphics.validation: the shared boundary checks."""

import numpy as np
import pytest

from advgraphics.validation import (
    as_finite_array,
    as_number,
    as_points,
    check_count,
    check_positive,
)


def test_as_finite_array_accepts_numbers():
    np.testing.assert_array_equal(as_finite_array([1, 2], "x"), [1.0, 2.0])


@pytest.mark.parametrize(
    "value, message",
    [([1, np.nan], "x contains NaN"), ([np.inf], "x contains inf"), (["a"], "array of numbers")],
)
def test_as_finite_array_rejects(value, message):
    with pytest.raises(ValueError, match=message):
        as_finite_array(value, "x")


def test_as_finite_array_ndim():
    with pytest.raises(ValueError, match="must be 1-dimensional, got shape"):
        as_finite_array([[1.0]], "knots", ndim=1)


def test_as_points_shape():
    assert as_points([[0, 1], [2, 3]]).shape == (2, 2)
    with pytest.raises(ValueError, match=r"points must have shape \(n, 2\) or \(n, 3\)"):
        as_points([1, 2, 3])
    with pytest.raises(ValueError, match=r"\(n, 3\), got \(2, 2\)"):
        as_points([[0, 1], [2, 3]], dims=(3,))


def test_check_count():
    assert check_count(3, "levels") == 3
    assert check_count(np.int64(2), "levels") == 2
    with pytest.raises(ValueError, match="levels must be at least 0, got -1"):
        check_count(-1, "levels")
    for bad in (1.5, 2.0, True, "2"):
        with pytest.raises(TypeError, match="levels must be an integer"):
            check_count(bad, "levels")
        # a wrong kind of count is also a bad value: callers catching ValueError see it too
        with pytest.raises(ValueError, match="levels must be an integer"):
            check_count(bad, "levels")


def test_check_positive():
    assert check_positive(2, "radius") == 2.0
    for bad in (0, -1, np.nan, np.inf, "x", None):
        with pytest.raises(ValueError, match="radius must be"):
            check_positive(bad, "radius")


def test_check_positive_rejects_strings_and_bools():
    # float("1") and float(True) succeed; neither is a radius
    for bad in ("1", b"1", True, np.bool_(True)):
        with pytest.raises(ValueError, match="radius must be a number"):
            check_positive(bad, "radius")


def test_as_finite_array_names_none():
    # np.asarray(None, dtype=float) is NaN: the message must not claim a NaN was given
    with pytest.raises(ValueError, match="x must be an array of numbers, got None"):
        as_finite_array(None, "x")


def test_as_number():
    assert as_number(2, "x") == 2.0
    assert np.isnan(as_number(np.nan, "x"))  # finiteness is the caller's decision
    for bad in ("1", b"1", True, np.bool_(False), None, [1.0]):
        with pytest.raises(ValueError, match="x must be a number"):
            as_number(bad, "x")
