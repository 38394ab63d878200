"""The monitors in the closed loop (simulator, observer, DP node, runner at time scale 'max'): a pod
lost during a Ravnkloa transit, and an azimuth stuck as the vessel turns on the spot, are each raised
within 2 s of sim time of the fault's start, from what the vessel observes, and nothing else is
raised before it. (An azimuth stuck on a straight leg, where its command holds still, shows nothing
until the command moves: it then gives the force asked for, and no monitor could tell.) Each stops
the crossing (missions.responses; tests/missions/test_responses.py has every kind's answer)."""

from __future__ import annotations

import pytest

from bus.messages import AddFault, SimRequest
from tests.missions.conftest import RIVER_START, river_crossing
from tests.utils.harness import V

FAULT_S = 4.0


def inject(harness, kind: str, start_t: float, **params: float) -> None:
    request = AddFault(vessel=V, kind=kind, start_t=start_t, duration_s=FAULT_S, params=params)
    assert harness.sim.submit(SimRequest(request=request)).ok


@pytest.mark.parametrize(
    ("kind", "pod", "phase", "after_s", "key"),
    [("thruster_loss", 0, "Transit1", 10.0, "thrust/0"), ("azimuth_stuck", 1, "Reorient", 1.0, "azimuth/1")],
)
def test_a_lost_pod_and_a_stuck_azimuth_are_raised_within_two_seconds(
    kind, pod, phase, after_s, key, ravnkloa, harness_factory
):
    harness = harness_factory(ravnkloa, RIVER_START)
    said = []
    harness.runner.on_monitor.append(lambda vessel, condition: said.append((vessel, condition)))
    mission = river_crossing(harness)
    assert harness.runner.start(mission.id) is None
    harness.run_until(lambda: mission.state == phase, limit_s=300.0, chunk_s=0.5)
    start_t = harness.sim.t + after_s  # under way, or turning on the spot: the pods slew
    inject(harness, kind, start_t, pod=pod)
    harness.run_until(lambda: mission.terminal, limit_s=20.0, chunk_s=0.1)
    assert mission.state == "Failed"
    raised = [(c.key, c.t) for v, c in said if c.raised and v == V]
    assert [k for k, _ in raised] == [key]
    assert start_t < raised[0][1] <= start_t + 2.0
