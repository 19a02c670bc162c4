"""RedisMeshStore against a real redis-server (started here on a loopback port, no mocks):
the store contract, TTL and LRU bounds, two replicas sharing one Redis, and an outage."""

from __future__ import annotations

import json
import subprocess
import time
from collections.abc import Iterator
from concurrent.futures import ThreadPoolExecutor
from pathlib import Path

import httpx
import pytest
import redis
from keyed import keyed, keys_file
from liveserver import CUBE, SMALL, LiveServer, assert_problem, base_settings, free_port, start_server, stop_server
from mesh_entries import info
from sysdeps import ensure_apt

from renderer.errors import LimitExceeded
from service.errors import NotFound
from service.store.redis import KEY_PREFIX, RedisMeshStore, StoreUnavailable, redacted


class RedisServer:
    """A throwaway redis-server: no persistence, 64 MiB, allkeys-lru; stop() and start()
    again on the same port to simulate an outage."""

    def __init__(self, workdir: Path) -> None:
        self.workdir = workdir
        self.port = free_port()
        self.url = f"redis://127.0.0.1:{self.port}/0"
        self.proc: subprocess.Popen[bytes] | None = None

    def start(self) -> None:
        self.proc = subprocess.Popen(
            ["redis-server", "--port", str(self.port), "--bind", "127.0.0.1", "--save", "",
             "--appendonly", "no", "--dir", str(self.workdir), "--maxmemory", "64mb",
             "--maxmemory-policy", "allkeys-lru", "--daemonize", "no", "--loglevel", "warning"],
            stdout=subprocess.DEVNULL, stderr=subprocess.STDOUT,
        )
        end = time.monotonic() + 20
        while True:
            try:
                with redis.Redis(port=self.port, socket_connect_timeout=0.5) as probe:
                    if probe.ping():
                        return
            except redis.ConnectionError:
                pass
            if self.proc.poll() is not None or time.monotonic() > end:
                raise AssertionError(f"redis-server on port {self.port} did not start")
            time.sleep(0.05)

    def stop(self) -> None:
        if self.proc is not None and self.proc.poll() is None:
            self.proc.terminate()
            self.proc.wait(10)
        self.proc = None

    def client(self) -> redis.Redis:
        return redis.Redis(port=self.port)


@pytest.fixture(scope="module")
def redis_server(tmp_path_factory: pytest.TempPathFactory) -> Iterator[RedisServer]:
    ensure_apt(["redis-server"], purpose="the Redis mesh-store tests")
    server = RedisServer(tmp_path_factory.mktemp("redis"))
    server.start()
    yield server
    server.stop()


@pytest.fixture
def fresh(redis_server: RedisServer) -> Iterator[RedisServer]:
    """The server, running, emptied, with its start-up memory settings."""
    if redis_server.proc is None:
        redis_server.start()
    r = redis_server.client()
    r.flushall()
    yield redis_server
    if redis_server.proc is None:
        redis_server.start()
    r = redis_server.client()
    r.config_set("maxmemory", "64mb")
    r.config_set("maxmemory-policy", "allkeys-lru")


def store_for(server: RedisServer, ttl_s: int = 3600) -> RedisMeshStore:
    return RedisMeshStore(server.url, ttl_s=ttl_s, retry_after_s=2)


def test_put_get_read_delete_round_trip(fresh: RedisServer) -> None:
    store = store_for(fresh)
    store.put(info(1, 5), b"hel\0lo")
    assert store.get(info(1, 5).id) == info(1, 5)
    assert store.read(info(1, 5).id) == b"hel\0lo"
    assert store.total_bytes > 0
    assert store.delete(info(1, 5).id)
    assert not store.delete(info(1, 5).id)
    assert store.get(info(1, 5).id) is None
    with pytest.raises(NotFound, match="POST /v1/meshes"):
        store.read(info(1, 5).id)


