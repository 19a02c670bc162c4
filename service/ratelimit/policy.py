"""A caller's limits, resolved from its API key and the service defaults, and their headers.

The request budget is a token bucket of ``burst`` tokens refilled at ``rate_per_s``, kept as
the ``limits`` library's moving window: at most ``burst`` requests in any
``window_s = ceil(burst / rate_per_s)`` seconds. That is the bucket's bound (a full burst,
then the sustained rate), exact over each window, with the window whole seconds as the
library counts them (so the sustained rate is at most ``rate_per_s``).

Headers follow draft-ietf-httpapi-ratelimit-headers (structured fields)::

    RateLimit-Policy: "requests";q=20;w=4      20 requests per 4 s window
    RateLimit: "requests";r=13;t=2             13 left, the window frees up in 2 s
"""

from __future__ import annotations

import math
from dataclasses import dataclass

from service.keys import ApiKey
from service.settings import Settings


@dataclass(frozen=True)
class Policy:
    rate_per_s: float | None  # None: no request budget
    burst: int
    max_concurrent: int | None  # None: no cap on renders in flight

    @property
    def window_s(self) -> int:
        """Seconds of the moving window (whole seconds, at least 1)."""
        assert self.rate_per_s is not None
        return max(1, math.ceil(self.burst / self.rate_per_s))

    @property
    def limited(self) -> bool:
        return self.rate_per_s is not None or self.max_concurrent is not None


def policy_for(key: ApiKey | None, settings: Settings) -> Policy:
    """The key's own limits, each one it leaves out from the ``INKMESH_RATE_*`` defaults."""
    spec = key.spec if key is not None else None
    rate = spec.rate_per_s if spec is not None and spec.rate_per_s is not None else settings.rate_per_s
    burst = spec.burst if spec is not None and spec.burst is not None else settings.rate_burst
    concurrent = (spec.max_concurrent if spec is not None and spec.max_concurrent is not None
                  else settings.max_concurrent)
    if burst is None:
        burst = max(1, math.ceil(rate)) if rate is not None else 1
    return Policy(rate, burst, concurrent)


def request_headers(policy: Policy, remaining: int, reset_s: int) -> dict[str, str]:
    """RateLimit-Policy and RateLimit for the request budget."""
    return {"RateLimit-Policy": f'"requests";q={policy.burst};w={policy.window_s}',
            "RateLimit": f'"requests";r={max(0, remaining)};t={max(0, reset_s)}'}


def concurrency_headers(policy: Policy) -> dict[str, str]:
    """RateLimit-Policy and RateLimit for a refusal by the render cap (none left now)."""
    return {"RateLimit-Policy": f'"renders";q={policy.max_concurrent}', "RateLimit": '"renders";r=0;t=1'}
