"""What a mission has cost, from navigation and the thrusters' reported state.

    Metrics(land).update(nav, actuators, obstacles)   at every navigation sample while the mission runs
    .elapsed_s, .distance_m, .energy_wh, .min_clearance_m, .min_obstacle_clearance_m

Energy is the thrusters' mechanical work |nu|^T |tau| integrated over time (Paper F eq. 12, the
measure the transit planner minimises and planners.types.Trajectory.energy_wh reports), so a run and
its plan compare directly; Paper F's 245 Wh measured at sea is electrical energy, losses included.
Distance is an odometer's: it counts in steps of at least ODOMETER_STEP_M, never the estimate's jitter.
Clearance is the distance from the hull footprint (vessel.footprint) to land and to the world's
unmapped obstacles (moored boats, pontoons: the simulator's ground truth, `ferry/world/obstacles`,
which scores the run and never reaches a planner); min_obstacle_clearance_m is to those alone
(infinite while there are none), so contact with one shows as 0 in both.
"""

from __future__ import annotations

import math

import numpy as np
from shapely.geometry import MultiPolygon, Polygon

from bus.messages import ActuatorState, Nav
from missions.config import ODOMETER_STEP_M
from planners.types import JOULES_PER_WH
from vessel.footprint import footprint_ned
from vessel.thrusters import tau_from_thrusters

NO_OBSTACLES = MultiPolygon()


class Metrics:
    def __init__(self, land: MultiPolygon):
        self.land = land
        self.elapsed_s = self.distance_m = self.energy_wh = 0.0
        self.min_clearance_m = self.min_obstacle_clearance_m = math.inf
        self._last: Nav | None = None
        self._counted_to: tuple[float, float] | None = None  # where the distance sailed was last counted

    def update(self, nav: Nav, actuators: ActuatorState | None, obstacles: MultiPolygon = NO_OBSTACLES) -> None:
        last, self._last = self._last, nav
        if self._counted_to is None:
            self._counted_to = (nav.north, nav.east)
        hull = Polygon(footprint_ned(nav.north, nav.east, nav.psi))
        if not obstacles.is_empty:
            self.min_obstacle_clearance_m = min(self.min_obstacle_clearance_m, obstacles.distance(hull))
        self.min_clearance_m = min(self.min_clearance_m, self.land.distance(hull), self.min_obstacle_clearance_m)
        if last is None or nav.t <= last.t:
            return
        dt = nav.t - last.t
        self.elapsed_s += dt
        self.distance_m += self._odometer(nav)
        if actuators is not None:
            tau = tau_from_thrusters(
                [th.force for th in actuators.thrusters], [th.azimuth for th in actuators.thrusters]
            )
            power_w = float(np.abs([nav.u, nav.v, nav.r]) @ np.abs(tau))
            self.energy_wh += power_w * dt / JOULES_PER_WH

    def _odometer(self, nav: Nav) -> float:
        """The distance to count now: from the last point counted, once it is ODOMETER_STEP_M or more."""
        assert self._counted_to is not None  # set by the first update
        step = math.hypot(nav.north - self._counted_to[0], nav.east - self._counted_to[1])
        if step < ODOMETER_STEP_M:
            return 0.0
        self._counted_to = (nav.north, nav.east)
        return step
