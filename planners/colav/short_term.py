"""The short-term layer: a finite-candidate search in the manner of BC-MPC (Paper D §5; Eriksen et al.
2019), which always returns a manoeuvre.

    ShortTermLayer(cfg, safety_radius, water).choose(now, eta, start, mid, targets, situations) -> Choice

The candidates branch from the reference the controller is tracking now (course, speed: §5's
continuity), at the vessel's position: every course change of cfg.course_changes (zero among them)
with every speed of cfg.speed_factors (of the mid-level plan's speed), each turning and changing speed
at a fixed rate and then holding; plus the mid-level plan itself (§5's extra "desired acceleration"
sample). While a duty to act lasts (HO, GW, EM) the course changes count from the course it began
on, and only those of none or at least cfg.min_course_change are branched (Rule 8(b)). Each costs
(eq. 37) alignment with the mid-level plan, intrusion into a COLREGs-shaped domain about each target it
must keep clear of (smaller astern and on the target's port side), a prohibitive but graded cost inside
the safety radius, a transitional cost against changing the last choice, and a cost on port turns while
a crossing or head-on target is about (Rules 14, 15), and in a stand-on emergency one as high as a
collision on port turns (Rule 17(c)) with the same per-rad cost on starboard turns, so that slowing down
comes first. Targets the ownship stands on (SO, overtaken) are left out until they turn into an
emergency: Rule 17.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Polygon

from planners.colav.config import ShortTermConfig
from planners.colav.reference import kinematic_trajectory
from planners.colav.types import Situation, TargetSituation, TargetTrack
from planners.types import Trajectory
from vessel.angles import wrap_angle

PORT_AVERSE = (Situation.HEAD_ON, Situation.GIVE_WAY, Situation.STAND_ON, Situation.EMERGENCY)


def rule_17c(s: TargetSituation) -> bool:
    """COLREGs Rule 17(c): the ownship acts (an emergency) in a crossing with the target on her own
    port side (the geometry a stand-on vessel has), so she shall, if the circumstances of the case
    admit, not alter course to port."""
    return s.situation is Situation.EMERGENCY and s.geometry is Situation.STAND_ON


@dataclass(frozen=True)
class Choice:
    trajectory: Trajectory
    follows_mid: bool  # the mid-level plan won
    course_change: float  # rad, of the winning branch, from the duty's first course in one (0 for the mid-level plan)
    speed: float  # m/s, the branch's final speed
    cost: float
    clearance: float  # m, its least predicted centre distance to a target kept clear of


@dataclass(frozen=True)
class Start:
    """Where the branches begin: the reference's course and speed now (Paper D §5)."""

    course: float
    speed: float


