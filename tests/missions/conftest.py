from __future__ import annotations

import math

import pytest

from bus.session import Bus
from maps.loader import load_map
from sim.config import SensorSettings
from sim.wind import WindSettings
from tests.utils.harness import Harness
from tests.utils.network import loopback_endpoint, peer_config
from tests.utils.planners import fake_planners

d = math.radians
WIND_3 = WindSettings(speed=3.0, from_angle=d(45.0))
SETTLE_S = 60.0
"""Sim seconds the vessel holds at its start before a mission starts, so DP's integral has found the
wind, as it would have at a berth. (The simulated wind starts at full strength at t = 0, and the
vessel, not moored, yaws until DP catches up: within 3 m/s from 45 deg at Paper H's start berth its
hull corner touches the quay in the first seconds, before any mission.)"""


@pytest.fixture(scope="module")
def brattora():
    return load_map("brattora")


@pytest.fixture(scope="module")
def ravnkloa():
    return load_map("ravnkloa")


def open_harness(harbour, start, planners=None, wind=WindSettings(), sensors=SensorSettings(), lidar=None):
    """A harness on its own loopback bus, settled at `start`; the caller closes harness and bus."""
    bus = Bus(peer_config(listen=loopback_endpoint()))
    harness = Harness(bus, harbour, planners or fake_planners(harbour), start, wind=wind, sensors=sensors, lidar=lidar)
    harness.run_for(SETTLE_S)
    return harness, bus


@pytest.fixture
def harness_factory():
    opened = []

    def factory(harbour, start, planners=None, wind=WindSettings(), sensors=SensorSettings(), lidar=None):
        harness, bus = open_harness(harbour, start, planners, wind, sensors, lidar)
        opened.append((harness, bus))
        return harness

    yield factory
    for harness, bus in opened:
        harness.close()
        bus.close()


# A short crossing across the Ravnkloa river with every phase of Paper H's (ravnkloa berth to fosenkaia).
RIVER_START = (-48.1, 0.0, d(90.0))
RIVER_UNDOCK = (-37.0, 0.0, d(0.0))
RIVER_TRANSIT = [(0.0, 0.0, d(0.0)), (0.0, 0.0, d(90.0)), (37.1, 20.0, d(90.0))]
RIVER_DOCK = (48.1, 20.0, d(90.0))


def river_crossing(harness):
    return harness.runner.create_crossing("milliampere", RIVER_UNDOCK, RIVER_TRANSIT, RIVER_DOCK)
