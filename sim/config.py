"""Every value the simulator chooses (none of these come from the thesis), in one place."""

from __future__ import annotations

from dataclasses import dataclass, field

from sim.lidar import LidarConfig

STEP_S = 0.05
"""Choice: fixed RK4 step. Halving it changes a 60 s trajectory by < 1e-4 relative (tests/sim)."""

OUTPUT_PERIOD_S = 0.1
"""Choice: nav, actuator state and clock at 10 Hz sim time (CONTRACT.md asks >= 10 Hz)."""

WIND_PERIOD_S = 1.0
"""Choice: the world's wind is published once a second."""

GUST_TIME_CONSTANT_S = 4.0
"""Choice: gusts are a first-order Gauss-Markov process on the wind speed with this time constant."""

LOCKSTEP_TIMEOUT_S = 5.0
"""Choice: at time scale 'max', a participant that has not acted within this much wall time is
dropped from the lockstep (with a warning) so a crashed controller cannot freeze the world."""

MAX_TIME_SCALE = 1000.0
"""Choice: the largest numeric time scale; faster than this, ask for 'max'."""


@dataclass(frozen=True)
class GnssNoise:
    """Choice: navigation noise, standard deviations. Zero by default (a perfect RTK fix); the
    milliAmpere's dual-antenna RTK GNSS is good to about 0.02 m and 0.1 deg."""

    position_m: float = 0.0
    heading_rad: float = 0.0
    velocity_m_s: float = 0.0


@dataclass(frozen=True)
class SimConfig:
    step_s: float = STEP_S
    output_period_s: float = OUTPUT_PERIOD_S
    seed: int = 0
    lidar: LidarConfig | None = None
    """Scan and publish lidar with the other outputs when set: 10 Hz, the Velodyne VLP-16's rate
    (Paper G Table 1). A scan costs about a millisecond, so runs that need none leave it off."""
    gnss_noise: GnssNoise = field(default_factory=GnssNoise)
