"""The loop's non-blocking reader of a worker's pipe against the real ``Connection.send``:
every message whole and in order, one larger than the socket's buffer gathered over
several reads, a budget per read, and a sender that dies mid-message."""

from __future__ import annotations

import multiprocessing
import pickle
import select
import threading

import pytest

from service.pool.frames import FrameReader
from service.pool.protocol import Failed, Progress, Rendered


def pipe() -> tuple[multiprocessing.connection.Connection, multiprocessing.connection.Connection]:
    return multiprocessing.get_context("spawn").Pipe(duplex=True)


def read_all(reader: FrameReader, fd: int, want: int, timeout: float = 10.0) -> list[object]:
    """Messages until ``want`` came in (or EOF), waiting for the descriptor between reads."""
    got: list[object] = []
    while len(got) < want and not reader.eof:
        readable, _, _ = select.select([fd], [], [], timeout)
        assert readable, "the reader waited for a message that never came"
        got.extend(pickle.loads(frame) for frame in reader.read())
    return got


def test_small_messages_come_whole_and_in_order() -> None:
    ours, theirs = pipe()
    reader = FrameReader(ours.fileno())
    sent = [Progress(1, 3), Progress(2, 3), Failed("MeshError", "bad", ("a",))]
    for message in sent:
        theirs.send(message)
    assert read_all(reader, ours.fileno(), len(sent)) == sent
    assert reader.read() == [] and not reader.eof  # nothing more, and it did not block
    reader.close()


def test_a_message_larger_than_the_socket_buffer_is_gathered_over_several_reads() -> None:
    """A body sent through the pipe (the reply buffer refused it): the sender blocks until
    the reader has taken part of it, so it cannot arrive in one read."""
    ours, theirs = pipe()
    reader = FrameReader(ours.fileno(), budget=64 * 2**10)
    body = bytes(range(256)) * (12 * 2**20 // 256)  # 12 MiB, far over the socket buffer
    message = Rendered(body, "image/png", "test", False, ("a",))
    sender = threading.Thread(target=lambda: (theirs.send(message), theirs.send(Progress(1, 1))))
    sender.start()
    reads = 0
    got: list[object] = []
    while len(got) < 2:
        select.select([ours.fileno()], [], [], 10.0)
        frames = reader.read()
        reads += 1
        assert reader.partial <= len(pickle.dumps(message)) + 8
        got.extend(pickle.loads(f) for f in frames)
    sender.join(10)
    assert reads > len(body) // (64 * 2**10) // 2  # the budget bounds each read
    assert got == [message, Progress(1, 1)]
    reader.close()


def test_the_long_header_past_2_gib_is_understood() -> None:
    """Connection frames over 2 GiB as -1 and an 8-byte length; built by hand here."""
    import struct

    ours, theirs = pipe()
    reader = FrameReader(ours.fileno())
    payload = pickle.dumps(Progress(7, 9))
    theirs._send(struct.pack("!i", -1) + struct.pack("!Q", len(payload)) + payload)  # type: ignore[attr-defined]
    assert read_all(reader, ours.fileno(), 1) == [Progress(7, 9)]
    reader.close()


@pytest.mark.parametrize("cut", [2, 4, 100])
def test_a_sender_dying_mid_message_is_eof_and_the_messages_before_it_arrive(cut: int) -> None:
    ours, theirs = pipe()
    reader = FrameReader(ours.fileno())
    theirs.send(Progress(1, 2))
    whole = pickle.dumps(Rendered(b"x" * 1000, "image/png", "test", False, ()))
    import struct

    frame = struct.pack("!i", len(whole)) + whole
    theirs._send(frame[:cut])  # type: ignore[attr-defined]
    theirs.close()
    got = read_all(reader, ours.fileno(), 2)
    assert got == [Progress(1, 2)] and reader.eof and reader.partial == cut
    reader.close()


def test_writes_on_the_connection_still_block_normally() -> None:
    """The reader's socket is a duplicate read with MSG_DONTWAIT: the connection's own
    blocking sends (jobs to the worker) are unchanged, however large."""
    ours, theirs = pipe()
    reader = FrameReader(ours.fileno())
    big = b"y" * (8 * 2**20)
    received: list[object] = []
    receiver = threading.Thread(target=lambda: received.append(theirs.recv()))
    receiver.start()
    ours.send(big)  # would raise BlockingIOError if the socket had been made non-blocking
    receiver.join(10)
    assert received == [big]
    reader.close()
