"""Message schemas of the bus, JSON with SI units: metres, seconds, radians, newtons; NED frame,
headings clockwise from north. Every model refuses unknown fields and non-finite numbers, so a
malformed message is rejected whole at decoding (`bus.session`) and never reaches a consumer.
"""

from __future__ import annotations

from typing import Annotated, Literal

from pydantic import BaseModel, ConfigDict, Field, model_validator


class Message(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False, frozen=True)


Time = Annotated[float, Field(ge=0.0, description="bus clock time, s")]
TimeScale = Annotated[float, Field(gt=0.0)] | Literal["max"]


AidingState = Literal["gnss", "rejected", "lost"]
"""What a GNSS measurement did for the estimate: used; rejected by the innovation gate (a jump); or
none valid (no fix, a lost heading, no message)."""


class NavQuality(Message):
    """How good a navigation estimate is: its standard deviations from the observer's covariance and
    what the GNSS did for it (navigation.observer)."""

    position_std: float = Field(ge=0.0, description="m, 1-sigma along the worse horizontal axis")
    heading_std: float = Field(ge=0.0, description="rad, 1-sigma")
    speed_std: float = Field(ge=0.0, description="m/s, 1-sigma along the worse horizontal axis")
    position_aiding: AidingState
    heading_aiding: AidingState


class Nav(Message):
    """Navigation solution: the observer's estimate from the raw sensors (navigation.node), with its
    quality. `valid` false: no estimate good enough to steer by (no sensors, or coasting too long)."""

    t: Time
    north: float = Field(description="m, NED")
    east: float = Field(description="m, NED")
    psi: float = Field(description="heading, rad, clockwise from north, in (-pi, pi]")
    u: float = Field(description="surge velocity, m/s")
    v: float = Field(description="sway velocity, m/s")
    r: float = Field(description="yaw rate, rad/s")
    valid: bool = Field(default=True, description="false when there is no estimate good enough to steer by")
    quality: NavQuality | None = Field(default=None, description="null from a source without an observer")


class GnssFix(Message):
    """One output of the dual-antenna GNSS compass (milliAmpere's Vector VS330, Paper H Table I):
    position and heading, each with its own validity, as the receiver reports them."""

    t: Time
    north: float = Field(description="m, NED (antenna position referred to the control origin)")
    east: float = Field(description="m, NED")
    psi: float = Field(description="heading from the antenna baseline, rad, clockwise from north")
    position_std: float = Field(default=0.0, ge=0.0, description="the receiver's own 1-sigma per axis, m (NMEA GST)")
    heading_std: float = Field(default=0.0, ge=0.0, description="the receiver's own heading 1-sigma, rad")
    position_valid: bool = Field(default=True, description="false: no position fix (the numbers mean nothing)")
    heading_valid: bool = Field(default=True, description="false: no heading (the number means nothing)")
    restart: bool = Field(
        default=False, description="the receiver (re)started here: no earlier output relates to this one"
    )


class ImuSample(Message):
    """One inertial sample in the body frame, averaged over the sample period that ends at t (an IMU's
    delta-velocity and delta-angle outputs divided by the period)."""

    t: Time
    period: float = Field(gt=0.0, description="s the sample averages over")
    ax: float = Field(description="surge specific force, m/s2 (horizontal, gravity removed)")
    ay: float = Field(description="sway specific force, m/s2")
    r: float = Field(description="yaw rate, rad/s")
    valid: bool = True


class Reference(Message):
    """One sample of the trajectory the DP controller tracks, at 10 Hz (Paper E §3.4, §4): pose,
    body-frame velocity and its derivative at time t. A pose alone (velocities zero) asks to hold it."""

    t: Time
    north: float = Field(description="m, NED")
    east: float = Field(description="m, NED")
    psi: float = Field(description="heading, rad, clockwise from north (any real number)")
    u: float = Field(default=0.0, description="surge velocity, m/s")
    v: float = Field(default=0.0, description="sway velocity, m/s")
    r: float = Field(default=0.0, description="yaw rate, rad/s")
    u_dot: float = Field(default=0.0, description="surge acceleration, m/s2")
    v_dot: float = Field(default=0.0, description="sway acceleration, m/s2")
    r_dot: float = Field(default=0.0, description="yaw acceleration, rad/s2")


class ThrusterCommand(Message):
    force: float = Field(ge=0.0, description="commanded force along the azimuth, N")
    azimuth: float = Field(description="commanded azimuth, rad, 0 = thrust forward")


class ActuatorCmd(Message):
    """What the vessel should do now; it holds the last valid command (zero-order hold)."""

    t: Time
    thrusters: tuple[ThrusterCommand, ThrusterCommand] = Field(description="fore, aft")
    source: str = Field(default="control", max_length=64, description="who commands: control, manual, ...")


