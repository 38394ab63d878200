"""Faults in the simulator (sim.faults): each kind changes what it should of the sensors, from its
start for its duration or until removed; a wrong request is one sentence and changes nothing."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bus import keys
from bus.messages import AddFault, GnssFix, ImuSample, RemoveFault, SetSensors, SimRequest
from sim.config import IDEAL_SENSORS, SensorSettings, SimConfig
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


@pytest.mark.parametrize(
    "request_, sentence",
    [
        (
            AddFault(vessel=V, kind="gnss_spoof"),
            "Unknown fault kind 'gnss_spoof'; known: gnss_loss, gnss_degraded, gnss_jump, heading_loss, nav_dropout.",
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
