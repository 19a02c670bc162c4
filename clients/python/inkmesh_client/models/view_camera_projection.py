from typing import Literal

ViewCameraProjection = Literal["orthographic", "perspective"]

VIEW_CAMERA_PROJECTION_VALUES: set[ViewCameraProjection] = {
    "orthographic",
    "perspective",
}


def check_view_camera_projection(value: str) -> ViewCameraProjection:
    if value in VIEW_CAMERA_PROJECTION_VALUES:
        return value
    raise TypeError(
        f"Unexpected value {value!r}. Expected one of {VIEW_CAMERA_PROJECTION_VALUES!r}"
    )
