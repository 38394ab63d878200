"""The vessel side watched on wall time: which components are alive, and whether navigation is current.

    HealthWatch(bus, vessels, on_change, on_lost)
        .component(vessel, name) -> ComponentHealth     alive, age_s, restarts, detail
        .heartbeat(vessel, name, since) -> Heartbeat | None   the last one heard (since a time)
        .heard_nav(vessel, t)                            call for every navigation message
        .nav_age_s(vessel), .nav_stale(vessel)
        .said(vessel, name) -> Said | None               what on_change last said of it
        .on_look: [callback()]                           after each look (the alarms' health source)
        .close()

Heartbeats (bus.heartbeat) and navigation are timed on this process's monotonic clock when they
arrive: sim time stops with a dead simulator, so it cannot say that it stopped. A thread looks every
WATCH_PERIOD_S and calls `on_change(vessel, name, alive, sentence)` when a component dies, comes
back or is restarted, and when navigation goes stale or returns (name "navigation"), so an operator
learns of it within a second; and `on_lost(vessel, name, sentence)` once a watched component has
stayed silent for LOST_AFTER_S, so that a mission is not failed by a heartbeat that a loaded machine
only delayed (a dead DP node has stopped the thrusters by then anyway, on their command timeout).
"""

from __future__ import annotations

import logging
import math
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass

from backend.core.config import DEAD_AFTER_S, LOST_AFTER_S, NAV_STALE_S, NEVER_HEARD_S, WATCH_PERIOD_S
from bus import keys
from bus.messages import Heartbeat
from bus.session import Bus

log = logging.getLogger(__name__)

WATCHED = ("simulator", "observer", "control")
"""The vessel-side components a mission cannot run without (the runner and planners live here)."""

NAMES = {
    "simulator": "the simulator",
    "observer": "the navigation observer",
    "control": "the DP node",
    "runner": "the mission runner",
}


@dataclass(frozen=True)
class ComponentHealth:
    alive: bool
    age_s: float | None  # wall s since last heard; None: never
    restarts: int = 0  # new boots heard since the first
    detail: str = ""


@dataclass(frozen=True)
class Said:
    alive: bool
    sentence: str


@dataclass
class _Heard:
    at: float  # monotonic s
    heartbeat: Heartbeat
    restarts: int = 0


OnChange = Callable[[str, str, bool, str], None]
OnLost = Callable[[str, str, str], None]


