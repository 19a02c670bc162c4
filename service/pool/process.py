"""One worker process as the pool sees it: the spawned process, its pipe, its reply buffer,
a reader thread.

The reader thread blocks on the pipe and posts every message to the event loop, a
rendered body already read back from the reply buffer (:mod:`service.pool.reply_buffer`)
so the loop never touches it; when the pipe closes (the worker exited, crashed or was
killed) it reaps the process, closes the buffer and posts its exit code. All other state
lives in the pool, on the loop thread.
"""

from __future__ import annotations

import asyncio
import logging
import multiprocessing
import threading
from collections.abc import Callable
from multiprocessing.context import SpawnContext, SpawnProcess

from service.pool import worker
from service.pool.protocol import Cancel, Job, WorkerConfig
from service.pool.reply_buffer import ReplyBuffer, ReplyBufferError
from service.timeline import stamp

log = logging.getLogger("inkmesh.pool")
_REAP_TIMEOUT_S = 10.0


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
        self._reader = threading.Thread(target=self._read, name=f"inkmesh-reader-{config.index}", daemon=True)

    @property
    def pid(self) -> int | None:
        return self._process.pid

    def start(self) -> None:
        try:
            self._process.start()
        except BaseException:
            if self._buffer is not None:
                self._buffer.close()
            raise
        self._child.close()  # only the worker holds its end now: its death is our EOF
        self._reader.start()

    def send(self, job: Job | Cancel | None) -> None:
        """Raises OSError when the worker is gone (the reader thread reports the exit)."""
        self._conn.send(job)

    def kill(self) -> None:
        if self._process.is_alive():
            self._process.kill()

    def join(self, timeout: float) -> bool:
        """Wait for the reader thread (and so the process) to finish; True if it did."""
        self._reader.join(timeout)
        return not self._reader.is_alive()

    def _read(self) -> None:
        while True:
            try:
                message = self._conn.recv()
                stamp("reader.recv")
            except (EOFError, OSError):
                break
            except Exception:  # an unpicklable reply: treat the worker as broken
                log.exception("worker %d sent an unreadable message", self.config.index)
                self.kill()
                break
            if self._buffer is not None:
                try:
                    message = self._buffer.unpack(message)
                except (ReplyBufferError, OSError) as exc:  # as broken as an unreadable message
                    log.error("worker %d sent a reply its buffer does not hold: %s", self.config.index, exc)
                    self.kill()
                    break
            stamp("reader.unpacked")
            self._post(self._on_message, message)
        self._process.join(_REAP_TIMEOUT_S)
        if self._process.exitcode is None:  # closed its pipe but does not exit
            self._process.kill()
            self._process.join()
        self._conn.close()
        if self._buffer is not None:  # the worker's descriptor died with it: the pages are freed
            self._buffer.close()
        self._post(self._on_exit, self._process.exitcode)

    def _post(self, callback: Callable[[WorkerProcess, object], None] | Callable[[WorkerProcess, int | None], None],
              value: object) -> None:
        try:
            self._loop.call_soon_threadsafe(callback, self, value)  # type: ignore[arg-type]
        except RuntimeError:  # the loop is closed: the service is gone
            pass
