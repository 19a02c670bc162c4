# openapi-python-client 0.29 config for clients/python (scripts/gen_clients.sh runs it).
# Image responses are bytes: without these overrides the generator skips image/* media types.
content_type_overrides:
  image/png: application/octet-stream
  image/svg+xml: application/octet-stream
package_name_override: inkmesh_client
project_name_override: inkmesh-client
literal_enums: true
# ruff with no config file (--isolated) and a fixed target, so the output is the same
# wherever it is generated (the drift check generates into a scratch directory)
post_hooks:
  - "ruff check . --isolated --target-version py311 --fix-only --quiet --no-cache"
  - "ruff format . --isolated --target-version py311 --quiet --no-cache"
