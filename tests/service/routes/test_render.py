"""POST /v1/render over a live server: images, caching headers, and every error class.

Each error test checks status, problem+json content type, that the detail names the
problem, and that the next good request still succeeds.
"""

from __future__ import annotations

import gzip
import io
import json
import struct
from pathlib import Path
from xml.etree import ElementTree

import httpx
import numpy as np
import pytest
from liveserver import CUBE, SMALL, LiveServer, assert_problem, assert_still_serves
from meshgen import stl_binary_bytes, two_cubes_glb, uv_sphere_obj
from PIL import Image

from api_schemas.presets import PRESETS
from api_schemas.request import preset_request

# presets that put the drawing on paper (SVG only, sized by the page, not in pixels)
ON_PAPER = [name for name in PRESETS if preset_request(name).output.page is not None]


def post(client: httpx.Client, mesh: bytes, name: str = "mesh.obj", params: object = SMALL,
         **kwargs: object) -> httpx.Response:
    data = {"params": params if isinstance(params, str) else json.dumps(params)}
    return client.post("/v1/render", files={"mesh": (name, mesh)}, data=data, **kwargs)  # type: ignore[arg-type]


@pytest.mark.parametrize("preset", [name for name in PRESETS if name not in ON_PAPER])
def test_every_preset_renders_a_png_of_the_requested_size(client: httpx.Client, meshes_dir: Path, preset: str) -> None:
    mesh = (meshes_dir / "suzanne.obj").read_bytes()
    r = post(client, mesh, "suzanne.obj", {"preset": preset, "output": {"width": 160, "height": 120}})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"] == "image/png"
    image = Image.open(io.BytesIO(r.content))
    size = (320, 240) if preset_request(preset).multi_view else (160, 120)  # three_view: 2 × 2 tiles
    assert image.format == "PNG" and image.size == size and image.mode == "RGBA"
    pixels = np.asarray(image)
    assert (pixels[..., :3] != 255).any(), "the mesh is not in the picture"


@pytest.mark.parametrize("preset", [name for name in PRESETS if name not in ON_PAPER])
def test_every_preset_renders_an_svg_of_the_requested_size(client: httpx.Client, meshes_dir: Path, preset: str) -> None:
    mesh = (meshes_dir / "suzanne.obj").read_bytes()
    r = post(client, mesh, "suzanne.obj", {"preset": preset, "output": {"format": "svg", "width": 160, "height": 120}})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("image/svg+xml")
    root = ElementTree.fromstring(r.content)
    assert root.tag.endswith("svg")
    size = (320, 240) if preset_request(preset).multi_view else (160, 120)
    assert (float(root.get("width", "0").rstrip("px")), float(root.get("height", "0").rstrip("px"))) == size


def test_the_plotter_preset_is_an_a4_svg_and_a_png_of_it_is_refused(client: httpx.Client) -> None:
    r = post(client, CUBE, "cube.obj", {"preset": "plotter", "output": {"width": 160, "height": 120}})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("image/svg+xml")
    root = ElementTree.fromstring(r.content)
    assert (root.get("width"), root.get("height"), root.get("viewBox")) == ("210mm", "297mm", "0 0 210 297")
    png = post(client, CUBE, "cube.obj", {"preset": "plotter", "output": {"format": "png"}})
    assert png.status_code == 422 and "set output.format to 'svg'" in png.text


def test_the_accept_header_picks_svg_when_params_do_not_say(client: httpx.Client) -> None:
    r = post(client, CUBE, "cube.obj", SMALL, headers={"Accept": "image/svg+xml"})
    assert r.status_code == 200, r.text
    assert r.headers["content-type"].startswith("image/svg+xml")
    png = post(client, CUBE, "cube.obj", SMALL, headers={"Accept": "image/png"})
    assert png.headers["content-type"] == "image/png" and png.headers["etag"] != r.headers["etag"]


def test_render_carries_etag_cache_control_and_the_gl_renderer(client: httpx.Client) -> None:
    r = post(client, CUBE, "cube.obj")
    assert r.status_code == 200
    assert r.headers["etag"].startswith('W/"')
    assert r.headers["cache-control"] == "public, max-age=60"
    renderer = client.get("/readyz").json()["renderer"]
    assert r.headers["x-inkmesh-renderer"] == renderer
    again = post(client, CUBE, "cube.obj")
    assert again.headers["etag"] == r.headers["etag"]
    other = post(client, CUBE, "cube.obj", {"output": {"width": 65, "height": 48}})
    assert other.headers["etag"] != r.headers["etag"]


def test_if_none_match_answers_304_without_rendering(client: httpx.Client, server: LiveServer) -> None:
    etag = post(client, CUBE, "cube.obj").headers["etag"]
    renders = server.metric("inkmesh_render_seconds_count")
    r = post(client, CUBE, "cube.obj", headers={"If-None-Match": etag})
    assert r.status_code == 304 and r.headers["etag"] == etag and not r.content
    assert server.metric("inkmesh_render_seconds_count") == renders


