"""The simulator's controls: clock, time scale, wind, reset, traffic, unmapped obstacles, sensor levels
and faults, sent to the simulator over the bus wherever it runs. Against a real vessel (no simulator
answering) they give 503."""

from __future__ import annotations

import math

import numpy as np
from fastapi import APIRouter, HTTPException, status

from backend.api.deps import CurrentObserver, CurrentOperator, ServicesDep, require_vessel
from backend.api.schemas import (
    ClockPublic,
    FaultCreate,
    FaultPublic,
    ObstacleCreate,
    ObstaclePublic,
    SensorsPublic,
    SensorsUpdate,
    SimReset,
    TargetCreate,
    TargetPublic,
    TimeScaleUpdate,
    WindPublic,
)
from backend.views import fault_public, sensors_public, target_public, wind_public
from bus.messages import (
    AddFault,
    AddObstacle,
    AddTarget,
    GetClock,
    Obstacle,
    RemoveFault,
    RemoveObstacle,
    RemoveTarget,
    ResetVessel,
    SensorLevels,
    SetSensors,
    SetTimeScale,
    SetWind,
    SimReply,
    TargetState,
    Wind,
)
from sim import unmapped
from sim.faults import past_start
from vessel.footprint import footprint_ned

router = APIRouter(
    prefix="/sim",
    tags=["sim"],
    responses={503: {"description": "The simulator did not answer: none runs (a real vessel), or it is down"}},
)


def _checked(reply: SimReply) -> SimReply:
    if not reply.ok:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, reply.error)
    return reply


# Every reply the simulator makes itself carries the clock, the wind and the traffic.


def _clock(reply: SimReply) -> ClockPublic:
    c = reply.clock
    assert c is not None
    sensors = None if reply.sensors is None else sensors_public(reply.sensors)
    return ClockPublic(t=c.t, time_scale=c.time_scale, running=c.running, sensors=sensors)


def _sensors(reply: SimReply) -> SensorLevels:
    assert reply.sensors is not None
    return reply.sensors


def _wind(reply: SimReply) -> Wind:
    assert reply.wind is not None
    return reply.wind


def _targets(reply: SimReply) -> tuple[TargetState, ...]:
    assert reply.traffic is not None
    return reply.traffic.targets


def _obstacles(reply: SimReply) -> tuple[Obstacle, ...]:
    assert reply.obstacles is not None
    return reply.obstacles.obstacles


def _obstacle_public(obstacle: Obstacle) -> ObstaclePublic:
    return ObstaclePublic(id=obstacle.id, polygon=[list(corner) for corner in obstacle.polygon])


@router.get("", response_model=ClockPublic)
def get_clock(services: ServicesDep, _role: CurrentObserver) -> ClockPublic:
    return _clock(services.sim_request(GetClock()))


@router.put("/time-scale", response_model=ClockPublic)
def set_time_scale(body: TimeScaleUpdate, services: ServicesDep, _role: CurrentOperator) -> ClockPublic:
    """Real time is 1; 10 runs ten times faster; 'max' runs lockstep, as fast as computation allows."""
    return _clock(_checked(services.sim_request(SetTimeScale(scale=body.scale))))


@router.get("/wind", response_model=WindPublic)
def get_wind(services: ServicesDep, _role: CurrentObserver) -> WindPublic:
    return wind_public(_wind(services.sim_request(GetClock())))


@router.put("/wind", response_model=WindPublic)
def set_wind(body: WindPublic, services: ServicesDep, _role: CurrentOperator) -> WindPublic:
    request = SetWind(speed=body.speed, from_angle=math.radians(body.from_deg), gust_std=body.gust_std)
    return wind_public(_wind(_checked(services.sim_request(request))))


