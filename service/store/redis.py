"""A mesh store in Redis, shared by every replica: upload to one, render from another.

Selected by ``INKMESH_MESH_STORE=redis://[user:password@]host:port/db`` (``rediss://`` for
TLS, ``unix:///path/to/socket?db=0`` for a socket). One Redis hash per mesh::

    inkmesh:mesh:<id>            info -> the MeshInfo JSON    data -> the uploaded bytes
                                 prep -> n, prep_bytes, prep:0 .. prep:<n-1>: the prepared
                                 mesh (renderer.prepared_io) in pieces of PREP_PIECE bytes
                                 (under Redis's 512 MB value limit), optional
    inkmesh:mesh:k-<hash>:<id>   the same in one API key's private space (service.store.spaces)

One key per entry, so Redis evicts a mesh whole, its prepared mesh with it (and the TTL is
the entry's); the same bytes uploaded by two keys are two
entries. With a per-key cap (``max_space_bytes``, INKMESH_STORE_KEY_MAX_BYTES) each space
also keeps ``inkmesh:space:k-<hash>:lru`` (a sorted set: id -> last use) and
``inkmesh:space:k-<hash>:bytes`` (a hash: id -> size); past the cap its least recently used
meshes are deleted. Bounded globally two ways, both documented in README.md ("Deploying"):

- a sliding TTL (``INKMESH_MESH_STORE_TTL_S``): every upload and every use pushes the
  entry's expiry back, so meshes nobody renders expire;
- Redis's own ``maxmemory`` with ``maxmemory-policy allkeys-lru`` (or ``volatile-lru``):
  past the memory cap Redis drops the least recently used meshes. With Redis's default
  ``noeviction`` a full Redis refuses uploads; the store warns at start when it sees that.

A render of an expired or evicted id is a 404 (upload again), as with the disk store.
Redis unreachable (or refusing writes) is :class:`~service.errors.StoreUnavailable`, a 503
problem+json with ``Retry-After``; the client reconnects by itself, so the service recovers
as soon as Redis answers again. Commands time out after ``SOCKET_TIMEOUT_S``, so an outage
costs a request at most that long.
"""

from __future__ import annotations

import logging
import mmap
import tempfile
import threading
import time
from collections.abc import Iterable, Iterator
from contextlib import contextmanager
from pathlib import Path
from urllib.parse import urlsplit

import redis
from redis.backoff import NoBackoff
from redis.retry import Retry

from api_schemas.meshes import MeshInfo
from renderer.errors import LimitExceeded
from service.errors import NotFound, StoreUnavailable
from service.files import Chunk, temporary_path
from service.store.spaces import space_dir

log = logging.getLogger("inkmesh.store")

KEY_PREFIX = "inkmesh:mesh:"
CONNECT_TIMEOUT_S = 1.0
SOCKET_TIMEOUT_S = 5.0
STATS_EVERY_S = 5.0
PREP_PIECE = 64 * 2**20
_Field = bytes | bytearray | memoryview | str | int | float  # what redis-py sends as a hash field or value


def redacted(url: str) -> str:
    """``url`` without its password, for logs and error messages."""
    parts = urlsplit(url)
    if parts.password is None:
        return url
    netloc = f"{parts.username or ''}:***@{parts.hostname}" + (f":{parts.port}" if parts.port else "")
    return parts._replace(netloc=netloc).geturl()


