"""Encounters at ferry scale in closed loop: ColavPlanner over the DP controller, allocation and the
simulator plant at 10 Hz, against sim.traffic targets (which never give way unless scripted to).

    Scenario(name, targets, duration_s, place, length_m)   own ship from [0, 0] northwards at NOMINAL_SPEED
    Placement(map_id, origin, course)            where the scenario's frame lies in a harbour map
    on_collision_course(tid, t_e, relative_course_deg, speed, offset_m, turn) -> Target
    SUITE                                        the parametric suite of issue 10, in open water
    MULTI                                        two- and three-target encounters after Imazu (issue 21)
    HARBOUR_SUITE                                SUITE and MULTI in Brattøra and Ravnkloa (issue 21)
    ENCOUNTER_SET                                MULTI in open water and HARBOUR_SUITE (issue 21 item 5)
    LEG_ENDS                                     encounters still running when the nominal ends (issue 21)
    run(scenario) -> Run                         tracks, situations, solve times, time lost, land clearances

A placed scenario runs in the map's frame, its planner given the map's water; the Run is given back in
the scenario's frame, so the evaluator reads it as an open-water one, with its least clearances to land
(the centre's and the hull's).

The targets follow Paper D's encounter template (reference §5.3): placed so that, at constant
velocity, they would meet the nominal trajectory at t_e, optionally offset sideways; a scripted
"COLREGs-compliant" target turns by a waypoint route.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, replace

import numpy as np
import shapely

from control.allocation import allocate
from control.config import LOOP_PERIOD_S
from control.dp import DPController
from maps import load_map
from planners.colav import ColavConfig, ColavPlanner, Situation, TargetTrack
from planners.colav.reference import kinematic_trajectory
from planners.types import Trajectory
from sim.plant import Plant, SimState, ThrusterCmd
from sim.traffic import Target, advance
from vessel.footprint import footprint_ned

NOMINAL_SPEED = 1.5
"""m/s, milliAmpere's transit speed (planners/transit config u_nom)."""
PLANT_STEPS = 2
LEAD_S = 200.0
"""The nominal runs on this long past a scenario's end, so the reference never runs out."""
RUN_ON_S = 60.0
"""Choice: how long a run goes on past its scenario's duration while an encounter is not over yet (a
slow vessel overtaken takes a while to leave astern)."""


STOPPING = 0.2
"""m/s², how a nominal with an end slows to rest at it (the transit plan's planned acceleration)."""


@dataclass(frozen=True)
class Placement:
    """The scenario's frame in a harbour map: its origin (north, east) and the direction (rad) of its north."""

    map_id: str
    origin: tuple[float, float]
    course: float

    def rotation(self) -> np.ndarray:
        c, s = math.cos(self.course), math.sin(self.course)
        return np.array([[c, -s], [s, c]])

    def to_map(self, p: np.ndarray) -> np.ndarray:
        return np.asarray(self.origin) + np.asarray(p, float) @ self.rotation().T

    def from_map(self, p: np.ndarray) -> np.ndarray:
        return (np.asarray(p, float) - np.asarray(self.origin)) @ self.rotation()

    def target(self, t: Target) -> Target:
        north, east = self.to_map(np.array([t.north, t.east]))
        waypoints = tuple(tuple(float(x) for x in self.to_map(np.array(w))) for w in t.waypoints)
        return replace(t, north=float(north), east=float(east), course=t.course + self.course, waypoints=waypoints)


@dataclass(frozen=True)
class Scenario:
    name: str
    targets: tuple[Target, ...]
    duration_s: float
    place: Placement | None = None  # None: open water
    length_m: float | None = None
    """Where the nominal ends, at rest after slowing at STOPPING (a leg's end); None: it runs on."""

    def nominal(self) -> Trajectory:
        t = np.arange(0.0, self.duration_s + LEAD_S, 1.0)
        zero = np.zeros_like(t)
        u = zero + NOMINAL_SPEED
        if self.length_m is not None:
            braking_m = NOMINAL_SPEED**2 / (2 * STOPPING)
            brake_t = (self.length_m - braking_m) / NOMINAL_SPEED
            t = np.append(t[t < brake_t + NOMINAL_SPEED / STOPPING], brake_t + NOMINAL_SPEED / STOPPING)
            zero = np.zeros_like(t)  # a transit plan ends where it comes to rest
            u = np.clip(NOMINAL_SPEED - STOPPING * (t - brake_t), 0.0, NOMINAL_SPEED)
        north = np.concatenate([[0.0], np.cumsum(0.5 * (u[1:] + u[:-1]) * np.diff(t))])  # exact for u piecewise linear
        return kinematic_trajectory(t, north, zero, zero, u, zero)


