"""The simulator node: bus in, bus out, deterministic, robust to bad input, lockstep at 'max'."""

from __future__ import annotations

import threading
import time

import numpy as np
import pytest

from bus import keys
from bus.heartbeat import HEARTBEAT_PERIOD_S
from bus.messages import (
    ActuatorCmd,
    ClockAck,
    Event,
    GnssFix,
    Heartbeat,
    ImuSample,
    LidarScan,
    ResetVessel,
    SetSensors,
    SetTimeScale,
    SetWind,
    SimReply,
    SimRequest,
    ThrusterCommand,
)
from maps.loader import load_map
from sim.clock import Lockstep
from sim.config import COMMAND_TIMEOUT_S, SensorSettings, SimConfig
from sim.lidar import LidarConfig
from sim.plant import SimState, ThrusterCmd
from sim.simulator import RESUMED, STOPPED, Simulator, command_limits
from sim.wind import WindField, WindSettings
from tests.utils.waiting import wait_for

V = "milliampere"
AHEAD = ActuatorCmd(t=0.0, thrusters=(ThrusterCommand(force=250.0, azimuth=0.0),) * 2)


def gusty_run(seed: int) -> np.ndarray:
    sim = Simulator(
        {V: SimState()},
        config=SimConfig(seed=seed, sensors=SensorSettings(gnss_sigma_m=0.05)),
        wind=WindSettings(speed=2.5, from_angle=np.radians(30), gust_std=1.0),
    )
    sim.run_for(60.0)
    return np.concatenate([sim.vessels[V].state.eta, sim.wind_ne])


def test_a_run_is_deterministic_for_a_seed():
    np.testing.assert_array_equal(gusty_run(3), gusty_run(3))
    assert not np.array_equal(gusty_run(3), gusty_run(4))


def test_gusts_have_the_requested_spread_about_the_mean():
    field = WindField(WindSettings(speed=5.0, from_angle=0.0, gust_std=1.0), np.random.default_rng(0))
    speeds = np.array([-field.step(0.05)[0] for _ in range(200_000)])  # wind from north: air moves south
    assert speeds.mean() == pytest.approx(5.0, abs=0.1)
    assert speeds.std() == pytest.approx(1.0, abs=0.1)


def test_commands_drive_the_vessel_and_bad_ones_are_dropped(bus):
    sim = Simulator({V: SimState()}, bus=bus, time_scale="max")
    bus.publish(keys.actuators_cmd(V), AHEAD)
    wait_for(lambda: sim.vessels[V].cmd.force == (250.0, 250.0), what="the command")
    for bad in (
        b"{",
        b'{"t": 0, "thrusters": [{"force": NaN, "azimuth": 0}, {"force": 1, "azimuth": 0}]}',
        b'{"t": 0, "thrusters": [], "x": 1}',
        b'{"t": 0, "thrusters": [{"force": -5, "azimuth": 0}, {"force": 1, "azimuth": 0}]}',
    ):
        bus.put(keys.actuators_cmd(V), bad)
    wait_for(lambda: bus.dropped >= 4, what="four drops")
    assert sim.vessels[V].cmd.force == (250.0, 250.0)  # the last valid command holds
    sim.run_for(0.45)  # within the command timeout
    assert np.all(sim.vessels[V].state.thrust > 150.0) and sim.vessels[V].state.nu[0] > 0.02


def simulator_events(bus) -> list[Event]:
    """The simulator's own events on the vessel's event key, as they arrive."""
    said: list[Event] = []
    bus.subscribe(keys.event(V), Event, lambda _k, e: said.append(e) if e.source == "simulator" else None)
    return said


def command(bus, sim: Simulator) -> None:
    """One command ahead, as a controller would send it, and wait until the simulator has it."""
    before = sim.vessels[V].received
    bus.publish(keys.actuators_cmd(V), AHEAD)
    wait_for(lambda: sim.vessels[V].received is not before, what="the command")


def test_the_command_timeout_counts_on_both_clocks_stretched_far_from_scale_1():
    assert command_limits("max", 0.1) == (0.5, None)  # the lockstep waits; sim time alone
    assert command_limits(1.0, 0.1) == (0.5, 0.5)
    assert command_limits(10.0, 0.1) == (5.0, 0.5)  # 0.5 s of wall latency granted at x10
    assert command_limits(0.1, 0.1) == (0.5, 2.0)  # two ticks of the clock, 1 s of wall each