class RedisMeshStore:
    """:class:`~service.store.MeshStore` over a Redis server shared by several replicas.

    ``ttl_s`` : int, seconds; 0 keeps entries until Redis evicts them (``maxmemory``).
    """

    def __init__(self, url: str, *, ttl_s: int, retry_after_s: int, max_space_bytes: int | None = None,
                 staging_dir: Path | None = None, check_policy: bool = True) -> None:
        self.url = redacted(url)
        self.staging_dir = staging_dir or Path(tempfile.gettempdir())
        self.ttl_s = ttl_s
        self.max_space_bytes = max_space_bytes
        self.retry_after_s = retry_after_s
        # One retry, no backoff: a pooled connection that died with a restarted Redis is
        # replaced at once; a Redis that is down fails fast instead of stalling requests.
        self._redis = redis.Redis.from_url(
            url, socket_connect_timeout=CONNECT_TIMEOUT_S, socket_timeout=SOCKET_TIMEOUT_S,
            retry=Retry(NoBackoff(), 1), retry_on_error=[redis.ConnectionError, redis.TimeoutError],
            health_check_interval=30, client_name="inkmesh",
        )
        self._stats_lock = threading.Lock()
        self._used_bytes = 0
        self._stats_at = float("-inf")
        if check_policy:
            self._check_policy()

    @property
    def total_bytes(self) -> int:
        """Redis's ``used_memory`` (bytes), refreshed at most every few seconds; the last
        known value while Redis is unreachable (this feeds a metric, it never fails)."""
        with self._stats_lock:
            if time.monotonic() - self._stats_at >= STATS_EVERY_S:
                self._stats_at = time.monotonic()
                try:
                    self._used_bytes = int(self._redis.info("memory")["used_memory"])
                except redis.RedisError:
                    pass
            return self._used_bytes

    def get(self, mesh_id: str, *, space: str | None = None) -> MeshInfo | None:
        raw = self._fetch(mesh_id, "info", space)
        if raw is None:
            return None
        try:
            return MeshInfo.model_validate_json(raw)
        except ValueError:
            log.warning("mesh store: ignoring unreadable entry %s in %s", mesh_id, self.url)
            return None

    def read(self, mesh_id: str, *, space: str | None = None) -> bytes:
        data = self._fetch(mesh_id, "data", space)
        if data is None:
            raise NotFound(f"no mesh with id {mesh_id!r} in the store (never uploaded, deleted, "
                           "expired or evicted); upload it with POST /v1/meshes")
        return data

    def put(self, info: MeshInfo, data: bytes, *, space: str | None = None) -> None:
        self._put(info, memoryview(data), space)

    def stage(self, *, space: str | None = None) -> Path:
        """A new empty local temporary file for an upload to stream into (``staging_dir``)."""
        self.staging_dir.mkdir(parents=True, exist_ok=True)
        return temporary_path(self.staging_dir, "upload")

    def put_file(self, info: MeshInfo, path: Path, *, space: str | None = None) -> None:
        """Store the file at ``path`` (sent from a read-only mapping, not read into memory),
        then delete it."""
        try:
            with path.open("rb") as f:
                if f.seek(0, 2) == 0:
                    self._put(info, memoryview(b""), space)
                    return
                with mmap.mmap(f.fileno(), 0, access=mmap.ACCESS_READ) as mapped, memoryview(mapped) as view:
                    self._put(info, view, space)
        finally:
            path.unlink(missing_ok=True)

    def _put(self, info: MeshInfo, data: memoryview, space: str | None) -> None:
        meta = info.model_dump_json()
        capped = self._capped(space)
        key = entry_key(space, info.id)
        size = data.nbytes + len(meta)
        with self._errors("store the mesh"):
            prep = int(self._redis.hget(key, "prep_bytes") or 0)  # written by the worker that parsed it
            if capped is not None and size + prep > capped:
                self._drop_prepared(key)
                prep = 0
            if capped is not None and size > capped:
                raise LimitExceeded(f"mesh is {data.nbytes:,} bytes; one API key's meshes may hold at most "
                                    f"{capped:,} bytes (INKMESH_STORE_KEY_MAX_BYTES)")
            pipe = self._redis.pipeline(transaction=True)
            entry: dict[_Field, _Field] = {"info": meta, "data": data}  # a memoryview is sent as is, not copied
            pipe.hset(key, mapping=entry)
            if self.ttl_s:
                pipe.expire(key, self.ttl_s)
            if capped is not None:
                lru, sizes = space_keys(space)
                pipe.zadd(lru, {info.id: time.time()})
                pipe.hset(sizes, info.id, size + prep)
                if self.ttl_s:
                    pipe.expire(lru, self.ttl_s)
                    pipe.expire(sizes, self.ttl_s)
            pipe.execute()
            if capped is not None:
                self._trim(space, capped)
        self._stats_at = float("-inf")

    def read_prepared(self, mesh_id: str, *, space: str | None = None) -> bytes | None:
        """The entry's prepared mesh (its pieces joined), or None; a use of the entry."""
        key = entry_key(space, mesh_id)
        count = self._fetch(mesh_id, "prep", space)
        if count is None:
            return None
        with self._errors("read the prepared mesh"):
            pieces = self._redis.hmget(key, [f"prep:{i}" for i in range(int(count))])
        if not all(isinstance(p, bytes) for p in pieces):  # replaced or evicted meanwhile
            return None
        return b"".join(p for p in pieces if isinstance(p, bytes))

    def write_prepared(self, mesh_id: str, chunks: Iterable[Chunk], *, space: str | None = None,
                       must_exist: bool = True) -> bool:
        """Store the entry's prepared mesh in pieces, replacing an older one. With
        ``must_exist`` (a render's lazy write) only into an entry that is there, so nothing
        resurrects an evicted mesh; without (an upload, whose ``put`` comes next) the key
        gets the entry's TTL. False when the entry is gone or changed meanwhile."""
        blob = memoryview(b"".join(chunks))
        pieces: dict[_Field, _Field] = {f"prep:{i}": blob[i * PREP_PIECE:(i + 1) * PREP_PIECE]
                  for i in range(-(-blob.nbytes // PREP_PIECE))}
        key = entry_key(space, mesh_id)
        capped = self._capped(space)
        with self._errors("store the prepared mesh"), self._redis.pipeline(transaction=True) as pipe:
            try:
                pipe.watch(key)  # type: ignore[no-untyped-call]
                old = pipe.hmget(key, ["prep", "prep_bytes", "info"])
                if must_exist and old[2] is None:
                    return False
                pipe.multi()
                if old[0] is not None:
                    pipe.hdel(key, *[f"prep:{i}" for i in range(int(old[0]))])
                mapping: dict[_Field, _Field] = {**pieces, "prep": len(pieces), "prep_bytes": blob.nbytes}
                pipe.hset(key, mapping=mapping)
                if self.ttl_s and not must_exist:
                    pipe.expire(key, self.ttl_s)
                if capped is not None and must_exist:
                    pipe.hincrby(space_keys(space)[1], mesh_id, blob.nbytes - int(old[1] or 0))
                pipe.execute()
            except redis.WatchError:
                return False
        if capped is not None and must_exist:
            with self._errors("store the prepared mesh"):
                self._trim(space, capped)
        self._stats_at = float("-inf")
        return True

    def _drop_prepared(self, key: str) -> None:
        count = self._redis.hget(key, "prep")
        if count is not None:
            self._redis.hdel(key, "prep", "prep_bytes", *[f"prep:{i}" for i in range(int(count))])

    def delete(self, mesh_id: str, *, space: str | None = None) -> bool:
        with self._errors("delete the mesh"):
            pipe = self._redis.pipeline(transaction=True)
            pipe.delete(entry_key(space, mesh_id))
            if self._capped(space) is not None:
                lru, sizes = space_keys(space)
                pipe.zrem(lru, mesh_id)
                pipe.hdel(sizes, mesh_id)
            removed = int(pipe.execute()[0])
        self._stats_at = float("-inf")
        return removed > 0

    def close(self) -> None:
        self._redis.close()

    def _capped(self, space: str | None) -> int | None:
        return self.max_space_bytes if space is not None else None

    def _fetch(self, mesh_id: str, field: str, space: str | None) -> bytes | None:
        """One field of the entry, its expiry pushed back and its last use noted (a use)."""
        key = entry_key(space, mesh_id)
        with self._errors("read the mesh"):
            pipe = self._redis.pipeline(transaction=False)
            pipe.hget(key, field)
            if self.ttl_s:
                pipe.expire(key, self.ttl_s)
            if self._capped(space) is not None:
                pipe.zadd(space_keys(space)[0], {mesh_id: time.time()}, xx=True)
            value = pipe.execute()[0]
        return None if value is None else bytes(value)

    def _trim(self, space: str | None, cap: int) -> None:
        """Delete the space's least recently used meshes past ``cap``; forget ids whose entry
        expired or was evicted by Redis. The newest entry always stays."""
        lru, sizes = space_keys(space)
        ids = [_text(m) for m in self._redis.zrange(lru, 0, -1)]  # oldest first
        sized = {_text(k): int(v) for k, v in self._redis.hgetall(sizes).items()}
        pipe = self._redis.pipeline(transaction=False)
        for mesh_id in ids:
            pipe.exists(entry_key(space, mesh_id))
        alive = [mesh_id for mesh_id, exists in zip(ids, pipe.execute(), strict=True) if exists]
        gone = [mesh_id for mesh_id in set(ids) | set(sized) if mesh_id not in alive]
        total = sum(sized.get(mesh_id, 0) for mesh_id in alive)
        for mesh_id in alive[:-1]:
            if total <= cap:
                break
            total -= sized.get(mesh_id, 0)
            gone.append(mesh_id)
            self._redis.delete(entry_key(space, mesh_id))
            log.info("mesh store: key space full, evicted %s", mesh_id)
        if gone:
            self._redis.zrem(lru, *gone)
            self._redis.hdel(sizes, *gone)

    @contextmanager
    def _errors(self, what: str) -> Iterator[None]:
        """Redis failures as :class:`StoreUnavailable`, with a detail saying what to do."""
        try:
            yield
        except redis.RedisError as exc:
            if isinstance(exc, (redis.ConnectionError, redis.TimeoutError)):
                message = (f"the mesh store (Redis at {self.url}) is unreachable, so the service "
                           f"cannot {what}: {exc}. Retry in {self.retry_after_s} s; renders with "
                           "the mesh in the request (POST /v1/render) do not need the store")
            elif isinstance(exc, redis.OutOfMemoryError):
                message = (f"the mesh store (Redis at {self.url}) is full and evicts nothing: {exc}. "
                           "Its operator should set maxmemory-policy allkeys-lru")
            else:
                message = f"the mesh store (Redis at {self.url}) failed to {what}: {exc}"
            log.warning("%s", message)
            raise StoreUnavailable(message, retry_after_s=self.retry_after_s) from exc

    def _check_policy(self) -> None:
        """Warn when nothing bounds the store; never fail (CONFIG may be disabled)."""
        try:
            config = {_text(k): _text(v) for k, v in self._redis.config_get("maxmemory*").items()}
            policy = config["maxmemory-policy"]
            maxmemory = int(config["maxmemory"])
        except (redis.RedisError, KeyError, ValueError):
            log.info("mesh store: Redis at %s (its memory policy could not be read)", self.url)
            return
        log.info("mesh store: Redis at %s, TTL %s, maxmemory %d, policy %s", self.url,
                 f"{self.ttl_s} s" if self.ttl_s else "none", maxmemory, policy)
        if maxmemory == 0 or policy == "noeviction":
            log.warning("mesh store: Redis at %s evicts nothing when full (maxmemory %d, policy %s): "
                        "set maxmemory and maxmemory-policy allkeys-lru", self.url, maxmemory,
                        policy)


def entry_key(space: str | None, mesh_id: str) -> str:
    """The Redis key of one entry: shared space, or a key's private one."""
    folder = space_dir(space)
    return KEY_PREFIX + (f"{folder}:{mesh_id}" if folder else mesh_id)


def space_keys(space: str | None) -> tuple[str, str]:
    """The per-space bookkeeping keys: (sorted set id -> last use, hash id -> bytes)."""
    folder = space_dir(space)
    return f"inkmesh:space:{folder}:lru", f"inkmesh:space:{folder}:bytes"


def _text(value: object) -> str:
    return value.decode() if isinstance(value, bytes) else str(value)
