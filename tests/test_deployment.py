"""docker-compose.yml stays true to the code, and its topology runs here without Docker: the
simulator, the navigation observer, the DP node and the backend as separate OS processes over Zenoh on loopback."""

from __future__ import annotations

import importlib.util
import re
from pathlib import Path

import httpx
import yaml

from backend.core.config import Settings
from tests.utils.network import free_port, loopback_endpoint
from tests.utils.processes import ROOT, component
from tests.utils.waiting import wait_for

BUS_ENV = {"FERRY_ZENOH_MODE", "FERRY_ZENOH_LISTEN", "FERRY_ZENOH_CONNECT"}


def compose() -> dict:
    return yaml.safe_load((ROOT / "docker-compose.yml").read_text())


def test_compose_services_run_modules_that_exist():
    for name, service in compose()["services"].items():
        command = service.get("command", [])
        if command[:2] == ["python", "-m"]:
            assert importlib.util.find_spec(command[2]) is not None, f"{name} runs a missing module"


def test_compose_sets_only_variables_the_code_reads():
    known = {f"FERRY_{name.upper()}" for name in Settings.model_fields} | BUS_ENV
    for name, service in compose()["services"].items():
        for variable in service.get("environment", {}):
            assert variable in known, f"{name} sets {variable}, which nothing reads"


def test_dockerfile_copies_every_package():
    dockerfile = (ROOT / "Dockerfile").read_text()
    packages = re.search(r"include = \[(.*?)\]", (ROOT / "pyproject.toml").read_text()).group(1)
    for package in re.findall(r'"(\w+)\*"', packages):
        assert f"COPY {package} {package}" in dockerfile
        assert Path(ROOT / package).is_dir()


def test_simulator_control_and_backend_as_separate_processes(tmp_path):
    """The compose topology on loopback: the vessel side (simulator, navigation observer, DP node) and
    the backend in four processes. The DP node holds the vessel against a wind set through the
    backend's API. Ideal sensors, so that the state shows the start pose exactly."""
    endpoint, port = loopback_endpoint(), free_port()
    # The observer's navigation goes to the DP node and the backend, not from the simulator: each peer
    # listens too, so gossip can link them (in docker-compose the router does this).
    peer = {"FERRY_ZENOH_CONNECT": endpoint}
    listening = {**peer, "FERRY_ZENOH_LISTEN": loopback_endpoint()}
    with (
        component(
            "sim",
            "--vessel",
            "milliampere",
            "--north",
            "80",
            "--east",
            "-10",
            "--time-scale",
            "10",
            "--sensors",
            "ideal",
            env={"FERRY_ZENOH_LISTEN": endpoint},
        ),
        component("navigation", "--vessel", "milliampere", env=listening),
        component("control", "--vessel", "milliampere", env={**peer, "FERRY_ZENOH_LISTEN": loopback_endpoint()}),
        component(
            "backend.serve",
            env={
                **peer,
                "FERRY_ZENOH_LISTEN": loopback_endpoint(),
                "FERRY_PORT": str(port),
                "FERRY_VISER_PORT": str(free_port()),
                "FERRY_OPERATOR_TOKEN": "op",
                "FERRY_OBSERVER_TOKEN": "obs",
                "FERRY_DATA_DIR": str(tmp_path),
            },
        ),
    ):
        url = f"http://127.0.0.1:{port}/api/v1"

        def state():
            try:
                response = httpx.get(
                    f"{url}/vessels/milliampere/state", headers={"Authorization": "Bearer obs"}, timeout=1.0
                )
            except httpx.TransportError:
                return None
            return response.json() if response.status_code == 200 else None

        assert wait_for(state, timeout_s=30, what="state via the backend")["pose"]["north"] == 80.0
        wind = httpx.put(
            f"{url}/sim/wind", json={"speed": 5.0, "from_deg": 90.0}, headers={"Authorization": "Bearer op"}
        )
        assert wind.status_code == 200
        t0 = state()["t"]
        held = wait_for(lambda: (s := state()) and s["t"] > t0 + 30.0 and s, timeout_s=30, what="30 s of sim time")
        assert abs(held["pose"]["north"] - 80.0) < 1.0 and abs(held["pose"]["east"] + 10.0) < 1.0
        assert sum(th["force_n"] for th in held["thrusters"]) > 20.0  # pushing against the wind


def test_the_separate_processes_sail_a_waypoint_mission_end_to_end(tmp_path):
    """Paper F's planner in the backend, the observer, the DP node and the simulator in their own processes."""
    endpoint, port = loopback_endpoint(), free_port()
    # Backend and DP node talk to each other (references), not only to the simulator: each peer
    # listens too, so gossip can link them (in docker-compose the router does this).
    peer = {"FERRY_ZENOH_CONNECT": endpoint}
    operator = {"Authorization": "Bearer op"}
    with (
        component(
            "sim",
            "--vessel",
            "milliampere",
            "--north",
            "-155",
            "--east",
            "-430",
            "--time-scale",
            "10",
            env={"FERRY_ZENOH_LISTEN": endpoint},
        ),
        component("navigation", "--vessel", "milliampere", env={**peer, "FERRY_ZENOH_LISTEN": loopback_endpoint()}),
        component("control", "--vessel", "milliampere", env={**peer, "FERRY_ZENOH_LISTEN": loopback_endpoint()}),
        component(
            "backend.serve",
            env={
                **peer,
                "FERRY_ZENOH_LISTEN": loopback_endpoint(),
                "FERRY_PORT": str(port),
                "FERRY_VISER_PORT": "0",
                "FERRY_OPERATOR_TOKEN": "op",
                "FERRY_OBSERVER_TOKEN": "obs",
                "FERRY_LOG_LEVEL": "warning",
                "FERRY_DATA_DIR": str(tmp_path),
            },
        ),
    ):
        url = f"http://127.0.0.1:{port}/api/v1"

        def get(path):
            try:
                response = httpx.get(f"{url}{path}", headers=operator, timeout=2.0)
            except httpx.TransportError:
                return None
            return response.json() if response.status_code == 200 else None

        wait_for(lambda: get("/vessels/milliampere/state"), timeout_s=30, what="state via the backend")
        created = httpx.post(
            f"{url}/missions",
            headers=operator,
            json={
                "vessel": "milliampere",
                "kind": "waypoints",
                "waypoints": [{"north": -125.0, "east": -430.0, "heading_deg": 0.0}],
            },
        ).json()
        assert httpx.post(f"{url}/missions/{created['id']}/start", headers=operator).status_code == 200
        mission = wait_for(
            lambda: (m := get(f"/missions/{created['id']}")) and m["state"] in ("Finished", "Failed") and m,
            timeout_s=120,
            what="the waypoint mission's end",
        )
        assert mission["state"] == "Finished", mission["error"]
        pose = get("/vessels/milliampere/state")["pose"]
        assert abs(pose["north"] + 125.0) < 1.0 and abs(pose["east"] + 430.0) < 1.0
        assert 25.0 < mission["metrics"]["distance_m"] < 40.0 and mission["metrics"]["energy_wh"] > 0
