"""Many crossings in a row, with wind, traffic and faults (issue 19's soak): at Ravnkloa and Brattøra,
seeded, each crossing between two random berths of the map at time scale 'max' (simulator with its
lidar, observer, DP node and runner in one process, tests/utils/harness.py), in a random wind up to
the vessel's limit (rising from calm while the vessel waits at its berth), half of them with a
target vessel crossing the harbour, and half with a random fault of sim.faults starting while the
vessel is under way. The backend's own persistence (its database, the mission archive and the alarms
fed by the monitors) keeps what happens, as `make run`'s does.

Prints one line per crossing, then the counts of finished, held-and-resumed (finished after a Hold),
stopped (a minimum-risk stop) and failed with each reason; contacts with land or with the target
(must be 0); the detection latency p50/p95/max per fault kind (first monitor raised after the fault's
start, sim s); and the missions, transitions and alarms in the database against those run (must
match: nothing lost).

    python -m bench.soak [--crossings 50] [--seed 0] [--only N [N ...]] [--real-planners]

The stand-in planners (tests/utils/planners.py) by default, so that fifty crossings take minutes:
the soak is of the crossing machine, its monitors and responses and the vessel side, not of the
planners' speed (bench.transit_legs, bench.docking_starts measure those).
"""

from __future__ import annotations

import argparse
import math
import tempfile
import time
from collections import Counter, defaultdict
from dataclasses import dataclass
from pathlib import Path

import numpy as np
from shapely.geometry import LineString, Point, Polygon

from backend import alarm_sources
from backend.alarms import Alarms
from backend.archive import MissionArchive
from backend.db import Database, alarms, database_url, missions, transitions
from bus.messages import AddFault, AddTarget, RemoveFault, RemoveTarget, ResetVessel, SetWind, SimReply, SimRequest
from bus.session import Bus
from maps import load_map
from maps.harbour import HarbourMap
from missions.config import WIND_LIMIT_M_S
from missions.mission import Mission
from missions.planning import default_planners
from sim.lidar import LidarConfig
from tests.utils.harness import Harness, V
from tests.utils.network import loopback_endpoint, peer_config
from tests.utils.planners import fake_planners
from vessel.footprint import footprint_ned

MAPS = ("ravnkloa", "brattora")
FAULT_SHARE = TRAFFIC_SHARE = 0.5
FAULTS = {
    "gnss_loss": {},
    "gnss_degraded": {"sigma_m": 3.0},
    "gnss_jump": {"north_m": 6.0, "east_m": -4.0},
    "heading_loss": {},
    "nav_dropout": {},
    "thruster_loss": {"pod": 0},
    "azimuth_stuck": {"pod": 1},
    "thrust_reduced": {"pod": 1, "factor": 0.3},
    "lidar_silence": {},
}
"""Each kind's fields; the pod kinds' pod and factor as the tests', the rest at a size that matters."""
FAULT_START_S = (20.0, 150.0)  # sim s after the start: under way, in whichever phase
FAULT_DURATION_S = (5.0, 30.0)
SETTLE_S = 30.0  # at the berth before each start, as a ferry waits for its passengers
WIND_RAMP_S, WIND_RAMP_STEPS = 10.0, 10
"""The crossing's wind rises from calm over this after the vessel is put at its berth: a reset puts
it there at rest with its pods fore and aft, and a wind switched on at once (or turned from the last
crossing's) would push it the half metre onto its quay before the pods had turned to meet it."""
GUST_STD_M_S = 0.5
CROSSING_LIMIT_S = 1200.0
TARGET_SPEED_M_S = (1.0, 3.0)
TARGET_LENGTH_M = 8.0
TARGET_WATER_M = 15.0


@dataclass(frozen=True)
class Contact:
    """The first instant the true hull touched land: the phase then, the speed, how far from the berth
    the crossing was going to (the last leg's goal)."""

    phase: str
    speed_m_s: float
    berth_m: float

    def __str__(self) -> str:
        return f"touched in {self.phase} at {self.speed_m_s:.2f} m/s, {self.berth_m:.1f} m from the berth"


