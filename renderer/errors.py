"""The renderer's exception tree. ``service/errors.py`` alone maps it to HTTP.

::

    InkmeshError
      MeshError            400  bad mesh: empty, unparsable, NaN/inf, no faces, bad indices
        UnsupportedFormat  415  a format trimesh cannot read
      LimitExceeded        413  over a configured limit (faces, size, method face cap)
      CameraError          422  a camera that sees nothing: eye at the target, coordinates overflowing
      RenderTimeout        504  a render overran its deadline
      RenderError          500  the GL side failed (context, shader, driver)
        ShaderError        500  a shader failed to load, include or compile
"""

from __future__ import annotations


class InkmeshError(Exception):
    """Base of every error the library raises on purpose."""


class MeshError(InkmeshError):
    """The mesh cannot be used: the message says what is wrong with it."""


class UnsupportedFormat(MeshError):
    """The file format is not one inkmesh reads."""


class LimitExceeded(InkmeshError):
    """The input is over a configured limit; the message names the limit."""


class CameraError(InkmeshError):
    """The camera cannot be built for this mesh (the request's fault, not the mesh's)."""


class RenderTimeout(InkmeshError):
    """The render did not finish within its deadline."""


class RenderError(InkmeshError):
    """The GL side failed."""


class ShaderError(RenderError):
    """A shader source could not be loaded, included or compiled."""
