"""The vessel-side control node: DP controller and thrust allocation at 10 Hz on the bus clock.

    ControlNode(bus, vessel)   subscribes to nav, reference and the clock; publishes actuators/cmd

On every clock tick due (one per LOOP_PERIOD_S) it takes the latest navigation and reference,
computes tau (control.dp), allocates it (control.allocation) and publishes the command, then acks
the tick so that at time scale 'max' the lockstep clock waits for it. Modes, each entry announced
on the vessel's event key:

    TRACK        fresh navigation and reference: track the reference
    HOLD         no reference for > STALE_AFTER_S (or none yet): hold the pose where this began
    HOLD_NO_NAV  no navigation for > STALE_AFTER_S: hold the last known pose as if at rest there,
                 so only the integral's disturbance estimate acts, not a stale velocity error
"""

from __future__ import annotations

import enum
import threading

import numpy as np

from bus import keys
from bus.messages import ActuatorCmd, Clock, ClockAck, Event, Nav, Reference, ThrusterCommand
from bus.session import Bus
from control.allocation import Allocation, allocate
from control.config import LOOP_PERIOD_S, STALE_AFTER_S
from control.dp import DPController, Setpoint

SOURCE = "control"
EPS_S = 1e-9


class Mode(enum.Enum):
    TRACK = "Tracking the reference."
    HOLD = f"Holding position: no reference for more than {STALE_AFTER_S:g} s."
    HOLD_NO_NAV = f"Holding position: no navigation for more than {STALE_AFTER_S:g} s."


class ControlNode:
    def __init__(self, bus: Bus, vessel: str, controller: DPController | None = None):
        self.bus, self.vessel = bus, keys.check_vessel_id(vessel)
        self.controller = controller or DPController()
        self.participant = f"{SOURCE}-{vessel}"
        self.mode: Mode | None = None
        self.allocation: Allocation | None = None
        self._hold: Setpoint | None = None
        self._nav: Nav | None = None
        self._reference: Reference | None = None
        self._next_tick = 0.0
        self._lock = threading.Lock()
        bus.subscribe(keys.nav(vessel), Nav, self._on_nav)
        bus.subscribe(keys.reference(vessel), Reference, self._on_reference)
        bus.subscribe(keys.CLOCK, Clock, self._on_clock)

    def close(self) -> None:
        """Leave the lockstep, so the clock does not wait for a node that is gone."""
        self.bus.publish(keys.CLOCK_ACK, ClockAck(participant=self.participant, t=self._next_tick,
                                                  period=LOOP_PERIOD_S, leave=True))

    def _on_nav(self, _key: str, nav: Nav) -> None:
        if not nav.valid:  # a receiver without a fix says so; its numbers are not navigation
            return
        with self._lock:
            self._nav = nav

    def _on_reference(self, _key: str, reference: Reference) -> None:
        with self._lock:
            self._reference = reference

    def _on_clock(self, _key: str, clock: Clock) -> None:
        if clock.t + EPS_S < self._next_tick:
            return
        self._next_tick = clock.t + LOOP_PERIOD_S
        self.step(clock.t)
        self.bus.publish(keys.CLOCK_ACK, ClockAck(participant=self.participant, t=clock.t, period=LOOP_PERIOD_S))

    def step(self, now: float) -> ActuatorCmd | None:
        """One control period at bus time `now`: publishes and returns the command (none until the
        first navigation arrives)."""
        with self._lock:
            nav, reference = self._nav, self._reference
        if nav is None:
            return None
        eta = np.array([nav.north, nav.east, nav.psi])
        nu = np.array([nav.u, nav.v, nav.r])
        if now - nav.t > STALE_AFTER_S:
            mode, nu = Mode.HOLD_NO_NAV, np.zeros(3)
        elif reference is None or now - reference.t > STALE_AFTER_S:
            mode = Mode.HOLD
        else:
            mode = Mode.TRACK
        if mode is not self.mode:
            self._enter(mode, now, eta)
        setpoint = self._hold if mode is not Mode.TRACK else Setpoint(
            eta=np.array([reference.north, reference.east, reference.psi]),
            nu=np.array([reference.u, reference.v, reference.r]),
            nu_dot=np.array([reference.u_dot, reference.v_dot, reference.r_dot]))
        tau = self.controller.calc_tau_from_tracking_error(eta, nu, setpoint, LOOP_PERIOD_S)
        self.allocation = allocate(tau, self.allocation, LOOP_PERIOD_S)
        command = ActuatorCmd(t=now, source=SOURCE, thrusters=tuple(
            ThrusterCommand(force=f, azimuth=a) for f, a in zip(self.allocation.force, self.allocation.azimuth)))
        self.bus.publish(keys.actuators_cmd(self.vessel), command)
        return command

    def _enter(self, mode: Mode, now: float, eta: np.ndarray) -> None:
        self.mode = mode
        self._hold = Setpoint.hold(eta)
        level = "info" if mode is Mode.TRACK else "warning"
        self.bus.publish(keys.event(self.vessel), Event(t=now, level=level, source=SOURCE, message=mode.value))