def test_an_entry_is_one_key_whose_ttl_slides_on_use(fresh: RedisServer) -> None:
    store = store_for(fresh, ttl_s=100)
    r = fresh.client()
    store.put(info(2, 3), b"abc")
    assert r.keys(KEY_PREFIX + "*") == [(KEY_PREFIX + info(2, 3).id).encode()]
    r.expire(KEY_PREFIX + info(2, 3).id, 10)
    store.get(info(2, 3).id)
    assert 90 < r.ttl(KEY_PREFIX + info(2, 3).id) <= 100
    r.expire(KEY_PREFIX + info(2, 3).id, 10)
    store.read(info(2, 3).id)
    assert 90 < r.ttl(KEY_PREFIX + info(2, 3).id) <= 100


def test_ttl_zero_keeps_entries_until_evicted(fresh: RedisServer) -> None:
    store = store_for(fresh, ttl_s=0)
    store.put(info(3, 3), b"abc")
    store.get(info(3, 3).id)
    assert fresh.client().ttl(KEY_PREFIX + info(3, 3).id) == -1


def test_an_expired_entry_is_gone(fresh: RedisServer) -> None:
    store = store_for(fresh, ttl_s=1)
    store.put(info(4, 3), b"abc")
    time.sleep(1.3)
    assert store.get(info(4, 3).id) is None


def test_past_maxmemory_the_least_recently_used_meshes_are_evicted(fresh: RedisServer) -> None:
    r = fresh.client()
    used = int(r.info("memory")["used_memory"])
    r.config_set("maxmemory", str(used + 3 * 2**20))  # room for about 3 MiB of meshes
    store = store_for(fresh, ttl_s=0)
    for n in range(12):  # 6 MiB in 512 KiB meshes
        store.put(info(n, 2**19), bytes([n]) * 2**19)
    kept = [n for n in range(12) if store.get(info(n, 2**19).id) is not None]
    assert 11 in kept and 0 not in kept, kept
    assert len(kept) < 12
    assert int(r.info("memory")["used_memory"]) <= used + 4 * 2**20


def test_a_full_redis_that_evicts_nothing_refuses_with_advice(fresh: RedisServer) -> None:
    r = fresh.client()
    r.config_set("maxmemory-policy", "noeviction")
    r.config_set("maxmemory", str(int(r.info("memory")["used_memory"]) + 2**20))
    store = store_for(fresh)
    with pytest.raises(StoreUnavailable, match="allkeys-lru") as caught:
        for n in range(8):
            store.put(info(n, 2**19), b"x" * 2**19)
    assert caught.value.retry_after_s == 2


def test_unreachable_redis_fails_fast_and_the_metric_never_raises() -> None:
    store = RedisMeshStore(f"redis://127.0.0.1:{free_port()}/0", ttl_s=60, retry_after_s=3)
    t0 = time.monotonic()
    with pytest.raises(StoreUnavailable, match="unreachable") as caught:
        store.get(info(1, 1).id)
    assert time.monotonic() - t0 < 3
    assert caught.value.retry_after_s == 3
    assert store.total_bytes == 0


def test_the_password_never_reaches_logs_or_messages() -> None:
    assert redacted("redis://user:s3cret@cache:6380/2") == "redis://user:***@cache:6380/2"
    assert redacted("redis://:s3cret@cache/0") == "redis://:***@cache/0"
    assert redacted("redis://cache:6379/0") == "redis://cache:6379/0"


# ---- two replicas, one Redis ---------------------------------------------------------


@pytest.fixture(scope="module")
def replicas(redis_server: RedisServer, tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[LiveServer, LiveServer]]:
    """Two service instances (one worker each) whose mesh store is the same Redis."""
    servers = [start_server(base_settings(tmp_path_factory.mktemp(f"unused-{name}"), workers=1,
                                          mesh_store=redis_server.url, retry_after_s=2))
               for name in "ab"]
    yield servers[0], servers[1]
    for s in servers:
        stop_server(s)


def upload(client: httpx.Client, data: bytes = CUBE, name: str = "cube.obj") -> httpx.Response:
    return client.post("/v1/meshes", files={"mesh": (name, data)})