class ThrusterState(Message):
    force: float = Field(description="delivered force, N")
    azimuth: float = Field(description="actual azimuth, rad")
    rpm: float = Field(description="propeller speed, rpm")


class ActuatorState(Message):
    t: Time
    thrusters: tuple[ThrusterState, ThrusterState] = Field(description="fore, aft")


class Clock(Message):
    t: Time
    time_scale: TimeScale
    running: bool


class ClockAck(Message):
    """A lockstep participant has acted for every instant up to `t`; it is next due at t + period.
    `leave` withdraws it from the lockstep."""

    participant: str = Field(min_length=1, max_length=64)
    t: float
    period: float = Field(gt=0.0, description="s")
    leave: bool = False


class Wind(Message):
    t: Time
    speed: float = Field(ge=0.0, description="mean speed, m/s")
    from_angle: float = Field(description="direction it blows from, rad, clockwise from north")
    gust_std: float = Field(default=0.0, ge=0.0, description="gust standard deviation, m/s")
    north: float = Field(default=0.0, description="instantaneous air velocity north (towards), m/s")
    east: float = Field(default=0.0, description="instantaneous air velocity east (towards), m/s")


EventLevel = Literal["info", "warning", "error"]


class Event(Message):
    """Something a component says happened. A vessel-side one (bus.events.EventLog) carries its boot
    and seq, so a listener that stores events keeps each once however often it hears it."""

    t: Time
    level: EventLevel
    source: str = Field(max_length=64)
    message: str = Field(max_length=500)
    boot: str | None = Field(default=None, max_length=32, description="random per process start of the source")
    seq: int | None = Field(default=None, ge=0, description="counts from 0 at boot")


AlarmSeverity = Literal["alarm", "warning", "caution"]
"""IMO bridge alert management's priorities (MSC.302(87)), highest first: an alarm needs immediate
attention and action, a warning is not yet immediately hazardous, a caution is for awareness."""


class AlarmReport(Message):
    """A vessel-side component's alarm condition (bus.alarms.AlarmLog) on `ferry/{vessel}/alarms`:
    `active` raises it, with its severity and a one-sentence text; not active says the condition has
    gone (rectified). `key` names the condition within its source, so raising it again while it is
    active makes no second alarm. Numbered by boot and seq, as vessel-side events are (bus.events)."""

    t: Time
    source: str = Field(min_length=1, max_length=64)
    key: str = Field(min_length=1, max_length=128, pattern=r"^[A-Za-z0-9_./-]+$")
    active: bool
    severity: AlarmSeverity | None = Field(default=None, description="required when active")
    text: str = Field(default="", max_length=500, description="one sentence; required when active")
    boot: str = Field(max_length=32, description="random per process start of the source")
    seq: int = Field(ge=0, description="counts from 0 at boot")

    @model_validator(mode="after")
    def _raised_with_what(self) -> AlarmReport:
        if self.active and (self.severity is None or not self.text):
            raise ValueError("an active alarm report needs a severity and a text")
        return self


VesselModeName = Literal["auto", "idle", "safe"]


class VesselMode(Message):
    """What drives the vessel (CONTRACT.md vessel modes): `auto`, a mission's references; `idle`, DP
    holds the pose where idling began; `safe`, no DP: the thrusters take manual commands only."""

    t: Time
    mode: VesselModeName
    reason: str = Field(default="", max_length=500)


class ManualCommand(Message):
    """A dead-man manual command in the body frame: it acts for hold_s of bus time from the first
    control tick that has it, then the thrusters idle (CONTRACT.md `POST /vessels/{id}/manual`)."""

    t: Time = Field(description="when it was given, s (for the record)")
    surge: float = Field(description="X, N")
    sway: float = Field(description="Y, N")
    yaw: float = Field(description="N, N m")
    hold_s: float = Field(gt=0.0, le=10.0, description="s of bus time the command acts for")


ComponentName = Literal["simulator", "observer", "control", "runner", "planners"]


class Heartbeat(Message):
    """A vessel-side or shore component saying it is alive, on `ferry/{vessel}/heartbeat/{component}`
    every HEARTBEAT_PERIOD_S of wall time (bus.heartbeat), and at once when its state changes. Its
    watchers count wall time since they last heard one: sim time stops with a dead simulator."""

    component: ComponentName
    boot: str = Field(max_length=32, description="random per process start: a new one is a restart")
    seq: int = Field(ge=0, description="counts from 0 at boot")
    t: Time = Field(description="bus time the component last acted on, s")
    vessel_mode: VesselModeName | None = Field(default=None, description="DP node: the vessel mode it obeys now")
    detail: str = Field(default="", max_length=500, description="what it is doing, one sentence")


