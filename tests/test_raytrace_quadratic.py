"""advgraphics.raytrace.quadratic: textbook and stable roots against exact arithmetic."""

from __future__ import annotations

from fractions import Fraction

import mpmath
import numpy as np
import pytest

from advgraphics.raytrace.quadratic import roots_stable, roots_textbook


def exact_roots(a, b, c):
    with mpmath.workdps(50):
        a, b, c = (mpmath.mpf(float(v)) for v in (a, b, c))
        s = mpmath.sqrt(b * b - 4 * a * c)
        return sorted([(-b - s) / (2 * a), (-b + s) / (2 * a)])


@pytest.mark.parametrize("roots", [roots_textbook, roots_stable])
def test_exact_cases(roots):
    t1, t2 = roots(1.0, -3.0, 2.0)  # (t - 1)(t - 2)
    assert (t1, t2) == (1.0, 2.0)
    t1, t2 = roots(1.0, 0.0, 0.0)  # double root 0: q = 0, no division
    assert (t1, t2) == (0.0, 0.0)
    t1, t2 = roots(2.0, 4.0, 2.0)  # double root -1: disc = 0
    assert (t1, t2) == (-1.0, -1.0)


def test_stable_roots_keep_the_small_root():
    """Near-surface: c tiny. The textbook small root loses digits, the stable one doesn't."""
    a, b = 1.0, -2.0
    for c, digits_lost in [(1e-4, 3), (1e-8, 7), (1e-12, 11)]:
        exact_small = exact_roots(a, b, c)[0]

        def rel(t, exact_small=exact_small):
            return float(abs((mpmath.mpf(float(t)) - exact_small) / exact_small))

        assert rel(roots_stable(a, b, c)[0]) < 2.3e-16
        # b² / 4ac = 1 / c: about log10(1/c) digits of b² cancel, and the root shows it
        assert rel(roots_textbook(a, b, c)[0]) > 10.0 ** (digits_lost - 16)
    # at c = 1e-17 the textbook root is 0: every digit lost
    assert roots_textbook(a, b, 1e-17)[0] == 0 and roots_stable(a, b, 1e-17)[0] > 0


def test_random_agreement_with_fractions():
    rng = np.random.default_rng(2)
    for _ in range(200):
        t1, t2 = sorted(rng.normal(size=2) * 10 ** rng.uniform(-3, 3, 2))
        a = rng.uniform(0.5, 2)
        b, c = -a * (t1 + t2), a * t1 * t2
        s1, s2 = roots_stable(a, b, c)
        exact = exact_roots(a, b, c)
        assert abs(s1 - float(exact[0])) <= 1e-14 * abs(float(exact[0])) + 1e-300
        assert abs(s2 - float(exact[1])) <= 1e-14 * abs(float(exact[1])) + 1e-300
    assert Fraction(roots_stable(1.0, -5.0, 6.0)[1]) == 3


@pytest.mark.parametrize("roots", [roots_textbook, roots_stable])
def test_bad_coefficients(roots):
    with pytest.raises(ValueError, match="a must be non-zero"):
        roots(0.0, 1.0, 1.0)
    with pytest.raises(ValueError, match="no real roots"):
        roots(1.0, 0.0, 1.0)
    with pytest.raises(ValueError, match="b contains NaN"):
        roots(1.0, np.nan, 1.0)
    with pytest.raises(ValueError, match="do not match"):
        roots([1.0, 1.0], [1.0, 2.0, 3.0], 0.0)


@pytest.mark.parametrize("roots", [roots_textbook, roots_stable])
def test_overflow_raises_instead_of_warning(roots):
    with pytest.raises(ValueError, match="b² - 4ac overflows a float"):
        roots(1, 1e200, 1)
    with pytest.raises(ValueError, match="b² - 4ac overflows a float"):
        roots(1e300, 1e300, -1e300)
    with pytest.raises(ValueError, match="a root overflows a float"):
        roots(5e-324, 1, 0)