def on_collision_course(
    tid: str,
    t_e: float,
    relative_course_deg: float,
    speed: float,
    offset_m: float = 0.0,
    turn: tuple[float, float] | None = None,
    length: float = 10.0,
) -> Target:
    """A target that would be offset_m to starboard of the nominal position at t_e (Paper D's template,
    reference §5.3), coming on course (own course + relative_course_deg). turn = (t, Δχ deg): at t it
    turns by Δχ (starboard positive) and holds the new course."""
    course = math.radians(relative_course_deg)
    meet = np.array([NOMINAL_SPEED * t_e, offset_m])
    start = meet - speed * t_e * np.array([math.cos(course), math.sin(course)])
    waypoints = ()
    if turn is not None:
        t_turn, change = turn
        corner = start + speed * t_turn * np.array([math.cos(course), math.sin(course)])
        new = course + math.radians(change)
        waypoints = (tuple(corner), tuple(corner + 1e4 * np.array([math.cos(new), math.sin(new)])))
    return Target(tid, float(start[0]), float(start[1]), course, speed, length, waypoints)


SUITE = (
    Scenario("head-on", (on_collision_course("ho", 60.0, 180.0, 1.5, offset_m=1.0),), 120.0),
    Scenario("head-on, target 3 m to port", (on_collision_course("ho", 60.0, 180.0, 1.5, offset_m=-3.0),), 120.0),
    Scenario("crossing from starboard (give way)", (on_collision_course("gw", 60.0, -90.0, 1.5),), 120.0),
    Scenario(
        "crossing from fine on the starboard bow (give way)", (on_collision_course("gw", 60.0, -135.0, 1.2),), 120.0
    ),
    Scenario("crossing from port (stand on)", (on_collision_course("so", 60.0, 90.0, 1.5),), 110.0),
    Scenario("overtaking", (on_collision_course("ot", 70.0, 0.0, 0.5, offset_m=1.0),), 130.0),
    Scenario("being overtaken", (on_collision_course("otn", 60.0, 0.0, 2.5),), 100.0),
    Scenario(
        "Imazu-style head-on + crossing from starboard",
        (on_collision_course("ho", 60.0, 180.0, 1.5), on_collision_course("gw", 70.0, -80.0, 1.5)),
        130.0,
    ),
    Scenario(
        "Imazu-style head-on + give way + stand on (Paper D S2)",
        (
            on_collision_course("ho", 60.0, 180.0, 1.5, turn=(25.0, 35.0)),
            on_collision_course("gw", 60.0, -90.0, 1.5, turn=(25.0, 35.0)),
            on_collision_course("so", 60.0, 90.0, 1.5, turn=(25.0, 35.0)),
        ),
        130.0,
    ),
)