class MissionState(Message):
    """A mission's state as the runner publishes it on `ferry/{vessel}/mission` (names as in the API)."""

    t: Time
    id: str = Field(max_length=64)
    kind: Literal["crossing", "waypoints"]
    state: str = Field(max_length=64)
    active_states: tuple[str, ...]
    error: str | None = Field(default=None, max_length=500)


class LidarScan(Message):
    """One 2-D scan: where it was taken from, and the returns in NED (no return: no point)."""

    t: Time
    north: float = Field(description="sensor position, m, NED")
    east: float = Field(description="sensor position, m, NED")
    psi: float = Field(description="sensor heading, rad")
    points: tuple[tuple[float, float], ...] = Field(description="returns [north, east], m, in ray order")


NedPoint = tuple[float, float]
"""[north, east], m."""


class Obstacle(Message):
    """A static obstacle the map lacks (a moored boat, a pontoon): a simple polygon, NED m."""

    id: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_-]+$")
    polygon: tuple[NedPoint, ...] = Field(min_length=3, max_length=100, description="corners [north, east], m")


class Obstacles(Message):
    """The world's unmapped obstacles (`ferry/world/obstacles`): ground truth, for scoring only."""

    t: Time
    obstacles: tuple[Obstacle, ...]


class PerceivedPoints(Message):
    """The lidar points the vessel's perception keeps as obstacles the map lacks (persistent, off
    the own hull and the map's coast): what its docking planner is handed (`ferry/{vessel}/lidar/obstacles`)."""

    t: Time
    points: tuple[NedPoint, ...] = Field(description="[north, east], m")


Mmsi = Annotated[int, Field(ge=200_000_000, le=799_999_999, description="a ship's MMSI: 9 digits, MID first")]


class TargetState(Message):
    """Another vessel as the simulator moves it: ground truth, for the console's sim view and the
    metrics, never for planning (the ferry plans on its AIS tracks, `Tracks`)."""

    id: str = Field(min_length=1, max_length=64)
    mmsi: Mmsi = Field(description="the MMSI its AIS transponder sends")
    north: float = Field(description="m, NED")
    east: float = Field(description="m, NED")
    course: float = Field(description="rad, clockwise from north")
    speed: float = Field(ge=0.0, description="m/s over ground")
    length: float = Field(gt=0.0, description="m")
    beam: float = Field(gt=0.0, description="m")


class Traffic(Message):
    t: Time
    targets: tuple[TargetState, ...]


NmeaSentence = Annotated[str, Field(min_length=1, max_length=128)]


class AisSentences(Message):
    """What an AIS receiver heard at time t: raw NMEA 0183 sentences (`!AIVDM`), decoded by the
    receiving side (navigation.ais), so the simulator and a real receiver give the same thing."""

    t: Time
    sentences: tuple[NmeaSentence, ...] = Field(max_length=1000)


class TrackState(Message):
    """Another vessel as the ferry believes it to be: its AIS track (navigation.tracking), predicted to t."""

    id: str = Field(min_length=1, max_length=64, description="the track's id: its MMSI as text")
    mmsi: Mmsi
    name: str = Field(default="", max_length=20, description="the name its static report (type 5) gave, if any")
    north: float = Field(description="m, NED")
    east: float = Field(description="m, NED")
    course: float = Field(description="rad over ground, clockwise from north")
    speed: float = Field(ge=0.0, description="m/s over ground")
    length: float = Field(gt=0.0, description="m: from its static report, else a default")
    beam: float = Field(gt=0.0, description="m: likewise")
    sigma: float = Field(ge=0.0, description="1-sigma position uncertainty, m (the larger axis)")
    age: float = Field(ge=0.0, description="s since its last position report")


class Tracks(Message):
    t: Time
    tracks: tuple[TrackState, ...]


SituationName = Literal["safe", "head_on", "give_way", "stand_on", "overtaking", "overtaken", "emergency"]


class TargetSituation(Message):
    """One target as the collision avoidance reads it (planners.colav, Paper D §4.2): its COLREGs
    state and the encounter measures behind it."""

    id: str = Field(min_length=1, max_length=64)
    situation: SituationName = Field(description="the state of Paper D Fig. 4 (overtaken: ownship stands on)")
    t_cpa: float = Field(description="time to the closest point of approach, s; > 0 while closing")
    d_cpa: float = Field(ge=0.0, description="distance at the closest point of approach, m")
    t_crit: float | None = Field(
        default=None, description="time until the range falls to d_crit, s; null if it never does"
    )
    distance: float = Field(ge=0.0, description="centre-to-centre distance now, m")


