"""Every value the navigation layer chooses (none of these come from the thesis), in one place: the
observer's (navigation.observer, navigation.node) and the AIS tracker's (TrackerConfig)."""

from __future__ import annotations

import math
from dataclasses import dataclass

ACCEL_SIGMA = 0.03
"""Choice: m/s2, the accelerometer's white noise per sample the filter assumes as its process noise:
the level of sim.config.SensorSettings.accel_sigma, a MEMS IMU on a small hull with its vibration
and the gravity that roll and pitch leak into it."""

GYRO_SIGMA = math.radians(0.05)
"""Choice: rad/s, the rate gyro's white noise per sample (as sim.config.SensorSettings.gyro_sigma)."""

COASTING_ACCEL_SIGMA = 0.5
"""Choice: m/s2, the process noise while no IMU sample is valid: the velocity is then held, and this
is about what milliAmpere's thrusters and a gust can change it by (0.5 m/s per second), so the
covariance says how little the held velocity is worth."""

COASTING_RATE_SIGMA = math.radians(5.0)
"""Choice: rad/s, the yaw rate's uncertainty while no gyro sample is valid (its 5 deg/s limit,
Paper E §3.3)."""

MIN_POSITION_STD_M = 0.001
"""Choice: the least position deviation the filter grants a fix, whatever the receiver says (a
millimetre): ideal sensors report zero, and a zero measurement covariance is singular."""

MIN_HEADING_STD = math.radians(0.001)
"""Choice: the same floor for the heading, rad."""

INITIAL_SPEED_STD = 0.1
"""Choice: m/s per axis, the velocity's deviation at a (re)start. A ferry starts its navigation at
rest (at a berth, or put there by a reset) or, after an outage, at the velocity it held, and 0.1 m/s
covers the drift of either; a larger prior lets the first fixes' noise into the velocity (at 0.5 m/s
the first 2 cm fixes made a 0.25 m/s spike in it, at 0.1 m/s 0.05 m/s: tests/navigation)."""

GATE_POSITION = 18.42
"""Choice: the innovation gate on a fix's position, the normalised innovation squared (Bar-Shalom,
Li and Kirubarajan 2001, §5.4): chi-square with 2 degrees of freedom at p = 1e-4, so one honest fix
in 10 000 (one every 17 minutes at 10 Hz) is skipped, and a 3 m jump on a 2 cm fix is far outside."""

GATE_HEADING = 15.14
"""Choice: the heading's gate: chi-square with 1 degree of freedom at p = 1e-4."""

ANNOUNCE_AFTER = 3
"""Choice: consecutive rejected fixes (0.3 s at 10 Hz) before a jump is announced, so that a single
unlucky fix (p = 1e-4 each) is skipped silently; three in a row by chance is p = 1e-12."""

ACCEPT_AFTER_S = 10.0
"""Choice: s a rejected offset must persist before the estimate moves to the GNSS. Coasting on the
IMU drifts about ½ b t², which for a MEMS accelerometer's bias of b = 0.01 m/s2 is 0.5 m after
10 s and 2 m after 20 s: past 10 s a GNSS that has stayed away is likelier right than the dead
reckoning (an RTK fix lost for a float solution, which stays offset for minutes)."""

VALID_POSITION_STD_M = 1.0
"""Choice: the estimate is navigation (Nav.valid) while its position deviation is at most this: at
more, it cannot keep the hull within the metre of water a docking leaves (Paper G's sets) and the
DP node holds as on lost navigation. Coasting on the IMU alone reaches it after about 30 s."""

VALID_HEADING_STD = math.radians(5.0)
"""Choice: the same bound on the heading, rad: 5 deg turns the hull's corner by 0.25 m."""

JOIN_WAIT_S = 0.2
"""Choice: wall seconds the node waits for the other sensor of an instant (GNSS and IMU come on
separate keys) before it steps with the one it has. The simulator sends both every instant, so in
lockstep this never runs out and a run is the same every time; it serves a real vessel whose GNSS
falls silent. As long as the DP node's wait for its navigation (control.config.INPUT_WAIT_S)."""


@dataclass(frozen=True)
class TrackerConfig:
    """Choices of the AIS tracker (navigation.tracking)."""

    accel_psd: float = 0.01
    """m^2/s^3, the process noise: the spectral density of the white acceleration of the constant-
    velocity model (Bar-Shalom et al. 2001 §6.2.2). Choice: 0.01, an acceleration of about 0.1 m/s^2
    sustained for a second, a harbour craft's gentle turn or speed change; a larger one lets the
    track follow a turn sooner but passes more of the position noise to the collision avoidance."""
    position_sigma_m: float = 3.0
    """m, the measurement noise of an AIS position: the target's own GNSS. Choice: 3 m, a small
    craft's uncorrected receiver (issue 18's must-show level)."""
    velocity_sigma_m_s: float = 0.1
    """m/s, the measurement noise of the velocity from an AIS report's SOG and COG (0.1 kn and 0.1 deg
    resolution, the target's GNSS velocity). Choice: 0.1 m/s, twice the SOG resolution."""
    initial_speed_sigma_m_s: float = 3.0
    """m/s, how little a new track knows of its velocity when its first report gives none. Choice:
    twice a harbour craft's speed."""
    timeout_s: float = 30.0
    """s, a track unheard this long is dropped, with an event, never extrapolated further. Choice:
    three reports at the slowest class A rate underway (10 s, ITU-R M.1371-5 Table 1), six at the
    5 s default: at 10 % loss a live target at 5 s is lost by chance once in 10^5 reports."""
    default_length_m: float = 10.0
    """m, a target's length until its static report (type 5) says otherwise. Choice: a harbour craft."""
    default_beam_m: float = 3.5
    """m, its beam likewise. Choice: the same craft's (0.35 of its length, as sim.traffic's)."""
