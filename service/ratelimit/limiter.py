"""The request budget and the render semaphore of each caller, in memory or in Redis.

:class:`Limiter` draws one request from a caller's budget (``limits``' moving window, its
async API) and holds a render slot while a render runs. With the Redis mesh store both live
in that Redis, so every replica draws from the same budget and counts the same renders:

- the budget: ``limits``' keys (prefix ``inkmesh:limits``);
- the renders: a sorted set ``inkmesh:renders:<caller>`` of slot tokens scored by when they
  lapse (``lease_s``, so a replica that dies mid-render frees its slots by itself); a slot is
  taken when, after dropping lapsed tokens and adding its own, the set holds at most the cap.

A limiter that cannot reach Redis lets requests through (and logs): limits protect the
service, they must not take it down with Redis; the store's own 503s still apply.
"""

from __future__ import annotations

import logging
import time
import uuid
from collections.abc import AsyncIterator
from contextlib import asynccontextmanager
from dataclasses import dataclass

import redis.asyncio as aioredis
from limits import RateLimitItemPerSecond
from limits.aio.storage import MemoryStorage, RedisStorage, Storage
from limits.aio.strategies import MovingWindowRateLimiter
from limits.errors import StorageError

from service.ratelimit.policy import Policy

log = logging.getLogger("inkmesh.ratelimit")
KEY_PREFIX = "inkmesh:limits"
RENDERS_PREFIX = "inkmesh:renders:"
TIMEOUT_S = 1.0


@dataclass(frozen=True)
class Draw:
    allowed: bool
    remaining: int
    reset_s: int  # seconds until the window frees a request


def _async_url(url: str) -> str:
    """The service's Redis URL as ``limits`` names it (``async+redis://``, ``async+redis+unix://``)."""
    return "async+redis+" + url if url.startswith("unix://") else "async+" + url


class Limiter:
    def __init__(self, redis_url: str | None, *, lease_s: float) -> None:
        self.lease_s = lease_s
        self._redis_url = redis_url
        self._storage: Storage | None = None
        self._strategy: MovingWindowRateLimiter | None = None
        self._redis: aioredis.Redis | None = None
        self._local: dict[str, int] = {}

    def start(self) -> None:
        """Make the storage on the running loop (the app's lifespan calls it)."""
        if self._redis_url is None:
            self._storage = MemoryStorage()
        else:  # one connection pool for both, closed by close()
            self._redis = aioredis.Redis.from_url(self._redis_url, socket_timeout=TIMEOUT_S,
                                                  socket_connect_timeout=TIMEOUT_S)
            self._storage = RedisStorage(_async_url(self._redis_url), implementation="redispy", wrap_exceptions=True,
                                         key_prefix=KEY_PREFIX,
                                         connection_pool=self._redis.connection_pool)  # type: ignore[arg-type]  # documented; typed narrowly
        self._strategy = MovingWindowRateLimiter(self._storage)

    async def close(self) -> None:
        if self._redis is not None:
            await self._redis.aclose()
            await self._redis.connection_pool.disconnect()

    async def draw(self, caller: str, policy: Policy) -> Draw:
        """Take one request from ``caller``'s budget (``policy.rate_per_s`` must be set)."""
        assert self._strategy is not None
        item = RateLimitItemPerSecond(policy.burst, policy.window_s)
        try:
            allowed = await self._strategy.hit(item, caller)
            stats = await self._strategy.get_window_stats(item, caller)
        except StorageError as exc:
            log.warning("rate limit not applied (Redis unreachable): %s", exc)
            return Draw(True, policy.burst, 0)
        return Draw(allowed, stats.remaining, max(1, int(stats.reset_time - time.time() + 0.999)))

    @asynccontextmanager
    async def render_slot(self, caller: str, cap: int) -> AsyncIterator[bool]:
        """Yield True while holding one of ``caller``'s ``cap`` render slots, False if none is free."""
        if self._redis is None:
            taken = self._local.get(caller, 0) < cap
            if taken:
                self._local[caller] = self._local.get(caller, 0) + 1
            try:
                yield taken
            finally:
                if taken:
                    self._local[caller] -= 1
                    if not self._local[caller]:
                        del self._local[caller]
            return
        token, key = uuid.uuid4().hex, RENDERS_PREFIX + caller
        taken = await self._take(key, token, cap)
        try:
            yield taken
        finally:
            if taken:
                await self._give_back(key, token)

    async def _take(self, key: str, token: str, cap: int) -> bool:
        assert self._redis is not None
        now = time.time()
        try:
            async with self._redis.pipeline(transaction=True) as pipe:
                pipe.zremrangebyscore(key, "-inf", now)
                pipe.zadd(key, {token: now + self.lease_s})
                pipe.zcard(key)
                pipe.expire(key, int(self.lease_s) + 1)
                held = int((await pipe.execute())[2])
            if held <= cap:
                return True
            await self._redis.zrem(key, token)
            return False
        except aioredis.RedisError as exc:
            log.warning("render cap not applied (Redis unreachable): %s", exc)
            return True

    async def _give_back(self, key: str, token: str) -> None:
        assert self._redis is not None
        try:
            await self._redis.zrem(key, token)
        except aioredis.RedisError as exc:  # the lease lapses by itself
            log.warning("render slot not returned (Redis unreachable; it lapses in %g s): %s", self.lease_s, exc)
