"""Issue 18 item 5 in `make run`'s shape: POST /sim/obstacles reaches the simulator in its own process
over the bus, as the other /sim routes do, and the lidar's points on the obstacle come back from the
mission runner's perception in the backend's process as WebSocket `obstacles` messages."""

from __future__ import annotations

import json

import numpy as np
from websockets.sync.client import connect

from tests.test_failsafe import ferry
from tests.utils.waiting import wait_for

PONTOON = [[30.0, 40.0], [30.0, 44.0], [34.0, 44.0], [34.0, 40.0]]
"""About 10 m off the vessel at its start berth on Brattøra (24, 31), in the water."""
NEAR_M = 0.2  # the lidar's range noise (3 cm) and the 3 mm rounding of the points, with room


def perceived(ws, limit: int = 500) -> list:
    """The next `obstacles` message's points, [[north, east]...]; they come twice a second, among
    about twenty states and two raw scans."""
    for _ in range(limit):
        message = json.loads(ws.recv(timeout=5.0))
        if message["type"] == "obstacles":
            return message["points"]
    raise AssertionError(f"No obstacles message in {limit} messages.")


def test_an_obstacle_posted_to_the_supervised_simulator_is_seen_and_perceived(tmp_path):
    with ferry(tmp_path) as f:
        url = f.api.base_url
        created = f.api.post("/sim/obstacles", json={"id": "pontoon", "polygon": PONTOON})
        assert created.status_code == 201, created.text
        assert [o["id"] for o in f.api.get("/sim/obstacles").json()] == ["pontoon"]
        with connect(f"ws://{url.host}:{url.port}/api/v1/ws/telemetry?vessel=milliampere&token=obs") as ws:
            points = np.array(wait_for(lambda: perceived(ws), what="perceived points on the pontoon"))
            assert points[:, 0].min() >= 30.0 - NEAR_M and points[:, 0].max() <= 34.0 + NEAR_M
            assert points[:, 1].min() >= 40.0 - NEAR_M and points[:, 1].max() <= 44.0 + NEAR_M
            assert f.api.delete("/sim/obstacles/pontoon").status_code == 204
            wait_for(lambda: not perceived(ws), what="the perception to let the pontoon go")
        assert f.api.get("/sim/obstacles").json() == []
