from __future__ import annotations

import time

from fastapi import APIRouter, HTTPException, status

from backend.api.deps import (
    CommandedVesselDep,
    CurrentObserver,
    CurrentOperator,
    DrivenVesselDep,
    ServicesDep,
    VesselDep,
)
from backend.api.schemas import ManualCommandRequest, SafeModeRequest, VesselModePublic, VesselState
from backend.core.config import MANUAL_MAX_RTT_S, MANUAL_MAX_TELEMETRY_AGE_S
from backend.services import Services
from backend.views import mission_ref

router = APIRouter(prefix="/vessels", tags=["vessels"])


@router.get("", response_model=list[str])
async def list_vessels(services: ServicesDep, _role: CurrentObserver) -> list[str]:
    """Ids of the vessels the backend knows of (configured, or heard on the bus)."""
    return sorted(services.telemetry.vessels)


@router.get(
    "/{vessel_id}/state",
    response_model=VesselState,
    responses={404: {"description": "Unknown vessel"}, 503: {"description": "No navigation yet"}},
)
async def get_vessel_state(_role: CurrentObserver, vessel_id: VesselDep, services: ServicesDep) -> VesselState:
    """The latest navigation, thruster state and wind heard on the bus, with how old that navigation
    is in wall time; `stale` says when it is no longer current (the vessel side has gone silent)."""
    state = services.states.get(vessel_id)
    if state is None:
        raise HTTPException(
            status.HTTP_503_SERVICE_UNAVAILABLE,
            f"No navigation from '{vessel_id}' has arrived yet; try again in a second.",
        )
    # Made per navigation message; what can change without one (a silent vessel side) is read now.
    runner, health = services.runner, services.health
    return state.model_copy(
        update={
            "mode": runner.mode(vessel_id),
            "mission": mission_ref(runner.current(vessel_id)),
            "age_s": health.nav_age_s(vessel_id),
            "stale": health.nav_stale(vessel_id),
        }
    )


def _mode(vessel_id: str, services: Services) -> VesselModePublic:
    runner = services.runner
    return VesselModePublic(
        vessel=vessel_id, mode=runner.mode(vessel_id), mission=mission_ref(runner.current(vessel_id))
    )


@router.post(
    "/{vessel_id}/safe-mode",
    response_model=VesselModePublic,
    responses={
        404: {"description": "Unknown vessel"},
        503: {"description": "Safe mode is set, but the DP node did not confirm it in time (it may be down)"},
    },
)
def safe_mode(
    _role: CurrentOperator, vessel_id: DrivenVesselDep, body: SafeModeRequest, services: ServicesDep
) -> VesselModePublic:
    """Paper H's safe mode, from any state, at once: autonomy stops, the mission's state becomes
    SafeMode, DP is off and the thrusters take manual commands only (idle without one). It answers
    once the DP node says it has taken safe mode; without that word within a second, 503 (safe mode
    stays set on the shore side, and the thrusters stop on their own command timeout)."""
    asked = time.monotonic()
    services.runner.safe_mode(vessel_id, body.reason)
    services.await_safe_mode(vessel_id, asked)  # VesselSideUnavailable: 503 (api/errors.py)
    return _mode(vessel_id, services)


@router.post(
    "/{vessel_id}/manual",
    response_model=VesselModePublic,
    responses={
        404: {"description": "Unknown vessel"},
        409: {"description": "Not in safe mode, another client holds control, or the link is too poor to steer by"},
        503: {"description": "The DP node is not heard, so the command would not reach the thrusters"},
    },
)
def manual(vessel_id: CommandedVesselDep, body: ManualCommandRequest, services: ServicesDep) -> VesselModePublic:
    """A dead-man command: it acts for hold_s seconds of vessel time, then the thrusters idle. One
    that thrusts is refused (409) when the sender's link, as it measured it, is too poor to steer by
    (GET /health `link_limits`); a stop never is. A script that leaves the figures out is not checked."""
    if (poor_link := _link_refusal(body)) is not None:
        raise HTTPException(status.HTTP_409_CONFLICT, poor_link)
    if services.runner.mode(vessel_id) == "safe":  # else the 409 below, whatever the DP node
        services.require_control(vessel_id)  # VesselSideUnavailable: 503 (api/errors.py)
    refusal = services.runner.manual(vessel_id, body.surge_n, body.sway_n, body.yaw_nm, body.hold_s)
    if refusal is not None:
        raise HTTPException(status.HTTP_409_CONFLICT, refusal.reason)
    return _mode(vessel_id, services)


def _link_refusal(body: ManualCommandRequest) -> str | None:
    if body.is_stop:
        return None
    if body.rtt_s is not None and body.rtt_s > MANUAL_MAX_RTT_S:
        return (
            f"The round trip to the console is {body.rtt_s * 1000:.0f} ms, over the "
            f"{MANUAL_MAX_RTT_S * 1000:.0f} ms manual control allows: steer once the link is better."
        )
    if body.telemetry_age_s is not None and body.telemetry_age_s > MANUAL_MAX_TELEMETRY_AGE_S:
        return (
            f"The console's newest telemetry is {body.telemetry_age_s:.1f} s old, over the "
            f"{MANUAL_MAX_TELEMETRY_AGE_S:g} s manual control allows: steer once it is current."
        )
    return None


@router.post(
    "/{vessel_id}/rearm",
    response_model=VesselModePublic,
    responses={
        404: {"description": "Unknown vessel"},
        409: {"description": "Not in safe mode, or another client holds control"},
    },
)
def rearm(vessel_id: CommandedVesselDep, services: ServicesDep) -> VesselModePublic:
    """Leave safe mode: the mission is aborted and the vessel is idle (DP holds where it is)."""
    refusal = services.runner.rearm(vessel_id)
    if refusal is not None:
        raise HTTPException(status.HTTP_409_CONFLICT, refusal.reason)
    return _mode(vessel_id, services)
