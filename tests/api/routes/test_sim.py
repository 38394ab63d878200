from __future__ import annotations

import time

import pytest

from sim.config import IDEAL_SENSORS
from tests.api.conftest import embedded
from tests.utils.waiting import wait_for


def test_get_clock_advances(client, observer):
    first = client.get("/api/v1/sim", headers=observer).json()
    assert first["time_scale"] == 10.0 and first["running"] is True
    time.sleep(0.3)
    assert client.get("/api/v1/sim", headers=observer).json()["t"] > first["t"]


@pytest.mark.parametrize("scale", [2.5, "max", 1000])
def test_set_time_scale(client, operator, scale):
    response = client.put("/api/v1/sim/time-scale", json={"scale": scale}, headers=operator)
    assert response.status_code == 200 and response.json()["time_scale"] == scale


def test_set_time_scale_needs_an_operator(client, observer):
    response = client.put("/api/v1/sim/time-scale", json={"scale": 2}, headers=observer)
    assert response.status_code == 403
    assert response.json() == {"detail": "This command needs an operator token; an observer token only reads."}
    assert client.get("/api/v1/sim", headers=observer).json()["time_scale"] == 10.0


@pytest.mark.parametrize(
    "body, detail",
    [
        ('{"scale": NaN}', "Invalid scale: must be a number in [0.01, 1000] or 'max'."),
        ('{"scale": 0}', "Invalid scale: must be a number in [0.01, 1000] or 'max'."),
        ('{"scale": 1e-308}', "Invalid scale: must be a number in [0.01, 1000] or 'max'."),
        ('{"scale": 0.0099}', "Invalid scale: must be a number in [0.01, 1000] or 'max'."),
        ('{"scale": 5000}', "Invalid scale: must be a number in [0.01, 1000] or 'max'."),
        ('{"scale": "fast"}', "Invalid scale: must be a number in [0.01, 1000] or 'max'."),
        ('{"scale": true}', "Invalid scale: must be a number in [0.01, 1000] or 'max'."),
        ('{"scale": 2, "unit": "x"}', "Invalid unit: is not a known field; remove it."),
        ("{}", "Invalid scale: is required."),
    ],
)
def test_set_time_scale_invalid(client, operator, observer, body, detail):
    response = client.put(
        "/api/v1/sim/time-scale", content=body, headers={**operator, "Content-Type": "application/json"}
    )
    assert response.status_code == 422
    assert response.json() == {"detail": detail}
    assert client.get("/api/v1/sim", headers=observer).json()["time_scale"] == 10.0


def test_set_and_get_wind(client, operator, observer):
    response = client.put("/api/v1/sim/wind", json={"speed": 3.0, "from_deg": -45.0}, headers=operator)
    assert response.status_code == 200
    assert response.json() == {"speed": 3.0, "from_deg": pytest.approx(315.0), "gust_std": 0.0}
    assert client.get("/api/v1/sim/wind", headers=observer).json()["from_deg"] == pytest.approx(315.0)


@pytest.fixture
def ideal_client(tmp_path):
    """As `client`, with ideal sensors: a vessel at rest then stays exactly where it is."""
    with embedded(tmp_path, sensors=IDEAL_SENSORS) as test_client:
        yield test_client


def test_reset_with_nan_pose_changes_nothing(ideal_client, operator, observer):
    client = ideal_client
    before = client.get("/api/v1/vessels/milliampere/state", headers=observer)
    body = '{"vessel": "milliampere", "pose": {"north": NaN, "east": 0, "heading_deg": 0}}'
    response = client.post("/api/v1/sim/reset", content=body, headers={**operator, "Content-Type": "application/json"})
    assert response.status_code == 422
    assert response.json() == {"detail": "Invalid pose.north: must be a finite number, not NaN or infinity."}
    if before.status_code == 200:
        after = client.get("/api/v1/vessels/milliampere/state", headers=observer).json()
        assert after["pose"]["north"] == before.json()["pose"]["north"]


