"""The control node: tracks a fresh reference, holds on loss of reference or navigation and says so,
and closes the loop with the simulator over the bus in lockstep."""

from __future__ import annotations

import math
import threading
from collections import defaultdict

import numpy as np
import pytest

from bus import keys
from bus.messages import Clock, ClockAck, Event, Heartbeat, ManualCommand, Nav, Reference, VesselMode, Wind
from control.config import REFERENCE_LATENCY_S, STALE_AFTER_S, WIND_STALE_AFTER_S
from control.node import NO_NAVIGATION_YET, ControlNode, Mode, reference_stale_after_s
from control.reference import PoseSequence
from navigation.node import NavigationNode
from sim.config import IDEAL_SENSORS, SimConfig
from sim.plant import SimState
from sim.simulator import Simulator
from tests.utils.waiting import wait_for
from vessel.wind import wind_load

V = "milliampere"


class RecordingBus:
    """Stands in for bus.session.Bus: records what is published and delivers what a test sends."""

    def __init__(self):
        self.published: dict[str, list] = defaultdict(list)
        self._callbacks: dict[str, list] = defaultdict(list)

    def publish(self, key, message):
        self.published[key].append(message)

    def publish_kept(self, key, message, _samples):
        self.publish(key, message)

    def subscribe(self, key, _message_type, callback):
        self._callbacks[key].append(callback)

    def deliver(self, key, message):
        for callback in self._callbacks[key]:
            callback(key, message)

    def tick(self, t: float, time_scale: float = 1.0) -> None:
        # A paced clock: these tests hand the node its inputs themselves, so it need not wait for them.
        self.deliver(keys.CLOCK, Clock(t=t, time_scale=time_scale, running=True))


def nav_at(t: float, north=0.0, east=0.0, psi=0.0) -> Nav:
    return Nav(t=t, north=north, east=east, psi=psi, u=0.0, v=0.0, r=0.0)


def events(bus: RecordingBus) -> list[str]:
    return [e.message for e in bus.published[keys.event(V)]]


@pytest.fixture
def recording():
    bus = RecordingBus()
    return bus, ControlNode(bus, V)


def test_fresh_reference_is_tracked_and_ticks_are_acked(recording):
    bus, node = recording
    bus.deliver(keys.nav(V), nav_at(0.0))
    bus.deliver(keys.reference(V), Reference(t=0.0, north=2.0, east=0.0, psi=0.0))
    bus.tick(0.0)
    bus.tick(0.05)  # not due: one command per 0.1 s
    bus.tick(0.1)
    assert node.mode is Mode.TRACK and events(bus) == [Mode.TRACK.value]
    commands = bus.published[keys.actuators_cmd(V)]
    assert [c.t for c in commands] == [0.0, 0.1]
    # 2 m ahead: K_p 2 m = 200 N of surge plus the first integral steps, split evenly, pointing ahead.
    assert [th.azimuth for th in commands[0].thrusters] == pytest.approx([0.0, 0.0], abs=1e-12)
    assert sum(th.force for th in commands[0].thrusters) == pytest.approx(200.0 + 10 * 2.0 * 0.1)
    assert [a.t for a in bus.published[keys.CLOCK_ACK]] == [0.0, 0.1]


def test_faster_than_real_time_a_reference_is_lost_after_its_wall_latency_too(recording):
    """At x10 a second of sim time is 0.1 s of wall time, less than a loaded runner may take between
    ticks: the reference is lost after REFERENCE_LATENCY_S of wall time (3 s of sim time) instead."""
    bus, node = recording
    bus.deliver(keys.reference(V), Reference(t=0.0, north=50.0, east=0.0, psi=0.0))
    for k in range(36):
        t = round(0.1 * k, 1)
        bus.deliver(keys.nav(V), nav_at(t, north=3.0))
        bus.tick(t, time_scale=10.0)
    hold_from = next(e.t for e in bus.published[keys.event(V)] if e.message == Mode.HOLD.value)
    assert hold_from == pytest.approx(10.0 * REFERENCE_LATENCY_S + 0.1)
    assert reference_stale_after_s(0.5) == reference_stale_after_s("max") == STALE_AFTER_S