@router.post(
    "/reset",
    response_model=ClockPublic,
    responses={404: {"description": "Unknown vessel or berth"}, 422: {"description": "The pose puts the hull on land"}},
)
def reset(body: SimReset, services: ServicesDep, _role: CurrentOperator) -> ClockPublic:
    """Put a vessel at rest at a pose or a berth of the map, thrusters idle; it returns once the
    vessel's state shows the pose, so a mission created next starts from there."""
    harbour = services.harbour
    require_vessel(body.vessel, services.telemetry.vessels)
    if body.berth is not None:
        berth = harbour.berths.get(body.berth)
        if berth is None:
            raise HTTPException(
                status.HTTP_404_NOT_FOUND,
                f"Unknown berth '{body.berth}' on map '{harbour.id}'; known: {', '.join(harbour.berths)}.",
            )
        north, east, psi = berth.north, berth.east, berth.psi
    else:
        assert body.pose is not None  # SimReset's validator: a berth or a pose
        north, east, psi = body.pose.north, body.pose.east, body.pose.psi
        if not harbour.is_in_water(footprint_ned(north, east, psi)):
            raise HTTPException(
                status.HTTP_422_UNPROCESSABLE_CONTENT,
                f"The pose ({north:g}, {east:g}) puts the hull on land or outside map "
                f"'{harbour.id}'; choose a pose in water.",
            )
    reply = _checked(services.sim_request(ResetVessel(vessel=body.vessel, north=north, east=east, psi=psi)))
    services.await_pose(body.vessel, np.array([north, east, psi]))
    return _clock(reply)


@router.get("/traffic", response_model=list[TargetPublic])
def list_traffic(services: ServicesDep, _role: CurrentObserver) -> list[TargetPublic]:
    return [target_public(t) for t in _targets(services.sim_request(GetClock()))]


@router.post(
    "/traffic",
    response_model=TargetPublic,
    status_code=status.HTTP_201_CREATED,
    responses={409: {"description": "The id is taken"}},
)
def add_target(body: TargetCreate, services: ServicesDep, _role: CurrentOperator) -> TargetPublic:
    """A target vessel moving at constant velocity, or along `waypoints`, never giving way."""
    harbour = services.harbour
    for where, (north, east) in [
        ("pose", (body.pose.north, body.pose.east)),
        *((f"waypoints[{k}]", (w.north, w.east)) for k, w in enumerate(body.waypoints)),
    ]:
        if not harbour.is_in_water(footprint_ned(north, east, 0.0)):
            raise HTTPException(
                status.HTTP_422_UNPROCESSABLE_CONTENT,
                f"Target {where} ({north:g}, {east:g}) is on land or outside map '{harbour.id}'.",
            )
    course = math.radians(body.pose.heading_deg if body.course_deg is None else body.course_deg)
    reply = services.sim_request(
        AddTarget(
            id=body.id,
            north=body.pose.north,
            east=body.pose.east,
            course=course,
            speed=body.speed,
            length=body.length_m,
            waypoints=tuple((w.north, w.east) for w in body.waypoints),
            mmsi=body.mmsi,
        )
    )
    if not reply.ok:
        raise HTTPException(status.HTTP_409_CONFLICT, reply.error)
    return target_public(next(t for t in _targets(reply) if t.id == body.id))


@router.delete(
    "/traffic/{target_id}", status_code=status.HTTP_204_NO_CONTENT, responses={404: {"description": "No such target"}}
)
def remove_target(target_id: str, services: ServicesDep, _role: CurrentOperator) -> None:
    reply = services.sim_request(RemoveTarget(id=target_id))
    if not reply.ok:
        raise HTTPException(status.HTTP_404_NOT_FOUND, reply.error)


@router.get("/sensors", response_model=SensorsPublic)
def get_sensors(services: ServicesDep, _role: CurrentObserver) -> SensorsPublic:
    return sensors_public(_sensors(services.sim_request(GetClock())))


@router.put("/sensors", response_model=SensorsPublic)
def set_sensors(body: SensorsUpdate, services: ServicesDep, _role: CurrentOperator) -> SensorsPublic:
    """Set some of the simulated sensors' error levels at once (the others keep theirs)."""
    heading = None if body.heading_sigma_deg is None else math.radians(body.heading_sigma_deg)
    request = SetSensors(
        gnss_sigma_m=body.gnss_sigma_m,
        heading_sigma_rad=heading,
        ais_period_s=body.ais_period_s,
        ais_sigma_m=body.ais_sigma_m,
        ais_loss=body.ais_loss,
        lidar_rain_rate=body.lidar_rain_rate,
    )
    return sensors_public(_sensors(_checked(services.sim_request(request))))


