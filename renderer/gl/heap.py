"""glibc heap settings for a process that renders with llvmpipe.

llvmpipe bins every frame's triangles into 64 KB blocks it mallocs, and frees all but one
of them when the frame is rasterised. They come from the top of the heap, and with glibc's
defaults each frame's frees leave more than ``M_TRIM_THRESHOLD`` (128 KB) free at the top,
so ``free`` hands it back to the kernel and the next frame faults every page in again: the
bunny's 1024² toon frame paid ~1,500 page faults (~3 ms of kernel time, on the thread that
feeds the rasteriser) per frame.

:func:`keep_frame_heap` keeps up to :data:`TRIM_THRESHOLD` free at the top instead, and
fixes the mmap threshold at 32 MB: setting any of these turns off glibc's dynamic mmap
threshold, whose ceiling is that same 32 MB, so allocations are served from where they
were once the threshold had grown. A variable ``MALLOC_TRIM_THRESHOLD_`` or
``MALLOC_MMAP_THRESHOLD_`` set by the operator wins (nothing is changed then). Only glibc
has ``mallopt``; elsewhere this does nothing.
"""

from __future__ import annotations

import ctypes
import ctypes.util
import os
import platform

M_TRIM_THRESHOLD = -1
M_MMAP_THRESHOLD = -3
TRIM_THRESHOLD = 64 * 2**20  # free heap kept at the top: a few frames' bins
MMAP_THRESHOLD = 32 * 2**20  # glibc's DEFAULT_MMAP_THRESHOLD_MAX on 64-bit
_OPERATOR = ("MALLOC_TRIM_THRESHOLD_", "MALLOC_MMAP_THRESHOLD_", "MALLOC_TOP_PAD_")


def keep_frame_heap() -> bool:
    """Apply the settings above once per process; whether they were applied."""
    if platform.libc_ver()[0] != "glibc" or any(name in os.environ for name in _OPERATOR):
        return False
    libc = ctypes.CDLL(ctypes.util.find_library("c") or "libc.so.6")
    mallopt = libc.mallopt
    mallopt.argtypes = [ctypes.c_int, ctypes.c_int]
    mallopt.restype = ctypes.c_int
    return bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
