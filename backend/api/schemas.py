"""Request and response models of the REST API (CONTRACT.md "Units and shapes"): SI units, with
angles in degrees at this edge only, in fields ending `_deg`."""

from __future__ import annotations

import math
from typing import Annotated, Any, Literal

from pydantic import AwareDatetime, BaseModel, ConfigDict, Field, field_validator, model_validator

from backend.core.config import MANUAL_MAX_RTT_S, MANUAL_MAX_TELEMETRY_AGE_S, MAX_COORDINATE_M
from sim.config import MAX_TIME_SCALE, MIN_TIME_SCALE
from sim.faults import KINDS as FAULT_KINDS


class Schema(BaseModel):
    model_config = ConfigDict(extra="forbid", allow_inf_nan=False)


Number = Annotated[float, Field(strict=True)]
"""A JSON number: `true` or `"-155"` is refused, not read as 1.0 or -155.0."""
Coordinate = Annotated[Number, Field(ge=-MAX_COORDINATE_M, le=MAX_COORDINATE_M)]
"""m, NED, within MAX_COORDINATE_M of the map's origin."""


def given(field: str) -> dict[str, Any]:
    """JSON Schema for "the request gives `field`, not null" (`field` is optional and nullable)."""
    return {"required": [field], "properties": {field: {"not": {"type": "null"}}}}


class ErrorPublic(Schema):
    """Every refusal (4xx) and unavailability (503): CONTRACT.md "Errors"."""

    detail: str = Field(description="one sentence saying what is wrong and how to fix it")


def heading_deg_from(psi: float) -> float:
    """A heading in [0, 360) degrees from radians."""
    degrees = math.degrees(psi) % 360.0
    return 0.0 if degrees == 360.0 else degrees  # a tiny negative angle rounds up to 360.0 in floating point


class Pose(Schema):
    north: Coordinate = Field(description="m, NED", examples=[24.0])
    east: Coordinate = Field(description="m, NED", examples=[31.0])
    heading_deg: Number = Field(
        description="clockwise from north; any real accepted, returned in [0, 360)", examples=[280.0]
    )

    @property
    def psi(self) -> float:
        return math.atan2(math.sin(math.radians(self.heading_deg)), math.cos(math.radians(self.heading_deg)))


class PoseReading(Schema):
    """A pose as the server reports it (a vessel's, a target's): Pose's fields, unbounded."""

    north: float = Field(description="m, NED")
    east: float = Field(description="m, NED")
    heading_deg: float = Field(description="clockwise from north, in [0, 360)")


class PosePublic(PoseReading):
    """A vessel's pose, with WGS84 when the map has an origin."""

    lat: float | None = Field(default=None, description="WGS84 latitude, deg")
    lon: float | None = Field(default=None, description="WGS84 longitude, deg")


class Velocity(Schema):
    u: float = Field(description="surge, m/s")
    v: float = Field(description="sway, m/s")
    r_deg_s: float = Field(description="yaw rate, deg/s")


class ThrusterPublic(Schema):
    azimuth_deg: float
    force_n: float
    rpm: float


class WindPublic(Schema):
    speed: Number = Field(ge=0.0, le=40.0, description="mean speed, m/s", examples=[3.0])
    from_deg: Number = Field(description="the direction it blows from, deg", examples=[45.0])
    gust_std: Number = Field(default=0.0, ge=0.0, le=20.0, description="gust standard deviation, m/s")


class MissionRef(Schema):
    id: str
    state: str


class NavQualityPublic(Schema):
    """How good the navigation estimate is (the observer's covariance, and what the GNSS does for it)."""

    position_std_m: float = Field(description="1-sigma along the worse horizontal axis, m")
    heading_std_deg: float = Field(description="1-sigma, deg")
    speed_std: float = Field(description="1-sigma along the worse horizontal axis, m/s")
    position_aiding: Literal["gnss", "rejected", "lost"] = Field(
        description="the last GNSS position: used, rejected as a jump, or none valid (coasting on the IMU)"
    )
    heading_aiding: Literal["gnss", "rejected", "lost"] = Field(description="the same for the GNSS heading")
    valid: bool = Field(description="false: no estimate good enough to steer by")