def test_a_mesh_uploaded_to_one_replica_renders_on_the_other(fresh: RedisServer, replicas: tuple[LiveServer, LiveServer]) -> None:
    a, b = replicas
    with a.client() as ca, b.client() as cb:
        r = upload(ca)
        assert r.status_code == 201, r.text
        mesh_id = r.json()["id"]
        assert cb.get(f"/v1/meshes/{mesh_id}").json() == r.json()
        assert upload(cb).status_code == 200  # B knows these bytes already: not parsed again
        img = cb.post(f"/v1/meshes/{mesh_id}/render", json=SMALL)
        assert img.status_code == 200, img.text
        assert img.content.startswith(b"\x89PNG\r\n\x1a\n")
        assert img.headers["X-Inkmesh-Renderer"]
        assert cb.delete(f"/v1/meshes/{mesh_id}").status_code == 204
        assert_problem(ca.post(f"/v1/meshes/{mesh_id}/render", json=SMALL), 404, "upload it")


def test_redis_down_is_a_503_problem_and_service_recovers(fresh: RedisServer, replicas: tuple[LiveServer, LiveServer]) -> None:
    a, b = replicas
    with a.client() as ca, b.client() as cb:
        mesh_id = upload(ca).json()["id"]
        fresh.stop()
        try:
            for r in (upload(ca),
                      cb.get(f"/v1/meshes/{mesh_id}"),
                      cb.post(f"/v1/meshes/{mesh_id}/render", json=SMALL),
                      cb.delete(f"/v1/meshes/{mesh_id}")):
                body = assert_problem(r, 503, "mesh store", "Redis", "unreachable")
                assert body["type"] == "urn:inkmesh:problem:unavailable"
                assert r.headers["Retry-After"] == "2" and body["retry_after_s"] == 2
                assert fresh.url.split("//")[1].split("/")[0] in str(body["detail"])
            # what does not need the store keeps working
            inline = ca.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(SMALL)})
            assert inline.status_code == 200, inline.text
            assert ca.get("/readyz").status_code == 200
            assert cb.get("/metrics").status_code == 200
        finally:
            fresh.start()
        r = upload(ca)  # Redis came back empty (no persistence): upload again
        assert r.status_code == 201, r.text
        img = cb.post(f"/v1/meshes/{r.json()['id']}/render", json=SMALL)
        assert img.status_code == 200, img.text


# ---- API keys: private spaces in Redis ---------------------------------------------------


def test_spaces_in_redis_are_apart_and_a_space_past_its_cap_loses_its_oldest(fresh: RedisServer) -> None:
    store = RedisMeshStore(fresh.url, ttl_s=3600, retry_after_s=2, max_space_bytes=3 * (500 + 400))
    store.put(info(1, 500), b"x" * 500, space="alice")
    assert store.get(info(1, 500).id, space="bob") is None and store.get(info(1, 500).id) is None
    with pytest.raises(NotFound):
        store.read(info(1, 500).id, space="bob")
    assert not store.delete(info(1, 500).id, space="bob")
    store.put(info(1, 500), b"x" * 500, space="bob")  # the same bytes, another entry
    for n in range(2, 6):
        store.put(info(n, 500), b"x" * 500, space="alice")
    alice = [n for n in range(1, 6) if store.get(info(n, 500).id, space="alice") is not None]
    assert alice == [3, 4, 5]  # 1 and 2 evicted, oldest first
    assert store.get(info(1, 500).id, space="bob") is not None
    with pytest.raises(LimitExceeded, match="INKMESH_STORE_KEY_MAX_BYTES"):
        store.put(info(9, 5000), b"x" * 5000, space="alice")


@pytest.fixture(scope="module")
def keyed_replica(redis_server: RedisServer, tmp_path_factory: pytest.TempPathFactory) -> Iterator[LiveServer]:
    directory = tmp_path_factory.mktemp("keyed-redis")
    live = start_server(base_settings(directory, workers=1, mesh_store=redis_server.url, retry_after_s=2,
                                      api_keys_file=keys_file(directory)))
    yield live
    stop_server(live)


