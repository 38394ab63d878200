"""Issue 18's must-show for the navigation observer: Paper H's Brattøra crossing (Table III poses,
the real planners) in 3 m/s gusty wind with the default sensor noise and two 3 m GNSS jumps at
170 s and 660 s of the crossing, where Paper H's sea trial saw them (its Fig. 7, velocity spikes from
naive differencing). Finished, docked within 0.3 m and 3 deg, the true position within 2 m of the
reference outside 10 s after each jump, the estimated speed within 0.3 m/s of the true one, and each
jump announced by the observer."""

from __future__ import annotations

import math

import pytest

from missions.planning import default_planners
from missions.trials import DOCK, START, TRANSIT, UNDOCK
from tests.missions.conftest import open_harness
from tests.utils.gnss_jumps import GUSTY_3, inject_jumps
from tests.utils.harness import V
from vessel.angles import wrap_angle

EXCLUDED_S = 10.0
"""The must-show's allowance: s after each jump where tracking is not held to 2 m."""


@pytest.fixture(scope="module")
def jumped(brattora):
    harness, bus = open_harness(brattora, START, default_planners(brattora), wind=GUSTY_3)
    mission = harness.runner.create_crossing(V, UNDOCK, TRANSIT, DOCK)
    assert harness.runner.start(mission.id) is None
    assert mission.started_t is not None
    jump_t = inject_jumps(harness, mission.started_t)
    harness.run_until(lambda: mission.terminal, limit_s=2500.0)
    yield harness, mission, jump_t
    harness.close()
    bus.close()


def test_the_crossing_with_two_gnss_jumps_finishes_docked_within_tolerance(jumped):
    harness, mission, _ = jumped
    assert mission.state == "Finished", mission.error
    true = harness.truth[-1]
    position_error = math.hypot(true.north - DOCK[0], true.east - DOCK[1])
    heading_error = math.degrees(abs(wrap_angle(true.psi - DOCK[2])))
    print(f"dock error {position_error:.3f} m {heading_error:.2f} deg, {mission.history[-1].entered_t:.0f} s")
    assert position_error <= 0.3 and heading_error <= 3.0
    assert harness.min_clearance_m(since_t=mission.started_t) > 0.0


def test_the_true_position_tracks_the_reference_within_2_m_outside_10_s_after_each_jump(jumped):
    harness, mission, jump_t = jumped
    truth = {round(x.t, 1): x for x in harness.truth}
    finished = mission.history[-1].entered_t
    errors = [
        (r.t, math.hypot(truth[round(r.t, 1)].north - r.north, truth[round(r.t, 1)].east - r.east))
        for r in harness.references
        if mission.started_t <= r.t <= finished and round(r.t, 1) in truth
    ]
    outside = [e for t, e in errors if not any(j <= t < j + EXCLUDED_S for j in jump_t)]
    within = [e for t, e in errors if any(j <= t < j + EXCLUDED_S for j in jump_t)]
    print(f"tracking error max {max(outside):.2f} m outside the jumps, {max(within):.2f} m within 10 s of one")
    for entry in mission.history:
        during = [(e, t) for t, e in errors if entry.entered_t <= t <= (entry.left_t or finished)]
        if during:
            worst = max(during)
            print(f"  {entry.state:14s} max {worst[0]:.2f} m at {worst[1]:.1f} s")
    assert len(errors) > 0.9 * (finished - mission.started_t) / 0.1
    assert max(outside) <= 2.0


def test_the_estimated_speed_is_never_more_than_0_3_m_s_off_the_true_one(jumped):
    harness, mission, _ = jumped
    truth = {round(x.t, 1): x for x in harness.truth}
    off = [
        abs(math.hypot(n.u, n.v) - math.hypot(truth[round(n.t, 1)].u, truth[round(n.t, 1)].v))
        for n in harness.navs
        if n.t >= mission.started_t and round(n.t, 1) in truth
    ]
    print(f"speed error max {max(off):.3f} m/s over {len(off)} estimates")
    assert len(off) > 0.9 * (mission.history[-1].entered_t - mission.started_t) / 0.1
    assert max(off) <= 0.3


def test_each_jump_is_announced_by_the_observer(jumped):
    harness, _, jump_t = jumped
    announced = [e for e in harness.events if e.source == "observer" and "jumped" in e.message]
    assert [e.message for e in announced] == [
        "GNSS position jumped 3.0 m from the estimate: rejected, coasting on the IMU."
    ] * 2
    assert all(j <= e.t <= j + 1.0 for e, j in zip(announced, jump_t, strict=True))
    assert not [e for e in harness.events if e.source == "observer" and "accepted" in e.message]
