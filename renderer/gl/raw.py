"""The only ctypes GL and EGL calls: what moderngl has no API for (stencil, depth-stencil
buffers, mirrored texture wrapping, glFlush, which EGL context is current) or does with
the GIL held (an indexed draw).

GL calls go through glvnd's ``libOpenGL.so.0``, which dispatches to the current context (the
one moderngl made current); EGL calls through ``libEGL.so.1``, the library glcontext loads.
Every function takes plain ints.
"""

from __future__ import annotations

import ctypes
from functools import cache

GL_FRAMEBUFFER = 0x8D40
GL_DEPTH24_STENCIL8 = 0x88F0
GL_DEPTH_STENCIL_ATTACHMENT = 0x821A
GL_FRAMEBUFFER_COMPLETE = 0x8CD5
GL_STENCIL_TEST = 0x0B90
GL_STENCIL_BUFFER_BIT = 0x00000400
GL_ALWAYS, GL_NOTEQUAL, GL_EQUAL = 0x0207, 0x0205, 0x0202
GL_KEEP, GL_REPLACE, GL_ZERO = 0x1E00, 0x1E01, 0
GL_FRAMEBUFFER_BINDING = 0x8CA6
GL_TEXTURE_2D, GL_TEXTURE_BINDING_2D = 0x0DE1, 0x8069
GL_TEXTURE_WRAP_S, GL_TEXTURE_WRAP_T = 0x2802, 0x2803
GL_TEXTURE_MIN_FILTER, GL_TEXTURE_MAG_FILTER, GL_NEAREST = 0x2801, 0x2800, 0x2600
GL_CLAMP_TO_EDGE = 0x812F
GL_TEXTURE_BASE_LEVEL, GL_TEXTURE_MAX_LEVEL = 0x813C, 0x813D
GL_COLOR_ATTACHMENT0 = 0x8CE0
GL_TEXTURE_2D_MULTISAMPLE, GL_TEXTURE_BINDING_2D_MULTISAMPLE = 0x9100, 0x9104
GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8 = 0x84F9, 0x84FA
GL_TRIANGLES, GL_UNSIGNED_INT = 0x0004, 0x1405

_u = ctypes.c_uint
_i = ctypes.c_int


@cache
def _lib() -> ctypes.CDLL:
    return ctypes.CDLL("libOpenGL.so.0")


@cache
def _egl() -> ctypes.CDLL:
    return ctypes.CDLL("libEGL.so.1")


EGL_DRAW, EGL_READ = 0x3059, 0x305A


@cache
def _egl_fn(name: str, restype: type | None, *argtypes: type) -> ctypes._CFuncPtr:  # type: ignore[name-defined]
    f = getattr(_egl(), name)
    f.argtypes = list(argtypes)
    f.restype = restype
    return f


EglBinding = tuple[int, int, int, int]  # (display, draw surface, read surface, context); 0 = none


def egl_current() -> EglBinding:
    """What this thread has current now: display, draw and read surfaces, context."""
    vp = ctypes.c_void_p
    display = _egl_fn("eglGetCurrentDisplay", vp)() or 0
    draw = _egl_fn("eglGetCurrentSurface", vp, _i)(EGL_DRAW) or 0
    read = _egl_fn("eglGetCurrentSurface", vp, _i)(EGL_READ) or 0
    context = _egl_fn("eglGetCurrentContext", vp)() or 0
    return (display, draw, read, context)


def egl_make_current(binding: EglBinding) -> bool:
    """``eglMakeCurrent`` of ``binding``; False when EGL refused it."""
    vp = ctypes.c_void_p
    display, draw, read, context = binding
    ok = _egl_fn("eglMakeCurrent", ctypes.c_uint, vp, vp, vp, vp)(
        vp(display), vp(draw or None), vp(read or None), vp(context or None))
    return bool(ok)


@cache
def _fn(name: str, *argtypes: type) -> ctypes._CFuncPtr:  # type: ignore[name-defined]
    f = getattr(_lib(), name)
    f.argtypes = list(argtypes)
    f.restype = None
    return f