MULTI = (
    Scenario("crossing from the port bow at 45 deg (stand on)", (on_collision_course("so", 60.0, 135.0, 1.5),), 110.0),
    Scenario(
        "head-on + crossing from port",
        (on_collision_course("ho", 60.0, 180.0, 1.5), on_collision_course("so", 70.0, 90.0, 1.5)),
        140.0,
    ),
    Scenario(
        "head-on + overtaking a slow vessel",
        (on_collision_course("ho", 75.0, 180.0, 1.5), on_collision_course("ot", 60.0, 0.0, 0.5, offset_m=1.0)),
        140.0,
    ),
    Scenario(
        "overtaking at 0.7x our speed, 17 deg off our course",
        (on_collision_course("ot", 70.0, 17.0, 1.05, offset_m=1.0),),
        140.0,
    ),
    Scenario(
        "three: head-on and two crossing from port, fine on the bow",
        (
            on_collision_course("ho", 60.0, 180.0, 1.5),
            on_collision_course("so1", 65.0, 150.0, 1.5),
            on_collision_course("so2", 75.0, 120.0, 1.5),
        ),
        140.0,
    ),
    Scenario(
        "three: a slow vessel ahead and two crossing from port",
        (
            on_collision_course("ot", 70.0, 0.0, 0.5, offset_m=1.0),
            on_collision_course("so1", 60.0, 90.0, 1.5),
            on_collision_course("so2", 75.0, 120.0, 1.5),
        ),
        140.0,
    ),
    Scenario(
        "three: from both bows and astern",
        (
            on_collision_course("gw", 60.0, -90.0, 1.5),
            on_collision_course("so", 70.0, 90.0, 1.5),
            on_collision_course("otn", 80.0, 0.0, 2.5),
        ),
        140.0,
    ),
    Scenario(
        "two slow boats crossing, from starboard and from port",
        (on_collision_course("gw", 60.0, -90.0, 0.3), on_collision_course("so", 70.0, 90.0, 0.3)),
        140.0,
    ),
    Scenario(
        "three: head-on, overtaking a slow vessel, and a slow boat crossing from port",
        (
            on_collision_course("ho", 75.0, 180.0, 1.5),
            on_collision_course("ot", 60.0, 0.0, 0.5, offset_m=1.0),
            on_collision_course("so", 70.0, 90.0, 0.3),
        ),
        140.0,
    ),
)
"""Issue 21 item 5: multi-vessel encounters after Imazu's cases, scaled to the ferry (the targets at its
speed unless said), with the geometries its report found too close: from the port bow at 45 deg, three
targets fine on the bow, a slow vessel ahead among crossers, and a 17 deg overtaking; and slow boats
crossing, as they can in a 100 m canal."""

PLACES = (
    Placement("brattora", (74.5, -94.0), math.radians(-124.3)),  # out along the long reach, the breakwater to port
    Placement("brattora", (-128.4, -391.4), math.radians(55.7)),  # in along it, the breakwater to starboard
    Placement("ravnkloa", (-25.0, -200.0), math.pi / 2),  # east along the canal, its bank 25 m to starboard
)
"""Choice: stretches of the harbour maps long enough for an encounter, with land to one side."""


def afloat(scenario: Scenario) -> bool:
    """Every target of the placed scenario sails in its map's water for the scenario's whole duration."""
    assert scenario.place is not None
    water = load_map(scenario.place.map_id).water
    for target in (scenario.place.target(t) for t in scenario.targets):
        for _ in range(int(scenario.duration_s)):
            if not shapely.contains_xy(water, target.north, target.east):
                return False
            target = advance(target, 1.0)
    return True


HARBOUR_SUITE = tuple(
    placed
    for place in PLACES
    for scenario in (*SUITE, *MULTI)
    if afloat(
        placed := replace(
            scenario, name=f"{place.map_id} {math.degrees(place.course):.0f} deg: {scenario.name}", place=place
        )
    )
)
"""SUITE and MULTI in each of PLACES, where their targets keep to water (a target crossing a 100 m canal
from land is none)."""

ENCOUNTER_SET = (*MULTI, *HARBOUR_SUITE)
"""Issue 21 item 5's set: the multi-vessel encounters in open water, and everything in the harbours."""


LEG_ENDS = (
    Scenario(
        "leg's end across Ravnkloa, crossing from starboard (give way)",
        (on_collision_course("gw", 65.0, -90.0, 1.0),),
        150.0,
        Placement("ravnkloa", (-40.0, 0.0), 0.0),
        80.0,
    ),
    Scenario(
        "leg's end across Ravnkloa, crossing from port (stand on)",
        (on_collision_course("so", 65.0, 90.0, 1.0),),
        150.0,
        Placement("ravnkloa", (-40.0, 0.0), 0.0),
        80.0,
    ),
)
"""Issue 21: encounters still running when the nominal has ended at rest, berth to berth across the canal."""


