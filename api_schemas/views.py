"""Many views in one request: named cameras (``views``) or a ``turntable``."""

from __future__ import annotations

from typing import Annotated

from pydantic import Field

from api_schemas.base import Strict
from api_schemas.camera import Camera

ViewName = Annotated[str, Field(pattern=r"^[a-z0-9][a-z0-9_-]{0,31}$",
                                description="Lower-case letters, digits, `-`, `_`; at most 32.")]
MAX_VIEWS = 64


class ViewCamera(Camera):
    """A ``camera`` (same fields, same defaults) with the name its tile, SVG group
    (``view-<name>``) and sprite frame carry."""

    name: ViewName | None = Field(None, description="The view's name (default: its index, `0`, `1`, ...); "
                                  "names must differ.")


class Turntable(Strict):
    """``frames`` orbit views all around the up (+Y) axis, evenly spaced, one elevation."""

    frames: Annotated[int, Field(ge=1, le=360)] = Field(36, description="Number of views (frames).")
    elevation: Annotated[float, Field(ge=-90, le=90)] = Field(20.0, description="Degrees above the horizontal plane.")
    start_azimuth: Annotated[float, Field(ge=-360, le=360)] = Field(
        0.0, description="Azimuth of the first frame, degrees; frame i is at start_azimuth + i × 360 / frames.")
