"""A worker's reply bytes, passed beside the pipe in an anonymous shared-memory file.

The pipe pickles a reply: the image's bytes are copied into the pickle, through the socket
in 200 KiB pieces (each a wake-up of the other side), out into a buffer and again into a
``bytes`` by the unpickler. Instead the worker writes the body it encoded into one
``memfd`` (``os.pwrite``: one copy) and sends only the small :class:`Rendered` message with
``buffered = len(body)``; the pool's reader thread takes the bytes out with one
``os.pread`` before the reply reaches the event loop. A worker handles one job at a time
and gets the next only after its reply was read, so one file per worker suffices.

The file has no name (``memfd_create``): nothing is left in ``/dev/shm`` whatever dies
when, and its pages are freed when the worker and the pool have both closed it (the
kernel closes a dead process's descriptors). Writing is a syscall, not a store through a
mapping, so a full memory cgroup is an ``OSError`` the worker answers by sending the bytes
through the pipe instead, never a SIGBUS. The file grows with the largest reply and shrinks
back to :data:`KEEP_BYTES` before the next job. Where ``memfd_create`` is missing (not
Linux) there is no buffer and every reply goes through the pipe.

The descriptor reaches the ``spawn``-ed worker the way the pipe's own does: pickled among
the process's arguments as :func:`multiprocessing.reduction.DupFd`, which hands the child
the same descriptor.
"""

from __future__ import annotations

import logging
import os
from dataclasses import replace
from multiprocessing import reduction
from typing import Any

from service.pool.protocol import Rendered, Reply

log = logging.getLogger("inkmesh.pool")
NAME = "inkmesh-reply"  # what /proc/<pid>/fd/<n> shows: "/memfd:inkmesh-reply (deleted)"
KEEP_BYTES = 8 * 2**20  # a grown file shrinks back to this before the next job


class ReplyBufferError(Exception):
    """The buffer does not hold the bytes a reply announced (a broken worker)."""


class ReplyBuffer:
    """One worker's reply file: the pool creates it (:meth:`create`), the worker writes
    (:meth:`pack`), the pool reads (:meth:`unpack`); each side closes its descriptor."""

    def __init__(self, fd: int) -> None:
        self.fd = fd
        self._size = 0  # the file's size as this side last left it (the worker's view)

    @classmethod
    def create(cls) -> ReplyBuffer | None:
        """A new empty buffer, or None where the OS has no ``memfd_create``."""
        make = getattr(os, "memfd_create", None)
        if make is None:
            return None
        try:
            return cls(make(NAME, os.MFD_CLOEXEC))
        except OSError as exc:  # e.g. out of descriptors: the pipe still works
            log.warning("no reply buffer (%s); replies go through the pipe", exc)
            return None

    def __reduce__(self) -> tuple[Any, ...]:
        return _rebuild, (reduction.DupFd(self.fd),)

    def pack(self, reply: Reply) -> Reply:
        """``reply`` as it should go down the pipe: a :class:`Rendered` with its body
        written here and ``buffered`` set, or ``reply`` itself (other messages, and a body
        the file could not take)."""
        if not isinstance(reply, Rendered) or not reply.body:
            return reply
        body = reply.body
        try:
            written = 0
            with memoryview(body) as view:
                while written < len(body):
                    written += os.pwrite(self.fd, view[written:], written)
        except OSError as exc:
            log.warning("reply of %d bytes sent through the pipe: the reply buffer refused it (%s)", len(body), exc)
            return reply
        self._size = max(self._size, len(body))
        return replace(reply, body=b"", buffered=len(body))

    def unpack(self, reply: object) -> object:
        """``reply`` with its body read back, when it announced one in the buffer.

        Raises :class:`ReplyBufferError` when the buffer holds fewer bytes than announced.
        """
        if not isinstance(reply, Rendered) or reply.buffered is None:
            return reply
        size = reply.buffered
        chunks: list[bytes] = []
        got = 0
        while got < size:
            chunk = os.pread(self.fd, size - got, got)
            if not chunk:
                raise ReplyBufferError(f"the reply buffer holds {got:,} bytes, the reply announced {size:,}")
            chunks.append(chunk)
            got += len(chunk)
        body = chunks[0] if len(chunks) == 1 else b"".join(chunks)
        return replace(reply, body=body, buffered=None)

    def trim(self) -> None:
        """Give back what a large reply grew the file by (the worker, before its next job:
        the pool has read the last reply by then)."""
        if self._size > KEEP_BYTES:
            try:
                os.ftruncate(self.fd, KEEP_BYTES)
                self._size = KEEP_BYTES
            except OSError:
                pass

    def close(self) -> None:
        if self.fd >= 0:
            os.close(self.fd)
            self.fd = -1


def _rebuild(dup: Any) -> ReplyBuffer:
    return ReplyBuffer(dup.detach())
