"""Per-key rate limits and concurrency caps (429), shared through Redis when the store is.

- :mod:`service.ratelimit.policy`       a caller's limits, and their IETF RateLimit headers
- :mod:`service.ratelimit.limiter`      the request budget (the ``limits`` library) and the
  render semaphore, in memory or in Redis
"""
