"""The only place an EGL context is made or released."""

from __future__ import annotations

from dataclasses import dataclass
from typing import Any

import moderngl

from renderer.errors import RenderError

# glcontext looks for the unversioned names (shipped only by -dev packages) unless told.
_LIBGL = "libGL.so.1"
_LIBEGL = "libEGL.so.1"


@dataclass(frozen=True)
class GLInfo:
    renderer: str
    version: str
    vendor: str
    max_samples: int


def create_context(*, device_index: int | None = None) -> moderngl.Context:
    """A headless OpenGL 3.3+ core context over EGL (llvmpipe without a GPU).

    ``device_index`` pins the context to one EGL device on multi-GPU hosts.
    """
    kwargs: dict[str, Any] = {"backend": "egl", "libgl": _LIBGL, "libegl": _LIBEGL}
    if device_index is not None:
        kwargs["device_index"] = device_index
    try:
        ctx = moderngl.create_standalone_context(require=330, **kwargs)
    except Exception as exc:  # glcontext raises bare Exceptions with the EGL reason
        raise RenderError(
            f"could not create a headless OpenGL context over EGL ({exc}); install the Mesa EGL "
            "packages (libegl1 libgl1 libgl1-mesa-dri libegl-mesa0) or a GPU driver with EGL"
        ) from exc
    return ctx


def context_info(ctx: moderngl.Context) -> GLInfo:
    info = ctx.info
    return GLInfo(
        renderer=str(info["GL_RENDERER"]),
        version=str(info["GL_VERSION"]),
        vendor=str(info["GL_VENDOR"]),
        max_samples=int(ctx.max_samples),
    )


def release_context(ctx: moderngl.Context) -> None:
    ctx.release()