class Situations(Message):
    """Every target's situation for one vessel, each time its collision avoidance classifies them."""

    t: Time
    targets: tuple[TargetSituation, ...]


# ---- simulator control requests (queryable bus.keys.SIM_CONTROL)


class SetTimeScale(Message):
    op: Literal["time_scale"] = "time_scale"
    scale: TimeScale


class SetWind(Message):
    op: Literal["wind"] = "wind"
    speed: float = Field(ge=0.0, le=40.0)
    from_angle: float
    gust_std: float = Field(default=0.0, ge=0.0, le=20.0)


class ResetVessel(Message):
    op: Literal["reset"] = "reset"
    vessel: str
    north: float
    east: float
    psi: float


class AddTarget(Message):
    op: Literal["add_target"] = "add_target"
    id: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_-]+$")
    north: float
    east: float
    course: float
    speed: float = Field(ge=0.0, le=30.0)
    length: float = Field(gt=0.0, le=400.0)
    waypoints: tuple[tuple[float, float], ...] = ()
    mmsi: Mmsi | None = Field(default=None, description="its AIS MMSI; none: one derived from the id")


class RemoveTarget(Message):
    op: Literal["remove_target"] = "remove_target"
    id: str


class AddObstacle(Message):
    op: Literal["add_obstacle"] = "add_obstacle"
    id: str | None = Field(default=None, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_-]+$")
    polygon: tuple[NedPoint, ...] = Field(min_length=3, max_length=100)


class RemoveObstacle(Message):
    op: Literal["remove_obstacle"] = "remove_obstacle"
    id: str


class GetClock(Message):
    op: Literal["clock"] = "clock"


class SensorLevels(Message):
    """The simulated sensors' error levels (sim.config.SensorSettings; CONTRACT.md PUT /sim/sensors)."""

    gnss_sigma_m: float = Field(ge=0.0, le=100.0, description="GNSS position noise, m, 1-sigma per axis")
    heading_sigma_rad: float = Field(ge=0.0, le=0.5, description="GNSS heading noise, rad, 1-sigma")
    ais_period_s: float = Field(gt=0.0, le=600.0, description="s between a target's AIS reports")
    ais_sigma_m: float = Field(ge=0.0, le=1000.0, description="AIS position noise, m, 1-sigma per axis")
    ais_loss: float = Field(ge=0.0, le=1.0, description="fraction of AIS reports lost")
    lidar_rain_rate: float = Field(ge=0.0, le=1.0, description="fraction of lidar rays returning from rain")


class SetSensors(Message):
    """Change some of the sensor levels (the others keep theirs); ranges as SensorLevels'."""

    op: Literal["sensors"] = "sensors"
    gnss_sigma_m: float | None = Field(default=None, ge=0.0, le=100.0)
    heading_sigma_rad: float | None = Field(default=None, ge=0.0, le=0.5)
    ais_period_s: float | None = Field(default=None, gt=0.0, le=600.0)
    ais_sigma_m: float | None = Field(default=None, ge=0.0, le=1000.0)
    ais_loss: float | None = Field(default=None, ge=0.0, le=1.0)
    lidar_rain_rate: float | None = Field(default=None, ge=0.0, le=1.0)


class AddFault(Message):
    """Inject a fault (sim.faults): `kind` and its own `params`, checked by the simulator."""

    op: Literal["add_fault"] = "add_fault"
    vessel: str
    kind: str = Field(max_length=64)
    params: dict[str, float] = Field(default_factory=dict)
    start_t: float | None = Field(default=None, ge=0.0, description="sim s; null: now")
    duration_s: float | None = Field(default=None, gt=0.0, description="s; null: until removed")


class RemoveFault(Message):
    op: Literal["remove_fault"] = "remove_fault"
    id: str


class FaultInfo(Message):
    """A fault the simulator holds, and whether it acts now."""

    id: str
    vessel: str
    kind: str
    params: dict[str, float]
    start_t: float
    duration_s: float | None
    active: bool


class SimRequest(Message):
    request: Annotated[
        SetTimeScale
        | SetWind
        | ResetVessel
        | AddTarget
        | RemoveTarget
        | AddObstacle
        | RemoveObstacle
        | GetClock
        | SetSensors
        | AddFault
        | RemoveFault,
        Field(discriminator="op"),
    ]


class SimReply(Message):
    ok: bool
    error: str | None = None
    clock: Clock | None = None
    wind: Wind | None = None
    vessels: tuple[str, ...] = ()
    traffic: Traffic | None = None
    sensors: SensorLevels | None = None
    faults: tuple[FaultInfo, ...] = ()
    fault_id: str | None = Field(default=None, description="the fault an add_fault made")
    obstacles: Obstacles | None = None
