"""Run the app under uvicorn: what ``inkmesh serve`` calls."""

from __future__ import annotations

import logging

import uvicorn

from service.app import create_app
from service.settings import Settings


def serve(settings: Settings) -> None:
    """Serve until SIGINT/SIGTERM: stop accepting, let in-flight requests finish within
    ``shutdown_grace_s``, stop the workers, exit."""
    logging.basicConfig(level=settings.log_level.upper(), format="%(levelname)s:     %(name)s: %(message)s")
    config = uvicorn.Config(create_app(settings), host=settings.host, port=settings.port,
                            log_level=settings.log_level, timeout_graceful_shutdown=int(settings.shutdown_grace_s) or 1,
                            proxy_headers=False, server_header=False)
    uvicorn.Server(config).run()
