from __future__ import annotations

import os

import pytest

# The suite's apps, and the servers its tests start as processes, build their planners' solvers on a
# plan's demand: a prebuild is minutes of background CPU on the suite's two cores (a test that needs
# one turns it on in its Settings).
os.environ.setdefault("FERRY_PREBUILD_PLANNERS", "false")

from bus.session import Bus
from tests.utils.network import loopback_endpoint, peer_config


@pytest.fixture
def bus():
    """A peer session listening on its own loopback port."""
    with Bus(peer_config(listen=loopback_endpoint())) as session:
        yield session
