"""Camera: orbit (auto-fit to the bounding sphere) or explicit, to view and projection matrices.

Matrices are row-major 4×4 acting on column vectors (``clip = proj @ view @ [x, y, z, 1]``),
in the mesh's own coordinates: the mesh is never moved or scaled.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from api_schemas.camera import Camera, Light
from renderer.errors import CameraError
from renderer.types import Matrix4

_DEPTH_PAD = 1.05  # near/far sit 5% outside the bounding sphere


@dataclass(frozen=True, eq=False)
class View:
    view: Matrix4
    proj: Matrix4
    eye: np.ndarray  # (3,) float64, mesh coordinates
    forward: np.ndarray  # (3,) float64 unit, eye toward target
    orthographic: bool
    width: int
    height: int

    @property
    def mvp(self) -> Matrix4:
        return self.proj @ self.view


def sphere_ahead(view: View, center: np.ndarray, radius: float) -> bool:
    """Whether the sphere lies wholly in front of the eye, beyond the near plane the camera
    puts there (nothing of it clipped, the eye outside it)."""
    depth = -(view.view @ np.append(np.asarray(center, dtype=np.float64), 1.0))[2]
    return bool(depth - radius * _DEPTH_PAD > 0)


def look_at(eye: np.ndarray, target: np.ndarray, up: np.ndarray) -> Matrix4:
    f = target - eye
    f = f / np.linalg.norm(f)
    s = np.cross(f, up)
    if np.linalg.norm(s) < 1e-9:  # up parallel to the view direction: pick another up
        s = np.cross(f, [0.0, 0.0, 1.0] if abs(f[2]) < 0.9 else [1.0, 0.0, 0.0])
    s = s / np.linalg.norm(s)
    u = np.cross(s, f)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = s, u, -f
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def perspective(fov_y_deg: float, aspect: float, near: float, far: float) -> Matrix4:
    f = 1.0 / math.tan(math.radians(fov_y_deg) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2], m[2, 3] = (far + near) / (near - far), 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m


def orthographic(half_w: float, half_h: float, near: float, far: float) -> Matrix4:
    m = np.eye(4)
    m[0, 0], m[1, 1] = 1 / half_w, 1 / half_h
    m[2, 2], m[2, 3] = -2 / (far - near), -(far + near) / (far - near)
    return m


def make_view(
    camera: Camera, center: np.ndarray, radius: float, width: int, height: int
) -> View:
    """View and projection for ``camera`` around a bounding sphere (``center``, ``radius``)."""
    aspect = width / height
    radius = max(radius, 1e-12)
    ortho = camera.projection == "orthographic"
    if camera.eye is None:
        az, el = math.radians(camera.azimuth), math.radians(camera.elevation)
        direction = np.array([math.cos(el) * math.sin(az), math.sin(el), math.cos(el) * math.cos(az)])
        # Fit the sphere in the narrower of the two fields of view.
        half_v = math.radians(camera.fov) / 2
        half = min(half_v, math.atan(math.tan(half_v) * aspect))
        distance = radius * camera.margin / math.sin(half) if not ortho else 3 * radius
        eye = center + direction * distance
        target, up = center, np.array([0.0, 1.0, 0.0])
        if abs(camera.elevation) == 90:
            # straight above (below): +Y is the view direction, so take the orbit's limit as
            # the elevation reaches ±90, screen-up away from (toward) the azimuth's side:
            # the top view of a drawing sheet (azimuth 0) has +X right and -Z up
            up = -math.copysign(1.0, camera.elevation) * np.array([math.sin(az), 0.0, math.cos(az)])
    else:
        eye = np.asarray(camera.eye, dtype=np.float64)
        target = np.asarray(camera.target, dtype=np.float64) if camera.target else center
        up = np.asarray(camera.up, dtype=np.float64) if camera.up else np.array([0.0, 1.0, 0.0])
        if not np.linalg.norm(target - eye) > 0:  # also False for inf - inf = nan
            raise CameraError(f"camera.eye {camera.eye} is the point looked at (camera.target, by "
                              "default the mesh's bounding-box center): move the eye or set camera.target")
    view = look_at(eye, target, up)
    depth = -(view @ np.append(center, 1.0))[2]  # view-space distance to the sphere's center
    far = depth + radius * _DEPTH_PAD
    near = max(depth - radius * _DEPTH_PAD, far * 1e-4)
    if ortho:
        half_h = radius * (camera.margin if camera.eye is None else 1.0)
        half_h = half_h if aspect >= 1 else half_h / aspect
        proj = orthographic(half_h * aspect, half_h, near, far)
    else:
        proj = perspective(camera.fov, aspect, near, far)
    forward = (target - eye) / np.linalg.norm(target - eye)
    if not (np.isfinite(view).all() and np.isfinite(proj).all() and np.isfinite(forward).all()):
        raise CameraError("the camera's view or projection matrix is not finite (camera.eye or "
                          "camera.target too far from the mesh, in its units): move them nearer")
    return View(view, proj, eye, forward, ortho, width, height)


def light_direction(light: Light, view: View) -> np.ndarray:
    """(3,) float32 unit direction toward the light, in view space."""
    d = np.asarray(light.direction, dtype=np.float64)
    if light.space == "world":
        d = view.view[:3, :3] @ d
    return (d / np.linalg.norm(d)).astype(np.float32)


def screen_box(
    view: View, bounds: np.ndarray, size: tuple[int, int], margin: int
) -> tuple[int, int, int, int] | None:
    """Framebuffer rectangle (x, y, w, h), GL's lower-left origin, covering the projected
    (2, 3) ``bounds`` box plus ``margin`` pixels, for a framebuffer of ``size``; None (the
    whole frame) if a corner lies behind the eye."""
    lo, hi = bounds
    corners = np.array([[x, y, z, 1.0] for x in (lo[0], hi[0]) for y in (lo[1], hi[1])
                        for z in (lo[2], hi[2])]) @ view.mvp.T
    if (corners[:, 3] <= 1e-9).any():
        return None
    ndc = corners[:, :2] / corners[:, 3:4]
    px = (ndc * 0.5 + 0.5) * np.array(size)
    x0, y0 = np.maximum(np.floor(px.min(axis=0)).astype(int) - margin, 0)
    x1, y1 = np.minimum(np.ceil(px.max(axis=0)).astype(int) + margin, np.array(size))
    return (int(x0), int(y0), max(int(x1 - x0), 0), max(int(y1 - y0), 0))


def view_cosines(view: View, normals: np.ndarray, points: np.ndarray) -> np.ndarray:
    """(n,) float64: each unit normal · the unit vector from its point toward the eye.

    Per point under perspective (eye - point), so surfaces near the outline are classified
    as the camera actually sees them; the constant -forward under orthographic. Positive:
    facing the eye.
    """
    if view.orthographic:
        toward = -view.forward[None, :]
    else:
        toward = view.eye[None, :] - points
        toward = toward / np.maximum(np.linalg.norm(toward, axis=1, keepdims=True), 1e-30)
    cosines: np.ndarray = np.einsum("ij,ij->i", normals, np.broadcast_to(toward, normals.shape))
    return cosines
