from __future__ import annotations

from collections.abc import Iterator
from contextlib import contextmanager
from pathlib import Path

import pytest
from fastapi import FastAPI
from fastapi.testclient import TestClient

from backend.api.main import create_app
from backend.core.config import Settings
from sim.config import SensorSettings
from tests.utils.network import loopback_endpoint, peer_config
from tests.utils.vessel_side import vessel_side

OPERATOR, OBSERVER = "operator-token", "observer-token"


@contextmanager
def embedded_app(data_dir: Path, sensors: SensorSettings = SensorSettings(), **overrides) -> Iterator[FastAPI]:
    """The backend's app (not yet started) with the vessel side running in this process
    (tests/utils/vessel_side.py), on their own loopback bus and data folder; the simulated sensors
    `make run`'s unless given."""
    settings = Settings(
        operator_token=OPERATOR,
        observer_token=OBSERVER,
        data_dir=data_dir,
        **{"time_scale": 10.0, "viser_port": 0, **overrides},
    )
    endpoint = loopback_endpoint()
    with vessel_side(settings.map, settings.vessels, settings.time_scale, endpoint, sensors):
        yield create_app(settings, peer_config(connect=endpoint))


@contextmanager
def embedded(data_dir: Path, sensors: SensorSettings = SensorSettings(), **overrides) -> Iterator[TestClient]:
    """The backend under a TestClient with the vessel side in this process (embedded_app)."""
    with embedded_app(data_dir, sensors, **overrides) as app, TestClient(app) as client:
        yield client


@pytest.fixture
def client(tmp_path):
    """The backend and the vessel side, the simulator running ten times real time."""
    with embedded(tmp_path) as test_client:
        yield test_client


@pytest.fixture
def operator():
    return {"Authorization": f"Bearer {OPERATOR}"}


@pytest.fixture
def observer():
    return {"Authorization": f"Bearer {OBSERVER}"}
