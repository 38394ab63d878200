"""Recordings hold the bus traffic between start and stop, with schemas, readable as MCAP."""

from __future__ import annotations

import json

from mcap.reader import make_reader

from backend.recording import Recorder
from bus import keys
from bus.messages import Event, Nav
from tests.utils.waiting import wait_for

NAV = Nav(t=1.0, north=1.0, east=2.0, psi=0.0, u=0.5, v=0.0, r=0.0)


def test_recording_holds_what_was_said_until_stop(bus, tmp_path):
    recorder = Recorder(bus)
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
    topics = [channel.topic for _schema, channel, _message in messages]
    assert topics.count("ferry/v/nav") == 10 and topics.count("ferry/v/event") == 1 and len(topics) == 12
    schemas = {s.name: json.loads(s.data) for s in summary.schemas.values()}
    assert set(schemas) == {"Nav", "Event", "Unknown"}
    assert schemas["Nav"]["properties"]["north"]["description"] == "m, NED"
    navs = [json.loads(m.data) for _s, c, m in messages if c.topic == "ferry/v/nav"]
    assert [n["t"] for n in navs] == [float(k) for k in range(10)]