class VesselState(Schema):
    t: float
    pose: PosePublic
    velocity: Velocity
    thrusters: list[ThrusterPublic]
    mode: Literal["auto", "safe", "idle"]
    mission: MissionRef | None
    wind: WindPublic | None
    nav_quality: NavQualityPublic | None = Field(
        default=None, description="null when the navigation comes from a source without an observer"
    )
    age_s: float | None = Field(
        default=None, description="wall seconds since the navigation this state shows arrived (as the backend answers)"
    )
    stale: bool = Field(
        default=False, description="true when that navigation is no longer current: the vessel side has gone silent"
    )


class ComponentPublic(Schema):
    alive: bool = Field(description="heard within the last 0.8 s of wall time")
    age_s: float | None = Field(description="wall seconds since last heard; null if never")
    restarts: int = Field(default=0, description="restarts heard since the backend started")
    detail: str = Field(default="", description="what it says it is doing")


class VesselHealth(Schema):
    vessel: str
    nav_age_s: float | None = Field(description="wall seconds since the vessel's last navigation; null if none yet")
    nav_stale: bool = Field(description="true when navigation is not current (no state is served as current)")
    components: dict[str, ComponentPublic] = Field(description="this vessel's simulator and DP node")


class LinkLimits(Schema):
    """How poor the console's link may be while it steers by hand (backend.core.config)."""

    max_rtt_s: float = Field(description="longest round trip over the telemetry WebSocket, wall s")
    max_telemetry_age_s: float = Field(description="oldest the newest state message may be, wall s")


class Health(Schema):
    status: Literal["ok"]
    version: str
    map: str = Field(description="id of the harbour map this backend runs (GET /maps/{id})")
    view_3d_port: int | None = Field(
        description="port of the 3D supervision view (viser) on this host; null when it is off"
    )
    components: dict[str, ComponentPublic] = Field(
        default_factory=dict,
        description="simulator, observer (the navigation observer), control (the DP node), runner and planners, "
        "each at its worst over the vessels; empty before the server has started",
    )
    vessels: list[VesselHealth] = Field(default_factory=list, description="per vessel: navigation and components")
    planners_ready: bool = Field(
        default=True,
        description="true once the solvers the planners need are built, at start-up in the background "
        "(FERRY_PREBUILD_PLANNERS), so a first plan is as fast as a later one; true at once when that is off. "
        "A plan asked for before is taken and waits for its build (stages.build_s), not timing out because of it",
    )
    link_limits: LinkLimits = Field(
        default_factory=lambda: LinkLimits(max_rtt_s=MANUAL_MAX_RTT_S, max_telemetry_age_s=MANUAL_MAX_TELEMETRY_AGE_S),
        description="POST /vessels/{id}/manual refuses a command that thrusts when its rtt_s or "
        "telemetry_age_s is over these",
    )


class SensorsPublic(Schema):
    """The simulated sensors' error levels (PUT: any subset; the rest keep theirs)."""

    gnss_sigma_m: float = Field(ge=0.0, le=100.0, description="GNSS position noise, 1-sigma per axis, m")
    heading_sigma_deg: float = Field(ge=0.0, le=20.0, description="GNSS heading noise, 1-sigma, deg")
    ais_period_s: float = Field(gt=0.0, le=600.0, description="s between a target's AIS reports")
    ais_sigma_m: float = Field(ge=0.0, le=1000.0, description="AIS position noise, 1-sigma per axis, m")
    ais_loss: float = Field(ge=0.0, le=1.0, description="fraction of AIS reports lost")
    lidar_rain_rate: float = Field(ge=0.0, le=1.0, description="fraction of lidar rays returning from rain")


class ClockPublic(Schema):
    t: float = Field(description="sim time, s")
    time_scale: float | Literal["max"]
    running: bool
    sensors: SensorsPublic | None = Field(default=None, description="the simulated sensors' levels now")


