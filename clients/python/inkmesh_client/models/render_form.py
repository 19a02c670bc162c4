from __future__ import annotations

import json
from collections.abc import Mapping
from io import BytesIO
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define
from attrs import field as _attrs_field

from .. import types
from ..types import UNSET, File, Unset

if TYPE_CHECKING:
    from ..models.render_request import RenderRequest


T = TypeVar("T", bound="RenderForm")


@_attrs_define
class RenderForm:
    """
    Attributes:
        mesh (File): Mesh file: OBJ, STL, PLY, OFF, GLB, glTF (buffers embedded), 3MF, or a .zip holding a model and the
            files it references (OBJ + MTL + images, glTF + .bin + images). The file name's extension names the format.
        params (RenderRequest | Unset): Everything that decides a render. Every field has a default; a preset's fields
            sit
            under the caller's (deep merge), so ``{"preset": "technical", "output": {"width": 512}}``
            is the technical preset at 512 px wide.
        format_ (str | Unset): Mesh format (`obj`, `stl`, ...) when the file name has no usable extension.
        model (str | Unset): In a .zip upload holding more than one model file: the path of the one to use, as in the
            archive. A single-file upload is its own model: there the field has no effect.
    """

    mesh: File
    params: RenderRequest | Unset = UNSET
    format_: str | Unset = UNSET
    model: str | Unset = UNSET
    additional_properties: dict[str, Any] = _attrs_field(init=False, factory=dict)

    def to_dict(self) -> dict[str, Any]:
        mesh = self.mesh.to_tuple()

        params: dict[str, Any] | Unset = UNSET
        if not isinstance(self.params, Unset):
            params = self.params.to_dict()

        format_ = self.format_

        model = self.model

        field_dict: dict[str, Any] = {}
        field_dict.update(self.additional_properties)
        field_dict.update(
            {
                "mesh": mesh,
            }
        )
        if params is not UNSET:
            field_dict["params"] = params
        if format_ is not UNSET:
            field_dict["format"] = format_
        if model is not UNSET:
            field_dict["model"] = model

        return field_dict

    def to_multipart(self) -> types.RequestFiles:
        files: types.RequestFiles = []

        files.append(("mesh", self.mesh.to_tuple()))

        if not isinstance(self.params, Unset):
            files.append(
                (
                    "params",
                    (
                        None,
                        json.dumps(self.params.to_dict()).encode(),
                        "application/json",
                    ),
                )
            )

        if not isinstance(self.format_, Unset):
            files.append(("format", (None, str(self.format_).encode(), "text/plain")))

        if not isinstance(self.model, Unset):
            files.append(("model", (None, str(self.model).encode(), "text/plain")))

        for prop_name, prop in self.additional_properties.items():
            files.append((prop_name, (None, str(prop).encode(), "text/plain")))

        return files

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.render_request import RenderRequest

        d = dict(src_dict)
        mesh = File(payload=BytesIO(d.pop("mesh")))

        _params = d.pop("params", UNSET)
        params: RenderRequest | Unset
        if isinstance(_params, Unset):
            params = UNSET
        else:
            params = RenderRequest.from_dict(_params)

        format_ = d.pop("format", UNSET)

        model = d.pop("model", UNSET)

        render_form = cls(
            mesh=mesh,
            params=params,
            format_=format_,
            model=model,
        )

        render_form.additional_properties = d
        return render_form

    @property
    def additional_keys(self) -> list[str]:
        return list(self.additional_properties.keys())

    def __getitem__(self, key: str) -> Any:
        return self.additional_properties[key]

    def __setitem__(self, key: str, value: Any) -> None:
        self.additional_properties[key] = value

    def __delitem__(self, key: str) -> None:
        del self.additional_properties[key]

    def __contains__(self, key: str) -> bool:
        return key in self.additional_properties
