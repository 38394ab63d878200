"""Issue 16: nothing is lost when the backend dies. The simulator, the DP node and the backend run as
separate processes on loopback; the backend is killed (SIGKILL) mid-transit and started again on the
same data folder."""

from __future__ import annotations

import math

import httpx
from mcap.reader import make_reader

from backend.archive import INTERRUPTED, SAVE_PERIOD_S
from backend.db import Database, database_url, transitions
from bus import keys
from bus.messages import Nav
from bus.session import Bus
from control.node import Mode, reference_stale_after_s
from tests.utils.mcap_doctor import diagnose
from tests.utils.network import free_port, loopback_endpoint, peer_config
from tests.utils.processes import component
from tests.utils.waiting import wait_for

V = "milliampere"
START_NORTH, EAST, GOAL_NORTH = -155.0, -430.0, -55.0  # 100 m north, in open water
TIME_SCALE = 10.0
KILL_AFTER_M = 15.0
OPERATOR = {"Authorization": "Bearer op"}


def backend(sim_endpoint: str, port: int, data_dir):
    return component(
        "backend.serve",
        env={
            "FERRY_ZENOH_CONNECT": sim_endpoint,
            "FERRY_ZENOH_LISTEN": loopback_endpoint(),
            "FERRY_EMBEDDED_SIM": "false",
            "FERRY_PORT": str(port),
            "FERRY_VISER_PORT": "0",
            "FERRY_OPERATOR_TOKEN": "op",
            "FERRY_OBSERVER_TOKEN": "obs",
            "FERRY_LOG_LEVEL": "warning",
            "FERRY_DATA_DIR": str(data_dir),
        },
    )


def api(port: int):
    def get(path):
        try:
            response = httpx.get(f"http://127.0.0.1:{port}/api/v1{path}", headers=OPERATOR, timeout=2.0)
        except httpx.TransportError:
            return None
        return response.json() if response.status_code == 200 else None

    return get


def stored_transitions(data_dir, mission_id: str) -> list[tuple]:
    """The mission's transition rows, oldest first (the database is WAL: readable while the backend writes)."""
    db = Database(database_url(data_dir, None))
    rows = [(r["id"], r["state"], r["entered_t"]) for r in reversed(db.rows(transitions, mission_id=mission_id))]
    db.close()
    return rows


def event_key(e: dict) -> tuple:
    return (e["t"], e["source"], e["message"], e["boot"], e["seq"])


