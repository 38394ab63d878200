"""Missions outlive the backend: kept in the database at every transition and every second while
they run, recorded to MCAP from start to end, and listed again after a restart."""

from __future__ import annotations

import json

import numpy as np
from mcap.reader import make_reader

from backend.archive import INTERRUPTED
from backend.db import missions, transitions
from tests.api.conftest import OBSERVER, OPERATOR, embedded
from tests.utils.foxglove import foxglove_messages, schema_errors
from tests.utils.mcap_doctor import diagnose
from tests.utils.planners import fake_planners
from tests.utils.waiting import wait_for

V = "milliampere"
OP, OBS = {"Authorization": f"Bearer {OPERATOR}"}, {"Authorization": f"Bearer {OBSERVER}"}
CROSSING = {"vessel": V, "kind": "crossing", "to_berth": "breakwater_quay"}
LOCKSTEP = "max"
"""The simulator waits for the DP node and the runner: under load at 10x, the mission's start was
refused for alarms of a starved vessel side (as in test_missions.py)."""


def started(client) -> str:
    services = client.app.state.services
    services.runner.planners = fake_planners(services.harbour)
    wait_for(lambda: services.runner.nav(V) is not None, what="navigation at the runner")
    mission_id = client.post("/api/v1/missions", json=CROSSING, headers=OP).json()["id"]
    assert client.post(f"/api/v1/missions/{mission_id}/start", headers=OP).status_code == 200
    return mission_id


def test_a_mission_is_recorded_from_start_to_end(tmp_path):
    with embedded(tmp_path, time_scale=LOCKSTEP) as client:
        mission_id = started(client)
        assert client.get(f"/api/v1/missions/{mission_id}/recording", headers=OBS).status_code == 200  # growing
        wait_for(lambda: client.get("/api/v1/events", headers=OBS).json(), what="some events")
        # The plan reaches the recording at a transition or the archive's next save; under load the
        # abort came before either (CI, session 12).
        recorder = client.app.state.services.archive._recorders[V]
        wait_for(lambda: recorder.foxglove._shown.get((V, "plan")) is not None, what="the plan recorded")
        client.post(f"/api/v1/missions/{mission_id}/abort", headers=OP)
        response = client.get(f"/api/v1/missions/{mission_id}/recording", headers=OBS)
    assert response.status_code == 200 and response.headers["content-type"] == "application/octet-stream"
    path = tmp_path / "download.mcap"
    path.write_bytes(response.content)
    with path.open("rb") as f:
        messages = [(channel.topic, m) for _s, channel, m in make_reader(f).iter_messages()]
    topics = {topic for topic, _m in messages}
    assert {f"ferry/{V}/nav", f"ferry/{V}/mission", f"ferry/{V}/actuators/cmd", "ferry/sim/clock"} <= topics
    # Foxglove opens it as it is: a file mcap doctor passes, on sim time, with Foxglove's own channels
    diagnosis = diagnose(path)
    assert diagnosis.errors == [] and diagnosis.warnings == []
    lag = [m.log_time / 1e9 - json.loads(m.data)["t"] for topic, m in messages if topic == f"ferry/{V}/nav"]
    assert abs(float(np.median(lag))) < 0.05  # the log time of navigation is its sim time
    assert schema_errors(path) == []
    shown = set(foxglove_messages(path))
    assert {"foxglove.LocationFix", "foxglove.FrameTransform", "foxglove.SceneUpdate", "foxglove.GeoJSON"} <= shown
    assert "foxglove.Log" in shown and {f"foxglove/{V}/plan", f"foxglove/{V}/hull", "foxglove/harbour"} <= topics


def test_missions_and_transitions_survive_a_restart(tmp_path):
    with embedded(tmp_path, time_scale=LOCKSTEP) as client:
        done = started(client)
        client.post(f"/api/v1/missions/{done}/abort", headers=OP)
        under_way = started(client)
    with embedded(tmp_path, time_scale=LOCKSTEP) as client:
        missions = {m["id"]: m for m in client.get("/api/v1/missions", headers=OBS).json()["data"]}
        assert missions[done]["state"] == "Failed" and missions[done]["error"] == "Aborted by the operator."
        assert missions[under_way]["state"] == "Failed" and missions[under_way]["error"] == INTERRUPTED
        assert client.get(f"/api/v1/missions/{done}", headers=OBS).json()["id"] == done
        states = [row["state"] for row in client.app.state.services.db.rows(transitions, mission_id=done)]
        assert states[-1] == "Ready" and states[0] == "Failed"  # newest first
        audit = client.get("/api/v1/audit", headers=OBS).json()
        assert [r["path"] for r in audit].count("/api/v1/missions") == 2


def test_a_running_mission_is_kept_as_it_goes_and_ends_interrupted_with_it(tmp_path):
    with embedded(tmp_path, time_scale=LOCKSTEP) as client:
        db = client.app.state.services.db
        under_way = started(client)

        def kept():
            row = db.rows(missions, id=under_way)[0]
            return row["document"]["metrics"]["elapsed_s"] > 2.0 and row

        row = wait_for(kept, what="the running mission's metrics in the database")
        assert row["document"]["state"] not in ("Ready", "Finished", "Failed") and row["t"] > 0
    with embedded(tmp_path, time_scale=LOCKSTEP) as client:
        services = client.app.state.services
        last = services.db.rows(missions, id=under_way)[0]
        mission = client.get(f"/api/v1/missions/{under_way}", headers=OBS).json()
    assert mission["state"] == "Failed" and mission["error"] == INTERRUPTED
    assert mission["metrics"]["elapsed_s"] >= row["document"]["metrics"]["elapsed_s"]  # kept until the end
    assert mission["history"][-1] == {"state": "Failed", "entered_t": last["t"], "left_t": None}
    assert all(entry["left_t"] is not None for entry in mission["history"][:-1])
    newest = services.db.rows(transitions, mission_id=under_way)[0]
    assert (newest["state"], newest["entered_t"], newest["left_t"]) == ("Failed", last["t"], None)


def test_recording_of_an_unknown_mission(client, observer):
    response = client.get("/api/v1/missions/nope/recording", headers=observer)
    assert response.status_code == 404
    assert response.json() == {"detail": "Mission 'nope' has no recording; a mission is recorded from its start."}