@dataclass
class Crossing:
    number: int
    map: str
    route: str
    wind_m_s: float
    wind_from: float  # rad
    fault: str | None
    fault_t: float | None
    traffic: bool
    mission: Mission | None = None
    refused: str | None = None
    detected_s: float | None = None
    land_clearance_m: float = math.inf
    contact: Contact | None = None  # where the hull first touched land, if it did
    target_clearance_m: float = math.inf
    wall_s: float = 0.0

    @property
    def outcome(self) -> str:
        if self.refused is not None:
            return "refused"
        assert self.mission is not None
        if self.mission.state == "Finished":
            return "held and resumed" if any(e.state == "Hold" for e in self.mission.history) else "finished"
        if self.mission.state == "Failed" and self.mission.error and "minimum-risk stop" in self.mission.error:
            return "stopped (minimum risk)"
        return f"{self.mission.state}: {self.mission.error}"


class Backend:
    """The backend's persistence around a harness's runner: database, mission archive, alarms."""

    def __init__(self, harness: Harness, data_dir: Path):
        self.db = Database(database_url(data_dir, None))
        self.archive = MissionArchive(self.db, harness.bus, harness.runner, [V], data_dir)
        self.alarms = Alarms(self.db, lambda _vessel: harness.sim.t)
        alarm_sources.watch_monitors(self.alarms, harness.runner)
        alarm_sources.watch_missions(self.alarms, harness.runner, self.archive.interrupted)
        self.raised: set[int] = set()  # the ids of the alarms made
        self.transitions: Counter[str] = Counter()  # by mission, each one the archive is handed
        self.alarms.listeners.append(lambda alarm: self.raised.add(alarm.id))
        harness.runner.on_transition.append(lambda m: self.transitions.update([m.id]))

    def close(self) -> None:
        self.archive.close()
        self.db.close()


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(description=(__doc__ or "").split("\n\n")[0])
    parser.add_argument("--crossings", type=int, default=50)
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--only", type=int, nargs="+", metavar="N", help="sail only these crossings (numbered from 1)")
    parser.add_argument("--real-planners", action="store_true")
    args = parser.parse_args(argv)
    done: list[Crossing] = []
    lost: list[str] = []
    first = 1
    for k, name in enumerate(MAPS):
        count = args.crossings // len(MAPS) + (k < args.crossings % len(MAPS))
        numbers = [n for n in range(first, first + count) if args.only is None or n in args.only]
        first += count
        if numbers:
            crossings, missing = soak(load_map(name), numbers, args.seed, args.real_planners)
            done += crossings
            lost += missing
    report(done, lost)


def soak(harbour: HarbourMap, numbers: list[int], seed: int, real: bool) -> tuple[list[Crossing], list[str]]:
    """Crossing n draws from its own generator, (seed, n), so that any one of them sails again alike
    on its own (--only n) as far as the lockstep makes it so."""
    berths = list(harbour.berths.values())
    planners = default_planners(harbour) if real else fake_planners(harbour, replanned=True)
    bus = Bus(peer_config(listen=loopback_endpoint()))
    harness = Harness(bus, harbour, planners, berths[0].eta, lidar=LidarConfig())
    crossings: list[Crossing] = []
    with tempfile.TemporaryDirectory() as data_dir:
        backend = Backend(harness, Path(data_dir))
        try:
            for n in numbers:
                rng = np.random.default_rng((seed, n))
                start, goal = rng.choice(len(berths), 2, replace=False)
                crossing = Crossing(
                    n,
                    harbour.id,
                    f"{berths[start].id} -> {berths[goal].id}",
                    float(rng.uniform(0.0, WIND_LIMIT_M_S)),
                    float(rng.uniform(-math.pi, math.pi)),
                    str(rng.choice(list(FAULTS))) if rng.random() < FAULT_SHARE else None,
                    None,
                    bool(rng.random() < TRAFFIC_SHARE),
                )
                sail(harness, harbour, crossing, berths[start].eta, berths[goal].id, rng, f"{harbour.id}{n}")
                crossings.append(crossing)
                print(line(crossing), flush=True)
            missing = lost_records(backend, crossings)
        finally:
            backend.close()
            harness.close()
            bus.close()
    return crossings, missing


