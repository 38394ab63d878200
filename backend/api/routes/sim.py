"""The simulator's controls: clock, time scale, wind, reset, sent to the simulator over the bus
wherever it runs. Against a real vessel (no simulator answering) they give 503."""

from __future__ import annotations

import math

from fastapi import APIRouter, HTTPException, status

from backend.api.deps import CurrentObserver, CurrentOperator, ServicesDep
from backend.api.schemas import ClockPublic, SimReset, TimeScaleUpdate, WindPublic, heading_deg_from
from bus.messages import GetClock, ResetVessel, SetTimeScale, SetWind, SimReply

router = APIRouter(prefix="/sim", tags=["sim"])


def _checked(reply: SimReply) -> SimReply:
    if not reply.ok:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, reply.error)
    return reply


def _clock(reply: SimReply) -> ClockPublic:
    c = reply.clock
    return ClockPublic(t=c.t, time_scale=c.time_scale, running=c.running)


@router.get("", response_model=ClockPublic)
def get_clock(services: ServicesDep, _role: CurrentObserver) -> ClockPublic:
    return _clock(services.sim_request(GetClock()))


@router.put("/time-scale", response_model=ClockPublic)
def set_time_scale(body: TimeScaleUpdate, services: ServicesDep, _role: CurrentOperator) -> ClockPublic:
    """Real time is 1; 10 runs ten times faster; 'max' runs lockstep, as fast as computation allows."""
    return _clock(_checked(services.sim_request(SetTimeScale(scale=body.scale))))


@router.get("/wind", response_model=WindPublic)
def get_wind(services: ServicesDep, _role: CurrentObserver) -> WindPublic:
    w = services.sim_request(GetClock()).wind
    return WindPublic(speed=w.speed, from_deg=heading_deg_from(w.from_angle), gust_std=w.gust_std)


@router.put("/wind", response_model=WindPublic)
def set_wind(body: WindPublic, services: ServicesDep, _role: CurrentOperator) -> WindPublic:
    w = _checked(services.sim_request(SetWind(speed=body.speed, from_angle=math.radians(body.from_deg),
                                              gust_std=body.gust_std))).wind
    return WindPublic(speed=w.speed, from_deg=heading_deg_from(w.from_angle), gust_std=w.gust_std)


@router.post("/reset", response_model=ClockPublic)
def reset(body: SimReset, services: ServicesDep, _role: CurrentOperator) -> ClockPublic:
    """Put a vessel at rest at a pose (or, with maps, a berth), thrusters idle."""
    if body.berth is not None:
        raise HTTPException(status.HTTP_422_UNPROCESSABLE_CONTENT, "Reset to a berth needs the harbour maps.")
    pose = body.pose
    return _clock(_checked(services.sim_request(
        ResetVessel(vessel=body.vessel, north=pose.north, east=pose.east, psi=pose.psi))))
