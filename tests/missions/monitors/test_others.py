"""The tracking, lidar, wind and link monitors, and the shared debounce: each raised on its symptom
after its stated time, quiet without it, rectified once it has gone."""

from __future__ import annotations

import pytest

from bus.messages import Nav, Wind
from missions.config import LINK_LOST_S, MONITOR_CLEAR_S, TRACKING_DWELL_S, WIND_LIMIT_M_S
from missions.monitors.lidar import LidarMonitor
from missions.monitors.link import LinkMonitor
from missions.monitors.tracking import TrackingMonitor
from missions.monitors.wind import WindMonitor

PERIOD_S = 0.1


def instants(start_s: float, end_s: float) -> list[float]:
    return [round(start_s + k * PERIOD_S, 6) for k in range(round((end_s - start_s) / PERIOD_S))]


def first_raised(conditions) -> float | None:
    return next((c.t for c in conditions if c.raised), None)


def tracked(monitor: TrackingMonitor, t: float, error_m: float, tracking: bool = True):
    monitor.reference(t, 10.0 + error_m, 0.0)
    return monitor.check(t, Nav(t=t, north=10.0, east=0.0, psi=0.0, u=1.0, v=0.0, r=0.0), tracking)


def test_tracking_error_raises_after_its_dwell_and_rectifies():
    monitor = TrackingMonitor()
    assert first_raised(tracked(monitor, t, 1.0) for t in instants(0.0, 20.0)) is None
    above = [tracked(monitor, t, 4.0) for t in instants(20.0, 30.0)]
    assert first_raised(above) == pytest.approx(20.0 + TRACKING_DWELL_S)
    assert next(c for c in above if c.raised).text == "The vessel is 4.0 m off its reference, more than 3 m."
    assert next(c for c in above if c.raised).severity == "warning"
    back = [tracked(monitor, t, 0.5) for t in instants(30.0, 35.0)]
    assert not back[-1].raised and back[round(MONITOR_CLEAR_S / PERIOD_S) - 2].raised


def test_tracking_error_without_a_mission_is_no_fault():
    monitor = TrackingMonitor()
    assert first_raised(tracked(monitor, t, 10.0, tracking=False) for t in instants(0.0, 20.0)) is None


def test_lidar_silence_raises_only_while_docking_needs_it():
    monitor = LidarMonitor()
    assert first_raised(monitor.check(t, True, "max") for t in instants(0.0, 5.0)) is None  # no lidar at all
    for t in instants(5.0, 10.0):
        monitor.scan(t)
        assert not monitor.check(t, True, "max").raised
    assert first_raised(monitor.check(t, False, "max") for t in instants(10.0, 15.0)) is None  # transit: not needed
    silent = [monitor.check(t, True, "max") for t in instants(15.0, 16.0)]
    assert first_raised(silent) == pytest.approx(15.0)
    assert next(c for c in silent if c.raised).text == "No lidar scan for 5.1 s while docking needs the lidar."
    for time_scale, raised_t in (("max", 11.1), (10.0, 11.6)):  # at x10 the simulator scans every 0.5 s
        monitor = LidarMonitor()
        monitor.scan(10.0)
        assert first_raised(monitor.check(t, True, time_scale) for t in instants(10.0, 12.0)) == pytest.approx(raised_t)


def test_wind_above_the_limit_raises_at_once_and_rectifies_below_it():
    monitor = WindMonitor()
    monitor.observe(Wind(t=0.0, speed=WIND_LIMIT_M_S, from_angle=0.0, gust_std=2.0))
    assert not monitor.check(0.0).raised  # at the limit: gusts around it are the limit's margin
    monitor.observe(Wind(t=1.0, speed=WIND_LIMIT_M_S + 2.0, from_angle=0.0))
    raised = monitor.check(1.0)
    assert raised.raised and raised.text == "The mean wind is 12.0 m/s, above the vessel's 10 m/s limit."
    monitor.observe(Wind(t=2.0, speed=5.0, from_angle=0.0))
    assert monitor.check(2.0).raised and not monitor.check(2.0 + MONITOR_CLEAR_S).raised


def test_the_link_is_lost_only_after_an_operator_had_one():
    monitor = LinkMonitor()
    assert first_raised(monitor.check(t, 0) for t in instants(0.0, 30.0)) is None  # never had an operator
    assert not monitor.check(30.0, 2).raised
    gone = [monitor.check(t, 0) for t in instants(30.1, 45.0)]
    assert first_raised(gone) == pytest.approx(30.1 + LINK_LOST_S)
    assert next(c for c in gone if c.raised).text == "No operator console has been connected for 10 s."
    assert not monitor.check(45.0, 1).raised  # rectified as soon as one is back
