"""Public views of bus state, shared by the REST routes and the WebSocket stream."""

from __future__ import annotations

import math
from dataclasses import asdict

from backend.alarms import Alarm
from backend.api.schemas import (
    AlarmPublic,
    ConvexSetPublic,
    FaultPublic,
    HistoryEntryPublic,
    MissionMetrics,
    MissionPublic,
    MissionRef,
    NavQualityPublic,
    PosePublic,
    PoseReading,
    SensorsPublic,
    TargetPublic,
    ThrusterPublic,
    TrackPublic,
    TrajectoryPointPublic,
    TrajectoryPublic,
    Velocity,
    VesselState,
    WindPublic,
    heading_deg_from,
)
from backend.telemetry import Telemetry
from bus.messages import FaultInfo, NavQuality, SensorLevels, TargetState, TrackState, Wind
from maps.geodesy import ned_to_wgs84
from maps.harbour import HarbourMap
from missions.guards import within
from missions.mission import Mission
from missions.runner import MissionRunner
from planners.convex_set import ConvexSet
from planners.types import Trajectory


def sensors_public(levels: SensorLevels) -> SensorsPublic:
    return SensorsPublic(
        gnss_sigma_m=levels.gnss_sigma_m,
        heading_sigma_deg=math.degrees(levels.heading_sigma_rad),
        ais_period_s=levels.ais_period_s,
        ais_sigma_m=levels.ais_sigma_m,
        ais_loss=levels.ais_loss,
        lidar_rain_rate=levels.lidar_rain_rate,
    )


def fault_public(fault: FaultInfo) -> FaultPublic:
    return FaultPublic(
        id=fault.id,
        vessel=fault.vessel,
        kind=fault.kind,
        start_t=fault.start_t,
        duration_s=fault.duration_s,
        active=fault.active,
        **fault.params,
    )


def alarm_public(alarm: Alarm) -> AlarmPublic:
    return AlarmPublic(**asdict(alarm))


def wind_public(wind: Wind) -> WindPublic:
    return WindPublic(speed=wind.speed, from_deg=heading_deg_from(wind.from_angle), gust_std=wind.gust_std)


def target_public(target: TargetState) -> TargetPublic:
    course_deg = heading_deg_from(target.course)
    return TargetPublic(
        id=target.id,
        mmsi=target.mmsi,
        pose=PoseReading(north=target.north, east=target.east, heading_deg=course_deg),
        speed=target.speed,
        course_deg=course_deg,
        length_m=target.length,
        beam_m=target.beam,
    )


def track_public(track: TrackState) -> TrackPublic:
    course_deg = heading_deg_from(track.course)
    return TrackPublic(
        id=track.id,
        mmsi=track.mmsi,
        name=track.name,
        pose=PoseReading(north=track.north, east=track.east, heading_deg=course_deg),
        speed=track.speed,
        course_deg=course_deg,
        length_m=track.length,
        beam_m=track.beam,
        sigma_m=track.sigma,
        age_s=track.age,
    )


def trajectory_points(trajectory: Trajectory | None, offset_s: float = 0.0) -> list[TrajectoryPointPublic]:
    """The contract's trajectory points, times less offset_s, degrees at this edge only; none without one."""
    if trajectory is None:
        return []
    return [
        TrajectoryPointPublic(
            t=t - offset_s,
            north=eta[0],
            east=eta[1],
            heading_deg=heading_deg_from(eta[2]),
            u=nu[0],
            v=nu[1],
            r_deg_s=math.degrees(nu[2]),
        )
        for t, eta, nu in zip(trajectory.t.tolist(), trajectory.eta.tolist(), trajectory.nu.tolist(), strict=True)
    ]


def trajectory_public(
    trajectory: Trajectory, status: str, solve_time_s: float | None = None, offset_s: float = 0.0
) -> TrajectoryPublic:
    """The trajectory with its times less offset_s (a mission's plan: on the bus clock, as `t` of state)."""
    return TrajectoryPublic(
        points=trajectory_points(trajectory, offset_s),
        duration_s=trajectory.duration_s,
        energy_wh=trajectory.energy_wh,
        length_m=trajectory.length_m,
        solve_time_s=solve_time_s,
        status=status,
    )


