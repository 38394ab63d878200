"""Every parameter of the vessel-side motion control, in one place: the thesis's values, cited, and
the values chosen here, each marked as a choice."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np


@dataclass(frozen=True)
class DPGains:
    """PID gains of the DP controller; each element maps to N or N m (Paper E §3.4)."""

    kp: tuple[float, float, float]
    ki: tuple[float, float, float]
    kd: tuple[float, float, float]
    integral_limit: tuple[float, float, float]
    """Anti-windup: bound on the integral term's contribution, N, N, N m."""

    def __post_init__(self):
        # R(psi) commutes with K only if the north and east gains are equal; the controller's
        # body-frame form of eq. (11) relies on it.
        for name in ("kp", "ki", "kd"):
            k = getattr(self, name)
            if k[0] != k[1]:
                raise ValueError(f"DPGains.{name} must have equal surge and sway gains, not {k[0]} and {k[1]}.")


PAPER_E_GAINS = DPGains(
    kp=(100.0, 100.0, 200.0), ki=(10.0, 10.0, 20.0), kd=(1000.0, 1000.0, 1500.0), integral_limit=(150.0, 150.0, 200.0)
)
"""Paper E §3.4: K_p, K_i, K_d and the anti-windup limits ±(150 N, 150 N, 200 N m)."""

CRUISE_GAINS = DPGains(
    kp=(100.0, 100.0, 1000.0),
    ki=PAPER_E_GAINS.ki,
    kd=(1000.0, 1000.0, 5000.0),
    integral_limit=PAPER_E_GAINS.integral_limit,
)
"""Choice: Paper E's gains with a stiffer heading loop for transit speed (K_p 200 -> 1000 N m/rad,
K_d 1500 -> 5000 N m s/rad). With Paper E's own, the heading limit-cycles by ±50-60° with a period of
about a minute at a transit's 1.3 m/s, the Munk moment (m22 - m11) u v outgrowing K_p ψ~, and the
position error reaches 3.4 m (Paper H's Brattøra crossing with Paper F's plans, measured); Paper E
§4 itself finds them "poorly tuned for heading and yaw rate at speed"."""


@dataclass(frozen=True)
class GainSchedule:
    """DP gains scheduled on the reference's speed |(u_d, v_d)|: `slow` up to speeds[0], `fast` from
    speeds[1], K_p and K_d linear in between. K_i and the anti-windup limits are one for both, so the
    integral means the same at every speed."""

    slow: DPGains
    fast: DPGains
    speeds: tuple[float, float]  # m/s

    def __post_init__(self):
        if self.slow.ki != self.fast.ki or self.slow.integral_limit != self.fast.integral_limit:
            raise ValueError("GainSchedule needs the same ki and integral_limit at both ends; schedule kp and kd only.")

    def at(self, speed: float) -> tuple[np.ndarray, np.ndarray]:
        """K_p and K_d at this reference speed (m/s)."""
        w = float(np.interp(speed, self.speeds, (0.0, 1.0)))
        kp, kd = (
            (1.0 - w) * np.asarray(getattr(self.slow, k)) + w * np.asarray(getattr(self.fast, k)) for k in ("kp", "kd")
        )
        return kp, kd


DP_GAINS = GainSchedule(slow=PAPER_E_GAINS, fast=CRUISE_GAINS, speeds=(0.5, 1.0))
"""Choice: Paper E's gains at rest and at berthing speeds, where Paper E tuned them; CRUISE_GAINS from
1 m/s: a transit's speeds (Paper F's plans cruise at 1.3 m/s) and the docking MPC's bound (|u|, |v|
<= 1 m/s, Paper E §3.3), which the long Brattøra undock and dock legs reach; linear in between.
Scheduled on the reference's speed rather than the measured one, so the gains follow the plan and
not the noise."""

LOOP_PERIOD_S = 0.1
"""Paper E §4: the DP controller runs, and is fed its reference, at 10 Hz."""

STALE_AFTER_S = 1.0
"""Choice (issue 3): navigation or a reference older than this is lost, and the vessel holds position."""

REFERENCE_LATENCY_S = 0.3
"""Choice: wall seconds a live mission runner's reference may come late at numeric time scales, so
a reference is lost only once older than STALE_AFTER_S of sim time and this much wall time (both
clocks, as the thrusters' command timeout, sim/config.py). At x10 one second of sim time is 0.1 s of
wall time, and the runner, in the backend's process beside the planners, the WebSocket stream and
the recorder, went that long between ticks a dozen times a transit on the two-core development
machine: the vessel held at each, and at worst never left its start. At x1 and below, and in
lockstep ('max', where the clock waits for the runner), the limit stays STALE_AFTER_S."""

WIND_FEEDFORWARD_FADE_M_S = 1.0
"""Choice: the wind's load is fed forward in full while the reference is at rest, less as it speeds
up, and not at all from this speed, where DP_GAINS are the cruise gains (control.dp). At rest and at
berthing speeds Paper E's integral limit leaves a beam wind above some 6 m/s unmet beside a quay;
at a transit's speed, fed forward, the load changed which way the pods came round at
the start of Paper H's first transit: through the beam, one pushing, 44° off its heading and 2.06 m
off its plan (0.92 m and 12° without; 0.91 m and 11° with this fade). Fading out by 0.2 m/s
instead, an undocking in 8.6 m/s touched its quay."""

WIND_STALE_AFTER_S = 3.0
"""Choice: a wind measurement older than this (three of the simulator's once-a-second messages) is
lost, and DP goes on without its feed-forward (control.dp), on the integral alone."""

NAV_JUMP_M = 5.0
"""Choice: a fix this far from the last one (50 m/s at 10 Hz, twenty times milliAmpere's top speed)
is not motion but a new start, a simulator reset or a receiver's recovery: a hold begins afresh
there, with the integral cleared, instead of dragging the vessel back to where it was."""

INPUT_WAIT_S = 1.0
"""Choice: at time scale 'max', wall seconds a tick waits for its instant's navigation (and, while a
reference streams, its sample) before going on with what it has; as long as the mission runner's
wait for its navigation (missions.runner.NAV_WAIT_S), since navigation comes through the observer, a
hop more than the simulator's own (0.2 s was too short under load: docs/tuning.md)."""

FORCE_EPS_N = 1e-3
"""Choice: a thruster asked for less than this has no direction to point in, so it keeps its azimuth
(or turns towards where it will be needed) instead of chasing the direction of rounding noise."""
