"""Appearance read from uploads: materials, textures, vertex colors and parts, as plain data.

``renderer.mesh.load_mesh`` uses these modules; the names a renderer or the service needs are
re-exported here. No GL and no HTTP in this package.

::

    materials.py   Material, AlphaMode          textures.py  Texture, Sampler, Wrap, Filter
    archive.py     zip uploads under limits     resolver.py  referenced files, memory only
    upload.py      the model file of an upload  scene.py     trimesh scene -> per-corner arrays
    gltf.py        what glTF JSON says beyond trimesh
    obj.py         OBJ parts, MTL materials     off.py       COFF colors
    trimesh_look.py  trimesh's materials, nameless formats
    summary.py     asset_summary(mesh) for the mesh info
"""

from __future__ import annotations

from renderer.assets.archive import ArchiveLimits
from renderer.assets.materials import RGBA, AlphaMode, Material
from renderer.assets.summary import asset_summary
from renderer.assets.textures import Filter, Sampler, Texture, Wrap

__all__ = ["RGBA", "AlphaMode", "ArchiveLimits", "Filter", "Material", "Sampler", "Texture", "Wrap", "asset_summary"]
