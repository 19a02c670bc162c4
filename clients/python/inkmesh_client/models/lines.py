from __future__ import annotations

from collections.abc import Mapping
from typing import TYPE_CHECKING, Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

if TYPE_CHECKING:
    from ..models.backface_fill import BackfaceFill
    from ..models.backface_lines import BackfaceLines
    from ..models.boundary import Boundary
    from ..models.crease import Crease
    from ..models.halo import Halo
    from ..models.hidden import Hidden
    from ..models.image_space import ImageSpace
    from ..models.intersection import Intersection
    from ..models.light_contour import LightContour
    from ..models.material_boundary import MaterialBoundary
    from ..models.object_space import ObjectSpace
    from ..models.offset import Offset
    from ..models.smooth import Smooth
    from ..models.texture_silhouette import TextureSilhouette
    from ..models.wireframe import Wireframe


T = TypeVar("T", bound="Lines")


@_attrs_define
class Lines:
    """
    Attributes:
        silhouette (BackfaceFill | BackfaceLines | ImageSpace | ObjectSpace | Smooth | TextureSilhouette | Unset):
            Outline where the surface turns away; `method` picks the technique.
        crease (Crease | Unset):
        boundary (Boundary | Unset): Edges with a single face (holes, open borders).
        material_boundary (MaterialBoundary | Unset): Edges between faces of different materials or parts (Blender's
            "material borders").
        intersection (Intersection | Unset): Where surfaces of the mesh cross: two parts, or a surface through itself
            (triangle–
            triangle intersections, found once per mesh).
        light_contour (LightContour | Unset): The shadow terminator: where n·l = 0, interpolated across faces from the
            smooth vertex
            normals like the ``smooth`` silhouette, for the request's ``light``.
        wireframe (Wireframe | Unset):
        hidden (Hidden | Unset):
        halo (Halo | Unset):
        offset (Offset | Unset): glPolygonOffset(factor, units) used by every method that pushes the fill back.
    """

    silhouette: (
        BackfaceFill
        | BackfaceLines
        | ImageSpace
        | ObjectSpace
        | Smooth
        | TextureSilhouette
        | Unset
    ) = UNSET
    crease: Crease | Unset = UNSET
    boundary: Boundary | Unset = UNSET
    material_boundary: MaterialBoundary | Unset = UNSET
    intersection: Intersection | Unset = UNSET
    light_contour: LightContour | Unset = UNSET
    wireframe: Wireframe | Unset = UNSET
    hidden: Hidden | Unset = UNSET
    halo: Halo | Unset = UNSET
    offset: Offset | Unset = UNSET

    def to_dict(self) -> dict[str, Any]:
        from ..models.backface_fill import BackfaceFill
        from ..models.backface_lines import BackfaceLines
        from ..models.object_space import ObjectSpace
        from ..models.smooth import Smooth
        from ..models.texture_silhouette import TextureSilhouette

        silhouette: dict[str, Any] | Unset
        if isinstance(self.silhouette, Unset):
            silhouette = UNSET
        elif (
            isinstance(self.silhouette, ObjectSpace)
            or isinstance(self.silhouette, Smooth)
            or isinstance(self.silhouette, TextureSilhouette)
            or isinstance(self.silhouette, BackfaceLines)
            or isinstance(self.silhouette, BackfaceFill)
        ):
            silhouette = self.silhouette.to_dict()
        else:
            silhouette = self.silhouette.to_dict()

        crease: dict[str, Any] | Unset = UNSET
        if not isinstance(self.crease, Unset):
            crease = self.crease.to_dict()

        boundary: dict[str, Any] | Unset = UNSET
        if not isinstance(self.boundary, Unset):
            boundary = self.boundary.to_dict()

        material_boundary: dict[str, Any] | Unset = UNSET
        if not isinstance(self.material_boundary, Unset):
            material_boundary = self.material_boundary.to_dict()

        intersection: dict[str, Any] | Unset = UNSET
        if not isinstance(self.intersection, Unset):
            intersection = self.intersection.to_dict()

        light_contour: dict[str, Any] | Unset = UNSET
        if not isinstance(self.light_contour, Unset):
            light_contour = self.light_contour.to_dict()

        wireframe: dict[str, Any] | Unset = UNSET
        if not isinstance(self.wireframe, Unset):
            wireframe = self.wireframe.to_dict()

        hidden: dict[str, Any] | Unset = UNSET
        if not isinstance(self.hidden, Unset):
            hidden = self.hidden.to_dict()

        halo: dict[str, Any] | Unset = UNSET
        if not isinstance(self.halo, Unset):
            halo = self.halo.to_dict()

        offset: dict[str, Any] | Unset = UNSET
        if not isinstance(self.offset, Unset):
            offset = self.offset.to_dict()

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if silhouette is not UNSET:
            field_dict["silhouette"] = silhouette
        if crease is not UNSET:
            field_dict["crease"] = crease
        if boundary is not UNSET:
            field_dict["boundary"] = boundary
        if material_boundary is not UNSET:
            field_dict["material_boundary"] = material_boundary
        if intersection is not UNSET:
            field_dict["intersection"] = intersection
        if light_contour is not UNSET:
            field_dict["light_contour"] = light_contour
        if wireframe is not UNSET:
            field_dict["wireframe"] = wireframe
        if hidden is not UNSET:
            field_dict["hidden"] = hidden
        if halo is not UNSET:
            field_dict["halo"] = halo
        if offset is not UNSET:
            field_dict["offset"] = offset

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        from ..models.backface_fill import BackfaceFill
        from ..models.backface_lines import BackfaceLines
        from ..models.boundary import Boundary
        from ..models.crease import Crease
        from ..models.halo import Halo
        from ..models.hidden import Hidden
        from ..models.image_space import ImageSpace
        from ..models.intersection import Intersection
        from ..models.light_contour import LightContour
        from ..models.material_boundary import MaterialBoundary
        from ..models.object_space import ObjectSpace
        from ..models.offset import Offset
        from ..models.smooth import Smooth
        from ..models.texture_silhouette import TextureSilhouette
        from ..models.wireframe import Wireframe

        d = dict(src_dict)

        def _parse_silhouette(
            data: object,
        ) -> (
            BackfaceFill
            | BackfaceLines
            | ImageSpace
            | ObjectSpace
            | Smooth
            | TextureSilhouette
            | Unset
        ):
            if isinstance(data, Unset):
                return data
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                silhouette_type_0 = ObjectSpace.from_dict(data)

                return silhouette_type_0
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                silhouette_type_1 = Smooth.from_dict(data)

                return silhouette_type_1
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                silhouette_type_2 = TextureSilhouette.from_dict(data)

                return silhouette_type_2
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                silhouette_type_3 = BackfaceLines.from_dict(data)

                return silhouette_type_3
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            try:
                if not isinstance(data, dict):
                    raise TypeError()
                silhouette_type_4 = BackfaceFill.from_dict(data)

                return silhouette_type_4
            except (TypeError, ValueError, AttributeError, KeyError):
                pass
            if not isinstance(data, dict):
                raise TypeError()
            silhouette_type_5 = ImageSpace.from_dict(data)

            return silhouette_type_5

        silhouette = _parse_silhouette(d.pop("silhouette", UNSET))

        _crease = d.pop("crease", UNSET)
        crease: Crease | Unset
        if isinstance(_crease, Unset):
            crease = UNSET
        else:
            crease = Crease.from_dict(_crease)

        _boundary = d.pop("boundary", UNSET)
        boundary: Boundary | Unset
        if isinstance(_boundary, Unset):
            boundary = UNSET
        else:
            boundary = Boundary.from_dict(_boundary)

        _material_boundary = d.pop("material_boundary", UNSET)
        material_boundary: MaterialBoundary | Unset
        if isinstance(_material_boundary, Unset):
            material_boundary = UNSET
        else:
            material_boundary = MaterialBoundary.from_dict(_material_boundary)

        _intersection = d.pop("intersection", UNSET)
        intersection: Intersection | Unset
        if isinstance(_intersection, Unset):
            intersection = UNSET
        else:
            intersection = Intersection.from_dict(_intersection)

        _light_contour = d.pop("light_contour", UNSET)
        light_contour: LightContour | Unset
        if isinstance(_light_contour, Unset):
            light_contour = UNSET
        else:
            light_contour = LightContour.from_dict(_light_contour)

        _wireframe = d.pop("wireframe", UNSET)
        wireframe: Wireframe | Unset
        if isinstance(_wireframe, Unset):
            wireframe = UNSET
        else:
            wireframe = Wireframe.from_dict(_wireframe)

        _hidden = d.pop("hidden", UNSET)
        hidden: Hidden | Unset
        if isinstance(_hidden, Unset):
            hidden = UNSET
        else:
            hidden = Hidden.from_dict(_hidden)

        _halo = d.pop("halo", UNSET)
        halo: Halo | Unset
        if isinstance(_halo, Unset):
            halo = UNSET
        else:
            halo = Halo.from_dict(_halo)

        _offset = d.pop("offset", UNSET)
        offset: Offset | Unset
        if isinstance(_offset, Unset):
            offset = UNSET
        else:
            offset = Offset.from_dict(_offset)

        lines = cls(
            silhouette=silhouette,
            crease=crease,
            boundary=boundary,
            material_boundary=material_boundary,
            intersection=intersection,
            light_contour=light_contour,
            wireframe=wireframe,
            hidden=hidden,
            halo=halo,
            offset=offset,
        )

        return lines
