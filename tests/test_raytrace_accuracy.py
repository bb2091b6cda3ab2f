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
