"""Polygon meshes for subdivision surfaces: validated input and edge tables.

A mesh is ``vertices``, an ``(V, 3)`` float array, and ``faces``, either a list of
index lists (any polygons) or an ``(F, k)`` integer array. :func:`mesh_tables`
checks both once and builds, with numpy only (sort / unique on edge keys,
``bincount`` for sums), the tables every scheme needs:

- corners: the faces' vertex indices flattened, with the face of each corner and the
  next / previous corner around that face; corner ``c`` also names the half-edge from
  ``corner_vertex[c]`` to ``corner_vertex[next[c]]``;
- edges: each undirected edge once (``edges[e] = (a, b)``, ``a < b``), the edge of
  every half-edge, and how many faces use the edge (1: boundary, 2: interior);
- the twin of every half-edge (-1 on the boundary) and vertex valences.

An edge used by three or more faces (non-manifold), two faces that traverse a shared
edge the same way (inconsistent orientation), a face with fewer than three vertices
or a repeated vertex, an index out of range, or a vertex that no face uses is a
``ValueError`` naming the problem.
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass
from typing import Any

import numpy as np

from advgraphics.validation import as_finite_array

#: Largest magnitude accepted for a vertex coordinate: the schemes' sums (n² S in the
#: Catmull–Clark limit rule, say) then stay far from overflow.
COORDINATE_LIMIT = 1e300

__all__ = [
    "COORDINATE_LIMIT",
    "MeshTables",
    "boundary_neighbours",
    "euler_characteristic",
    "mesh_tables",
    "scatter_sum",
    "subdivide_levels",
    "tables_from_flat",
]


@dataclass(frozen=True)
class MeshTables:
    """Connectivity of a validated polygon mesh (see the module docstring)."""

    vertices: np.ndarray  #: (V, 3) float
    corner_vertex: np.ndarray  #: (C,) vertex of each corner
    corner_face: np.ndarray  #: (C,) face of each corner
    face_size: np.ndarray  #: (F,) number of corners of each face
    face_start: np.ndarray  #: (F,) first corner of each face
    next_corner: np.ndarray  #: (C,) next corner around the same face
    prev_corner: np.ndarray  #: (C,) previous corner around the same face
    edges: np.ndarray  #: (E, 2) vertex pairs, first < second
    corner_edge: np.ndarray  #: (C,) edge of the half-edge leaving each corner
    edge_faces: np.ndarray  #: (E,) number of faces on each edge (1 or 2)
    twin: np.ndarray  #: (C,) corner of the opposite half-edge, -1 on the boundary
    as_list: bool  #: faces were given as a list (return them as one)

    @property
    def n_vertices(self) -> int:
        return len(self.vertices)

    @property
    def n_faces(self) -> int:
        return len(self.face_size)

    @property
    def boundary_edge(self) -> np.ndarray:
        """(E,) bool: edges with one face."""
        return self.edge_faces == 1

    def faces_out(self, faces: np.ndarray | None = None) -> Any:
        """``faces`` ((F, k) array; default: this mesh's own) in the form the input came in."""
        if faces is None:
            if np.all(self.face_size == self.face_size[0]):
                faces = self.corner_vertex.reshape(self.n_faces, -1)
            else:
                return [f.tolist() for f in np.split(self.corner_vertex, self.face_start[1:])]
        return faces.tolist() if self.as_list else faces.copy()


def scatter_sum(index: np.ndarray, values: np.ndarray, size: int) -> np.ndarray:
    """``out[i] = sum of values[j] with index[j] == i``, for (m,) or (m, d) values.

    ``np.bincount`` per column: several times faster than ``np.add.at``.
    """
    if values.ndim == 1:
        return np.bincount(index, weights=values, minlength=size)
    return np.stack(
        [np.bincount(index, weights=values[:, k], minlength=size) for k in range(values.shape[1])],
        axis=1,
    )


def _faces_flat(faces: Any, n_vertices: int) -> tuple[np.ndarray, np.ndarray, bool]:
    """Flatten faces to (corner_vertex, face_size); check indices."""
    if isinstance(faces, np.ndarray):
        arr = faces
        if arr.ndim != 2:
            raise ValueError(f"faces as an array must have shape (F, k), got {arr.shape}")
        if arr.size and not np.issubdtype(arr.dtype, np.integer):
            raise ValueError(f"face indices must be integers, got dtype {arr.dtype}")
        flat = arr.astype(np.int64).ravel()
        sizes = np.full(arr.shape[0], arr.shape[1], dtype=np.int64)
        as_list = False
    else:
        try:
            faces = list(faces)
        except TypeError:
            raise ValueError("faces must be a list of index lists or an (F, k) array") from None
        try:
            sizes = np.fromiter((len(f) for f in faces), dtype=np.int64, count=len(faces))
        except TypeError:  # an entry that is not a list of indices (faces=[0, 1, 2])
            raise ValueError("faces must be a list of index lists or an (F, k) array") from None
        try:
            items = np.asarray([i for f in faces for i in f])
        except (TypeError, ValueError):
            raise ValueError("faces must be a list of index lists or an (F, k) array") from None
        if items.size and items.dtype.kind not in "iu":
            raise ValueError(f"face indices must be integers, got {items.dtype} values")
        flat = items.astype(np.int64)
        as_list = True
    if len(sizes) == 0:
        raise ValueError("the mesh has no faces")
    if np.any(sizes < 3):
        f = int(np.argmax(sizes < 3))
        raise ValueError(f"face {f} has {sizes[f]} vertices; a face needs at least 3")
    bad = (flat < 0) | (flat >= n_vertices)
    if np.any(bad):
        raise ValueError(
            f"face index {int(flat[np.argmax(bad)])} out of range for {n_vertices} vertices"
        )
    return flat, sizes, as_list


def mesh_tables(vertices: Any, faces: Any) -> MeshTables:
    """Validate a polygon mesh and build its corner and edge tables.

    Parameters
    ----------
    vertices : array_like, shape (V, 3)
    faces : list of index lists, or int array of shape (F, k)
        Faces with at least 3 vertices each, consistently oriented.

    Returns
    -------
    MeshTables
    """
    verts = as_finite_array(vertices, "vertices")
    if verts.ndim != 2 or verts.shape[1] != 3:
        raise ValueError(f"vertices must have shape (V, 3), got {verts.shape}")
    if verts.size and np.abs(verts).max() > COORDINATE_LIMIT:
        raise ValueError(
            f"vertices has a coordinate larger than {COORDINATE_LIMIT:g} in magnitude; "
            "the subdivision rules' sums would overflow"
        )
    cv, sizes, as_list = _faces_flat(faces, len(verts))
    return tables_from_flat(verts, cv, sizes, as_list)


def tables_from_flat(
    verts: np.ndarray, cv: np.ndarray, sizes: np.ndarray, as_list: bool = True
) -> MeshTables:
    """:func:`mesh_tables` for faces given flat: corner vertices and face sizes.

    ``verts`` must already be a finite (V, 3) float array and the indices in range
    (as produced by a subdivision step); the topological checks are still made.
    """
    n_faces = len(sizes)
    start = np.concatenate([[0], np.cumsum(sizes)[:-1]])
    cf = np.repeat(np.arange(n_faces), sizes)
    local = np.arange(len(cv)) - start[cf]
    nxt = start[cf] + (local + 1) % sizes[cf]
    prv = start[cf] + (local - 1) % sizes[cf]

    # A face visiting a vertex twice has a corner repeated in its sorted (face, vertex) keys.
    keys = np.sort(cf * len(verts) + cv)
    if np.any(keys[1:] == keys[:-1]):
        f = int(keys[1:][keys[1:] == keys[:-1]][0] // len(verts))
        raise ValueError(f"face {f} uses a vertex twice")

    a, b = cv, cv[nxt]
    lo, hi = np.minimum(a, b), np.maximum(a, b)
    edges, corner_edge, counts = np.unique(
        np.stack([lo, hi], axis=1), axis=0, return_inverse=True, return_counts=True
    )
    corner_edge = corner_edge.ravel()
    if np.any(counts > 2):
        e = int(np.argmax(counts > 2))
        raise ValueError(
            f"non-manifold edge ({edges[e, 0]}, {edges[e, 1]}) is shared by {counts[e]} faces"
        )
    # Orientation: of the two half-edges of an interior edge one goes lo -> hi.
    forward = scatter_sum(corner_edge, (a < b).astype(float), len(edges))
    wrong = (counts == 2) & (forward != 1)
    if np.any(wrong):
        e = int(np.argmax(wrong))
        raise ValueError(
            f"faces are not consistently oriented: edge ({edges[e, 0]}, {edges[e, 1]}) is "
            "traversed the same way by both of its faces"
        )
    used = np.bincount(cv, minlength=len(verts))
    if np.any(used == 0):
        raise ValueError(f"vertex {int(np.argmax(used == 0))} is used by no face")

    # Twins: sort half-edges by edge; interior edges give adjacent pairs.
    order = np.argsort(corner_edge, kind="stable")
    twin = np.full(len(cv), -1, dtype=np.int64)
    first = np.searchsorted(corner_edge[order], np.arange(len(edges)))
    pair = counts == 2
    c0, c1 = order[first[pair]], order[first[pair] + 1]
    twin[c0], twin[c1] = c1, c0
    return MeshTables(
        vertices=verts,
        corner_vertex=cv,
        corner_face=cf,
        face_size=sizes,
        face_start=start,
        next_corner=nxt,
        prev_corner=prv,
        edges=edges,
        corner_edge=corner_edge,
        edge_faces=counts,
        twin=twin,
        as_list=as_list,
    )


def boundary_neighbours(t: MeshTables) -> tuple[np.ndarray, np.ndarray]:
    """Per vertex: the number of boundary edges and the sum of their other ends.

    Raises ValueError for a vertex on more than two boundary edges (two sheets
    touching at a vertex), where the boundary curve rules are undefined.
    """
    be = t.edges[t.boundary_edge]
    n = t.n_vertices
    count = np.bincount(be.ravel(), minlength=n)
    if np.any(count > 2):
        raise ValueError(
            f"non-manifold vertex {int(np.argmax(count > 2))}: it lies on "
            f"{int(count.max())} boundary edges"
        )
    total = scatter_sum(be[:, 0], t.vertices[be[:, 1]], n) + scatter_sum(
        be[:, 1], t.vertices[be[:, 0]], n
    )
    return count, total


def euler_characteristic(vertices: Any, faces: Any) -> int:
    """V - E + F of a mesh (2 for a sphere-like closed mesh, 0 for a torus)."""
    t = mesh_tables(vertices, faces)
    return t.n_vertices - len(t.edges) + t.n_faces


def subdivide_levels(
    t: MeshTables, step: Callable[[MeshTables], tuple[np.ndarray, np.ndarray]], levels: int
) -> tuple[np.ndarray, Any]:
    """Apply one level of a scheme, ``step(tables) -> (V, F)``, ``levels`` times.

    The tables of each new level are built from the previous level's output; the
    faces come back in the form the caller gave (list of lists or array).
    """
    if levels == 0:
        return t.vertices.copy(), t.faces_out()
    as_list = t.as_list
    for level in range(levels):
        V, F = step(t)
        if level + 1 < levels:
            t = mesh_tables(V, F)
    return V, F.tolist() if as_list else F
