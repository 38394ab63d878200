"""Dependencies of the routes: the services, and the two roles of CONTRACT.md's bearer tokens."""

from __future__ import annotations

import secrets
from collections.abc import Iterable
from enum import StrEnum
from typing import Annotated

from fastapi import Depends, Header, HTTPException, Request, status
from fastapi.security import HTTPAuthorizationCredentials, HTTPBearer

from backend.core.config import CLIENT_HEADER
from backend.services import Services

_bearer = HTTPBearer(auto_error=False, description="An observer token reads; an operator token also commands.")


class Role(StrEnum):
    observer = "observer"
    operator = "operator"


async def get_services(request: Request) -> Services:
    return request.app.state.services


ServicesDep = Annotated[Services, Depends(get_services)]


def role_of(token: str, services: Services) -> Role | None:
    """The role a token grants; compared in constant time, so timing reveals nothing of a token."""
    s = services.settings
    assert s.operator_token is not None and s.observer_token is not None  # Settings.with_tokens() at startup
    if secrets.compare_digest(token.encode(), s.operator_token.encode()):
        return Role.operator
    if secrets.compare_digest(token.encode(), s.observer_token.encode()):
        return Role.observer
    return None


async def current_role(
    services: ServicesDep, credentials: Annotated[HTTPAuthorizationCredentials | None, Depends(_bearer)]
) -> Role:
    if credentials is None:
        raise HTTPException(
            status.HTTP_401_UNAUTHORIZED,
            "This request needs an 'Authorization: Bearer <token>' header.",
            headers={"WWW-Authenticate": "Bearer"},
        )
    role = role_of(credentials.credentials, services)
    if role is None:
        raise HTTPException(
            status.HTTP_401_UNAUTHORIZED,
            "The bearer token is not valid for this server.",
            headers={"WWW-Authenticate": "Bearer"},
        )
    return role


async def current_operator(role: Annotated[Role, Depends(current_role)]) -> Role:
    if role is not Role.operator:
        raise HTTPException(
            status.HTTP_403_FORBIDDEN, "This command needs an operator token; an observer token only reads."
        )
    return role


CurrentObserver = Annotated[Role, Depends(current_role)]
CurrentOperator = Annotated[Role, Depends(current_operator)]


def unknown_vessel(vessel: str) -> str:
    """The one sentence for a vessel id the server does not know (REST 404, WebSocket close)."""
    return f"Unknown vessel '{vessel}'; GET /api/v1/vessels lists the known ones."


def require_vessel(vessel: str, known: Iterable[str]) -> str:
    """`vessel`, or the 404 with unknown_vessel's sentence when it is not among `known`."""
    if vessel not in known:
        raise HTTPException(status.HTTP_404_NOT_FOUND, unknown_vessel(vessel))
    return vessel


async def _known_vessel(vessel_id: str, services: ServicesDep) -> str:
    return require_vessel(vessel_id, services.telemetry.vessels)


async def _driven_vessel(vessel_id: str, services: ServicesDep) -> str:
    return require_vessel(vessel_id, services.settings.vessels)


VesselDep = Annotated[str, Depends(_known_vessel)]
"""The path's `vessel_id`, a vessel the backend knows of (configured, or heard on the bus)."""
DrivenVesselDep = Annotated[str, Depends(_driven_vessel)]
"""The path's `vessel_id`, a vessel this backend's mission runner drives (commands go to it)."""


ClientDep = Annotated[
    str | None,
    Header(
        alias=CLIENT_HEADER,
        min_length=1,
        max_length=64,
        description="the console or script sending the command (docs/command-authority.md); none: a script",
    ),
]
"""Who sends a command, for command authority: the console's id, or None for a script that sends none."""


async def _commanded_vessel(
    vessel_id: DrivenVesselDep, _role: CurrentOperator, services: ServicesDep, client: ClientDep = None
) -> str:
    services.authority.require(vessel_id, client)  # ControlRefused: 409 (api/errors.py)
    return vessel_id


CommandedVesselDep = Annotated[str, Depends(_commanded_vessel)]
"""The path's `vessel_id`, driven here, commanded by an operator whose client may command it now."""