class HealthWatch:
    def __init__(self, bus: Bus, vessels: list[str], on_change: OnChange, on_lost: OnLost):
        self.vessels, self.on_change, self.on_lost = vessels, on_change, on_lost
        self._lost: set[tuple[str, str]] = set()  # components on_lost was called for, until they are back
        self.started = time.monotonic()
        self._heard: dict[tuple[str, str], _Heard] = {}
        self._nav: dict[str, tuple[float, float]] = {}  # vessel -> (monotonic s, bus t) of the last nav
        self._alive: dict[tuple[str, str], bool] = {}  # as last announced
        self._said: dict[tuple[str, str], Said] = {}
        self.on_look: list[Callable[[], None]] = []
        self._lock = threading.Lock()
        self._stop = threading.Event()
        bus.subscribe(f"{keys.ROOT}/*/heartbeat/*", Heartbeat, self._on_heartbeat)
        self._thread = threading.Thread(target=self._run, name="health-watch", daemon=True)
        self._thread.start()

    # ---- what is known

    def component(self, vessel: str, name: str) -> ComponentHealth:
        with self._lock:
            heard = self._heard.get((vessel, name))
        if heard is None:
            return ComponentHealth(alive=False, age_s=None)
        age = time.monotonic() - heard.at
        return ComponentHealth(age <= DEAD_AFTER_S, age, heard.restarts, heard.heartbeat.detail)

    def heartbeat(self, vessel: str, name: str, since: float = -math.inf) -> Heartbeat | None:
        """The last heartbeat heard from the component, if heard at or after `since` (monotonic s)."""
        with self._lock:
            heard = self._heard.get((vessel, name))
        return None if heard is None or heard.at < since else heard.heartbeat

    def nav_age_s(self, vessel: str) -> float | None:
        heard = self._nav.get(vessel)
        return None if heard is None else time.monotonic() - heard[0]

    def said(self, vessel: str, name: str) -> Said | None:
        """What was last announced of a component or "navigation" (None: nothing yet)."""
        return self._said.get((vessel, name))

    def nav_stale(self, vessel: str) -> bool:
        """Navigation older than NAV_STALE_S of wall time, unless the vessel's clock is waiting (time
        scale 'max' holding for a planner, or a slow numeric scale): then no navigation is due yet."""
        heard, age = self._nav.get(vessel), self.nav_age_s(vessel)
        if heard is None or age is None:
            return True
        if age <= NAV_STALE_S:
            return False
        simulator = self.heartbeat(vessel, "simulator")
        clock_waiting = (
            simulator is not None
            and self.component(vessel, "simulator").alive
            and simulator.t <= heard[1] + NAV_STALE_S
        )
        return not clock_waiting

    # ---- inputs

    def heard_nav(self, vessel: str, t: float) -> None:
        self._nav[vessel] = (time.monotonic(), t)

    def _on_heartbeat(self, key: str, heartbeat: Heartbeat) -> None:
        vessel = keys.vessel_of(key)
        restarted = False
        with self._lock:
            before = self._heard.get((vessel, heartbeat.component))
            restarts = 0 if before is None else before.restarts
            if before is not None and before.heartbeat.boot != heartbeat.boot:
                restarts, restarted = restarts + 1, True
            self._heard[(vessel, heartbeat.component)] = _Heard(time.monotonic(), heartbeat, restarts)
        if restarted:
            sentence = f"{_name(heartbeat.component)} restarted."
            self._announce(vessel, heartbeat.component, True, sentence)
            if heartbeat.component in WATCHED:  # it lost its state (DP's integrator, the world): no mission goes on
                self.on_lost(vessel, heartbeat.component, sentence)

    # ---- the watch

    def close(self) -> None:
        self._stop.set()
        self._thread.join(timeout=1.0)

    def _run(self) -> None:
        while not self._stop.wait(WATCH_PERIOD_S):
            try:
                self._look()
            except Exception:  # the watch must outlive a bug in a listener
                log.exception("Health watch failed")

    def _look(self) -> None:
        waited = time.monotonic() - self.started
        for vessel in self.vessels:
            for name in WATCHED:
                health = self.component(vessel, name)
                if health.age_s is None:
                    if waited > NEVER_HEARD_S and self._alive.get((vessel, name)) is None:
                        self._announce(
                            vessel, name, False, f"{_name(name)} has not been heard since the backend started."
                        )
                elif health.alive != self._alive.get((vessel, name), False):
                    silent = f"{_name(name)} is silent: no heartbeat for {DEAD_AFTER_S:g} s."
                    self._announce(vessel, name, health.alive, f"{_name(name)} is back." if health.alive else silent)
                # Never heard counts from the watch's start: its first look comes before a live
                # component's first heartbeat may have, and must not fail a mission started at once.
                silent_s = waited if health.age_s is None else health.age_s
                if health.alive:
                    self._lost.discard((vessel, name))
                elif (vessel, name) not in self._lost and silent_s >= LOST_AFTER_S:
                    self._lost.add((vessel, name))
                    self.on_lost(vessel, name, f"{_name(name)} has been silent for more than {LOST_AFTER_S:g} s.")
            fresh = not self.nav_stale(vessel)
            if self._nav.get(vessel) is not None and fresh != self._alive.get((vessel, "navigation"), True):
                stale = f"Navigation from '{vessel}' is stale: none for more than {NAV_STALE_S:g} s."
                self._announce(vessel, "navigation", fresh, f"Navigation from '{vessel}' is back." if fresh else stale)
        for listener in self.on_look:
            listener()

    def _announce(self, vessel: str, name: str, alive: bool, sentence: str) -> None:
        self._alive[(vessel, name)] = alive
        self._said[(vessel, name)] = Said(alive, sentence)
        self.on_change(vessel, name, alive, sentence)


def _name(component: str) -> str:
    """The component as a sentence begins with it ('The DP node')."""
    name = NAMES.get(component, component)
    return name[:1].upper() + name[1:]
