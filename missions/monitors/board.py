"""One vessel's monitors together, fed from the bus by the mission runner, judged at its ticks.

    VesselMonitors()
        .nav(nav), .fix(fix), .command(cmd), .actuators(state), .scan(t), .wind(wind), .reference(t, north, east)
        .check(now, nav, time_scale, tracking, needs_lidar) -> [Condition]   the ones that changed
        .check_link(t, operators) -> [Condition]                                 likewise, on wall time
        .active() -> [Condition]          raised now, in the monitors' order: what a Hold would answer
        .blocking() -> Condition | None   the first raised at severity alarm: a start is refused on it

Safe from any thread: the bus's callbacks feed it while the runner's tick judges it.
"""

from __future__ import annotations

import threading

from bus.messages import ActuatorCmd, ActuatorState, GnssFix, Nav, TimeScale, Wind
from missions.monitors.azimuth import AzimuthMonitor
from missions.monitors.condition import Condition
from missions.monitors.gnss import GnssMonitor
from missions.monitors.lidar import LidarMonitor
from missions.monitors.link import LinkMonitor
from missions.monitors.navigation import NavigationMonitor
from missions.monitors.thrust import ThrustMonitor
from missions.monitors.tracking import TrackingMonitor
from missions.monitors.wind import WindMonitor

PODS = (0, 1)


class VesselMonitors:
    def __init__(self) -> None:
        self.navigation = NavigationMonitor()
        self.gnss = GnssMonitor()
        self.azimuths = tuple(AzimuthMonitor(pod) for pod in PODS)
        self.thrusts = tuple(ThrustMonitor(pod) for pod in PODS)
        self.tracking = TrackingMonitor()
        self.lidar = LidarMonitor()
        self.wind_monitor = WindMonitor()
        self.link = LinkMonitor()
        self._conditions: dict[str, Condition] = {}
        self._lock = threading.Lock()

    # ---- observations

    def nav(self, nav: Nav) -> None:
        with self._lock:
            self.navigation.observe(nav)

    def fix(self, fix: GnssFix) -> None:
        with self._lock:
            self.gnss.observe(fix)

    def command(self, cmd: ActuatorCmd) -> None:
        with self._lock:
            for monitor in (*self.azimuths, *self.thrusts):
                monitor.command(cmd)

    def actuators(self, state: ActuatorState) -> None:
        with self._lock:
            for monitor in (*self.azimuths, *self.thrusts):
                monitor.state(state)

    def scan(self, t: float) -> None:
        with self._lock:
            self.lidar.scan(t)

    def wind(self, wind: Wind) -> None:
        with self._lock:
            self.wind_monitor.observe(wind)

    def reference(self, t: float, north: float, east: float) -> None:
        with self._lock:
            self.tracking.reference(t, north, east)

    # ---- judging

    def check(
        self, now: float, nav: Nav | None, time_scale: TimeScale, tracking: bool, needs_lidar: bool
    ) -> list[Condition]:
        """Every bus-time monitor judged at `now`; the conditions that were raised or rectified by it."""
        with self._lock:
            return self._changed(
                [
                    self.navigation.check(now, time_scale),
                    self.gnss.check(now),
                    *(m.check(now, time_scale) for m in self.azimuths),
                    *(m.check(now, time_scale) for m in self.thrusts),
                    self.tracking.check(now, nav, tracking),
                    self.lidar.check(now, needs_lidar, time_scale),
                    self.wind_monitor.check(now),
                ]
            )

    def check_link(self, t: float, operators: int) -> list[Condition]:
        with self._lock:
            return self._changed([self.link.check(t, operators)])

    def active(self) -> list[Condition]:
        with self._lock:
            return [c for c in self._conditions.values() if c.raised]

    def blocking(self) -> Condition | None:
        return next((c for c in self.active() if c.severity == "alarm"), None)

    def _changed(self, conditions: list[Condition]) -> list[Condition]:
        changed = []
        for condition in conditions:
            was = self._conditions.get(condition.key)
            if (was is not None and was.raised) != condition.raised:
                changed.append(condition)
            if was is None or was.raised != condition.raised:
                self._conditions[condition.key] = condition
        return changed
