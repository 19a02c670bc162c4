"""renderer.camera: orbit fit, view cosines, light space, screen boxes, refusals."""

from __future__ import annotations

import numpy as np
import pytest

from api_schemas.camera import Camera, Light
from renderer.camera import light_direction, make_view, screen_box, view_cosines
from renderer.errors import CameraError

CENTER = np.array([1.0, 2.0, 3.0])
RADIUS = 2.0


def to_ndc(mvp: np.ndarray, points: np.ndarray) -> np.ndarray:
    clip = np.hstack([points, np.ones((len(points), 1))]) @ mvp.T
    return clip[:, :3] / clip[:, 3:]


@pytest.mark.parametrize("projection", ["perspective", "orthographic"])
@pytest.mark.parametrize("size", [(400, 400), (800, 200), (200, 800)])
def test_orbit_fits_the_bounding_sphere_in_the_narrower_field(projection: str, size: tuple[int, int]) -> None:
    camera = Camera(projection=projection, azimuth=30, elevation=20)  # type: ignore[arg-type]
    view = make_view(camera, CENTER, RADIUS, *size)
    assert np.allclose(to_ndc(view.mvp, CENTER[None])[0, :2], 0, atol=1e-9)
    # Points on the sphere's silhouette circle lie inside the frame, and the narrower side's
    # extreme comes within the margin of its edge.
    rng = np.random.default_rng(1)
    d = rng.normal(size=(2000, 3))
    sphere = CENTER + RADIUS * d / np.linalg.norm(d, axis=1, keepdims=True)
    ndc = to_ndc(view.mvp, sphere)
    assert np.abs(ndc[:, :2]).max() < 1 and np.all(np.abs(ndc[:, 2]) < 1)
    narrow = 0 if size[0] < size[1] else 1
    assert np.abs(ndc[:, narrow]).max() > 0.75


def test_view_cosines_face_the_eye_under_perspective_and_orthographic() -> None:
    # unit sphere around the origin, seen from +z: the hemisphere toward +z faces the eye
    for projection in ("perspective", "orthographic"):
        view = make_view(Camera(projection=projection, azimuth=0, elevation=0), np.zeros(3), 1.0, 100, 100)  # type: ignore[arg-type]
        points = np.array([[0, 0, 1.0], [0, 0, -1.0], [1.0, 0, 0]])
        cos = view_cosines(view, points, points)
        assert cos[0] > 0.99 and cos[1] < -0.99
        if projection == "orthographic":
            assert abs(cos[2]) < 1e-9  # exactly tangent to a parallel view
        else:
            assert cos[2] < 0  # the eye at a finite distance sees a little less than half


def test_world_light_turns_with_the_camera_view_light_does_not() -> None:
    view = make_view(Camera(azimuth=90, elevation=0), np.zeros(3), 1.0, 100, 100)  # eye on +x
    world = light_direction(Light(direction=[1.0, 0.0, 0.0], space="world"), view)
    assert np.allclose(world, [0, 0, 1], atol=1e-6)  # from the eye's side: toward the viewer
    fixed = light_direction(Light(direction=[0.0, 0.0, 2.0], space="view"), view)
    assert np.allclose(fixed, [0, 0, 1]) and fixed.dtype == np.float32


def test_screen_box_covers_the_projected_bounds_and_none_behind_the_eye() -> None:
    view = make_view(Camera(), np.zeros(3), np.sqrt(3), 200, 100)
    bounds = np.array([[-1.0, -1, -1], [1, 1, 1]])
    box = screen_box(view, bounds, (200, 100), margin=3)
    assert box is not None
    x, y, w, h = box
    corners = np.array([[a, b, c] for a in (-1, 1) for b in (-1, 1) for c in (-1, 1)], float)
    px = (to_ndc(view.mvp, corners)[:, :2] * 0.5 + 0.5) * [200, 100]
    assert x <= px[:, 0].min() - 3 + 1 and x + w >= px[:, 0].max() + 3 - 1
    assert y <= px[:, 1].min() - 3 + 1 and y + h >= px[:, 1].max() + 3 - 1
    inside = make_view(Camera(eye=[0.0, 0.0, 0.0], target=[0.0, 0.0, -5.0]), np.zeros(3), 1.0, 10, 10)
    assert screen_box(inside, bounds, (10, 10), margin=0) is None


def test_eye_at_the_target_is_a_camera_error() -> None:
    with pytest.raises(CameraError, match="camera.eye"):
        make_view(Camera(eye=[1.0, 2.0, 3.0]), CENTER, RADIUS, 10, 10)
