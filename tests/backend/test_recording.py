"""Recordings hold the bus traffic between start and stop, with schemas, readable as MCAP, on bus
time in order; beside it Foxglove's own messages, valid by Foxglove's schemas; and a recording a crash
left unfinished is recovered to the chunks it wrote."""

from __future__ import annotations

import json
import math
import random

import numpy as np
import pytest
from mcap.reader import make_reader

from backend import foxglove, recording
from backend.recording import Recorder, RecordingClock
from bus import keys
from bus.messages import Clock, Event, MissionState, Nav, TargetState, Traffic
from maps import load_map
from maps.geodesy import ned_to_wgs84
from planners.convex_set import convex_set
from planners.types import Trajectory
from tests.utils.foxglove import foxglove_messages, schema_errors
from tests.utils.mcap_doctor import diagnose
from tests.utils.waiting import wait_for

NAV = Nav(t=1.0, north=1.0, east=2.0, psi=0.0, u=0.5, v=0.0, r=0.0)
HARBOUR = load_map("brattora")
V = "v"


def recorder_of(bus) -> Recorder:
    return Recorder(bus, HARBOUR)


def test_recording_holds_what_was_said_until_stop(bus, tmp_path):
    recorder = recorder_of(bus)
    recorder.start(tmp_path / "m1.mcap")
    for k in range(10):
        bus.publish(keys.nav("v"), NAV.model_copy(update={"t": float(k)}))
    bus.publish(keys.event("v"), Event(t=3.0, level="info", source="test", message="Recorded."))
    bus.put("ferry/v/unheard-of", b"raw bytes")
    wait_for(lambda: recorder.messages == 12, what="12 recorded messages")
    recorder.stop()
    bus.publish(keys.nav("v"), NAV)  # after stop: not recorded

    with (tmp_path / "m1.mcap").open("rb") as f:
        reader = make_reader(f)
        summary = reader.get_summary()
        messages = list(reader.iter_messages())
    topics = [channel.topic for _schema, channel, _message in messages if not channel.topic.startswith("foxglove/")]
    assert topics.count("ferry/v/nav") == 10 and topics.count("ferry/v/event") == 1 and len(topics) == 12
    schemas = {s.name: json.loads(s.data) for s in summary.schemas.values() if not s.name.startswith("foxglove.")}
    assert set(schemas) == {"Nav", "Event", "Unknown"}
    assert schemas["Nav"]["properties"]["north"]["description"] == "m, NED"
    navs = [json.loads(m.data) for _s, c, m in messages if c.topic == "ferry/v/nav"]
    assert [n["t"] for n in navs] == [float(k) for k in range(10)]


def read(path) -> tuple[int, int]:
    """(messages the mcap library reads, messages its summary counts): both fail on a torn file."""
    with path.open("rb") as f:
        reader = make_reader(f)
        return len(list(reader.iter_messages())), reader.get_summary().statistics.message_count


def test_a_crashed_recorder_leaves_what_it_flushed_and_recovery_makes_it_readable(bus, tmp_path, monkeypatch):
    monkeypatch.setattr(recording, "FLUSH_PERIOD_S", 0.0)  # every message reaches the OS at once
    recorder = recorder_of(bus)
    recorder.start(tmp_path / "m.mcap")
    for k in range(50):
        bus.publish(keys.nav("v"), NAV.model_copy(update={"t": float(k)}))
    wait_for(lambda: recorder.messages == 50, what="50 recorded messages")
    written = recorder.messages + recorder.foxglove_messages
    crashed = tmp_path / "crashed.mcap"
    crashed.write_bytes((tmp_path / "m.mcap").read_bytes())  # the file as a kill -9 leaves it: no summary
    recorder.stop()
    assert not recording.finished(crashed) and recording.finished(tmp_path / "m.mcap")
    assert recording.recover(crashed) == written
    assert recording.finished(crashed) and read(crashed) == (written, written)
    assert not diagnose(crashed)


def test_recovery_keeps_the_whole_chunks_of_a_file_torn_anywhere(tmp_path):
    whole = tmp_path / "whole.mcap"
    with whole.open("wb") as f:
        writer = recording._writer(f)
        channel = writer.register_channel("ferry/v/nav", "json", writer.register_schema("Nav", "jsonschema", b"{}"))
        for k in range(1500):
            data = NAV.model_copy(update={"t": float(k)}).model_dump_json().encode()
            writer.add_message(channel, k, data, k)
        writer.finish()
    data = whole.read_bytes()
    kept = []
    for cut in [*sorted(random.Random(7).sample(range(len(data)), 10)), len(data) - 1]:
        torn = tmp_path / f"torn-{cut}.mcap"
        torn.write_bytes(data[:cut])
        count = recording.recover(torn)
        assert read(torn) == (count, count)
        with torn.open("rb") as f:
            ts = [json.loads(m.data)["t"] for _s, _c, m in make_reader(f).iter_messages()]
        assert ts == [float(k) for k in range(count)]  # a prefix, in order
        kept.append(count)
    assert kept == sorted(kept) and kept[-1] == 1500  # more file, more messages; a torn summary loses none


def test_log_times_are_the_bus_clock_and_the_file_passes_the_doctor(bus, tmp_path):
    recorder = recorder_of(bus)
    recorder.start(tmp_path / "m.mcap")
    for k in range(20):  # as the simulator says an instant: navigation, then the clock
        t = 100.0 + 0.1 * k
        bus.publish(keys.nav(V), NAV.model_copy(update={"t": t}))
        bus.publish(keys.CLOCK, Clock(t=t, time_scale=1.0, running=True))
    wait_for(lambda: recorder.messages == 40, what="40 recorded messages")
    recorder.stop()
    diagnosis = diagnose(tmp_path / "m.mcap")
    assert diagnosis.errors == [] and diagnosis.warnings == []
    with (tmp_path / "m.mcap").open("rb") as f:
        navs = [
            (m.log_time, json.loads(m.data)["t"])
            for _s, c, m in make_reader(f).iter_messages()
            if c.topic == keys.nav(V)
        ]
    assert [log_time for log_time, _t in navs] == [round(t * 1e9) for _log_time, t in navs]  # sim time, not wall time


def test_a_clock_that_goes_back_continues_the_file_with_an_offset():
    clock = RecordingClock()
    heard = [("clock", 500.0), ("nav", 498.5), ("clock", 500.1), ("nav", 498.6)]  # navigation late, in order
    assert [clock.heard(source, t) for source, t in heard] == [False] * 4
    assert clock.now == 500.1 and clock.log_time == 500_100_000_000
    assert clock.heard("clock", 0.0)  # the simulator restarted
    assert clock.offset == pytest.approx(500.1) and clock.now == pytest.approx(500.1)
    assert not clock.heard("nav", 0.0)  # its navigation too: the same restart
    clock.heard("clock", 2.0)
    assert clock.now == pytest.approx(502.1) and clock.stamp(1.0) == {"sec": 501, "nsec": 100_000_000}
    clock.begin_file()  # a new file is on bus time again
    assert (clock.offset, clock.now) == (0.0, pytest.approx(2.0))


def test_a_restarted_simulator_is_in_the_recording_log_and_its_times_go_on(bus, tmp_path):
    recorder = recorder_of(bus)
    recorder.start(tmp_path / "m.mcap")
    times = [500.0 + 0.1 * k for k in range(10)] + [0.1 * k for k in range(10)]
    for t in times:
        bus.publish(keys.CLOCK, Clock(t=t, time_scale=1.0, running=True))
    wait_for(lambda: recorder.messages == 20, what="20 recorded messages")
    recorder.stop()
    path = tmp_path / "m.mcap"
    assert not diagnose(path)
    with path.open("rb") as f:
        log_times = [m.log_time / 1e9 for _s, c, m in make_reader(f).iter_messages() if c.topic == keys.CLOCK]
    np.testing.assert_allclose(log_times, [*times[:10], *(times[9] + t for t in times[10:])])
    (entry,) = [m for _t, m in foxglove_messages(path)["foxglove.Log"] if m["name"] == "recorder"]
    assert entry["level"] == 3 and entry["message"] == (
        "The bus clock went back from 500.9 s to 0.0 s (a restarted simulator): from here this recording's"
        " time is bus time plus 500.9 s."
    )


def test_foxglove_channels_show_the_crossing_and_validate_against_foxglove_schemas(bus, tmp_path):
    recorder = recorder_of(bus)
    recorder.start(tmp_path / "m.mcap")
    path = [(0.0, 0.0), (-30.0, -40.0)]  # NED m
    for k in range(30):
        t = 10.0 + 0.1 * k
        north, east = np.interp(k, [0, 29], [path[0][0], path[1][0]]), np.interp(k, [0, 29], [path[0][1], path[1][1]])
        bus.publish(keys.nav(V), Nav(t=t, north=north, east=east, psi=math.pi / 2, u=1.0, v=0.0, r=0.0))
    target = TargetState(
        id="ship", mmsi=257000001, north=50.0, east=-60.0, course=0.0, speed=2.0, length=20.0, beam=6.0
    )
    bus.publish(keys.TRAFFIC, Traffic(t=12.0, targets=(target,)))
    bus.publish(keys.event(V), Event(t=12.5, level="warning", source="runner", message="Something to see."))
    bus.publish(keys.mission(V), MissionState(t=12.5, id="m1", kind="crossing", state="Transit1", active_states=()))
    wait_for(lambda: recorder.messages == 33, what="33 recorded messages")
    s = np.linspace(0.0, 1.0, 200)[:, None]
    eta = np.column_stack([s * np.array([-30.0, -40.0]), np.full(200, -2.2)])
    plan = Trajectory(
        t=s[:, 0] * 50.0, eta=eta, nu=np.zeros((200, 3)), nu_dot=np.zeros((200, 3)), tau=np.zeros((200, 3))
    )
    convex = convex_set(np.array([-30.0, -40.0]), HARBOUR.edges, k=8)
    recorder.show_mission(V, 12.9, plan, convex)
    recorder.show_mission(V, 12.9, plan, convex)  # the same again: nothing new to show
    recorder.show_mission(V, 12.9, plan, None)  # the convex set is no longer in use
    recorder.stop()
    file = tmp_path / "m.mcap"

    diagnosis = diagnose(file)
    assert diagnosis.errors == [] and diagnosis.warnings == []
    assert schema_errors(file) == []
    found = foxglove_messages(file)
    assert {
        "foxglove.LocationFix",
        "foxglove.FrameTransform",
        "foxglove.SceneUpdate",
        "foxglove.GeoJSON",
        "foxglove.Log",
    } <= set(found)
    # a fix every LOCATION_PERIOD_S of bus time from the first, where navigation puts the vessel
    fixes = [m for _t, m in found["foxglove.LocationFix"]]
    expected = np.arange(10.0, 12.95, foxglove.LOCATION_PERIOD_S)
    assert [f["timestamp"]["sec"] + f["timestamp"]["nsec"] / 1e9 for f in fixes] == pytest.approx(expected)
    assert (fixes[0]["latitude"], fixes[0]["longitude"]) == pytest.approx((HARBOUR.origin.lat, HARBOUR.origin.lon))
    lat, lon = ned_to_wgs84(-30.0, -40.0, HARBOUR.origin)
    last = dict(found["foxglove.FrameTransform"])[max(t for t, _m in found["foxglove.FrameTransform"])]
    assert (last["translation"]["x"], last["translation"]["y"]) == pytest.approx((-40.0, -30.0))  # ENU
    assert fixes[0]["heading"] == pytest.approx(math.pi / 2) and fixes[0]["velocity"]["x"] == pytest.approx(1.0)
    # one scene topic per kind of entity; the hull once, the convex set shown then deleted
    with file.open("rb") as f:
        scenes = [
            (c.topic, json.loads(m.data))
            for s_, c, m in make_reader(f).iter_messages()
            if s_ and s_.name == "foxglove.SceneUpdate"
        ]
    topics = [topic for topic, _m in scenes]
    assert topics.count(f"foxglove/{V}/hull") == 1 and topics.count(f"foxglove/{V}/plan") == 1
    assert topics.count(f"foxglove/{V}/convex_set") == 2 and topics.count("foxglove/harbour") == 1
    convex_updates = [m for topic, m in scenes if topic == f"foxglove/{V}/convex_set"]
    assert convex_updates[0]["entities"][0]["lines"][0]["type"] == foxglove.LINE_LOOP
    assert convex_updates[1]["deletions"] == [
        {"timestamp": {"sec": 12, "nsec": 900_000_000}, "type": 0, "id": "convex_set"}
    ]
    (harbour,) = [m for topic, m in scenes if topic == "foxglove/harbour"]
    assert harbour["entities"][0]["triangles"] and len(harbour["entities"][0]["texts"]) == len(HARBOUR.berths)
    geojson = {m["geojson"] for _t, m in found["foxglove.GeoJSON"]}
    assert json.dumps(HARBOUR.source) in geojson
    plans = [json.loads(g) for g in geojson if "plan" in g]
    end = plans[0]["features"][0]["geometry"]["coordinates"][-1]
    assert end == pytest.approx([float(lon), float(lat)])
    logs = {m["name"]: (m["level"], m["message"]) for _t, m in found["foxglove.Log"]}
    assert logs[f"{V}/runner"] == (3, "Something to see.") and logs[f"{V}/mission"] == (
        2,
        "Mission m1 (crossing): Transit1",
    )
