"""ASGI middleware, one per file: :mod:`.body_limit`, :mod:`.request_metrics` (on :mod:`.base`)."""
