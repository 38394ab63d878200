"""One class per phase, ArduPilot-style: `enter(ctx) -> Refusal | None`, `update(ctx) -> Step`, `exit(ctx)`.

    Ready, Undock/Dock (DockingPhase), Connect, PlanTransit, Transit, Reorient, Finished

`enter` runs the shared precondition (navigation is fresh, for phases that move the vessel), then
the phase's own check, and only then starts it; a refusal leaves the old phase running, and its one
sentence is what the API and the event log show. `update` returns the setpoint for the DP node (None:
the vessel idles) and, when the phase is done or has failed, the machine trigger to fire.
Actions are Paper H Table II's.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import numpy as np

from bus.messages import Nav
from bus.ticks import EPS_S
from control.config import LOOP_PERIOD_S
from control.reference import PoseSequence
from maps.harbour import HarbourMap
from missions import config
from missions.guards import AtRest
from missions.legs import Leg, LegKind, hull_in_water
from missions.planning import DockingSession, Job, Planners, PlanWorker, TransitRequest
from missions.ramp import ramped_in
from planners.colav import ColavPlanner, ColavResult, Situation, TargetSituation, TargetTrack
from planners.convex_set import ConvexSet
from planners.types import PlanResult, PlanStatus, Trajectory
from vessel.angles import wrap_angle
from vessel.setpoint import Setpoint

TRANSIENT = (PlanStatus.TIMEOUT, PlanStatus.CRASH)


@dataclass(frozen=True)
class Refusal:
    reason: str  # one sentence, e.g. "Dock: the berth pose is on land or outside the map."


@dataclass(frozen=True)
class Step:
    setpoint: Setpoint | None = None
    trigger: str | None = None  # machine trigger to fire: 'solved', 'arrived', 'blocked', 'planned', 'fail'
    reason: str = ""  # why, for 'fail' and for events
    event: str = ""  # something the operator should know that changes no state
    anchored: bool = False  # a plan from the measured state, taken on time: its step is meant (Paper G)


@dataclass
class Context:
    """What phases see: the bus clock and navigation (set by the runner each tick) and the mission's
    shared results (transit plans, Fig. 8's join times)."""

    harbour: HarbourMap
    planners: Planners
    worker: PlanWorker
    now: float = 0.0
    nav: Nav | None = None
    lockstep: bool = False
    nav_lost_after_s: float = config.NAV_LOST_AFTER_S  # sim s, at the clock's time scale (NAV_LATENCY_S)
    wind_ne: np.ndarray = field(default_factory=lambda: np.zeros(2))
    obstacle_points: np.ndarray = field(default_factory=lambda: np.empty((0, 2)))
    traffic: tuple[TargetTrack, ...] = ()  # other vessels, brought up to now
    started: bool = False
    plans: dict[str, Trajectory] = field(default_factory=dict)  # by transit leg state
    joins: dict[str, float] = field(default_factory=dict)  # transit leg state -> trajectory time to start at

    @property
    def eta(self) -> np.ndarray:
        assert self.nav is not None  # a mission steps only once navigation is heard
        return np.array([self.nav.north, self.nav.east, self.nav.psi])

    @property
    def nu(self) -> np.ndarray:
        assert self.nav is not None
        return np.array([self.nav.u, self.nav.v, self.nav.r])

    @property
    def nav_fresh(self) -> bool:
        return self.nav is not None and self.now - self.nav.t <= self.nav_lost_after_s


class Phase:
    name: str = ""
    region = "phase"
    needs_nav = True
    moves = True  # it moves the vessel: a Hold may interrupt it
    timeout_s: float | None = None

    def __init__(self):
        self.entered_t = 0.0
        self.arrived = False
        self._guard: AtRest | None = None  # the at-rest guard it ends on, made afresh at each entry

    # ---- what the mission shows of the phase running now (Mission.plan, .guard, ...)

    @property
    def trajectory(self) -> Trajectory | None:
        """The plan the phase tracks, if it plans one."""
        return None

    @property
    def guard(self) -> AtRest | None:
        """The at-rest guard the phase ends on, if it ends on one."""
        return self._guard

    @property
    def convex_set(self) -> ConvexSet | None:
        """The convex set the phase's plan keeps the footprint in, if it keeps to one."""
        return None

    @property
    def situations(self) -> tuple[TargetSituation, ...]:
        """Each target's COLREGs situation as the phase's collision avoidance last read them."""
        return ()

    @property
    def plan_offset_s(self) -> float:
        """The trajectory's time less bus time."""
        return 0.0

    def ahead(self, ctx: Context) -> np.ndarray | None:
        """The poses (n, 3) the phase still means to move the vessel through, for the look-out
        (missions.lookout); None where it keeps none (a transit's collision avoidance steers)."""
        return None

    # ---- the phase's life

    def enter(self, ctx: Context) -> Refusal | None:
        refusal = self.check(ctx)
        if refusal is None:
            self.entered_t, self.arrived = ctx.now, False
            self._enter(ctx)
        return refusal

    def check(self, ctx: Context) -> Refusal | None:
        if self.needs_nav and not ctx.nav_fresh:
            return Refusal(f"{self.name}: navigation is lost, so the vessel's pose is unknown.")
        return self._check(ctx)

    def update(self, ctx: Context) -> Step:
        """The phase's step; its timeout counts until it has arrived. Past that it waits for the next
        phase to admit it, as Undock waits for Transit1's plan (Paper H's join), and the planner's own
        deadline bounds that wait: a plan slow in wall time must not fail a phase done long ago."""
        if self.timeout_s is not None and not self.arrived and ctx.now - self.entered_t > self.timeout_s:
            return Step(trigger="fail", reason=f"{self.name}: not done within {self.timeout_s:g} s.")
        step = self._update(ctx)
        self.arrived = self.arrived or step.trigger == "arrived"
        return step

    def exit(self, ctx: Context) -> None:
        """Leave the phase; a job still running is left to finish unseen."""

    def pause(self, paused_s: float) -> None:
        """Resume after navigation was lost for paused_s: the phase's clock did not run meanwhile."""
        self.entered_t += paused_s

    def resume(self, ctx: Context, held_s: float) -> None:
        """Go on after a Hold of held_s, from the pose now: as after a pause, unless the phase replans."""
        self.pause(held_s)

    def _check(self, ctx: Context) -> Refusal | None:
        return None

    def _enter(self, ctx: Context) -> None:
        pass

    def _update(self, ctx: Context) -> Step:
        return Step()

    def _at_rest(self, ctx: Context) -> bool:
        assert self._guard is not None  # made on entry, and a phase updates only once entered
        return self._guard.update(ctx.now, ctx.eta, ctx.nu)


class Ready(Phase):
    """Table II: "loitering, ready for crossing". The vessel idles (DP holds it) until started. Once
    started, it holds where it was while the first phase refuses (a waypoint mission's Transit1 waits
    for its plan): the DP node tracks that hold instead of reporting that no reference comes."""

    name = "Ready"
    needs_nav = False
    moves = False

    def __init__(self):
        super().__init__()
        self.hold: Setpoint | None = None

    def _update(self, ctx: Context) -> Step:
        if not ctx.started:
            return Step()
        if self.hold is None:
            self.hold = Setpoint.hold(ctx.eta)
        return Step(self.hold, trigger="arrived")


class Finished(Phase):
    """Table II: "crossing completed, loitering": the vessel idles where it docked."""

    name = "Finished"
    needs_nav = False
    moves = False


class DockingPhase(Phase):
    """Table II Undock/Dock: "use docking planner to move to [the] pose" (Paper G's MPC, replanned
    from the measured state, each plan tracked by DP until the next)."""

    def __init__(self, leg: Leg, *, detect_blocked: bool = False):
        super().__init__()
        self.leg, self.name, self.detect_blocked = leg, leg.name, detect_blocked
        self.goal = np.array(leg.goal)
        self.timeout_s = config.PHASE_TIMEOUT_S[leg.kind.name.lower()]
        self.tolerance = config.DOCKED if leg.kind is LegKind.DOCK else config.AT_WAYPOINT
        # Each entry starts these afresh (_enter).
        self.session: DockingSession | None = None  # built by the first replan, on the worker: it takes seconds
        self.hold: Setpoint | None = None  # where it holds while no plan from the pose now is in
        self._plan: Trajectory | None = None  # the plan in use
        self._convex_set: ConvexSet | None = None  # the set the plan keeps its footprint in
        self.failures = self.unreachable = 0
        self.stale, self.stale_t = False, -math.inf  # the plan in use is from before a pause, made at stale_t
        self.job: Job[PlanResult] | None = None  # asked for, its result not taken yet
        self.asked: Job[PlanResult] | None = None  # the last one asked for, taken or not
        self.replan_eta = self.goal  # the pose the last replan was asked from
        self.distance = math.inf  # to the goal at the last replan, for Fig. 8's "cannot reach"

    @property
    def trajectory(self) -> Trajectory | None:
        return self._plan

    @property
    def convex_set(self) -> ConvexSet | None:
        return self._convex_set

    def ahead(self, ctx: Context) -> np.ndarray:
        """From the pose now along the plan in use (the straight line, before the first) to the goal."""
        plan = self._plan if self._plan is not None and not self.stale else None
        along = plan.eta[plan.t >= ctx.now] if plan is not None else np.empty((0, 3))
        return np.vstack([ctx.eta, along, self.goal])

    def _check(self, ctx: Context) -> Refusal | None:
        if not hull_in_water(ctx.harbour, self.goal):
            what = "berth pose" if self.leg.kind is LegKind.DOCK else "undock pose"
            return Refusal(f"{self.name}: the {what} is on land or outside the map.")
        return None

    def _enter(self, ctx: Context) -> None:
        self.session, self._guard, self.hold = None, AtRest(self.goal, self.tolerance), Setpoint.hold(ctx.eta)
        self._plan = self._convex_set = None
        self.failures = self.unreachable = 0
        self.stale, self.stale_t = False, -math.inf
        self.job = self.asked = None
        self.distance = math.inf
        self._replan(ctx)

    def _replan(self, ctx: Context) -> None:
        make, goal, now, eta, nu, points = (
            ctx.planners.docking,
            self.goal,
            ctx.now,
            ctx.eta,
            ctx.nu,
            ctx.obstacle_points,
        )

        def replan() -> PlanResult:
            if self.session is None:
                self.session = make(goal)
            return self.session.replan(now, eta, nu, points)

        self.replan_eta = eta
        self.job = ctx.worker.submit("docking", replan, now, config.DOCKING_DEADLINE_S)

    def pause(self, paused_s: float) -> None:
        """The plan in use, and any replan under way, is from before the pause: hold where the vessel is
        until a plan asked from there is in (the hold is set at the next update, which has the pose)."""
        super().pause(paused_s)
        self.stale, self.hold = True, None

    def _update(self, ctx: Context) -> Step:
        result = self.job.result(ctx.now, ctx.lockstep) if self.job is not None else None
        step = self._take(result) if result is not None else Step()
        if step.trigger in ("fail", "blocked"):
            return step
        # Paper G replans from the measured state: on time, the step to the new plan is the tracking error
        # it means to drop; a late one is blended into (missions.continuity).
        anchored = bool(result) and self.asked is not None and ctx.now - self.asked.submitted_t <= LOOP_PERIOD_S + EPS_S
        if self.stale and self.hold is None:
            self.hold, self.stale_t = Setpoint.hold(ctx.eta), ctx.now
        if _worker_free(self.job, self.asked) and (self.stale or self.session is None or self.session.due(ctx.now)):
            self._replan(ctx)
        trajectory = self._plan if not self.stale else None
        setpoint = trajectory.sample(ctx.now) if trajectory is not None else self.hold
        if trajectory is not None and self._at_rest(ctx):
            return Step(setpoint, trigger="arrived", anchored=anchored)
        return Step(setpoint, trigger=step.trigger, event=step.event, anchored=anchored)

    def _take(self, result: PlanResult) -> Step:
        """A replan's outcome (Paper G: a failed solve keeps the previous plan in use)."""
        self.asked, self.job = self.job, None
        first = self._plan is None
        distance = math.hypot(*(self.replan_eta[:2] - self.goal[:2]))
        # Cannot reach: the goal is refused, or plans stop short while the vessel gets no nearer.
        stuck = result.status is PlanStatus.APPROXIMATE and self.distance - distance < config.BLOCKED_PROGRESS_M
        self.distance = distance
        self.unreachable = self.unreachable + 1 if result.status is PlanStatus.INVALID_GOAL or stuck else 0
        if self.detect_blocked and self.unreachable >= config.BLOCKED_AFTER:
            return Step(
                trigger="blocked",
                reason=f"{self.name}: the undock pose cannot be reached "
                f"({result.status.value}); joining the transit trajectory.",
            )
        if result:
            assert self.session is not None  # the session that made the result
            self._plan, self.failures = result.trajectory, 0
            assert self.asked is not None  # _take was handed its result
            self.stale = self.stale and self.asked.submitted_t < self.stale_t
            self._convex_set = self.session.convex_set
            return Step(trigger="solved" if first else None)
        self.failures += 1
        reason = f"{self.name}: the docking planner failed ({_quoted(result, 'no plan')})"
        if result.status is PlanStatus.INVALID_START or self.failures >= config.DOCKING_FAILURES_MAX:
            return Step(trigger="fail", reason=reason + ".")
        return Step(event=reason + "; keeping the previous plan.")


class Connect(DockingPhase):
    """Paper H Fig. 8, proposed there and built here: when the undock pose cannot be reached, plan
    from the vessel's state to a point along the transit trajectory and switch into transit there."""

    def __init__(self, undock: Leg, transit: Leg):
        super().__init__(Leg(LegKind.UNDOCK, undock.goal))
        self.name, self.transit = "Connect", transit
        self.timeout_s = config.PHASE_TIMEOUT_S["connect"]

    def _check(self, ctx: Context) -> Refusal | None:
        if self.transit.state not in ctx.plans:
            return Refusal(
                f"Connect waits for the {self.transit.name} plan it joins; the transit planner is still at work."
            )
        return None

    def _enter(self, ctx: Context) -> None:
        """Join JOIN_AHEAD_M along the transit trajectory: dock there, then Transit starts from that instant."""
        trajectory = ctx.plans[self.transit.state]
        along = np.concatenate([[0.0], np.cumsum(np.hypot(*np.diff(trajectory.eta[:, :2], axis=0).T))])
        k = min(int(np.searchsorted(along, config.JOIN_AHEAD_M)), len(along) - 1)
        ctx.joins[self.transit.state] = float(trajectory.t[k])
        north, east, psi = trajectory.eta[k]
        self.goal = np.array([north, east, wrap_angle(psi)])
        super()._enter(ctx)


class PlanTransit(Phase):
    """Table II Plan transit: "use global transit planner to plan a trajectory" from the leg's start
    pose to its goal (Paper F, at rest at both ends), in the background while the vessel moves."""

    region = "planning"
    needs_nav = False
    moves = False

    def __init__(self, leg: Leg, start: tuple[float, float, float] | None):
        super().__init__()
        self.leg, self.name, self.start = leg, leg.plan_name, start  # start None: the vessel's pose then
        self.needs_nav = start is None
        self.attempts = 0
        self.request: TransitRequest | None = None  # made at entry, from the pose then if start is None
        self.job: Job[PlanResult] | None = None

    def _enter(self, ctx: Context) -> None:
        self.attempts = 0
        self.request = _transit_request(ctx, ctx.eta if self.start is None else np.array(self.start), self.leg)
        self._submit(ctx)

    def _submit(self, ctx: Context) -> None:
        self.attempts += 1
        assert self.request is not None  # made at entry
        self.job = _plan_transit(ctx, self.request)

    def _update(self, ctx: Context) -> Step:
        assert self.job is not None  # submitted at entry
        result = self.job.result(ctx.now, ctx.lockstep)
        if result is None:
            return Step()
        if result:
            assert result.trajectory is not None  # a usable plan has one
            ctx.plans[self.leg.state] = result.trajectory
            return Step(trigger="planned")
        reason = f"{self.name}: the transit planner failed ({_quoted(result, 'no plan')})"
        if result.status in TRANSIENT and self.attempts <= config.TRANSIT_RETRIES:
            self._submit(ctx)
            return Step(event=reason + "; trying once more.")
        return Step(trigger="fail", reason=reason + ".")


class Transit(Phase):
    """Table II Transit: "use trajectory-tracking DP controller to track the planned trajectory", and,
    with traffic about, Paper D's hybrid collision avoidance below it (planners.colav): the transit
    plan is its nominal trajectory, and while a target needs action the DP tracks ColavPlanner's
    manoeuvre instead. When the encounter is over (ColavResult.clear) the phase tracks the plan
    directly again from where the vessel is along it: the time lost is added to the plan's offset, and
    to the phase's clock, as a pause is. The colav steps run on the planner worker (a mid-level solve
    takes tens to hundreds of milliseconds, seconds at worst), one at a time, each result taken one
    control period after it was asked for (LOCKSTEP_LATENCY_S); with no traffic none runs at all.
    A transit from rest at its plan's start eases the plan's clock in (missions.ramp): the planning
    model has no thruster dynamics, and the azimuths take seconds to come round."""

    def __init__(self, leg: Leg):
        super().__init__()
        self.leg, self.name = leg, leg.name
        # Each entry starts these afresh (_enter).
        self._plan: Trajectory | None = None  # the transit plan, the nominal trajectory
        self._offset = 0.0  # trajectory time less bus time: Fig. 8's connection starts part-way along
        self.colav: ColavPlanner | None = None  # built on the worker when traffic first appears
        self.job: Job[ColavResult] | None = None  # asked for, its result not taken yet
        self.asked: Job[ColavResult] | None = None  # the last one asked for, taken or not
        self.manoeuvre: Trajectory | None = None  # what the DP tracks while avoiding
        self._situations: tuple[TargetSituation, ...] = ()
        self.lag_s = 0.0  # of ColavPlanner's lag, how much the offset already carries
        self.failures = 0
        self.replan: Job[PlanResult] | None = None  # the plan from where a Hold left the vessel, asked for
        self.replan_t = 0.0  # when
        self.hold: Setpoint | None = None  # where the vessel waits for it

    @property
    def trajectory(self) -> Trajectory | None:
        return self._plan

    @property
    def situations(self) -> tuple[TargetSituation, ...]:
        return self._situations

    @property
    def plan_offset_s(self) -> float:
        """A transit plan keeps its planner's clock (from 0), and a pause or an encounter shifts it."""
        return self._offset

    def _check(self, ctx: Context) -> Refusal | None:
        if self.leg.state not in ctx.plans:
            return Refusal(f"{self.name} waits for its plan; the transit planner is still at work.")
        return None

    def _enter(self, ctx: Context) -> None:
        plan, joined = ctx.plans[self.leg.state], ctx.joins.get(self.leg.state)
        if joined is None:  # from rest at the plan's start: eased in, as the thrusters can follow
            plan = ramped_in(plan, config.TRANSIT_RAMP_S)
        self._follow(ctx, plan, (float(plan.t[0]) if joined is None else joined) - ctx.now)
        self._guard = AtRest(self.leg.goal, config.AT_WAYPOINT)
        self.colav = self.job = self.asked = self.manoeuvre = self.replan = self.hold = None
        self._situations, self.lag_s, self.failures = (), 0.0, 0

    def _follow(self, ctx: Context, plan: Trajectory, offset_s: float) -> None:
        """Track `plan` from now, its time `offset_s` ahead of bus time, within its duration and a margin."""
        self._plan, self._offset = plan, offset_s
        self.entered_t, self.timeout_s = ctx.now, plan.duration_s + config.TRANSIT_TIMEOUT_MARGIN_S

    def pause(self, paused_s: float) -> None:
        self._delay(paused_s)
        self.lag_s += paused_s  # the collision avoidance counts the pause as time lost too

    def resume(self, ctx: Context, held_s: float) -> None:
        """After a Hold the vessel is at rest off its plan: a new plan from the pose now to the leg's
        goal, the vessel holding there until it is in (Paper H's future work: "restart the interrupted
        procedure")."""
        self.replan, self.replan_t = _plan_transit(ctx, _transit_request(ctx, ctx.eta, self.leg)), ctx.now
        self.hold = Setpoint.hold(ctx.eta)
        self._delay(held_s)  # the plan, should no new one come, from where the Hold left it
        self.colav = self.job = self.asked = self.manoeuvre = None
        self._situations = ()

    def _delay(self, delay_s: float) -> None:
        """The plan and the phase's clock resume delay_s later."""
        self.entered_t += delay_s
        self._offset -= delay_s

    def _update(self, ctx: Context) -> Step:
        if self.replan is not None:
            return self._replanned(ctx)
        engaged = bool(ctx.traffic) or self.manoeuvre is not None or self.job is not None
        step = self._avoid(ctx) if engaged else Step()
        if step.trigger == "fail":
            return step
        if not engaged:
            self._situations = ()
        at_rest = self._at_rest(ctx)
        if self.manoeuvre is not None:
            return Step(self.manoeuvre.sample(ctx.now), event=step.event)
        plan, t = self._nominal(), ctx.now + self._offset
        return Step(plan.sample(t), trigger="arrived" if at_rest and t >= plan.t[-1] else None, event=step.event)

    def _replanned(self, ctx: Context) -> Step:
        """Hold until the plan from where the Hold left the vessel is in, then track it from its start."""
        assert self.replan is not None and self.hold is not None  # asked for, and the hold set, on resume
        result = self.replan.result(ctx.now, ctx.lockstep)
        if result is None:
            return Step(self.hold)
        self.replan = None
        if not result:  # e.g. held nearer land than the planner's clearance: the old plan goes on
            self._delay(ctx.now - self.replan_t)
            return Step(
                self.hold,
                event=f"{self.name}: no plan from where it held ({_quoted(result, 'no plan')}); "
                "back on its plan where the Hold left it.",
            )
        assert result.trajectory is not None  # a usable plan has one
        plan = ramped_in(result.trajectory, config.TRANSIT_RAMP_S)
        self._follow(ctx, plan, float(plan.t[0]) - ctx.now)
        return Step(self.hold)

    def _nominal(self) -> Trajectory:
        assert self._plan is not None  # taken at entry, and a phase updates only once entered
        return self._plan

    def _avoid(self, ctx: Context) -> Step:
        """Take the last colav step's result if it is in, and ask for the next from the state now."""
        step = Step()
        result = self.job.result(ctx.now, ctx.lockstep) if self.job is not None else None
        if result is not None:
            self.job = None
            step = self._take(result)
        # The first step also builds the NLP, which takes seconds.
        if _worker_free(self.job, self.asked) and step.trigger is None and (ctx.traffic or self.manoeuvre is not None):
            self._ask(ctx)
        return step

    def _ask(self, ctx: Context) -> None:
        now, eta, nu, nominal, targets, water = (
            ctx.now,
            ctx.eta,
            ctx.nu,
            self._nominal(),
            ctx.traffic,
            ctx.harbour.water,
        )

        def step():
            if self.colav is None:
                self.colav = ColavPlanner(water=water)
            return self.colav.step(now, eta, nu, nominal, targets)

        self.job = self.asked = ctx.worker.submit("colav", step, now, config.COLAV_DEADLINE_S)

    def _take(self, result: ColavResult | PlanResult) -> Step:
        """A colav step's result (a PlanResult without a trajectory if it crashed or timed out)."""
        if isinstance(result, PlanResult):
            self.failures += 1
            reason = f"{self.name}: the collision avoidance failed ({_quoted(result, 'no manoeuvre')})"
            if self.failures >= config.COLAV_FAILURES_MAX:
                return Step(trigger="fail", reason=reason + ".")
            return Step(
                event=reason
                + ("; keeping the last manoeuvre." if self.manoeuvre is not None else "; keeping to the plan.")
            )
        self.failures, self._situations = 0, result.situations
        if not result.clear:
            if self.manoeuvre is None and any(s.situation is not Situation.SAFE for s in result.situations):
                self.manoeuvre = result.trajectory
                acting = ", ".join(
                    f"{s.id} {s.situation.value.replace('_', ' ')}"
                    for s in result.situations
                    if s.situation is not Situation.SAFE
                )
                return Step(event=f"{self.name}: avoiding collision ({acting}).")
            if self.manoeuvre is not None:
                self.manoeuvre = result.trajectory
            return Step()
        if self.manoeuvre is None:
            return Step()
        self.manoeuvre = None
        lost, self.lag_s = result.lag_s - self.lag_s, result.lag_s
        self._delay(lost)
        return Step(
            event=f"{self.name}: the encounter is over; back on the transit plan, "
            f"{abs(lost):.0f} s {'behind' if lost >= 0.0 else 'ahead of'} it."
        )


class Reorient(Phase):
    """Table II Reorient: "use DP controller to change vessel heading to align to the second
    trajectory": a minimum-jerk turn on the spot (control.reference) at the leg's position."""

    def __init__(self, leg: Leg):
        super().__init__()
        self.leg, self.name = leg, leg.name
        self.timeout_s = config.PHASE_TIMEOUT_S["reorient"]
        self.turn: PoseSequence | None = None  # made at entry, from the heading then

    def _enter(self, ctx: Context) -> None:
        north, east, psi = self.leg.goal
        psi_now = ctx.eta[2]
        turn = wrap_angle(psi - psi_now)
        duration = max(abs(turn) / config.REORIENT_YAW_RATE, 1.0)
        self.turn = PoseSequence([(north, east, psi_now), (north, east, psi_now + turn)], [duration])
        self._guard = AtRest(self.leg.goal, config.AT_WAYPOINT)

    def ahead(self, ctx: Context) -> np.ndarray:
        """The turn's poses from the heading now at the leg's position (ten: their hull holds the rest)."""
        north, east, psi = self.leg.goal
        headings = ctx.eta[2] + np.linspace(0.0, wrap_angle(psi - ctx.eta[2]), 10)
        return np.column_stack([np.full_like(headings, north), np.full_like(headings, east), headings])

    def resume(self, ctx: Context, held_s: float) -> None:
        """The turn again, from the heading the Hold left the vessel at."""
        self.entered_t = ctx.now
        self._enter(ctx)

    def _update(self, ctx: Context) -> Step:
        assert self.turn is not None  # made at entry
        t = ctx.now - self.entered_t
        at_rest = self._at_rest(ctx)
        return Step(self.turn.sample(t), trigger="arrived" if at_rest and t >= self.turn.duration else None)


def phases_for(legs: tuple[Leg, ...]) -> dict[str, Phase]:
    """Every phase of a mission by machine state name (the phase and planning regions)."""
    phases: dict[str, Phase] = {"ready": Ready(), "finished": Finished()}
    before = None
    for k, leg in enumerate(legs):
        if leg.kind in (LegKind.UNDOCK, LegKind.DOCK):
            phases[leg.state] = DockingPhase(leg, detect_blocked=k == 0 and _next_is_transit(legs))
        elif leg.kind is LegKind.REORIENT:
            phases[leg.state] = Reorient(leg)
        else:
            phases[leg.state] = Transit(leg)
            phases[leg.plan_state] = PlanTransit(leg, before)
        before = leg.goal
    if _next_is_transit(legs) and legs[0].kind is LegKind.UNDOCK:
        phases["connect"] = Connect(legs[0], legs[1])
    return phases


def _next_is_transit(legs: tuple[Leg, ...]) -> bool:
    return len(legs) > 1 and legs[1].kind is LegKind.TRANSIT


def _transit_request(ctx: Context, start: np.ndarray, leg: Leg) -> TransitRequest:
    """A transit plan from `start` to the leg's goal in the wind now, within TRANSIT_DEADLINE_S."""
    return TransitRequest(
        start=start, goal=np.array(leg.goal), wind_ne=ctx.wind_ne, deadline_s=config.TRANSIT_DEADLINE_S
    )


def _plan_transit(ctx: Context, request: TransitRequest) -> Job[PlanResult]:
    """The request on the worker, taken to have hung only past its deadline and the solvers' build
    (TRANSIT_BUILD_ALLOWANCE_S)."""
    plan, wall_s = ctx.planners.transit, request.deadline_s + config.TRANSIT_BUILD_ALLOWANCE_S
    return ctx.worker.submit("transit", lambda: plan(request), ctx.now, wall_s)


def _quoted(result: PlanResult, otherwise: str) -> str:
    """A planner's status and sentence, to stand inside another sentence (without its full stop)."""
    return f"{result.status.value}: {(result.message or otherwise).rstrip('.')}"


def _worker_free(job: Job | None, asked: Job | None) -> bool:
    """One planner job at a time: the last result taken (`job` None) and the last one asked for done, so
    that a planner that overran its deadline is not asked again while it still runs."""
    return job is None and (asked is None or asked.future.done())
