"""The monitors in the closed loop (simulator, observer, DP node, runner at time scale 'max'): a pod
lost during a Ravnkloa transit, and an azimuth stuck as the vessel turns to its second leg, are each
raised within 2 s of sim time of the fault's start, from what the vessel observes; nothing else is
raised over the crossing. (An azimuth stuck on a straight leg, where its command holds still, shows
nothing until the command moves: it then gives the force asked for, and no monitor could tell.)"""

from __future__ import annotations

from bus.messages import AddFault, SimRequest
from tests.missions.conftest import RIVER_START, river_crossing
from tests.utils.harness import V

FAULT_S = 4.0


def inject(harness, kind: str, start_t: float, **params: float) -> None:
    request = AddFault(vessel=V, kind=kind, start_t=start_t, duration_s=FAULT_S, params=params)
    assert harness.sim.submit(SimRequest(request=request)).ok


def test_a_lost_pod_and_a_stuck_azimuth_in_transit_are_raised_within_two_seconds(ravnkloa, harness_factory):
    harness = harness_factory(ravnkloa, RIVER_START)
    said = []
    harness.runner.on_monitor.append(lambda vessel, condition: said.append((vessel, condition)))
    mission = river_crossing(harness)
    assert harness.runner.start(mission.id) is None
    harness.run_until(lambda: mission.state == "Transit1", limit_s=200.0, chunk_s=0.5)
    lost_t = harness.sim.t + 10.0  # under way
    inject(harness, "thruster_loss", lost_t, pod=0)
    harness.run_until(lambda: mission.state == "Reorient", limit_s=200.0, chunk_s=0.5)
    stuck_t = harness.sim.t + 1.0  # turning on the spot: the pods slew
    inject(harness, "azimuth_stuck", stuck_t, pod=1)
    harness.run_until(lambda: mission.terminal, limit_s=400.0)
    assert mission.state == "Finished"
    raised = [(c.key, c.t) for v, c in said if c.raised and v == V]
    assert [key for key, _ in raised] == ["thrust/0", "azimuth/1"]
    assert lost_t < raised[0][1] <= lost_t + 2.0
    assert stuck_t < raised[1][1] <= stuck_t + 2.0
    assert harness.runner.monitors(V).active() == []  # both rectified once their pods answered again
