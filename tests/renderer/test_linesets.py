"""renderer.linesets: which edges each line type draws, on a cube whose edges are known."""

from __future__ import annotations

from pathlib import Path

import numpy as np
from meshgen import cube_obj, open_box_obj

from api_schemas.camera import Camera, Light
from api_schemas.lines import Lines
from renderer.camera import light_direction, make_view
from renderer.features import crease_edges
from renderer.linesets import line_sets
from renderer.mesh import load_mesh
from renderer.prepared import CREASE_ANGLES_KEPT, PreparedMesh

ALL = Lines.model_validate({"wireframe": {"enabled": True}})


def prepared(data: bytes) -> PreparedMesh:
    return PreparedMesh.build(load_mesh(data, "box.obj"))


def test_cube_edges_by_type_in_drawing_order() -> None:
    cube = prepared(cube_obj(2.0))
    view = make_view(Camera(azimuth=30, elevation=25), cube.center, cube.radius, 100, 100)
    sets = line_sets(cube, ALL, view, light_direction(Light(), view), silhouette=ALL.silhouette)
    by_kind = {s.kind: s for s in sets}
    assert [s.kind for s in sets] == ["wireframe", "crease", "boundary", "silhouette"]
    assert len(by_kind["wireframe"].edges) == 18  # 12 cube edges + 6 quad diagonals
    creases = by_kind["crease"].edges
    assert len(creases) == 12  # the cube's own edges: both ends differ in exactly one coordinate
    v = cube.mesh.vertices
    assert np.all((np.abs(v[creases[:, 0]] - v[creases[:, 1]]) > 1e-6).sum(axis=1) == 1)
    assert len(by_kind["boundary"].edges) == 0
    # Seen from a generic corner direction the outline is a hexagon of six cube edges.
    assert len(by_kind["silhouette"].edges) == 6
    assert by_kind["silhouette"].cache_key is None and by_kind["crease"].cache_key == ("crease", 60.0)


def test_no_silhouette_style_no_silhouette_set_and_open_borders_are_boundaries() -> None:
    box = prepared(open_box_obj(2.0))
    view = make_view(Camera(), box.center, box.radius, 100, 100)
    sets = line_sets(box, Lines(), view, light_direction(Light(), view), silhouette=None)
    assert [s.kind for s in sets] == ["crease", "boundary"]
    assert len(sets[1].edges) == 4  # the missing face's rim


def test_crease_and_boundary_sets_are_kept_per_mesh(meshes_dir: Path) -> None:
    """The view-independent sets a frame's plans ask for (twice for a styled PNG) are the
    features' own, kept read-only; the crease sets for the last few angles only."""
    prepared = PreparedMesh.build(load_mesh((meshes_dir / "fandisk.obj").read_bytes(), "fandisk.obj"))
    f = prepared.features
    first = prepared.crease_edges(30.0)
    assert np.array_equal(first, crease_edges(f, 30.0)) and not first.flags.writeable
    assert prepared.crease_edges(30.0) is first
    assert np.array_equal(prepared.boundary_edges, f.boundary_edges) and prepared.boundary_edges is prepared.boundary_edges
    for angle in range(CREASE_ANGLES_KEPT):
        prepared.crease_edges(float(angle))
    assert prepared.crease_edges(30.0) is not first  # evicted, made again
    assert np.array_equal(prepared.crease_edges(30.0), first)
