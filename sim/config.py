"""Every value the simulator chooses (none of these come from the thesis), in one place."""

from __future__ import annotations

import math
from dataclasses import dataclass, field

from sim.ais import AisConfig
from sim.lidar import LidarConfig

STEP_S = 0.05
"""Choice: fixed RK4 step. Halving it changes a 60 s trajectory by < 1e-4 relative (tests/sim)."""

OUTPUT_PERIOD_S = 0.1
"""Choice: sensors, actuator state and clock at 10 Hz sim time (CONTRACT.md asks >= 10 Hz). It is
the GNSS compass's rate too: the Vector VS330 (Paper H Table I) gives position and heading at 10 Hz
as standard (20 Hz is an option Hemisphere sells), and 10 Hz is the rate at which milliAmpere's
measurements reached its DP controller in Paper E's trials (Paper E §4). The IMU reports at the same
rate, each sample the mean over its period, as a faster IMU averaged down would."""

OBSTACLES_PERIOD_S = 1.0
"""Choice: the unmapped obstacles' ground truth is repeated once a second while there are any. The
wind goes with the sensors, at the output rate: it is the vessel's anemometer too, which DP feeds
forward (control.dp), and a wind a second old is a gust behind."""

GUST_TIME_CONSTANT_S = 4.0
"""Choice: gusts are a first-order Gauss-Markov process on the wind speed with this time constant."""

LOCKSTEP_TIMEOUT_S = 5.0
"""Choice: at time scale 'max', a participant that has not acted within this much wall time is
dropped from the lockstep (with a warning) so a crashed controller cannot freeze the world."""

COMMAND_WAIT_S = 2.0
"""Choice: at time scale 'max', wall seconds the clock waits at an instant for the command of a
controller that commanded the instant before (bus.ticks' participants ack an instant after they have
published for it, but a command reaches the simulator on another bus thread than the ack): longer
than the latest seen under load (docs/tuning.md); a controller that died costs this wait once, as its
last command is then older than one period."""

COMMAND_TIMEOUT_S = 0.5
"""Choice: the thrusters stop (force 0, azimuth held) once no valid actuator command has arrived for
this long, as a real thruster driver stops on its command timeout. Five periods of the DP node's
10 Hz loop, so a late tick or two never stops a live controller, while a dead one leaves the vessel
under thrust for half a second, not until it runs aground (issue 16: 76 m past its goal). Counted on
both clocks, stale when either runs out: the bus clock (sim time since the command arrived; at 'max'
or x10 the wall clock alone would let the vessel sail on for many sim seconds) and, at numeric time
scales, the wall clock (below scale 1 the bus clock alone would take longer than 0.5 s to notice).
Not the wall clock at 'max': there the lockstep holds the world still while it waits for the
controller, and drops one silent for LOCKSTEP_TIMEOUT_S itself. The two below stretch the limits at
numeric scales far from 1, so that a live controller is never taken for a dead one."""

COMMAND_LATENCY_S = 0.5
"""Choice: wall seconds a live controller may take to answer at numeric time scales: the bus-clock
limit is never shorter than this times the scale, so above scale 1 the wall clock's 0.5 s decides.
At x10 a live DP node's commands arrived up to 0.05 s of wall time (0.45 s of sim time) apart on the
two-core development machine under load, and 0.2 s (an earlier choice) still stopped a live node's
thrusters during `make test` (the e2e suite at x4). A dead controller then leaves the vessel 5 s of
sim time under thrust at x10 (0.5 s of wall time); at 'max' (lockstep) the limit is 0.5 s of sim time."""

COMMAND_TIMEOUT_TICKS = 2
"""Choice: the wall-clock limit is never shorter than this many of the simulator's clock periods. A
controller ticks on that clock, so below scale 0.4 (ticks over 0.25 s of wall time apart) a live one
could not command within 0.5 s of wall time; there the limit is two ticks, one missed tick's grace."""

