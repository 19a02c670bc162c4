"""A rendered body from a worker process to the pool: pickled through the pipe vs the reply buffer.

Run as ``.venv/bin/python bench/reply_transfer.py [--runs N]``. One ``spawn``-ed process
plays the worker: per request it sends a :class:`Rendered` of the asked size (random
bytes, made before the clock starts) either through the pipe, pickled as before, or with
:meth:`ReplyBuffer.pack`; the parent times request to body-in-hand (``unpack`` included)
and adds the CPU both processes spent (schedstat). Sizes: a fandisk 256² PNG, a bunny 1024²
PNG, a 4096² PNG and a large SVG. Both paths and all sizes, in a shuffled order, within each round.
"""

from __future__ import annotations

import argparse
import multiprocessing
import os
import random
import statistics
import sys
import time
from multiprocessing.connection import Connection
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parents[1]))

from service.pool.protocol import Rendered  # noqa: E402
from service.pool.reply_buffer import ReplyBuffer  # noqa: E402

SIZES = {"14 KB (fandisk 256² PNG)": 14_000, "138 KB (bunny 1024² PNG)": 138_000,
         "1.2 MB (4096² toon PNG)": 1_200_000, "24 MB (a large SVG)": 24_000_000}


def cpu_s(pid: int) -> float:
    total = 0
    for task in os.listdir(f"/proc/{pid}/task"):
        try:
            total += int(Path(f"/proc/{pid}/task/{task}/schedstat").read_text().split()[0])
        except FileNotFoundError:
            pass
    return total / 1e9


def worker(conn: Connection, buffer: ReplyBuffer) -> None:
    bodies = {size: os.urandom(size) for size in SIZES.values()}
    conn.send("ready")
    while (ask := conn.recv()) is not None:
        size, buffered = ask
        reply = Rendered(bodies[size], "image/png", "bench", False, ("x",))
        conn.send(buffer.pack(reply) if buffered else reply)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--runs", type=int, default=30)
    args = parser.parse_args()
    buffer = ReplyBuffer.create()
    if buffer is None:
        raise SystemExit("no memfd_create here: every reply goes through the pipe")
    ctx = multiprocessing.get_context("spawn")
    conn, child = ctx.Pipe(duplex=True)
    proc = ctx.Process(target=worker, args=(child, buffer), daemon=True)
    proc.start()
    child.close()
    assert conn.recv() == "ready"
    wall: dict[tuple[str, bool], list[float]] = {(n, b): [] for n in SIZES for b in (False, True)}
    cpu: dict[tuple[str, bool], list[float]] = {key: [] for key in wall}
    rng = random.Random(0)
    for _ in range(args.runs):
        order = list(wall)
        rng.shuffle(order)  # no size always first after the worker slept
        for name, buffered in order:
            samples = wall[(name, buffered)]
            c0 = cpu_s(os.getpid()) + cpu_s(proc.pid)
            t0 = time.perf_counter()
            conn.send((SIZES[name], buffered))
            reply = buffer.unpack(conn.recv())
            samples.append(time.perf_counter() - t0)
            cpu[(name, buffered)].append(cpu_s(os.getpid()) + cpu_s(proc.pid) - c0)
            assert isinstance(reply, Rendered) and len(reply.body) == SIZES[name]
    conn.send(None)
    proc.join(10)
    print(f"\nmedians of {args.runs} interleaved rounds, {os.cpu_count()} CPUs\n")
    print("| body | pipe (pickled) ms | reply buffer ms | ratio | pipe CPU ms | buffer CPU ms |")
    print("|---|---:|---:|---:|---:|---:|")
    for name in SIZES:
        p, b = (statistics.median(wall[(name, x)]) for x in (False, True))
        pc, bc = (statistics.median(cpu[(name, x)]) for x in (False, True))
        print(f"| {name} | {1e3 * p:.3f} | {1e3 * b:.3f} | {b / p:.2f} | {1e3 * pc:.3f} | {1e3 * bc:.3f} |")


if __name__ == "__main__":
    main()
