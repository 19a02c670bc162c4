"""The only place an EGL context is made or released."""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, field
from functools import wraps
from types import TracebackType
from typing import Any, Concatenate, ParamSpec, Protocol, TypeVar

import moderngl

from renderer.errors import RenderError
from renderer.gl import raw
from renderer.gl.heap import keep_frame_heap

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

    ``device_index`` pins the context to one EGL device on multi-GPU hosts. The process's
    heap keeps what llvmpipe frees after each frame (:mod:`renderer.gl.heap`).
    """
    keep_frame_heap()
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


@dataclass
class CurrentContext:
    """Makes one context current for a ``with`` block, then restores the caller's binding.

    EGL has one current context per thread, and any other context made later (a second
    Renderer, an application's own moderngl context) takes it over; glcontext's own
    ``__exit__`` unbinds everything instead of restoring. So every public entry of the
    Renderer enters this guard: it saves what is current (display, surfaces, context),
    binds ours when it is not already bound, and rebinds exactly what it saved on exit.
    Re-entrant: nested entries are no-ops.
    """

    ctx: moderngl.Context
    _own: raw.EglBinding
    _saved: list[raw.EglBinding | None] = field(init=False, default_factory=list)

    @staticmethod
    def create(*, device_index: int | None = None) -> CurrentContext:
        """A new context (:func:`create_context`) and its guard; the caller's binding, which
        creating a context replaces, is restored before this returns."""
        before = raw.egl_current()
        ctx = create_context(device_index=device_index)
        guard = CurrentContext(ctx, raw.egl_current())
        guard._restore(before)
        return guard

    def __enter__(self) -> None:
        current = raw.egl_current()
        if current[3] == self._own[3]:
            self._saved.append(None)  # already ours: nothing to restore
            return
        if not raw.egl_make_current(self._own):
            raise RenderError("could not make the renderer's EGL context current")
        self._saved.append(current)

    def __exit__(self, exc_type: type[BaseException] | None, exc: BaseException | None,
                 tb: TracebackType | None) -> None:
        saved = self._saved.pop()
        if saved is not None:
            self._restore(saved)

    def _restore(self, saved: raw.EglBinding) -> None:
        if saved[3] == 0:  # nothing was current: unbind ours
            raw.egl_make_current((self._own[0], 0, 0, 0))
        else:
            raw.egl_make_current(saved)


class HasCurrent(Protocol):
    @property
    def current(self) -> CurrentContext: ...


S = TypeVar("S", bound=HasCurrent)
P = ParamSpec("P")
R = TypeVar("R")


def in_context(method: Callable[Concatenate[S, P], R]) -> Callable[Concatenate[S, P], R]:
    """Decorator: the method runs with ``self.current``'s context current."""

    @wraps(method)
    def wrapper(self: S, /, *args: P.args, **kwargs: P.kwargs) -> R:
        with self.current:
            return method(self, *args, **kwargs)

    return wrapper
