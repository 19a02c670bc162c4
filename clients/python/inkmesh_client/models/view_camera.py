from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.view_camera_projection import (
    ViewCameraProjection,
    check_view_camera_projection,
)
from ..types import UNSET, Unset

T = TypeVar("T", bound="ViewCamera")


@_attrs_define
class ViewCamera:
    """A ``camera`` (same fields, same defaults) with the name its tile, SVG group
    (``view-<name>``) and sprite frame carry.

        Attributes:
            azimuth (float | Unset): Degrees around the up (+Y) axis; 0 looks from +Z toward -Z. Default: 35.0.
            elevation (float | Unset): Degrees above the horizontal plane. Default: 20.0.
            projection (ViewCameraProjection | Unset): `orthographic` keeps parallel lines parallel (technical drawings).
                Default: 'perspective'.
            fov (float | Unset): Vertical field of view in degrees (perspective only). Default: 35.0.
            margin (float | Unset): Auto-fit: the bounding sphere fills 1/margin of the smaller image side. Default: 1.1.
            eye (list[float] | None | Unset): Explicit eye in the mesh's own coordinates; turns auto-fit off (azimuth,
                elevation and margin are then not allowed).
            target (list[float] | None | Unset): Point looked at (default: bounding-box center).
            up (list[float] | None | Unset): Up vector (default +Y).
            name (None | str | Unset): The view's name (default: its index, `0`, `1`, ...); names must differ.
    """

    azimuth: float | Unset = 35.0
    elevation: float | Unset = 20.0
    projection: ViewCameraProjection | Unset = "perspective"
    fov: float | Unset = 35.0
    margin: float | Unset = 1.1
    eye: list[float] | None | Unset = UNSET
    target: list[float] | None | Unset = UNSET
    up: list[float] | None | Unset = UNSET
    name: None | str | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        azimuth = self.azimuth

        elevation = self.elevation

        projection: str | Unset = UNSET
        if not isinstance(self.projection, Unset):
            projection = self.projection

        fov = self.fov

        margin = self.margin

        eye: list[float] | None | Unset
        if isinstance(self.eye, Unset):
            eye = UNSET
        elif isinstance(self.eye, list):
            eye = self.eye

        else:
            eye = self.eye

        target: list[float] | None | Unset
        if isinstance(self.target, Unset):
            target = UNSET
        elif isinstance(self.target, list):
            target = self.target

        else:
            target = self.target

        up: list[float] | None | Unset
        if isinstance(self.up, Unset):
            up = UNSET
        elif isinstance(self.up, list):
            up = self.up

        else:
            up = self.up

        name: None | str | Unset
        if isinstance(self.name, Unset):
            name = UNSET
        else:
            name = self.name

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if azimuth is not UNSET:
            field_dict["azimuth"] = azimuth
        if elevation is not UNSET:
            field_dict["elevation"] = elevation
        if projection is not UNSET:
            field_dict["projection"] = projection
        if fov is not UNSET:
            field_dict["fov"] = fov
        if margin is not UNSET:
            field_dict["margin"] = margin
        if eye is not UNSET:
            field_dict["eye"] = eye
        if target is not UNSET:
            field_dict["target"] = target
        if up is not UNSET:
            field_dict["up"] = up
        if name is not UNSET:
            field_dict["name"] = name

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        azimuth = d.pop("azimuth", UNSET)

        elevation = d.pop("elevation", UNSET)

        _projection = d.pop("projection", UNSET)
        projection: ViewCameraProjection | Unset
        if isinstance(_projection, Unset):
            projection = UNSET
        else:
            projection = check_view_camera_projection(_projection)

        fov = d.pop("fov", UNSET)

        margin = d.pop("margin", UNSET)

        def _parse_eye(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                eye_type_0 = cast(list[float], data)

                return eye_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        eye = _parse_eye(d.pop("eye", UNSET))

        def _parse_target(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                target_type_0 = cast(list[float], data)

                return target_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        target = _parse_target(d.pop("target", UNSET))

        def _parse_up(data: object) -> list[float] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                up_type_0 = cast(list[float], data)

                return up_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[float] | None | Unset, data)

        up = _parse_up(d.pop("up", UNSET))

        def _parse_name(data: object) -> None | str | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            return cast(None | str | Unset, data)

        name = _parse_name(d.pop("name", UNSET))

        view_camera = cls(
            azimuth=azimuth,
            elevation=elevation,
            projection=projection,
            fov=fov,
            margin=margin,
            eye=eye,
            target=target,
            up=up,
            name=name,
        )

        return view_camera
