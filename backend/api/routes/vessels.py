from __future__ import annotations

import math

from fastapi import APIRouter, HTTPException, status

from backend.api.deps import CurrentObserver, ServicesDep
from backend.api.schemas import PosePublic, ThrusterPublic, Velocity, VesselState, WindPublic, heading_deg_from

router = APIRouter(prefix="/vessels", tags=["vessels"])


@router.get("", response_model=list[str])
def list_vessels(services: ServicesDep, _role: CurrentObserver) -> list[str]:
    """Ids of the vessels the backend knows of (configured, or heard on the bus)."""
    return sorted(services.telemetry.vessels)


@router.get("/{vessel_id}/state", response_model=VesselState,
            responses={404: {"description": "Unknown vessel"}, 503: {"description": "No navigation yet"}})
def vessel_state(vessel_id: str, services: ServicesDep, _role: CurrentObserver) -> VesselState:
    """The latest navigation, thruster state and wind heard on the bus."""
    telemetry = services.telemetry.vessels.get(vessel_id)
    if telemetry is None:
        raise HTTPException(status.HTTP_404_NOT_FOUND,
                            f"Unknown vessel '{vessel_id}'; GET /api/v1/vessels lists the known ones.")
    nav, actuators = telemetry.nav, telemetry.actuators
    if nav is None:
        raise HTTPException(status.HTTP_503_SERVICE_UNAVAILABLE,
                            f"No navigation from '{vessel_id}' has arrived yet; try again in a second.")
    wind = services.telemetry.wind
    return VesselState(
        t=nav.t,
        pose=PosePublic(north=nav.north, east=nav.east, heading_deg=heading_deg_from(nav.psi)),
        velocity=Velocity(u=nav.u, v=nav.v, r_deg_s=math.degrees(nav.r)),
        thrusters=[ThrusterPublic(azimuth_deg=heading_deg_from(th.azimuth), force_n=th.force, rpm=th.rpm)
                   for th in (actuators.thrusters if actuators else ())],
        mode="idle",
        mission=None,
        wind=None if wind is None else WindPublic(speed=wind.speed, from_deg=heading_deg_from(wind.from_angle),
                                                  gust_std=wind.gust_std),
    )