def texture_target(samples: int) -> int:
    """GL_TEXTURE_2D, or GL_TEXTURE_2D_MULTISAMPLE for ``samples`` > 0."""
    return GL_TEXTURE_2D_MULTISAMPLE if samples else GL_TEXTURE_2D


def create_depth_stencil_texture(width: int, height: int, samples: int = 0) -> int:
    """A GL_DEPTH24_STENCIL8 texture (multisampled with ``samples`` > 0, fixed sample
    locations, as a renderbuffer beside it needs), single-sampled with nearest filtering,
    clamped to its edges. Passes read its depth component; as an attachment it serves as a
    renderbuffer would. Returns its name."""
    name = _u(0)
    _fn("glGenTextures", _i, ctypes.POINTER(_u))(1, ctypes.byref(name))
    target = texture_target(samples)
    previous = _i(0)
    get = _lib().glGetIntegerv
    get.argtypes = [_u, ctypes.POINTER(_i)]
    get(GL_TEXTURE_BINDING_2D_MULTISAMPLE if samples else GL_TEXTURE_BINDING_2D, ctypes.byref(previous))
    _fn("glBindTexture", _u, _u)(target, name.value)
    if samples:
        _fn("glTexImage2DMultisample", _u, _i, _u, _i, _i, ctypes.c_ubyte)(
            target, samples, GL_DEPTH24_STENCIL8, width, height, 1)
    else:
        _fn("glTexImage2D", _u, _i, _i, _i, _i, _i, _u, _u, ctypes.c_void_p)(
            target, 0, GL_DEPTH24_STENCIL8, width, height, 0, GL_DEPTH_STENCIL, GL_UNSIGNED_INT_24_8, None
        )
        for pname, value in ((GL_TEXTURE_MIN_FILTER, GL_NEAREST), (GL_TEXTURE_MAG_FILTER, GL_NEAREST),
                             (GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE), (GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE)):
            _fn("glTexParameteri", _u, _u, _i)(target, pname, value)
        _fn("glTexParameteri", _u, _u, _i)(target, GL_TEXTURE_MAX_LEVEL, 0)
    _fn("glBindTexture", _u, _u)(target, previous.value)
    return name.value


GL_TEXTURE0 = 0x84C0


def bind_texture(unit: int, texture: int, samples: int = 0) -> None:
    """Bind the 2D texture ``texture`` (0: none; multisampled for ``samples`` > 0) to texture
    unit ``unit``."""
    _fn("glActiveTexture", _u)(GL_TEXTURE0 + unit)
    _fn("glBindTexture", _u, _u)(texture_target(samples), texture)


def delete_texture(texture: int) -> None:
    name = _u(texture)
    _fn("glDeleteTextures", _i, ctypes.POINTER(_u))(1, ctypes.byref(name))


def attach_depth_stencil(framebuffer: int, texture: int, samples: int = 0) -> None:
    """Attach the depth-stencil ``texture`` (:func:`create_depth_stencil_texture` of
    ``samples``) to ``framebuffer`` (a moderngl ``glo``)."""
    attach_texture(framebuffer, GL_DEPTH_STENCIL_ATTACHMENT, texture, multisample=samples > 0)


def stencil_test(enabled: bool) -> None:
    _fn("glEnable" if enabled else "glDisable", _u)(GL_STENCIL_TEST)


def stencil_func(func: int, ref: int, mask: int) -> None:
    _fn("glStencilFunc", _u, _i, _u)(func, ref, mask)


def stencil_op(sfail: int, dpfail: int, dppass: int) -> None:
    _fn("glStencilOp", _u, _u, _u)(sfail, dpfail, dppass)


def draw_indexed_triangles(count: int, first: int = 0) -> None:
    """glDrawElements of ``count`` uint32 indices from index ``first`` of the bound vertex
    array's index buffer, with the bound program. ctypes lets go of the GIL for the call, which
    moderngl's ``render`` keeps: other Python threads run while the driver shades and bins
    the triangles (llvmpipe does that in the calling thread, rasterising later)."""
    _fn("glDrawElements", _u, _i, _u, ctypes.c_void_p)(GL_TRIANGLES, count, GL_UNSIGNED_INT, 4 * first or None)


