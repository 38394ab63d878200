"""One mission: its legs, its machine, its phases and what it has done.

    Mission(id, vessel, kind, legs, ctx)
        .start(now, nav) -> Refusal | None  Ready -> under way (the machine's 'start')
        .tick(now, nav) -> Setpoint | None  one 10 Hz step: watchdogs, then the active phases
        .safe_mode(now, reason), .abort(now, reason), .rearm(now)
        .hold(now, reason, for_operator), .resume(now) -> Refusal | None, .stop(now, reason)   faults
        .waiting                            a WaitForTraffic under way (missions.lookout), at each tick
        .state, .active_states, .history, .plan, .convex_set, .situations, .error, .terminal, .describe()
        .ended_by_operator                  it failed because the operator aborted or re-armed
    MissionEvent(t, level, message)         what listeners (persistence, the bus) are told

The machine (missions.machine) decides which phases are active; this class wires its conditions and
callbacks to the phase objects (missions.phases): every switch between phases is admitted by the new
phase's enter(), so a refused switch changes nothing (ArduPilot's transactional set_mode).
"""

from __future__ import annotations

from collections.abc import Callable
from dataclasses import dataclass, replace
from typing import Literal

from missions import config
from missions.continuity import ContinuousReference
from missions.guards import AtRest
from missions.legs import Leg, LegKind
from missions.lookout import crossing, swept
from missions.machine import INTERRUPTIONS, api_names, build, describe
from missions.phases import Context, DockingPhase, Phase, Refusal, Step, phases_for
from planners.colav import TargetSituation
from planners.convex_set import ConvexSet
from planners.types import Trajectory
from vessel.setpoint import Setpoint

Kind = Literal["crossing", "waypoints"]
TERMINAL = ("Finished", "Failed", "SafeMode")


@dataclass(frozen=True)
class MissionEvent:
    t: float
    level: Literal["info", "warning", "error"]
    message: str


@dataclass(frozen=True)
class Held:
    """A Hold under way: since when, why, for the operator only to end, and the pose held."""

    since: float
    reason: str
    for_operator: bool
    setpoint: Setpoint | None


@dataclass
class Waiting:
    """A WaitForTraffic under way: since when, for which target, when one was last in the way, the pose held."""

    since: float
    target: str
    seen_t: float
    setpoint: Setpoint


@dataclass
class HistoryEntry:
    state: str
    entered_t: float
    left_t: float | None = None


class _Model:
    """pytransitions' model: only the machine's callbacks, so its trigger methods clash with nothing."""

    # Added by pytransitions when the machine is built.
    state: str
    trigger: Callable[[str], bool]

    def __init__(self, mission: Mission):
        self._mission = mission

    def admit(self, event) -> bool:
        return self._mission._admit(event.transition.source, event.transition.dest)

    def leave_crossing(self, _event) -> None:
        self._mission._leave_crossing()