def test_another_keys_mesh_is_404_with_the_redis_store(fresh: RedisServer, keyed_replica: LiveServer) -> None:
    with keyed(keyed_replica, "alice") as alice, keyed(keyed_replica, "bob") as bob:
        mesh_id = upload(alice).json()["id"]
        for r in (bob.get(f"/v1/meshes/{mesh_id}"), bob.post(f"/v1/meshes/{mesh_id}/render", json=SMALL),
                  bob.delete(f"/v1/meshes/{mesh_id}")):
            assert_problem(r, 404, "no mesh with id")
        assert upload(bob).status_code == 201  # bob's own entry of the same bytes
        assert alice.post(f"/v1/meshes/{mesh_id}/render", json=SMALL).status_code == 200
        assert bob.delete(f"/v1/meshes/{mesh_id}").status_code == 204
        assert alice.get(f"/v1/meshes/{mesh_id}").status_code == 200


@pytest.fixture(scope="module")
def limited_replicas(redis_server: RedisServer, tmp_path_factory: pytest.TempPathFactory) -> Iterator[tuple[LiveServer, LiveServer]]:
    """Two keyed replicas on one Redis: alice 3 requests per 10 s (slow refill: a loaded box's
    slow requests must not earn a token back before the fourth), bob one render at a time."""
    directory = tmp_path_factory.mktemp("limited-redis")
    path = keys_file(directory, {"alice": {"rate_per_s": 0.3, "burst": 3}, "bob": {"max_concurrent": 1}})
    servers = [start_server(base_settings(directory / name, workers=1, mesh_store=redis_server.url,
                                          api_keys_file=path)) for name in "ab"]
    yield servers[0], servers[1]
    for s in servers:
        stop_server(s)


def test_the_budget_and_the_render_cap_are_shared_through_redis(
        fresh: RedisServer, limited_replicas: tuple[LiveServer, LiveServer]) -> None:
    a, b = limited_replicas
    with keyed(a, "alice") as on_a, keyed(b, "alice") as on_b:
        assert [c.get("/v1/presets").status_code for c in (on_a, on_b, on_a)] == [200, 200, 200]
        refused = on_b.get("/v1/presets")
        assert_problem(refused, 429, "request budget")
        assert refused.headers["ratelimit-policy"] == '"requests";q=3;w=10'
        time.sleep(int(refused.headers["retry-after"]) + 0.1)
        assert on_b.get("/v1/presets").status_code == 200
    with keyed(a, "bob") as on_a, keyed(b, "bob") as on_b, ThreadPoolExecutor(1) as executor:
        slow = executor.submit(on_a.post, "/v1/render", files={"mesh": ("cube.obj", CUBE)},
                               data={"params": json.dumps(SMALL)}, headers={"X-Inkmesh-Fault": "sleep:1.5"})
        a.wait_for("inkmesh_workers_busy", 1)
        other = on_b.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(SMALL)})
        assert_problem(other, 429, "in flight")
        assert slow.result().status_code == 200
        again = on_b.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(SMALL)})
        assert again.status_code == 200, again.text


def test_limits_let_requests_through_while_redis_is_down(
        fresh: RedisServer, limited_replicas: tuple[LiveServer, LiveServer]) -> None:
    """Limits protect the service; they must not take it down with Redis."""
    a, _ = limited_replicas
    fresh.stop()
    try:
        for name in ("alice", "bob"):
            with keyed(a, name) as client:
                inline = client.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(SMALL)})
                assert inline.status_code == 200, inline.text
    finally:
        fresh.start()


# ---- async jobs in the same Redis ------------------------------------------------------


def test_job_records_and_results_round_trip_and_expire(fresh: RedisServer) -> None:
    from service.jobs import JobRecord
    from service.jobs.redis import KEY_PREFIX as JOB_PREFIX
    from service.jobs.redis import RedisJobStore

    store = RedisJobStore(fresh.url, retry_after_s=2)
    record = JobRecord(id="a" * 32, state="queued", done=0, total=3, expires=time.time() + 2)
    store.put(record)
    assert store.get(record.id) == record and store.result(record.id) is None
    done = record.but(state="done", done=3, media_type="image/png", headers={"X-Inkmesh-Sprite": "{}"})
    store.put_result(done, b"\x89PNG\0")
    assert store.get(record.id) == done and store.result(record.id) == b"\x89PNG\0"
    assert 0 < fresh.client().ttl(JOB_PREFIX + record.id + ":result") <= 3
    time.sleep(3.1)
    assert store.get(record.id) is None and store.result(record.id) is None
    fresh.stop()
    try:
        with pytest.raises(StoreUnavailable, match="job store"):
            store.get(record.id)
    finally:
        fresh.start()


