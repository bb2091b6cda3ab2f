"""Loop subdivision of triangle meshes, and its limit positions.

Every edge gets a new *edge point* and every vertex moves; each triangle becomes four
(Loop 1987):

- edge point of an interior edge (a, b) with opposite vertices c, d:
  :math:`\\tfrac38 (a + b) + \\tfrac18 (c + d)`; of a boundary edge: its midpoint;
- vertex point of an interior vertex S of valence n with neighbours :math:`P_j`:
  :math:`(1 - n\\beta) S + \\beta \\sum_j P_j` with **Loop's original**

  .. math:: \\beta(n) = \\frac1n \\left(\\frac58 - \\left(\\frac38 + \\frac14
            \\cos\\frac{2\\pi}{n}\\right)^2\\right)

  (not Warren's simplification 3/(8n) for n > 3); for n = 6 it is 1/16;
- vertex point of a boundary vertex: :math:`\\tfrac18 P_- + \\tfrac34 S + \\tfrac18
  P_+` with its two boundary neighbours (boundaries become cubic B-spline curves).

On a regular triangle grid (valence 6) the limit is the quartic box-spline surface.
"""

from __future__ import annotations

from typing import Any

import numpy as np

from advgraphics.subdivision.mesh import (
    MeshTables,
    boundary_neighbours,
    mesh_tables,
    scatter_sum,
    subdivide_levels,
)
from advgraphics.validation import as_finite_array, check_count

__all__ = ["loop", "loop_beta", "loop_limit"]


def loop_beta(n: Any) -> np.ndarray:
    """Loop's original vertex weight β(n) (see the module docstring), elementwise.

    ``n`` is a valence: whole numbers >= 2 (a vertex of a triangle has two neighbours).
    """
    n = as_finite_array(n, "n")
    if np.any(n != np.round(n)) or np.any(n < 2):
        bad = n[(n != np.round(n)) | (n < 2)].flat[0]
        raise ValueError(f"n (a valence) must be a whole number >= 2, got {bad}")
    return (5 / 8 - (3 / 8 + np.cos(2 * np.pi / n) / 4) ** 2) / n


def _triangles(t: MeshTables) -> None:
    if np.any(t.face_size != 3):
        f = int(np.argmax(t.face_size != 3))
        raise ValueError(
            f"Loop subdivision needs triangles; face {f} has {t.face_size[f]} vertices"
        )


def _neighbour_sum(t: MeshTables) -> tuple[np.ndarray, np.ndarray]:
    V, nv, e = t.vertices, t.n_vertices, t.edges
    total = scatter_sum(e[:, 0], V[e[:, 1]], nv) + scatter_sum(e[:, 1], V[e[:, 0]], nv)
    return np.bincount(e.ravel(), minlength=nv).astype(float), total


def _step(t: MeshTables) -> tuple[np.ndarray, np.ndarray]:
    V, nv, ne = t.vertices, t.n_vertices, len(t.edges)
    cv, ce = t.corner_vertex, t.corner_edge

    a, b = V[t.edges[:, 0]], V[t.edges[:, 1]]
    opposite = scatter_sum(ce, V[cv[t.prev_corner]], ne)  # c + d for interior edges
    edge_pts = 0.5 * (a + b)
    inner = ~t.boundary_edge
    edge_pts[inner] = 0.375 * (a[inner] + b[inner]) + 0.125 * opposite[inner]

    valence, total = _neighbour_sum(t)
    beta = loop_beta(valence)[:, None]
    vert_pts = (1 - valence[:, None] * beta) * V + beta * total
    count, btotal = boundary_neighbours(t)
    on_boundary = count > 0
    vert_pts[on_boundary] = 0.75 * V[on_boundary] + 0.125 * btotal[on_boundary]

    tri = cv.reshape(-1, 3)
    e_ab, e_bc, e_ca = (nv + ce.reshape(-1, 3)[:, k] for k in range(3))
    new_faces = np.concatenate(
        [
            np.stack([tri[:, 0], e_ab, e_ca], axis=1),
            np.stack([tri[:, 1], e_bc, e_ab], axis=1),
            np.stack([tri[:, 2], e_ca, e_bc], axis=1),
            np.stack([e_ab, e_bc, e_ca], axis=1),
        ]
    )
    return np.concatenate([vert_pts, edge_pts]), new_faces


def loop(vertices: Any, faces: Any, levels: int = 1) -> tuple[np.ndarray, Any]:
    """Loop subdivision (Loop 1987) with Loop's original β, boundaries as cubic curves.

    Parameters
    ----------
    vertices : array_like, shape (V, 3)
    faces : list of index triples or int array (F, 3)
        Consistently oriented triangles; every edge on one or two of them.
    levels : int
        Number of subdivision steps, ``>= 0``.

    Returns
    -------
    vertices : ndarray, shape (V + E, 3)
        Per level: old vertices first (vertex i stays vertex i), then one point per
        edge in the order of the sorted edge table.
    faces : list of lists or ndarray, shape (4F, 3)
        In the form the faces came in.

    Raises
    ------
    ValueError
        Non-triangular faces, face index out of range, non-manifold edges or boundary
        vertices, inconsistent orientation, NaN/inf, negative levels.
    TypeError
        Non-integer levels.
    """
    levels = check_count(levels, "levels")
    t = mesh_tables(vertices, faces)
    _triangles(t)
    return subdivide_levels(t, _step, levels)


def loop_limit(vertices: Any, faces: Any) -> np.ndarray:
    """Limit positions of the vertices of a triangle mesh under Loop subdivision.

    Interior vertex of valence n: :math:`(1 - n\\chi) S + \\chi \\sum_j P_j` with
    :math:`\\chi = 1 / (3 / (8\\beta) + n)`, the dominant left eigenvector of the
    local subdivision matrix (Loop 1987); for n = 6, χ = 1/12. Boundary vertex:
    (1/6, 2/3, 1/6) along the boundary (the cubic limit mask; OpenSubdiv's crease
    mask too).

    Returns
    -------
    ndarray, shape (V, 3)
    """
    t = mesh_tables(vertices, faces)
    _triangles(t)
    V = t.vertices
    valence, total = _neighbour_sum(t)
    chi = (1 / (3 / (8 * loop_beta(valence)) + valence))[:, None]
    limit = (1 - valence[:, None] * chi) * V + chi * total
    count, btotal = boundary_neighbours(t)
    on_boundary = count > 0
    limit[on_boundary] = (2 / 3) * V[on_boundary] + (1 / 6) * btotal[on_boundary]
    return limit
