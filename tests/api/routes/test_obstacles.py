"""POST/GET/DELETE /sim/obstacles (CONTRACT.md): static obstacles the lidar sees and the map does not."""

from __future__ import annotations

import json

import numpy as np
import pytest

from backend.api.messages import TELEMETRY_MESSAGE
from tests.api.conftest import OBSERVER
from tests.utils.waiting import wait_for

PONTOON = [[60.0, -40.0], [60.0, -36.0], [64.0, -36.0], [64.0, -40.0]]  # in Brattøra's harbour water
URL = "/api/v1/sim/obstacles"


def test_add_list_and_remove_an_obstacle(client, operator, observer):
    created = client.post(URL, json={"id": "pontoon", "polygon": PONTOON}, headers=operator)
    assert created.status_code == 201 and created.json() == {"id": "pontoon", "polygon": PONTOON}
    unnamed = client.post(URL, json={"polygon": [[n + 10.0, e] for n, e in PONTOON]}, headers=operator)
    assert unnamed.status_code == 201 and unnamed.json()["id"] == "obstacle-1"
    assert [o["id"] for o in client.get(URL, headers=observer).json()] == ["pontoon", "obstacle-1"]
    assert client.delete(f"{URL}/pontoon", headers=operator).status_code == 204
    assert client.delete(f"{URL}/obstacle-1", headers=operator).status_code == 204
    assert client.get(URL, headers=observer).json() == []


@pytest.mark.parametrize(
    "polygon, detail",
    [
        ([[60.0, -40.0], [64.0, -40.0]], "Invalid polygon: list should have at least 3 items after validation, not 2."),
        (
            [[60.0, -40.0], [64.0, -36.0], [64.0, -40.0], [60.0, -36.0]],
            "The obstacle polygon crosses itself; give its corners in order around it.",
        ),
        (
            [[60.0, -40.0], [62.0, -40.0], [64.0, -40.0]],
            "The obstacle polygon has no area; give at least 3 corners that are not in one line.",
        ),
        (
            [[0.0, 0.0], [0.0, 4.0], [4.0, 4.0], [4.0, 0.0]],
            "The obstacle polygon lies on land or outside the map; place it in the water.",
        ),
        (
            # on the vessel at its start berth (24, 31)
            [[23.5, 30.5], [23.5, 31.5], [24.5, 31.5], [24.5, 30.5]],
            "The obstacle polygon overlaps vessel 'milliampere'; place it clear of the hull.",
        ),
    ],
)
def test_a_bad_polygon_is_refused_with_a_sentence_and_changes_nothing(client, operator, observer, polygon, detail):
    response = client.post(URL, json={"polygon": polygon}, headers=operator)
    assert response.status_code == 422 and response.json() == {"detail": detail}
    assert client.get(URL, headers=observer).json() == []


def test_nan_corners_are_refused(client, operator, observer):
    body = '{"polygon": [[NaN, -40], [60, -36], [64, -36]]}'
    response = client.post(URL, content=body, headers={**operator, "Content-Type": "application/json"})
    assert response.status_code == 422
    assert response.json() == {"detail": "Invalid polygon.0.0: must be a finite number, not NaN or infinity."}
    assert client.get(URL, headers=observer).json() == []


def test_a_taken_id_is_a_conflict_an_unknown_one_not_found_and_observers_only_read(client, operator, observer):
    assert client.post(URL, json={"id": "pontoon", "polygon": PONTOON}, headers=operator).status_code == 201
    again = client.post(URL, json={"id": "pontoon", "polygon": PONTOON}, headers=operator)
    assert again.status_code == 409
    assert again.json() == {"detail": "An obstacle named 'pontoon' is already in the world; choose another id."}
    missing = client.delete(f"{URL}/raft", headers=operator)
    assert missing.status_code == 404
    assert missing.json() == {"detail": "No obstacle 'raft'; GET /api/v1/sim/obstacles lists them."}
    assert client.post(URL, json={"polygon": PONTOON}, headers=observer).status_code == 403
    assert client.delete(f"{URL}/pontoon", headers=observer).status_code == 403
    assert [o["id"] for o in client.get(URL, headers=observer).json()] == ["pontoon"]


def test_the_stream_carries_the_points_the_perception_keeps_beside_the_raw_scan(client, operator):
    """A pontoon 10 m off the vessel at its berth: persistent points on it come as `obstacles`."""
    pontoon = [[30.0, 40.0], [30.0, 44.0], [34.0, 44.0], [34.0, 40.0]]
    assert client.post(URL, json={"id": "pontoon", "polygon": pontoon}, headers=operator).status_code == 201
    seen = {"lidar": 0}
    with client.websocket_connect(f"/api/v1/ws/telemetry?vessel=milliampere&token={OBSERVER}") as ws:

        def on_pontoon():
            text = ws.receive_text()
            message = json.loads(text)
            seen["lidar"] += message["type"] == "lidar"
            if message["type"] != "obstacles":
                return None
            assert TELEMETRY_MESSAGE.validate_json(text).type == "obstacles"  # as the console's types have it
            return message["points"]

        points = np.array(wait_for(on_pontoon, what="perceived points on the pontoon"))
    assert seen["lidar"] > 0  # the raw scan comes too, as its own type
    assert points[:, 0].min() >= 30.0 - 0.2 and points[:, 0].max() <= 34.0 + 0.2
    assert points[:, 1].min() >= 40.0 - 0.2 and points[:, 1].max() <= 44.0 + 0.2
