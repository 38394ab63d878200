"""Command authority (CONTRACT.md `/vessels/{id}/control`; docs/command-authority.md): who may command
a vessel, taken explicitly by a console and held on a lease it renews."""

from __future__ import annotations

from typing import Any

from fastapi import APIRouter

from backend.api.deps import ClientDep, CurrentObserver, CurrentOperator, DrivenVesselDep, ServicesDep
from backend.api.schemas import ControlHolder, ControlPublic, ControlTake
from backend.authority import CommandAuthority

router = APIRouter(prefix="/vessels", tags=["control"])

REFUSED: dict[int | str, dict[str, Any]] = {
    404: {"description": "Unknown vessel"},
    409: {"description": "Another client holds control"},
}


def _public(vessel: str, authority: CommandAuthority) -> ControlPublic:
    lease = authority.holder(vessel)
    return ControlPublic(
        vessel=vessel,
        holder=ControlHolder(client=lease.client, operator=lease.operator) if lease else None,
        since=lease.since if lease else None,
        lease_s=authority.lease_s,
        expires_in_s=authority.expires_in_s(lease) if lease else None,
    )


@router.get("/{vessel_id}/control", response_model=ControlPublic, responses={404: {"description": "Unknown vessel"}})
def get_control(vessel_id: DrivenVesselDep, services: ServicesDep, _role: CurrentObserver) -> ControlPublic:
    """Who holds command authority of the vessel, since when, and how long the lease has left."""
    return _public(vessel_id, services.authority)


@router.post("/{vessel_id}/control", response_model=ControlPublic, responses=REFUSED)
def take_control(
    vessel_id: DrivenVesselDep, body: ControlTake, services: ServicesDep, _role: CurrentOperator
) -> ControlPublic:
    """Take control, or renew it (the same call from the holder, keeping `since`). While another
    client holds an unexpired lease: 409 naming it, unless `force` is true."""
    services.authority.take(vessel_id, body.client, body.operator or "operator", body.force)
    return _public(vessel_id, services.authority)


@router.delete("/{vessel_id}/control", response_model=ControlPublic, responses=REFUSED)
def release_control(
    vessel_id: DrivenVesselDep, services: ServicesDep, _role: CurrentOperator, client: ClientDep = None
) -> ControlPublic:
    """Give control back (the holder, naming itself in X-Ferry-Client); nobody holding it is no error."""
    services.authority.release(vessel_id, client)
    return _public(vessel_id, services.authority)
