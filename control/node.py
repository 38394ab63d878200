"""The vessel-side control node: DP controller and thrust allocation at 10 Hz on the bus clock.

    ControlNode(bus, vessel)   subscribes to nav, reference and the clock; publishes actuators/cmd

On every clock tick due (one per LOOP_PERIOD_S) it takes the latest navigation and reference (and
the wind, `ferry/world/wind`, for the feed-forward while it is fresh), computes tau (control.dp),
allocates it (control.allocation) and publishes the command, then acks the tick so that at time
scale 'max' the lockstep clock waits for it. Modes, each entry announced
on the vessel's event key:

    TRACK        fresh navigation and reference: track the reference
    HOLD         no reference for > STALE_AFTER_S (or none yet; faster than real time, for
                 > REFERENCE_LATENCY_S of wall time too): hold the pose where this began
    HOLD_NO_NAV  no navigation for > STALE_AFTER_S: hold the last known pose as if at rest there,
                 so only the integral's disturbance estimate acts, not a stale velocity error
    IDLE         the vessel mode (`ferry/{vessel}/mode`) is idle: hold the pose where this began,
                 whatever references still arrive; on a switch to auto, until the first reference
                 (for up to STALE_AFTER_S)
    MANUAL       the vessel mode is safe: no DP; a dead-man command (`ferry/{vessel}/manual`) is
                 allocated as it is for its hold_s from the first tick that has it (vessel time, so
                 the sender's clock does not matter), otherwise the thrusters idle at zero force

A reference is one sample of a trajectory at its time t; the node tracks the newest sample not
from the future, so a mission runner may publish one period ahead and never race the tick.

Its heartbeat (`ferry/{vessel}/heartbeat/control`, bus.heartbeat) carries the last tick it acted on,
the vessel mode it obeyed then and its Mode's sentence; it beats at once after the first tick that
obeys a new vessel mode, so a watcher waiting for safe mode knows when DP is off.
"""

from __future__ import annotations

import enum
import threading
from collections import deque

import numpy as np

from bus import keys
from bus.events import EventLog
from bus.heartbeat import Heartbeats
from bus.messages import (
    ActuatorCmd,
    Clock,
    ManualCommand,
    Nav,
    Reference,
    ThrusterCommand,
    TimeScale,
    VesselMode,
    VesselModeName,
    Wind,
)
from bus.session import Bus
from bus.ticks import EPS_S, Participant, sim_seconds_at_least
from control.allocation import Allocation, allocate
from control.config import (
    INPUT_WAIT_S,
    LOOP_PERIOD_S,
    NAV_JUMP_M,
    REFERENCE_LATENCY_S,
    STALE_AFTER_S,
    WIND_STALE_AFTER_S,
)
from control.dp import DPController
from control.wire import from_reference
from vessel.setpoint import Setpoint

SOURCE = "control"
MANUAL_SOURCE = "manual"
REFERENCES_KEPT = 4
"""The last few reference samples, enough to pick the one due now when the next is already in."""
NO_NAVIGATION_YET = "Waiting for the first navigation: no command sent yet."


class Mode(enum.Enum):
    TRACK = "Tracking the reference."
    HOLD = f"Holding position: no reference for more than {STALE_AFTER_S:g} s."
    HOLD_NO_NAV = f"Holding position: no navigation for more than {STALE_AFTER_S:g} s."
    IDLE = "Holding position: the vessel is idle."
    MANUAL = "Safe mode: DP is off and the thrusters take manual commands only."


def reference_stale_after_s(time_scale: TimeScale) -> float:
    """Sim seconds after which a reference is lost at this time scale: STALE_AFTER_S, and at numeric
    scales never less than REFERENCE_LATENCY_S of wall time (control/config.py)."""
    return sim_seconds_at_least(STALE_AFTER_S, REFERENCE_LATENCY_S, time_scale)