def test_a_restarted_simulator_clock_is_ticked_on_at_once(recording):
    """The simulator restarts at t = 0: the node commands from the new clock's first tick (it does
    not wait for the old clock's next one), holding the new world's pose, not the old references."""
    bus, node = recording
    for k in range(300):
        bus.deliver(keys.nav(V), nav_at(k * 0.1))
        bus.deliver(keys.reference(V), Reference(t=k * 0.1, north=5.0, east=0.0, psi=0.0))
        bus.tick(k * 0.1)
    bus.deliver(keys.nav(V), nav_at(0.0, north=40.0))
    bus.tick(0.0)
    bus.tick(0.1)
    commands = bus.published[keys.actuators_cmd(V)]
    assert [c.t for c in commands[-2:]] == [0.0, 0.1]
    assert node.mode is Mode.HOLD and node._hold is not None and node._hold.eta[0] == 40.0


def test_lost_reference_holds_the_pose_where_it_was_lost(recording):
    bus, node = recording
    bus.deliver(keys.reference(V), Reference(t=0.0, north=50.0, east=0.0, psi=0.0))
    for k in range(16):
        t = round(0.1 * k, 1)
        bus.deliver(keys.nav(V), nav_at(t, north=3.0))
        bus.tick(t)
    assert events(bus) == [Mode.TRACK.value, Mode.HOLD.value]
    hold_from = next(e.t for e in bus.published[keys.event(V)] if e.message == Mode.HOLD.value)
    assert hold_from == pytest.approx(1.1)  # the first tick at which the reference is more than 1 s old
    assert node.mode is Mode.HOLD
    # Held where it is (3 m north): only the integral, wound to its 150 N limit while 47 m short of
    # the reference, still pushes.
    np.testing.assert_allclose(node.allocation.achieved_tau, [150.0, 0.0, 0.0], atol=1e-9)


def test_lost_navigation_holds_without_acting_on_a_stale_velocity(recording):
    bus, node = recording
    bus.deliver(keys.nav(V), Nav(t=0.0, north=1.0, east=2.0, psi=0.5, u=1.0, v=0.0, r=0.0))
    bus.deliver(keys.nav(V), Nav(t=0.1, north=9.0, east=9.0, psi=0.0, u=0.0, v=0.0, r=0.0, valid=False))
    for k in range(13):
        t = round(0.1 * k, 1)
        bus.deliver(keys.reference(V), Reference(t=t, north=1.0, east=2.0, psi=0.5))
        bus.tick(t)
    assert events(bus) == [Mode.TRACK.value, Mode.HOLD_NO_NAV.value]
    assert bus.published[keys.event(V)][-1].level == "warning"
    # Held at the last pose as if at rest there: the stale 1 m/s would otherwise brake with -1000 N forever.
    np.testing.assert_allclose(node.allocation.achieved_tau, [0.0, 0.0, 0.0], atol=1e-9)


def test_a_fresh_wind_is_fed_forward_and_a_stale_one_is_not(recording):
    """At rest on its hold, with no error yet, the node thrusts against the measured wind's load, and
    against nothing once the anemometer has been silent for more than WIND_STALE_AFTER_S."""
    bus, node = recording
    bus.deliver(keys.mode(V), VesselMode(t=0.0, mode="idle", reason="At the quay."))
    bus.deliver(keys.WIND, Wind(t=0.0, speed=8.0, from_angle=math.pi / 2, north=0.0, east=-8.0))
    bus.deliver(keys.nav(V), nav_at(0.0))
    bus.tick(0.0)
    expected = -wind_load(np.zeros(3), 0.0, (0.0, -8.0))
    assert abs(expected[1]) > 250.0  # a beam wind: the load is across the hull
    np.testing.assert_allclose(node.allocation.achieved_tau, expected, atol=1.0)
    t = WIND_STALE_AFTER_S + 0.1
    bus.deliver(keys.nav(V), nav_at(t))
    bus.tick(t)
    np.testing.assert_allclose(node.allocation.achieved_tau, [0.0, 0.0, 0.0], atol=1.0)


