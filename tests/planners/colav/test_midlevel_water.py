"""Issue 21: the mid-level plan keeps inside its convex sets of water in the harbour maps, whatever the
targets do (a property over random encounter geometries), and so never runs toward land. Without the
sets (MidLevelMPC(cfg) in open water) 28 of 65 such plans left the water kept 3 m off the coast."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np
import pytest
import shapely
from hypothesis import HealthCheck, assume, given, settings
from hypothesis import strategies as st

from maps import load_map
from planners.colav.config import LAND_MARGIN_M, MidLevelConfig
from planners.colav.midlevel import MidLevelMPC
from planners.colav.reference import closest_time, kinematic_trajectory, relative_reference
from planners.colav.situation import SituationTracker
from planners.colav.types import TargetTrack
from planners.types import PlanStatus, Trajectory

SPEED = 1.5  # m/s, the nominal's
TOLERANCE_M = 1e-3  # Ipopt's constraint tolerance, and more


@dataclass(frozen=True)
class Reach:
    """A straight stretch of a harbour's water the ferry's transit may run along, either way."""

    start: tuple[float, float]
    course: float  # rad
    length: float  # m


REACHES = {
    # Brattøra's long reach, the breakwater to one side (tests/missions/test_colav.py), and the inner basin
    "brattora": (Reach((74.5, -94.0), math.radians(-124.3), 355.0), Reach((40.0, -60.0), math.radians(-30.0), 120.0)),
    # Ravnkloa: across the 100 m canal, berth to berth, and along it
    "ravnkloa": (Reach((-40.0, 0.0), 0.0, 80.0), Reach((0.0, -200.0), math.pi / 2, 400.0)),
}


@pytest.fixture(scope="module", params=sorted(REACHES))
def harbour(request):
    return request.param, load_map(request.param)


def nominal(reach: Reach, reverse: bool, offset: float) -> Trajectory:
    """The reach sailed at SPEED, offset to its starboard side, ending at rest held there."""
    along = np.array([math.cos(reach.course), math.sin(reach.course)])
    side = np.array([-along[1], along[0]])
    a = np.asarray(reach.start) + offset * side
    b = a + reach.length * along
    if reverse:
        a, b, along = b, a, -along
    t = np.arange(0.0, reach.length / SPEED + 1.0, 1.0)
    s = np.minimum(SPEED * t, reach.length)
    p = a + s[:, None] * along
    course = math.atan2(along[1], along[0])
    return kinematic_trajectory(t, p[:, 0], p[:, 1], 0 * t + course, np.where(s < reach.length, SPEED, 0.0), 0 * t)


targets_drawn = st.lists(
    st.tuples(
        st.floats(15.0, 80.0),  # s, when it would meet the ownship's nominal position
        st.floats(-180.0, 180.0),  # deg, its course less the ownship's
        st.floats(0.3, 2.5),  # m/s
        st.floats(-20.0, 20.0),  # m, to starboard of that meeting point
    ),
    min_size=1,
    max_size=3,
)


def in_sets(A: np.ndarray, b: np.ndarray, eta: np.ndarray) -> np.ndarray:
    """Per step k = 1..N_p: both ends of the plan's segment k inside set k."""
    ends = np.stack([eta[:-1, :2], eta[1:, :2]], axis=1)  # (N_p, 2, 2)
    return np.all(np.einsum("kri,kji->kjr", A, ends) <= b[:, None, :] + TOLERANCE_M, axis=(1, 2))


@settings(max_examples=20, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(
    reach_index=st.integers(0, 1),
    reverse=st.booleans(),
    offset=st.floats(-60.0, 60.0),
    along=st.floats(0.0, 0.7),
    drawn=targets_drawn,
)
def test_a_mid_level_plan_never_leaves_its_sets_of_water(harbour, reach_index, reverse, offset, along, drawn):
    name, harbour_map = harbour
    reach = REACHES[name][reach_index]
    plan = nominal(reach, reverse, offset)
    safe_water = harbour_map.water.buffer(-LAND_MARGIN_M - 1.0)
    assume(bool(shapely.contains_xy(safe_water, plan.eta[:, 0], plan.eta[:, 1]).all()))  # the nominal keeps off land
    now = along * plan.duration_s
    start = plan.sample(now)
    eta, nu = start.eta, np.array([SPEED, 0.0, 0.0])
    targets = []
    for i, (t_e, relative_deg, speed, side) in enumerate(drawn):
        course = eta[2] + math.radians(relative_deg)
        meet = plan.sample(now + t_e).eta[:2] + side * np.array([-math.sin(eta[2]), math.cos(eta[2])])
        p = meet - speed * t_e * np.array([math.cos(course), math.sin(course)])
        targets.append(TargetTrack(f"t{i}", float(p[0]), float(p[1]), course, speed))
    targets = tuple(targets)
    mpc, tracker = MidLevelMPC(MidLevelConfig(), harbour_map.water), SituationTracker()
    kept_off = harbour_map.water.buffer(-LAND_MARGIN_M)
    for _ in range(2):  # a plan, and the next one from where it has taken the vessel 15 s on
        situations = tracker.update(eta, nu, targets)
        reference = relative_reference(plan, closest_time(plan, eta[:2]), mpc.offsets[1:])
        previous = mpc.trajectory
        result = mpc.plan(now, eta, nu, reference, situations, targets)
        if result.status is PlanStatus.EXACT:
            assert mpc.sets is not None and mpc._solution is not None
            A, b = mpc.sets
            e = result.trajectory.eta
            assert in_sets(A, b, e).all()
            assert mpc._solution.ashore_m <= TOLERANCE_M
            # and so in water with the margin, also between the samples (the DP tracks them linearly between)
            s = np.linspace(0.0, 1.0, 5)[None, :, None]
            between = (e[:-1, None, :2] * (1 - s) + e[1:, None, :2] * s).reshape(-1, 2)
            assert shapely.contains_xy(kept_off, between[:, 0], between[:, 1]).all()
        else:  # a failed solve (Paper D §6 limitation 9) plans nothing new: the previous plan stays
            assert result.trajectory is previous
        now += 15.0
        if mpc.trajectory is not None:
            point = mpc.trajectory.sample(now)
            eta, nu = point.eta, point.nu
        targets = tuple(t.moved(15.0) for t in targets)