def convex_set_public(convex: ConvexSet | None) -> ConvexSetPublic:
    """The set's rows; none (no rows) when no docking plan keeps to a set."""
    if convex is None:
        return ConvexSetPublic(A=[], b=[], contacts=[])
    return ConvexSetPublic(A=convex.A.tolist(), b=convex.b.tolist(), contacts=convex.contacts.tolist())


def mission_ref(mission: Mission | None) -> MissionRef | None:
    return None if mission is None else MissionRef(id=mission.id, state=mission.state)


def plan_eta_s(mission: Mission) -> float | None:
    """Sim seconds from the mission's instant until its plan stays within the phase guard's goal and
    tolerance (missions.guards.within), or reaches its end. A transit plan comes to rest at its last
    sample; a docking plan has a fixed horizon (120 s) and spends its last minute or so creeping the
    final centimetres, and a vessel held at the undock pose while its transit is planned is re-planned
    a horizon ahead each second: their last samples overstate the time left by as much."""
    plan, guard = mission.plan, mission.guard
    if plan is None:
        return None

    def there(k: int) -> bool:
        return guard is not None and within(guard.goal, guard.tolerance, plan.eta[k], plan.nu[k])

    arrives = len(plan.t) - 1  # from the end back: a transit plan is there at its last sample only
    if there(arrives):
        while arrives > 0 and there(arrives - 1):
            arrives -= 1
    return max(0.0, float(plan.t[arrives]) - mission.plan_offset_s - mission.ctx.now)


def mission_public(mission: Mission, runner: MissionRunner) -> MissionPublic:
    metrics, plan = runner.metrics(mission.id), mission.plan
    return MissionPublic(
        id=mission.id,
        vessel=mission.vessel,
        kind=mission.kind,
        state=mission.state,
        active_states=mission.active_states,
        history=[HistoryEntryPublic(state=e.state, entered_t=e.entered_t, left_t=e.left_t) for e in mission.history],
        plan=None if plan is None else trajectory_public(plan, "exact", offset_s=mission.plan_offset_s),
        metrics=MissionMetrics(
            elapsed_s=metrics.elapsed_s,
            distance_m=metrics.distance_m,
            energy_wh=metrics.energy_wh,
            min_clearance_m=_finite(metrics.min_clearance_m),
            min_obstacle_clearance_m=_finite(metrics.min_obstacle_clearance_m),
            eta_s=plan_eta_s(mission),
        ),
        error=mission.error,
    )


def _finite(value: float) -> float | None:
    return None if math.isinf(value) else value


def vessel_state(vessel: str, telemetry: Telemetry, harbour: HarbourMap, runner: MissionRunner) -> VesselState | None:
    """The vessel's latest state, or None before its first navigation message."""
    heard = telemetry.vessels.get(vessel)
    if heard is None or heard.nav is None:
        return None
    nav, actuators, wind = heard.nav, heard.actuators, telemetry.wind
    lat, lon = ned_to_wgs84(nav.north, nav.east, harbour.origin)
    return VesselState(
        t=nav.t,
        pose=PosePublic(
            north=nav.north, east=nav.east, heading_deg=heading_deg_from(nav.psi), lat=float(lat), lon=float(lon)
        ),
        velocity=Velocity(u=nav.u, v=nav.v, r_deg_s=math.degrees(nav.r)),
        thrusters=[
            ThrusterPublic(azimuth_deg=heading_deg_from(th.azimuth), force_n=th.force, rpm=th.rpm)
            for th in (actuators.thrusters if actuators else ())
        ],
        mode=runner.mode(vessel),
        mission=mission_ref(runner.current(vessel)),
        wind=None if wind is None else wind_public(wind),
        nav_quality=None if nav.quality is None else nav_quality_public(nav.quality, nav.valid),
    )


def nav_quality_public(quality: NavQuality, valid: bool) -> NavQualityPublic:
    return NavQualityPublic(
        position_std_m=quality.position_std,
        heading_std_deg=math.degrees(quality.heading_std),
        speed_std=quality.speed_std,
        position_aiding=quality.position_aiding,
        heading_aiding=quality.heading_aiding,
        valid=valid,
    )
