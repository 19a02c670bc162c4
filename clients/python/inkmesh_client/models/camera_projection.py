from typing import Literal

CameraProjection = Literal["orthographic", "perspective"]

CAMERA_PROJECTION_VALUES: set[CameraProjection] = {
    "orthographic",
    "perspective",
}


def check_camera_projection(value: str) -> CameraProjection:
    if value in CAMERA_PROJECTION_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {CAMERA_PROJECTION_VALUES!r}"
    )
