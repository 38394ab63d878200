"""Paper D's hybrid collision avoidance below a nominal transit trajectory: the API a transit phase calls.

    ColavPlanner(cfg, water).step(now, own_eta, own_nu, nominal, targets) -> ColavResult

Call it at any rate (the DP's 10 Hz is fine): each call classifies every target (Paper D §4.2) and
runs the short-term layer when its period is due, the mid-level MPC when its period is due or a
situation changed, and returns the trajectory to track from `now` on, with each target's situation.
The nominal is the transit planner's trajectory (the high level of Paper D §3); only its positions
matter (relative tracking, Paper B eq. 13), so its clock may differ from `now`'s. With no target and
the vessel back on the nominal, the nominal itself comes back, delayed by the time the encounters
cost. Pure: no I/O, no clock of its own; not thread-safe (one planner per vessel and thread).

A transit phase, at its 10 Hz:

    result = colav.step(now, eta, nu, transit_trajectory, tuple(TargetTrack.of(t) for t in traffic.targets))
    setpoint = result.trajectory.sample(now)       # the DP controller's reference
    result.situations                              # each target's COLREGs state, for the console
    result.lag_s                                   # how far behind the nominal the vessel is (time lost)
    result.clear                                   # every target safe and the vessel back on the nominal:
                                                   # track the nominal directly again, lag_s later
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from planners.colav.config import ColavConfig
from planners.colav.midlevel import MidLevelMPC
from planners.colav.reference import closest_time, relative_reference, translation
from planners.colav.short_term import ShortTermLayer, Start
from planners.colav.situation import SituationTracker, course_over_ground
from planners.colav.types import ColavResult, Situation, TargetSituation, TargetTrack
from planners.types import PlanStatus, Trajectory
from vessel.angles import wrap_angle


class ColavPlanner:
    def __init__(self, cfg: ColavConfig = ColavConfig(), water: Polygon | MultiPolygon | None = None):
        """water: where the vessel may go (HarbourMap.water), for both layers; None: open water."""
        self.cfg = cfg
        self.tracker = SituationTracker(cfg.classifier)
        self.mid = MidLevelMPC(cfg.mid, water)
        self.short = ShortTermLayer(cfg.short, cfg.safety_radius_m, water)
        self.trajectory: Trajectory | None = None
        self.situations: tuple[TargetSituation, ...] = ()
        self._short_at = -math.inf
        self._mid_at = -math.inf
        self._match = -math.inf  # t_b of the last call: the nominal's time nearest the vessel
        self._clock_origin: tuple[float, float] | None = None  # (now, t_b) at the first call, for the lag

    def step(self, now: float, own_eta, own_nu, nominal: Trajectory, targets: tuple[TargetTrack, ...]) -> ColavResult:
        eta, nu = np.asarray(own_eta, float), np.asarray(own_nu, float)
        self._match = closest_time(nominal, eta[:2], after=self._match)
        if self._clock_origin is None:
            self._clock_origin = (now, self._match)
        lag = (now - self._clock_origin[0]) - (self._match - self._clock_origin[1])
        on = self._on(nominal, eta)
        if now < self._short_at + self.cfg.short.period_s and self.trajectory is not None:
            return ColavResult(PlanStatus.EXACT, self.trajectory, self.situations, lag_s=lag, clear=self._clear(on))
        self._short_at = now
        previous = self.situations
        self.situations = self.tracker.update(eta, nu, targets)
        past_end = self._ended(nominal) and self._clear(True)
        if (not targets or past_end) and on:
            self.trajectory = _shifted(nominal, now - self._match)
            return ColavResult(PlanStatus.EXACT, self.trajectory, self.situations, lag_s=lag, clear=True)
        mid, times = None, {}
        changed = [s.situation for s in previous] != [s.situation for s in self.situations]
        if not past_end and (
            self.mid.trajectory is None
            or changed
            or now >= self._mid_at + self.cfg.mid.replan_steps * self.cfg.mid.step_s
        ):
            self._mid_at = now
            reference = relative_reference(nominal, self._match, self.mid.offsets[1:])
            mid = self.mid.plan(now, eta, nu, reference, self.situations, targets)
            times.update(mid.solve_times)
        plan = self.mid.trajectory if self.mid.trajectory is not None else _shifted(nominal, now - self._match)
        if past_end:
            plan = translation(now, eta, nominal.eta[-1], *self.cfg.leg_end)
        choice = self.short.choose(now, eta, self._start(now, eta, nu), plan, targets, self.situations)
        self.trajectory = choice.trajectory
        status = PlanStatus.EXACT if choice.clearance >= self.cfg.safety_radius_m else PlanStatus.APPROXIMATE
        return ColavResult(status, self.trajectory, self.situations, mid, lag, times, self._clear(on))

    def _start(self, now: float, eta: np.ndarray, nu: np.ndarray) -> Start:
        """The reference's course and speed now, or the vessel's own before there is one; the course
        unwrapped next to the vessel's heading so the branches turn the short way."""
        if self.trajectory is None:
            return Start(course_over_ground(eta, nu, self.cfg.classifier.eps_speed), float(np.hypot(nu[0], nu[1])))
        point = self.trajectory.sample(now)
        course = eta[2] + wrap_angle(point.eta[2] - eta[2])
        return Start(float(course), float(np.hypot(point.nu[0], point.nu[1])))

    def _clear(self, on_nominal: bool) -> bool:
        return on_nominal and all(s.situation is Situation.SAFE for s in self.situations)

    def _ended(self, nominal: Trajectory) -> bool:
        """The nominal's point nearest the vessel is within a mid-level step of its end: the leg is over
        for the vessel. Once every target is safe, it moves straight to the leg's end pose (`translation`,
        under the short-term layer's checks of water and targets), and within the rejoin tolerance of it
        the encounter is over. The mid-level does not bring it there: from rest, facing away from its
        reference, its NLP ran to its iteration limit at every solve, even with no target and no land
        (tests.utils.colav's LEG_ENDS, issue 21)."""
        return self._match >= nominal.t[-1] - self.cfg.mid.step_s

    def _on(self, nominal: Trajectory, eta: np.ndarray) -> bool:
        return float(np.hypot(*(nominal.sample(self._match).eta[:2] - eta[:2]))) <= self.cfg.rejoin_tolerance_m


def _shifted(trajectory: Trajectory, dt: float) -> Trajectory:
    """The same trajectory dt seconds later on the clock."""
    return Trajectory(trajectory.t + dt, trajectory.eta, trajectory.nu, trajectory.nu_dot, trajectory.tau)
