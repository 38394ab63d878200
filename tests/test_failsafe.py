"""Issue 16: no single process failure leaves the vessel under way unseen. `make run`'s supervisor
(backend/run.py) with its children — simulator, DP node, backend — as real processes on loopback,
and one of them killed (or hung) at a time, as a person would with `kill -9`."""

from __future__ import annotations

import math
import os
import signal
import time
from concurrent.futures import ThreadPoolExecutor
from contextlib import contextmanager
from pathlib import Path

import httpx
import numpy as np

from bus import keys
from bus.messages import ActuatorCmd
from bus.session import Bus, BusConfig
from maps.loader import load_map
from missions.legs import hull_in_water
from tests.utils.network import free_port, loopback_endpoint
from tests.utils.processes import child, component
from tests.utils.waiting import wait_for

VESSEL = "milliampere"
OPERATOR = {"Authorization": "Bearer op"}
OPEN_WATER = {"north": -155.0, "east": -430.0, "heading_deg": 0.0}
"""Paper H's transit 1 goal: open water with room ahead (north) for a 100 m leg."""


class Ferry:
    """The supervised processes and a client of their API."""

    def __init__(self, process, url: str):
        self.process = process
        self.api = httpx.Client(base_url=url, headers=OPERATOR, timeout=5.0)

    def get(self, path: str):
        try:
            response = self.api.get(path)
        except httpx.TransportError:
            return None
        return response.json() if response.status_code == 200 else None

    def state(self) -> dict | None:
        return self.get(f"/vessels/{VESSEL}/state")

    def component(self, name: str) -> dict | None:
        health = self.get("/health")
        return None if health is None or name not in health["components"] else health["components"][name]

    def pid(self, module: str) -> int:
        return wait_for(lambda: child(self.process.pid, module), timeout_s=10, what=f"the {module} process")

    def events(self) -> list[dict]:
        return self.get("/events?limit=1000") or []

    def start_transit(self) -> str:
        """From open water, a 100 m waypoint leg north; returns the mission id once it is under way."""
        assert self.api.post("/sim/reset", json={"vessel": VESSEL, "pose": OPEN_WATER}).status_code == 200
        wait_for(lambda: (s := self.state()) and abs(s["pose"]["north"] + 155.0) < 1.0, what="the reset pose")
        goal = {"north": -55.0, "east": -430.0, "heading_deg": 0.0}
        created = self.api.post("/missions", json={"vessel": VESSEL, "kind": "waypoints", "waypoints": [goal]})
        mission = created.json()["id"]
        started = self.api.post(f"/missions/{mission}/start")
        assert started.status_code == 200, started.json()["detail"]
        wait_for(lambda: (s := self.state()) and s["velocity"]["u"] > 0.8, timeout_s=90, what="the vessel under way")
        return mission


@contextmanager
def ferry(tmp_path, time_scale: str = "10"):
    """`make run` on free ports, the simulator at ten times real time unless told otherwise."""
    port, router = free_port(), loopback_endpoint()
    env = {
        "FERRY_PORT": str(port),
        "FERRY_ZENOH_LISTEN": router,
        "FERRY_TIME_SCALE": time_scale,
        "FERRY_VISER_PORT": "0",
        "FERRY_OPERATOR_TOKEN": "op",
        "FERRY_OBSERVER_TOKEN": "obs",
        "FERRY_LOG_LEVEL": "warning",
        "FERRY_DATA_DIR": str(tmp_path),
    }
    with component("backend.run", env=env) as process:
        f = Ferry(process, f"http://127.0.0.1:{port}/api/v1")
        f.router = router
        wait_for(lambda: f.state(), timeout_s=60, what="navigation through the backend")
        wait_for(lambda: (c := f.component("control")) and c["alive"], timeout_s=30, what="the DP node's heartbeat")
        yield f


def running(pid: int) -> bool:
    """The process exists and is not a zombie (an orphan's parent may be slow to reap it)."""
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def position(state: dict) -> tuple[float, float]:
    return state["pose"]["north"], state["pose"]["east"]


def speed(state: dict) -> float:
    return math.hypot(state["velocity"]["u"], state["velocity"]["v"])