class SensorsUpdate(Schema):
    gnss_sigma_m: Number | None = Field(default=None, ge=0.0, le=100.0, examples=[0.02])
    heading_sigma_deg: Number | None = Field(default=None, ge=0.0, le=20.0, examples=[0.1])
    ais_period_s: Number | None = Field(default=None, gt=0.0, le=600.0, examples=[5.0])
    ais_sigma_m: Number | None = Field(default=None, ge=0.0, le=1000.0, examples=[3.0])
    ais_loss: Number | None = Field(default=None, ge=0.0, le=1.0, examples=[0.1])
    lidar_rain_rate: Number | None = Field(default=None, ge=0.0, le=1.0, examples=[0.02])


def _fault_shape(kind: str) -> dict[str, Any]:
    """FaultCreate of one kind: its own fields (sim.faults) beside the common ones, and no others."""
    own = FAULT_KINDS[kind].model_json_schema()
    common = {name: {} for name in ("vessel", "start_t", "duration_s")}  # their own schemas are FaultCreate's
    return {
        "required": ["kind", *own.get("required", [])],
        "properties": {**common, "kind": {"const": kind}, **own.get("properties", {})},
        "additionalProperties": False,
    }


class FaultCreate(BaseModel):
    """A fault to inject: the kind's own fields (numbers) beside these, e.g. `"north_m": 3` for
    `gnss_jump`. Kinds: gnss_loss, gnss_degraded {sigma_m}, gnss_jump {north_m, east_m},
    heading_loss, nav_dropout, thruster_loss {pod}, azimuth_stuck {pod}, thrust_reduced {factor,
    pod?}, lidar_silence (pod 0 is the fore thruster, 1 the aft)."""

    model_config = ConfigDict(
        extra="allow", allow_inf_nan=False, json_schema_extra={"oneOf": [_fault_shape(k) for k in FAULT_KINDS]}
    )
    vessel: str = Field(examples=["milliampere"])
    kind: str = Field(max_length=64, examples=["gnss_jump"])
    start_t: Number | None = Field(default=None, ge=0.0, description="sim time it starts, s (default: now)")
    duration_s: Number | None = Field(default=None, gt=0.0, description="s it lasts (default: until deleted)")


class FaultPublic(BaseModel):
    """An injected fault, with its kind's own fields beside these."""

    model_config = ConfigDict(extra="allow")
    id: str
    vessel: str
    kind: str
    start_t: float = Field(description="sim s")
    duration_s: float | None = Field(description="s; null: until deleted")
    active: bool = Field(description="acting now")


class TimeScaleUpdate(Schema):
    scale: Annotated[float, Field(ge=MIN_TIME_SCALE, le=MAX_TIME_SCALE)] | Literal["max"] = Field(
        description=f"sim seconds per wall second, in [{MIN_TIME_SCALE:g}, {MAX_TIME_SCALE:g}], or 'max' (lockstep)",
        examples=[10.0, "max"],
    )

    @field_validator("scale", mode="before")
    @classmethod
    def _in_range_or_max(cls, value):
        # One sentence for every wrong value, rather than one per member of the union.
        if value == "max":
            return value
        if (
            isinstance(value, bool)
            or not isinstance(value, (int, float))
            or not MIN_TIME_SCALE <= value <= MAX_TIME_SCALE
        ):
            raise ValueError(f"must be a number in [{MIN_TIME_SCALE:g}, {MAX_TIME_SCALE:g}] or 'max'")
        return float(value)


class SimReset(Schema):
    model_config = ConfigDict(json_schema_extra={"oneOf": [given("pose"), given("berth")]})

    vessel: str = Field(max_length=64, examples=["milliampere"])
    pose: Pose | None = Field(default=None, description="give this or berth")
    berth: str | None = Field(default=None, max_length=64, description="a berth id of the current map")

    @model_validator(mode="after")
    def _one_target(self) -> SimReset:
        if (self.pose is None) == (self.berth is None):
            raise ValueError("give exactly one of 'pose' or 'berth'")
        return self


