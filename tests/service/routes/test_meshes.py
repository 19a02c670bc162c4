"""/v1/meshes over a live server: upload once, stats, render by id, delete, eviction."""

from __future__ import annotations

import hashlib
import io
import json
from pathlib import Path

import httpx
from liveserver import CUBE, SMALL, LiveServer, assert_problem, assert_still_serves
from meshgen import open_box_obj
from PIL import Image


def upload(client: httpx.Client, mesh: bytes, name: str = "mesh.obj") -> httpx.Response:
    return client.post("/v1/meshes", files={"mesh": (name, mesh)})


def unique_cube(tag: str) -> bytes:
    """The cube with a comment: other bytes, so another id and a cold cache."""
    return CUBE + f"# {tag}\n".encode()


def test_upload_returns_the_content_hash_and_the_stats(client: httpx.Client, meshes_dir: Path) -> None:
    bunny = (meshes_dir / "stanford-bunny.obj").read_bytes()
    r = upload(client, bunny, "bunny.obj")
    assert r.status_code in (200, 201), r.text
    info = r.json()
    assert info["id"] == hashlib.sha256(b"obj\0" + bunny).hexdigest()
    assert r.headers["location"] == f"/v1/meshes/{info['id']}"
    assert (info["faces"], info["vertices"]) == (69451, 34834)
    assert info["boundary_edges"] > 0 and info["non_manifold_edges"] == 0 and not info["watertight"]
    assert len(info["bounds"]) == 2 and all(lo < hi for lo, hi in zip(*info["bounds"], strict=True))


def test_a_closed_cube_is_watertight_and_an_open_box_is_not(client: httpx.Client) -> None:
    cube = upload(client, unique_cube("watertight")).json()
    assert cube["watertight"] and cube["boundary_edges"] == 0 and cube["faces"] == 12
    assert cube["crease_edges"] == 12
    box = upload(client, open_box_obj()).json()
    assert not box["watertight"] and box["boundary_edges"] == 4


def test_the_same_bytes_again_get_the_same_id_without_a_second_parse(client: httpx.Client, server: LiveServer) -> None:
    mesh = unique_cube("twice")
    first = upload(client, mesh)
    assert first.status_code == 201
    parses = server.metric("inkmesh_mesh_parses_total")
    second = upload(client, mesh)
    assert second.status_code == 200 and second.json() == first.json()
    assert server.metric("inkmesh_mesh_parses_total") == parses


def test_rendering_an_uploaded_mesh_twice_parses_it_at_most_once(client: httpx.Client, server: LiveServer) -> None:
    mesh_id = upload(client, unique_cube("render-by-id")).json()["id"]
    parses = server.metric("inkmesh_mesh_parses_total")
    hits = server.metric("inkmesh_mesh_cache_hits_total")
    for width in (64, 96):
        r = client.post(f"/v1/meshes/{mesh_id}/render", json={"output": {"width": width, "height": 48}})
        assert r.status_code == 200, r.text
        assert Image.open(io.BytesIO(r.content)).size == (width, 48)
    # the worker that parsed it at upload holds it, and the dispatcher prefers that worker
    assert server.metric("inkmesh_mesh_parses_total") == parses
    assert server.metric("inkmesh_mesh_cache_hits_total") == hits + 2


def test_a_second_one_shot_render_of_the_same_mesh_skips_the_parse(client: httpx.Client, server: LiveServer) -> None:
    mesh = unique_cube("one-shot")
    files = {"mesh": ("cube.obj", mesh)}
    parses = server.metric("inkmesh_mesh_parses_total")
    assert client.post("/v1/render", files=files, data={"params": json.dumps(SMALL)}).status_code == 200
    assert server.metric("inkmesh_mesh_parses_total") == parses + 1
    assert client.post("/v1/render", files=files, data={"params": json.dumps(SMALL)}).status_code == 200
    assert server.metric("inkmesh_mesh_parses_total") == parses + 1


