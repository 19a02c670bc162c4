"""Messages of a :class:`multiprocessing.connection.Connection` read without blocking, so
the event loop itself can read a worker's pipe (``loop.add_reader``).

``Connection.send`` frames each pickle with a 4-byte big-endian signed length (or ``-1``
and an 8-byte length past 2 GiB) and ``Connection.recv`` blocks until a whole frame is in.
:class:`FrameReader` takes what the socket holds now (``MSG_DONTWAIT``, at most
``budget`` bytes per :meth:`FrameReader.read`, so one huge reply is gathered over several
turns of the loop and never holds it up), and hands back each complete frame's pickle.
The descriptor is the connection's own socket, duplicated: blocking writes on the
connection (``Connection.send``) keep working, since no flag of the socket changes.
"""

from __future__ import annotations

import os
import socket
import struct

CHUNK_BYTES = 1 * 2**20  # one recv's size
BUDGET_BYTES = 4 * 2**20  # what one read() takes at most before the loop runs other work
_SHORT = struct.Struct("!i")
_LONG = struct.Struct("!Q")


class FrameReader:
    def __init__(self, fd: int, *, budget: int = BUDGET_BYTES) -> None:
        self._sock = socket.socket(fileno=os.dup(fd))
        self._budget = budget
        self._pending = bytearray()
        self.eof = False  # the other end closed (what is left in ``_pending`` is a cut-off frame)

    def read(self) -> list[bytes]:
        """The complete frames' payloads now readable, in order; sets :attr:`eof` when the
        other end has closed. Never blocks. Raises OSError from the socket."""
        taken = 0
        while taken < self._budget:
            try:
                chunk = self._sock.recv(min(CHUNK_BYTES, self._budget - taken), socket.MSG_DONTWAIT)
            except (BlockingIOError, InterruptedError):
                break
            if not chunk:
                self.eof = True
                break
            self._pending += chunk
            taken += len(chunk)
        return self._frames()

    def _frames(self) -> list[bytes]:
        frames = []
        start = 0
        pending = self._pending
        while True:
            if len(pending) - start < _SHORT.size:
                break
            (size,) = _SHORT.unpack_from(pending, start)
            header = _SHORT.size
            if size == -1:
                if len(pending) - start < header + _LONG.size:
                    break
                (size,) = _LONG.unpack_from(pending, start + header)
                header += _LONG.size
            if len(pending) - start - header < size:
                break
            frames.append(bytes(pending[start + header:start + header + size]))
            start += header + size
        if start:
            del pending[:start]
        return frames

    @property
    def partial(self) -> int:
        """Bytes of a frame not yet complete."""
        return len(self._pending)

    def close(self) -> None:
        self._sock.close()