class Position(Schema):
    north: Coordinate = Field(description="m, NED")
    east: Coordinate = Field(description="m, NED")


class TargetCreate(Schema):
    """A target vessel to add to the simulated world; it never gives way."""

    id: str = Field(min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_-]+$", examples=["ferry-b"])
    pose: Pose = Field(description="where it starts; heading_deg is ignored when course_deg is given")
    speed: Number = Field(ge=0.0, le=30.0, description="m/s over ground", examples=[2.0])
    course_deg: Number | None = Field(default=None, description="direction of travel; default: the pose's heading")
    length_m: Number = Field(default=10.0, gt=0.0, le=400.0)
    waypoints: list[Position] = Field(default=[], max_length=100, description="a route to follow instead of a course")
    mmsi: int | None = Field(
        default=None,
        ge=200_000_000,
        le=799_999_999,
        description="the MMSI its AIS sends (9 digits, MID first); none: a stable one derived from the id",
    )


class TargetPublic(Schema):
    id: str
    mmsi: int = Field(description="the MMSI its AIS sends: the id of its track (GET /traffic/tracks)")
    pose: PoseReading = Field(description="position, and heading = course over ground")
    speed: float
    course_deg: float
    length_m: float
    beam_m: float


Corner = Annotated[list[Coordinate], Field(min_length=2, max_length=2)]
"""[north, east], m, NED. A list of two, not a tuple: schemathesis cannot check a response against the
tuple's `prefixItems` (ObstaclePublic's corners are the same shape)."""


class ObstacleCreate(Schema):
    """A static obstacle the simulated lidar sees and the map does not: a moored boat, a pontoon."""

    id: str | None = Field(
        default=None, min_length=1, max_length=64, pattern=r"^[A-Za-z0-9_-]+$", examples=["moored-boat"]
    )
    polygon: list[Corner] = Field(
        min_length=3,
        max_length=100,
        description="its corners [north, east], m, NED, in order around it",
        examples=[[[47.0, 25.0], [47.0, 35.0], [49.9, 35.0], [49.9, 25.0]]],
    )


class ObstaclePublic(Schema):
    id: str
    polygon: list[Annotated[list[float], Field(min_length=2, max_length=2)]] = Field(
        description="corners [north, east], m, NED"
    )


class EventPublic(Schema):
    id: int
    at: AwareDatetime = Field(description="wall-clock time it was recorded, UTC")
    vessel: str
    t: float = Field(description="bus time, s")
    level: Literal["info", "warning", "error"]
    source: str
    message: str
    boot: str | None = Field(None, description="a vessel-side source's process start; with seq, names the event once")
    seq: int | None = Field(None, description="counts the source's events from 0 at its boot")


class AuditEntry(Schema):
    id: int
    at: AwareDatetime = Field(description="wall-clock time it was received, UTC")
    role: Literal["operator", "observer", "invalid", "anonymous"]
    client: str
    method: str
    path: str
    body: str
    status: int
    accepted: bool
    detail: str | None


# ---- alarms (CONTRACT.md `GET /alarms`, `POST /alarms/{id}/acknowledge`; docs/alarms.md)


class AlarmPublic(Schema):
    """An alarm the operator must acknowledge: IMO bridge alert management's severity, IEC 62923-1's state."""

    id: int
    vessel: str
    key: str = Field(description="the condition it is about; one alarm per vessel and key until it is cleared")
    source: str = Field(description="who raised it: 'health', 'missions' or a vessel-side component")
    severity: Literal["alarm", "warning", "caution"]
    state: Literal["active_unacknowledged", "active_acknowledged", "rectified_unacknowledged", "cleared"]
    text: str = Field(description="one sentence")
    revision: int = Field(description="counts its changes from 1: of two copies of an alarm, the higher is newer")
    raised_t: float = Field(description="bus time it was raised, s")
    raised_at: AwareDatetime = Field(description="wall-clock time it was raised, UTC")
    acknowledged_t: float | None = Field(default=None, description="bus time, s")
    acknowledged_at: AwareDatetime | None = Field(default=None, description="UTC")
    acknowledged_by: str | None = Field(default=None, description="who acknowledged it")
    rectified_t: float | None = Field(default=None, description="bus time its condition went, s")
    rectified_at: AwareDatetime | None = Field(default=None, description="UTC")
    cleared_t: float | None = Field(default=None, description="bus time, s")
    cleared_at: AwareDatetime | None = Field(default=None, description="UTC")


