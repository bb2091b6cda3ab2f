"""Catmull–Clark subdivision of polygon meshes, and its limit positions.

One level puts a *face point* in every face, an *edge point* on every edge and
moves every vertex; each n-gon becomes n quads (Catmull & Clark 1978):

- face point: the average of the face's vertices;
- edge point: the average of the edge's two ends and the two adjacent face points
  (on a boundary edge: its midpoint);
- vertex point of an interior vertex of valence n, with Q the average of the
  adjacent face points, R the average of the midpoints of the incident edges and
  S the old position:

  .. math:: S' = \\frac{Q + 2R + (n - 3) S}{n};

- vertex point of a boundary vertex: the cubic B-spline rule along the boundary,
  :math:`\\tfrac18 P_{-} + \\tfrac34 S + \\tfrac18 P_{+}` with its two boundary
  neighbours, so that boundaries become cubic B-spline curves (every boundary
  vertex is treated as a smooth crease; corners are not kept sharp).

On a regular quad grid (every vertex of valence 4) the scheme is knot insertion on
the uniform bicubic B-spline surface, so the limit there *is* that surface.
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
from advgraphics.validation import check_count

__all__ = ["catmull_clark", "catmull_clark_limit"]


def _step(t: MeshTables) -> tuple[np.ndarray, np.ndarray]:
    V = t.vertices
    nv, ne, nf = t.n_vertices, len(t.edges), t.n_faces
    cv, cf, ce = t.corner_vertex, t.corner_face, t.corner_edge

    face_pts = scatter_sum(cf, V[cv], nf) / t.face_size[:, None]

    e0, e1 = V[t.edges[:, 0]], V[t.edges[:, 1]]
    mid = 0.5 * (e0 + e1)
    face_sum = scatter_sum(ce, face_pts[cf], ne)
    interior = ~t.boundary_edge
    edge_pts = mid.copy()
    edge_pts[interior] = 0.25 * (e0[interior] + e1[interior] + face_sum[interior])

    # Interior vertices: (Q + 2R + (n - 3) S) / n, n the valence (edges = faces there).
    valence = np.bincount(t.edges.ravel(), minlength=nv).astype(float)
    n_faces_at = np.bincount(cv, minlength=nv).astype(float)
    Q = scatter_sum(cv, face_pts[cf], nv) / n_faces_at[:, None]
    R = (scatter_sum(t.edges[:, 0], mid, nv) + scatter_sum(t.edges[:, 1], mid, nv)) / valence[
        :, None
    ]
    n = valence[:, None]
    vert_pts = (Q + 2 * R + (n - 3) * V) / n
    count, total = boundary_neighbours(t)
    on_boundary = count > 0
    vert_pts[on_boundary] = 0.75 * V[on_boundary] + 0.125 * total[on_boundary]

    new_vertices = np.concatenate([vert_pts, edge_pts, face_pts])
    # The quad of corner c: its vertex, the edge leaving it, the face, the edge arriving.
    quads = np.stack([cv, nv + ce, nv + ne + cf, nv + ce[t.prev_corner]], axis=1)
    return new_vertices, quads


def catmull_clark(vertices: Any, faces: Any, levels: int = 1) -> tuple[np.ndarray, Any]:
    """Catmull–Clark subdivision (Catmull & Clark 1978), any polygons, with boundaries.

    Parameters
    ----------
    vertices : array_like, shape (V, 3)
    faces : list of index lists or int array (F, k)
        Consistently oriented polygons; every edge on one or two faces.
    levels : int
        Number of subdivision steps, ``>= 0``.

    Returns
    -------
    vertices : ndarray, shape (V', 3)
        Old vertices first (vertex i stays vertex i), then one point per edge (in
        the order of the sorted edge table), then one per face.
    faces : list of lists or ndarray, shape (F', 4)
        Quads, in the form the faces came in. After one level
        ``F' = sum of face sizes``; after that each level multiplies F by 4.

    Raises
    ------
    ValueError
        Bad vertices (shape, NaN/inf), face index out of range, faces with fewer than
        3 vertices, non-manifold edges or boundary vertices, inconsistent orientation,
        negative levels.
    TypeError
        Non-integer levels.
    """
    levels = check_count(levels, "levels")
    t = mesh_tables(vertices, faces)
    return subdivide_levels(t, _step, levels)


def catmull_clark_limit(vertices: Any, faces: Any) -> np.ndarray:
    """Limit positions of the vertices of an all-quad mesh under Catmull–Clark.

    Interior vertex of valence n with edge neighbours :math:`e_j` and diagonal
    neighbours :math:`d_j` (the opposite corners of its quads):

    .. math:: S_\\infty = \\frac{n^2 S + 4 \\sum_j e_j + \\sum_j d_j}{n (n + 5)}

    (Halstead, Kass & DeRose 1993, from the dominant left eigenvector of the local
    subdivision matrix); for n = 4 this is the tensor product of the cubic mask
    (1, 4, 1)/6. Boundary vertices: (1/6, 2/3, 1/6) along the boundary, the cubic
    B-spline's limit mask. Meshes with other polygons need one level of
    :func:`catmull_clark` first.

    Returns
    -------
    ndarray, shape (V, 3)
    """
    t = mesh_tables(vertices, faces)
    if np.any(t.face_size != 4):
        raise ValueError(
            "catmull_clark_limit needs an all-quad mesh; apply one level of catmull_clark first"
        )
    V, nv = t.vertices, t.n_vertices
    cv = t.corner_vertex
    valence = np.bincount(t.edges.ravel(), minlength=nv).astype(float)
    edge_sum = scatter_sum(t.edges[:, 0], V[t.edges[:, 1]], nv) + scatter_sum(
        t.edges[:, 1], V[t.edges[:, 0]], nv
    )
    diag_sum = scatter_sum(cv, V[cv[t.next_corner[t.next_corner]]], nv)
    n = valence[:, None]
    limit = (n**2 * V + 4 * edge_sum + diag_sum) / (n * (n + 5))
    count, total = boundary_neighbours(t)
    on_boundary = count > 0
    limit[on_boundary] = (2 / 3) * V[on_boundary] + (1 / 6) * total[on_boundary]
    return limit