def test_thrusters_stop_when_no_command_comes_for_half_a_second_of_wall_time(bus):
    """At scale 1 (and below) the wall clock runs out first when the world barely moves."""
    said = simulator_events(bus)
    sim = Simulator({V: SimState()}, bus=bus)
    command(bus, sim)
    sim.run_for(0.1)
    time.sleep(COMMAND_TIMEOUT_S)  # the wall time under test passes with the controller gone
    sim.run_for(1.0)
    assert np.all(sim.vessels[V].state.thrust < 1.0) and sim.vessels[V].stopped
    assert sim.vessels[V].cmd.force == (250.0, 250.0)  # the command is kept; the thrusters ignore it
    wait_for(lambda: said, what="the simulator's warning")
    assert [(e.t, e.level, e.message) for e in said] == [(0.1, "warning", STOPPED)]  # said once
    command(bus, sim)
    sim.run_for(0.3)
    assert np.all(sim.vessels[V].state.thrust > 100.0) and not sim.vessels[V].stopped
    wait_for(lambda: len(said) == 2, what="the simulator saying the commands are back")
    assert (said[1].t, said[1].level, said[1].message) == (pytest.approx(1.1), "info", RESUMED)


def test_thrusters_stop_after_half_a_second_of_sim_time_however_fast_it_runs(bus):
    """At 'max' half a second of sim time passes in microseconds: the bus clock runs out."""
    said = simulator_events(bus)
    sim = Simulator({V: SimState()}, bus=bus, time_scale="max")
    command(bus, sim)
    sim.run_for(3.0)
    state = sim.vessels[V].state
    assert np.all(state.thrust < 0.1) and state.azimuth == pytest.approx([0.0, 0.0])
    assert state.eta[0] < 0.2  # 0.5 s of 2 x 250 N, then coasting to a stop
    wait_for(lambda: said, what="the simulator's warning")
    assert [(e.t, e.message) for e in said] == [(0.5, STOPPED)]
    sim.submit(SimRequest(request=ResetVessel(vessel=V, north=0, east=0, psi=0)))
    sim.run_for(1.0)
    assert sim.vessels[V].cmd == ThrusterCmd() and len(said) == 1  # zero after a reset: nothing to time out


def test_the_running_simulator_sends_each_vessels_heartbeat(bus):
    beats: list[Heartbeat] = []
    bus.subscribe(keys.heartbeat(V, "simulator"), Heartbeat, lambda _k, beat: beats.append(beat))
    sim = Simulator({V: SimState()}, bus=bus, time_scale=10.0)
    sim.start()
    try:
        wait_for(lambda: len(beats) >= 3, what="three heartbeats")
    finally:
        sim.stop()
    assert [b.seq for b in beats[:3]] == [0, 1, 2] and beats[0].component == "simulator"
    assert 0.0 <= beats[0].t < beats[2].t <= sim.t  # sim time, which runs at x10 meanwhile
    count = len(beats)
    time.sleep(2 * HEARTBEAT_PERIOD_S)  # the silence under test: a stopped simulator beats no more
    assert len(beats) == count


def test_outputs_are_published_at_10_hz_sim_time(bus):
    """The GNSS at every output instant, the IMU from the second on (a sample spans a period)."""
    navs: list[GnssFix] = []
    samples: list[ImuSample] = []
    bus.subscribe(keys.sensors_gnss(V), GnssFix, lambda _k, fix: navs.append(fix))
    bus.subscribe(keys.sensors_imu(V), ImuSample, lambda _k, sample: samples.append(sample))
    sim = Simulator({V: SimState()}, bus=bus, time_scale="max")
    sim.run_for(2.0)
    wait_for(lambda: len(navs) == 20 and len(samples) == 19, what="20 GNSS and 19 IMU messages")
    assert np.allclose(np.diff([n.t for n in navs]), 0.1)
    assert [n.restart for n in navs] == [True] + [False] * 19
    assert np.allclose([s.t for s in samples], [n.t for n in navs[1:]])
    assert np.allclose([s.period for s in samples], 0.1)


def test_control_requests_are_checked_and_change_nothing_when_refused():
    sim = Simulator({V: SimState()})
    refused = sim.submit(SimRequest(request=SetTimeScale(scale=5000.0)))
    assert not refused.ok and refused.error == "Time scale must be at most 1000, or 'max'."
    assert sim.pacer.time_scale == 1.0
    unknown = sim.submit(SimRequest(request=ResetVessel(vessel="nope", north=0, east=0, psi=0)))
    assert unknown.error == "Unknown vessel 'nope'; known: milliampere."
    assert sim.submit(SimRequest(request=SetWind(speed=3.0, from_angle=1.0))).wind.speed == 3.0
    moved = sim.submit(SimRequest(request=ResetVessel(vessel=V, north=5, east=-2, psi=0.5)))
    assert moved.ok and list(sim.vessels[V].state.eta) == [5.0, -2.0, 0.5]


