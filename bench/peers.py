"""inkmesh against the peers a user would pick (issue 17, item 0): toon + outlines, 1024².

    .venv/bin/python bench/peers.py [--size 1024] [--rounds 7] [--frames 5] [--mesh stanford-bunny]
                                    [--baseline DIR]

Setup, once: ``.venv/bin/pip install vtk`` (the wheel; it renders through Mesa's EGL here) and
``(cd bench/peers && npm install)`` (three.js; the browser is Debian's ``/usr/bin/chromium``
driven by ``playwright-core`` from ``web/node_modules``, never downloaded).

Each renderer is its own process, fed the same merged mesh (raw float32 / uint32 arrays: no
parser is timed), the same camera (inkmesh's default framing) and light; each frame is a
render plus a read-back of every pixel. The rounds interleave the peers; each round asks
each for ``--frames`` frames; the table gives the medians over all frames and the ratios of
inkmesh to each peer measured in the same run, in wall time (the targets) and, for the peers
that render in their own process (inkmesh, VTK, the baseline), in that process's CPU time,
llvmpipe's threads included: less sensitive to a shared box's load. three.js draws in
Chromium's GPU process, which the page cannot time, so it has no CPU column.

  inkmesh toon     the toon preset (creases 60°, object-space silhouettes, boundaries)
  three.js         MeshToonMaterial (3 tones) + OutlineEffect + EdgesGeometry (60°) lines,
                   in Chromium (WebGL over ANGLE on Mesa's EGL: the same llvmpipe)
  VTK features     shaded surface + vtkFeatureEdges (60°) as lines (VTK draws no silhouettes)

AA 1: no antialiasing anywhere; AA 4: inkmesh ``antialias: 4``, three.js ``antialias: true``,
VTK ``SetMultiSamples(4)``. ``--baseline DIR``: another code tree's inkmesh (``PYTHONPATH=DIR``,
e.g. a ``git archive`` of main) as one more peer in the same rounds. The last lines give the
issue's targets (17.0: toon AA 1 <= 0.8x three.js and VTK, AA 4 <= 0.9x three.js).
"""

from __future__ import annotations

import argparse
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path
from typing import Any

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
MESHES = ROOT.parent / "shared" / "meshes"
PEERS = Path(__file__).resolve().parent / "peers"
CREASE_DEG = 60.0


def serve_inkmesh(setup: dict[str, Any]) -> None:
    from api_schemas.request import RenderRequest
    from renderer import Renderer
    from renderer.mesh import Mesh

    renderer = Renderer()
    mesh_dir = Path(setup["mesh_dir"])
    vertices = np.fromfile(mesh_dir / "vertices.bin", dtype=np.float32).reshape(-1, 3)
    faces = np.fromfile(mesh_dir / "faces.bin", dtype=np.uint32).reshape(-1, 3).astype(np.int32)
    prepared = renderer.prepare(Mesh(vertices=vertices, faces=faces, content_hash="peers", source_format="obj"))
    request = RenderRequest.model_validate({"preset": "toon", "output": {
        "width": setup["size"], "height": setup["size"], "antialias": setup["antialias"]}})
    _ = renderer.render(prepared, request).image  # warm-up
    answer({"renderer": renderer.info.renderer})
    for line in sys.stdin:
        message = json.loads(line)
        if "snapshot" in message:  # raw RGBA, row 0 the bottom (as GL reads)
            Path(message["snapshot"]).write_bytes(renderer.render(prepared, request).image[::-1].tobytes())
            answer({})
            continue
        times, cpu = [], []
        for _ in range(message["frames"]):
            t, c = time.perf_counter(), time.process_time()
            _ = renderer.render(prepared, request).image  # the raster render reads its pixels back
            times.append(1000 * (time.perf_counter() - t))
            cpu.append(1000 * (time.process_time() - c))
        answer({"times": times, "cpu": cpu})