class AlarmAcknowledge(Schema):
    by: str | None = Field(
        default=None,
        min_length=1,
        max_length=64,
        description="who acknowledges, as the console or script names its operator; default 'operator'",
    )


class ControlTake(Schema):
    client: str = Field(min_length=1, max_length=64, description="the console's id, as it sends in X-Ferry-Client")
    operator: str | None = Field(
        default=None, min_length=1, max_length=64, description="who operates that console; default 'operator'"
    )
    force: Annotated[bool, Field(strict=True)] = Field(
        default=False, description="take control from another client that holds it"
    )


class ControlHolder(Schema):
    client: str
    operator: str


class ControlPublic(Schema):
    vessel: str
    holder: ControlHolder | None = Field(description="who may command the vessel; null: anyone with an operator token")
    since: AwareDatetime | None = Field(description="wall-clock time the holder took control, UTC")
    lease_s: float = Field(description="wall s the holder's control lasts unrenewed (POST again to renew)")
    expires_in_s: float | None = Field(description="wall s until the holder's lease lapses unless renewed")


class WhoAmIPublic(Schema):
    role: Literal["operator", "observer"] = Field(description="an observer reads; an operator also commands")


# ---- missions (CONTRACT.md `POST /missions`, `GET /missions/{id}`)


class TrajectoryPointPublic(Schema):
    t: float = Field(description="s")
    north: float
    east: float
    heading_deg: float
    u: float
    v: float
    r_deg_s: float


class TrajectoryPublic(Schema):
    points: list[TrajectoryPointPublic]
    duration_s: float
    energy_wh: float
    length_m: float
    solve_time_s: float | None
    status: str


class CrossingPoses(Schema):
    undock: Pose
    transit: list[Pose] = Field(
        default_factory=list,
        max_length=50,
        description="a pose at the position of the one before is a turn on the spot (Reorient)",
    )
    dock: Pose


_MISSION_SHAPES = {"to_berth": "crossing", "poses": "crossing", "waypoints": "waypoints"}
"""MissionCreate's shapes: each gives one of these fields (not null), with its kind, and none of the others."""


def _mission_shape(field: str) -> dict[str, Any]:
    shape = given(field)
    return {
        "required": ["kind", field],
        "properties": {"kind": {"const": _MISSION_SHAPES[field]}, **shape["properties"]},
        "not": {"anyOf": [given(other) for other in _MISSION_SHAPES if other != field]},
    }


class MissionCreate(Schema):
    model_config = ConfigDict(json_schema_extra={"oneOf": [_mission_shape(field) for field in _MISSION_SHAPES]})

    vessel: str = Field(max_length=64, examples=["milliampere"])
    kind: Literal["crossing", "waypoints"]
    to_berth: str | None = Field(
        default=None, max_length=64, description="crossing: a berth id of the map; the poses are derived"
    )
    poses: CrossingPoses | None = Field(default=None, description="crossing: explicit poses, as in Paper H Table III")
    waypoints: list[Pose] | None = Field(default=None, min_length=1, max_length=50)

    @model_validator(mode="after")
    def _one_shape(self) -> MissionCreate:
        shape = {field for field in _MISSION_SHAPES if getattr(self, field) is not None}
        if self.kind == "crossing" and shape not in ({"to_berth"}, {"poses"}):
            raise ValueError("a crossing gives exactly one of 'to_berth' or 'poses', and no 'waypoints'")
        if self.kind == "waypoints" and shape != {"waypoints"}:
            raise ValueError("a waypoint mission gives 'waypoints' only")
        return self