class ControlNode:
    def __init__(self, bus: Bus, vessel: str, controller: DPController | None = None):
        self.bus, self.vessel = bus, keys.check_vessel_id(vessel)
        self.controller = controller or DPController()
        self.events = EventLog(bus, vessel, SOURCE)
        self.mode: Mode | None = None
        self.allocation: Allocation | None = None
        self._hold: Setpoint | None = None
        self._last_eta: np.ndarray | None = None
        self._nav: Nav | None = None
        self._references: deque[Reference] = deque(maxlen=REFERENCES_KEPT)
        self._vessel_mode: VesselModeName = "auto"
        self._obeyed: VesselModeName = "auto"  # the vessel mode of the last tick it acted on
        self._acted_t = 0.0
        self._auto_since: float | None = None  # bus time the vessel mode last turned auto (None: from the start)
        self._manual: ManualCommand | None = None
        self._manual_since: float | None = None
        self._heard_t = -1.0  # the latest navigation message's time, valid or not
        self._wind: Wind | None = None
        self._reference_stale_s = STALE_AFTER_S  # at the clock's time scale (reference_stale_after_s)
        self._lock = threading.Lock()
        self.lockstep = Participant(bus, f"{SOURCE}-{vessel}", LOOP_PERIOD_S, INPUT_WAIT_S, self._lock)
        bus.subscribe(keys.nav(vessel), Nav, self._on_nav)
        bus.subscribe(keys.reference(vessel), Reference, self._on_reference)
        bus.subscribe(keys.mode(vessel), VesselMode, self._on_vessel_mode)
        bus.subscribe(keys.manual(vessel), ManualCommand, self._on_manual)
        bus.subscribe(keys.WIND, Wind, lambda _key, wind: setattr(self, "_wind", wind))
        bus.subscribe(keys.CLOCK, Clock, self._on_clock)
        self.heartbeats = Heartbeats(bus, vessel, SOURCE, self._heartbeat)

    @property
    def vessel_mode(self) -> str:
        """The vessel mode last heard on `ferry/{vessel}/mode` (auto until one is)."""
        return self._vessel_mode

    def close(self) -> None:
        """Stop the heartbeat and leave the lockstep, so the clock does not wait for a node that is gone."""
        self.heartbeats.close()
        self.lockstep.leave()

    def _heartbeat(self) -> dict:
        detail = NO_NAVIGATION_YET if self.mode is None else self.mode.value
        return {"t": self._acted_t, "vessel_mode": self._obeyed, "detail": detail}

    def _on_nav(self, _key: str, nav: Nav) -> None:
        with self.lockstep.arriving():
            self._heard_t = nav.t
            if nav.valid:  # a receiver without a fix says so; its numbers are not navigation
                self._nav = nav

    def _on_reference(self, _key: str, reference: Reference) -> None:
        with self.lockstep.arriving():
            self._references.append(reference)

    def _on_vessel_mode(self, _key: str, mode: VesselMode) -> None:
        with self._lock:
            if mode.mode != self._vessel_mode:
                self._manual = None  # a command given in an earlier safe mode must not act in a later one
                if mode.mode == "auto":
                    self._auto_since = mode.t
            self._vessel_mode = mode.mode

    @property
    def manual(self) -> ManualCommand | None:
        """The manual command the node holds (it acts only in safe mode)."""
        return self._manual

    def _on_manual(self, _key: str, command: ManualCommand) -> None:
        with self._lock:
            self._manual, self._manual_since = command, None

    def _reference_at(self, now: float) -> Reference | None:
        due = [r for r in self._references if r.t <= now + EPS_S]
        return max(due, key=lambda r: r.t) if due else None

    def _on_clock(self, _key: str, clock: Clock) -> None:
        tick = self.lockstep.due(clock.t)
        if tick is None:
            return
        if tick.restarted:  # a new world (its navigation came before its clock): the old references go
            with self._lock:
                self._references.clear()
            self.mode, self._last_eta = None, None
            self.controller.reset()
        self._reference_stale_s = reference_stale_after_s(clock.time_scale)
        if clock.time_scale == "max":
            self._wait_for_inputs(clock.t)
        self.step(clock.t)
        self.lockstep.ack(clock.t)

    def _wait_for_inputs(self, now: float) -> None:
        """This tick's navigation and, from a streaming reference source (a mission runner, one period
        ahead; its last sample is the tick before's), this tick's sample (bus.ticks.Participant)."""
        self.lockstep.wait_for(lambda: self._heard_t >= now - EPS_S)
        self.lockstep.wait_for(lambda: not self._streaming_behind(now))

    def _streaming_behind(self, now: float) -> bool:
        last = self._references[-1].t if self._references else -1.0
        return self._vessel_mode == "auto" and now - LOOP_PERIOD_S - EPS_S <= last < now - EPS_S

    def step(self, now: float) -> ActuatorCmd | None:
        """One control period at bus time `now`: publishes and returns the command (none until the
        first navigation arrives, unless in safe mode, which needs no navigation), then beats at once
        if it obeyed another vessel mode than at the tick before."""
        with self._lock:
            nav, reference, vessel_mode, manual = self._nav, self._reference_at(now), self._vessel_mode, self._manual
            auto_since = self._auto_since
        if vessel_mode == "safe":
            command = self._manual_step(now, manual)
        else:
            command = self._dp_step(now, nav, reference, vessel_mode, auto_since)
        changed = vessel_mode != self._obeyed
        self._acted_t, self._obeyed = now, vessel_mode
        if changed:
            self.heartbeats.beat()
        return command

    def _dp_step(
        self, now: float, nav: Nav | None, reference: Reference | None, vessel_mode: str, auto_since: float | None
    ) -> ActuatorCmd | None:
        """DP in auto or idle: track, hold or idle, as the navigation and the references allow."""
        if nav is None:
            return None
        eta = np.array([nav.north, nav.east, nav.psi])
        nu = np.array([nav.u, nav.v, nav.r])
        if now - nav.t > STALE_AFTER_S:
            mode, nu = Mode.HOLD_NO_NAV, np.zeros(3)
        elif vessel_mode == "idle":
            mode = Mode.IDLE
        elif reference is not None and now - reference.t <= self._reference_stale_s:
            mode = Mode.TRACK
        elif self.mode is Mode.IDLE and auto_since is not None and now - auto_since <= STALE_AFTER_S:
            # A mission has just started: its first reference is a tick away, so the idle hold goes on,
            # unannounced, rather than a "no reference for more than 1 s" that is not so.
            mode = Mode.IDLE
        else:
            mode = Mode.HOLD
        jumped = self._last_eta is not None and np.hypot(*(eta[:2] - self._last_eta[:2])) > NAV_JUMP_M
        self._last_eta = eta
        if jumped:
            self.controller.reset()
        if mode is not self.mode or jumped:
            self._enter(mode, now, eta)
        setpoint = self._hold if mode is not Mode.TRACK or reference is None else from_reference(reference)
        assert setpoint is not None  # _enter made the hold when this mode began
        tau = self.controller.calc_tau_from_tracking_error(eta, nu, setpoint, LOOP_PERIOD_S, self._wind_at(now))
        return self._command(now, tau, SOURCE)

    def _wind_at(self, now: float) -> tuple[float, float] | None:
        """The measured wind [north, east] (m/s) if it is fresh: a silent anemometer leaves the integral alone."""
        wind = self._wind
        if wind is None or not -EPS_S <= now - wind.t <= WIND_STALE_AFTER_S:
            return None
        return wind.north, wind.east

    def _manual_step(self, now: float, manual: ManualCommand | None) -> ActuatorCmd:
        if self.mode is not Mode.MANUAL:
            self._enter(Mode.MANUAL, now, None)
            self.controller.reset()  # DP's disturbance estimate means nothing after manual control
        with self._lock:
            if manual is not None and manual is self._manual and self._manual_since is None:
                self._manual_since = now
            since = self._manual_since
        if manual is not None and since is not None and now < since + manual.hold_s:
            tau = np.array([manual.surge, manual.sway, manual.yaw])
        else:
            tau = np.zeros(3)
        return self._command(now, tau, MANUAL_SOURCE)

    def _command(self, now: float, tau: np.ndarray, source: str) -> ActuatorCmd:
        self.allocation = allocate(tau, self.allocation, LOOP_PERIOD_S)
        command = ActuatorCmd(
            t=now,
            source=source,
            thrusters=tuple(  # pyright: ignore[reportArgumentType]  # two thrusters; pydantic checks the count
                ThrusterCommand(force=f, azimuth=a)
                for f, a in zip(self.allocation.force, self.allocation.azimuth, strict=True)
            ),
        )
        self.bus.publish(keys.actuators_cmd(self.vessel), command)
        return command

    def _enter(self, mode: Mode, now: float, eta: np.ndarray | None) -> None:
        self.mode = mode
        self._hold = None if eta is None else Setpoint.hold(eta)
        level = "info" if mode in (Mode.TRACK, Mode.IDLE) else "warning"
        self.events.publish(now, level, mode.value)
