"""advgraphics: the one shared library of *Advanced Graphics, worked*.

Every number and figure in the book is computed here. Modules, one concept each:

- :mod:`advgraphics.plotting` -- the book's figure style.

Conventions follow scipy and The NURBS Book: 0-based indices, degree ``p``,
``len(knots) == n_control + p + 1``. The lectures' N_{i,k} (1-based, order k)
is ``basis(knots, i - 1, k - 1, ...)`` here.
"""

__version__ = "0.1.0"
