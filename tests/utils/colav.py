"""Encounters at ferry scale in closed loop: ColavPlanner over the DP controller, allocation and the
simulator plant at 10 Hz, against sim.traffic targets (which never give way unless scripted to).

    Scenario(name, targets, duration_s)          own ship from [0, 0] northwards at NOMINAL_SPEED
    on_collision_course(tid, t_e, relative_course_deg, speed, offset_m, turn) -> Target
    SUITE                                        the parametric suite of issue 10
    run(scenario) -> Run                         tracks, situations, solve times, time lost

The targets follow Paper D's encounter template (reference §5.3): placed so that, at constant
velocity, they would meet the nominal trajectory at t_e, optionally offset sideways; a scripted
"COLREGs-compliant" target turns by a waypoint route.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from control.allocation import allocate
from control.config import LOOP_PERIOD_S
from control.dp import DPController
from planners.colav import ColavConfig, ColavPlanner, Situation, TargetTrack
from planners.colav.reference import kinematic_trajectory
from planners.types import Trajectory
from sim.plant import Plant, SimState, ThrusterCmd
from sim.traffic import Target, advance

NOMINAL_SPEED = 1.5
"""m/s, milliAmpere's transit speed (planners/transit config u_nom)."""
PLANT_STEPS = 2
LEAD_S = 200.0
"""The nominal runs on this long past a scenario's end, so the reference never runs out."""


@dataclass(frozen=True)
class Scenario:
    name: str
    targets: tuple[Target, ...]
    duration_s: float

    def nominal(self) -> Trajectory:
        t = np.arange(0.0, self.duration_s + LEAD_S, 1.0)
        zero = np.zeros_like(t)
        return kinematic_trajectory(t, NOMINAL_SPEED * t, zero, zero, zero + NOMINAL_SPEED, zero)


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
    time_lost_s: float


def run(scenario: Scenario, cfg: ColavConfig = ColavConfig()) -> Run:
    plant, controller, planner, allocation = Plant(), DPController(), ColavPlanner(cfg), None
    nominal = scenario.nominal()
    state = SimState(eta=np.zeros(3), nu=np.array([NOMINAL_SPEED, 0.0, 0.0]))
    traffic = list(scenario.targets)
    ts, etas, nus, solves, cpu, failures = [], [], [], [], [], 0
    tracks = {t.id: [] for t in traffic}
    situations = {t.id: [] for t in traffic}
    result = None
    for k in range(int(round(scenario.duration_s / LOOP_PERIOD_S)) + 1):
        now = k * LOOP_PERIOD_S
        result = planner.step(now, state.eta, state.nu, nominal, tuple(TargetTrack.of(t) for t in traffic))
        if result.mid is not None:
            solves.append(result.mid.solve_times["mid_s"])
            cpu.append(result.mid.solve_times["mid_cpu_s"])
            failures += not result.mid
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
    return Run(
        scenario,
        np.array(ts),
        np.array(etas),
        np.array(nus),
        {i: np.array(v) for i, v in tracks.items()},
        situations,
        solves,
        cpu,
        failures,
        result.lag_s,
    )
