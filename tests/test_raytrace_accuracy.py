"""advgraphics.raytrace.accuracy: exact-arithmetic measurements."""

from __future__ import annotations

import numpy as np
import pytest

from advgraphics.raytrace.accuracy import (
    discriminant_closest_approach,
    discriminant_exact,
    discriminant_textbook,
    position_error,
    relative_error,
)


def test_relative_error_exact_and_known():
    assert 0 < relative_error(0.1, "0.1") < 1.2e-16  # the double 0.1 is not 1/10
    assert relative_error(1.0, 2) == 0.5
    with pytest.raises(ValueError, match="non-zero"):
        relative_error(1.0, 0)


def test_position_error_counts_only_t():
    assert position_error([0, 0, 0], [1, 0, 0], 2.0, (2, 0, 0)) == 0.0
    assert position_error([0, 0, 0], [0, 3, 4], 1.0, (0, 0, 0)) == 5.0
    assert position_error([0, 0, 0], [1, 0, 0], np.inf, (2, 0, 0)) == np.inf
    with pytest.raises(ValueError, match="one ray"):
        position_error(np.zeros((2, 3)), np.ones((2, 3)), 1.0, (0, 0, 0))


def test_discriminants_agree_on_exact_cases_and_differ_far_away():
    E, D = [3.0, 0.5, 0.0], [-1.0, 0.0, 0.0]  # a = 1, l = 0.5: disc = 4 (1 - 0.25) = 3
    assert discriminant_textbook(E, D) == discriminant_closest_approach(E, D) == 3.0
    assert float(discriminant_exact(E, D)) == 3.0
    far = [1e6, 3e-4, 0.0]
    exact = discriminant_exact(far, D, 1e-3)
    assert relative_error(discriminant_closest_approach(far, D, 1e-3), exact) < 1e-12
    assert relative_error(discriminant_textbook(far, D, 1e-3), exact) > 1e-3
    many = discriminant_textbook(np.zeros((4, 3)) + E, np.zeros((4, 3)) + D)
    assert many.shape == (4,)


def test_discriminant_input_is_checked():
    with pytest.raises(ValueError, match="not parallel to the axis"):
        discriminant_closest_approach([1, 0, 0], [0, 0, 1])
    with pytest.raises(ValueError, match="radius must be > 0"):
        discriminant_textbook([1, 0, 0], [1, 0, 0], 0.0)
    with pytest.raises(ValueError, match="one ray"):
        discriminant_exact(np.zeros((2, 3)), np.ones((2, 3)))


def test_nan_and_bad_digits_are_rejected():
    with pytest.raises(ValueError, match="value is NaN"):
        relative_error(np.nan, 1)
    with pytest.raises(ValueError, match="exact must be finite"):
        relative_error(1.0, np.nan)
    assert relative_error(np.inf, 1) == np.inf
    for bad, error in ((0, ValueError), (2.5, TypeError)):
        with pytest.raises(error, match="digits must be"):
            relative_error(1.0, 1, digits=bad)
        with pytest.raises(error, match="digits must be"):
            discriminant_exact([3, 0.5, 0], [-1, 0, 0], digits=bad)
        with pytest.raises(error, match="digits must be"):
            position_error([3, 0, 0], [-1, 0, 0], 2.0, [1, 0, 0], digits=bad)
    with pytest.raises(ValueError, match="t is NaN"):
        position_error([3, 0, 0], [-1, 0, 0], np.nan, [1, 0, 0])
    with pytest.raises(ValueError, match="point must be finite"):
        position_error([3, 0, 0], [-1, 0, 0], 2.0, [1, np.nan, 0])
    with pytest.raises(ValueError, match=r"point must be three coordinates"):
        position_error([3, 0, 0], [-1, 0, 0], 2.0, [1, 0])


def test_discriminants_that_overflow_raise():
    E, D = [1e100, 1e100, 0], [1e100, -1e100, 0]
    with pytest.raises(ValueError, match="the textbook form b² - 4ac overflows a float for ray 0"):
        discriminant_textbook(E, D)
    with pytest.raises(ValueError, match=r"4a \(r - l\)\(r \+ l\) overflows a float for ray 0"):
        discriminant_closest_approach(E, D)
