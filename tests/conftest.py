from __future__ import annotations

import pytest

from bus.session import Bus
from tests.utils.network import loopback_endpoint, peer_config


@pytest.fixture
def bus():
    """A peer session listening on its own loopback port."""
    with Bus(peer_config(listen=loopback_endpoint())) as session:
        yield session