def test_a_backend_killed_mid_transit_loses_nothing(tmp_path):
    sim_endpoint, port = loopback_endpoint(), free_port()
    navs: list[Nav] = []
    with (
        component(
            "sim",
            *("--vessel", V, "--north", str(START_NORTH), "--east", str(EAST), "--time-scale", str(TIME_SCALE)),
            env={"FERRY_ZENOH_LISTEN": sim_endpoint},
        ),
        component(
            "navigation",
            "--vessel",
            V,
            env={"FERRY_ZENOH_CONNECT": sim_endpoint, "FERRY_ZENOH_LISTEN": loopback_endpoint()},
        ),
        component(
            "control",
            "--vessel",
            V,
            env={"FERRY_ZENOH_CONNECT": sim_endpoint, "FERRY_ZENOH_LISTEN": loopback_endpoint()},
        ),
        Bus(peer_config(connect=sim_endpoint)) as watcher,
    ):
        watcher.subscribe(keys.nav(V), Nav, lambda _k, nav: navs.append(nav))  # list.append is atomic
        get = api(port)
        with backend(sim_endpoint, port, tmp_path) as first:
            wait_for(lambda: get(f"/vessels/{V}/state"), timeout_s=30, what="state via the backend")
            created = httpx.post(
                f"http://127.0.0.1:{port}/api/v1/missions",
                headers=OPERATOR,
                json={
                    "vessel": V,
                    "kind": "waypoints",
                    "waypoints": [{"north": GOAL_NORTH, "east": EAST, "heading_deg": 0.0}],
                },
            ).json()
            mission_id = created["id"]
            assert httpx.post(f"http://127.0.0.1:{port}/api/v1/missions/{mission_id}/start", headers=OPERATOR)
            sailing = wait_for(
                lambda: (m := get(f"/missions/{mission_id}")) and m["metrics"]["distance_m"] > KILL_AFTER_M and m,
                timeout_s=90,
                what=f"{KILL_AFTER_M:g} m sailed",
            )
            events_before, audit_before = get("/events?limit=1000"), get("/audit?limit=1000")
            transitions_before = stored_transitions(tmp_path, mission_id)
            first.kill()
            first.wait()
        killed_at = navs[-1]
        assert sailing["state"].startswith("Transit"), sailing["state"]

        # The vessel holds: the DP node holds where the references stopped, and says so on the bus.
        wait_for(lambda: navs[-1].t > killed_at.t + 60.0, timeout_s=30, what="60 s of sim time after the kill")
        after = [n for n in list(navs) if n.t > killed_at.t]
        held = after[-1]
        print(
            "after the kill (t, m from the kill pose, m/s):",
            [(round(n.t - killed_at.t), round(n.north - killed_at.north, 1), round(n.u, 2)) for n in after[::50]],
        )
        # It sails on at up to 1.4 m/s until the last reference is lost (3 s of sim time at x10, the
        # node's wall-time allowance), then holds. Measured: out 8.3 m at most, held 3.8 m from the
        # kill pose (1 s, before that allowance: 6.3 m and 1.5 m).
        sailed_on = 1.4 * reference_stale_after_s(TIME_SCALE)
        assert max(math.hypot(n.north - killed_at.north, n.east - killed_at.east) for n in after) < sailed_on + 8.5
        assert math.hypot(held.u, held.v) < 0.1
        assert math.hypot(held.north - killed_at.north, held.east - EAST) < sailed_on + 1.6
        sailed = held.north - START_NORTH

        with backend(sim_endpoint, port, tmp_path):
            wait_for(lambda: get("/health"), timeout_s=30, what="the restarted backend")

            def hold_event():
                return [
                    e
                    for e in get("/events?limit=1000") or []
                    if e["source"] == "control" and e["message"] == Mode.HOLD.value and e["t"] > killed_at.t
                ]

            raised_while_down = wait_for(hold_event, timeout_s=30, what="the DP node's hold, said while it was down")
            events_after, audit_after = get("/events?limit=1000"), get("/audit?limit=1000")
            mission = get(f"/missions/{mission_id}")
        history = stored_transitions(tmp_path, mission_id)

    assert {event_key(e) for e in events_before} <= {event_key(e) for e in events_after}
    assert len(raised_while_down) == 1 and raised_while_down[0]["boot"] is not None
    assert len({event_key(e) for e in events_after}) == len(events_after)  # each once
    assert {a["id"] for a in audit_before} <= {a["id"] for a in audit_after}
    assert transitions_before == history[: len(transitions_before)] and len(history) == len(transitions_before) + 1
    assert mission["state"] == "Failed" and mission["error"] == INTERRUPTED
    assert history[-1][1] == "Failed" and mission["history"][-1]["state"] == "Failed"
    kept = mission["metrics"]["distance_m"]
    lag = 2.0 * SAVE_PERIOD_S * TIME_SCALE * 2.0  # two save periods at up to 2 m/s
    print(f"sailed {sailed:.1f} m, {sailing['metrics']['distance_m']:.1f} m seen before the kill, {kept:.1f} m kept")
    assert sailing["metrics"]["distance_m"] - lag < kept <= sailed + 1.0
    recording = tmp_path / "recordings" / f"{mission_id}.mcap"
    with recording.open("rb") as f:
        reader = make_reader(f)
        topics = {channel.topic for _s, channel, _m in reader.iter_messages()}
        assert reader.get_summary().statistics.message_count > 0
    assert {f"ferry/{V}/nav", f"ferry/{V}/reference", f"ferry/{V}/mission", f"foxglove/{V}/tf"} <= topics
    diagnosis = diagnose(recording)  # recovered whole: a file mcap doctor passes
    assert diagnosis.errors == [] and diagnosis.warnings == []
