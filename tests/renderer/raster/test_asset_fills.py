"""Fills in the asset's own colors (``fill.source``), against independent oracles.

The oracle casts a ray through each pixel centre (trimesh's ray module, from the PNG's own
provenance matrices), interpolates the hit face's corner colors and UVs at the hit point and
samples the texture bilinearly in numpy: what the asset says the pixel is, computed without GL.
"""

from __future__ import annotations

import json
import sys
from pathlib import Path
from typing import Any

import numpy as np
import pytest
import trimesh

sys.path.append(str(Path(__file__).resolve().parents[2]))  # tests/: assetgen, meshgen
import PIL.Image  # noqa: E402
from assetgen import (  # noqa: E402
    QUAD_UV,
    RED_FACTOR,
    colored_3mf,
    edit_glb,
    export,
    masked_glb,
    pbr,
    quad,
    textured,
    two_material_glb,
    vertex_colored_ply,
)
from meshgen import CUBE_CORNERS, CUBE_QUADS  # noqa: E402

from api_schemas.request import RenderRequest  # noqa: E402
from renderer import Renderer  # noqa: E402
from renderer.assets import Wrap  # noqa: E402
from renderer.mesh import Mesh  # noqa: E402
from renderer.prepared import PreparedMesh  # noqa: E402
from renderer.raster.png import read_png_text  # noqa: E402

NO_LINES = {"silhouette": {"enabled": False}, "crease": {"enabled": False}, "boundary": {"enabled": False}}
SIZE = 96


def render(renderer: Renderer, prepared: PreparedMesh, params: dict[str, Any]) -> tuple[np.ndarray, dict[str, Any]]:
    request = RenderRequest.model_validate({
        "camera": {"azimuth": 35, "elevation": 25}, "lines": NO_LINES,
        **params, "output": {**params.get("output", {}), "width": SIZE, "height": SIZE, "antialias": 1},
    })
    result = renderer.render(prepared, request)
    return result.image, json.loads(read_png_text(result.png())["inkmesh"])


def cast(mesh: Mesh, meta: dict[str, Any]) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """Per pixel centre: the face hit (-1: none) and the hit point, (h*w,) and (h*w, 3)."""
    inverse = np.linalg.inv(np.array(meta["projection"]) @ np.array(meta["view"]))
    j, i = np.mgrid[0:SIZE, 0:SIZE]
    ndc = np.stack([(i + 0.5) / SIZE * 2 - 1, 1 - (j + 0.5) / SIZE * 2], axis=-1).reshape(-1, 2)
    ends = []
    for z in (-1.0, 1.0):
        clip = np.c_[ndc, np.full(len(ndc), z), np.ones(len(ndc))] @ inverse.T
        ends.append(clip[:, :3] / clip[:, 3:])
    origins, directions = ends[0], ends[1] - ends[0]
    tm = trimesh.Trimesh(mesh.vertices, mesh.faces, process=False)
    face, ray, location = tm.ray.intersects_id(origins, directions, multiple_hits=False, return_locations=True)
    hit = np.full(len(ndc), -1)
    points = np.zeros((len(ndc), 3))
    hit[ray], points[ray] = face, location
    return hit, points, tm.triangles


def bary(triangles: np.ndarray, face: np.ndarray, points: np.ndarray) -> np.ndarray:
    return trimesh.triangles.points_to_barycentric(triangles[face], points)


def bilinear(pixels: np.ndarray, uv: np.ndarray) -> np.ndarray:
    """GL_LINEAR with GL_REPEAT at ``uv`` (n, 2), row 0 = v 0: (n, 4) float 0..255."""
    h, w = pixels.shape[:2]
    x, y = uv[:, 0] * w - 0.5, uv[:, 1] * h - 0.5
    x0, y0 = np.floor(x).astype(int), np.floor(y).astype(int)
    fx, fy = (x - x0)[:, None], (y - y0)[:, None]
    p = pixels.astype(np.float64)

    def at(yy: np.ndarray, xx: np.ndarray) -> np.ndarray:
        return p[yy % h, xx % w]

    top = at(y0, x0) * (1 - fx) + at(y0, x0 + 1) * fx
    bottom = at(y0 + 1, x0) * (1 - fx) + at(y0 + 1, x0 + 1) * fx
    out: np.ndarray = top * (1 - fy) + bottom * fy
    return out