def sail(harness: Harness, harbour: HarbourMap, crossing: Crossing, start, goal: str, rng, target_id: str) -> None:
    wall = time.monotonic()
    from_angle = crossing.wind_from
    submit(harness, SetWind(speed=0.0, from_angle=from_angle))
    submit(harness, ResetVessel(vessel=V, north=start[0], east=start[1], psi=start[2]))
    for k in range(1, WIND_RAMP_STEPS + 1):
        wind = SetWind(speed=crossing.wind_m_s * k / WIND_RAMP_STEPS, from_angle=from_angle, gust_std=GUST_STD_M_S)
        submit(harness, wind)
        harness.run_for(WIND_RAMP_S / WIND_RAMP_STEPS)
    harness.run_for(SETTLE_S)
    mission = harness.runner.create_to_berth(V, goal)
    crossing.mission = mission
    refusal = harness.runner.start(mission.id)
    if refusal is not None:
        crossing.refused = refusal.reason
        return
    started_t = harness.sim.t
    if crossing.traffic:
        add_target(harness, harbour, rng, target_id)
    fault_id = None
    if crossing.fault is not None:
        crossing.fault_t = started_t + float(rng.uniform(*FAULT_START_S))
        fault = AddFault(
            vessel=V,
            kind=crossing.fault,
            params=FAULTS[crossing.fault],
            start_t=crossing.fault_t,
            duration_s=float(rng.uniform(*FAULT_DURATION_S)),
        )
        fault_id = submit(harness, fault).fault_id
    said = []
    harness.runner.on_monitor.append(lambda _vessel, condition: said.append(condition))
    harness.run_until(lambda: mission.terminal, limit_s=CROSSING_LIMIT_S)
    if not mission.terminal:
        harness.runner.abort(mission.id)
    if fault_id is not None:  # one that outlasts its crossing must not act on the next (gone already: no matter)
        harness.sim.submit(SimRequest(request=RemoveFault(id=fault_id)))
    harness.runner.on_monitor.pop()
    if crossing.fault_t is not None:
        crossing.detected_s = next((c.t - crossing.fault_t for c in said if c.raised and c.t >= crossing.fault_t), None)
    crossing.land_clearance_m = harness.min_clearance_m(since_t=started_t)
    if crossing.land_clearance_m <= 0.0:  # only then is there a first contact to look for
        crossing.contact = first_contact(harness, harbour, mission, started_t)
    crossing.target_clearance_m = target_clearance(harness, started_t)
    if crossing.traffic:
        submit(harness, RemoveTarget(id=target_id))
    crossing.wall_s = time.monotonic() - wall


def add_target(harness: Harness, harbour: HarbourMap, rng: np.random.Generator, target_id: str) -> None:
    """A target sailing back and forth between two random points of open water, its track TARGET_WATER_M
    clear of land (a boat keeps off the quays the ferry berths at)."""
    open_water = harbour.water.buffer(-TARGET_WATER_M)
    n_min, e_min, n_max, e_max = open_water.bounds  # NED: x north, y east
    while True:
        a, b = ((float(rng.uniform(n_min, n_max)), float(rng.uniform(e_min, e_max))) for _ in range(2))
        if math.dist(a, b) > 2 * TARGET_WATER_M and open_water.contains(LineString([a, b])):
            break
    submit(
        harness,
        AddTarget(
            id=target_id,
            north=a[0],
            east=a[1],
            course=math.atan2(b[1] - a[1], b[0] - a[0]),
            speed=float(rng.uniform(*TARGET_SPEED_M_S)),
            length=TARGET_LENGTH_M,
            waypoints=(b, a, b, a),
        ),
    )


def first_contact(harness: Harness, harbour: HarbourMap, mission: Mission, since_t: float) -> Contact | None:
    """Where the true hull first touched land since since_t; None if it never did."""
    touched = next(
        (
            n
            for n in harness.truth
            if n.t >= since_t and harbour.land.intersects(Polygon(footprint_ned(n.north, n.east, n.psi)))
        ),
        None,
    )
    if touched is None:
        return None
    phase = next(
        (
            e.state
            for e in mission.history
            if e.entered_t <= touched.t
            and (e.left_t or math.inf) > touched.t
            and e.state != "Hold"
            and not e.state.startswith("Plan")
        ),
        "?",
    )
    berth = mission.legs[-1].goal
    speed, berth_m = math.hypot(touched.u, touched.v), math.hypot(touched.north - berth[0], touched.east - berth[1])
    return Contact(phase, speed, berth_m)


