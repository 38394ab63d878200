"""The FastAPI app: routers under /api/v1, one per resource (CONTRACT.md)."""

from __future__ import annotations

from contextlib import asynccontextmanager
from pathlib import Path

from fastapi import APIRouter, FastAPI
from fastapi.middleware.cors import CORSMiddleware
from fastapi.staticfiles import StaticFiles

from backend.api import errors, openapi
from backend.api.deps import role_of
from backend.api.fallback import ApiFallback
from backend.api.middleware import AuditLog, BodyLimit
from backend.api.routes import (
    alarms,
    audit,
    control,
    events,
    health,
    maps,
    missions,
    plans,
    sim,
    telemetry,
    traffic,
    vessels,
    whoami,
)
from backend.core.config import CLIENT_HEADER, Settings
from backend.services import Services
from bus.session import BusConfig

API_PREFIX = "/api/v1"
DESCRIPTION = (
    "The REST API of CONTRACT.md. The telemetry WebSocket, `/api/v1/ws/telemetry?vessel={id}&token={token}`, "
    "sends JSON messages each of which is a `TelemetryMessage` (components.schemas), discriminated on `type`."
)
CONSOLE_DIST = Path(__file__).resolve().parents[2] / "frontend" / "dist"
"""The built console (`make run` builds it); where it is missing, `/` serves nothing."""


def create_app(settings: Settings, bus_config: BusConfig | None = None) -> FastAPI:
    """An app for these settings; its services (bus, runner, database, ...) open with it and close with it."""
    settings = settings.with_tokens()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        app.state.services = Services.open(settings, bus_config)
        try:
            yield
        finally:
            app.state.services.close()

    app = FastAPI(
        title="milliAmpere ferry: operator console and mission backend", version=health.VERSION, lifespan=lifespan
    )
    app.state.settings = settings
    api = APIRouter(prefix=API_PREFIX)
    for module in (
        health,
        maps,
        vessels,
        control,
        missions,
        plans,
        sim,
        traffic,
        telemetry,
        events,
        audit,
        alarms,
        whoami,
    ):
        api.include_router(module.router)
    app.include_router(api)
    # After the routes, which match first: the rest of /api answers as the API does, not as the console.
    app.mount(API_PREFIX, ApiFallback(app), name="api-fallback")
    if CONSOLE_DIST.is_dir():  # mounted last: every route above matches first
        app.mount("/", StaticFiles(directory=CONSOLE_DIST, html=True), name="console")
    errors.install(app)
    openapi.install(app, DESCRIPTION)
    # The last added is outermost: the audit log sees every command, even one refused for its size.
    app.add_middleware(BodyLimit)
    app.add_middleware(
        AuditLog,
        record=lambda **row: app.state.services.db.record_command(**row),
        role_of_token=lambda token: _role_name(token, app.state.services),
    )
    if settings.cors_origins:
        app.add_middleware(
            CORSMiddleware,
            allow_origins=settings.cors_origins,
            allow_methods=["*"],
            allow_headers=["Authorization", "Content-Type", CLIENT_HEADER],
        )
    return app


def _role_name(token: str, services: Services) -> str:
    role = role_of(token, services)
    return role.value if role else "invalid"