def test_no_command_before_the_first_navigation(recording):
    bus, node = recording
    bus.tick(0.0)
    assert bus.published[keys.actuators_cmd(V)] == [] and node.mode is None


def test_closed_loop_over_the_bus_holds_after_the_reference_stops(bus):
    """Simulator and node on one loopback session at time scale 'max': a smooth 5 m move ahead,
    sampled for 20 s, then no reference; the node announces the hold and the vessel stays put.
    With ideal sensors: the drift bound is the controller's, not the sensors'."""
    sim = Simulator({V: SimState()}, bus=bus, config=SimConfig(sensors=IDEAL_SENSORS), time_scale="max")
    observer = NavigationNode(bus, V)
    node = ControlNode(bus, V)
    received: list[Event] = []
    bus.subscribe(keys.event(V), Event, lambda _k, e: received.append(e))
    navs: dict[float, Nav] = {}
    bus.subscribe(keys.nav(V), Nav, lambda _k, nav: navs.__setitem__(round(nav.t, 1), nav))

    move = PoseSequence([(0.0, 0.0, 0.0), (5.0, 0.0, 0.0)], [15.0])

    def reference(_key, clock: Clock) -> None:
        if clock.t < 20.0:
            sp = move.sample(clock.t)
            bus.publish(
                keys.reference(V),
                Reference(
                    t=clock.t,
                    north=sp.eta[0],
                    east=sp.eta[1],
                    psi=sp.eta[2],
                    u=sp.nu[0],
                    v=sp.nu[1],
                    r=sp.nu[2],
                    u_dot=sp.nu_dot[0],
                    v_dot=sp.nu_dot[1],
                    r_dot=sp.nu_dot[2],
                ),
            )

    bus.subscribe(keys.CLOCK, Clock, reference)
    node_joined = threading.Event()
    bus.subscribe(keys.CLOCK_ACK, ClockAck, lambda _k, ack: node_joined.set())
    sim.step()  # the first tick: the node acts and joins the lockstep
    wait_for(node_joined.is_set, what="the node's first ack")
    runner = threading.Thread(target=sim.run_for, args=(40.0,))
    runner.start()
    runner.join(timeout=60)
    node.close()
    observer.close()
    assert not runner.is_alive()
    said = [e for e in received if e.source == "control"]
    assert [e.message for e in said][-2:] == [Mode.TRACK.value, Mode.HOLD.value]
    assert not [e for e in received if e.source == "simulator"]  # the thrusters never timed out
    # The last reference is stamped 19.9 s; the first tick at which it is more than 1 s old is 21.0 s.
    assert said[-1].t == pytest.approx(21.0)
    track_end, held = navs[20.0], navs[21.0]
    # Tracking overshoots by ~0.9 m where the reference starts to brake: both azimuths must turn 180
    # degrees at 35 deg/s to push astern, and coast meanwhile (control.allocation, rate limit).
    assert track_end.north == pytest.approx(5.0, abs=1.0)
    drift = [math.hypot(nav.north - held.north, nav.east - held.east) for t, nav in navs.items() if t >= 21.0]
    print(f"at 20 s {track_end.north:.2f} m north; held at {held.north:.2f} m; largest drift {max(drift):.2f} m")
    assert max(drift) < 0.6


def test_the_reference_due_now_is_tracked_not_the_next_one(recording):
    """A runner publishes one period ahead; the node tracks the sample stamped now."""
    bus, node = recording
    bus.deliver(keys.nav(V), nav_at(0.0))
    bus.deliver(keys.reference(V), Reference(t=0.0, north=2.0, east=0.0, psi=0.0))
    bus.deliver(keys.reference(V), Reference(t=0.1, north=9.0, east=0.0, psi=0.0))
    bus.tick(0.0)
    assert sum(th.force for th in bus.published[keys.actuators_cmd(V)][0].thrusters) == pytest.approx(202.0)