def test_a_job_accepted_by_one_replica_is_polled_and_cancelled_on_the_other(
        replicas: tuple[LiveServer, LiveServer]) -> None:
    a, b = replicas
    spin = {"turntable": {"frames": 4}, "output": {"width": 32, "height": 32, "layout": "sprite"}}
    with a.client() as ca, b.client() as cb:
        r = ca.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(spin)},
                    headers={"Prefer": "respond-async"})
        assert r.status_code == 202, r.text
        location = r.headers["location"]
        end = time.monotonic() + 60
        while (status := cb.get(location).json())["state"] not in ("done", "failed") and time.monotonic() < end:
            time.sleep(0.05)
        assert status["state"] == "done", status
        assert cb.get(status["result"]).content == ca.get(status["result"]).content
        long = {"turntable": {"frames": 36}, "output": {"width": 32, "height": 32, "layout": "sprite"}}
        r = ca.post("/v1/render", files={"mesh": ("cube.obj", CUBE)}, data={"params": json.dumps(long)},
                    headers={"Prefer": "respond-async", "X-Inkmesh-Fault": "frame_sleep:0.2"})
        location = r.headers["location"]
        while cb.get(location).json()["progress"]["done"] < 1 and time.monotonic() < end:
            time.sleep(0.05)
        assert cb.delete(location).json()["state"] == "cancelled"
        time.sleep(1.0)
        later = ca.get(location).json()
        assert later["state"] == "cancelled" and later["progress"]["done"] < 36


def test_a_replicas_worker_reads_the_prepared_mesh_from_redis_and_rewrites_a_bad_one(
        fresh: RedisServer, replicas: tuple[LiveServer, LiveServer]) -> None:
    from renderer.prepared_io import decode

    a, b = replicas
    with a.client() as ca, b.client() as cb, redis.Redis(port=fresh.port) as r:
        mesh_id = upload(ca, CUBE + b"# prepared\n").json()["id"]
        key = KEY_PREFIX + mesh_id

        def prepared() -> bytes:
            count = int(r.hget(key, "prep") or 0)
            return b"".join(r.hget(key, f"prep:{i}") or b"" for i in range(count))

        assert decode(prepared(), key=mesh_id).mesh.faces.shape == (12, 3)  # written by A's upload
        assert r.ttl(key) > 0
        from_a = ca.post(f"/v1/meshes/{mesh_id}/render", json=SMALL)
        from_b = cb.post(f"/v1/meshes/{mesh_id}/render", json=SMALL)  # B's worker never held it
        assert from_b.status_code == 200 and from_b.content == from_a.content
        r.hset(key, "prep:0", b"not a prepared mesh")
        crashed = cb.post(f"/v1/meshes/{mesh_id}/render", json={"output": {"width": 8, "height": 8}},
                          headers={"X-Inkmesh-Fault": "crash"})
        assert crashed.status_code == 500  # B's worker died twice: the one now starting holds nothing
        end = time.monotonic() + 60
        while cb.get("/readyz").status_code != 200 and time.monotonic() < end:
            time.sleep(0.1)
        fresh_b = cb.post(f"/v1/meshes/{mesh_id}/render", json=SMALL)
        assert fresh_b.status_code == 200 and fresh_b.content == from_a.content  # the bad entry was not drawn
        while time.monotonic() < end:  # written again after the reply
            try:
                assert decode(prepared(), key=mesh_id).mesh.faces.shape == (12, 3)
                break
            except ValueError:
                time.sleep(0.1)
        else:
            raise AssertionError("the rejected prepared entry was not written again")
