"""Public views of bus state, shared by the REST routes and the WebSocket stream."""

from __future__ import annotations

import math

from backend.api.schemas import (Pose, PosePublic, TargetPublic, ThrusterPublic, Velocity, VesselState, WindPublic,
                                 heading_deg_from)
from backend.telemetry import Telemetry
from bus.messages import TargetState, Wind
from maps.geodesy import ned_to_wgs84
from maps.harbour import HarbourMap


def wind_public(wind: Wind) -> WindPublic:
    return WindPublic(speed=wind.speed, from_deg=heading_deg_from(wind.from_angle), gust_std=wind.gust_std)


def target_public(target: TargetState) -> TargetPublic:
    course_deg = heading_deg_from(target.course)
    return TargetPublic(id=target.id, pose=Pose(north=target.north, east=target.east, heading_deg=course_deg),
                        speed=target.speed, course_deg=course_deg, length_m=target.length, beam_m=target.beam)


def vessel_state(vessel: str, telemetry: Telemetry, harbour: HarbourMap) -> VesselState | None:
    """The vessel's latest state, or None before its first navigation message."""
    heard = telemetry.vessels.get(vessel)
    if heard is None or heard.nav is None:
        return None
    nav, actuators, wind = heard.nav, heard.actuators, telemetry.wind
    lat, lon = ned_to_wgs84(nav.north, nav.east, harbour.origin)
    return VesselState(
        t=nav.t,
        pose=PosePublic(north=nav.north, east=nav.east, heading_deg=heading_deg_from(nav.psi),
                        lat=float(lat), lon=float(lon)),
        velocity=Velocity(u=nav.u, v=nav.v, r_deg_s=math.degrees(nav.r)),
        thrusters=[ThrusterPublic(azimuth_deg=heading_deg_from(th.azimuth), force_n=th.force, rpm=th.rpm)
                   for th in (actuators.thrusters if actuators else ())],
        mode="idle",
        mission=None,
        wind=None if wind is None else wind_public(wind),
    )
