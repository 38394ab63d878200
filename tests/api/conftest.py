from __future__ import annotations

import pytest
from fastapi.testclient import TestClient

from backend.api.main import create_app
from backend.core.config import Settings
from tests.utils.network import loopback_endpoint, peer_config

OPERATOR, OBSERVER = "operator-token", "observer-token"


@pytest.fixture
def client():
    """The embedded default on its own loopback bus, simulator running ten times real time."""
    settings = Settings(operator_token=OPERATOR, observer_token=OBSERVER, time_scale=10.0)
    with TestClient(create_app(settings, peer_config(listen=loopback_endpoint()))) as test_client:
        yield test_client


@pytest.fixture
def operator():
    return {"Authorization": f"Bearer {OPERATOR}"}


@pytest.fixture
def observer():
    return {"Authorization": f"Bearer {OBSERVER}"}
