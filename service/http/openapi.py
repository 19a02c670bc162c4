"""OpenAPI pieces FastAPI cannot infer: problem+json error responses, image bodies, the
multipart ``params`` part as a RenderRequest, and one example per preset."""

from __future__ import annotations

from typing import Any

from fastapi import FastAPI
from fastapi.openapi.utils import get_openapi
from fastapi.routing import APIRoute

from api_schemas.jobs import JobStatus
from api_schemas.presets import BASE, PRESETS
from api_schemas.problems import (
    Problem,
    RateLimitedProblem,
    UnavailableProblem,
    UnsupportedFormatProblem,
    ValidationProblem,
)
from api_schemas.request import preset_request

_REF = "#/components/schemas/{model}"

ERRORS: dict[int, tuple[str, str]] = {
    401: ("Problem", "With API keys on (INKMESH_API_KEYS_FILE): no key, or not a valid one. Send "
                     "`Authorization: Bearer <key>` or `X-API-Key: <key>`; the answer carries `WWW-Authenticate: Bearer`."),
    429: ("RateLimitedProblem", "Over the caller's request budget (INKMESH_RATE_PER_S, a key's `rate_per_s`) or "
                                "render cap (`max_concurrent`); retry after `Retry-After` seconds."),
    400: ("Problem", "The mesh could not be parsed or failed a check (the detail names it)."),
    404: ("Problem", "No mesh with this id, no preset with this name, or no job with this id (or it expired)."),
    406: ("Problem", "The Accept header allows neither image/png nor image/svg+xml."),
    409: ("Problem", "The job has not finished (or failed): it has no result yet."),
    413: ("Problem", "Upload over INKMESH_MAX_UPLOAD_BYTES, mesh over INKMESH_MAX_FACES, or more output pixels "
                     "(width × height × views) than INKMESH_MAX_REQUEST_PIXELS (the detail gives the limit)."),
    415: ("UnsupportedFormatProblem", "Unknown mesh format; `supported_formats` lists those accepted. Also: a compressed request body."),
    422: ("ValidationProblem", "Invalid params: `errors` gives each field path and reason (malformed JSON too; "
                               "a camera whose eye is the point it looks at)."),
    500: ("Problem", "The worker rendering the request crashed (it has been replaced), or the renderer failed."),
    503: ("UnavailableProblem", "Queue full or shutting down; retry after the `Retry-After` header's seconds."),
    504: ("Problem", "The render overran INKMESH_RENDER_TIMEOUT_S; the worker was replaced."),
}


# FastAPI names a multipart body model "Body_<operation id>"; these are the names clients see
FORM_NAMES = {"Body_render": "RenderForm", "Body_upload_mesh": "MeshUploadForm"}
PROBLEMS = (Problem, ValidationProblem, UnsupportedFormatProblem, UnavailableProblem, RateLimitedProblem)


def operation_id(route: APIRoute) -> str:
    """The operation id is the route function's name (``render``, ``get_mesh``, ...): stable
    and readable, and what the generated clients name their functions."""
    return route.name


def errors(*codes: int) -> dict[int | str, dict[str, Any]]:
    """``responses=`` entries for these status codes, as application/problem+json."""
    out: dict[int | str, dict[str, Any]] = {}
    for code in codes:
        model, description = ERRORS[code]
        content: dict[str, Any] = {"schema": {"$ref": _REF.format(model=model)}}
        entry: dict[str, Any] = {"description": description,
                                 "content": {"application/problem+json": content}}
        if code == 401:
            entry["headers"] = {"WWW-Authenticate": {"schema": {"type": "string"}, "required": True,
                                                     "description": "`Bearer realm=\"inkmesh\"`."}}
        if code == 429:
            entry["headers"] = {
                "Retry-After": {"schema": {"type": "integer"}, "required": True, "description": "Seconds to wait."},
                "RateLimit-Policy": {"schema": {"type": "string"}, "description": '`"requests";q=<burst>;w=<window s>`.'},
                "RateLimit": {"schema": {"type": "string"}, "description": '`"requests";r=<left>;t=<s until one frees>`.'},
            }
        if code == 503:
            entry["headers"] = {"Retry-After": {"schema": {"type": "integer"}, "required": True,
                                                "description": "Seconds to wait before retrying."}}
        out[code] = entry
    return out


