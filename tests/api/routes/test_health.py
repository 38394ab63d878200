from fastapi.testclient import TestClient

from backend.api.main import create_app
from backend.core.config import Settings
from planners import prebuild
from tests.api.conftest import embedded
from tests.utils.waiting import wait_for


def test_health_needs_no_token(client):
    response = client.get("/api/v1/health")
    assert response.status_code == 200
    body = response.json()
    assert {k: body[k] for k in ("status", "version", "map", "view_3d_port")} == {
        "status": "ok",
        "version": "0.1.0",
        "map": "brattora",
        "view_3d_port": None,
    }


def test_health_shows_each_vessel_side_component_alive(client):
    """The vessel side beats on wall time (bus.heartbeat): every component alive, navigation current."""
    body = wait_for(
        lambda: (b := client.get("/api/v1/health").json()) and all(c["alive"] for c in b["components"].values()) and b,
        timeout_s=5,
        what="every component's heartbeat",
    )
    assert set(body["components"]) == {"simulator", "observer", "control", "runner", "planners"}
    assert all(c["alive"] and c["age_s"] < 0.8 for c in body["components"].values())
    (vessel,) = body["vessels"]
    assert vessel["vessel"] == "milliampere" and not vessel["nav_stale"] and vessel["nav_age_s"] < 1.0


def test_health_says_where_the_3d_view_listens():
    # The settings alone answer it: the app is not started (no bus, no simulator, no viser).
    app = create_app(Settings(operator_token="o", observer_token="b", viser_port=8765))
    assert TestClient(app).get("/api/v1/health").json()["view_3d_port"] == 8765


def test_health_says_planners_ready_once_the_solvers_are_built(tmp_path, monkeypatch):
    """With the prebuild on (backend.prebuild), not ready until its steps are built in this process and
    in the API's worker; here one step, the docking solver, instead of minutes of them."""
    monkeypatch.setattr(prebuild, "STEPS", ("docking",))
    with embedded(tmp_path, prebuild_planners=True) as client:
        assert client.get("/api/v1/health").json()["planners_ready"] is False  # a worker starts in seconds
        body = wait_for(
            lambda: (b := client.get("/api/v1/health").json())["planners_ready"] and b,
            timeout_s=60,
            what="the planners ready",
        )
        assert "1 of 1 for the runner, 1 of 1 for the API" in body["components"]["planners"]["detail"]


def test_health_says_planners_ready_when_they_build_on_demand(client):
    """The prebuild off (the suite's default): a plan builds its own solver, so they are ready at once."""
    body = client.get("/api/v1/health").json()
    assert body["planners_ready"] is True
    assert "built" not in body["components"]["planners"]["detail"]