def test_idle_holds_where_it_began_whatever_references_arrive(recording):
    bus, node = recording
    bus.deliver(keys.nav(V), nav_at(0.0, north=3.0))
    bus.deliver(keys.mode(V), VesselMode(t=0.0, mode="idle"))
    bus.deliver(keys.reference(V), Reference(t=0.0, north=50.0, east=0.0, psi=0.0))
    bus.tick(0.0)
    assert node.mode is Mode.IDLE and events(bus) == [Mode.IDLE.value]
    np.testing.assert_allclose(node.allocation.achieved_tau, [0.0, 0.0, 0.0], atol=1e-9)


def switch_from_idle_to_auto(bus: RecordingBus) -> None:
    """Idle at t = 0, then a mission starts: auto from t = 0.1, no reference yet."""
    bus.deliver(keys.mode(V), VesselMode(t=0.0, mode="idle"))
    bus.deliver(keys.nav(V), nav_at(0.0))
    bus.tick(0.0)
    bus.deliver(keys.mode(V), VesselMode(t=0.1, mode="auto"))


def test_a_mission_start_tracks_its_first_reference_without_announcing_a_hold(recording):
    bus, node = recording
    switch_from_idle_to_auto(bus)
    bus.deliver(keys.nav(V), nav_at(0.1))
    bus.tick(0.1)  # the runner's first reference is still on its way
    assert node.mode is Mode.IDLE
    bus.deliver(keys.reference(V), Reference(t=0.2, north=2.0, east=0.0, psi=0.0))
    bus.deliver(keys.nav(V), nav_at(0.2))
    bus.tick(0.2)
    assert node.mode is Mode.TRACK and events(bus) == [Mode.IDLE.value, Mode.TRACK.value]


def test_a_mission_start_with_no_reference_for_more_than_a_second_holds_and_says_so(recording):
    bus, node = recording
    switch_from_idle_to_auto(bus)
    for k in range(1, 13):
        t = round(0.1 * k, 1)
        bus.deliver(keys.nav(V), nav_at(t))
        bus.tick(t)
    assert node.mode is Mode.HOLD and events(bus) == [Mode.IDLE.value, Mode.HOLD.value]
    assert next(e.t for e in bus.published[keys.event(V)] if e.message == Mode.HOLD.value) == pytest.approx(1.2)


def test_safe_mode_allocates_a_live_manual_command_then_idles_the_thrusters(recording):
    bus, node = recording
    bus.deliver(keys.reference(V), Reference(t=0.0, north=50.0, east=0.0, psi=0.0))
    bus.deliver(keys.mode(V), VesselMode(t=0.0, mode="safe", reason="test"))
    bus.deliver(keys.manual(V), ManualCommand(t=0.0, surge=100.0, sway=0.0, yaw=0.0, hold_s=0.25))
    for k in range(5):
        bus.tick(round(0.1 * k, 1))  # no navigation needed: manual control does not use it
    commands = bus.published[keys.actuators_cmd(V)]
    assert node.mode is Mode.MANUAL and events(bus) == [Mode.MANUAL.value]
    assert {c.source for c in commands} == {"manual"}
    # 100 N ahead for 0.25 s of bus time (ticks 0.0, 0.1, 0.2), then zero force: the dead man let go.
    assert [round(sum(th.force for th in c.thrusters), 6) for c in commands] == [100.0, 100.0, 100.0, 0.0, 0.0]


def test_a_manual_command_outside_safe_mode_is_ignored(recording):
    bus, node = recording
    bus.deliver(keys.nav(V), nav_at(0.0))
    bus.deliver(keys.manual(V), ManualCommand(t=0.0, surge=400.0, sway=0.0, yaw=0.0, hold_s=1.0))
    bus.tick(0.0)
    assert node.mode is Mode.HOLD
    np.testing.assert_allclose(node.allocation.achieved_tau, [0.0, 0.0, 0.0], atol=1e-9)


