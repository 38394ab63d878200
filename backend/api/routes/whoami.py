"""Which role the caller's token grants, so a console shows only the commands it may give."""

from __future__ import annotations

from fastapi import APIRouter

from backend.api.deps import CurrentObserver
from backend.api.schemas import WhoAmIPublic

router = APIRouter(prefix="/whoami", tags=["auth"])


@router.get("", response_model=WhoAmIPublic)
def whoami(role: CurrentObserver) -> WhoAmIPublic:
    return WhoAmIPublic(role=role.value)
