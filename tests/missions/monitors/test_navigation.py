"""The navigation and GNSS monitors on the observer's estimates from the simulator's sensor models
(tests/navigation/sailing.py, the realistic levels of `make run`): quiet on a manoeuvring run, raised
within 2 s of each navigation fault of sim.faults, rectified once it has gone."""

from __future__ import annotations

import numpy as np
import pytest

from missions.config import MONITOR_CLEAR_S
from missions.monitors.board import VesselMonitors
from missions.monitors.navigation import NavigationMonitor
from sim.faults import Fault, GnssDegraded, GnssJump, GnssLoss, HeadingLoss, NavDropout
from tests.navigation.sailing import sail

ONSET_S, FAULT_S, RUN_S = 30.0, 5.0, 60.0


def tampered(fault: Fault):
    rng = np.random.default_rng(7)

    def tamper(t, fix, sample):
        if ONSET_S <= t < ONSET_S + FAULT_S:
            return fault.gnss(fix, rng), fault.imu(sample)
        return fix, sample

    return tamper


def changes(fault: Fault | None, seed: int = 1) -> list:
    """Each raise and rectify of the board's monitors over a run, judged at each instant as the runner does."""
    run, board, said = sail(RUN_S, tamper=None if fault is None else tampered(fault), seed=seed), VesselMonitors(), []
    for t, nav, fix in zip(run.t, run.navs, run.fixes, strict=True):
        board.fix(fix)
        if nav is not None:
            board.nav(nav)
        said += board.check(t, nav, "max", tracking=False, needs_lidar=False)
    return said


@pytest.mark.parametrize("seed", [1, 2, 3])
def test_realistic_sensors_raise_nothing(seed):
    assert changes(None, seed) == []


@pytest.mark.parametrize(
    ("fault", "key", "says"),
    [
        (GnssLoss(), "navigation", "GNSS position lost (no valid fix)"),
        (GnssDegraded(sigma_m=1.0), "gnss", "The GNSS receiver reports a position deviation of 1.00 m"),
        (GnssJump(north_m=3.0, east_m=0.0), "navigation", "GNSS position rejected by the observer's gate"),
        (HeadingLoss(), "navigation", "GNSS heading lost (no valid fix)"),
        (NavDropout(), "navigation", "Navigation is not valid"),
    ],
)
def test_each_navigation_fault_raises_within_two_seconds_and_rectifies(fault, key, says):
    said = changes(fault)
    assert [(c.key, c.raised) for c in said] == [(key, True), (key, False)]
    raised, rectified = said
    assert ONSET_S < raised.t <= ONSET_S + 2.0 and raised.severity == "alarm"
    assert raised.text.startswith(says) and raised.text.endswith(".")
    assert ONSET_S + FAULT_S + MONITOR_CLEAR_S - 0.1 <= rectified.t <= ONSET_S + FAULT_S + MONITOR_CLEAR_S + 1.0


def test_silent_navigation_raises_after_the_lost_limit():
    monitor, run = NavigationMonitor(), sail(5.0)
    for t, nav in zip(run.t, run.navs, strict=True):
        assert nav is not None
        monitor.observe(nav)
        assert not monitor.check(t, "max").raised
    silent = [monitor.check(5.0 + k * 0.1, "max") for k in range(1, 21)]
    first = next(c for c in silent if c.raised)
    assert first.t == pytest.approx(5.0 + 1.6) and first.text == "No navigation for 1.6 s."