def serve_vtk(setup: dict[str, Any]) -> None:
    os.environ.setdefault("VTK_DEFAULT_OPENGL_WINDOW", "vtkEGLRenderWindow")
    import vtk
    from vtk.util.numpy_support import numpy_to_vtk, numpy_to_vtkIdTypeArray

    mesh = Path(setup["mesh_dir"])
    vertices = np.fromfile(mesh / "vertices.bin", dtype=np.float32).reshape(-1, 3)
    faces = np.fromfile(mesh / "faces.bin", dtype=np.uint32).reshape(-1, 3)
    points = vtk.vtkPoints()
    points.SetData(numpy_to_vtk(vertices, deep=True))
    cells = vtk.vtkCellArray()
    cells.SetData(numpy_to_vtkIdTypeArray(np.arange(0, 3 * len(faces) + 1, 3, dtype=np.int64), deep=True),
                  numpy_to_vtkIdTypeArray(faces.astype(np.int64).ravel(), deep=True))
    poly = vtk.vtkPolyData()
    poly.SetPoints(points)
    poly.SetPolys(cells)
    normals = vtk.vtkPolyDataNormals()
    normals.SetInputData(poly)
    normals.SetFeatureAngle(CREASE_DEG)
    normals.Update()
    edges = vtk.vtkFeatureEdges()
    edges.SetInputData(poly)
    edges.SetFeatureAngle(CREASE_DEG)
    edges.BoundaryEdgesOn()
    edges.FeatureEdgesOn()
    edges.NonManifoldEdgesOff()
    edges.ManifoldEdgesOff()
    edges.ColoringOff()
    edges.Update()
    renderer = vtk.vtkRenderer()
    renderer.SetBackground(1, 1, 1)
    for source, color, is_lines in ((normals, (0.94, 0.63, 0.25), False), (edges, (0, 0, 0), True)):
        mapper = vtk.vtkPolyDataMapper()
        mapper.SetInputData(source.GetOutput())
        mapper.ScalarVisibilityOff()
        if not is_lines:
            mapper.SetResolveCoincidentTopologyToPolygonOffset()
        actor = vtk.vtkActor()
        actor.SetMapper(mapper)
        actor.GetProperty().SetColor(*color)
        renderer.AddActor(actor)
    window = vtk.vtkRenderWindow()
    window.SetOffScreenRendering(1)
    window.SetMultiSamples(4 if setup["antialias"] > 1 else 0)
    window.SetSize(setup["size"], setup["size"])
    window.AddRenderer(renderer)
    camera = renderer.GetActiveCamera()
    camera.SetPosition(*setup["eye"])
    camera.SetFocalPoint(*setup["target"])
    camera.SetViewUp(*setup["up"])
    camera.SetViewAngle(setup["fov"])
    camera.SetClippingRange(setup["near"], setup["far"])
    pixels = vtk.vtkUnsignedCharArray()

    def frame() -> None:
        window.Render()
        window.GetRGBACharPixelData(0, 0, setup["size"] - 1, setup["size"] - 1, 0, pixels)

    frame()
    frame()
    answer({"renderer": window.ReportCapabilities().split("OpenGL renderer string:")[-1].split("\n")[0].strip()})
    for line in sys.stdin:
        message = json.loads(line)
        if "snapshot" in message:
            frame()
            rgba = np.frombuffer(memoryview(pixels), dtype=np.uint8)  # type: ignore[arg-type]
            Path(message["snapshot"]).write_bytes(rgba.tobytes())
            answer({})
            continue
        times, cpu = [], []
        for _ in range(message["frames"]):
            t, c = time.perf_counter(), time.process_time()
            frame()
            times.append(1000 * (time.perf_counter() - t))
            cpu.append(1000 * (time.process_time() - c))
        answer({"times": times, "cpu": cpu})


def answer(message: dict[str, Any]) -> None:
    print(json.dumps(message), flush=True)


class Peer:
    """One renderer's process, answering JSON lines."""

    def __init__(self, label: str, argv: list[str], setup: dict[str, Any], *, setup_line: bool,
                 root: Path = ROOT) -> None:
        env = {**os.environ, "PYTHONPATH": str(root), "VTK_DEFAULT_OPENGL_WINDOW": "vtkEGLRenderWindow"}
        self.label = label
        self.proc = subprocess.Popen(argv, cwd=ROOT, env=env, stdin=subprocess.PIPE, stdout=subprocess.PIPE,
                                     text=True)
        self.renderer = self.ask({"setup": setup} if setup_line else None)["renderer"]
        self.times: list[float] = []
        self.cpu: list[float] = []  # this process's CPU per frame (its llvmpipe threads included), where it says

    def ask(self, message: dict[str, Any] | None) -> dict[str, Any]:
        assert self.proc.stdin is not None and self.proc.stdout is not None
        if message is not None:
            self.proc.stdin.write(json.dumps(message) + "\n")
            self.proc.stdin.flush()
        line = self.proc.stdout.readline()
        if not line:
            raise RuntimeError(f"{self.label}: the process ended")
        reply: dict[str, Any] = json.loads(line)
        return reply

    def run(self, frames: int) -> None:
        reply = self.ask({"frames": frames})
        self.times += reply["times"]
        self.cpu += reply.get("cpu", [])

    def snapshot(self, png: Path, size: int) -> None:
        """The peer's frame as a PNG, to check that every peer draws the same picture."""
        from renderer.raster.png import encode_png

        raw = png.with_suffix(".rgba")
        self.ask({"snapshot": str(raw)})
        image = np.frombuffer(raw.read_bytes(), dtype=np.uint8).reshape(size, size, 4)[::-1]
        png.write_bytes(encode_png(np.ascontiguousarray(image)))
        raw.unlink()

    def close(self) -> None:
        assert self.proc.stdin is not None
        self.proc.stdin.close()
        self.proc.wait(timeout=60)


