"""Small example meshes for the subdivision chapter, outward oriented (counter-clockwise
seen from outside).

Each function returns ``(vertices, faces)``: an ``(V, 3)`` float array and an
``(F, k)`` int array.
"""

from __future__ import annotations

import numpy as np

from advgraphics.subdivision.mesh import _faces_flat
from advgraphics.validation import as_finite_array, check_count, check_positive

_LIGHT = np.array([0.4, -0.5, 0.8]) / np.linalg.norm([0.4, -0.5, 0.8])

__all__ = ["cube", "draw_mesh", "grid", "octahedron", "tetrahedron", "torus", "triangulate"]


def cube() -> tuple[np.ndarray, np.ndarray]:
    """The cube [-1, 1]^3: 8 vertices (index 4x + 2y + z for x, y, z in {0, 1}), 6 quads."""
    bits = np.array([[x, y, z] for x in (0, 1) for y in (0, 1) for z in (0, 1)], dtype=float)
    faces = np.array(
        [[0, 1, 3, 2], [4, 6, 7, 5], [0, 4, 5, 1], [2, 3, 7, 6], [0, 2, 6, 4], [1, 5, 7, 3]]
    )
    return 2 * bits - 1, faces


def tetrahedron() -> tuple[np.ndarray, np.ndarray]:
    """A regular tetrahedron with vertices at alternate corners of [-1, 1]^3, 4 triangles."""
    verts = np.array([[1, 1, 1], [1, -1, -1], [-1, 1, -1], [-1, -1, 1]], dtype=float)
    faces = np.array([[0, 1, 2], [0, 3, 1], [0, 2, 3], [1, 3, 2]])
    return verts, faces


def octahedron() -> tuple[np.ndarray, np.ndarray]:
    """The octahedron with vertices ±e_x, ±e_y, ±e_z: 6 vertices, 8 triangles."""
    verts = np.array(
        [[1, 0, 0], [-1, 0, 0], [0, 1, 0], [0, -1, 0], [0, 0, 1], [0, 0, -1]], dtype=float
    )
    faces = np.array(
        [[0, 2, 4], [2, 1, 4], [1, 3, 4], [3, 0, 4], [2, 0, 5], [1, 2, 5], [3, 1, 5], [0, 3, 5]]
    )
    return verts, faces


def torus(
    m: int = 8, n: int = 6, major: float = 2.0, minor: float = 0.7
) -> tuple[np.ndarray, np.ndarray]:
    """A torus-like closed quad mesh: an m x n grid wrapped both ways (all valence 4).

    Vertex ``i * n + j`` sits at angle 2πi/m around the z axis and 2πj/n around the
    tube. ``m, n >= 3``.
    """
    m, n = check_count(m, "m", minimum=3), check_count(n, "n", minimum=3)
    major, minor = check_positive(major, "major"), check_positive(minor, "minor")
    u = 2 * np.pi * np.arange(m)[:, None] / m
    v = 2 * np.pi * np.arange(n)[None, :] / n
    ring = major + minor * np.cos(v)
    verts = np.stack(
        [ring * np.cos(u), ring * np.sin(u), minor * np.sin(v) + 0 * u], axis=-1
    ).reshape(-1, 3)
    i, j = np.meshgrid(np.arange(m), np.arange(n), indexing="ij")
    i1, j1 = (i + 1) % m, (j + 1) % n
    faces = np.stack([i * n + j, i1 * n + j, i1 * n + j1, i * n + j1], axis=-1).reshape(-1, 4)
    return verts, faces


