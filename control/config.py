"""Every parameter of the vessel-side motion control, in one place: the thesis's values, cited, and
the values chosen here, each marked as a choice."""

from __future__ import annotations

from dataclasses import dataclass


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


PAPER_E_GAINS = DPGains(kp=(100.0, 100.0, 200.0), ki=(10.0, 10.0, 20.0), kd=(1000.0, 1000.0, 1500.0),
                        integral_limit=(150.0, 150.0, 200.0))
"""Paper E §3.4: K_p, K_i, K_d and the anti-windup limits ±(150 N, 150 N, 200 N m)."""

LOOP_PERIOD_S = 0.1
"""Paper E §4: the DP controller runs, and is fed its reference, at 10 Hz."""

STALE_AFTER_S = 1.0
"""Choice (issue 3): navigation or a reference older than this is lost, and the vessel holds position."""

NAV_JUMP_M = 5.0
"""Choice: a fix this far from the last one (50 m/s at 10 Hz, twenty times milliAmpere's top speed)
is not motion but a new start, a simulator reset or a receiver's recovery: a hold begins afresh
there, with the integral cleared, instead of dragging the vessel back to where it was."""

INPUT_WAIT_S = 0.2
"""Choice: at time scale 'max', wall seconds a tick waits for its instant's navigation (and, while a
reference streams, its sample) before going on with what it has."""

FORCE_EPS_N = 1e-3
"""Choice: a thruster asked for less than this has no direction to point in, so it keeps its azimuth
(or turns towards where it will be needed) instead of chasing the direction of rounding noise."""
