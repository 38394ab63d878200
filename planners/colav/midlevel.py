"""The mid-level COLAV: one MPC iteration of Paper D §4 (reference §1.3) from the measured state.

    MidLevelMPC(cfg, water).plan(now, eta, nu, reference, situations, targets) -> PlanResult

Each iteration fills the NLP's target slots from the COLREGs situations (SO and EM dropped from the
constraints and weighed as a stand-on cost instead, HO and GW given their potentials) and each step's
convex set of water from the map about the warm start's path (planners.colav.water: the faces near
that path are the NLP's constraints, and a plan that crosses another is solved again with all), then
runs the homotopy K_ξ = 0.1 ... ∞ (§4.5), the first step warm from the previous iteration's solution
shifted to now, every later one warm from the step before. The first plan of a HO or GW duty turns at least
cfg.min_course_change to starboard (Rule 8(b)). A failed iteration keeps the previous plan in use
(reference §1.3 step 7) and says so in its status. Pure: no clock, no I/O.
"""

from __future__ import annotations

import math
import time
from dataclasses import replace

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from planners.colav.config import MidLevelConfig
from planners.colav.costs import log_ellipse
from planners.colav.mid_ocp import SLOT, MidLevelOCP, MidParams, MidSolution
from planners.colav.reference import kinematic_trajectory
from planners.colav.types import Situation, TargetSituation, TargetTrack
from planners.colav.water import HorizonWater, near, outside
from planners.convex_set import PLAN_TOLERANCE_M
from planners.nlp import plan_status
from planners.symbolic import built_once
from planners.types import PlanResult, PlanStatus, Trajectory
from vessel.angles import wrap_angle

FAR_M = 1e4
"""An unused slot's target sits this far away, switched off as well (its rows are multiplied by 0)."""


@built_once
def shared_ocp(cfg: MidLevelConfig, land: bool) -> MidLevelOCP:
    """One built solver per configuration, with or without land, shared by every vessel's transit (its
    solves take its lock)."""
    return MidLevelOCP(cfg, land)


def target_slots(
    situations: tuple[TargetSituation, ...], targets: tuple[TargetTrack, ...], own: np.ndarray, cfg: MidLevelConfig
) -> tuple[np.ndarray, float]:
    """The NLP's slots and stand-on weight from the situations (Paper D §4.2, eq. 23). With more
    targets than slots, the nearest take them. A target whose ellipse holds the ownship position `own`
    keeps its potential but not its constraint: no plan from inside could meet it, and Ipopt would
    spend its iteration limit finding that out (Paper D §6.3 meets this after an SO or EM exit and
    re-uses the last plan; here the short-term layer keeps the distance meanwhile)."""
    by_id = {t.id: t for t in targets}
    slots = np.zeros((cfg.max_targets, SLOT))
    slots[:, 0] = FAR_M
    stand_on = 0.0
    ranked = sorted(situations, key=lambda s: s.distance)
    for s in ranked:
        if s.situation.stands_on:
            stand_on += cfg.k_so
        elif s.situation is Situation.EMERGENCY:
            stand_on += cfg.k_em
    constrained = [s for s in ranked if not s.situation.unconstrained][: cfg.max_targets]
    for i, s in enumerate(constrained):
        t = by_id[s.id]
        inside = log_ellipse(own[0], own[1], t.north, t.east, cfg.ellipse_axes, t.course, cfg.ellipse_eps) > 0.0
        slots[i] = [
            t.north,
            t.east,
            *t.velocity,
            t.course,
            float(not inside),
            float(s.situation is Situation.HEAD_ON),
            float(s.situation is Situation.GIVE_WAY),
        ]
    return slots, stand_on


