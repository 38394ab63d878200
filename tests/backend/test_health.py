"""The health watch (backend/health.py) on a clock the test moves: dead after DEAD_AFTER_S of wall
time, the mission's loss after LOST_AFTER_S, restarts by boot id, and navigation stale only while
the vessel's clock runs."""

from __future__ import annotations

import pytest

import backend.health as health_module
from backend.core.config import DEAD_AFTER_S, LOST_AFTER_S, NAV_STALE_S
from backend.health import HealthWatch
from bus import keys
from bus.messages import Heartbeat

V = "milliampere"


class Clock:
    def __init__(self):
        self.now = 1000.0

    def monotonic(self) -> float:
        return self.now


class FakeBus:
    def __init__(self):
        self.callbacks = []

    def subscribe(self, _key, _type, callback):
        self.callbacks.append(callback)

    def beat(self, component: str, boot: str = "a", t: float = 0.0, seq: int = 0) -> None:
        for callback in self.callbacks:
            callback(keys.heartbeat(V, component), Heartbeat(component=component, boot=boot, seq=seq, t=t))


@pytest.fixture
def watch(monkeypatch):
    clock = Clock()
    monkeypatch.setattr(health_module.time, "monotonic", clock.monotonic)
    bus, changes, lost = FakeBus(), [], []
    watch = HealthWatch(bus, [V], lambda *a: changes.append(a), lambda *a: lost.append(a))  # type: ignore[arg-type]
    watch.close()  # the test looks itself, on its own clock
    yield watch, bus, clock, changes, lost


def test_a_silent_component_is_dead_then_lost_then_back(watch):
    watch, bus, clock, changes, lost = watch
    bus.beat("control")
    bus.beat("observer")
    bus.beat("simulator")
    watch._look()
    assert sorted(c[1:3] for c in changes) == [("control", True), ("observer", True), ("simulator", True)]
    clock.now += DEAD_AFTER_S - 0.05
    bus.beat("observer")
    bus.beat("simulator")
    watch._look()
    assert watch.component(V, "control").alive and len(changes) == 3
    clock.now += 0.1
    bus.beat("observer")
    watch._look()
    assert changes[-1] == (V, "control", False, "The DP node is silent: no heartbeat for 0.8 s.")
    assert not lost  # not yet: a loaded machine delays heartbeats by more than DEAD_AFTER_S
    clock.now += LOST_AFTER_S - DEAD_AFTER_S
    bus.beat("observer")
    bus.beat("simulator")
    watch._look()
    assert lost == [(V, "control", "The DP node has been silent for more than 2 s.")]
    watch._look()
    assert len(lost) == 1  # once
    bus.beat("control", boot="b")
    watch._look()
    assert watch.component(V, "control").restarts == 1
    assert (V, "control", True, "The DP node restarted.") in changes and changes[-1][1:3] == ("control", True)


def test_a_component_not_heard_yet_is_lost_only_after_lost_after_s(watch):
    """The first look comes before the first heartbeat may have: a mission started at once goes on."""
    watch, bus, clock, _, lost = watch
    clock.now += LOST_AFTER_S - 0.05
    watch._look()
    assert not lost
    bus.beat("simulator")
    clock.now += 0.1
    watch._look()
    assert lost == [
        (V, "observer", "The navigation observer has been silent for more than 2 s."),
        (V, "control", "The DP node has been silent for more than 2 s."),
    ]


def test_navigation_is_stale_only_while_the_vessels_clock_runs(watch):
    watch, bus, clock, _, _ = watch
    assert watch.nav_stale(V)  # none yet
    bus.beat("simulator", t=10.0)
    watch.heard_nav(V, 10.0)
    assert not watch.nav_stale(V)
    clock.now += NAV_STALE_S + 0.1
    bus.beat("simulator", t=10.05)  # the clock waits (lockstep holding for a planner): no nav is due
    assert not watch.nav_stale(V)
    bus.beat("simulator", t=12.0)  # the clock ran on and no navigation came
    assert watch.nav_stale(V)


def test_a_dead_observer_leaves_navigation_stale_and_loses_the_mission_each_said_once(watch):
    watch, bus, clock, changes, lost = watch
    for component in ("simulator", "observer", "control"):
        bus.beat(component, t=10.0)
    watch.heard_nav(V, 10.0)
    watch._look()
    clock.now += 1.0  # past DEAD_AFTER_S and NAV_STALE_S: the clock ran on, the observer said nothing
    bus.beat("simulator", t=11.0)
    bus.beat("control", t=11.0)
    for _ in range(3):
        watch._look()
    assert changes[3:] == [
        (V, "observer", False, "The navigation observer is silent: no heartbeat for 0.8 s."),
        (V, "navigation", False, "Navigation from 'milliampere' is stale: none for more than 0.5 s."),
    ]
    clock.now += LOST_AFTER_S
    bus.beat("simulator", t=13.0)
    bus.beat("control", t=13.0)
    watch._look()
    assert lost == [(V, "observer", "The navigation observer has been silent for more than 2 s.")]
