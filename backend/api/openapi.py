"""The OpenAPI document as the server behaves (a machine such as schemathesis reads it so):

- every error answer is `{"detail": "<one sentence>"}` (ErrorPublic), 422 too (backend.api.errors);
- 401 is declared where a token is needed, 403 where an operator token is, 413 where a body is taken;
- the telemetry WebSocket's messages are the component `TelemetryMessage`, what a client sends on it
  `TelemetryClientMessage` (backend.api.messages)."""

from __future__ import annotations

from collections.abc import Iterator
from typing import Any

from fastapi import FastAPI
from fastapi.dependencies.models import Dependant
from fastapi.openapi.utils import get_openapi
from fastapi.routing import APIRoute, iter_route_contexts

from backend.api.deps import current_operator, current_role
from backend.api.messages import TELEMETRY_MESSAGE, ClientMessage
from backend.api.middleware import MAX_BODY_BYTES
from backend.api.schemas import ErrorPublic

REF = "#/components/schemas/{model}"
ERROR_CONTENT = {"application/json": {"schema": {"$ref": REF.format(model=ErrorPublic.__name__)}}}
UNAUTHORIZED = "No 'Authorization: Bearer <token>' header, or a token this server does not know"
FORBIDDEN = "A command, and the token is an observer's: only an operator token commands"
INVALID = "The request does not fit its schema, or its values cannot be used; the detail says which"
NOT_JSON = "The body is not JSON text in UTF-8"
TOO_LARGE = f"The body is over {MAX_BODY_BYTES // 1024} KiB"


def install(app: FastAPI, description: str) -> None:
    """Serve the document built by `document` (once, on first ask)."""

    def openapi() -> dict[str, Any]:
        if app.openapi_schema is None:
            app.openapi_schema = document(app, description)
        return app.openapi_schema

    app.openapi = openapi


def document(app: FastAPI, description: str) -> dict[str, Any]:
    schema = get_openapi(title=app.title, version=app.version, description=description, routes=app.routes)
    components = schema.setdefault("components", {}).setdefault("schemas", {})
    for name in ("HTTPValidationError", "ValidationError"):  # FastAPI's 422 shape, which this server never sends
        components.pop(name, None)
    _add(components, ErrorPublic.model_json_schema(ref_template=REF))
    message = TELEMETRY_MESSAGE.json_schema(ref_template=REF, mode="serialization")
    _add(components, {"title": "TelemetryMessage", **message})
    _add(components, {**ClientMessage.model_json_schema(ref_template=REF), "title": "TelemetryClientMessage"})
    for context in iter_route_contexts(app.routes):  # the routes as mounted, with the routers' prefixes
        route = context.original_route
        if isinstance(route, APIRoute) and route.include_in_schema:
            for method in route.methods or ():
                operation = schema["paths"][context.path_format][method.lower()]
                _document_errors(operation, set(_calls(route.dependant)))
    return schema


def _add(components: dict[str, Any], model_schema: dict[str, Any]) -> None:
    """A model's schema, and those it refers to, as components (one already there is the same model)."""
    for name, definition in model_schema.pop("$defs", {}).items():
        components.setdefault(name, definition)
    components[model_schema["title"]] = model_schema


def _calls(dependant: Dependant) -> Iterator[object]:
    for dependency in dependant.dependencies:
        yield dependency.call
        yield from _calls(dependency)


def _document_errors(operation: dict[str, Any], calls: set[object]) -> None:
    responses: dict[str, Any] = operation["responses"]
    if current_role in calls:
        responses.setdefault("401", {"description": UNAUTHORIZED})
    if current_operator in calls:
        responses.setdefault("403", {"description": FORBIDDEN})
    if operation.get("parameters") or "requestBody" in operation:
        described = responses.get("422", {}).get("description")
        responses["422"] = {"description": INVALID if described in (None, "Validation Error") else described}
    if "requestBody" in operation:
        responses.setdefault("400", {"description": NOT_JSON})
        responses.setdefault("413", {"description": TOO_LARGE})
    for code, response in responses.items():
        if code[0] in "45":
            response["content"] = ERROR_CONTENT