class Mission:
    def __init__(self, id: str, vessel: str, kind: Kind, legs: tuple[Leg, ...], ctx: Context):
        self.id, self.vessel, self.legs, self.ctx = id, vessel, legs, ctx
        self.kind: Kind = kind
        self.phases = phases_for(legs)
        self.active: dict[str, Phase] = {"phase": self.phases["ready"]}  # by region
        self.history: list[HistoryEntry] = [HistoryEntry("Ready", ctx.now)]  # created now, Ready
        self.error: str | None = None
        self.ended_by_operator = False
        self.started_t: float | None = None
        self.listeners: list[Callable[[Mission, MissionEvent], None]] = []
        self._refused: str | None = None
        self._nav_lost_since: float | None = None
        self.held: Held | None = None
        self.waiting: Waiting | None = None
        self._reference = ContinuousReference()
        self._model = _Model(self)
        self.machine = build(self._model, legs)
        self.machine.after_state_change = [self._record]
        self._active_names = api_names(self._model.state, legs)

    # ---- what it is

    @property
    def active_states(self) -> list[str]:
        return list(self._active_names)

    @property
    def state(self) -> str:
        return self._active_names[0]

    @property
    def phase(self) -> str:
        """The phase's name beneath any Hold or WaitForTraffic: 'Transit1' while on Hold in it."""
        return next(name for name in self._active_names if name not in INTERRUPTIONS)

    @property
    def terminal(self) -> bool:
        return self.state in TERMINAL

    @property
    def running(self) -> bool:
        return self.started_t is not None and not self.terminal

    @property
    def _phase(self) -> Phase | None:
        return self.active.get("phase")

    @property
    def plan(self) -> Trajectory | None:
        """The trajectory the vessel is tracking now (a transit plan or the docking plan in use), if any."""
        return None if self._phase is None else self._phase.trajectory

    @property
    def guard(self) -> AtRest | None:
        """The at-rest guard the phase now running ends on, if any."""
        return None if self._phase is None else self._phase.guard

    @property
    def plan_offset_s(self) -> float:
        """The plan's time less bus time: a transit plan keeps its planner's clock (from 0, and a
        pause shifts it), a docking plan is stamped on the bus clock (0)."""
        return 0.0 if self._phase is None else self._phase.plan_offset_s

    @property
    def needs_lidar(self) -> bool:
        """A docking phase runs: its planner's obstacle points are the lidar's (missions.perception)."""
        return isinstance(self._phase, DockingPhase)

    @property
    def convex_set(self) -> ConvexSet | None:
        """The convex set the docking plan in use keeps the footprint in, or None when no docking phase plans."""
        return None if self._phase is None else self._phase.convex_set

    @property
    def situations(self) -> tuple[TargetSituation, ...]:
        """Each target's COLREGs situation as the running transit's collision avoidance last read them;
        () when no transit classifies any."""
        return () if self._phase is None else self._phase.situations

    @property
    def moving(self) -> bool:
        """A phase that moves the vessel is running (Hold interrupts only these)."""
        return self.running and self._phase is not None and self._phase.moves

    def describe(self) -> dict:
        return describe(self.machine, self._model, self.legs)

    # ---- commands

    def start(self, now: float, nav) -> Refusal | None:
        if self.state != "Ready" or self.started_t is not None:
            return Refusal(f"Mission {self.id} is {self.state}, not Ready; only a Ready mission starts.")
        self.ctx.now, self.ctx.nav = now, nav
        # A transit first leg (a waypoint mission) waits for the plan this start begins, as Transit1
        # waits in a crossing: its entry is the join, not a precondition of starting.
        first = [] if self.legs[0].kind is LegKind.TRANSIT else [self.phases[self.legs[0].state]]
        for phase in (*first, *self._first_plan()):
            refusal = phase.check(self.ctx)
            if refusal is not None:
                return refusal
        self.started_t, self.ctx.started = now, True
        self._fire("start")
        self._emit("info", f"Mission {self.id} started.")
        return None

    def safe_mode(self, now: float, reason: str) -> None:
        self.ctx.now = now
        self.error = f"Safe mode: {reason}"
        self._fire("safe_mode")
        self._emit("warning", self.error)

    def abort(self, now: float, reason: str, by_operator: bool = False) -> Refusal | None:
        if self.terminal:
            return Refusal(f"Mission {self.id} is {self.state}; there is nothing to abort.")
        self.ctx.now = now
        self.ended_by_operator = by_operator
        self._fail(reason, trigger="abort")
        return None

    def rearm(self, now: float) -> None:
        self.ctx.now = now
        self.ended_by_operator = True
        self.error = "Aborted: the operator re-armed the vessel from safe mode."
        self._fire("rearm")
        self._emit("info", self.error)

    def hold(self, now: float, reason: str, for_operator: bool = False) -> None:
        """Hold station where the vessel is, the phase running interrupted (missions.responses); a
        Hold already under way goes on as it began."""
        if self.held is not None or not self.moving:
            return
        self.ctx.now = now
        interrupted = self.phase
        self.held = Held(now, reason, for_operator, Setpoint.hold(self.ctx.eta) if self.ctx.nav_fresh else None)
        self._fire("hold")
        until = "an operator resumes it" if for_operator else "it is rectified"
        self._emit("warning", f"Hold in {interrupted}: {reason.rstrip('.')}; {interrupted} resumes once {until}.")

    def resume(self, now: float) -> Refusal | None:
        """End the Hold: the interrupted phase is replanned from the pose now and goes on."""
        if self.held is None:
            return Refusal(f"Mission {self.id} is {self.state}, not on Hold; there is nothing to resume.")
        self.ctx.now = now
        held_s, self.held = now - self.held.since, None
        self._fire("resume")
        phase = self.active["phase"]
        phase.resume(self.ctx, held_s)
        self._emit("info", f"{phase.name} resumes after {held_s:.0f} s on Hold, replanned from where the vessel held.")
        return None

    def stop(self, now: float, reason: str) -> None:
        """The minimum-risk stop (missions.responses): the mission fails now and the vessel idles."""
        self.ctx.now = now
        self._fail(
            f"{self.phase}: {reason.rstrip('.')}; minimum-risk stop: the mission ends, DP holds the vessel "
            "where it is and the operator takes over."
        )

    # ---- the 10 Hz step

    def tick(self, now: float, nav) -> Setpoint | None:
        """Advance the mission at bus time `now`; returns the setpoint to track (None: idle), continuous
        in pose and velocity whatever the phases hand over (missions.continuity)."""
        setpoint, anchored = self._step(now, nav)
        return self._reference(now, setpoint, anchored)

    def _step(self, now: float, nav) -> tuple[Setpoint | None, bool]:
        ctx = self.ctx
        ctx.now, ctx.nav = now, nav
        if not ctx.nav_fresh:
            return self._without_nav(now), False
        if self._nav_lost_since is not None:
            paused = now - self._nav_lost_since
            self._nav_lost_since = None
            self.active["phase"].pause(paused)
            self._fire("nav_restored")
            then = f"{self.phase} resumes" if self.held is None else "the Hold goes on until it is rectified"
            self._emit("info", f"Navigation is back after {paused:.1f} s; {then}.")
        setpoint, anchored = None, False
        held = self.held
        if held is not None and now - held.since > config.HOLD_FAIL_S:
            self._fail(f"Hold: {held.reason.rstrip('.')}, for more than {config.HOLD_FAIL_S:g} s.")
            return None, False
        if held is not None and held.setpoint is None:  # held without navigation: hold where it is now
            self.held = held = replace(held, setpoint=Setpoint.hold(ctx.eta))
        if held is None:
            self._look_out(now)
        stopped = held or self.waiting
        for region in ("planning",) if stopped is not None else ("planning", "phase"):
            phase = self.active.get(region)
            if phase is not None and not self.terminal:
                step = phase.update(ctx)
                if region == "phase":
                    setpoint, anchored = step.setpoint, step.anchored
                self._handle(step)
        if stopped is not None and not self.terminal:
            return stopped.setpoint, False
        return (None if self.terminal else setpoint), anchored

    def _look_out(self, now: float) -> None:
        """Issue 21 item 2 (missions.lookout): wait, holding the pose, while a target's path enters the
        footprint the phase still means to sweep; go on, replanned from there, once none has for
        TRAFFIC_CLEAR_S; fail if the way stays blocked for TRAFFIC_WAIT_FAIL_S."""
        phase, ctx, waiting = self._phase, self.ctx, self.waiting
        ahead = phase.ahead(ctx) if phase is not None and self.running else None
        if phase is None or ahead is None:
            return
        target = (  # with no traffic about, no footprint is built at 10 Hz
            crossing(ctx.traffic, swept(ahead, config.LOOKOUT_MARGIN_M), config.LOOKOUT_HORIZON_S)
            if ctx.traffic
            else None
        )
        if waiting is None:
            if target is not None:
                self.waiting = Waiting(now, target.id, now, Setpoint.hold(ctx.eta))
                self._fire("give_way")
                self._emit("warning", f"{phase.name} waits for {target.id}: its course crosses the way ahead.")
        elif target is not None:
            self.waiting = replace(waiting, target=target.id, seen_t=now)
            if now - waiting.since > config.TRAFFIC_WAIT_FAIL_S:
                self._fail(
                    f"{phase.name}: {target.id} has been in the way for more than {config.TRAFFIC_WAIT_FAIL_S:g} s."
                )
        elif now - waiting.seen_t >= config.TRAFFIC_CLEAR_S:
            waited_s, self.waiting = now - waiting.since, None
            self._fire("passed")
            phase.resume(ctx, waited_s)
            self._emit("info", f"{phase.name} goes on after {waited_s:.0f} s: {waiting.target} has passed.")

    def _without_nav(self, now: float) -> Setpoint | None:
        """Issue 7: navigation lost > 1 s -> hold position and say so; for too long -> fail, holding."""
        if self._nav_lost_since is None:
            self._nav_lost_since = now
            self._fire("nav_lost")
            self._emit(
                "warning",
                f"Navigation lost for more than {config.NAV_LOST_AFTER_S:g} s; holding position in {self.phase}.",
            )
        elif now - self._nav_lost_since > config.NAV_LOST_FAIL_S:
            self._fail(f"{self.phase}: navigation lost for more than {config.NAV_LOST_FAIL_S:g} s.")
            return None
        return None if self.ctx.nav is None else Setpoint.hold(self.ctx.eta)

    def _handle(self, step: Step) -> None:
        if step.event:
            self._emit("warning", step.event)
        if step.trigger == "fail":
            self._fail(step.reason)
        elif step.trigger is not None:
            if step.reason:
                self._emit("warning", step.reason)
            self._fire(step.trigger)

    def _fail(self, reason: str, trigger: str = "fail") -> None:
        self.error = reason
        self._fire(trigger)
        self._emit("error", reason)

    # ---- machine callbacks

    def _fire(self, trigger: str) -> None:
        self._model.trigger(trigger)

    def _admit(self, source: str, dest: str) -> bool:
        """The transactional switch: the new phase enters first; if it refuses, the old one stays."""
        new, old = self._phase_at(dest), self._phase_at(source)
        refusal = new.enter(self.ctx) if new is not None else None
        if refusal is not None:
            if refusal.reason != self._refused:  # said once, not at 10 Hz
                self._refused = refusal.reason
                self._emit("info", refusal.reason)
            return False
        self._refused = None
        if old is not None:
            old.exit(self.ctx)
            self.active.pop(old.region, None)
        if new is not None:
            self.active[new.region] = new
        return True

    def _phase_at(self, path: str) -> Phase | None:
        return next((self.phases[p] for p in path.split(".") if p in self.phases), None)

    def _leave_crossing(self) -> None:
        self.waiting = None
        for phase in self.active.values():
            phase.exit(self.ctx)
        self.active.clear()

    def _record(self, _event) -> None:
        self._active_names = api_names(self._model.state, self.legs)
        now, names = self.ctx.now, self._active_names
        for entry in self.history:
            if entry.left_t is None and entry.state not in names:
                entry.left_t = now
        open_states = {e.state for e in self.history if e.left_t is None}
        self.history += [HistoryEntry(name, now) for name in names if name not in open_states]

    def _first_plan(self) -> list[Phase]:
        return [p for p in self.phases.values() if p.region == "planning"][:1]

    def _emit(self, level: Literal["info", "warning", "error"], message: str) -> None:
        event = MissionEvent(self.ctx.now, level, message)
        for listener in self.listeners:
            listener(self, event)