def test_a_jump_in_navigation_starts_the_hold_afresh(recording):
    """A simulator reset moves the vessel 100 m at once: the node holds it there, not where it was."""
    bus, node = recording
    bus.deliver(keys.mode(V), VesselMode(t=0.0, mode="idle"))
    bus.deliver(keys.nav(V), nav_at(0.0, north=3.0))
    bus.tick(0.0)
    bus.deliver(keys.nav(V), nav_at(0.1, north=103.0))
    bus.tick(0.1)
    np.testing.assert_allclose(node.allocation.achieved_tau, [0.0, 0.0, 0.0], atol=1e-9)  # held where it is
    bus.deliver(keys.nav(V), nav_at(0.2, north=103.2))  # ordinary motion keeps that hold
    bus.tick(0.2)
    X = (node.allocation.achieved_tau + node.allocation.residual)[0]  # demanded, before azimuths turn
    assert -100.0 < X < 0.0  # a nudge back 0.2 m, not a pull 100 m south to the old hold
    assert events(bus) == [Mode.IDLE.value, Mode.IDLE.value]


def beats(bus: RecordingBus) -> list[Heartbeat]:
    return list(bus.published[keys.heartbeat(V, "control")])


def test_the_heartbeat_says_the_tick_the_vessel_mode_and_the_mode(recording):
    bus, node = recording
    first = wait_for(lambda: beats(bus), what="the first heartbeat")[0]
    assert (first.component, first.seq, first.t, first.vessel_mode) == ("control", 0, 0.0, "auto")
    assert first.detail == NO_NAVIGATION_YET
    bus.deliver(keys.nav(V), nav_at(0.0))
    bus.deliver(keys.reference(V), Reference(t=0.0, north=2.0, east=0.0, psi=0.0))
    bus.tick(0.0)
    bus.tick(0.1)
    tracking = wait_for(lambda: [b for b in beats(bus) if b.t == 0.1], what="a heartbeat after the tick at 0.1 s")[0]
    assert (tracking.vessel_mode, tracking.detail) == ("auto", Mode.TRACK.value)
    node.close()
    count = len(beats(bus))
    bus.tick(0.2)
    assert len(beats(bus)) == count  # closed: no thread beats, and no mode change to beat for


def test_the_heartbeat_beats_at_once_after_the_first_tick_in_a_new_vessel_mode(recording):
    """The backend acknowledges safe mode when this beat says so: DP is off from that tick on."""
    bus, node = recording
    node.heartbeats.close()  # only the beats step() sends itself from here on
    bus.deliver(keys.nav(V), nav_at(0.0))
    bus.tick(0.0)
    count = len(beats(bus))
    bus.deliver(keys.mode(V), VesselMode(t=0.05, mode="safe", reason="test"))
    assert len(beats(bus)) == count  # heard, not yet obeyed: the next tick does
    bus.tick(0.1)
    safe = beats(bus)[count:]
    assert [(b.t, b.vessel_mode, b.detail) for b in safe] == [(0.1, "safe", Mode.MANUAL.value)]
    assert bus.published[keys.actuators_cmd(V)][-1].source == "manual"  # the command obeying it is out
    bus.tick(0.2)
    bus.deliver(keys.mode(V), VesselMode(t=0.25, mode="idle"))
    bus.deliver(keys.nav(V), nav_at(0.3))
    bus.tick(0.3)
    assert [(b.t, b.vessel_mode, b.detail) for b in beats(bus)[count:]] == [
        (0.1, "safe", Mode.MANUAL.value),
        (0.3, "idle", Mode.IDLE.value),
    ]


def test_a_live_node_at_time_scale_10_never_has_its_thrusters_timed_out(bus):
    """The paced clock at x10, as the API and deployment tests run it: 30 s of sim time holding
    station, and the simulator never takes the node for a dead one."""
    sim = Simulator({V: SimState(eta=np.array([0.0, 0.0, 0.0]))}, bus=bus, time_scale=10.0)
    observer = NavigationNode(bus, V)
    node = ControlNode(bus, V)
    said: list[Event] = []
    bus.subscribe(keys.event(V), Event, lambda _k, e: said.append(e))
    sim.start()
    try:
        wait_for(lambda: sim.t >= 30.0, timeout_s=30, what="30 s of sim time")
    finally:
        sim.stop()
        node.close()
        observer.close()
    assert node.mode is Mode.HOLD
    assert not [e.message for e in said if e.source == "simulator"]
