from __future__ import annotations

from importlib.metadata import version

from fastapi import APIRouter

from backend.api.schemas import Health

router = APIRouter(prefix="/health", tags=["health"])

VERSION = version("ferry")


@router.get("", response_model=Health)
async def health() -> Health:
    """Liveness; the only endpoint that needs no token."""
    return Health(status="ok", version=VERSION)
