"""Legs from poses (Paper H Table III) and from berths (`to_berth`)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest
from shapely.geometry import Point

from missions.config import STANDOFF_MARGIN_M, UNDOCK_CLEARANCE_M
from missions.legs import LegKind, crossing_legs, to_berth_poses
from missions.trials import DOCK, TRANSIT, UNDOCK
from planners.transit import TransitProblem, check_poses


@pytest.mark.parametrize("start, goal", [("ravnkloa", "fosenkaia"), ("fosenkaia", "ravnkloa")])
def test_to_berth_poses_stand_off_each_quay_clear_of_land(ravnkloa, start, goal):
    undock, transit, dock = to_berth_poses(ravnkloa, ravnkloa.berths[start].eta, goal)
    berth_from, berth_to = ravnkloa.berths[start], ravnkloa.berths[goal]
    approach = transit[0]
    # Straight out from the quay (the river banks are at north -50 and 50 m) to the first pose 12 m clear
    # (more than the map's 5 m transit clearance and the margin): a pose the transit planner takes.
    for pose, berth in [(undock, berth_from), (approach, berth_to)]:
        assert pose[1] == pytest.approx(berth.east, abs=1e-6)
        assert ravnkloa.land.distance(Point(pose[:2])) == pytest.approx(UNDOCK_CLEARANCE_M, abs=1.0)
    assert check_poses(TransitProblem(ravnkloa, np.array(undock), np.array(approach))) is None
    assert undock[2] == pytest.approx(math.atan2(approach[1] - undock[1], approach[0] - undock[0]))
    assert approach[2] == berth_to.psi and dock == tuple(berth_to.eta)


def test_to_berth_poses_keep_a_larger_map_clearance_and_the_margin(ravnkloa):
    wide = replace(ravnkloa, transit_clearance_m=15.0)
    undock, transit, _ = to_berth_poses(wide, wide.berths["ravnkloa"].eta, "fosenkaia")
    for pose in (undock, transit[0]):
        assert wide.land.distance(Point(pose[:2])) == pytest.approx(15.0 + STANDOFF_MARGIN_M, abs=1.0)


def test_to_berth_refuses_the_berth_it_is_at(ravnkloa):
    with pytest.raises(ValueError, match=r"^The vessel is already at berth 'ravnkloa'; choose another berth\.$"):
        to_berth_poses(ravnkloa, ravnkloa.berths["ravnkloa"].eta, "ravnkloa")


def test_a_transit_pose_at_the_same_position_is_a_reorient():
    kinds = [leg.kind for leg in crossing_legs(UNDOCK, TRANSIT, DOCK)]
    assert kinds == [LegKind.UNDOCK, LegKind.TRANSIT, LegKind.REORIENT, LegKind.TRANSIT, LegKind.DOCK]