_BINARY = {"schema": {"type": "string", "format": "binary"}}
IMAGE_MEDIA_TYPES = {"image/png": _BINARY, "image/svg+xml": _BINARY, "image/webp": _BINARY, "image/apng": _BINARY}


def image(*codes: int) -> dict[int | str, dict[str, Any]]:
    """``responses=`` of a render route: the 200 image, with its caching and provenance
    headers, a 304, then the problem+json entries for ``codes``."""
    return {
        200: {"description": "The rendered image (several views: a sheet, animation or sprite strip, "
                             "as `output.layout` says).",
              "content": IMAGE_MEDIA_TYPES,
              "headers": {
                  "ETag": {"schema": {"type": "string"}, "description": "Weak tag of mesh + resolved params."},
                  "Cache-Control": {"schema": {"type": "string"}},
                  "X-Inkmesh-Renderer": {"schema": {"type": "string"}, "description": "GL renderer string of the worker."},
                  "X-Inkmesh-Sprite": {"schema": {"type": "string"}, "description": "`output.layout = sprite` "
                                       "only: JSON `{width, height, frames: [{name, x, y, width, height, "
                                       "camera}]}`, each frame's rectangle in the strip (pixels, top-left "
                                       "origin) and its camera."},
              }},
        202: {"model": JobStatus, "description": "`Prefer: respond-async`: the render runs as a job; "
              "poll its `Location`, `/v1/jobs/{id}`.",
              "headers": {"Location": {"schema": {"type": "string"}, "description": "/v1/jobs/{id}"}}},
        304: {"description": "If-None-Match matched: the image is unchanged."},
        **errors(*codes),
    }


def preset_examples() -> dict[str, dict[str, Any]]:
    """``openapi_examples`` for a RenderRequest body: each preset, plus an override."""
    examples = {name: {"summary": f"the {name} preset", "value": {"preset": name}} for name in PRESETS}
    examples["override"] = {"summary": "a preset with overrides",
                            "value": {"preset": "technical", "output": {"width": 512, "height": 512}}}
    return examples


def install(app: FastAPI) -> None:
    """Replace ``app.openapi`` by a cached generator that adds what the routes cannot say."""

    def build() -> dict[str, Any]:
        if app.openapi_schema is not None:
            return app.openapi_schema
        schema = get_openapi(title=app.title, version=app.version, description=app.description,
                             routes=app.routes, separate_input_output_schemas=False)
        components = schema.setdefault("components", {}).setdefault("schemas", {})
        for model in PROBLEMS:
            defs = model.model_json_schema(ref_template=_REF)
            for name, sub in defs.pop("$defs", {}).items():
                components.setdefault(name, sub)
            components[model.__name__] = defs
        _rename_forms(schema)
        _const_alternatives(components)
        _union_tags(components, {"$ref": _REF.format(model="RenderRequest")}, BASE)
        _multipart_params(schema)
        _validation_problems(schema)
        _preset_responses(schema)
        _upload_links(schema)
        _access(schema)
        app.openapi_schema = schema
        return schema

    app.openapi = build  # type: ignore[method-assign]


def _rename_forms(schema: dict[str, Any]) -> None:
    """``Body_render`` -> ``RenderForm`` (components and the references to them)."""
    components = schema["components"]["schemas"]
    for old, new in FORM_NAMES.items():
        if old in components:
            components[new] = {**components.pop(old), "title": new}
    for path in schema.get("paths", {}).values():
        for op in path.values():
            for media in op.get("requestBody", {}).get("content", {}).values():
                ref = media.get("schema", {}).get("$ref", "")
                old = ref.rsplit("/", 1)[-1]
                if old in FORM_NAMES:
                    media["schema"]["$ref"] = _REF.format(model=FORM_NAMES[old])


def _const_alternatives(node: Any) -> None:
    """``{"const": "transparent"}`` as one alternative of an ``anyOf`` becomes the equivalent
    ``{"enum": ["transparent"]}``: openapi-python-client 0.29 parses a ``const`` alternative
    without trying the others, so ``background: "#ffffff"`` would fail to read back."""
    if isinstance(node, dict):
        for alternative in node.get("anyOf", ()):
            if isinstance(alternative, dict) and "const" in alternative and "enum" not in alternative:
                alternative["enum"] = [alternative.pop("const")]
        for value in node.values():
            _const_alternatives(value)
    elif isinstance(node, list):
        for value in node:
            _const_alternatives(value)


