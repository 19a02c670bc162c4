"""ASGI middleware, one per file (on :mod:`.base`), outermost first: :mod:`.request_id`,
:mod:`.request_metrics`, (CORS), :mod:`.api_keys`, :mod:`.rate_limit`, :mod:`.body_limit`."""
