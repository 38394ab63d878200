"""The azimuth and thrust monitors on the plant's own pods (tests/utils/pods.py): quiet on a healthy
transit's commands, raised within 2 s of an azimuth_stuck, thruster_loss or thrust_reduced of
sim.faults, rectified once the pod answers again."""

from __future__ import annotations

import re
from typing import ClassVar

import pytest

from missions.config import MONITOR_CLEAR_S
from missions.monitors.azimuth import AzimuthMonitor
from missions.monitors.thrust import ThrustMonitor
from sim.faults import AzimuthStuck, Fault, ThrusterLoss, ThrustReduced
from sim.plant import SimState, ThrusterCmd
from sim.simulator import command_limits
from tests.utils.pods import PERIOD_S, pods

ONSET_S, FAULT_S = 20.0, 5.0


def judged(monitor, samples):
    """The monitor's condition at every instant, fed as the runner feeds it in lockstep."""
    conditions = []
    for t, state, cmd in samples:
        monitor.state(state)
        conditions.append(monitor.check(t, "max"))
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
    conditions = judged(monitor, pods(ONSET_S + 15.0, fault, ONSET_S, end_s=ONSET_S + FAULT_S))
    t = raised_at(conditions)
    assert t is not None and ONSET_S < t <= ONSET_S + 2.0
    raised = next(c for c in conditions if c.raised)
    assert raised.severity == "alarm" and raised.text.startswith(says) and raised.text.endswith(".")
    rectified = next(c for c in conditions if c.t > t and not c.raised)
    assert ONSET_S + FAULT_S + MONITOR_CLEAR_S <= rectified.t <= ONSET_S + FAULT_S + MONITOR_CLEAR_S + 1.0
    assert raised_at(c for c in conditions if c.t > rectified.t) is None


def test_a_reduced_pod_says_its_share():
    conditions = judged(ThrustMonitor(1), pods(ONSET_S + 3.0, ThrustReduced(pod=1, factor=0.3), ONSET_S))
    text = next(c.text for c in conditions if c.raised)
    share = re.fullmatch(r"The aft thruster delivers \d+ N of the at least \d+ N commanded \((\d+)%\)\.", text)
    # Raised within half a second, while its propeller still runs down towards 30 % of the force asked.
    assert share is not None and 30 <= int(share[1]) <= 60


@pytest.mark.parametrize("monitor", [AzimuthMonitor(0), ThrustMonitor(0)])
def test_a_pod_idle_for_want_of_commands_is_not_faulty(monitor):
    """A DP node that hangs: its last command stays in the window, but the thrusters stop on their own
    timeout (here a thruster_loss stands for it) and nothing is judged without a command in force."""
    conditions = []
    for t, state, cmd in pods(ONSET_S + 10.0, ThrusterLoss(pod=0), ONSET_S):
        monitor.state(state)
        conditions.append(monitor.check(t, "max"))
        if t < ONSET_S:
            monitor.command(cmd)
    assert raised_at(conditions) is None


class Stopped(Fault):
    """The thrusters' own command timeout: no force, and the azimuths stay where they stand."""

    kind: ClassVar[str] = "stopped"

    def thrusters(self, cmd: ThrusterCmd, state: SimState) -> ThrusterCmd:
        return ThrusterCmd(azimuth=(float(state.azimuth[0]), float(state.azimuth[1])))


@pytest.mark.parametrize("time_scale", ["max", 4.0])
@pytest.mark.parametrize("monitor", [AzimuthMonitor(0), AzimuthMonitor(1), ThrustMonitor(0), ThrustMonitor(1)])
def test_a_dp_node_that_wakes_from_a_hang_is_judged_on_its_new_commands_only(monitor, time_scale):
    """Hung, it sends nothing, and the simulator stops the pods once its last command is older than
    their timeout; woken, it first sends the backlog of the ticks it slept through (stamped then), which
    the pods never act on, being late: the pods start again from a stop on its new commands (the
    console raised both pods' thrust and an azimuth when a DP node woke from SIGSTOP)."""
    timeout_s, _ = command_limits(time_scale, tick_s=PERIOD_S)
    conditions, backlog = [], []
    for t, state, cmd in pods(ONSET_S + 15.0, Stopped(), ONSET_S + timeout_s, end_s=ONSET_S + FAULT_S):
        monitor.state(state)
        conditions.append(monitor.check(t, time_scale))
        if ONSET_S <= t < ONSET_S + FAULT_S:
            backlog.append(cmd)
            continue
        for late in backlog:
            monitor.command(late)
        backlog.clear()
        monitor.command(cmd)
    assert raised_at(conditions) is None
