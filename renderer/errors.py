"""The renderer's exceptions. The whole tree, the service's classes and every HTTP status
included, is drawn once in ``service/errors.py``; ``service/http/problems.py`` maps it.

Each class's docstring says when it is raised; the messages say what to fix.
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