def interior(hit: np.ndarray) -> np.ndarray:
    """Pixels whose 3x3 neighbourhood all hit the same face (no edge, no outline)."""
    grid = np.pad(hit.reshape(SIZE, SIZE), 1, constant_values=-2)
    same = np.ones((SIZE, SIZE), bool)
    for dy in (-1, 0, 1):
        for dx in (-1, 0, 1):
            same &= grid[1 + dy : 1 + dy + SIZE, 1 + dx : 1 + dx + SIZE] == grid[1:-1, 1:-1]
    keep: np.ndarray = same.ravel() & (hit >= 0)
    return keep


def expected_flat(mesh: Mesh, hit: np.ndarray, points: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """(n, 3) 0..255: base color x texture x vertex color at each hit (rows with hit >= 0)."""
    face = hit[hit >= 0]
    w = bary(triangles, face, points[hit >= 0])
    color = np.ones((len(face), 4))
    if mesh.corner_color is not None:
        color *= np.einsum("nk,nkc->nc", w, mesh.corner_color[face])
    for m_index, material in enumerate(mesh.materials):
        on = mesh.face_material[face] == m_index
        color[on] *= material.base_color
        if material.texture is not None and mesh.corner_uv is not None:
            uv = np.einsum("nk,nkc->nc", w[on], mesh.corner_uv[face[on]])
            uv = (np.c_[uv, np.ones(len(uv))] @ material.texture.uv_transform.T)[:, :2]
            color[on] *= bilinear(material.texture.pixels, uv) / 255
    out: np.ndarray = color[:, :3] * 255
    return out


ASSETS = {"vertex-colored ply": lambda: (vertex_colored_ply(), "cube.ply"),
          "textured two-material glb": lambda: (two_material_glb(), "a.glb"),
          "colored 3mf": lambda: (colored_3mf()[0], "part.3mf")}


@pytest.mark.parametrize("asset", list(ASSETS))
def test_flat_is_the_asset_color_at_every_interior_pixel(renderer: Renderer, asset: str) -> None:
    data, name = ASSETS[asset]()
    prepared = renderer.load(data, name)
    image, meta = render(renderer, prepared, {"fill": {"mode": "flat"}})
    hit, points, triangles = cast(prepared.mesh, meta)
    keep = interior(hit)
    expected = expected_flat(prepared.mesh, hit, points, triangles)[keep[hit >= 0]]
    got = image.reshape(-1, 4)[keep, :3].astype(np.float64)
    within = (np.abs(got - expected) <= 24).all(axis=1)
    assert keep.sum() > 500 and within.mean() >= 0.95, within.mean()


def test_uniform_source_ignores_the_asset_and_auto_equals_asset_here(renderer: Renderer) -> None:
    prepared = renderer.load(vertex_colored_ply(), "cube.ply")
    uniform, meta = render(renderer, prepared, {"fill": {"mode": "flat", "color": "#3366cc", "source": "uniform"}})
    covered = interior(cast(prepared.mesh, meta)[0]).reshape(SIZE, SIZE)
    assert covered.sum() > 500 and np.all(uniform[covered][:, :3] == [0x33, 0x66, 0xCC])
    auto, _ = render(renderer, prepared, {"fill": {"mode": "flat"}})
    asset, _ = render(renderer, prepared, {"fill": {"mode": "flat", "source": "asset"}})
    assert np.array_equal(auto, asset) and not np.array_equal(auto, uniform)
    assert len(np.unique(auto[covered][:, :3], axis=0)) > 100  # interpolated vertex colors


def test_toon_nearest_gives_count_levels_of_each_material_color(renderer: Renderer) -> None:
    prepared = renderer.load(two_material_glb(), "a.glb")
    tones = {"count": 4, "dark": 0.3}
    image, meta = render(renderer, prepared, {
        "camera": {"azimuth": 200, "elevation": 35}, "light": {"direction": [0.3, 0.9, 0.4], "space": "world"},
        "fill": {"mode": "toon", "tones": tones, "ramp_filter": "nearest", "specular": {"enabled": False}},
    })
    hit, _, _ = cast(prepared.mesh, meta)
    red = prepared.mesh.materials.index(next(m for m in prepared.mesh.materials if m.name == "red"))
    box = interior(hit) & (prepared.mesh.face_material[np.maximum(hit, 0)] == red)
    colors = np.unique(image.reshape(-1, 4)[box, :3], axis=0)
    profile = np.linspace(0.3, 1.0, 4)
    allowed = np.round(np.outer(profile, np.array(RED_FACTOR[:3])) * 255)
    assert 2 <= len(colors) <= 4, colors  # the faces a box shows fall in a few of the 4 bands
    assert all(np.abs(allowed - c).max(axis=1).min() <= 1 for c in colors), (colors, allowed)


def two_color_sphere() -> tuple[bytes, list[tuple[float, float, float, float]]]:
    """An icosphere whose halves (x < 0, x > 0 by face centroid) are two materials."""
    sphere = trimesh.creation.icosphere(subdivisions=3)
    colors = [(0.8, 0.2, 0.2, 1.0), (0.2, 0.4, 0.8, 1.0)]
    scene = trimesh.Scene()
    left = sphere.triangles_center[:, 0] < 0
    for k, faces in enumerate((left, ~left)):
        half = sphere.submesh([np.flatnonzero(faces)], append=True)
        half.visual = trimesh.visual.TextureVisuals(
            material=trimesh.visual.material.PBRMaterial(name=f"half{k}", baseColorFactor=colors[k]))
        scene.add_geometry(half, node_name=f"half{k}")
    return bytes(scene.export(file_type="glb")), colors


def test_toon_nearest_gives_exactly_count_levels_per_material(renderer: Renderer) -> None:
    data, factors = two_color_sphere()
    prepared = renderer.load(data, "halves.glb")
    # lit from above: each half shows every band from the lit top to the unlit bottom
    image, meta = render(renderer, prepared, {
        "camera": {"azimuth": 0, "elevation": 0}, "light": {"direction": [0.0, 1.0, 0.3], "space": "view"},
        "fill": {"mode": "toon", "tones": {"count": 4, "dark": 0.3}, "ramp_filter": "nearest",
                 "specular": {"enabled": False}},
    })
    hit, _, _ = cast(prepared.mesh, meta)
    keep = interior(hit)
    profile = np.linspace(0.3, 1.0, 4)
    for k, material in enumerate(prepared.mesh.materials):
        on = keep & (prepared.mesh.face_material[np.maximum(hit, 0)] == k)
        colors = np.unique(image.reshape(-1, 4)[on, :3], axis=0)
        expected = np.round(np.outer(profile, np.array(material.base_color[:3])) * 255)
        assert len(colors) == 4, (material.name, colors)
        assert np.abs(np.sort(colors, axis=0) - np.sort(expected, axis=0)).max() <= 1, (colors, expected)
    assert {m.base_color for m in prepared.mesh.materials} == {tuple(f) for f in factors}


def test_masked_texels_are_not_drawn(renderer: Renderer) -> None:
    glb, pixels = masked_glb(cutoff=0.3)
    prepared = renderer.load(glb, "leaf.glb")
    image, meta = render(renderer, prepared, {"camera": {"azimuth": 0, "elevation": 0}, "fill": {"mode": "flat"},
                                              "output": {"background": "transparent"}})
    hit, points, triangles = cast(prepared.mesh, meta)
    keep = interior(hit)
    face = hit[keep]
    w = bary(triangles, face, points[keep])
    u = np.einsum("nk,nkc->nc", w, prepared.mesh.corner_uv[face])[:, 0]
    alpha = image.reshape(-1, 4)[keep, 3]
    clear, solid = u < 0.45, u > 0.55  # the texture's left half has alpha 0, its right half 255
    assert clear.sum() > 200 and solid.sum() > 200
    assert np.all(alpha[clear] == 0) and np.all(alpha[solid] == 255)
    assert pixels[:, :4, 3].max() == 0


def test_material_boundaries_are_the_edges_between_materials() -> None:
    # a cube whose top and bottom quads use material b: the boundary is their two rims
    lines = [f"v {x:g} {y:g} {z:g}" for x, y, z in CUBE_CORNERS]
    for name, quads in (("a", CUBE_QUADS[:2].tolist() + CUBE_QUADS[4:].tolist()), ("b", CUBE_QUADS[2:4].tolist())):
        lines.append(f"usemtl {name}")
        lines += ["f " + " ".join(str(i + 1) for i in q) for q in quads]
    r = Renderer()
    prepared = r.load("\n".join(lines).encode(), "cube.obj")
    r.close()
    edges = prepared.material_boundary
    assert len(edges) == 8
    y = prepared.mesh.vertices[:, 1]
    assert np.all(y[edges[:, 0]] == y[edges[:, 1]])  # each rim edge lies in the plane y = +-1


@pytest.mark.parametrize("method", ["polygon_offset", "texture", "stencil"])
def test_every_wireframe_method_draws_the_asset_colors(renderer: Renderer, method: str) -> None:
    prepared = renderer.load(vertex_colored_ply(), "cube.ply")
    flat, meta = render(renderer, prepared, {"fill": {"mode": "flat"}})
    wired, _ = render(renderer, prepared, {"fill": {"mode": "flat"},
                                           "lines": {"wireframe": {"enabled": True, "method": method}}})
    hit = cast(prepared.mesh, meta)[0]
    # away from every edge (the wire) the surface is the plain asset-colored fill, pixel for pixel
    keep = interior(hit)
    edges = np.pad(hit.reshape(SIZE, SIZE), 3, constant_values=-2)
    far = np.ones((SIZE, SIZE), bool)
    for dy in range(-3, 4):
        for dx in range(-3, 4):
            far &= edges[3 + dy : 3 + dy + SIZE, 3 + dx : 3 + dx + SIZE] == edges[3:-3, 3:-3]
    far = far.ravel() & keep
    assert far.sum() > 300
    assert np.abs(wired.reshape(-1, 4)[far].astype(int) - flat.reshape(-1, 4)[far].astype(int)).max() <= 1
    assert len(np.unique(wired.reshape(-1, 4)[far, :3], axis=0)) > 50  # interpolated vertex colors


@pytest.mark.parametrize(("preset", "paper"), [("ink", (255, 255, 255)), ("sketch", (0xFB, 0xF8, 0xF0))])
def test_paper_presets_keep_their_paper_on_a_colored_asset(renderer: Renderer, preset: str, paper: tuple[int, ...]) -> None:
    prepared = renderer.load(vertex_colored_ply(), "cube.ply")
    image, meta = render(renderer, prepared, {"preset": preset})
    keep = interior(cast(prepared.mesh, meta)[0])
    on_paper = (image.reshape(-1, 4)[keep, :3] == paper).all(axis=1).mean()
    assert on_paper > 0.9, on_paper  # the fill is the paper (lines cross a few pixels), not the vertex colors


# a 4 x 1 texture, read NEAREST: texel column k has a color of its own
STRIPES = np.array([[[230, 30, 30, 255], [30, 200, 30, 255], [30, 30, 230, 255], [230, 200, 30, 255]]], np.uint8)


def wrapped(u: np.ndarray, wrap: Wrap) -> np.ndarray:
    """GL's wrap of texture coordinate ``u`` to [0, 1] (the oracle: the GL spec's formulas)."""
    if wrap is Wrap.REPEAT:
        return u - np.floor(u)
    if wrap is Wrap.MIRRORED_REPEAT:
        t = np.mod(u, 2.0)
        return np.where(t > 1.0, 2.0 - t, t)
    return np.clip(u, 0.0, 1.0)


@pytest.mark.parametrize("wrap", list(Wrap))
def test_the_samplers_wrap_mode_reads_uvs_outside_the_unit_square(renderer: Renderer, wrap: Wrap) -> None:
    """The quad's UVs run from -1 to 2 in u: each wrap mode repeats, mirrors or clamps the
    stripes as the GL spec says, texel for texel, at every interior pixel."""
    uv = np.c_[QUAD_UV[:, 0] * 3 - 1, QUAD_UV[:, 1]]
    material = pbr(name="stripes", baseColorTexture=PIL.Image.fromarray(STRIPES, "RGBA"))

    def edit(doc: dict[str, Any]) -> None:
        doc["samplers"] = [{"wrapS": int(wrap), "wrapT": int(wrap), "minFilter": 9728, "magFilter": 9728}]
        doc["textures"][0]["sampler"] = 0

    glb = edit_glb(export(trimesh.Scene(textured(quad(), uv, material)), "glb"), edit)
    prepared = renderer.load(glb, f"stripes-{wrap.name}.glb")
    image, meta = render(renderer, prepared, {"camera": {"azimuth": 0, "elevation": 0, "projection": "orthographic"},
                                              "fill": {"mode": "flat"}})
    hit, points, triangles = cast(prepared.mesh, meta)
    keep = interior(hit)
    face = hit[keep]
    u = np.einsum("nk,nkc->nc", bary(triangles, face, points[keep]), prepared.mesh.corner_uv[face])[:, 0]
    x = wrapped(u, wrap) * STRIPES.shape[1]
    raw = u * STRIPES.shape[1]  # texel borders (and a mirror's folds) at whole numbers, in every mode
    clear = np.abs(raw - np.round(raw)) > 0.1
    column = np.minimum(np.floor(x), STRIPES.shape[1] - 1).astype(int)[clear]
    got = image.reshape(-1, 4)[keep, :3][clear].astype(int)
    assert clear.sum() > 1500
    np.testing.assert_array_equal(got, STRIPES[0, column, :3])
    # every mode is told apart from the others: the u < 0 third differs between all three
    assert len({tuple(c) for c in got[u[clear] < -0.1]}) >= (1 if wrap is Wrap.CLAMP_TO_EDGE else 4)