def test_render_by_id_takes_a_preset_with_overrides(client: httpx.Client) -> None:
    mesh_id = upload(client, unique_cube("preset")).json()["id"]
    r = client.post(f"/v1/meshes/{mesh_id}/render",
                    json={"preset": "technical", "output": {"width": 80, "height": 60}})
    assert r.status_code == 200 and Image.open(io.BytesIO(r.content)).size == (80, 60)
    assert r.headers["etag"].startswith('W/"') and r.headers["x-inkmesh-renderer"]


def test_render_by_id_without_a_body_uses_the_defaults(client: httpx.Client) -> None:
    mesh_id = upload(client, unique_cube("defaults")).json()["id"]
    r = client.post(f"/v1/meshes/{mesh_id}/render")
    assert r.status_code == 200 and Image.open(io.BytesIO(r.content)).size == (800, 800)


def test_get_returns_the_stored_info(client: httpx.Client) -> None:
    info = upload(client, unique_cube("get")).json()
    assert client.get(f"/v1/meshes/{info['id']}").json() == info


def test_an_unknown_id_is_404_for_get_render_and_delete(client: httpx.Client) -> None:
    missing = "0" * 64
    assert_problem(client.get(f"/v1/meshes/{missing}"), 404, missing, "POST /v1/meshes")
    assert_problem(client.post(f"/v1/meshes/{missing}/render", json=SMALL), 404, missing)
    assert_problem(client.delete(f"/v1/meshes/{missing}"), 404, missing)
    assert_still_serves(client)


def test_a_malformed_id_is_422(client: httpx.Client) -> None:
    body = assert_problem(client.get("/v1/meshes/not-a-hash"), 422, "mesh_id")
    assert body["errors"][0]["loc"] == ["path", "mesh_id"]  # type: ignore[index]


def test_delete_removes_the_mesh(client: httpx.Client) -> None:
    mesh_id = upload(client, unique_cube("delete")).json()["id"]
    assert client.delete(f"/v1/meshes/{mesh_id}").status_code == 204
    assert_problem(client.get(f"/v1/meshes/{mesh_id}"), 404, mesh_id)
    assert_problem(client.post(f"/v1/meshes/{mesh_id}/render", json=SMALL), 404, mesh_id)


def test_render_by_id_with_an_invalid_field_is_422_with_the_body_path(client: httpx.Client) -> None:
    mesh_id = upload(client, unique_cube("invalid")).json()["id"]
    r = client.post(f"/v1/meshes/{mesh_id}/render", json={"output": {"antialias": 3}})
    body = assert_problem(r, 422, "body.output.antialias")
    assert body["errors"][0]["loc"] == ["body", "output", "antialias"]  # type: ignore[index]
    assert_still_serves(client)


def test_render_by_id_with_malformed_json_is_422(client: httpx.Client) -> None:
    mesh_id = upload(client, unique_cube("malformed")).json()["id"]
    r = client.post(f"/v1/meshes/{mesh_id}/render", content=b'{"output": ',
                    headers={"Content-Type": "application/json"})
    body = assert_problem(r, 422, "JSON")
    assert body["errors"][0]["type"] == "json_invalid"  # type: ignore[index]
    assert_still_serves(client)


def test_a_bad_upload_is_400_and_stores_nothing(client: httpx.Client, server: LiveServer) -> None:
    stored = server.metric("inkmesh_mesh_store_bytes")
    assert_problem(upload(client, b"v 0 0 0\n", "point.obj"), 400, "no faces")
    assert server.metric("inkmesh_mesh_store_bytes") == stored
    assert_still_serves(client)


def test_the_store_evicts_the_least_recently_used_mesh_when_full(tight_server: LiveServer) -> None:
    with tight_server.client() as client:  # this store holds 3,000 bytes: two of these cubes
        ids = [upload(client, unique_cube(f"evict-{n} " + "x" * 800)).json()["id"] for n in range(4)]
        assert client.get(f"/v1/meshes/{ids[-1]}").status_code == 200
        assert_problem(client.get(f"/v1/meshes/{ids[0]}"), 404, "evicted")
        assert tight_server.metric("inkmesh_mesh_store_bytes") <= 3_000


