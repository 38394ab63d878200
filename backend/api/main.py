"""The FastAPI app: routers under /api/v1, one per resource (CONTRACT.md)."""

from __future__ import annotations

from contextlib import asynccontextmanager

from fastapi import APIRouter, FastAPI

from backend.api import errors
from backend.api.routes import health, sim, telemetry, vessels
from backend.core.config import Settings
from backend.services import Services
from bus.session import BusConfig

API_PREFIX = "/api/v1"


def create_app(settings: Settings, bus_config: BusConfig | None = None) -> FastAPI:
    """An app for these settings; the bus and the embedded simulator open with it and close with it."""
    settings = settings.with_tokens()

    @asynccontextmanager
    async def lifespan(app: FastAPI):
        app.state.services = Services.open(settings, bus_config)
        try:
            yield
        finally:
            app.state.services.close()

    app = FastAPI(title="milliAmpere ferry: operator console and mission backend", version=health.VERSION,
                  lifespan=lifespan)
    app.state.settings = settings
    api = APIRouter(prefix=API_PREFIX)
    for module in (health, vessels, sim, telemetry):
        api.include_router(module.router)
    app.include_router(api)
    errors.install(app)
    return app