LIDAR_MAX_WALL_RATE_HZ = 20.0
"""Choice: at numeric time scales the lidar scans at most this often per wall second: at 10 Hz of
sim time (the VLP-16's rate) up to x2, every scale / 20 s of sim time above (every 0.5 s at x10).
A scan costs the simulator 4 ms of ray casting and every listener a 20 kB decode; at x10 its full
rate was 100 scans a wall second, and with the recorder and the console on the two-core
development machine the backend's navigation fell 8 s of sim time behind the simulator within
4 s. In lockstep ('max') every scan is made, so a run there is the same whatever the machine."""

MAX_TIME_SCALE = 1000.0
"""Choice: the largest numeric time scale; faster than this, ask for 'max'."""

OBSTACLE_ON_LAND_M2 = 0.01
"""Choice: an unmapped obstacle (a pontoon, a boat against the quay) may overlap land or the map's
edge by this much area, the rounding of corners drawn on a quay's line; more, and it is on land."""
MIN_TIME_SCALE = 0.01
"""Choice: the smallest time scale, a hundred times slower than real time: slow enough to watch a
manoeuvre, where a scale near zero would freeze the world (1e-308 was accepted before)."""


@dataclass(frozen=True)
class SensorSettings:
    """The error levels of the simulated sensors, standard deviations of white noise (radians
    inside; PUT /sim/sensors sets the GNSS levels at run time, with the AIS levels of
    sim.ais.AisConfig and the lidar's rain of sim.lidar.LidarConfig). The defaults are the realistic
    ones `make run` uses; IDEAL_SENSORS below is for tests that need perfect data."""

    gnss_sigma_m: float = 0.02
    """Choice: per horizontal axis, the order of a dual-antenna RTK fix (issue 18, for the VS330's
    RTK mode: centimetres). White: a real RTK error also wanders slowly, which the jumps and the
    degraded-GNSS fault (sim.faults) stand for."""
    heading_sigma_rad: float = math.radians(0.1)
    """Choice: 0.1 deg, the order of a dual-antenna GNSS compass on milliAmpere's baseline (issue 18)."""
    accel_sigma: float = 0.03
    """Choice: m/s2 per 10 Hz IMU sample, for a MEMS accelerometer on a small hull: well above a
    MEMS sensor's own noise (about 1e-3 m/s2 at this rate) to stand for engine vibration and the
    gravity that roll and pitch leak into the horizontal axes. The thesis names no IMU."""
    gyro_sigma: float = math.radians(0.05)
    """Choice: rad/s per 10 Hz sample, a MEMS rate gyro (the VS330 has one to bridge GNSS outages)."""


IDEAL_SENSORS = SensorSettings(gnss_sigma_m=0.0, heading_sigma_rad=0.0, accel_sigma=0.0, gyro_sigma=0.0)
"""Perfect vessel sensors, for tests that need ideal data and say so: the observer then reproduces the
true state (its yaw rate is the mean over the last sample period). AIS and the lidar have levels of
their own (SimConfig.ais, sim.ais.AisConfig; SimConfig.lidar, sim.lidar.LidarConfig)."""


@dataclass(frozen=True)
class SimConfig:
    step_s: float = STEP_S
    output_period_s: float = OUTPUT_PERIOD_S
    seed: int = 0
    lidar: LidarConfig | None = None
    """Scan and publish lidar with the other outputs when set: 10 Hz, the Velodyne VLP-16's rate
    (Paper G Table 1). A scan costs about a millisecond, so runs that need none leave it off. Its rain
    (`spurious_probability`) is set at run time by PUT /sim/sensors too, as `lidar_rain_rate`."""
    sensors: SensorSettings = field(default_factory=SensorSettings)
    """The levels at the start (PUT /sim/sensors changes them while it runs)."""
    ais: AisConfig | None = field(default_factory=AisConfig)
    """The targets' AIS as each vessel's receiver hears it (sim.ais); sent only by a simulator that
    knows its map's origin. None: no AIS at all (the ferry then knows of no other vessel). Its levels
    are set at run time by PUT /sim/sensors too."""