class MidLevelMPC:
    def __init__(self, cfg: MidLevelConfig = MidLevelConfig(), water: Polygon | MultiPolygon | None = None):
        """water: where the vessel may go (HarbourMap.water); None: open water."""
        self.cfg = cfg
        self.ocp = shared_ocp(cfg, water is not None)
        self.water = HorizonWater(water, self.ocp.rows, cfg.land_margin)
        self.sets: tuple[np.ndarray, np.ndarray] | None = None  # the last solve's (A, b), per step
        self.trajectory: Trajectory | None = None
        self._solution: MidSolution | None = None
        self._solved_at = -math.inf
        self._states: dict[str, Situation] = {}
        self._duty_heading: float | None = None  # the heading a HO or GW duty began on
        self._turned = False  # and a plan of it has turned by Rule 8's least change

    @property
    def offsets(self) -> np.ndarray:
        """The plan's sample times after now, k h for k = 0..N_p."""
        return self.cfg.step_s * np.arange(self.cfg.steps + 1)

    def plan(
        self,
        now: float,
        eta,
        nu,
        reference: np.ndarray,
        situations: tuple[TargetSituation, ...],
        targets: tuple[TargetTrack, ...],
    ) -> PlanResult:
        """One iteration from the measured pose eta and body velocity nu; reference (N_p, 2) is
        p̄_d,1..N_p (Paper D eq. 16). The whole homotopy runs when a situation changed since the last
        solve, only cfg.steady_k_xi otherwise; steps whose predecessor used no slack are skipped."""
        eta, nu = np.asarray(eta, float), np.asarray(nu, float)
        eta0 = self._continuous(now, eta)
        slots, stand_on = target_slots(situations, targets, eta[:2], self.cfg)
        min_heading = self._rule_8(situations, eta0[2])
        params = MidParams(
            eta0, float(np.hypot(nu[0], nu[1])), np.asarray(reference, float), slots, stand_on, min_heading
        )
        started, cpu, solution = time.perf_counter(), time.process_time(), None
        w, previous = self._warm(now, params), None
        guess = w[: 3 * (self.cfg.steps + 1)].reshape(-1, 3)[:, :2]
        self.sets = A, b = self.water.sets(guess)
        params = replace(params, water_A=A, water_b=b, water_live=near(A, b, guess, self.cfg.land_reach))
        water_s = time.perf_counter() - started
        states = {s.id: s.situation for s in situations}
        steady = self._solution is not None and states == self._states
        for k_xi in self.cfg.steady_k_xi if steady else self.cfg.k_xi:
            if previous is not None and previous.max_slack <= self.cfg.slack_tolerance and not math.isinf(k_xi):
                continue  # no slack in use: a larger K_ξ would find the same plan, go to the last step
            solution = self.ocp.solve(params, k_xi, w, previous)
            if solution.seeds:
                previous = solution
        assert solution is not None  # k_xi and steady_k_xi are never empty
        if solution.success and outside(A, b, solution.eta[:, :2]) > PLAN_TOLERANCE_M + solution.ashore_m:
            # the plan crossed a face left out: solved again with every face, from the plan
            solution = self.ocp.solve(replace(params, water_live=None), math.inf, w, solution)
        # Wall time, and the CPU time that the shared cores' load does not inflate.
        times = {"mid_s": time.perf_counter() - started, "mid_cpu_s": time.process_time() - cpu, "water_s": water_s}
        if not solution.success:
            status = plan_status(solution.return_status, solution.success)
            return PlanResult(
                status,
                self.trajectory,
                solution.cost,
                solve_times=times,
                message=f"The mid-level NLP failed ({solution.return_status}); the previous plan stays in use.",
            )
        self._solution, self._solved_at, self._states = solution, now, states
        self._turned = self._turned or min_heading is not None
        x_r = np.vstack([solution.x_r, solution.x_r[-1]])
        e = solution.eta
        self.trajectory = kinematic_trajectory(now + self.offsets, e[:, 0], e[:, 1], e[:, 2], x_r[:, 0], x_r[:, 1])
        return PlanResult(PlanStatus.EXACT, self.trajectory, solution.cost, solve_times=times)

    def _rule_8(self, situations: tuple[TargetSituation, ...], heading: float) -> float | None:
        """Rule 8(b), "large enough to be readily apparent": the least heading the plan reaches by
        step cfg.min_course_step, to starboard (Rules 14, 15) of the one the HO or GW duty began on,
        until a plan has done so; None without such a duty or once it has."""
        if not any(s.situation in (Situation.HEAD_ON, Situation.GIVE_WAY) for s in situations):
            self._duty_heading, self._turned = None, False
            return None
        if self._duty_heading is None:
            self._duty_heading = heading
        return None if self._turned else self._duty_heading + self.cfg.min_course_change

    def _continuous(self, now: float, eta: np.ndarray) -> np.ndarray:
        """The measured heading unwrapped next to the plan's, so the warm start holds."""
        if self.trajectory is None:
            return eta
        planned = self.trajectory.sample(now).eta[2]
        return np.array([eta[0], eta[1], planned + wrap_angle(eta[2] - planned)])

    def _warm(self, now: float, params: MidParams) -> np.ndarray:
        """The previous solution's velocities shifted by the whole steps since it was solved, its last
        step repeated; with none, the current speed held on the current heading."""
        N, h = self.cfg.steps, self.cfg.step_s
        if self._solution is not None:
            shift = int(round((now - self._solved_at) / h))
            if 0 <= shift < N:
                x_r = np.vstack([self._solution.x_r[shift:], np.repeat(self._solution.x_r[-1:], shift, axis=0)])
                return self.ocp.initial_guess(x_r, params)
        speed = np.clip(params.speed0, *self.cfg.speed_bounds)
        return self.ocp.initial_guess(np.tile([speed, 0.0], (N, 1)), params)
