from __future__ import annotations

from collections.abc import Mapping
from typing import Any, Self, TypeVar

from attrs import define as _attrs_define

from ..types import UNSET, Unset

T = TypeVar("T", bound="Sketch")


@_attrs_define
class Sketch:
    """Freestyle-like spatial noise: each pass offset across the stroke by deterministic
    low-frequency noise, the passes drawn over each other.

        Attributes:
            amplitude (float | Unset): Largest offset in pixels. Default: 1.5.
            wavelength (float | Unset): Pixels along the stroke per wave. Default: 40.0.
            passes (int | Unset):  Default: 2.
            seed (int | Unset):  Default: 0.
    """

    amplitude: float | Unset = 1.5
    wavelength: float | Unset = 40.0
    passes: int | Unset = 2
    seed: int | Unset = 0

    def to_dict(self) -> dict[str, Any]:
        amplitude = self.amplitude

        wavelength = self.wavelength

        passes = self.passes

        seed = self.seed

        field_dict: dict[str, Any] = {}

        field_dict.update({})
        if amplitude is not UNSET:
            field_dict["amplitude"] = amplitude
        if wavelength is not UNSET:
            field_dict["wavelength"] = wavelength
        if passes is not UNSET:
            field_dict["passes"] = passes
        if seed is not UNSET:
            field_dict["seed"] = seed

        return field_dict

    @classmethod
    def from_dict(cls, src_dict: Mapping[str, Any]) -> Self:
        d = dict(src_dict)
        amplitude = d.pop("amplitude", UNSET)

        wavelength = d.pop("wavelength", UNSET)

        passes = d.pop("passes", UNSET)

        seed = d.pop("seed", UNSET)

        sketch = cls(
            amplitude=amplitude,
            wavelength=wavelength,
            passes=passes,
            seed=seed,
        )

        return sketch