def test_a_mesh_larger_than_the_whole_store_is_413(tight_server: LiveServer) -> None:
    with tight_server.client() as client:
        big = CUBE + b"# " + b"x" * 4_000 + b"\n"
        assert_problem(upload(client, big), 413, "mesh store holds at most 3,000 bytes")
        assert_still_serves(client)


def test_mesh_info_lists_the_assets_materials_parts_and_textures(client: httpx.Client) -> None:
    from assetgen import RED_FACTOR, obj_zip, two_material_glb

    info = upload(client, two_material_glb(), "scene.glb").json()
    red = "#" + "".join(f"{round(c * 255):02x}" for c in RED_FACTOR[:3])
    assert info["materials"]["count"] == 2
    assert {(m["name"], m["base_color"], m["textured"]) for m in info["materials"]["items"]} == {
        ("checker", "#ffffff", True), ("red", red, False)}
    assert {p["name"]: p["faces"] for p in info["parts"]} == {"checker_quad": 2, "red_box": 12}
    assert info["textures"] == {"count": 1, "sizes": [[8, 8]]} and not info["vertex_colors"]
    zipped = upload(client, obj_zip(), "model.zip").json()
    assert zipped["format"] == "zip" and zipped["material_boundary_edges"] > 0
    again = client.get(f"/v1/meshes/{info['id']}").json()
    assert again["materials"] == info["materials"] and again["parts"] == info["parts"]


def test_an_upload_stores_its_prepared_mesh_beside_it(client: httpx.Client, server: LiveServer) -> None:
    from renderer.prepared_io import decode

    mesh_id = upload(client, unique_cube("prepared")).json()["id"]
    prep = server.settings.store_dir / f"{mesh_id}.prep"
    assert decode(prep.read_bytes(), key=mesh_id).mesh.faces.shape == (12, 3)
    assert client.post(f"/v1/meshes/{mesh_id}/render", json=SMALL).status_code == 200


def test_an_upload_leaves_no_staged_file_behind(client: httpx.Client, server: LiveServer) -> None:
    upload(client, unique_cube("staged"))
    assert_problem(upload(client, b"", "empty.obj"), 400, "mesh file is empty")
    assert not list(server.settings.store_dir.rglob("*.tmp"))


def test_an_upload_over_the_body_limit_is_413_and_leaves_nothing(tight_server: LiveServer) -> None:
    store = tight_server.settings.store_dir
    before = sorted(p.name for p in store.rglob("*"))
    with tight_server.client() as client:
        big = CUBE + b"# " + b"x" * (300 * 2**10) + b"\n"
        assert_problem(upload(client, big), 413, "the upload limit is 262,144 bytes (INKMESH_MAX_UPLOAD_BYTES)")
        head = b'--x\r\nContent-Disposition: form-data; name="mesh"; filename="m.obj"\r\n\r\n'
        body = iter([head, *[b"# " + b"x" * (2**16) + b"\n"] * 5, b"\r\n--x--\r\n"])  # chunked: no length
        chunked = client.post("/v1/meshes", content=body, headers={"content-type": "multipart/form-data; boundary=x"})
        assert_problem(chunked, 413, "INKMESH_MAX_UPLOAD_BYTES")
        assert_still_serves(client)
    assert sorted(p.name for p in store.rglob("*")) == before


def test_a_store_too_small_for_the_prepared_mesh_keeps_the_mesh_and_renders(tight_server: LiveServer) -> None:
    with tight_server.client() as client:  # 3,000 bytes hold the cube's file, not its prepared mesh
        mesh_id = upload(client, unique_cube("no room")).json()["id"]
        assert not (tight_server.settings.store_dir / f"{mesh_id}.prep").exists()
        assert client.post(f"/v1/meshes/{mesh_id}/render", json=SMALL).status_code == 200
