"""The azimuth and thrust monitors on the plant's own pods (tests/utils/pods.py): quiet on a healthy
transit's commands, raised within 2 s of an azimuth_stuck, thruster_loss or thrust_reduced of
sim.faults, rectified once the pod answers again."""

from __future__ import annotations

import re

import pytest

from missions.config import MONITOR_CLEAR_S
from missions.monitors.azimuth import AzimuthMonitor
from missions.monitors.thrust import ThrustMonitor
from sim.faults import AzimuthStuck, ThrusterLoss, ThrustReduced
from tests.utils.pods import pods

ONSET_S = 20.0


def judged(monitor, samples):
    """The monitor's condition at every instant, fed as the runner feeds it."""
    conditions = []
    for t, state, cmd in samples:
        monitor.state(state)
        conditions.append(monitor.check(t))
        monitor.command(cmd)
    return conditions


def raised_at(conditions) -> float | None:
    return next((c.t for c in conditions if c.raised), None)


@pytest.mark.parametrize("monitor", [AzimuthMonitor(0), AzimuthMonitor(1), ThrustMonitor(0), ThrustMonitor(1)])
def test_a_healthy_pod_raises_nothing(monitor):
    assert raised_at(judged(monitor, pods(120.0))) is None


@pytest.mark.parametrize(
    ("monitor", "fault", "says"),
    [
        (AzimuthMonitor(1), AzimuthStuck(pod=1), "The aft thruster's azimuth does not follow its command"),
        (ThrustMonitor(0), ThrusterLoss(pod=0), "The fore thruster delivers "),
        (ThrustMonitor(1), ThrustReduced(pod=1, factor=0.5), "The aft thruster delivers "),
    ],
)
def test_a_faulty_pod_raises_within_two_seconds_and_rectifies_when_it_answers(monitor, fault, says):
    conditions = judged(monitor, pods(ONSET_S + 5.0, fault, ONSET_S))
    t = raised_at(conditions)
    assert t is not None and ONSET_S < t <= ONSET_S + 2.0
    raised = next(c for c in conditions if c.raised)
    assert raised.severity == "alarm" and raised.text.startswith(says) and raised.text.endswith(".")
    # The fault ends at ONSET_S + 5 s: the same pods sail on healthy and the condition rectifies.
    healthy = judged(monitor, ((t + ONSET_S + 5.1, s, c) for t, s, c in pods(10.0)))
    assert not healthy[-1].raised
    assert raised_at(healthy[round((MONITOR_CLEAR_S + 1.0) / 0.1) :]) is None


def test_a_reduced_pod_says_its_share():
    conditions = judged(ThrustMonitor(1), pods(ONSET_S + 3.0, ThrustReduced(pod=1, factor=0.3), ONSET_S))
    text = next(c.text for c in conditions if c.raised)
    share = re.fullmatch(r"The aft thruster delivers \d+ N of the \d+ N its commands ask for \((\d+)%\)\.", text)
    # Raised half a second in, while its propeller still runs down towards 30 %.
    assert share is not None and 30 <= int(share[1]) <= 40
