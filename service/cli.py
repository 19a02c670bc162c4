"""``inkmesh`` command line: render a mesh, list presets, serve the HTTP API."""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path
from typing import Any

from pydantic import ValidationError

OUTPUT_FORMATS = ("png", "svg", "webp", "apng")  # -o's extension picks output.format


def _params(text: str | None) -> dict[str, Any]:
    """``--params``: inline JSON, or the path of a JSON file."""
    if not text:
        return {}
    path = Path(text)
    raw = path.read_text(encoding="utf-8") if not text.lstrip().startswith("{") and path.is_file() else text
    try:
        value = json.loads(raw)
    except json.JSONDecodeError as exc:
        raise SystemExit(f"inkmesh: --params is neither a JSON object nor a JSON file: {exc}") from exc
    if not isinstance(value, dict):
        raise SystemExit("inkmesh: --params must be a JSON object")
    return value


def _render(args: argparse.Namespace) -> int:
    from api_schemas.request import RenderRequest
    from renderer import InkmeshError, Renderer

    params = _params(args.params)
    if args.preset:
        params["preset"] = args.preset
    out = Path(args.output)
    fmt = out.suffix.lower().lstrip(".")
    if fmt not in OUTPUT_FORMATS:
        raise SystemExit(f"inkmesh: output must end in {', '.join('.' + f for f in OUTPUT_FORMATS)}, not {out.name!r}")
    params.setdefault("output", {})
    if isinstance(params["output"], dict):
        params["output"]["format"] = fmt
        if fmt in ("webp", "apng"):  # an animated format is the animation layout
            params["output"].setdefault("layout", "animation")
    try:
        request = RenderRequest.model_validate(params)
    except ValidationError as exc:
        print(f"inkmesh: invalid parameters:\n{exc}", file=sys.stderr)
        return 2
    mesh_path = Path(args.mesh)
    try:
        data = mesh_path.read_bytes()
    except OSError as exc:
        raise SystemExit(f"inkmesh: cannot read {mesh_path}: {exc.strerror}") from exc
    try:
        renderer = Renderer()
        prepared = renderer.load(data, mesh_path.name, model=args.model)
        result = renderer.run(prepared, request)
        out.write_bytes(result.encode()[0])
    except InkmeshError as exc:
        print(f"inkmesh: {exc}", file=sys.stderr)
        return 1
    views = f"{len(result.provenance['views'])} views of " if "views" in result.provenance else ""
    print(f"wrote {out} ({views}{request.output.width}x{request.output.height}, {result.provenance['renderer']})")
    return 0


def _presets(args: argparse.Namespace) -> int:
    from api_schemas.presets import PRESETS
    from api_schemas.request import preset_request

    data = {name: preset_request(name).model_dump(mode="json") for name in PRESETS}
    print(json.dumps(data, indent=2))
    return 0


def _serve(args: argparse.Namespace) -> int:
    from pydantic import ValidationError as SettingsError

    from service.keys import KeysFileError
    from service.server import serve
    from service.settings import Settings

    overrides = {k: v for k, v in (("host", args.host), ("port", args.port), ("workers", args.workers)) if v is not None}
    try:
        settings = Settings(**overrides)  # INKMESH_* variables, then these flags on top
    except SettingsError as exc:
        print(f"inkmesh: invalid settings:\n{exc}", file=sys.stderr)
        return 2
    try:
        serve(settings)
    except KeysFileError as exc:
        print(f"inkmesh: {exc}", file=sys.stderr)
        return 2
    return 0


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="inkmesh", description=__doc__)
    sub = parser.add_subparsers(dest="command", required=True)
    render = sub.add_parser("render", help="render a mesh file to PNG, SVG, or animated WebP / APNG")
    render.add_argument("mesh", help="mesh file: OBJ, STL, PLY, OFF, GLB/glTF, 3MF, or a .zip of a model "
                        "and the files it references (OBJ + MTL + images, glTF + .bin + images)")
    render.add_argument("--model", help="in a .zip holding several models: the one to render (its path in the zip)")
    render.add_argument("-o", "--output", required=True, help="output file; its extension picks output.format: .png, .svg, or .webp / .apng "
                        "(an animation: give turntable or views in --params)")
    render.add_argument("--preset", help="named preset (see `inkmesh presets`)")
    render.add_argument("--params", help="RenderRequest fields as JSON, or a JSON file")
    render.set_defaults(func=_render)
    presets = sub.add_parser("presets", help="print every preset as a full RenderRequest (JSON)")
    presets.set_defaults(func=_presets)
    serve = sub.add_parser("serve", help="run the HTTP API (uvicorn); settings from INKMESH_* variables")
    serve.add_argument("--host", help="address to bind (INKMESH_HOST, default 127.0.0.1)")
    serve.add_argument("--port", type=int, help="port to bind (INKMESH_PORT, default 8000)")
    serve.add_argument("--workers", type=int, help="render worker processes (INKMESH_WORKERS, default: CPU count)")
    serve.set_defaults(func=_serve)
    return parser


def main(argv: list[str] | None = None) -> int:
    args = build_parser().parse_args(argv)
    code: int = args.func(args)
    return code


if __name__ == "__main__":
    sys.exit(main())