@router.get("/faults", response_model=list[FaultPublic])
def list_faults(services: ServicesDep, _role: CurrentObserver) -> list[FaultPublic]:
    return [fault_public(f) for f in services.sim_request(GetClock()).faults]


@router.post(
    "/faults",
    response_model=FaultPublic,
    status_code=status.HTTP_201_CREATED,
    responses={
        404: {"description": "No such vessel"},
        409: {"description": "start_t is past: the simulator's clock is beyond it"},
        422: {"description": "An unknown kind or a wrong field"},
    },
)
def add_fault(body: FaultCreate, services: ServicesDep, _role: CurrentOperator) -> FaultPublic:
    """Inject a fault into the simulated vessel, now or at start_t, for duration_s or until deleted."""
    require_vessel(body.vessel, services.telemetry.vessels)
    clock = services.sim_request(GetClock()).clock
    assert clock is not None  # the simulator's replies carry it
    if (past := past_start(body.start_t, clock.t)) is not None:
        raise HTTPException(status.HTTP_409_CONFLICT, past)
    params = body.model_extra or {}
    for name, value in params.items():
        if isinstance(value, bool) or not isinstance(value, (int, float)) or not math.isfinite(value):
            raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, f"Fault field '{name}' must be a finite number.")
    request = AddFault(
        vessel=body.vessel,
        kind=body.kind,
        params={name: float(value) for name, value in params.items()},
        start_t=body.start_t,
        duration_s=body.duration_s,
    )
    reply = _checked(services.sim_request(request))
    return fault_public(next(f for f in reply.faults if f.id == reply.fault_id))


@router.delete(
    "/faults/{fault_id}", status_code=status.HTTP_204_NO_CONTENT, responses={404: {"description": "No such fault"}}
)
def remove_fault(fault_id: str, services: ServicesDep, _role: CurrentOperator) -> None:
    reply = services.sim_request(RemoveFault(id=fault_id))
    if not reply.ok:
        raise HTTPException(status.HTTP_404_NOT_FOUND, reply.error)


@router.get("/obstacles", response_model=list[ObstaclePublic])
def list_obstacles(services: ServicesDep, _role: CurrentObserver) -> list[ObstaclePublic]:
    return [_obstacle_public(o) for o in _obstacles(services.sim_request(GetClock()))]


@router.post(
    "/obstacles",
    response_model=ObstaclePublic,
    status_code=status.HTTP_201_CREATED,
    responses={
        409: {"description": "The id is taken"},
        422: {"description": "The polygon crosses itself, has no area, or lies on land or on a vessel"},
    },
)
def add_obstacle(body: ObstacleCreate, services: ServicesDep, _role: CurrentOperator) -> ObstaclePublic:
    """A static polygon the simulated lidar sees and the map does not (a moored boat, a pontoon); the
    mission metrics count the hull's clearance to it."""
    problem = unmapped.shape_problem(body.polygon) or unmapped.water_problem(body.polygon, services.harbour.water)
    if problem is not None:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, problem)
    if body.id is not None and any(o.id == body.id for o in _obstacles(services.sim_request(GetClock()))):
        raise HTTPException(
            status.HTTP_409_CONFLICT, f"An obstacle named '{body.id}' is already in the world; choose another id."
        )
    polygon = tuple((north, east) for north, east in body.polygon)
    reply = _checked(services.sim_request(AddObstacle(id=body.id, polygon=polygon)))
    return _obstacle_public(_obstacles(reply)[-1])


@router.delete(
    "/obstacles/{obstacle_id}",
    status_code=status.HTTP_204_NO_CONTENT,
    responses={404: {"description": "No such obstacle"}},
)
def remove_obstacle(obstacle_id: str, services: ServicesDep, _role: CurrentOperator) -> None:
    reply = services.sim_request(RemoveObstacle(id=obstacle_id))
    if not reply.ok:
        raise HTTPException(status.HTTP_404_NOT_FOUND, reply.error)
