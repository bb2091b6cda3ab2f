"""Doo–Sabin subdivision of closed polygon meshes.

Every corner of every face becomes a new vertex, a weighted average of its face's
vertices (Doo & Sabin 1978): in an n-gon with vertices :math:`v_0, \\dots, v_{n-1}`
the new point of corner i is :math:`\\sum_j \\alpha_{ij} v_j` with

.. math:: \\alpha_{ii} = \\frac14 + \\frac{5}{4n}, \\qquad
          \\alpha_{ij} = \\frac{3 + 2\\cos(2\\pi (i - j) / n)}{4n} \\quad (i \\ne j).

The new mesh has three kinds of faces: an *F-face* (a smaller copy) for every face,
a quad *E-face* for every edge and an n-sided *V-face* for every vertex of valence
n. For quads the weights are (9, 3, 1, 3)/16, the tensor product of Chaikin's
(3/4, 1/4): on a regular quad grid the limit is the biquadratic B-spline surface.
Only closed meshes are supported here (boundaries need extra rules).
"""

from __future__ import annotations

from typing import Any

import numpy as np

from advgraphics.subdivision.mesh import MeshTables, mesh_tables, tables_from_flat
from advgraphics.validation import check_count

__all__ = ["doo_sabin", "doo_sabin_weights"]


def doo_sabin_weights(n: int) -> np.ndarray:
    """The (n, n) Doo–Sabin weight matrix α of an n-gon (rows sum to 1)."""
    n = check_count(n, "n", minimum=3)
    k = np.subtract.outer(np.arange(n), np.arange(n))
    alpha = (3 + 2 * np.cos(2 * np.pi * k / n)) / (4 * n)
    alpha[np.arange(n), np.arange(n)] = 0.25 + 5 / (4 * n)
    return alpha


def _step(t: MeshTables) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    V, cv, nc = t.vertices, t.corner_vertex, len(t.corner_vertex)
    new = np.empty((nc, 3))
    # One matrix product per distinct face size (a handful), none per face.
    for n in np.unique(t.face_size):
        faces_n = np.flatnonzero(t.face_size == n)
        corners = t.face_start[faces_n][:, None] + np.arange(n)
        new[corners] = np.einsum("ij,fjd->fid", doo_sabin_weights(int(n)), V[cv[corners]])

    # F-faces: the corners of each face, in order.
    f_flat, f_sizes = np.arange(nc), t.face_size
    # E-faces: corner c (a -> b in face f) and its twin c' (b -> a in face g).
    c = np.flatnonzero(cv < cv[t.next_corner])
    tw = t.twin[c]
    e_flat = np.stack([c, t.next_corner[tw], tw, t.next_corner[c]], axis=1).ravel()
    e_sizes = np.full(len(c), 4)
    # V-faces: the corners at each vertex, in turn around it: twin(prev(c)) is the
    # corner of the same vertex in the next face counter-clockwise.
    valence = np.bincount(cv, minlength=t.n_vertices)
    first = np.argsort(cv, kind="stable")[np.concatenate([[0], np.cumsum(valence)[:-1]])]
    ring = [first]
    for _ in range(int(valence.max()) - 1):
        ring.append(t.twin[t.prev_corner[ring[-1]]])
    ring = np.stack(ring, axis=1)  # (V, max valence); entries past a vertex's valence unused
    # Around a manifold vertex the walk meets its first corner again only after all of
    # them; sooner means its faces form several fans (two cones touching at a point).
    early = (ring[:, 1:] == first[:, None]) & (np.arange(1, ring.shape[1]) < valence[:, None])
    if np.any(early):
        v = int(np.flatnonzero(early.any(axis=1))[0])
        raise ValueError(
            f"non-manifold vertex {v}: its faces form more than one fan around it; "
            "doo_sabin needs one ring of faces at every vertex"
        )
    keep = np.arange(ring.shape[1]) < valence[:, None]
    v_flat, v_sizes = ring[keep], valence
    flat = np.concatenate([f_flat, e_flat, v_flat])
    sizes = np.concatenate([f_sizes, e_sizes, v_sizes])
    return new, flat, sizes


def doo_sabin(vertices: Any, faces: Any, levels: int = 1) -> tuple[np.ndarray, Any]:
    """Doo–Sabin subdivision (Doo & Sabin 1978) of a closed, oriented polygon mesh.

    Parameters
    ----------
    vertices : array_like, shape (V, 3)
    faces : list of index lists or int array (F, k)
        Consistently oriented polygons; every edge on exactly two faces.
    levels : int
        Number of subdivision steps, ``>= 0``.

    Returns
    -------
    vertices : ndarray, shape (C, 3)
        One new vertex per corner (C = sum of face sizes), in corner order.
    faces : list of lists, or ndarray when the input was an array and every new
        face has the same size. F-faces first (one per old face), then E-faces (one
        per edge), then V-faces (one per old vertex).

    Raises
    ------
    ValueError
        A mesh with a boundary, and the input errors of
        :func:`~advgraphics.subdivision.mesh.mesh_tables`.
    TypeError
        Non-integer levels.
    """
    levels = check_count(levels, "levels")
    t = mesh_tables(vertices, faces)
    as_list = t.as_list
    for level in range(levels):
        if np.any(t.boundary_edge):
            e = t.edges[np.argmax(t.boundary_edge)]
            raise ValueError(
                f"doo_sabin supports closed meshes only; edge ({e[0]}, {e[1]}) is on the boundary"
            )
        V, flat, sizes = _step(t)
        t = tables_from_flat(V, flat, sizes, as_list)
        del level
    faces_out = t.faces_out() if (as_list or np.all(t.face_size == t.face_size[0])) else None
    if faces_out is None:
        faces_out = [f.tolist() for f in np.split(t.corner_vertex, t.face_start[1:])]
    return t.vertices.copy(), faces_out
