"""Camera and light."""

from __future__ import annotations

import math
from typing import Annotated, Literal, Self

from pydantic import Field, model_validator

from api_schemas.base import Strict, Vec3


class Camera(Strict):
    """Orbit camera around the mesh's bounding sphere, or an explicit eye/target/up."""

    azimuth: Annotated[float, Field(ge=-360, le=360)] = Field(
        35.0, description="Degrees around the up (+Y) axis; 0 looks from +Z toward -Z."
    )
    elevation: Annotated[float, Field(ge=-90, le=90)] = Field(
        20.0, description="Degrees above the horizontal plane."
    )
    projection: Literal["perspective", "orthographic"] = Field(
        "perspective", description="`orthographic` keeps parallel lines parallel (technical drawings)."
    )
    fov: Annotated[float, Field(ge=0.01, lt=180)] = Field(
        35.0, description="Vertical field of view in degrees (perspective only)."
    )
    margin: Annotated[float, Field(ge=1, le=10)] = Field(
        1.1, description="Auto-fit: the bounding sphere fills 1/margin of the smaller image side."
    )
    eye: Vec3 | None = Field(
        None,
        description="Explicit eye in the mesh's own coordinates; turns auto-fit off "
        "(azimuth, elevation and margin are then not allowed).",
    )
    target: Vec3 | None = Field(None, description="Point looked at (default: bounding-box center).")
    up: Vec3 | None = Field(None, description="Up vector (default +Y).")

    @model_validator(mode="after")
    def _explicit_is_consistent(self) -> Self:
        vectors = [v for v in (self.eye, self.target, self.up) if v is not None]
        if any(not all(math.isfinite(c) for c in v) for v in vectors):
            raise ValueError("camera vectors must be finite numbers")
        if self.eye is None:
            if self.target is not None or self.up is not None:
                raise ValueError("camera.target and camera.up need camera.eye")
            return self
        # Compared with the defaults (not model_fields_set) so a dumped request re-validates.
        orbit = {
            name for name in ("azimuth", "elevation", "margin")
            if getattr(self, name) != type(self).model_fields[name].default
        }
        if orbit:
            raise ValueError(
                f"camera.eye is explicit, so {', '.join(sorted(orbit))} would be ignored: remove them"
            )
        if self.target is not None and self.eye == self.target:
            raise ValueError("camera.eye and camera.target must differ")
        if self.up is not None and not any(self.up):
            raise ValueError("camera.up must not be the zero vector")
        return self


class Light(Strict):
    direction: Vec3 = Field(
        default_factory=lambda: [-0.45, 0.6, 1.0],
        description="Direction toward the light (normalised by the renderer).",
    )
    space: Literal["view", "world"] = Field(
        "view", description="`view`: fixed to the camera (x right, y up, +z toward the viewer)."
    )

    @model_validator(mode="after")
    def _nonzero(self) -> Self:
        if not all(math.isfinite(c) for c in self.direction) or not any(self.direction):
            raise ValueError("light.direction must be a finite, non-zero vector")
        return self
