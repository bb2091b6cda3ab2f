"""advgraphics.raytrace.renderer: camera rays, images, shadows and shadow acne."""

from __future__ import annotations

import numpy as np
import pytest

from advgraphics.raytrace import (
    Camera,
    Cylinder,
    Ground,
    Light,
    Material,
    Scene,
    Sphere,
    camera_rays,
    render,
)

SCENE = Scene(
    shapes=(
        Ground(0.0, 1.0),
        Cylinder((0, 0, 0), (0, 0, 1.5), 0.6, Material((0.0, 0.45, 0.7))),
        Sphere((1.5, -1.0, 0.5), 0.5, Material((0.0, 0.62, 0.45))),
    ),
    light=Light((4.0, -3.0, 6.0)),
)
CAMERA = Camera((6.5, -5.5, 3.2), (0, 0, 0.6), fov=38)


def test_camera_rays_through_pixel_centres():
    eye, D = camera_rays(Camera((0, -5, 0), (0, 0, 0), fov=90), 4, 2)
    assert D.shape == (2, 4, 3)
    np.testing.assert_array_equal(eye, [0, -5, 0])
    # the centre of the image looks at the target; the top row looks up
    np.testing.assert_allclose(D.mean(axis=(0, 1)), [0, 1, 0], atol=1e-15)
    assert np.all(D[0, :, 2] > 0) and np.all(D[1, :, 2] < 0)
    assert np.all(D[:, 0, 0] < 0)  # the left column looks left (-x seen from -y)


def test_render_shape_range_and_content():
    img = render(SCENE, CAMERA, 48, 32)
    assert img.shape == (32, 48, 3) and img.min() >= 0 and img.max() <= 1
    sky = np.asarray(SCENE.background) ** (1 / 2.2)
    np.testing.assert_allclose(img[0, 0], sky)  # the top-left corner sees the sky
    assert np.any(np.all(np.abs(img - sky) > 0.05, axis=-1))  # something else is seen


def test_shadows_darken_the_ground_behind_the_cylinder():
    with_shadow = render(SCENE, CAMERA, 96, 64)
    without = render(SCENE, CAMERA, 96, 64, shadows=False)
    darker = (without - with_shadow).sum(axis=-1) > 0.05
    assert 20 < darker.sum() < 96 * 64 / 3
    assert np.all(with_shadow <= without + 1e-12)  # shadows only ever remove light


def test_t_min_zero_shows_shadow_acne():
    acne = render(SCENE, CAMERA, 96, 64, t_min=0.0)
    clean = render(SCENE, CAMERA, 96, 64)
    spotted = (clean - acne).sum(axis=-1) > 0.05
    assert spotted.sum() > 96 * 64 / 10  # many lit pixels turn dark at random


def test_supersampling_averages():
    img = render(SCENE, CAMERA, 24, 16, supersample=2)
    assert img.shape == (16, 24, 3)


@pytest.mark.parametrize(
    "camera, message",
    [
        (Camera((0, 0, 0), (0, 0, 0)), "target must differ"),
        (Camera((0, 0, 5), (0, 0, 0)), "up must not be parallel"),
        (Camera((0, -5, 0), (0, 0, 0), fov=180), "fov must be between"),
    ],
)
def test_bad_cameras(camera, message):
    with pytest.raises(ValueError, match=message):
        render(SCENE, camera, 8, 8)


def test_bad_sizes():
    with pytest.raises(ValueError, match="width must be at least 1"):
        render(SCENE, CAMERA, 0, 8)
    with pytest.raises(TypeError, match="supersample must be an integer"):
        render(SCENE, CAMERA, 8, 8, supersample=1.5)


@pytest.mark.parametrize(
    "make, error, message",
    [
        (lambda: Light((3, -3, 5), np.nan), ValueError, "intensity must be finite"),
        (lambda: Light((3, -3, 5), -1.0), ValueError, "intensity must be >= 0"),
        (lambda: Light((3, np.nan, 5)), ValueError, "light position contains NaN"),
        (lambda: Material(shininess=-1.0), ValueError, "shininess must be >= 0"),
        (lambda: Material(diffuse=np.nan), ValueError, "diffuse must be finite"),
        (lambda: Material(color=(1.0, 0.0)), ValueError, r"color must be three numbers"),
        (lambda: Ground(square=0.0), ValueError, "square must be > 0"),
        (lambda: Ground(square=np.nan), ValueError, "square must be finite"),
        (lambda: Scene(("abc",), Light((3, -3, 5))), TypeError, r"shapes\[0\] must be a"),
        (lambda: Scene((), (3, -3, 5)), TypeError, "light must be a Light"),
        (lambda: Scene((), Light((3, -3, 5)), (np.nan, 0, 0)), ValueError, "background contains"),
        (lambda: render(None, CAMERA, 4, 3), TypeError, "scene must be a Scene"),
        (lambda: render(SCENE, None, 4, 3), TypeError, "camera must be a Camera"),
        (lambda: camera_rays("camera", 4, 3), TypeError, "camera must be a Camera"),
    ],
)
def test_bad_scenes_raise(make, error, message):
    with pytest.raises(error, match=message):
        make()


def test_a_light_on_a_visible_surface_point_needs_no_division_by_zero():
    # the light sits on the ground where a pixel ray hits it: that point has no
    # direction to the light and is simply not lit
    image = render(Scene((Ground(),), Light((0, 0, 0))), Camera((0, -6, 3), (0, 0, 0)), 9, 9)
    assert np.all(np.isfinite(image))
