"""Substituting the ray into implicit surfaces with sympy: the quadratic's coefficients.

A ray P(t) = E + tD meets the implicit surface F(x, y, z) = 0 where F(E + tD) = 0, an
equation in t alone. For the quadrics of the chapter (sphere, infinite cylinder, cone)
it is a quadratic a t² + b t + c = 0; for a plane it is linear (a = 0). This module does
the substitution and the collecting, so the pages show derived, not typed, formulas.
"""

from __future__ import annotations

import numbers

import sympy as sp

__all__ = [
    "SURFACES",
    "D",
    "E",
    "cylinder_discriminant_identity",
    "discriminant",
    "quadratic_coefficients",
    "ray_point",
    "substitute_ray",
    "t",
    "x",
    "y",
    "z",
]

t = sp.Symbol("t", real=True)
x, y, z = sp.symbols("x y z", real=True)
#: Components of the origin E and the direction D.
E = sp.Matrix(sp.symbols("x_E y_E z_E", real=True))
D = sp.Matrix(sp.symbols("x_D y_D z_D", real=True))
r = sp.Symbol("r", positive=True)
k = sp.Symbol("k", positive=True)  # the cone's slope: radius k z at height z
n = sp.Matrix(sp.symbols("n_x n_y n_z", real=True))
h = sp.Symbol("h", real=True)  # the plane n·P = h

#: Implicit equations F(x, y, z) = 0 of the surfaces in canonical position.
SURFACES: dict[str, sp.Expr] = {
    "sphere": x**2 + y**2 + z**2 - r**2,
    "infinite cylinder": x**2 + y**2 - r**2,
    "cone": x**2 + y**2 - (k * z) ** 2,
    "plane": n[0] * x + n[1] * y + n[2] * z - h,
}


def ray_point() -> sp.Matrix:
    """P(t) = E + tD as a sympy column vector."""
    return E + t * D


def substitute_ray(implicit: sp.Expr) -> sp.Expr:
    """F(E + tD): the implicit equation along the ray, an expression in t."""
    P = ray_point()
    return implicit.subs({x: P[0], y: P[1], z: P[2]}, simultaneous=True)


def quadratic_coefficients(implicit: sp.Expr) -> tuple[sp.Expr, sp.Expr, sp.Expr]:
    """(a, b, c) with F(E + tD) = a t² + b t + c; a = 0 for a plane.

    Raises
    ------
    TypeError
        If ``implicit`` is not a sympy expression (or a number).
    ValueError
        If F(E + tD) is not a polynomial of degree at most 2 in t.
    """
    if isinstance(implicit, numbers.Number) and not isinstance(implicit, bool):
        implicit = sp.sympify(implicit)
    if not isinstance(implicit, sp.Expr):
        raise TypeError(f"implicit must be a sympy expression in x, y, z, got {implicit!r}")
    try:
        poly = sp.Poly(sp.expand(substitute_ray(implicit)), t)
    except sp.PolynomialError:
        raise ValueError(
            f"the surface is not a quadric: F(E + tD) is not a polynomial in t ({implicit})"
        ) from None
    if poly.degree() > 2:
        raise ValueError(f"the surface is not a quadric: degree {poly.degree()} in t")
    coeffs = [sp.factor(cf) for cf in poly.all_coeffs()]
    a, b, c = [sp.Integer(0)] * (3 - len(coeffs)) + coeffs
    return a, b, c


def discriminant(a: sp.Expr, b: sp.Expr, c: sp.Expr) -> sp.Expr:
    """b² - 4ac, expanded."""
    return sp.expand(b**2 - 4 * a * c)


def cylinder_discriminant_identity() -> tuple[sp.Expr, sp.Expr, bool]:
    """The cylinder's discriminant without cancellation (Lagrange's identity).

    Returns
    -------
    textbook, stable, equal
        b² - 4ac from the substitution; 4 (r² (x_D² + y_D²) - (x_E y_D - y_E x_D)²);
        and whether sympy finds them identical. The second form needs no difference of
        the large terms b² and 4ac: (x_E y_D - y_E x_D)² / (x_D² + y_D²) is the squared
        distance of the line from the axis.
    """
    a, b, c = quadratic_coefficients(SURFACES["infinite cylinder"])
    textbook = discriminant(a, b, c)
    cross = E[0] * D[1] - E[1] * D[0]
    stable = 4 * (r**2 * (D[0] ** 2 + D[1] ** 2) - cross**2)
    return textbook, stable, sp.expand(textbook - stable) == 0
