from __future__ import annotations

from importlib.metadata import version

from fastapi import APIRouter, Request

from backend.api.schemas import Health

router = APIRouter(prefix="/health", tags=["health"])

VERSION = version("ferry")


@router.get("", response_model=Health)
async def health(request: Request) -> Health:
    """Liveness, the harbour map this backend runs and where its 3D view is, and the vessel side's
    health on wall time (each component's age, navigation's age); the only endpoint that needs no token."""
    settings = request.app.state.settings
    health = Health(status="ok", version=VERSION, map=settings.map, view_3d_port=settings.viser_port or None)
    services = getattr(request.app.state, "services", None)
    if services is None:  # the app is not started (a test of the settings alone)
        return health
    return health.model_copy(
        update={
            "components": services.components(),
            "vessels": [services.vessel_health(v) for v in settings.vessels],
            "planners_ready": services.planners_ready,
        }
    )