class HistoryEntryPublic(Schema):
    state: str
    entered_t: float
    left_t: float | None


class MissionMetrics(Schema):
    elapsed_s: float
    distance_m: float
    energy_wh: float = Field(description="thrusters' mechanical work |nu|^T |tau| (Paper F eq. 12)")
    min_clearance_m: float | None = Field(
        description="hull to land or an unmapped obstacle (0: contact); null before the first navigation"
    )
    min_obstacle_clearance_m: float | None = Field(
        default=None, description="hull to the simulated world's unmapped obstacles (0: contact); null while none"
    )
    eta_s: float | None = Field(
        None,
        description="sim seconds until the plan in use has the vessel where its phase "
        "ends (at rest at the phase's goal, within its guard's tolerance); "
        "null without a plan",
    )


class MissionPublic(Schema):
    id: str
    vessel: str
    kind: Literal["crossing", "waypoints"]
    state: str
    active_states: list[str]
    history: list[HistoryEntryPublic]
    plan: TrajectoryPublic | None
    metrics: MissionMetrics
    error: str | None


class MissionsPublic(Schema):
    data: list[MissionPublic]
    count: int


class ReplayTrack(Schema):
    """Where the vessel was, column by column (one entry per sample, backend/replay.py's rate)."""

    t: list[float] = Field(description="recording time, s: bus time (docs/recordings.md)")
    north: list[float] = Field(description="m, NED")
    east: list[float] = Field(description="m, NED")
    heading_deg: list[float] = Field(description="clockwise from north, in [0, 360)")
    speed: list[float] = Field(description="m/s through the water")


class ReplayPlan(Schema):
    """The plan the mission tracked from t until the next one (its points within 5 cm); empty: none."""

    t: float
    north: list[float]
    east: list[float]


class ReplayEvent(Schema):
    t: float
    level: Literal["info", "warning", "error"]
    source: str
    message: str


class MissionReplay(Schema):
    """A past mission from its recording, for the console's replay: the track, plans and events on
    the recording's time line from start_t to end_t (s); its states and the alarms of its vessel
    active within it on bus time (the same line unless the simulator restarted during the mission)."""

    mission_id: str
    vessel: str
    kind: Literal["crossing", "waypoints"]
    start_t: float
    end_t: float
    track: ReplayTrack
    plans: list[ReplayPlan]
    history: list[HistoryEntryPublic] = Field(description="the mission's states, as GET /missions/{id} has them")
    events: list[ReplayEvent]
    alarms: list[AlarmPublic]


class SafeModeRequest(Schema):
    reason: str = Field(min_length=1, max_length=300, examples=["Kayak ahead."])


class ManualCommandRequest(Schema):
    surge_n: Number = Field(ge=-1000.0, le=1000.0)
    sway_n: Number = Field(ge=-1000.0, le=1000.0)
    yaw_nm: Number = Field(ge=-1800.0, le=1800.0)
    hold_s: Number = Field(default=1.0, gt=0.0, le=10.0, description="s of vessel time it acts for (dead man)")
    rtt_s: Number | None = Field(
        default=None,
        ge=0.0,
        description="the sender's round trip over the telemetry WebSocket (ping to pong), wall s; "
        "over GET /health's link_limits.max_rtt_s a command that thrusts is refused (409); none: not measured",
    )
    telemetry_age_s: Number | None = Field(
        default=None,
        ge=0.0,
        description="wall s since the sender's newest state message arrived; over "
        "link_limits.max_telemetry_age_s a command that thrusts is refused (409); none: not measured",
    )

    @property
    def is_stop(self) -> bool:
        """All zero: the thrusters idle, which no link is too poor for."""
        return self.surge_n == 0.0 and self.sway_n == 0.0 and self.yaw_nm == 0.0


