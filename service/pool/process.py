"""One worker process as the pool sees it: the spawned process, its pipe, its reply buffer.

The event loop reads the pipe itself (``loop.add_reader``; :mod:`service.pool.frames`
reads without blocking and at most a bounded amount per turn): every message goes to
``on_message`` on the loop in the order the worker sent it, a rendered body already read
back from the reply buffer (:mod:`service.pool.reply_buffer`), one over
:data:`THREAD_UNPACK_BYTES` read on a thread of its own so the loop never copies it. No
thread sits between the worker's reply and the loop, so a reply costs one wake-up, the
loop's. When the pipe closes (the worker exited, crashed or was killed) a thread reaps
the process; then, on the loop, the buffer is closed and ``on_exit`` gets its exit code.
All other state lives in the pool, on the loop thread.
"""

from __future__ import annotations

import asyncio
import logging
import multiprocessing
import pickle
import threading
from collections import deque
from collections.abc import Callable
from multiprocessing.context import SpawnContext, SpawnProcess

from service.pool import worker
from service.pool.frames import FrameReader
from service.pool.protocol import Cancel, Job, Rendered, WorkerConfig
from service.pool.reply_buffer import ReplyBuffer, ReplyBufferError
from service.timeline import stamp

log = logging.getLogger("inkmesh.pool")
_REAP_TIMEOUT_S = 10.0
THREAD_UNPACK_BYTES = 1 * 2**20  # a body past this is read back from the buffer off the loop


class WorkerProcess:
    def __init__(self, config: WorkerConfig, loop: asyncio.AbstractEventLoop, *,
                 on_message: Callable[[WorkerProcess, object], None],
                 on_exit: Callable[[WorkerProcess, int | None], None]) -> None:
        self.config = config
        self._loop = loop
        self._on_message = on_message
        self._on_exit = on_exit
        ctx: SpawnContext = multiprocessing.get_context("spawn")
        self._conn, child = ctx.Pipe(duplex=True)
        self._buffer = ReplyBuffer.create()
        self._process: SpawnProcess = ctx.Process(
            target=worker.main, args=(child, config, self._buffer), name=f"inkmesh-worker-{config.index}",
            daemon=True,
        )
        self._child = child
        self._frames = FrameReader(self._conn.fileno())
        self._inbox: deque[bytes] = deque()  # frames read, not yet delivered
        self._unpacking = False  # a large body is being read back on a thread: deliver nothing else
        self._closing = False  # the pipe closed or the worker is broken: reap once the inbox is empty
        self._exited = threading.Event()

    @property
    def pid(self) -> int | None:
        return self._process.pid

    def start(self) -> None:
        """On the loop thread."""
        try:
            self._process.start()
        except BaseException:
            self._frames.close()
            if self._buffer is not None:
                self._buffer.close()
            raise
        self._child.close()  # only the worker holds its end now: its death is our EOF
        self._loop.add_reader(self._conn.fileno(), self._readable)

    def send(self, job: Job | Cancel | None) -> None:
        """Raises OSError when the worker is gone (the loop then sees EOF and reports the exit)."""
        self._conn.send(job)

    def kill(self) -> None:
        if self._process.is_alive():
            self._process.kill()

    def join(self, timeout: float) -> bool:
        """Wait (off the loop) until the process is reaped and its exit reported; True if it was."""
        return self._exited.wait(timeout)

    # -- on the loop -----------------------------------------------------------------------

    def _readable(self) -> None:
        try:
            self._inbox.extend(self._frames.read())
        except OSError:
            self._closing = True
        if self._frames.eof:
            self._closing = True
        self._deliver()

    def _deliver(self) -> None:
        while self._inbox and not self._unpacking:
            payload = self._inbox.popleft()
            stamp("reader.recv")
            try:
                message = pickle.loads(payload)
            except Exception:  # an unpicklable reply: treat the worker as broken
                log.exception("worker %d sent an unreadable message", self.config.index)
                self._broken()
                break
            if self._buffer is not None and isinstance(message, Rendered) and message.buffered is not None:
                if message.buffered > THREAD_UNPACK_BYTES:
                    self._unpacking = True
                    threading.Thread(target=self._unpack_aside, args=(message,), daemon=True,
                                     name=f"inkmesh-unpack-{self.config.index}").start()
                    return
                try:
                    message = self._buffer.unpack(message)
                except (ReplyBufferError, OSError) as exc:
                    self._refused(exc)
                    break
            stamp("reader.unpacked")
            self._on_message(self, message)
        if self._closing and not self._unpacking:
            self._close()

    def _unpack_aside(self, message: Rendered) -> None:
        """On its own thread: the body read back, then delivered on the loop."""
        assert self._buffer is not None
        try:
            result: object = self._buffer.unpack(message)
        except (ReplyBufferError, OSError) as exc:
            result = exc
        self._post(self._unpacked, result)

    def _unpacked(self, result: object) -> None:
        self._unpacking = False
        if isinstance(result, Exception):
            self._refused(result)
        else:
            self._on_message(self, result)
        self._deliver()

    def _refused(self, exc: Exception) -> None:
        log.error("worker %d sent a reply its buffer does not hold: %s", self.config.index, exc)
        self._broken()  # as broken as an unreadable message

    def _broken(self) -> None:
        self.kill()
        self._inbox.clear()
        self._closing = True

    def _close(self) -> None:
        """The pipe is done with: stop reading, reap the process on a thread."""
        if self._conn.closed:
            return
        self._loop.remove_reader(self._conn.fileno())
        self._frames.close()
        self._conn.close()
        threading.Thread(target=self._reap, daemon=True, name=f"inkmesh-reap-{self.config.index}").start()

    def _reap(self) -> None:
        self._process.join(_REAP_TIMEOUT_S)
        if self._process.exitcode is None:  # closed its pipe but does not exit
            self._process.kill()
            self._process.join()
        self._post(self._exit, self._process.exitcode)

    def _exit(self, exitcode: int | None) -> None:
        if self._buffer is not None:  # the worker's descriptor died with it: the pages are freed
            self._buffer.close()
        self._exited.set()
        self._on_exit(self, exitcode)

    def _post(self, callback: Callable[..., None], value: object) -> None:
        try:
            self._loop.call_soon_threadsafe(callback, value)
        except RuntimeError:  # the loop is closed: the service is gone
            self._exited.set()