def test_params_are_optional(client: httpx.Client) -> None:
    r = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)})
    assert r.status_code == 200
    assert Image.open(io.BytesIO(r.content)).size == (800, 800)


def test_the_format_field_names_the_format_of_a_nameless_file(client: httpx.Client) -> None:
    r = client.post("/v1/render", files={"mesh": ("blob", CUBE)},
                    data={"format": "obj", "params": json.dumps(SMALL)})
    assert r.status_code == 200, r.text


# -- 400: the mesh ---------------------------------------------------------------------

@pytest.mark.parametrize(("mesh", "name", "needle"), [
    (b"this is not a mesh\n", "junk.obj", "could not parse the file as OBJ"),
    (b"v 0 0 0\nv 1 0 nan\nv 0 1 0\nf 1 2 3\n", "nan.obj", "NaN"),
    (b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", "index.obj", "out of range"),
    (b"v 0 0 0\nv 1 0 0\nv 2 0 0\nf 1 2 3\n", "flat.obj", "zero area"),
    (gzip.compress(CUBE * 100), "gzipped.obj", "binary data"),
], ids=["unparsable", "nan", "index-out-of-range", "zero-area", "gzip-in-disguise"])
def test_a_bad_mesh_is_400_naming_the_failed_check(client: httpx.Client, mesh: bytes, name: str, needle: str) -> None:
    assert_problem(post(client, mesh, name), 400, needle)
    assert_still_serves(client)


def test_an_empty_file_is_400(client: httpx.Client) -> None:
    assert_problem(post(client, b"", "empty.obj"), 400, "empty")
    assert_still_serves(client)


def test_gltf_pointing_at_an_external_url_is_refused_without_fetching(client: httpx.Client) -> None:
    gltf = json.dumps({"asset": {"version": "2.0"},
                       "buffers": [{"uri": "http://169.254.169.254/latest/meta-data", "byteLength": 12}]}).encode()
    assert_problem(post(client, gltf, "remote.gltf"), 400, "external buffer", "169.254.169.254")
    local = json.dumps({"asset": {"version": "2.0"}, "buffers": [{"uri": "../../etc/passwd", "byteLength": 12}]}).encode()
    assert_problem(post(client, local, "local.gltf"), 400, "external buffer", "etc/passwd")
    assert_still_serves(client)


def test_glb_whose_accessor_lies_about_its_count_is_400(client: httpx.Client) -> None:
    glb = two_cubes_glb()
    doc = json.loads(glb[20:20 + struct.unpack_from("<I", glb, 12)[0]])
    for accessor in doc["accessors"]:
        accessor["count"] = 10**9
    assert_problem(post(client, _glb(doc, _glb_bin(glb)), "liar.glb"), 400, "could not parse")
    assert_still_serves(client)


@pytest.mark.parametrize(("mesh", "name"), [
    (b"ply\nformat binary_little_endian 1.0\nelement vertex 2000000000\nproperty float x\n"
     b"property float y\nproperty float z\nelement face 2000000000\n"
     b"property list uchar int vertex_indices\nend_header\n" + bytes(100), "liar.ply"),
    (b"OFF\n900000000 900000000 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", "liar.off"),
    (b"x" * 80 + struct.pack("<I", 4_000_000_000) + bytes(500), "liar.stl"),
], ids=["ply", "off", "stl"])
def test_files_lying_about_their_element_counts_are_400(client: httpx.Client, mesh: bytes, name: str) -> None:
    assert_problem(post(client, mesh, name), 400, "could not parse")
    assert_still_serves(client)


# -- 413: limits -----------------------------------------------------------------------

def test_more_faces_than_the_limit_is_413_naming_the_limit(tight_server: LiveServer) -> None:
    with tight_server.client() as client:
        sphere = uv_sphere_obj(52, 52)  # 5,304 faces; the limit is 5,000
        assert_problem(post(client, sphere, "sphere.obj"), 413, "5,304 faces", "5,000")
        assert_still_serves(client)


def test_the_stencil_wireframe_over_its_face_cap_is_413_naming_the_faster_methods(
    client: httpx.Client, meshes_dir: Path
) -> None:
    bunny = (meshes_dir / "stanford-bunny.obj").read_bytes()  # 69,451 faces; the cap is 50,000
    params = {"output": {"width": 64, "height": 64}, "lines": {"wireframe": {"enabled": True, "method": "stencil"}}}
    assert_problem(post(client, bunny, "bunny.obj", params), 413, "69,451", "50,000", "polygon_offset", "texture")
    assert_still_serves(client)


def test_an_upload_over_the_size_limit_is_413_before_it_is_read(tight_server: LiveServer) -> None:
    with tight_server.client() as client:
        big = stl_binary_bytes(np.zeros((6000, 3, 3)))  # 300 KB; the limit is 256 KiB
        assert_problem(post(client, big, "big.stl"), 413, "262,144 bytes")
        assert_still_serves(client)


def test_a_chunked_upload_is_cut_off_at_the_size_limit(tight_server: LiveServer) -> None:
    boundary = "inkmeshboundary"
    head = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"mesh\"; filename=\"big.stl\"\r\n"
            "Content-Type: application/octet-stream\r\n\r\n").encode()

    def chunks() -> object:
        yield head
        for _ in range(40):
            yield bytes(10_000)
        yield f"\r\n--{boundary}--\r\n".encode()

    with tight_server.client() as client:
        r = client.post("/v1/render", content=chunks(),  # type: ignore[arg-type]
                        headers={"Content-Type": f"multipart/form-data; boundary={boundary}"})
        assert "content-length" not in r.request.headers
        assert_problem(r, 413, "upload limit")
        assert_still_serves(client)


