"""HTTP around the routes: problem+json, params, image responses, OpenAPI, middleware, web UI.

- :mod:`service.http.problems`    exceptions -> RFC 9457 problem+json (the one HTTP mapping)
- :mod:`service.http.params`      a client's params -> the RenderRequest this server runs
- :mod:`service.http.upload`      the multipart ``mesh`` part: bytes, format, id
- :mod:`service.http.responses`   image responses: ETag, caching, provenance headers
- :mod:`service.http.openapi`     what FastAPI cannot infer about the OpenAPI document
- :mod:`service.http.middleware`  ASGI middleware: body limit, request metrics
- :mod:`service.http.webui`       the built web front end at ``/``

The routes themselves are in :mod:`service.routes`, one module per resource.
"""
