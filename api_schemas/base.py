"""The base models (requests: strict; responses) and the constrained types every schema reuses."""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field


class Strict(BaseModel):
    """Frozen, no unknown fields, no lax coercion (``false`` is not a number)."""

    model_config = ConfigDict(extra="forbid", frozen=True, strict=True)


class ResponseBody(BaseModel):
    """Frozen, no unknown fields; not strict: the service builds these bodies itself."""

    model_config = ConfigDict(extra="forbid", frozen=True)


Color = Annotated[
    str,
    Field(
        pattern=r"^#(?:[0-9a-fA-F]{3}|[0-9a-fA-F]{6}|[0-9a-fA-F]{8})$",
        description="CSS hex color: #rgb, #rrggbb or #rrggbbaa.",
        examples=["#000000", "#f0a040"],
    ),
]
Background = Color | Literal["transparent"]

Degrees = Annotated[float, Field(ge=0, le=180, description="Angle in degrees.")]
Pixels = Annotated[float, Field(gt=0, le=64, description="Width in pixels of the output image.")]
Unit = Annotated[float, Field(ge=0, le=1)]
Vec3 = Annotated[list[float], Field(min_length=3, max_length=3, description="[x, y, z]")]