# -- 415: formats and encodings --------------------------------------------------------

def test_an_unknown_format_is_415_listing_the_supported_ones(client: httpx.Client) -> None:
    body = assert_problem(post(client, CUBE, "cube.xyz"), 415, "'xyz'", "obj", "stl")
    assert "obj" in body["supported_formats"]  # type: ignore[operator]
    assert_still_serves(client)


def test_a_nameless_file_without_a_format_field_is_415(client: httpx.Client) -> None:
    assert_problem(post(client, CUBE, "blob"), 415, "format")
    assert_still_serves(client)


def test_a_compressed_request_body_is_415_and_never_inflated(client: httpx.Client) -> None:
    boundary = "b0undary"
    body = (f"--{boundary}\r\nContent-Disposition: form-data; name=\"mesh\"; filename=\"cube.obj\"\r\n\r\n"
            ).encode() + CUBE + f"\r\n--{boundary}--\r\n".encode()
    r = client.post("/v1/render", content=gzip.compress(body),
                    headers={"Content-Type": f"multipart/form-data; boundary={boundary}",
                             "Content-Encoding": "gzip"})
    assert_problem(r, 415, "Content-Encoding", "uncompressed")
    assert_still_serves(client)


# -- 422 and 406: params ---------------------------------------------------------------

def test_an_invalid_field_is_422_with_pydantics_path(client: httpx.Client) -> None:
    body = assert_problem(post(client, CUBE, "cube.obj", {"output": {"width": "wide"}}), 422, "params.output.width")
    assert body["errors"][0]["loc"] == ["params", "output", "width"]  # type: ignore[index]
    assert_still_serves(client)


def test_an_unknown_field_is_422(client: httpx.Client) -> None:
    body = assert_problem(post(client, CUBE, "cube.obj", {"colour": "red"}), 422, "params.colour")
    assert body["errors"][0]["type"] == "extra_forbidden"  # type: ignore[index]
    assert_still_serves(client)


def test_malformed_json_in_params_is_422(client: httpx.Client) -> None:
    body = assert_problem(post(client, CUBE, "cube.obj", '{"output": {"width": 64,}}'), 422, "invalid JSON")
    assert body["errors"][0]["loc"] == ["params"]  # type: ignore[index]
    assert_still_serves(client)


def test_an_unknown_preset_is_422(client: httpx.Client) -> None:
    assert_problem(post(client, CUBE, "cube.obj", {"preset": "watercolor"}), 422, "params.preset")
    assert_still_serves(client)


def test_a_size_over_the_servers_limit_is_422_naming_the_setting(client: httpx.Client) -> None:
    body = assert_problem(post(client, CUBE, "cube.obj", {"output": {"width": 3000}}), 422,
                          "params.output.width", "2048", "INKMESH_MAX_WIDTH")
    assert body["errors"][0]["loc"] == ["params", "output", "width"]  # type: ignore[index]
    assert_still_serves(client)


def test_a_missing_mesh_part_is_422(client: httpx.Client) -> None:
    r = client.post("/v1/render", data={"params": "{}"})
    body = assert_problem(r, 422, "mesh")
    assert body["errors"][0]["loc"] == ["body", "mesh"]  # type: ignore[index]
    assert_still_serves(client)


def test_an_accept_header_without_image_formats_is_406(client: httpx.Client) -> None:
    assert_problem(post(client, CUBE, "cube.obj", headers={"Accept": "text/html"}), 406, "image/png")
    assert_still_serves(client)


def test_an_unknown_route_is_a_problem_too(client: httpx.Client) -> None:
    assert_problem(client.get("/v1/nothing"), 404, "/v1/nothing")


def _glb_bin(glb: bytes) -> bytes:
    json_len = struct.unpack_from("<I", glb, 12)[0]
    offset = 20 + json_len
    bin_len = struct.unpack_from("<I", glb, offset)[0]
    return glb[offset + 8: offset + 8 + bin_len]


def _glb(doc: dict[str, object], binary: bytes) -> bytes:
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    binary += b"\0" * (-len(binary) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    return struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks
