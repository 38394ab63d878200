"""The targets' AIS as the simulator sends it (sim.ais): `!AIVDM` reports every period per target,
each on its own phase, with the position noise and the loss asked for, seeded and repeatable, and
decodable back to where the target is (navigation.ais)."""

from __future__ import annotations

import math

import numpy as np
import pytest

from bus import keys
from bus.messages import AddTarget, AisSentences, SetSensors, SimRequest
from maps.geodesy import Origin
from navigation.ais import decode
from sim.ais import STATIC_PERIOD_S, AisConfig, AisTransmitters
from sim.config import SimConfig
from sim.plant import SimState
from sim.simulator import Simulator
from sim.traffic import Target, advance, derived_mmsi
from tests.utils.waiting import wait_for

ORIGIN = Origin(63.4390, 10.3990)
V = "milliampere"


def listen(config: AisConfig, targets: dict[str, Target], duration_s: float, seed: int = 0):
    """Everything the receiver hears over duration_s at the simulator's 0.1 s output steps, with the
    targets' true positions then: [(t, sentences, {id: target})]."""
    ais = AisTransmitters(config, ORIGIN, np.random.default_rng(seed))
    heard = []
    for k in range(round(duration_s / 0.1)):
        t = 0.1 * k
        sentences = ais.heard(t, targets)
        if sentences:
            heard.append((t, sentences, dict(targets)))
        targets = {tid: advance(target, 0.1) for tid, target in targets.items()}
    return heard


def reports(heard):
    """(t, mmsi, north, east, velocity, truth) of every position report heard."""
    out = []
    for t, sentences, truth in heard:
        by_mmsi = {target.ais_mmsi: target for target in truth.values()}
        out += [(t, r.mmsi, r.north, r.east, r.velocity, by_mmsi[r.mmsi]) for r in decode(sentences, ORIGIN).positions]
    return out


TWO = {
    "a": Target("a", 10.0, -20.0, math.radians(30.0), 1.5),
    "b": Target("b", -40.0, 5.0, math.radians(-120.0), 2.5, length=12.0, mmsi=257_000_002),
}


def test_each_target_reports_every_period_on_its_own_phase():
    got = reports(listen(AisConfig(loss=0.0), TWO, 60.0))
    times = {m: [t for t, mmsi, *_ in got if mmsi == m] for m in (derived_mmsi("a"), 257_000_002)}
    for t in times.values():
        assert len(t) == 12 and np.allclose(np.diff(t), 5.0, atol=0.051)  # at the 0.1 s output steps
    first_a, first_b = (t[0] for t in times.values())
    assert first_a != pytest.approx(first_b, abs=0.05) and 0.0 <= min(first_a, first_b) < 5.0


def test_reports_carry_the_noise_and_the_loss_asked_for_and_decode_to_where_the_target_is():
    config = AisConfig(period_s=2.0, sigma_m=3.0, loss=0.1)
    got = reports(listen(config, TWO, 2000.0))
    error = np.array([(n - truth.north, e - truth.east) for _, _, n, e, _, truth in got])
    sent = 2 * 2000.0 / 2.0
    print(f"{len(got)} of {sent:.0f} reports heard; error std {error.std(axis=0)} m, mean {error.mean(axis=0)} m")
    assert len(got) / sent == pytest.approx(0.9, abs=0.02)
    assert error.std(axis=0) == pytest.approx([3.0, 3.0], rel=0.06) and np.all(np.abs(error.mean(axis=0)) < 0.2)
    for *_, velocity, truth in got:
        assert math.hypot(*velocity) == pytest.approx(truth.speed, abs=0.03)  # SOG to 0.1 kn
        assert math.atan2(velocity[1], velocity[0]) == pytest.approx(truth.course, abs=0.002)


def test_a_static_report_names_and_sizes_each_target_first_and_every_six_minutes():
    heard = listen(AisConfig(loss=0.0), TWO, STATIC_PERIOD_S + 1.0)
    statics = [(t, s) for t, sentences, _ in heard for s in decode(sentences, ORIGIN).statics]
    assert [(t, s.name, s.length) for t, s in statics] == [
        (0.0, "A", 10.0),
        (0.0, "B", 12.0),
        (pytest.approx(STATIC_PERIOD_S), "A", 10.0),
        (pytest.approx(STATIC_PERIOD_S), "B", 12.0),
    ]


def test_the_sentences_repeat_for_a_seed():
    assert listen(AisConfig(), TWO, 100.0, seed=1) == listen(AisConfig(), TWO, 100.0, seed=1)
    assert listen(AisConfig(), TWO, 100.0, seed=1) != listen(AisConfig(), TWO, 100.0, seed=2)


def test_the_simulator_sends_each_vessel_its_ais_once_it_knows_the_map_origin(bus):
    heard: list[AisSentences] = []
    bus.subscribe(keys.ais(V), AisSentences, lambda _k, m: heard.append(m))
    blind = Simulator({V: SimState()}, bus=bus, time_scale="max")
    sim = Simulator({"other": SimState()}, bus=bus, time_scale="max", origin=ORIGIN)
    for s in (blind, sim):
        assert s.submit(
            SimRequest(request=AddTarget(id="t", north=0.0, east=0.0, course=0.0, speed=1.0, length=8.0))
        ).ok
    assert SimConfig().ais == AisConfig(period_s=5.0, sigma_m=3.0, loss=0.1)  # realistic by default
    other: list[AisSentences] = []
    bus.subscribe(keys.ais("other"), AisSentences, lambda _k, m: other.append(m))
    blind.run_for(30.0)
    sim.run_for(30.0)
    wait_for(lambda: len(other) >= 4, what="four batches of AIS")
    assert heard == []  # no origin: no AIS
    assert all(m.sentences[0].startswith("!AIVDM,") for m in other)
    assert {r.mmsi for m in other for r in decode(m.sentences, ORIGIN).positions} == {derived_mmsi("t")}


def test_ais_levels_set_at_run_time_reach_the_transmitters(bus):
    """PUT /sim/sensors's AIS levels (SetSensors): every report kept at 2 s, where 5 s and 10 % lost were."""
    other: list[AisSentences] = []
    bus.subscribe(keys.ais(V), AisSentences, lambda _k, m: other.append(m))
    sim = Simulator({V: SimState()}, bus=bus, time_scale="max", origin=ORIGIN)
    assert sim.submit(SimRequest(request=AddTarget(id="t", north=0.0, east=0.0, course=0.0, speed=1.0, length=8.0))).ok
    reply = sim.submit(SimRequest(request=SetSensors(ais_period_s=2.0, ais_loss=0.0)))
    assert reply.sensors is not None
    assert (reply.sensors.ais_period_s, reply.sensors.ais_sigma_m, reply.sensors.ais_loss) == (2.0, 3.0, 0.0)
    assert reply.sensors.gnss_sigma_m == 0.02  # the others keep theirs
    sim.run_for(60.0)
    wait_for(lambda: sum(len(decode(m.sentences, ORIGIN).positions) for m in other) >= 29, what="29 reports")
    times = [m.t for m in other if decode(m.sentences, ORIGIN).positions]
    assert np.allclose(np.diff(times), 2.0, atol=0.051)
