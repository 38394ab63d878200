"""The OpenAPI document says what the server does (backend/api/openapi.py): error answers are the
one-sentence `{"detail"}`, 401 and 403 are declared where tokens are needed, and the WebSocket's
messages are a schema of their own."""

from __future__ import annotations

import pytest

from backend.api.main import create_app
from backend.core.config import Settings

DOCUMENT = create_app(Settings()).openapi()
ERROR = {"application/json": {"schema": {"$ref": "#/components/schemas/ErrorPublic"}}}


def responses(method: str, path: str) -> dict:
    return DOCUMENT["paths"][f"/api/v1{path}"][method]["responses"]


def test_every_error_answer_is_the_one_sentence_detail():
    assert DOCUMENT["components"]["schemas"]["ErrorPublic"]["properties"]["detail"]["type"] == "string"
    assert "HTTPValidationError" not in DOCUMENT["components"]["schemas"]
    errors = [
        answer
        for operations in DOCUMENT["paths"].values()
        for operation in operations.values()
        for code, answer in operation["responses"].items()
        if code[0] in "45"
    ]
    assert len(errors) > 50 and all(answer["content"] == ERROR for answer in errors)


@pytest.mark.parametrize(
    "method, path, codes",
    [
        ("get", "/health", set()),
        ("get", "/vessels/{vessel_id}/state", {"401", "404", "422", "503"}),
        ("put", "/sim/time-scale", {"400", "401", "403", "413", "422", "503"}),
        ("post", "/plans/transit", {"400", "401", "413", "422", "503"}),
        ("post", "/sim/reset", {"400", "401", "403", "404", "413", "422", "503"}),
    ],
)
def test_token_and_validation_answers_are_declared(method, path, codes):
    declared = {code for code in responses(method, path) if code[0] in "45"}
    assert declared == codes


def test_the_pose_or_berth_rule_is_in_the_schema():
    reset = DOCUMENT["components"]["schemas"]["SimReset"]
    assert [branch["required"] for branch in reset["oneOf"]] == [["pose"], ["berth"]]


def test_the_websocket_messages_are_a_union_on_type():
    message = DOCUMENT["components"]["schemas"]["TelemetryMessage"]
    assert message["discriminator"]["propertyName"] == "type"
    assert set(message["discriminator"]["mapping"]) == {
        "state", "plan", "mission", "lidar", "obstacles", "traffic", "tracks", "convex_set", "event", "situations",
        "health", "alarm", "pong", "error",
    }  # fmt: skip
    ping = DOCUMENT["components"]["schemas"]["TelemetryClientMessage"]
    assert ping["properties"]["type"]["const"] == "ping" and ping["required"] == ["type", "client_t"]
    event = DOCUMENT["components"]["schemas"]["EventMessage"]
    assert event["properties"]["at"]["format"] == "date-time"
