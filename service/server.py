"""Run the app under uvicorn: what ``inkmesh serve`` calls."""

from __future__ import annotations

import uvicorn

from service.app import create_app
from service.logs import configure
from service.settings import Settings


def serve(settings: Settings) -> None:
    """Serve until SIGINT/SIGTERM: stop accepting, let in-flight requests finish within
    ``shutdown_grace_s``, stop the workers, exit."""
    configure(settings.log_level, settings.log_format)
    # uvicorn logs through the handler configured here (log_config=None); inkmesh.access
    # writes the one line per request, with its id, in place of uvicorn's access log
    config = uvicorn.Config(create_app(settings), host=settings.host, port=settings.port,
                            log_level=settings.log_level, log_config=None, access_log=False,
                            timeout_graceful_shutdown=int(settings.shutdown_grace_s) or 1,
                            proxy_headers=False, server_header=False)
    uvicorn.Server(config).run()
