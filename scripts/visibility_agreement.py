"""The SVG visibility's agreement with the ray-cast oracle of
``tests/renderer/vector/test_visibility.py``, three ways, per shared mesh (512², the test's
view and samples):

    PYTHONPATH=. .venv/bin/python scripts/visibility_agreement.py [meshes ...]

  strict     no slack; a sample near both layers (within the test's 0.6 px) agrees with
             neither answer
  nearest    no slack; such a sample takes the answer of the nearer layer (its own line)
  0.5 px     the test's slack: a ray from 0.5 px away may give the SVG's answer

The oracle comes from this script's tree; the renderer from ``PYTHONPATH``, so another
tree's renderer (``PYTHONPATH=/tmp/base``) is measured against the same oracle.
"""

from __future__ import annotations

import sys
from pathlib import Path
from types import SimpleNamespace
from typing import Any

TESTS = Path(__file__).resolve().parents[1] / "tests"
sys.path.extend(str(TESTS / p) for p in ("", "renderer", "renderer/vector"))  # after the renderer

from test_visibility import _params, agreement  # noqa: E402

from renderer import Renderer  # noqa: E402

MESHES = Path(__file__).resolve().parents[2] / "shared" / "meshes"


def main() -> None:
    names = sys.argv[1:] or ["stanford-bunny.obj", "fandisk.obj"]
    renderer = Renderer()

    def scene(name: str) -> Any:
        path = MESHES / name
        return SimpleNamespace(renderer=renderer, prepared=renderer.load(path.read_bytes(), path.name))

    print("| mesh | line type | strict | nearest | 0.5 px | samples |")
    print("|---|---|---:|---:|---:|---:|")
    for name in names:
        ways = {label: agreement(scene, name, _params(azimuth=30.0, elevation=20.0), max_edges=500, **kw)
                for label, kw in (("strict", {}), ("nearest", {"nearest": True}), ("slack", {"slack_px": 0.5}))}
        kinds = list(ways["strict"])
        for kind in [*kinds, "all"]:
            def share(label: str, kind: str = kind, ways: dict[str, Any] = ways) -> float:
                r = ways[label]
                if kind == "all":
                    return sum(f * n for f, n in r.values()) / sum(n for _, n in r.values())
                return r[kind][0]
            count = sum(n for _, n in ways["strict"].values()) if kind == "all" else ways["strict"][kind][1]
            print(f"| {name} | {kind} | {share('strict'):.1%} | {share('nearest'):.1%} | {share('slack'):.1%} | {count} |")
    renderer.close()


if __name__ == "__main__":
    main()