def test_requests_over_the_bus_reach_the_running_loop(bus):
    sim = Simulator({V: SimState()}, bus=bus, time_scale=50.0)
    sim.start()
    try:
        reply = bus.request(keys.SIM_CONTROL, SimRequest(request=SetTimeScale(scale="max")), SimReply)
        assert reply.ok and reply.clock.time_scale == "max" and reply.clock.running
        malformed = bus.request(keys.SIM_CONTROL, ClockAck(participant="x", t=0, period=1), SimReply)
        assert not malformed.ok and malformed.error.startswith("Malformed SimRequest")
    finally:
        sim.stop()


def test_lockstep_waits_for_a_due_participant(bus):
    """At 'max' the clock passes an instant only after every participant due then has acted."""
    sim = Simulator({V: SimState()}, bus=bus, time_scale="max")
    acted_at: list[float] = []

    def participant(_key, nav: GnssFix) -> None:  # a 10 Hz controller that acts on every fix
        acted_at.append(nav.t)
        if nav.t > sim.t + 1e-9:
            raise AssertionError("the clock ran ahead of the participant")
        bus.publish(keys.CLOCK_ACK, ClockAck(participant="ctrl", t=nav.t, period=0.1))

    sim.lockstep.ack(ClockAck(participant="ctrl", t=-0.1, period=0.1))  # due at t = 0
    bus.subscribe(keys.sensors_gnss(V), GnssFix, participant)
    done = threading.Thread(target=sim.run_for, args=(3.0,))
    done.start()
    done.join(timeout=20)
    assert not done.is_alive()
    assert np.allclose(acted_at, np.arange(30) * 0.1)


def test_lockstep_waits_for_the_command_of_the_instant_from_a_controller_that_streams(bus, monkeypatch):
    """The DP node acks an instant after publishing its command, but the two reach the simulator on
    different bus threads: a command that comes after its ack still acts from its own instant, so
    a run is the same every time. (The first command is not waited for: nothing streams yet.)"""
    arrived: list[tuple[float, float]] = []  # (sim time at arrival, the command's instant)
    on_command = Simulator._on_command
    monkeypatch.setattr(
        Simulator, "_on_command", lambda self, key, cmd: (arrived.append((self.t, cmd.t)), on_command(self, key, cmd))
    )
    sim = Simulator({V: SimState()}, bus=bus, time_scale="max")

    def controller(_key, fix: GnssFix) -> None:
        command = ActuatorCmd(t=fix.t, thrusters=(ThrusterCommand(force=100.0, azimuth=0.0),) * 2)
        if fix.t == 0.0:  # the first, in before its ack
            bus.publish(keys.actuators_cmd(V), command)
            wait_for(lambda: sim.vessels[V].received is not None, what="the first command")
        else:
            threading.Timer(0.05, bus.publish, (keys.actuators_cmd(V), command)).start()  # later than the ack
        bus.publish(keys.CLOCK_ACK, ClockAck(participant="ctrl", t=fix.t, period=0.1))

    sim.lockstep.ack(ClockAck(participant="ctrl", t=-0.1, period=0.1))  # due at t = 0
    bus.subscribe(keys.sensors_gnss(V), GnssFix, controller)
    done = threading.Thread(target=sim.run_for, args=(2.0,))
    done.start()
    done.join(timeout=20)
    assert not done.is_alive()
    wait_for(lambda: len(arrived) == 20, what="20 commands")
    assert np.allclose([t for t, _ in arrived], np.arange(20) * 0.1)
    assert np.allclose([stamp for _, stamp in arrived], np.arange(20) * 0.1)


def test_lockstep_drops_a_silent_participant():
    sim = Simulator({V: SimState()}, time_scale="max")
    sim.lockstep.timeout_s = 0.2
    sim.lockstep.ack(ClockAck(participant="dead", t=0.0, period=0.1))
    assert sim.lockstep.wait(0.1) == ["dead"]
    assert sim.lockstep.participants == []