def test_dp_node_killed_in_transit_stops_the_vessel_and_is_seen(tmp_path):
    harbour = load_map("brattora")
    with ferry(tmp_path) as f:
        mission = f.start_transit()
        os.kill(f.pid("control"), signal.SIGKILL)
        killed = time.monotonic()
        wait_for(lambda: not f.component("control")["alive"], timeout_s=2, what="the DP node reported dead")
        assert time.monotonic() - killed < 1.0
        # The thrusters' command timeout (0.5 s of wall time here) zeroes the command, before the restart.
        stopped = wait_for(
            lambda: [
                e for e in f.events() if e["source"] == "simulator" and e["message"].startswith("Thrusters stopped")
            ],
            timeout_s=2,
            what="the thrusters stopped",
        )
        assert stopped[0]["at"] is not None
        wait_for(
            lambda: any(e["source"] == "health" and "DP node is silent" in e["message"] for e in f.events()),
            timeout_s=2,
            what="the event",
        )
        failed = wait_for(lambda: (m := f.get(f"/missions/{mission}")) and m["state"] == "Failed" and m, timeout_s=4)
        assert time.monotonic() - killed < 3.0  # LOST_AFTER_S of silence, or its restart, whichever comes first
        assert "DP node has been silent for more than 2 s" in failed["error"] or "DP node restarted" in failed["error"]
        stopped = wait_for(lambda: (s := f.state()) and speed(s) < 0.05 and s, timeout_s=60, what="the vessel stopped")
        pose = stopped["pose"]
        assert hull_in_water(harbour, (pose["north"], pose["east"], math.radians(pose["heading_deg"])))
        assert pose["north"] < -55.0  # it stopped short of where the leg was going, not past it
        # The supervisor restarts the node, which holds the pose where it began: about where the vessel is
        # when the node is seen alive again, which may be before it came to rest (it then overshoots that
        # pose by up to 2 m and swings back over some 40 s with Paper E's gains; the first sample under
        # 0.05 m/s can be such a swing's far end, 3.2 m from the hold once in CI).
        wait_for(lambda: (c := f.component("control"))["alive"] and c["restarts"] >= 1, timeout_s=20, what="restart")
        began = f.state()
        assert any(e["source"] == "supervisor" and "Restarted the DP node" in e["message"] for e in f.events())
        wait_for(lambda: f.state()["t"] > began["t"] + 40.0, timeout_s=20, what="40 s of sim time")
        held = f.state()
        print(f"held {math.dist(position(began), position(held)):.2f} m from where the restart was seen")
        assert math.dist(position(held), position(began)) < 3.0
        assert held["mode"] == "idle"
        # Held: within 0.5 m over 10 s, a mean speed under 0.05 m/s (one sample's estimated speed carries
        # the observer's noise: 0.058 m/s once in CI-like runs of a vessel at rest).
        wait_for(lambda: f.state()["t"] > held["t"] + 10.0, timeout_s=10, what="10 s more of sim time")
        still = f.state()
        assert math.dist(position(still), position(held)) < 0.5


def test_simulator_killed_makes_navigation_stale_and_fails_the_mission(tmp_path):
    with ferry(tmp_path) as f:
        mission = f.start_transit()
        os.kill(f.pid("sim"), signal.SIGKILL)
        killed = time.monotonic()
        stale = wait_for(lambda: (s := f.state()) and s["stale"] and s, timeout_s=2, what="stale navigation")
        assert time.monotonic() - killed < 1.0
        assert stale["age_s"] >= 0.5
        wait_for(lambda: not f.component("simulator")["alive"], timeout_s=1, what="the simulator reported dead")
        assert f.get("/health")["vessels"][0]["nav_stale"]
        failed = wait_for(lambda: (m := f.get(f"/missions/{mission}")) and m["state"] == "Failed" and m, timeout_s=4)
        assert (
            "simulator has been silent for more than 2 s" in failed["error"] or "simulator restarted" in failed["error"]
        )
        assert f.state()["mode"] == "idle"
        # Restarted, it serves current navigation again (a new world: at the map's first berth).
        wait_for(lambda: (s := f.state()) and not s["stale"], timeout_s=20, what="navigation back")
        assert f.component("simulator")["restarts"] >= 1


def test_observer_killed_makes_navigation_stale_and_fails_the_mission(tmp_path):
    """The navigation observer is a vessel-side node like the others: killed, navigation goes stale
    and the mission fails; restarted by the supervisor, navigation is current again."""
    with ferry(tmp_path) as f:
        mission = f.start_transit()
        os.kill(f.pid("navigation"), signal.SIGKILL)
        killed = time.monotonic()
        wait_for(lambda: (s := f.state()) and s["stale"], timeout_s=2, what="stale navigation")
        assert time.monotonic() - killed < 1.0
        wait_for(lambda: not f.component("observer")["alive"], timeout_s=2, what="the observer reported dead")
        failed = wait_for(lambda: (m := f.get(f"/missions/{mission}")) and m["state"] == "Failed" and m, timeout_s=4)
        assert (
            "navigation observer has been silent for more than 2 s" in failed["error"]
            or "navigation observer restarted" in failed["error"]
        )
        wait_for(lambda: (s := f.state()) and not s["stale"], timeout_s=20, what="navigation back")
        assert f.component("observer")["restarts"] >= 1
        assert any(e["source"] == "supervisor" and "navigation observer" in e["message"] for e in f.events())