class VesselModePublic(Schema):
    vessel: str
    mode: Literal["auto", "safe", "idle"]
    mission: MissionRef | None


# ---- plans (CONTRACT.md `POST /plans/transit`)


class TransitPlanCreate(Schema):
    map: str = Field(examples=["brattora"])
    start: Pose
    goal: Pose
    wind: WindPublic | None = Field(
        default=None, description="the wind to plan for (its gusts are ignored); none: calm"
    )
    clearance_m: Number | None = Field(
        None,
        ge=0.0,
        le=100.0,
        description="r_c: the control origin keeps this far from land; none: "
        "the map's transit_clearance_m, else Paper F's 10 m",
    )
    time_budget_s: Number = Field(
        60.0,
        gt=0.0,
        le=600.0,
        description="wall-clock budget for planning (a solver's build, a first plan's own, stages.build_s, or one "
        "the server does ahead that the plan waits for, comes on top); "
        "a plan not done by then has status 'timeout'",
    )


class PlanStages(Schema):
    search_s: float = Field(description="stage 1, the warm-start search, wall s")
    build_s: float = Field(
        default=0.0, description="building stage 2's solvers on their first plan, wall s (not counted in the deadline)"
    )
    ocp_s: float = Field(description="stage 2, the optimisation, wall s")


class TransitPlanPublic(TrajectoryPublic):
    stages: PlanStages


# ---- plans (CONTRACT.md `POST /plans/docking`)


class DockingPlanCreate(Schema):
    map: str = Field(examples=["brattora"])
    start: Pose = Field(description="where the vessel lies, at rest")
    goal: Pose = Field(description="the docking (or undock) pose")
    obstacle_points: list[tuple[Coordinate, Coordinate]] = Field(
        default_factory=list,
        max_length=10000,
        description="[north, east] m: obstacles the map lacks, such as lidar hits on moored boats",
    )


class ConvexSetPublic(Schema):
    """{p : A p <= b}, p = [north, east] m: the convex set the plan keeps its footprint in (Paper G §IV-A)."""

    A: list[tuple[float, float]] = Field(description="unit outward normals [north, east]")
    b: list[float] = Field(description="m: b - A p is the distance from p to each boundary line")
    contacts: list[tuple[float, float]] = Field(description="[north, east] m: the obstacle point each line touches")


class DockingPlanPublic(TrajectoryPublic):
    convex_set: ConvexSetPublic | None
    message: str = Field(description="what stopped the plan short of the goal or failed it; empty when all is well")


class AisInput(Schema):
    """NMEA 0183 AIS sentences as a receiver gives them (`!AIVDM,...`), in the order heard; a multi-part
    message's fragments together in one batch."""

    sentences: list[str] = Field(
        min_length=1,
        max_length=1000,
        description="one sentence per item, at most 128 characters each",
        examples=[["!AIVDM,1,1,,B,15M67FC000G?ufbE`FepT@3n00Sa,0*5C"]],
    )
    vessel: str | None = Field(
        default=None, description="the vessel whose receiver heard them; none: every vessel's (a shore receiver)"
    )


class AisDecoded(Schema):
    decoded: int = Field(description="sentences that decoded into an AIS message")
    dropped: int = Field(description="sentences that did not (each logged); they reach no tracker")
    positions: int = Field(description="position reports among the decoded, folded into the tracks")


class TrackPublic(Schema):
    """Another vessel as the ferry believes it to be: its AIS track, predicted to t."""

    id: str = Field(description="the track's id, its MMSI as text: the id its situation carries")
    mmsi: int
    name: str = Field(description="from its static report (AIS type 5); empty until one is heard")
    pose: PoseReading = Field(description="estimated position, and heading = estimated course over ground")
    speed: float = Field(description="m/s over ground, estimated")
    course_deg: float
    length_m: float
    beam_m: float
    sigma_m: float = Field(description="1-sigma position uncertainty along its larger axis, m")
    age_s: float = Field(description="sim seconds since its last AIS position report")
