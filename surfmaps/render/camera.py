"""Camera matrices and the standard preview views (pure numpy; no OpenGL).

World space is right-handed with the flat preview quad in the z = 0 plane, u along +x and v
along +y, its normal +z (docs/conventions.md). Matrices are row-major numpy arrays acting on column
vectors (``clip = projection @ view @ model @ p``); the renderer transposes them for GLSL.
"""

from __future__ import annotations

import math

import numpy as np

from surfmaps.errors import UsageError
from surfmaps.material.records import Camera

#: Distance of the standard views from the quad centre: the 2x2 quad fills a 45° view at 90°.
VIEW_DISTANCE = 2.5
#: Views that validation renders: straight down, oblique, and grazing (10° elevation).
STANDARD_VIEWS = ((90.0, 0.0), (45.0, 30.0), (10.0, 0.0))


def camera_for_view(elevation_deg: float, azimuth_deg: float = 0.0, *,
                    distance: float = VIEW_DISTANCE, fov_deg: float = 45.0,
                    target=(0.0, 0.0, 0.0)) -> Camera:
    """A camera ``distance`` from ``target`` at ``elevation_deg`` above the z = 0 plane.

    Azimuth 0 puts the camera on the -y side (below the texture's v = 0 edge) looking toward +y;
    positive azimuths turn it counter-clockwise seen from above (toward +x). The up vector is
    the direction of increasing elevation, so the texture's +v is up on screen at every view.
    """
    if not (-90.0 <= elevation_deg <= 90.0) or distance <= 0:
        raise UsageError(f"view elevation must be in [-90, 90] and distance > 0, "
                         f"not {elevation_deg}, {distance}")
    e, a = math.radians(elevation_deg), math.radians(azimuth_deg)
    offset = np.array([math.sin(a) * math.cos(e), -math.cos(a) * math.cos(e), math.sin(e)])
    up = np.array([-math.sin(a) * math.sin(e), math.cos(a) * math.sin(e), math.cos(e)])
    t = np.asarray(target, dtype=np.float64)
    return Camera(position=tuple(float(x) for x in t + distance * offset),
                  target=tuple(float(x) for x in t), up=tuple(float(x) for x in up),
                  fov_deg=fov_deg)


def camera_basis(camera: Camera) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(right, up, forward) unit vectors of the camera, float64; forward points at the target."""
    eye = np.asarray(camera.position, dtype=np.float64)
    forward = np.asarray(camera.target, dtype=np.float64) - eye
    norm = np.linalg.norm(forward)
    if norm == 0:
        raise UsageError("camera position equals its target")
    forward /= norm
    right = np.cross(forward, np.asarray(camera.up, dtype=np.float64))
    if np.linalg.norm(right) < 1e-12:  # up parallel to the view: pick any perpendicular
        right = np.cross(forward, [1.0, 0.0, 0.0] if abs(forward[0]) < 0.9 else [0.0, 1.0, 0.0])
    right /= np.linalg.norm(right)
    up = np.cross(right, forward)
    return right, up, forward


def view_matrix(camera: Camera) -> np.ndarray:
    """(4, 4) float64 world -> eye (OpenGL: the camera looks down -z)."""
    right, up, forward = camera_basis(camera)
    eye = np.asarray(camera.position, dtype=np.float64)
    m = np.eye(4)
    m[0, :3], m[1, :3], m[2, :3] = right, up, -forward
    m[:3, 3] = -m[:3, :3] @ eye
    return m


def projection_matrix(fov_deg: float, aspect: float, near: float = 0.01,
                      far: float = 100.0) -> np.ndarray:
    """(4, 4) float64 OpenGL perspective projection; fov_deg is the vertical field of view."""
    f = 1.0 / math.tan(math.radians(fov_deg) / 2)
    m = np.zeros((4, 4))
    m[0, 0], m[1, 1] = f / aspect, f
    m[2, 2] = (far + near) / (near - far)
    m[2, 3] = 2 * far * near / (near - far)
    m[3, 2] = -1.0
    return m