def draw_triangles(count: int, first: int = 0) -> None:
    """glDrawArrays of ``count`` vertices from vertex ``first`` of the bound vertex array
    (one without an index buffer), with the bound program, without the GIL as
    :func:`draw_indexed_triangles`."""
    _fn("glDrawArrays", _u, _i, _i)(GL_TRIANGLES, first, count)


def finish() -> None:
    """glFinish, without the GIL: other Python threads run while this one waits for the
    rasteriser (moderngl's read would wait holding it)."""
    _fn("glFinish")()


def flush() -> None:
    """glFlush: what is drawn so far starts to rasterise (llvmpipe's threads) without a wait."""
    _fn("glFlush")()


def clear_stencil(value: int = 0) -> None:
    _fn("glClearStencil", _i)(value)
    _fn("glClear", _u)(GL_STENCIL_BUFFER_BIT)


def _integer(pname: int) -> int:
    value = _i(0)
    get = _lib().glGetIntegerv
    get.argtypes = [_u, ctypes.POINTER(_i)]
    get(pname, ctypes.byref(value))
    return value.value


def _texture_parameters(texture: int, params: tuple[tuple[int, int], ...]) -> None:
    """glTexParameteri of each (name, value) on the 2D ``texture``; the binding is restored."""
    previous = _integer(GL_TEXTURE_BINDING_2D)
    _fn("glBindTexture", _u, _u)(GL_TEXTURE_2D, texture)
    for pname, value in params:
        _fn("glTexParameteri", _u, _u, _i)(GL_TEXTURE_2D, pname, value)
    _fn("glBindTexture", _u, _u)(GL_TEXTURE_2D, previous)


def texture_wrap(texture: int, wrap_s: int, wrap_t: int) -> None:
    """Set the wrap modes (GL enums, e.g. GL_MIRRORED_REPEAT, which moderngl's ``repeat_x``
    cannot say) of the 2D texture ``texture`` (a moderngl ``glo``); the binding is restored."""
    _texture_parameters(texture, ((GL_TEXTURE_WRAP_S, wrap_s), (GL_TEXTURE_WRAP_T, wrap_t)))


def attach_texture(framebuffer: int, attachment: int, texture: int, level: int = 0, *,
                   multisample: bool = False) -> None:
    """Attach ``level`` of the 2D (``multisample``: 2D multisample) ``texture`` to
    ``framebuffer`` (a moderngl ``glo``) at ``attachment`` (GL_COLOR_ATTACHMENT0,
    GL_DEPTH_STENCIL_ATTACHMENT); the binding is restored."""
    previous = _i(0)
    get = _lib().glGetIntegerv
    get.argtypes = [_u, ctypes.POINTER(_i)]
    get(GL_FRAMEBUFFER_BINDING, ctypes.byref(previous))
    _fn("glBindFramebuffer", _u, _u)(GL_FRAMEBUFFER, framebuffer)
    _fn("glFramebufferTexture2D", _u, _u, _u, _u, _i)(
        GL_FRAMEBUFFER, attachment, GL_TEXTURE_2D_MULTISAMPLE if multisample else GL_TEXTURE_2D, texture, level)
    status = _lib().glCheckFramebufferStatus
    status.argtypes, status.restype = [_u], _u
    ok = status(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE
    _fn("glBindFramebuffer", _u, _u)(GL_FRAMEBUFFER, previous.value)
    if not ok:
        raise RuntimeError("framebuffer incomplete")


def texture_levels(texture: int, base: int, top: int) -> None:
    """The mip levels ``base..top`` of the 2D ``texture`` are the ones sampled (a pass may
    then render into a level outside them); the binding is restored."""
    _texture_parameters(texture, ((GL_TEXTURE_BASE_LEVEL, base), (GL_TEXTURE_MAX_LEVEL, top)))