def scene_setup(mesh_file: Path, mesh_dir: Path, size: int) -> dict[str, Any]:
    """Write the merged mesh as raw arrays; the camera and light of inkmesh's default view."""
    from api_schemas.camera import Camera, Light
    from renderer.camera import make_view
    from renderer.mesh import load_mesh

    mesh = load_mesh(mesh_file.read_bytes(), mesh_file.name)
    # centred, radius 1: three.js's OutlineEffect offsets along unit normals in mesh units
    center, radius = mesh.bounding_sphere()
    vertices = ((mesh.vertices - center) / radius).astype(np.float32)
    vertices.tofile(mesh_dir / "vertices.bin")
    mesh.faces.astype(np.uint32).tofile(mesh_dir / "faces.bin")
    center, radius = np.zeros(3), float(np.sqrt((vertices.astype(np.float64) ** 2).sum(axis=1).max()))
    camera = Camera()
    view = make_view(camera, center, radius, size, size)
    depth = -(view.view @ np.append(center, 1.0))[2]
    light = np.asarray(Light().direction, dtype=np.float64)
    if Light().space != "world":  # view space: turn it into world space for the peers
        light = view.view[:3, :3].T @ light
    return {"size": size, "mesh_dir": str(mesh_dir),
            "eye": view.eye.tolist(), "target": center.tolist(), "up": [0.0, 1.0, 0.0], "fov": camera.fov,
            "near": float(max(depth - 1.5 * radius, 1e-3 * depth)), "far": float(depth + 1.5 * radius),
            "light": (center + light * 10 * radius).tolist(), "crease_deg": CREASE_DEG}


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--size", type=int, default=1024)
    parser.add_argument("--rounds", type=int, default=7)
    parser.add_argument("--frames", type=int, default=5)
    parser.add_argument("--mesh", default="stanford-bunny")
    parser.add_argument("--antialias", type=int, nargs="+", default=[1, 4])
    parser.add_argument("--save", type=Path, help="write each peer's frame as PNG here")
    parser.add_argument("--baseline", type=Path, help="another code tree's inkmesh, as one more peer")
    parser.add_argument("--serve", choices=["inkmesh", "vtk"], help=argparse.SUPPRESS)
    args = parser.parse_args()
    if args.serve:
        setup = json.loads(sys.stdin.readline())["setup"]
        (serve_inkmesh if args.serve == "inkmesh" else serve_vtk)(setup)
        return
    me = [sys.executable, str(Path(__file__).resolve()), "--serve"]
    with tempfile.TemporaryDirectory() as tmp:
        base = scene_setup(MESHES / f"{args.mesh}.obj", Path(tmp), args.size)
        for aa in args.antialias:
            setup = {**base, "antialias": aa}
            peers = [Peer("inkmesh toon", [*me, "inkmesh"], setup, setup_line=True),
                     Peer("three.js", ["node", str(PEERS / "three_peer.mjs"), tmp], {**setup, "antialias": aa > 1},
                          setup_line=True),
                     Peer("VTK features", [*me, "vtk"], setup, setup_line=True)]
            if args.baseline:
                peers.append(Peer("inkmesh baseline", [*me, "inkmesh"], setup, setup_line=True,
                                  root=args.baseline.resolve()))
            if args.save:
                args.save.mkdir(parents=True, exist_ok=True)
                for peer in peers:
                    peer.snapshot(args.save / f"{peer.label.split()[0]}-aa{aa}.png", args.size)
            for _ in range(args.rounds):
                for peer in peers:
                    peer.run(args.frames)
            for peer in peers:
                peer.close()
            ink = statistics.median(peers[0].times)
            print(f"\n## {args.mesh} {args.size}x{args.size}, AA {aa}: render + read-back, median of "
                  f"{args.rounds} interleaved rounds x {args.frames} frames (ms)\n")
            print("| renderer | GL | ms | inkmesh / this | CPU ms | inkmesh / this, CPU |")
            print("|---|---|---:|---:|---:|---:|")
            medians = {peer.label: statistics.median(peer.times) for peer in peers}
            ink_cpu = statistics.median(peers[0].cpu)
            for peer in peers:
                cpu = f"{statistics.median(peer.cpu):.1f} | {ink_cpu / statistics.median(peer.cpu):.2f}x" \
                    if peer.cpu else "— | —"  # three.js: its GL work runs in Chromium's GPU process
                print(f"| {peer.label} | {peer.renderer} | {medians[peer.label]:.1f} | "
                      f"{ink / medians[peer.label]:.2f}x | {cpu} |")
            goal = {1: (("three.js", 0.8), ("VTK features", 0.8)), 4: (("three.js", 0.9),)}.get(aa, ())
            print()
            for label, target in goal:
                ratio = ink / medians[label]
                print(f"target 17.0 AA {aa}: inkmesh / {label} {ratio:.2f}x (<= {target}: "
                      f"{'met' if ratio <= target else 'not met'})")


if __name__ == "__main__":
    main()
