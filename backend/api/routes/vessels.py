from __future__ import annotations

from fastapi import APIRouter, HTTPException, status

from backend.api.deps import CurrentObserver, ServicesDep
from backend.api.schemas import VesselState

router = APIRouter(prefix="/vessels", tags=["vessels"])


@router.get("", response_model=list[str])
async def list_vessels(services: ServicesDep, _role: CurrentObserver) -> list[str]:
    """Ids of the vessels the backend knows of (configured, or heard on the bus)."""
    return sorted(services.telemetry.vessels)


@router.get("/{vessel_id}/state", response_model=VesselState,
            responses={404: {"description": "Unknown vessel"}, 503: {"description": "No navigation yet"}})
async def get_vessel_state(vessel_id: str, services: ServicesDep, _role: CurrentObserver) -> VesselState:
    """The latest navigation, thruster state and wind heard on the bus."""
    if vessel_id not in services.telemetry.vessels:
        raise HTTPException(status.HTTP_404_NOT_FOUND,
                            f"Unknown vessel '{vessel_id}'; GET /api/v1/vessels lists the known ones.")
    state = services.states.get(vessel_id)
    if state is None:
        raise HTTPException(status.HTTP_503_SERVICE_UNAVAILABLE,
                            f"No navigation from '{vessel_id}' has arrived yet; try again in a second.")
    return state
