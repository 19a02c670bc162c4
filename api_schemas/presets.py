"""Named presets: partial requests merged under the caller's fields.

A preset is written as the fields it changes from the schema defaults; ``GET /v1/presets``
returns each one resolved into a full RenderRequest.
"""

from __future__ import annotations

from typing import Any, Literal

PresetName = Literal["toon", "hidden_line", "halo", "wireframe", "technical", "lambert", "flat", "engraving",
                     "plotter", "three_view", "blueprint", "ink", "sketch"]

# Discriminated unions, by path, and their tag: when caller and base disagree on the tag,
# the caller's subtree replaces the base's instead of merging into it (a backface_fill
# ``offset`` must not leak into an object_space silhouette, nor toon tones into lambert).
_UNIONS: dict[tuple[str, ...], str] = {("fill",): "mode", ("lines", "silhouette"): "method"}

# What every request starts from before a preset or the caller's fields apply, so that a
# partial subtree such as ``{"lines": {"silhouette": {"width": 3}}}`` still names its method.
BASE: dict[str, Any] = {
    "fill": {"mode": "toon"},
    "lines": {"silhouette": {"method": "object_space"}},
}

PRESETS: dict[str, dict[str, Any]] = {
    "toon": {},
    "lambert": {
        "fill": {"mode": "lambert"},
        "lines": {"silhouette": {"enabled": False}, "crease": {"enabled": False},
                  "boundary": {"enabled": False}},
    },
    "flat": {
        "fill": {"mode": "flat"},
        "lines": {"crease": {"enabled": False}, "boundary": {"enabled": False}},
    },
    "hidden_line": {
        "fill": {"mode": "none"},
        "lines": {
            "silhouette": {"width": 1.5},
            "crease": {"angle": 40.0, "width": 1.5},
            "hidden": {"mode": "dashed"},
        },
    },
    "halo": {
        "fill": {"mode": "none"},
        "lines": {
            "silhouette": {"width": 1.5},
            "crease": {"width": 1.5},
            "hidden": {"mode": "show", "color": "#000000", "width": 1.5},
            "halo": {"width": 3.0},
        },
    },
    "wireframe": {
        "lines": {"wireframe": {"enabled": True, "method": "polygon_offset", "width": 1.0,
                                "color": "#202020"}},
    },
    "technical": {
        "fill": {"mode": "gooch"},
        "lines": {
            "silhouette": {"width": 2.0},
            "crease": {"angle": 35.0, "width": 1.5},
            "material_boundary": {"enabled": True, "width": 1.5},
            "hidden": {"mode": "dashed", "color": "#5a5a5a"},
        },
    },
    # hatching that follows the form (plane sections, five bands, the two darkest crossed)
    # under the contour and the creases
    "engraving": {
        "fill": {"mode": "hatch", "space": "object", "bands": 5, "width": 0.8,
                 "spacing": [3.0, 3.5, 4.5, 6.0, 0.0], "angles": [30.0, 30.0, 30.0, 30.0, 30.0],
                 "cross_from": 2},
        "lines": {"silhouette": {"width": 2.0}, "crease": {"angle": 45.0, "width": 1.0}},
    },
    # a pen plotter's SVG: lines and screen hatching, on A4 in mm, pen order optimized
    "plotter": {
        "output": {"format": "svg", "svg_fill": "vector", "units": "mm", "page": "A4", "margin": 15.0,
                   "pen_order": "optimize"},
        "fill": {"mode": "hatch", "space": "screen", "width": 1.0},
        "lines": {"silhouette": {"width": 1.5}, "crease": {"width": 1.0}, "boundary": {"width": 1.0}},
    },
    # a drawing sheet: orthographic front, top and right views, one scale, hidden lines dashed
    "three_view": {
        "fill": {"mode": "none"},
        "lines": {
            "silhouette": {"width": 1.5},
            "crease": {"angle": 30.0, "width": 1.0},
            "hidden": {"mode": "dashed", "width": 0.75},
        },
        "output": {"projection_method": "third_angle"},
    },
    # Pen and ink: smooth contours, tapered at both ends, thinner with distance.
    "ink": {
        "fill": {"mode": "flat", "color": "#ffffff", "source": "uniform"},  # paper, whatever the asset's colors
        "lines": {
            "silhouette": {"method": "smooth", "width": 3.0, "stroke": {
                "taper": {"start": 24.0, "end": 24.0}, "thickness_by_depth": {"near": 1.4, "far": 0.5}}},
            "crease": {"width": 1.5, "stroke": {
                "taper": {"start": 12.0, "end": 12.0}, "thickness_by_depth": {"near": 1.3, "far": 0.5}}},
            "boundary": {"width": 1.5, "stroke": {"taper": {"start": 12.0, "end": 12.0}}},
        },
    },
    # Pencil: several noisy passes per stroke on paper, hidden lines faint.
    "sketch": {
        "output": {"background": "#fbf8f0"},
        "fill": {"mode": "flat", "color": "#fbf8f0", "source": "uniform"},  # paper, whatever the asset's colors
        "lines": {
            "silhouette": {"width": 1.4, "color": "#303030", "stroke": {
                "sketch": {"amplitude": 1.5, "wavelength": 50.0, "passes": 3, "seed": 1},
                "taper": {"start": 10.0, "end": 10.0}, "opacity": 0.7}},
            "crease": {"width": 1.0, "color": "#303030", "stroke": {
                "sketch": {"amplitude": 1.2, "wavelength": 40.0, "passes": 2, "seed": 2}, "opacity": 0.6}},
            "boundary": {"width": 1.0, "color": "#303030", "stroke": {
                "sketch": {"amplitude": 1.2, "wavelength": 40.0, "passes": 2, "seed": 3}, "opacity": 0.6}},
            "hidden": {"mode": "faint", "color": "#cfcabf", "width": 1.0},
        },
    },
    # White on blue; hidden lines one and two surfaces deep dashed, fainter the deeper, none
    # deeper still (occlusion levels).
    "blueprint": {
        "output": {"background": "#1d4f91"},
        "fill": {"mode": "none"},
        "lines": {
            "silhouette": {"color": "#ffffff", "width": 2.0},
            "crease": {"angle": 35.0, "color": "#ffffff", "width": 1.5},
            "boundary": {"color": "#ffffff", "width": 1.5},
            "hidden": {"mode": "dashed", "levels": 2, "style_by_level": [
                {"mode": "dashed", "color": "#dce8ff", "width": 1.2, "dash": 6.0},
                {"mode": "dashed", "color": "#8fb2e8", "width": 1.0, "dash": 3.0},
            ]},
        },
    },
}


def deep_merge(
    base: dict[str, Any], override: dict[str, Any], _path: tuple[str, ...] = ()
) -> dict[str, Any]:
    """``override`` on top of ``base``, recursively; a union whose tag changes is replaced."""
    tag = _UNIONS.get(_path)
    if tag is not None and tag in base and tag in override and base[tag] != override[tag]:
        return dict(override)
    out = dict(base)
    for key, value in override.items():
        if isinstance(value, dict) and isinstance(out.get(key), dict):
            out[key] = deep_merge(out[key], value, (*_path, key))
        else:
            out[key] = value
    return out