class ShortTermLayer:
    """`water`, if given, is where the vessel may go (e.g. HarbourMap.water); a candidate that leaves
    it, shrunk by cfg.land_margin, costs as much as a collision (the role of BC-MPC's static-obstacle
    grid, Paper D §5): the last line against land, behind the mid-level's sets of water."""

    def __init__(self, cfg: ShortTermConfig, safety_radius: float, water: Polygon | MultiPolygon | None = None):
        self.cfg, self.safety_radius = cfg, safety_radius
        self._water = None if water is None else water.buffer(-cfg.land_margin)
        if self._water is not None:
            shapely.prepare(self._water)
        self.tau = np.arange(0.0, cfg.horizon_s + cfg.sample_s / 2, cfg.sample_s)
        self._previous: tuple[float, float] | None = None  # the last branch's final course and speed
        self._duty_course: float | None = None  # the reference's course when the duty to act began

    def choose(
        self,
        now: float,
        eta,
        start: Start,
        mid: Trajectory,
        targets: tuple[TargetTrack, ...],
        situations: tuple[TargetSituation, ...],
    ) -> Choice:
        cfg, tau = self.cfg, self.tau
        mid_speed = float(np.hypot(*mid.sample(now).nu[:2]))
        base, courses = self._course_branches(start, situations)
        dchi, speeds = np.meshgrid(courses, np.clip(np.array(cfg.speed_factors) * mid_speed, 0.0, cfg.max_speed))
        dchi, speeds = dchi.ravel(), speeds.ravel()
        turn = wrap_angle(base + dchi - start.course)
        chi = start.course + np.sign(turn)[:, None] * np.minimum(cfg.turn_rate * tau, np.abs(turn)[:, None])
        gap = (speeds - start.speed)[:, None]
        U = start.speed + np.sign(gap) * np.minimum(cfg.acceleration * tau, np.abs(gap))
        step = 0.5 * (U[:, 1:] + U[:, :-1]) * cfg.sample_s
        heading = 0.5 * (chi[:, 1:] + chi[:, :-1])
        north = eta[0] + np.concatenate([np.zeros((len(U), 1)), np.cumsum(step * np.cos(heading), axis=1)], axis=1)
        east = eta[1] + np.concatenate([np.zeros((len(U), 1)), np.cumsum(step * np.sin(heading), axis=1)], axis=1)
        planned = np.array([mid.sample(now + t).eta[:2] for t in tau])
        # candidate rows: the mid-level plan first (it wins a tie), then the branches
        paths = np.concatenate([planned[None], np.stack([north, east], axis=2)], axis=0)
        cost = self.cfg.w_align * np.mean(np.linalg.norm(paths - planned[None], axis=2), axis=1)
        avoid, clearance = self._avoidance(now, paths, targets, situations)
        cost += avoid
        if self._water is not None:
            aground = ~shapely.contains_xy(self._water, paths[..., 0], paths[..., 1])
            cost += cfg.w_collision * np.mean(aground, axis=1) + np.where(aground.any(axis=1), cfg.w_collision, 0.0)
        final_course = np.concatenate([[mid.eta[-1, 2]], chi[:, -1]])
        final_speed = np.concatenate([[mid_speed], speeds])
        if self._previous is not None:
            previous_course, previous_speed = self._previous
            transitional = cfg.w_course * np.abs(wrap_angle(final_course - previous_course)) + cfg.w_speed * np.abs(
                final_speed - previous_speed
            )
            transitional[0] = 0.0  # no cost for returning to the plan (§5: "except ... the desired acceleration")
            cost += transitional
        if any(s.situation in PORT_AVERSE for s in situations):
            cost[1:] += cfg.w_port * np.maximum(-dchi, 0.0)
        if any(rule_17c(s) for s in situations):  # no port turn, and slowing down before a starboard turn
            cost[1:] += np.where(dchi < 0.0, cfg.w_rule_17c, cfg.w_port * dchi)
        best = int(np.argmin(cost))
        if best == 0:
            self._previous = None
            return Choice(mid, True, 0.0, mid_speed, float(cost[0]), float(clearance[0]))
        self._previous = (float(final_course[best]), float(final_speed[best]))
        b = best - 1
        trajectory = kinematic_trajectory(now + tau, north[b], east[b], chi[b], U[b], np.gradient(chi[b], tau))
        return Choice(trajectory, False, float(dchi[b]), float(speeds[b]), float(cost[best]), float(clearance[best]))

    def _course_branches(self, start: Start, situations: tuple[TargetSituation, ...]) -> tuple[float, np.ndarray]:
        """The course the branches' changes are counted from, and the changes. Rule 8(b): while a duty
        to act lasts, from the course it began on, by none or at least cfg.min_course_change, so a
        manoeuvre, replanned every period, is not cut short at a few degrees; otherwise from the
        reference's course now (Paper D §5's continuity)."""
        courses = np.asarray(self.cfg.course_changes)
        if not any(s.situation.acts for s in situations):
            self._duty_course = None
            return start.course, courses
        if self._duty_course is None:
            self._duty_course = start.course
        return self._duty_course, courses[(courses == 0.0) | (np.abs(courses) >= self.cfg.min_course_change)]

    def _avoidance(
        self, now: float, paths: np.ndarray, targets: tuple[TargetTrack, ...], situations: tuple[TargetSituation, ...]
    ) -> tuple[np.ndarray, np.ndarray]:
        """Per candidate: the domain and collision costs, and the least centre distance."""
        cfg = self.cfg
        ahead, astern, starboard, port = cfg.domain
        kept_clear = {s.id for s in situations if not s.situation.stands_on}
        cost = np.zeros(len(paths))
        clearance = np.full(len(paths), np.inf)
        for target in targets:
            if target.id not in kept_clear:
                continue
            d = paths - target.predict(self.tau)[None]
            c, s = np.cos(target.course), np.sin(target.course)
            x, y = c * d[..., 0] + s * d[..., 1], -s * d[..., 0] + c * d[..., 1]
            margin = cfg.uncertainty_sigmas * target.sigma
            rho = np.hypot(
                x / (np.where(x > 0, ahead, astern) + margin), y / (np.where(y > 0, starboard, port) + margin)
            )
            cost += cfg.w_avoid * np.max(np.maximum(1.0 - rho, 0.0), axis=1)
            closest = np.min(np.hypot(x, y), axis=1)
            clearance = np.minimum(clearance, closest)
            radius = self.safety_radius + margin
            inside = closest < radius
            cost += np.where(inside, cfg.w_collision * (2.0 - closest / radius), 0.0)
        return cost, clearance