def test_safe_mode_with_the_dp_node_hung_answers_503(tmp_path):
    """A hung DP node (SIGSTOP: alive to the supervisor, silent on the bus) cannot take safe mode."""
    with ferry(tmp_path) as f:
        dp = f.pid("control")
        os.kill(dp, signal.SIGSTOP)
        try:
            wait_for(lambda: not f.component("control")["alive"], timeout_s=2, what="the DP node reported dead")
            refused = f.api.post(f"/vessels/{VESSEL}/safe-mode", json={"reason": "test"})
            assert refused.status_code == 503
            assert refused.json()["detail"].startswith(
                f"Safe mode is set, but the DP node of '{VESSEL}' has not confirmed it within 1 s"
            )
            manual = f.api.post(f"/vessels/{VESSEL}/manual", json={"surge_n": -50, "sway_n": 0, "yaw_nm": 0})
            assert manual.status_code == 503 and "would not reach the thrusters" in manual.json()["detail"]
        finally:
            os.kill(dp, signal.SIGCONT)
        # Woken, the node hears safe mode (the runner repeats the mode) and confirms it.
        wait_for(lambda: f.component("control")["alive"], timeout_s=5, what="the DP node back")
        confirmed = f.api.post(f"/vessels/{VESSEL}/safe-mode", json={"reason": "test"})
        assert confirmed.status_code == 200 and confirmed.json()["mode"] == "safe"


def test_supervisor_restarts_a_killed_backend_and_stops_all_on_sigterm(tmp_path):
    with ferry(tmp_path) as f:
        first = f.pid("backend.serve")
        os.kill(first, signal.SIGKILL)
        wait_for(lambda: child(f.process.pid, "backend.serve") not in (None, first), timeout_s=10, what="a new backend")
        wait_for(lambda: f.state(), timeout_s=60, what="the backend serving again")
        pids = [f.pid(m) for m in ("sim", "control", "backend.serve")]
        f.process.terminate()
        f.process.wait(timeout=15)
        assert not any(running(pid) for pid in pids)


def plan_request(url: str, k: int) -> httpx.Response:
    """A transit leg (even k) or a docking approach (odd k), as a script previewing plans would ask."""
    if k % 2 == 0:
        path, body = (
            "/plans/transit",
            {
                "map": "brattora",
                "start": {"north": 80.0, "east": -10.0, "heading_deg": 225.0},
                "goal": {"north": 30.0, "east": -70.0, "heading_deg": 45.0 + 10.0 * k},  # Paper H's short leg
                "time_budget_s": 150.0,
            },
        )
    else:
        path, body = (
            "/plans/docking",
            {
                "map": "brattora",
                "start": {"north": 60.0 + k, "east": -60.0, "heading_deg": 138.7},
                "goal": {"north": 51.71, "east": -74.60, "heading_deg": 138.7},
            },
        )
    return httpx.post(f"{url}{path}", json=body, headers=OPERATOR, timeout=180.0)


def test_ten_plan_requests_while_a_crossing_runs(tmp_path):
    """Plans are computed in worker processes of the backend, the DP node in its own: the crossing
    finishes and the DP commands keep their 10 Hz (of sim time) throughout."""
    # Three times real time: ten plans fill both cores, and the docking MPC must keep up with the vessel.
    with ferry(tmp_path, "3") as f, Bus(BusConfig(mode="client", listen=(), connect=(f.router,))) as bus:
        commands: list[float] = []
        bus.subscribe(keys.actuators_cmd(VESSEL), ActuatorCmd, lambda _k, _c: commands.append(time.monotonic()))
        created = f.api.post("/missions", json={"vessel": VESSEL, "kind": "crossing", "to_berth": "breakwater_quay"})
        mission = created.json()["id"]
        assert f.api.post(f"/missions/{mission}/start").status_code == 200
        started = time.monotonic()
        with ThreadPoolExecutor(10) as pool:
            answers = list(pool.map(lambda k: plan_request(str(f.api.base_url).rstrip("/"), k), range(10)))
        for answer in answers:
            if answer.status_code == 200:
                assert answer.json()["status"] in ("exact", "approximate") and answer.json()["points"]
            else:
                assert answer.status_code in (429, 503) or 400 <= answer.status_code < 500, answer.text
                detail = answer.json()["detail"]
                assert isinstance(detail, str) and detail.endswith("."), detail
        done = wait_for(
            lambda: (m := f.get(f"/missions/{mission}")) and m["state"] in ("Finished", "Failed") and m,
            timeout_s=400,
            what="the crossing's end",
        )
        assert done["state"] == "Finished", done["error"]
        during = [c for c in commands if c >= started]
        assert len(during) > 1000
        assert np.diff(during).max() < 0.150


def test_children_stop_when_the_supervisor_is_killed(tmp_path):
    """A `kill -9` of the supervisor must not leave the vessel side running on unsupervised."""
    with ferry(tmp_path) as f:
        pids = {m: f.pid(m) for m in ("sim", "control", "navigation", "backend.serve")}
        f.process.kill()
        f.process.wait(timeout=5)

        def still_running() -> list[str]:
            return [module for module, pid in pids.items() if running(pid)]

        deadline = time.monotonic() + 15
        while still_running() and time.monotonic() < deadline:
            time.sleep(0.05)
        assert still_running() == [], "these still run 15 s after the supervisor died"