def grid(m: int = 4, n: int = 4, *, seed: int | None = None) -> tuple[np.ndarray, np.ndarray]:
    """An open m x n patch of quads in the plane z = 0 (a mesh with a boundary).

    Vertex ``i * (n + 1) + j`` is at (i, j, 0), or at (i, j, h) with random heights
    h in [-1, 1) from ``np.random.default_rng(seed)`` when a seed is given.
    """
    m, n = check_count(m, "m", minimum=1), check_count(n, "n", minimum=1)
    if seed is not None:
        seed = check_count(seed, "seed")
    i, j = np.meshgrid(np.arange(m + 1), np.arange(n + 1), indexing="ij")
    z = np.zeros(i.shape) if seed is None else np.random.default_rng(seed).uniform(-1, 1, i.shape)
    verts = np.stack([i, j, z], axis=-1).reshape(-1, 3).astype(float)
    a = i[:-1, :-1] * (n + 1) + j[:-1, :-1]
    faces = np.stack([a, a + n + 1, a + n + 2, a + 1], axis=-1).reshape(-1, 4)
    return verts, faces


def triangulate(faces: np.ndarray) -> np.ndarray:
    """Split every face of an (F, k) array into k - 2 triangles (a fan from corner 0)."""
    try:
        faces = np.asarray(faces)
    except ValueError:  # ragged lists
        raise ValueError("faces must be an (F, k) array of vertex indices, k >= 3") from None
    if faces.ndim != 2 or faces.shape[1] < 3:
        raise ValueError(f"faces must be an (F, k) array with k >= 3, got shape {faces.shape}")
    if faces.size and not np.issubdtype(faces.dtype, np.integer):
        raise ValueError(f"face indices must be integers, got dtype {faces.dtype}")
    k = faces.shape[1]
    return np.concatenate([faces[:, [0, s, s + 1]] for s in range(1, k - 1)])


def draw_mesh(ax, vertices, faces, *, color=None, edges=True, alpha=1.0, title=None):
    """Draw a polygon mesh on a 3D axes, flat-shaded, in the book's colours.

    Parameters
    ----------
    ax : mpl_toolkits.mplot3d.Axes3D
    vertices : array_like, shape (V, 3)
    faces : list of index lists or (F, k) array
    color : str, optional
        Base face colour (default: the book's curve blue).
    edges : bool
        Draw the polygon edges (turn off for fine levels).
    alpha : float
        Face opacity.
    title : str, optional
    """
    from matplotlib.colors import to_rgb
    from mpl_toolkits.mplot3d.art3d import Poly3DCollection

    from advgraphics.plotting import COLORS

    V = as_finite_array(vertices, "vertices")
    if V.ndim != 2 or V.shape[1] != 3:
        raise ValueError(f"vertices must have shape (V, 3), got {V.shape}")
    _faces_flat(faces, len(V))  # indices in range, faces of >= 3 vertices, at least one
    polys = [V[list(f)] for f in faces]
    # Flat shading from a fixed light: brightness from the face normal (Newell's method).
    normals = np.array(
        [np.cross(p - p.mean(axis=0), np.roll(p, -1, axis=0) - p).sum(axis=0) for p in polys]
    )
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    # a face of zero area has no normal: it gets the unlit shade
    normals = np.divide(normals, length, out=np.zeros_like(normals), where=length > 0)
    shade = 0.45 + 0.55 * np.clip(normals @ _LIGHT, 0, 1)
    base = np.array(to_rgb(color or COLORS["curve"]))
    facecolors = np.clip(base[None] * shade[:, None] + (1 - shade[:, None]) * 0.08, 0, 1)
    collection = Poly3DCollection(
        polys,
        facecolors=np.c_[facecolors, np.full(len(polys), alpha)],
        edgecolors="#333333" if edges else "none",
        linewidths=0.4 if edges else 0,
    )
    ax.add_collection3d(collection)
    lo, hi = V.min(axis=0), V.max(axis=0)
    centre, half = (lo + hi) / 2, (hi - lo).max() / 2
    if half == 0:  # every vertex at one point: show it in a unit box
        half = 1.0
    ax.set(xlim=(centre[0] - half, centre[0] + half), ylim=(centre[1] - half, centre[1] + half))
    ax.set_zlim(centre[2] - half, centre[2] + half)
    ax.set_box_aspect((1, 1, 1))
    ax.set_axis_off()
    if title:
        ax.set_title(title)
    return collection
