"""Limits resolved from a key and the defaults; the RateLimit headers' shape."""

from __future__ import annotations

from service.keys import ApiKey, KeySpec
from service.ratelimit.policy import Policy, concurrency_headers, policy_for, request_headers
from service.settings import Settings


def key(**limits: object) -> ApiKey:
    return ApiKey("alice", KeySpec.model_validate({"sha256": "0" * 64, **limits}))


def test_a_keys_own_limits_win_and_the_rest_come_from_the_defaults() -> None:
    settings = Settings(workers=1, rate_per_s=10, rate_burst=30, max_concurrent=2)
    assert policy_for(key(rate_per_s=5), settings) == Policy(5, 30, 2)
    assert policy_for(key(burst=4, max_concurrent=1), settings) == Policy(10, 4, 1)
    assert policy_for(None, settings) == Policy(10, 30, 2)


def test_no_limits_anywhere_is_unlimited_and_the_burst_defaults_to_the_rate() -> None:
    assert not policy_for(key(), Settings(workers=1)).limited
    assert policy_for(key(rate_per_s=2.5), Settings(workers=1)).burst == 3


def test_the_window_holds_the_burst_at_the_rate_in_whole_seconds() -> None:
    assert Policy(5, 20, None).window_s == 4
    assert Policy(20, 5, None).window_s == 1
    assert Policy(3, 10, None).window_s == 4  # 10 per 4 s: at most the 3/s asked for


def test_the_headers_follow_the_ietf_draft() -> None:
    policy = Policy(5, 20, 4)
    assert request_headers(policy, 13, 2) == {"RateLimit-Policy": '"requests";q=20;w=4',
                                              "RateLimit": '"requests";r=13;t=2'}
    assert concurrency_headers(policy)["RateLimit-Policy"] == '"renders";q=4'