@pytest.mark.parametrize(
    "body, status, detail",
    [
        ({"vessel": "milliampere"}, 422, "Invalid the request body: give exactly one of 'pose' or 'berth'."),
        (
            {"vessel": "nope", "pose": {"north": 80, "east": -10, "heading_deg": 0}},
            404,
            "Unknown vessel 'nope'; GET /api/v1/vessels lists the known ones.",
        ),
        (
            {"vessel": "milliampere", "pose": {"north": 0, "east": 0, "heading_deg": 0}},
            422,
            "The pose (0, 0) puts the hull on land or outside map 'brattora'; choose a pose in water.",
        ),
        (
            {"vessel": "milliampere", "berth": "atlantis"},
            404,
            "Unknown berth 'atlantis' on map 'brattora'; known: brattora_quay, breakwater_quay.",
        ),
        (
            {"vessel": "milliampere", "pose": {"north": "here", "east": 0, "heading_deg": 0}},
            422,
            "Invalid pose.north: input should be a valid number.",
        ),
        # Strict numbers: neither a boolean nor a number in a string is taken as one.
        (
            {"vessel": "milliampere", "pose": {"north": True, "east": 0, "heading_deg": 0}},
            422,
            "Invalid pose.north: input should be a valid number.",
        ),
        (
            {"vessel": "milliampere", "pose": {"north": "-155", "east": 0, "heading_deg": 0}},
            422,
            "Invalid pose.north: input should be a valid number.",
        ),
        (
            {"vessel": "milliampere", "pose": {"north": 80, "east": 1e308, "heading_deg": 0}},
            422,
            "Invalid pose.east: input should be less than or equal to 10000.",
        ),
        (
            {"vessel": "milliampere", "pose": None, "berth": None},
            422,
            "Invalid the request body: give exactly one of 'pose' or 'berth'.",
        ),
    ],
)
def test_reset_invalid(client, operator, observer, body, status, detail):
    before = client.get("/api/v1/sim", headers=observer).json()
    response = client.post("/api/v1/sim/reset", json=body, headers=operator)
    assert response.status_code == status and response.json() == {"detail": detail}
    assert client.get("/api/v1/vessels/milliampere/state", headers=observer).json()["pose"]["north"] == pytest.approx(
        24.0, abs=0.5
    )  # still near the start berth: nothing moved it
    assert client.get("/api/v1/sim", headers=observer).json()["t"] >= before["t"]


def test_reset_to_a_berth(client, operator, observer):
    assert (
        client.post(
            "/api/v1/sim/reset", json={"vessel": "milliampere", "berth": "breakwater_quay"}, headers=operator
        ).status_code
        == 200
    )
    state = client.get("/api/v1/vessels/milliampere/state", headers=observer).json()
    assert state["pose"]["north"] == pytest.approx(51.71, abs=0.05)
    assert state["pose"]["heading_deg"] == pytest.approx(138.7, abs=0.5)


def test_a_reset_whose_pose_never_reaches_the_backend_says_so(client, operator, monkeypatch):
    monkeypatch.setattr("backend.services.RESET_HEARD_S", 0.2)
    monkeypatch.setattr(client.app.state.services.runner, "nav", lambda vessel: None)  # the runner hears nothing
    response = client.post(
        "/api/v1/sim/reset", json={"vessel": "milliampere", "berth": "breakwater_quay"}, headers=operator
    )
    assert response.status_code == 503 and response.json() == {
        "detail": (
            "The simulator reset 'milliampere', but its new pose did not reach the backend within 0.2 s; is the bus up?"
        )
    }


def test_a_reset_returns_once_the_mission_runner_has_heard_the_new_pose(client, operator, monkeypatch):
    runner, deaf_until = client.app.state.services.runner, time.monotonic() + 0.3
    nav = runner.nav
    monkeypatch.setattr(runner, "nav", lambda vessel: None if time.monotonic() < deaf_until else nav(vessel))
    response = client.post(
        "/api/v1/sim/reset", json={"vessel": "milliampere", "berth": "breakwater_quay"}, headers=operator
    )
    assert response.status_code == 200 and time.monotonic() >= deaf_until
    assert nav("milliampere").north == pytest.approx(51.71, abs=0.05)


DEFAULT_SENSORS = {
    "gnss_sigma_m": 0.02,
    "heading_sigma_deg": pytest.approx(0.1),
    "ais_period_s": 5.0,
    "ais_sigma_m": 3.0,
    "ais_loss": 0.1,
    "lidar_rain_rate": 0.0,
}


def test_sensor_levels_are_realistic_by_default_and_a_subset_is_set_at_run_time(client, operator, observer):
    assert client.get("/api/v1/sim/sensors", headers=observer).json() == DEFAULT_SENSORS
    assert client.get("/api/v1/sim", headers=observer).json()["sensors"] == DEFAULT_SENSORS
    changed = {"gnss_sigma_m": 0.5, "heading_sigma_deg": 0.3, "lidar_rain_rate": 0.02}
    response = client.put("/api/v1/sim/sensors", json=changed, headers=operator)
    assert response.status_code == 200
    assert response.json() == {**DEFAULT_SENSORS, **changed, "heading_sigma_deg": pytest.approx(0.3)}
    assert client.put("/api/v1/sim/sensors", json={}, headers=operator).json()["gnss_sigma_m"] == 0.5
    assert client.put("/api/v1/sim/sensors", json={"ais_loss": 0.5}, headers=observer).status_code == 403


@pytest.mark.parametrize(
    "body, detail",
    [
        ({"ais_loss": 1.5}, "Invalid ais_loss: input should be less than or equal to 1."),
        ({"gnss_sigma_m": -0.1}, "Invalid gnss_sigma_m: input should be greater than or equal to 0."),
        ({"rain": 0.1}, "Invalid rain: is not a known field; remove it."),
        ({"gnss_sigma_m": "0.5"}, "Invalid gnss_sigma_m: input should be a valid number."),
        ({"ais_loss": True}, "Invalid ais_loss: input should be a valid number."),
    ],
)
def test_wrong_sensor_levels_are_one_sentence_and_change_nothing(client, operator, observer, body, detail):
    response = client.put("/api/v1/sim/sensors", json=body, headers=operator)
    assert response.status_code == 422 and response.json() == {"detail": detail}
    assert client.get("/api/v1/sim/sensors", headers=observer).json() == DEFAULT_SENSORS


