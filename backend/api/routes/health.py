from __future__ import annotations

from importlib.metadata import version

from fastapi import APIRouter, Request

from backend.api.schemas import Health

router = APIRouter(prefix="/health", tags=["health"])

VERSION = version("ferry")


@router.get("", response_model=Health)
async def health(request: Request) -> Health:
    """Liveness, and the harbour map this backend runs; the only endpoint that needs no token."""
    return Health(status="ok", version=VERSION, map=request.app.state.settings.map)
