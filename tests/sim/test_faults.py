"""Faults in the simulator (sim.faults): each kind changes what it should of the sensors or the
thrusters, from its start for its duration or until removed; a wrong request is one sentence and
changes nothing."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bus import keys
from bus.messages import (
    ActuatorCmd,
    ActuatorState,
    AddFault,
    GnssFix,
    ImuSample,
    LidarScan,
    RemoveFault,
    SetSensors,
    SimRequest,
    ThrusterCommand,
)
from sim.config import IDEAL_SENSORS, SensorSettings, SimConfig
from sim.lidar import LidarConfig
from sim.plant import SimState
from sim.simulator import Simulator
from tests.utils.waiting import wait_for

V = "milliampere"


def ask(sim: Simulator, request):
    return sim.submit(SimRequest(request=request))


def recorded(bus, sensors=IDEAL_SENSORS):
    fixes: dict[float, GnssFix] = {}
    samples: dict[float, ImuSample] = {}
    bus.subscribe(keys.sensors_gnss(V), GnssFix, lambda _k, f: fixes.__setitem__(round(f.t, 1), f))
    bus.subscribe(keys.sensors_imu(V), ImuSample, lambda _k, s: samples.__setitem__(round(s.t, 1), s))
    sim = Simulator({V: SimState(eta=np.array([10.0, 20.0, 0.5]))}, bus=bus, config=SimConfig(sensors=sensors))
    return sim, fixes, samples


def test_a_gnss_jump_moves_the_fix_from_its_start_for_its_duration(bus):
    sim, fixes, _ = recorded(bus)
    reply = ask(
        sim, AddFault(vessel=V, kind="gnss_jump", params={"north_m": 3.0, "east_m": -1.0}, start_t=1.0, duration_s=0.5)
    )
    assert reply.ok and reply.fault_id == "f1"
    sim.run_for(2.0)
    wait_for(lambda: len(fixes) == 20, what="20 fixes")
    jumped = [t for t, f in fixes.items() if not np.allclose([f.north, f.east], [10.0, 20.0])]
    assert jumped == pytest.approx([1.0, 1.1, 1.2, 1.3, 1.4])
    assert (fixes[1.2].north, fixes[1.2].east) == pytest.approx((13.0, 19.0))
    assert not ask(sim, AddFault(vessel=V, kind="gnss_loss")).faults[0].active  # f1 is over, listed


@pytest.mark.parametrize(
    "kind, params, check",
    [
        ("gnss_loss", {}, lambda f, s: not f.position_valid and not f.heading_valid and s.valid),
        ("heading_loss", {}, lambda f, s: f.position_valid and not f.heading_valid and s.valid),
        ("nav_dropout", {}, lambda f, s: not f.position_valid and not f.heading_valid and not s.valid),
        (
            "gnss_degraded",
            {"sigma_m": 2.0},
            lambda f, s: f.position_valid and f.position_std == pytest.approx(math.hypot(0.02, 2.0)),
        ),
    ],
)
def test_each_gnss_kind_does_what_it_says_until_removed(bus, kind, params, check):
    sim, fixes, samples = recorded(bus, sensors=SensorSettings())
    sim.run_for(0.5)
    fault = ask(sim, AddFault(vessel=V, kind=kind, params=params)).fault_id
    sim.run_for(0.5)
    assert ask(sim, RemoveFault(id=fault)).ok
    sim.run_for(0.5)
    wait_for(lambda: 1.4 in fixes and 1.4 in samples, what="1.5 s of sensors")
    assert all(check(fixes[t], samples[t]) for t in (0.5, 0.7, 0.9))
    assert all(fixes[t].position_valid and fixes[t].heading_valid and samples[t].valid for t in (0.4, 1.0, 1.4))


TURNED = ActuatorCmd(t=0.0, thrusters=(ThrusterCommand(force=250.0, azimuth=1.0),) * 2)


def driven(bus, sim: Simulator, seconds: float) -> ActuatorState:
    """TURNED commanded every 0.2 s, as a controller streams it, for `seconds` of sim time; the
    actuator state the simulator then reports (what a monitor on the vessel sees)."""
    states: list[ActuatorState] = []
    bus.subscribe(keys.actuators_state(V), ActuatorState, lambda _k, m: states.append(m))
    for _ in range(round(seconds / 0.2)):
        before = sim.vessels[V].received
        bus.publish(keys.actuators_cmd(V), TURNED.model_copy(update={"t": sim.t}))
        wait_for(lambda before=before: sim.vessels[V].received is not before, what="the command")
        sim.run_for(0.2)
    reported_t = sim.t - sim.config.output_period_s
    return wait_for(lambda: next((m for m in reversed(states) if m.t >= reported_t - 1e-6), None), what="the state")


@pytest.mark.parametrize(
    "kind, params, forces, azimuths",
    [
        ("thruster_loss", {"pod": 0.0}, (0.0, 250.0), (1.0, 1.0)),
        ("azimuth_stuck", {"pod": 1.0}, (250.0, 250.0), (1.0, 0.0)),
        ("thrust_reduced", {"factor": 0.5}, (125.0, 125.0), (1.0, 1.0)),
        ("thrust_reduced", {"factor": 0.5, "pod": 1.0}, (250.0, 125.0), (1.0, 1.0)),
    ],
)
def test_each_thruster_kind_shows_in_the_actuator_feedback_until_removed(bus, kind, params, forces, azimuths):
    """From rest, both pods asked for 250 N at 1 rad: the fault's pod delivers what the fault leaves
    of it, as the reported state shows; removed, the pods answer the command again."""
    sim = Simulator({V: SimState()}, bus=bus, time_scale="max")
    fault = ask(sim, AddFault(vessel=V, kind=kind, params=params)).fault_id
    state = driven(bus, sim, 4.0)
    assert [t.force for t in state.thrusters] == pytest.approx(forces, abs=5.0)
    assert [t.azimuth for t in state.thrusters] == pytest.approx(azimuths, abs=0.02)
    assert ask(sim, RemoveFault(id=fault)).ok
    state = driven(bus, sim, 4.0)
    assert [t.force for t in state.thrusters] == pytest.approx((250.0, 250.0), abs=5.0)
    assert [t.azimuth for t in state.thrusters] == pytest.approx((1.0, 1.0), abs=0.02)


def test_lidar_silence_publishes_no_scan_while_it_lasts(bus):
    scans: list[float] = []
    bus.subscribe(keys.lidar(V), LidarScan, lambda _k, s: scans.append(round(s.t, 1)))
    sim = Simulator({V: SimState()}, bus=bus, config=SimConfig(lidar=LidarConfig()), time_scale="max")
    ask(sim, AddFault(vessel=V, kind="lidar_silence", start_t=1.0, duration_s=1.0))
    sim.run_for(3.0)
    wait_for(lambda: 2.9 in scans, what="the scans after the silence")
    assert not [t for t in scans if 1.0 <= t < 2.0]
    assert {0.0, 0.9, 2.0, 2.9} <= set(scans)


@pytest.mark.parametrize(
    "request_, sentence",
    [
        (
            AddFault(vessel=V, kind="gnss_spoof"),
            "Unknown fault kind 'gnss_spoof'; known: gnss_loss, gnss_degraded, gnss_jump, heading_loss, "
            "nav_dropout, thruster_loss, azimuth_stuck, thrust_reduced, lidar_silence.",
        ),
        (
            AddFault(vessel=V, kind="thruster_loss", params={"pod": 2.0}),
            "Fault 'thruster_loss': pod input should be less than or equal to 1.",
        ),
        (
            AddFault(vessel=V, kind="thrust_reduced", params={"factor": 1.5}),
            "Fault 'thrust_reduced': factor input should be less than 1.",
        ),
        (AddFault(vessel=V, kind="gnss_jump", params={"north_m": 3.0}), "Fault 'gnss_jump': east_m field required."),
        (
            AddFault(vessel=V, kind="gnss_loss", params={"sigma_m": 3.0}),
            "Fault 'gnss_loss': sigma_m is not a parameter of this kind.",
        ),
        (
            AddFault(vessel=V, kind="gnss_degraded", params={"sigma_m": -1.0}),
            "Fault 'gnss_degraded': sigma_m input should be greater than 0.",
        ),
        (AddFault(vessel="ghost", kind="gnss_loss"), "Unknown vessel 'ghost'; known: milliampere."),
        (
            AddFault(vessel=V, kind="gnss_loss", start_t=0.5),
            "start_t 0.5 s is past (the simulator is at 1.0 s); leave it out to start now.",
        ),
        (RemoveFault(id="f9"), "No fault 'f9'; GET /api/v1/sim/faults lists them."),
    ],
)
def test_a_wrong_fault_request_is_one_sentence_and_changes_nothing(request_, sentence):
    sim = Simulator({V: SimState()})
    sim.run_for(1.0)
    reply = ask(sim, request_)
    assert not reply.ok and reply.error == sentence and reply.faults == ()


def test_sensor_levels_change_at_run_time_and_reach_the_fixes(bus):
    sim, fixes, _ = recorded(bus, sensors=SensorSettings())
    reply = ask(sim, SetSensors(gnss_sigma_m=0.5, heading_sigma_rad=math.radians(0.5), ais_loss=0.2))
    assert reply.ok and reply.sensors is not None
    assert (reply.sensors.gnss_sigma_m, reply.sensors.ais_loss) == (0.5, 0.2)
    assert reply.sensors.heading_sigma_rad == pytest.approx(math.radians(0.5)) and reply.sensors.ais_period_s == 5.0
    sim.run_for(1.0)
    wait_for(lambda: len(fixes) == 10, what="10 fixes")
    assert all(f.position_std == 0.5 and f.heading_std == pytest.approx(math.radians(0.5)) for f in fixes.values())