def target_clearance(harness: Harness, since_t: float) -> float:
    """Hull to target hull over the crossing (the target a TARGET_LENGTH_M circle at its true position)."""
    distances = [
        Polygon(footprint_ned(own.north, own.east, own.psi)).distance(Point(north, east)) - TARGET_LENGTH_M / 2
        for own, (_, positions) in zip(harness.truth[-len(harness.traffic) :], harness.traffic, strict=True)
        if own.t >= since_t
        for north, east in positions
    ]
    return min(distances, default=math.inf)


def submit(harness: Harness, request) -> SimReply:
    reply = harness.sim.submit(SimRequest(request=request))
    if not reply.ok:
        raise RuntimeError(f"The simulator refused {request.op}: {reply.error}")
    return reply


def lost_records(backend: Backend, crossings: list[Crossing]) -> list[str]:
    """What the database does not have of what ran: missions, their transitions, the alarms made."""
    run = {c.mission.id for c in crossings if c.mission is not None}
    kept = {row["id"] for row in backend.db.rows(missions, limit=10_000)}
    missing = [f"mission {m}" for m in sorted(run - kept)]
    for mission_id, count in backend.transitions.items():
        rows = len(backend.db.rows(transitions, limit=10_000, mission_id=mission_id))
        if rows != count:
            missing.append(f"mission {mission_id}: {rows} of {count} transitions")
    stored = {row["id"] for row in backend.db.rows(alarms, limit=10_000)}
    missing += [f"alarm {a}" for a in sorted(backend.raised - stored)]
    return missing


def line(c: Crossing) -> str:
    started_t = (c.mission.started_t if c.mission is not None else None) or 0.0
    fault = "no fault" if c.fault is None else f"{c.fault} at {(c.fault_t or 0.0) - started_t:.0f} s"
    detected = "" if c.detected_s is None else f", seen {c.detected_s:.2f} s"
    return (
        f"{c.number:3d} {c.map:9s} {c.route:36s} wind {c.wind_m_s:4.1f} m/s from {math.degrees(c.wind_from):4.0f}° "
        f"{'traffic' if c.traffic else '       '} "
        f"{fault}{detected}: {c.outcome}; clearance land {c.land_clearance_m:.2f} m"
        f"{f' ({c.contact})' if c.contact else ''}, target {c.target_clearance_m:.1f} m; {c.wall_s:.0f} s wall"
    )


def report(crossings: list[Crossing], lost: list[str]) -> None:
    print(f"\n{len(crossings)} crossings:")
    for outcome, count in Counter(c.outcome for c in crossings).most_common():
        print(f"  {count:3d}  {outcome}")
    land = sum(c.land_clearance_m <= 0.0 for c in crossings)
    vessels = sum(c.target_clearance_m <= 0.0 for c in crossings)
    print(f"contacts: land {land}, vessels {vessels} (must be 0)")
    phases = Counter(c.contact.phase for c in crossings if c.contact is not None)
    if phases:
        print("  land contacts by phase: " + ", ".join(f"{phase} {n}" for phase, n in phases.most_common()))
    latency: dict[str, list[float]] = defaultdict(list)
    unseen: Counter[str] = Counter()
    for c in crossings:
        if c.fault is not None and c.refused is None:
            if c.detected_s is None:
                unseen[c.fault] += 1
            else:
                latency[c.fault].append(c.detected_s)
    print("detection latency, sim s (first monitor raised after the fault's start):")
    for kind in FAULTS:
        seen = latency.get(kind, [])
        figures = (
            f"p50 {np.percentile(seen, 50):.2f}  p95 {np.percentile(seen, 95):.2f}  max {max(seen):.2f}"
            if seen
            else "-"
        )
        print(f"  {kind:15s} n={len(seen):2d}  {figures}" + (f"  (not seen in {unseen[kind]})" if unseen[kind] else ""))
    print("database against the run: " + ("nothing lost" if not lost else f"LOST {', '.join(lost)}"))


if __name__ == "__main__":
    main()