def _union_tags(components: dict[str, Any], prop: dict[str, Any], base: dict[str, Any]) -> None:
    """A tagged union's tag may be left out only for the variant every request starts from
    (``BASE``: a toon fill, an object-space silhouette); any other variant is chosen by
    naming its tag, so the schema requires the tag there (as OpenAPI's discriminator asks).
    Without this, ``{"normal_threshold": 40}`` would be a valid image-space silhouette to a
    schema reader, while the server reads it as an object-space one and rejects it."""
    while "$ref" in prop or len(prop.get("allOf", ())) == 1:
        prop = components[prop["$ref"].rsplit("/", 1)[-1]] if "$ref" in prop else prop["allOf"][0]
    discriminator = prop.get("discriminator")
    if discriminator and discriminator["propertyName"] in base:
        tag = discriminator["propertyName"]
        for value, ref in discriminator["mapping"].items():
            variant = components[ref.rsplit("/", 1)[-1]]
            if value != base[tag] and tag not in variant.get("required", []):
                variant["required"] = [*variant.get("required", []), tag]
        return
    for key, sub in base.items():
        if isinstance(sub, dict):
            _union_tags(components, prop["properties"][key], sub)


def _multipart_params(schema: dict[str, Any]) -> None:
    """``params`` in the multipart render body is a JSON RenderRequest part; no part is
    ``null`` (multipart cannot say null: an optional part is absent or a string)."""
    for path in schema.get("paths", {}).values():
        for op in path.values():
            content = op.get("requestBody", {}).get("content", {}).get("multipart/form-data")
            if not content or "$ref" not in content.get("schema", {}):
                continue
            name = content["schema"]["$ref"].rsplit("/", 1)[-1]
            body = schema["components"]["schemas"].get(name, {})
            for part, prop in body.get("properties", {}).items():
                variants = [v for v in prop.get("anyOf", []) if v != {"type": "null"}]
                if len(variants) == 1 and len(prop["anyOf"]) == 2:
                    del prop["anyOf"]
                    body["properties"][part] = {**variants[0], **prop}
            if "params" in body.get("properties", {}):
                desc = body["properties"]["params"].get("description", "")
                body["properties"]["params"] = {"allOf": [{"$ref": _REF.format(model="RenderRequest")}],
                                                "description": desc}
                content["encoding"] = {"params": {"contentType": "application/json"}}


def _validation_problems(schema: dict[str, Any]) -> None:
    """FastAPI's default 422 (HTTPValidationError) is, here, a ValidationProblem."""
    default = _REF.format(model="HTTPValidationError")
    for path in schema.get("paths", {}).values():
        for op in path.values():
            response = op.get("responses", {}).get("422")
            if response and response.get("content", {}).get("application/json", {}).get("schema", {}).get("$ref") == default:
                op["responses"]["422"] = errors(422)[422]
    components = schema["components"]["schemas"]
    components.pop("HTTPValidationError", None)
    components.pop("ValidationError", None)


def _access(schema: dict[str, Any]) -> None:
    """Every ``/v1`` operation may answer 401 (API keys on) and 429 (limits on): documented
    once, here."""
    for path, item in schema.get("paths", {}).items():
        if path.startswith("/v1/"):
            for op in item.values():
                op.setdefault("responses", {}).update({str(k): v for k, v in errors(401, 429).items()})


def _upload_links(schema: dict[str, Any]) -> None:
    """OpenAPI links from an upload to what its ``id`` is for (get, render, delete)."""
    op = schema.get("paths", {}).get("/v1/meshes", {}).get("post")
    if op is None:
        return
    mesh_id = {"mesh_id": "$response.body#/id"}
    links = {name: {"operationId": target, "parameters": mesh_id, "description": description}
             for name, target, description in (
                 ("GetMesh", "get_mesh", "The stored mesh's stats."),
                 ("RenderMesh", "render_mesh", "Render the stored mesh by id."),
                 ("DeleteMesh", "delete_mesh", "Delete the stored mesh."))}
    for code in ("200", "201"):
        if code in op["responses"]:
            op["responses"][code]["links"] = links


def _preset_responses(schema: dict[str, Any]) -> None:
    """Examples on GET /v1/presets/{name}: each preset's full request."""
    op = schema.get("paths", {}).get("/v1/presets/{name}", {}).get("get")
    if op is None:
        return
    media = op["responses"]["200"]["content"]["application/json"]
    media["examples"] = {name: {"summary": name, "value": preset_request(name).model_dump(mode="json")}
                         for name in PRESETS}
