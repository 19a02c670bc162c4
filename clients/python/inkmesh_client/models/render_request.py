from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar, cast

from attrs import define as _attrs_define

from ..models.render_request_preset_type_0 import (
    RenderRequestPresetType0,
    check_render_request_preset_type_0,
)
from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.camera import Camera
    from ..models.flat_fill import FlatFill
    from ..models.gooch_fill import GoochFill
    from ..models.hatch_fill import HatchFill
    from ..models.lambert_fill import LambertFill
    from ..models.light import Light
    from ..models.lines import Lines
    from ..models.no_fill import NoFill
    from ..models.output import Output
    from ..models.toon_fill import ToonFill
    from ..models.turntable import Turntable
    from ..models.view_camera import ViewCamera


T = TypeVar("T", bound="RenderRequest")


@_attrs_define
class RenderRequest:
    """Everything that decides a render. Every field has a default; a preset's fields sit
    under the caller's (deep merge), so ``{"preset": "technical", "output": {"width": 512}}``
    is the technical preset at 512 px wide.

        Attributes:
            preset (None | RenderRequestPresetType0 | Unset): Named preset applied under the other fields (see GET
                /v1/presets).
            output (Output | Unset):
            camera (Camera | Unset): Orbit camera around the mesh's bounding sphere, or an explicit eye/target/up.
            light (Light | Unset):
            fill (FlatFill | GoochFill | HatchFill | LambertFill | NoFill | ToonFill | Unset): Surface shading; `mode` picks
                the model.
            lines (Lines | Unset):
            views (list[ViewCamera] | None | Unset): Several cameras instead of `camera`, each rendered with everything else
                of the request (the mesh is prepared once); `output.layout` says how they come back.
            turntable (None | Turntable | Unset): Evenly spaced orbit views all around the mesh instead of `camera`.
    """

    preset: None | RenderRequestPresetType0 | Unset = UNSET
    output: Output | Unset = UNSET
    camera: Camera | Unset = UNSET
    light: Light | Unset = UNSET
    fill: FlatFill | GoochFill | HatchFill | LambertFill | NoFill | ToonFill | Unset = (
        UNSET
    )
    lines: Lines | Unset = UNSET
    views: list[ViewCamera] | None | Unset = UNSET
    turntable: None | Turntable | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.flat_fill import FlatFill
        from ..models.gooch_fill import GoochFill
        from ..models.lambert_fill import LambertFill
        from ..models.no_fill import NoFill
        from ..models.toon_fill import ToonFill
        from ..models.turntable import Turntable

        preset: None | str | Unset
        if isinstance(self.preset, Unset):
            preset = UNSET
        elif isinstance(self.preset, str):
            preset = self.preset
        else:
            preset = self.preset

        output: dict[str, Any] | Unset = UNSET
        if not isinstance(self.output, Unset):
            output = self.output.to_dict()

        camera: dict[str, Any] | Unset = UNSET
        if not isinstance(self.camera, Unset):
            camera = self.camera.to_dict()

        light: dict[str, Any] | Unset = UNSET
        if not isinstance(self.light, Unset):
            light = self.light.to_dict()

        fill: dict[str, Any] | Unset
        if isinstance(self.fill, Unset):
            fill = UNSET
        elif (
            isinstance(self.fill, NoFill)
            or isinstance(self.fill, FlatFill)
            or isinstance(self.fill, LambertFill)
            or isinstance(self.fill, ToonFill)
            or isinstance(self.fill, GoochFill)
        ):
            fill = self.fill.to_dict()
        else:
            fill = self.fill.to_dict()

        lines: dict[str, Any] | Unset = UNSET
        if not isinstance(self.lines, Unset):
            lines = self.lines.to_dict()

        views: list[dict[str, Any]] | None | Unset
        if isinstance(self.views, Unset):
            views = UNSET
        elif isinstance(self.views, list):
            views = []
            for views_type_0_item_data in self.views:
                views_type_0_item = views_type_0_item_data.to_dict()
                views.append(views_type_0_item)

        else:
            views = self.views

        turntable: dict[str, Any] | None | Unset
        if isinstance(self.turntable, Unset):
            turntable = UNSET
        elif isinstance(self.turntable, Turntable):
            turntable = self.turntable.to_dict()
        else:
            turntable = self.turntable

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if preset is not UNSET:
            field_dict["preset"] = preset
        if output is not UNSET:
            field_dict["output"] = output
        if camera is not UNSET:
            field_dict["camera"] = camera
        if light is not UNSET:
            field_dict["light"] = light
        if fill is not UNSET:
            field_dict["fill"] = fill
        if lines is not UNSET:
            field_dict["lines"] = lines
        if views is not UNSET:
            field_dict["views"] = views
        if turntable is not UNSET:
            field_dict["turntable"] = turntable

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.camera import Camera
        from ..models.flat_fill import FlatFill
        from ..models.gooch_fill import GoochFill
        from ..models.hatch_fill import HatchFill
        from ..models.lambert_fill import LambertFill
        from ..models.light import Light
        from ..models.lines import Lines
        from ..models.no_fill import NoFill
        from ..models.output import Output
        from ..models.toon_fill import ToonFill
        from ..models.turntable import Turntable
        from ..models.view_camera import ViewCamera

        d = dict(src_dict)

        def _parse_preset(data: object) -> None | RenderRequestPresetType0 | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, str):
                    raise TypeError()
                preset_type_0 = check_render_request_preset_type_0(data)

                return preset_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | RenderRequestPresetType0 | Unset, data)

        preset = _parse_preset(d.pop("preset", UNSET))

        _output = d.pop("output", UNSET)
        output: Output | Unset
        if isinstance(_output, Unset):
            output = UNSET
        else:
            output = Output.from_dict(_output)

        _camera = d.pop("camera", UNSET)
        camera: Camera | Unset
        if isinstance(_camera, Unset):
            camera = UNSET
        else:
            camera = Camera.from_dict(_camera)

        _light = d.pop("light", UNSET)
        light: Light | Unset
        if isinstance(_light, Unset):
            light = UNSET
        else:
            light = Light.from_dict(_light)

        def _parse_fill(
            data: object,
        ) -> FlatFill | GoochFill | HatchFill | LambertFill | NoFill | ToonFill | Unset:
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fill_type_0 = NoFill.from_dict(data)

                return fill_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fill_type_1 = FlatFill.from_dict(data)

                return fill_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fill_type_2 = LambertFill.from_dict(data)

                return fill_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fill_type_3 = ToonFill.from_dict(data)

                return fill_type_3
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                fill_type_4 = GoochFill.from_dict(data)

                return fill_type_4
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            fill_type_5 = HatchFill.from_dict(data)

            return fill_type_5

        fill = _parse_fill(d.pop("fill", UNSET))

        _lines = d.pop("lines", UNSET)
        lines: Lines | Unset
        if isinstance(_lines, Unset):
            lines = UNSET
        else:
            lines = Lines.from_dict(_lines)

        def _parse_views(data: object) -> list[ViewCamera] | None | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, list):
                    raise TypeError()
                views_type_0 = []
                _views_type_0 = data
                for views_type_0_item_data in _views_type_0:
                    views_type_0_item = ViewCamera.from_dict(views_type_0_item_data)

                    views_type_0.append(views_type_0_item)

                return views_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(list[ViewCamera] | None | Unset, data)

        views = _parse_views(d.pop("views", UNSET))

        def _parse_turntable(data: object) -> None | Turntable | Unset:
            if data is None:
                return data
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                turntable_type_0 = Turntable.from_dict(data)

                return turntable_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            return cast(None | Turntable | Unset, data)

        turntable = _parse_turntable(d.pop("turntable", UNSET))

        render_request = cls(
            preset=preset,
            output=output,
            camera=camera,
            light=light,
            fill=fill,
            lines=lines,
            views=views,
            turntable=turntable,
        )

        return render_request
