"""The reply buffer on its own: bytes in, the same bytes out, across a spawned process too;
what it refuses, and that it leaves nothing behind."""

from __future__ import annotations

import hashlib
import multiprocessing
import os
from collections.abc import Iterator
from multiprocessing.connection import Connection
from pathlib import Path

import pytest

from service.pool import reply_buffer
from service.pool.protocol import Failed, Rendered
from service.pool.reply_buffer import KEEP_BYTES, ReplyBuffer, ReplyBufferError

pytestmark = pytest.mark.skipif(not hasattr(os, "memfd_create"), reason="no memfd_create on this OS")


def rendered(body: bytes) -> Rendered:
    return Rendered(body, "image/png", "test", False, ("a",), {"X-Test": "1"})


def memfds() -> list[str]:
    """This process's open reply-buffer descriptors, as /proc names them."""
    found = []
    for fd in os.listdir("/proc/self/fd"):
        try:
            target = os.readlink(f"/proc/self/fd/{fd}")
        except FileNotFoundError:  # the listing's own descriptor
            continue
        if reply_buffer.NAME in target:
            found.append(target)
    return found


@pytest.fixture
def buffer() -> Iterator[ReplyBuffer]:
    made = ReplyBuffer.create()
    assert made is not None
    yield made
    made.close()


@pytest.mark.parametrize("size", [1, 1000, 3 * 2**20 + 7, KEEP_BYTES + 12345])
def test_a_body_packed_comes_back_byte_for_byte(buffer: ReplyBuffer, size: int) -> None:
    body = os.urandom(size)
    sent = buffer.pack(rendered(body))
    assert isinstance(sent, Rendered) and sent.body == b"" and sent.buffered == size
    back = buffer.unpack(sent)
    assert isinstance(back, Rendered) and back.buffered is None
    assert back.body == body
    assert (back.media_type, back.held, back.headers) == ("image/png", ("a",), {"X-Test": "1"})


def test_a_shorter_reply_after_a_longer_one_is_not_padded_with_the_old_bytes(buffer: ReplyBuffer) -> None:
    assert buffer.unpack(buffer.pack(rendered(b"x" * 5000))) == rendered(b"x" * 5000)
    back = buffer.unpack(buffer.pack(rendered(b"short")))
    assert isinstance(back, Rendered) and back.body == b"short"


def test_other_messages_and_empty_bodies_go_through_the_pipe_untouched(buffer: ReplyBuffer) -> None:
    failed = Failed("MeshError", "bad", ())
    assert buffer.pack(failed) is failed and buffer.unpack(failed) is failed
    empty = rendered(b"")
    assert buffer.pack(empty) is empty


def test_a_reply_announcing_more_than_the_buffer_holds_is_an_error(buffer: ReplyBuffer) -> None:
    sent = buffer.pack(rendered(b"12345"))
    assert isinstance(sent, Rendered)
    with pytest.raises(ReplyBufferError, match="holds 5 bytes, the reply announced 6"):
        buffer.unpack(Rendered(b"", "image/png", "test", False, (), buffered=6))


def test_a_buffer_that_refuses_the_write_sends_the_body_through_the_pipe(tmp_path: Path) -> None:
    path = tmp_path / "read-only"
    path.write_bytes(b"")
    fd = os.open(path, os.O_RDONLY)  # pwrite fails with EBADF, as a full memory cgroup would with ENOSPC
    broken = ReplyBuffer(fd)
    try:
        reply = rendered(b"the image")
        assert broken.pack(reply) is reply
    finally:
        broken.close()


def test_trim_gives_back_what_a_large_reply_grew_the_file_by(buffer: ReplyBuffer) -> None:
    buffer.unpack(buffer.pack(rendered(b"\0" * (KEEP_BYTES + 2**20))))
    assert os.fstat(buffer.fd).st_size == KEEP_BYTES + 2**20
    buffer.trim()
    assert os.fstat(buffer.fd).st_size == KEEP_BYTES
    body = os.urandom(2**20)
    assert buffer.unpack(buffer.pack(rendered(body))) == rendered(body)


def test_the_buffer_has_no_name_and_closing_it_releases_it() -> None:
    before = len(memfds())
    shm_before = set(os.listdir("/dev/shm")) if os.path.isdir("/dev/shm") else set()
    made = ReplyBuffer.create()
    assert made is not None
    made.unpack(made.pack(rendered(b"abc")))
    assert len(memfds()) == before + 1 and memfds()[-1].endswith("(deleted)")
    if os.path.isdir("/dev/shm"):
        assert set(os.listdir("/dev/shm")) == shm_before
    made.close()
    assert len(memfds()) == before


def _child(conn: Connection, buffer: ReplyBuffer, size: int) -> None:
    """Spawn target: write a body of ``size`` seeded bytes, send what the pipe would carry."""
    body = hashlib.shake_256(b"seed").digest(size)
    conn.send(buffer.pack(rendered(body)))
    conn.close()


def test_a_spawned_process_writes_through_the_descriptor_it_was_given(buffer: ReplyBuffer) -> None:
    """The descriptor crosses ``spawn`` as the pipe's does; the body comes back whole."""
    size = 5 * 2**20 + 3
    ctx = multiprocessing.get_context("spawn")
    parent, child = ctx.Pipe()
    proc = ctx.Process(target=_child, args=(child, buffer, size))
    proc.start()
    child.close()
    message = parent.recv()
    proc.join(30)
    assert proc.exitcode == 0
    assert isinstance(message, Rendered) and message.body == b"" and message.buffered == size
    back = buffer.unpack(message)
    assert isinstance(back, Rendered) and back.body == hashlib.shake_256(b"seed").digest(size)
