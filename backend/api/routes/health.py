from __future__ import annotations

from importlib.metadata import version

from fastapi import APIRouter, Request

from backend.api.schemas import Health

router = APIRouter(prefix="/health", tags=["health"])

VERSION = version("ferry")


@router.get("", response_model=Health)
async def health(request: Request) -> Health:
    """Liveness, the harbour map this backend runs and where its 3D view is; the only endpoint that
    needs no token."""
    settings = request.app.state.settings
    return Health(status="ok", version=VERSION, map=settings.map, view_3d_port=settings.viser_port or None)