def test_lockstep_waits_for_a_participant_that_keeps_acking_the_same_instant():
    """A mission runner waiting for a planner re-acks its last instant: busy, not silent."""
    lockstep = Lockstep(timeout_s=0.2)
    lockstep.ack(ClockAck(participant="runner", t=0.0, period=0.1))

    def keep_alive_then_act():
        for _ in range(4):
            time.sleep(0.1)
            lockstep.ack(ClockAck(participant="runner", t=0.0, period=0.1))
        lockstep.ack(ClockAck(participant="runner", t=0.1, period=0.1))

    worker = threading.Thread(target=keep_alive_then_act)
    start = time.monotonic()
    worker.start()
    assert lockstep.wait(0.1) == [] and time.monotonic() - start >= 0.4
    worker.join()
    assert lockstep.participants == ["runner"]


def test_lidar_scans_are_published_with_the_outputs(bus):
    box = load_map("box_harbour")
    berth = next(iter(box.berths.values()))
    scans: list[LidarScan] = []
    bus.subscribe(keys.lidar(V), LidarScan, lambda _k, scan: scans.append(scan))
    sim = Simulator(
        {V: SimState(eta=berth.eta)},
        bus=bus,
        config=SimConfig(lidar=LidarConfig()),
        time_scale="max",
        obstacles=box.land_edges,
    )
    sim.run_for(1.0)
    wait_for(lambda: len(scans) == 10, what="10 scans in a second of sim time")
    points = np.array(scans[-1].points)
    assert len(points) > 1000  # a walled basin returns nearly every ray
    assert np.all(np.hypot(*(points - berth.eta[:2]).T) <= 100.0 + 0.2)


def test_lidar_rain_set_at_run_time_reaches_the_scans():
    """PUT /sim/sensors's lidar_rain_rate is the lidar's spurious_probability (sim.lidar): in open water
    a dry lidar returns nothing, and in 10 % rain a tenth of its rays return from 0.5-5 m."""
    sim = Simulator({V: SimState()}, config=SimConfig(lidar=LidarConfig(spurious_probability=0.02)))
    assert sim.sensor_levels().lidar_rain_rate == 0.02  # the lidar's own level until one is set
    dry = sim.submit(SimRequest(request=SetSensors(lidar_rain_rate=0.0)))
    assert dry.sensors is not None and dry.sensors.lidar_rain_rate == 0.0
    assert [sim.scan(V).points for _ in range(10)] == [()] * 10
    rainy = sim.submit(SimRequest(request=SetSensors(lidar_rain_rate=0.1)))
    assert rainy.sensors is not None and rainy.sensors.lidar_rain_rate == 0.1
    assert rainy.sensors.gnss_sigma_m == 0.02  # the others keep theirs
    assert sim.lidar is not None
    rays = len(sim.lidar.angles)  # 1800, one per 0.2 deg
    scans = [np.array(sim.scan(V).points) for _ in range(10)]
    assert 0.08 * rays < np.mean([len(s) for s in scans]) < 0.12 * rays
    ranges = np.hypot(*np.concatenate(scans).T)
    assert ranges.min() >= 0.5 - 1e-3 and ranges.max() <= 5.0 + 1e-3


@pytest.mark.parametrize("time_scale, scans_in_5_s", [(1.0, 50), (4.0, 25), (10.0, 10), ("max", 50)])
def test_faster_than_real_time_lidar_scans_at_most_20_times_a_wall_second(bus, time_scale, scans_in_5_s):
    """10 Hz of sim time (the VLP-16's rate) up to x2 and in lockstep; scale / 20 s apart above."""
    box = load_map("box_harbour")
    scans: list[LidarScan] = []
    bus.subscribe(keys.lidar(V), LidarScan, lambda _k, scan: scans.append(scan))
    sim = Simulator(
        {V: SimState(eta=next(iter(box.berths.values())).eta)},
        bus=bus,
        config=SimConfig(lidar=LidarConfig()),
        time_scale=time_scale,
        obstacles=box.land_edges,
    )
    sim.run_for(5.0)  # stepped here, not paced: the scale decides only which scans are due
    wait_for(lambda: len(scans) == scans_in_5_s, what=f"{scans_in_5_s} scans")
    time.sleep(0.1)
    assert len(scans) == scans_in_5_s


def test_lockstep_counts_silence_from_when_the_instant_came():
    """One participant held the clock for longer than the timeout; the other, which could not act
    meanwhile, is not dropped at the next instant."""
    lockstep = Lockstep(timeout_s=0.2)
    lockstep.ack(ClockAck(participant="node", t=0.0, period=0.1))
    time.sleep(0.3)  # as if the clock had waited this long at t = 0 for someone else
    threading.Timer(0.05, lambda: lockstep.ack(ClockAck(participant="node", t=0.1, period=0.1))).start()
    assert lockstep.wait(0.1) == [] and lockstep.participants == ["node"]
