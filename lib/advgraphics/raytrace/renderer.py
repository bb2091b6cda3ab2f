"""A small Whitted-style ray tracer: pinhole camera, cylinders, spheres, a ground plane.

One primary ray per pixel (or s × s with ``supersample``), the nearest hit over every
shape, Lambert diffuse plus Phong specular shading from one point light, and a shadow
ray per lit point (Whitted 1980, without reflection and refraction). Every ray of the
image is traced at once with numpy; there is no Python loop per pixel.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Any

import numpy as np

from advgraphics.raytrace.plane import intersect_plane
from advgraphics.raytrace.rays import Hit, as_point, check_coordinate, check_t_min
from advgraphics.raytrace.sphere import intersect_sphere
from advgraphics.raytrace.transform import intersect_cylinder_between
from advgraphics.validation import as_finite_array, check_count


def _check_non_negative(value: Any, name: str) -> None:
    if check_coordinate(value, name) < 0:
        raise ValueError(f"{name} must be >= 0, got {value!r}")


def _check_color(value: Any, name: str) -> None:
    rgb = as_finite_array(value, name)
    if rgb.shape != (3,):
        raise ValueError(f"{name} must be three numbers (r, g, b), got shape {rgb.shape}")


__all__ = [
    "Camera",
    "Cylinder",
    "Ground",
    "Light",
    "Material",
    "Scene",
    "Sphere",
    "camera_rays",
    "render",
]


@dataclass(frozen=True)
class Material:
    """Surface colour (linear RGB in [0, 1]) and Phong weights."""

    color: tuple[float, float, float] = (0.8, 0.8, 0.8)
    ambient: float = 0.08
    diffuse: float = 0.85
    specular: float = 0.35
    shininess: float = 40.0

    def __post_init__(self) -> None:
        _check_color(self.color, "color")
        for name in ("ambient", "diffuse", "specular", "shininess"):
            _check_non_negative(getattr(self, name), name)


@dataclass(frozen=True)
class Cylinder:
    """A closed cylinder from ``base`` to ``top`` (centres of the caps)."""

    base: tuple[float, float, float]
    top: tuple[float, float, float]
    radius: float
    material: Material = field(default_factory=Material)

    def intersect(self, E: np.ndarray, D: np.ndarray, t_min: float) -> Hit:
        return intersect_cylinder_between(E, D, self.base, self.top, self.radius, t_min)


@dataclass(frozen=True)
class Sphere:
    """A sphere."""

    center: tuple[float, float, float]
    radius: float
    material: Material = field(default_factory=Material)

    def intersect(self, E: np.ndarray, D: np.ndarray, t_min: float) -> Hit:
        return intersect_sphere(E, D, self.center, self.radius, t_min)


@dataclass(frozen=True)
class Ground:
    """The plane z = ``height``, a checkerboard of squares of side ``square``."""

    height: float = 0.0
    square: float = 1.0
    material: Material = field(default_factory=lambda: Material((0.75, 0.75, 0.72), specular=0))
    dark: float = 0.55  #: brightness of the dark squares relative to the light ones

    def __post_init__(self) -> None:
        check_coordinate(self.height, "height")
        if check_coordinate(self.square, "square") <= 0:
            raise ValueError(f"square must be > 0, got {self.square!r}")
        _check_non_negative(self.dark, "dark")
        if not isinstance(self.material, Material):
            raise TypeError(f"material must be a Material, got {self.material!r}")

    def intersect(self, E: np.ndarray, D: np.ndarray, t_min: float) -> Hit:
        return intersect_plane(E, D, (0.0, 0.0, self.height), (0.0, 0.0, 1.0), t_min)

    def albedo(self, points: np.ndarray) -> np.ndarray:
        """Colour at ground points, shape (m, 3) -> (m, 3)."""
        cell = np.floor(points[:, 0] / self.square) + np.floor(points[:, 1] / self.square)
        shade = np.where(cell % 2 == 0, 1.0, self.dark)
        return shade[:, None] * np.asarray(self.material.color)


@dataclass(frozen=True)
class Light:
    """A point light at ``position`` of ``intensity`` (white)."""

    position: tuple[float, float, float]
    intensity: float = 1.0

    def __post_init__(self) -> None:
        as_point(self.position, "light position")
        _check_non_negative(self.intensity, "intensity")


@dataclass(frozen=True)
class Scene:
    """Shapes lit by one point light in front of a ``background`` colour."""

    shapes: tuple[Any, ...]
    light: Light
    background: tuple[float, float, float] = (0.80, 0.87, 0.95)

    def __post_init__(self) -> None:
        for k, shape in enumerate(self.shapes):
            if not (
                hasattr(shape, "intersect")
                and isinstance(getattr(shape, "material", None), Material)
            ):
                raise TypeError(
                    f"shapes[{k}] must be a Cylinder, Sphere or Ground (a shape with "
                    f"intersect() and a Material), got {shape!r}"
                )
        if not isinstance(self.light, Light):
            raise TypeError(f"light must be a Light, got {self.light!r}")
        _check_color(self.background, "background")


@dataclass(frozen=True)
class Camera:
    """A pinhole camera at ``eye`` looking at ``target``; ``fov`` is the vertical angle."""

    eye: tuple[float, float, float]
    target: tuple[float, float, float]
    up: tuple[float, float, float] = (0.0, 0.0, 1.0)
    fov: float = 40.0


def camera_rays(camera: Camera, width: int, height: int) -> tuple[np.ndarray, np.ndarray]:
    """Primary rays through the pixel centres.

    Returns
    -------
    origin : ndarray, shape (3,)
        The eye (every primary ray starts there).
    directions : ndarray, shape (height, width, 3)
        Through pixel (row, column), row 0 at the top; not unit length.
    """
    if not isinstance(camera, Camera):
        raise TypeError(f"camera must be a Camera, got {camera!r}")
    width = check_count(width, "width", minimum=1)
    height = check_count(height, "height", minimum=1)
    eye = as_point(camera.eye, "eye")
    forward = as_point(camera.target, "target") - eye
    if not np.any(forward):
        raise ValueError("camera target must differ from its eye")
    forward /= np.linalg.norm(forward)
    right = np.cross(forward, as_point(camera.up, "up"))
    if np.linalg.norm(right) < 1e-12:
        raise ValueError("camera up must not be parallel to the viewing direction")
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    fov = check_coordinate(camera.fov, "fov")
    if not 0 < fov < 180:
        raise ValueError(f"fov must be between 0 and 180 degrees, got {fov}")
    half = np.tan(np.radians(fov) / 2)
    u = (np.arange(width) + 0.5 - width / 2) * (2 * half / height)
    v = (height / 2 - np.arange(height) - 0.5) * (2 * half / height)
    D = forward + u[None, :, None] * right + v[:, None, None] * up
    return eye, D


def _nearest(shapes, E, D, t_min):
    """Index of the nearest shape hit (-1: none), its t and normal, shape (m,)."""
    m = len(D)
    best_t = np.full(m, np.inf)
    best = np.full(m, -1)
    normal = np.zeros((m, 3))
    for k, shape in enumerate(shapes):
        hit = shape.intersect(E, D, t_min)
        closer = hit.t < best_t
        best_t = np.where(closer, hit.t, best_t)
        best = np.where(closer, k, best)
        normal[closer] = hit.normal[closer]
    return best, best_t, normal


def render(
    scene: Scene,
    camera: Camera,
    width: int = 480,
    height: int = 320,
    *,
    t_min: float = 1e-9,
    shadows: bool = True,
    supersample: int = 1,
) -> np.ndarray:
    """Ray trace ``scene`` seen by ``camera``: an sRGB image, shape (height, width, 3).

    Parameters
    ----------
    scene : Scene
    camera : Camera
    width, height : int
        Image size in pixels.
    t_min : float
        Smallest t accepted for the *shadow rays*, which start on a surface (relative
        to the distance to the light: the shadow ray goes from the point, t = 0, to the
        light, t = 1). ``t_min=0`` shows shadow acne: rounding puts about half of the
        hit points a hair inside their surface, whose shadow ray then hits it at once.
    shadows : bool
        Trace shadow rays (else every point facing the light is lit).
    supersample : int
        s × s primary rays per pixel, averaged.

    Returns
    -------
    ndarray of float, shape (height, width, 3)
        Gamma-encoded (sRGB curve) colours in [0, 1].

    Notes
    -----
    Colour = albedo (k_a + k_d s max(0, n·l)) + k_s s max(0, r·v)^shininess, with n the
    unit normal turned to face the viewer, l the unit vector to the light, r the
    reflection of l about n, v the unit vector to the eye and s = 0 in shadow, 1
    otherwise (Phong 1975; Whitted 1980).
    """
    if not isinstance(scene, Scene):
        raise TypeError(f"scene must be a Scene, got {scene!r}")
    t_min = check_t_min(t_min)
    s = check_count(supersample, "supersample", minimum=1)
    eye, D = camera_rays(camera, width * s, height * s)
    D = D.reshape(-1, 3)
    light = as_point(scene.light.position, "light position")

    which, t, normal = _nearest(scene.shapes, eye, D, 0.0)
    color = np.broadcast_to(np.asarray(scene.background, dtype=float), D.shape).copy()
    hit = which >= 0
    Dh = D[hit]
    P = eye + t[hit, None] * Dh
    n = normal[hit]
    n = np.where((np.einsum("ij,ij->i", n, Dh) > 0)[:, None], -n, n)  # face the viewer
    to_light = light - P
    dist = np.linalg.norm(to_light, axis=1, keepdims=True)
    # a point at the light itself has no direction to it: l = 0, so it is not lit
    l = np.divide(to_light, dist, out=np.zeros_like(to_light), where=dist > 0)
    cos_l = np.einsum("ij,ij->i", n, l)
    lit = cos_l > 0
    if shadows:
        # the shadow ray P + t (light - P): blocked by a hit with t_min <= t < 1
        _, t_shadow, _ = _nearest(scene.shapes, P[lit], to_light[lit], t_min)
        lit[np.flatnonzero(lit)[t_shadow < 1.0]] = False
    visible = lit.astype(float) * scene.light.intensity
    v = -Dh / np.linalg.norm(Dh, axis=1, keepdims=True)
    reflected = 2 * np.maximum(cos_l, 0)[:, None] * n - l
    cos_r = np.maximum(np.einsum("ij,ij->i", reflected, v), 0.0)

    shaded = np.empty_like(P)
    for k, shape in enumerate(scene.shapes):
        mine = which[hit] == k
        if not np.any(mine):
            continue
        mat = shape.material
        albedo = shape.albedo(P[mine]) if hasattr(shape, "albedo") else np.asarray(mat.color)
        diffuse = mat.ambient + mat.diffuse * visible[mine] * np.maximum(cos_l[mine], 0)
        spec = mat.specular * visible[mine] * cos_r[mine] ** mat.shininess
        shaded[mine] = albedo * diffuse[:, None] + spec[:, None]
    color[hit] = shaded
    image = color.reshape(height, s, width, s, 3).mean(axis=(1, 3))
    return np.clip(image, 0.0, 1.0) ** (1 / 2.2)
