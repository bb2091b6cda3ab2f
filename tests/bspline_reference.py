"""Slow, independent references for the B-spline tests (not part of the library).

The Cox–de Boor recursion written literally, one parameter at a time, in exact
rational arithmetic: no span search, no per-span polynomials, no vectorisation.
"""

from __future__ import annotations

from fractions import Fraction

from hypothesis import strategies as st


def cox_de_boor_reference(knots, i, p, u, *, closed_end=False):
    """N_{i,p}(u) by the textbook recursion (0/0 = 0), exact when inputs are rationals.

    ``closed_end=True`` places ``u == t_n`` in the last non-empty span of the
    domain [t_p, t_n] (the library's convention), by evaluating the limit from
    the left as a one-sided degree-0 indicator.
    """
    t = [Fraction(k) for k in knots]
    u = Fraction(u)
    n = len(t) - p - 1
    last = None
    if closed_end and t[p] < t[n] and u == t[n]:
        last = max(j for j in range(len(t) - 1) if t[j] < t[n])

    def N(j, d):
        if d == 0:
            if last is not None:
                return Fraction(1 if j == last else 0)
            return Fraction(1 if t[j] <= u < t[j + 1] else 0)
        out = Fraction(0)
        den = t[j + d] - t[j]
        if den != 0:
            out += (u - t[j]) / den * N(j, d - 1)
        den = t[j + d + 1] - t[j + 1]
        if den != 0:
            out += (t[j + d + 1] - u) / den * N(j + 1, d - 1)
        return out

    return N(i, p)


@st.composite
def knot_vectors(draw, max_degree=4, max_distinct=6, clamped=False, inner_multiplicity=None):
    """(knots as a list of Fractions, degree), valid for the library.

    Distinct values with random gaps (rationals: a common denominator is drawn),
    each of multiplicity 1..p+1 (interior ones at most ``inner_multiplicity``,
    default p + 1). ``clamped=True`` gives both end values multiplicity p + 1.
    At least one basis function; with ``clamped`` the domain is non-empty.
    """
    p = draw(st.integers(0, max_degree))
    inner_max = p + 1 if inner_multiplicity is None else inner_multiplicity(p)
    k = draw(st.integers(2, max_distinct))
    gaps = draw(st.lists(st.integers(1, 3), min_size=k - 1, max_size=k - 1))
    den = draw(st.sampled_from([1, 1, 2, 3, 7]))
    values = [Fraction(0)]
    for g in gaps:
        values.append(values[-1] + Fraction(g, den))
    mults = draw(st.lists(st.integers(1, max(1, inner_max)), min_size=k, max_size=k))
    if clamped:
        mults[0] = mults[-1] = p + 1
    knots = [v for v, m in zip(values, mults, strict=True) for _ in range(m)]
    if len(knots) < p + 2:  # pad on the right with simple knots to have one basis function
        last = knots[-1]
        knots += [last + j + 1 for j in range(p + 2 - len(knots))]
    return knots, p