@dataclass(frozen=True)
class Run:
    scenario: Scenario
    t: np.ndarray  # (n,) s
    eta: np.ndarray  # (n, 3) own pose
    nu: np.ndarray  # (n, 3) own body velocity
    targets: dict[str, np.ndarray]  # id -> (n, 3): north, east, course
    situations: dict[str, list[Situation]]  # id -> per sample
    mid_solve_s: list[float]  # wall s per mid-level iteration (all its homotopy steps)
    mid_cpu_s: list[float]  # CPU s of the same
    mid_failures: int  # mid-level iterations that kept the previous plan
    mid_solved: list[bool]  # per mid-level iteration: it converged (a plan), or failed and kept the last one
    time_lost_s: float
    land_clearance_m: float  # the own ship's least centre distance to land or the map's boundary; inf in open water
    hull_clearance_m: float  # the hull's least distance to land or the map's boundary (0: touching); inf in open water
    clear: bool  # at the end the encounters are over and the vessel tracks its nominal again


def run(scenario: Scenario, cfg: ColavConfig = ColavConfig()) -> Run:
    place = scenario.place
    water = None if place is None else load_map(place.map_id).water
    plant, controller, planner, allocation = Plant(), DPController(), ColavPlanner(cfg, water), None
    nominal = scenario.nominal()
    start = np.zeros(3)
    if place is not None:
        north, east = place.to_map(nominal.eta[:, :2]).T
        nominal = kinematic_trajectory(
            nominal.t, north, east, nominal.eta[:, 2] + place.course, *nominal.nu[:, [0, 2]].T
        )
        start = nominal.eta[0]
    state = SimState(eta=start, nu=np.array([NOMINAL_SPEED, 0.0, 0.0]))
    traffic = list(scenario.targets) if place is None else [place.target(t) for t in scenario.targets]
    ts, etas, nus, solves, cpu, failures, solved = [], [], [], [], [], 0, []
    tracks = {t.id: [] for t in traffic}
    situations = {t.id: [] for t in traffic}
    result = None
    steps, most = (int(round(d / LOOP_PERIOD_S)) + 1 for d in (scenario.duration_s, scenario.duration_s + RUN_ON_S))
    for k in range(most):
        if k >= steps and result is not None and result.clear:
            break
        now = k * LOOP_PERIOD_S
        result = planner.step(now, state.eta, state.nu, nominal, tuple(TargetTrack.of(t) for t in traffic))
        if result.mid is not None:
            solves.append(result.mid.solve_times["mid_s"])
            cpu.append(result.mid.solve_times["mid_cpu_s"])
            failures += not result.mid
            solved.append(bool(result.mid))
        ts.append(now)
        etas.append(state.eta)
        nus.append(state.nu)
        for target in traffic:
            tracks[target.id].append((target.north, target.east, target.course))
        for s in result.situations:
            situations[s.id].append(s.situation)
        tau = controller.calc_tau_from_tracking_error(state.eta, state.nu, result.trajectory.sample(now))
        allocation = allocate(tau, allocation)
        cmd = ThrusterCmd(force=tuple(allocation.force), azimuth=tuple(allocation.azimuth))
        for _ in range(PLANT_STEPS):
            state = plant.step(state, cmd, (0.0, 0.0), LOOP_PERIOD_S / PLANT_STEPS)
        traffic = [advance(t, LOOP_PERIOD_S) for t in traffic]
    eta = np.array(etas)
    tracks_out = {i: np.array(v) for i, v in tracks.items()}
    clearance = hull_clearance = math.inf
    if place is not None and water is not None:
        clearance = float(np.min(shapely.distance(water.boundary, shapely.points(eta[:, :2]))))
        hulls = shapely.polygons(footprint_ned(*eta.T))
        inside = shapely.contains(water, hulls)
        hull_clearance = float(np.min(np.where(inside, shapely.distance(water.boundary, hulls), 0.0)))
        eta = np.column_stack([place.from_map(eta[:, :2]), eta[:, 2] - place.course])
        tracks_out = {
            i: np.column_stack([place.from_map(v[:, :2]), v[:, 2] - place.course]) for i, v in tracks_out.items()
        }
    return Run(
        scenario,
        np.array(ts),
        eta,
        np.array(nus),
        tracks_out,
        situations,
        solves,
        cpu,
        failures,
        solved,
        result.lag_s,
        clearance,
        hull_clearance,
        result.clear,
    )