def test_a_fault_is_injected_listed_and_deleted(client, operator, observer):
    body = {"vessel": "milliampere", "kind": "gnss_jump", "north_m": 3, "east_m": -1.5, "duration_s": 5}
    created = client.post("/api/v1/sim/faults", json=body, headers=operator)
    assert created.status_code == 201
    fault = created.json()
    assert fault == {
        "id": "f1",
        "vessel": "milliampere",
        "kind": "gnss_jump",
        "start_t": fault["start_t"],
        "duration_s": 5.0,
        "active": True,
        "north_m": 3.0,
        "east_m": -1.5,
    }
    assert client.get("/api/v1/sim/faults", headers=observer).json() == [fault]
    assert client.post("/api/v1/sim/faults", json=body, headers=observer).status_code == 403
    assert client.delete("/api/v1/sim/faults/f1", headers=operator).status_code == 204
    assert client.get("/api/v1/sim/faults", headers=observer).json() == []
    gone = client.delete("/api/v1/sim/faults/f1", headers=operator)
    assert gone.status_code == 404 and gone.json() == {"detail": "No fault 'f1'; GET /api/v1/sim/faults lists them."}


@pytest.mark.parametrize(
    "body, status, detail",
    [
        (
            {"vessel": "milliampere", "kind": "gps_spoof"},
            422,
            "Unknown fault kind 'gps_spoof'; known: gnss_loss, gnss_degraded, gnss_jump, heading_loss, nav_dropout, "
            "thruster_loss, azimuth_stuck, thrust_reduced, lidar_silence.",
        ),
        (
            {"vessel": "milliampere", "kind": "thruster_loss", "pod": 0.5},
            422,
            "Fault 'thruster_loss': pod input should be a valid integer, got a number with a fractional part.",
        ),
        (
            {"vessel": "milliampere", "kind": "gnss_jump", "north_m": 3},
            422,
            "Fault 'gnss_jump': east_m field required.",
        ),
        (
            {"vessel": "milliampere", "kind": "gnss_degraded", "sigma_m": "large"},
            422,
            "Fault field 'sigma_m' must be a finite number.",
        ),
        (
            {"vessel": "milliampere", "kind": "gnss_loss", "duration_s": 0},
            422,
            "Invalid duration_s: input should be greater than 0.",
        ),
        (
            {"vessel": "milliampere", "kind": "gnss_loss", "start_t": "10"},
            422,
            "Invalid start_t: input should be a valid number.",
        ),
        (
            {"vessel": "nope", "kind": "gnss_loss"},
            404,
            "Unknown vessel 'nope'; GET /api/v1/vessels lists the known ones.",
        ),
    ],
)
def test_a_wrong_fault_is_one_sentence_and_injects_nothing(client, operator, observer, body, status, detail):
    response = client.post("/api/v1/sim/faults", json=body, headers=operator)
    assert response.status_code == status and response.json() == {"detail": detail}
    assert client.get("/api/v1/sim/faults", headers=observer).json() == []


def test_a_fault_that_would_start_in_the_past_is_a_conflict(client, operator, observer):
    now = wait_for(lambda: (t := client.get("/api/v1/sim", headers=observer).json()["t"]) > 1.0 and t, what="1 s")
    body = {"vessel": "milliampere", "kind": "gnss_loss", "start_t": 0.5}
    response = client.post("/api/v1/sim/faults", json=body, headers=operator)
    assert response.status_code == 409
    assert response.json()["detail"].startswith("start_t 0.5 s is past (the simulator is at ")
    assert now > 0.5 and client.get("/api/v1/sim/faults", headers=observer).json() == []


def test_the_vessel_state_carries_the_navigation_quality(client, observer):
    state = wait_for(
        lambda: (
            (r := client.get("/api/v1/vessels/milliampere/state", headers=observer)).status_code == 200 and r.json()
        ),
        what="the vessel's state",
    )
    quality = state["nav_quality"]
    assert quality["valid"] and quality["position_aiding"] == "gnss" and quality["heading_aiding"] == "gnss"
    assert 0.0 < quality["position_std_m"] < 0.02 and 0.0 < quality["heading_std_deg"] < 0.1


def test_a_body_that_is_not_json_text_gets_a_sentence(client, operator, observer):
    response = client.put(
        "/api/v1/sim/time-scale", content=b"\xff\xfe{", headers={**operator, "Content-Type": "application/json"}
    )
    assert response.status_code == 400
    assert response.json() == {"detail": "The request body is not JSON text in UTF-8; send a JSON object."}
    assert client.get("/api/v1/sim", headers=observer).json()["time_scale"] == 10.0
