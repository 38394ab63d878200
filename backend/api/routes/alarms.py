"""Alarms (CONTRACT.md; docs/alarms.md): what needs the operator, by severity, until acknowledged and
its condition has gone; kept across restarts. Acknowledging needs the operator role."""

from __future__ import annotations

from typing import Annotated

from fastapi import APIRouter, HTTPException, Path, Query, status

from backend.alarms import UnknownAlarm
from backend.api.deps import CurrentObserver, CurrentOperator, ServicesDep
from backend.api.schemas import AlarmAcknowledge, AlarmPublic
from backend.views import alarm_public

router = APIRouter(prefix="/alarms", tags=["alarms"])

AlarmId = Annotated[int, Path(ge=1, le=2**63 - 1, description="as GET /alarms gives it")]
"""The database's integer key: a larger number is no alarm's and must not reach SQLite (a 500 before)."""


@router.get("", response_model=list[AlarmPublic])
def list_alarms(
    services: ServicesDep,
    _role: CurrentObserver,
    vessel: str | None = None,
    active: Annotated[
        bool, Query(description="only those not yet cleared: active, or rectified and not yet acknowledged")
    ] = False,
    limit: Annotated[int, Query(ge=1, le=1000)] = 100,
) -> list[AlarmPublic]:
    """Alarms in every state, newest first (kept across restarts); `active=true`: the operator's list."""
    alarms = services.alarms.live(vessel)[:limit] if active else services.alarms.history(vessel, limit)
    return [alarm_public(a) for a in alarms]


@router.post("/{alarm_id}/acknowledge", response_model=AlarmPublic, responses={404: {"description": "Unknown alarm"}})
def acknowledge_alarm(
    alarm_id: AlarmId, services: ServicesDep, _role: CurrentOperator, body: AlarmAcknowledge | None = None
) -> AlarmPublic:
    """An active alarm stays active, acknowledged; a rectified one clears. Acknowledging one that is
    acknowledged (or cleared) already changes nothing and answers it as it is, with who acknowledged it."""
    try:
        alarm = services.alarms.acknowledge(alarm_id, by=(body.by if body and body.by else "operator"))
    except UnknownAlarm as error:
        raise HTTPException(status.HTTP_404_NOT_FOUND, str(error)) from error
    return alarm_public(alarm)
