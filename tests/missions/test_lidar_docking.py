"""Issue 18's second must-show: a live `to_berth` crossing on Ravnkloa into Fosenkaia, lidar on, with a
boat moored beside the berth that the map does not have. In lockstep with the real planners, once
without rain and once with 2 % of the rays returning rain (Paper G's raindrop at 25.8 s in E1)."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
import shapely
from shapely.geometry import Polygon

from bus.messages import AddObstacle, SimRequest
from missions.config import PERSIST_CELL_M
from missions.planning import DockingSession, Planners, default_planners
from planners.convex_set import ConvexSet, convex_set
from planners.docking import config as docking_config
from planners.docking.mpc import unmapped_points
from sim.lidar import LidarConfig
from tests.missions.conftest import open_harness
from tests.utils.harness import V
from vessel.angles import wrap_angle
from vessel.footprint import footprint_ned

BOAT = ((46.9, 25.0), (46.9, 35.0), (49.9, 35.0), (49.9, 25.0))
"""10 m x 3 m, against the Fosenkaia quay (north 50 m) 2.5 m east of the docked hull (east 17.5-22.5 m)."""
RAIN = 0.02
EXTENT_M = 50.0  # where a side of a set that no row closes is cut, as the console draws it
SAME_SET_M = 0.15
"""The stated tolerance: each Dock set of the rainy crossing lies within this of the dry crossing's set
at the same replan (Hausdorff distance, within NEAR_BERTH_M of the berth, where the docking happens):
five times the lidar's range noise (3 cm), by which the boat's points of the two runs differ."""
NEAR_BERTH_M = 10.0
IN_A_BOAT_CELL_M = math.sqrt(2) * PERSIST_CELL_M
"""A rain return in a cell that the boat's side keeps hit persists with it (missions.perception): it
lies within a cell's diagonal of the boat, on the vessel's side of it."""


@dataclass(frozen=True)
class Replan:
    t: float
    goal: np.ndarray
    eta: np.ndarray
    points: np.ndarray  # the obstacle points the runner handed the planner
    convex_set: ConvexSet | None  # the set in use after it


class Recorded:
    """A docking session that keeps a record of every replan (planners.docking.DockingMPC's shape)."""

    def __init__(self, session: DockingSession, goal: np.ndarray, log: list[Replan]):
        self.session, self.goal, self.log = session, goal, log

    @property
    def convex_set(self) -> ConvexSet | None:
        return self.session.convex_set

    def due(self, now: float) -> bool:
        return self.session.due(now)

    def replan(self, now, eta, nu, obstacle_points):
        result = self.session.replan(now, eta, nu, obstacle_points)
        self.log.append(Replan(now, self.goal, np.array(eta), np.array(obstacle_points), self.session.convex_set))
        return result


def recording(harbour, log: list[Replan]) -> Planners:
    planners = default_planners(harbour)
    return Planners(transit=planners.transit, docking=lambda goal: Recorded(planners.docking(goal), goal, log))


def crossing(ravnkloa, rain: float):
    log: list[Replan] = []
    harness, bus = open_harness(
        ravnkloa,
        ravnkloa.berths["ravnkloa"].eta,
        recording(ravnkloa, log),
        lidar=LidarConfig(spurious_probability=rain),
    )
    assert harness.sim.submit(SimRequest(request=AddObstacle(id="moored-boat", polygon=BOAT))).ok
    mission = harness.runner.create_to_berth(V, "fosenkaia")
    assert harness.runner.start(mission.id) is None
    harness.run_until(lambda: mission.terminal, limit_s=900.0)
    goal = ravnkloa.berths["fosenkaia"].eta
    dock = [r for r in log if np.allclose(r.goal, goal)]
    return harness, bus, mission, dock


@pytest.fixture(scope="module")
def dry(ravnkloa):
    harness, bus, mission, dock = crossing(ravnkloa, rain=0.0)
    yield harness, mission, dock
    harness.close()
    bus.close()


@pytest.fixture(scope="module")
def rainy(ravnkloa):
    harness, bus, mission, dock = crossing(ravnkloa, rain=RAIN)
    yield harness, mission, dock
    harness.close()
    bus.close()


def polygon(convex: ConvexSet) -> Polygon:
    return Polygon(convex.vertices(EXTENT_M))


def hull_to_boat_m(harness, since_t: float) -> float:
    boat = Polygon(BOAT)
    return min(boat.distance(Polygon(footprint_ned(n.north, n.east, n.psi))) for n in harness.navs if n.t >= since_t)


@pytest.mark.parametrize("run", ["dry", "rainy"])
def test_the_crossing_docks_beside_the_moored_boat_clear_of_it(ravnkloa, run, request):
    harness, mission, dock = request.getfixturevalue(run)
    assert mission.state == "Finished", mission.error
    goal, nav = ravnkloa.berths["fosenkaia"], harness.navs[-1]
    assert math.hypot(nav.north - goal.north, nav.east - goal.east) <= 0.3
    assert math.degrees(abs(wrap_angle(nav.psi - goal.psi))) <= 3.0
    clearance = hull_to_boat_m(harness, mission.started_t)
    metrics = harness.runner.metrics(mission.id)
    print(
        f"{run}: hull to boat >= {clearance:.2f} m (metrics {metrics.min_obstacle_clearance_m:.2f} m), "
        f"{len(dock)} Dock replans"
    )
    assert clearance >= 0.3
    # The mission's own metrics, from the world's ground truth on the bus, say the same.
    assert metrics.min_obstacle_clearance_m == pytest.approx(clearance, abs=0.05)
    assert metrics.min_clearance_m <= metrics.min_obstacle_clearance_m and metrics.min_clearance_m > 0.0


@pytest.mark.parametrize("run", ["dry", "rainy"])
def test_the_convex_set_in_use_excludes_the_boat_which_the_map_alone_would_include(ravnkloa, run, request):
    _, _, dock = request.getfixturevalue(run)
    boat = Polygon(BOAT)
    assert len(dock) >= 3
    for replan in dock:
        assert replan.convex_set is not None and len(replan.points) > 0  # the lidar's boat reached the planner
        assert polygon(replan.convex_set).intersection(boat).area == 0.0, f"the set at t = {replan.t:.1f} s"
        map_only = convex_set(replan.eta[:2], ravnkloa.edges, k=docking_config.HALF_PLANES, sigma=docking_config.SIGMA)
        assert polygon(map_only).intersection(boat).area > 0.5 * boat.area


def test_rain_gives_the_planner_no_point_and_the_set_no_constraint(ravnkloa, dry, rainy):
    """Every point the rainy crossing's docking was handed is the boat's, and the set it makes is the
    dry crossing's: at each rainy Dock replan's seed, the set from map + its points against the set
    from map + the points of the dry crossing's replan of the same rank after Dock began (from the
    same stand-off, at rest). The two closed loops differ by solver timing under load (by 0.2 m at
    most, measured), so their sets in use are compared through the same seed."""
    boat = Polygon(BOAT)
    (_, _, dry_dock), (_, _, wet_dock) = dry, rainy
    for replan in wet_dock:
        assert len(replan.points) and shapely.distance(boat, shapely.points(replan.points)).max() <= IN_A_BOAT_CELL_M
    assert len(wet_dock) >= 5 and abs(len(wet_dock) - len(dry_dock)) <= 1
    berth = ravnkloa.berths["fosenkaia"]
    near = shapely.Point(berth.north, berth.east).buffer(NEAR_BERTH_M)

    def near_set(seed: np.ndarray, points: np.ndarray) -> Polygon:
        convex = convex_set(
            seed,
            ravnkloa.edges,
            unmapped_points(points, ravnkloa),
            k=docking_config.HALF_PLANES,
            sigma=docking_config.SIGMA,
        )
        return polygon(convex).intersection(near)

    distances = [
        near_set(wet.eta[:2], wet.points).hausdorff_distance(near_set(wet.eta[:2], dry_replan.points))
        for wet, dry_replan in zip(wet_dock, dry_dock, strict=False)
    ]
    print(f"rainy vs dry Dock sets within {NEAR_BERTH_M:g} m of the berth: Hausdorff max {max(distances):.3f} m")
    assert max(distances) <= SAME_SET_M
