"""The bus delivers valid messages and drops everything else."""

from __future__ import annotations

import threading
import time

import pytest

from bus import keys
from bus.messages import ActuatorCmd, Nav, SimReply, SimRequest, ThrusterCommand
from bus.session import Bus, decode
from tests.utils.network import loopback_endpoint, peer_config
from tests.utils.waiting import wait_for

NAV = Nav(t=1.0, north=2.0, east=3.0, psi=0.1, u=1.0, v=0.0, r=0.0)


def test_key_expressions_carry_the_vessel_id():
    assert keys.nav("milliampere") == "ferry/milliampere/nav"
    assert keys.actuators_cmd("ma2") == "ferry/ma2/actuators/cmd"
    assert keys.vessel_of("ferry/ma2/actuators/state") == "ma2"
    with pytest.raises(ValueError, match="Vessel id"):
        keys.nav("a/b")
    with pytest.raises(ValueError, match="names no vessel"):
        keys.vessel_of(keys.CLOCK)


@pytest.mark.parametrize(
    "payload, complaint",
    [
        (b"{not json", "json"),
        (b'{"t": 1, "north": NaN, "east": 0, "psi": 0, "u": 0, "v": 0, "r": 0}', "finite"),
        (b'{"t": 1, "north": 0, "east": 0, "psi": 0, "u": 0, "v": 0, "r": 0, "extra": 1}', "extra"),
        (b'{"t": "soon", "north": 0, "east": 0, "psi": 0, "u": 0, "v": 0, "r": 0}', "number"),
        (b'{"t": -1, "north": 0, "east": 0, "psi": 0, "u": 0, "v": 0, "r": 0}', "greater"),
    ],
)
def test_decode_refuses_malformed_messages(payload, complaint):
    with pytest.raises(ValueError, match=f"(?i){complaint}"):
        decode(payload, Nav)


def test_commands_refuse_negative_force_and_a_wrong_thruster_count():
    with pytest.raises(ValueError):
        ActuatorCmd(t=0, thrusters=(ThrusterCommand(force=-1, azimuth=0), ThrusterCommand(force=0, azimuth=0)))
    with pytest.raises(ValueError):
        decode(b'{"t": 0, "thrusters": [{"force": 1, "azimuth": 0}]}', ActuatorCmd)


def test_subscriber_gets_valid_messages_and_never_sees_bad_ones(bus):
    received = []
    bus.subscribe(keys.nav("v1"), Nav, lambda key, msg: received.append((key, msg)))
    bus.put(keys.nav("v1"), b"garbage")
    bus.put(keys.nav("v1"), b'{"t": 0, "north": NaN}')
    bus.publish(keys.nav("v1"), NAV)
    wait_for(lambda: received, what="the valid message")
    assert received == [("ferry/v1/nav", NAV)]
    wait_for(lambda: bus.dropped == 2, what="two drops")


def test_two_sessions_on_loopback_exchange_messages():
    endpoint = loopback_endpoint()
    with Bus(peer_config(listen=endpoint)) as a, Bus(peer_config(connect=endpoint)) as b:
        received = []
        a.subscribe(f"{keys.ROOT}/*/nav", Nav, lambda key, msg: received.append(msg))

        def deliver():
            b.publish(keys.nav("v2"), NAV)
            return received

        assert wait_for(deliver, what="a message across sessions")[0] == NAV


def test_a_slow_listener_holds_back_no_other_and_a_latest_one_skips_to_the_newest():
    """Two listeners far slower than their stream: a plain one hears every sample in order once it
    catches up, a subscribe_latest one the newest on each key, and neither holds back another
    subscriber of the same session (zenoh's own bounded queue would have stalled them all)."""
    endpoint = loopback_endpoint()
    with Bus(peer_config(listen=endpoint)) as a, Bus(peer_config(connect=endpoint)) as b:
        plain, latest, every, release = [], [], [], threading.Event()

        def crawling(heard):
            def crawl(key, nav):
                heard.append((keys.vessel_of(key), nav.t))
                release.wait(timeout=10.0)

            return crawl

        a.subscribe(keys.nav("v1"), Nav, crawling(plain))
        a.subscribe_latest(f"{keys.ROOT}/*/nav", Nav, crawling(latest))
        a.subscribe(keys.CLOCK_ACK, Nav, lambda _key, nav: every.append(nav.t))
        wait_for(
            lambda: b.publish(keys.nav("v1"), NAV.model_copy(update={"t": 0.0})) or (plain and latest),
            what="a first sample",
        )
        n = 1000  # far more than zenoh's queue of a subscriber holds
        for k in range(1, n + 1):
            b.publish(keys.nav("v1"), NAV.model_copy(update={"t": float(k)}))
            b.publish(keys.nav("v2"), NAV.model_copy(update={"t": float(k)}))
            b.publish(keys.CLOCK_ACK, NAV.model_copy(update={"t": float(k)}))
        wait_for(lambda: every and every[-1] == n, what="every sample at the other subscriber")
        assert every == [float(k) for k in range(1, n + 1)]
        time.sleep(0.1)
        release.set()
        wait_for(lambda: plain[-1] == ("v1", n), what="the plain listener caught up")
        wait_for(lambda: {("v1", n), ("v2", n)} <= set(latest), what="the newest on each key")
        assert [t for _v, t in plain if t > 0.0] == [float(k) for k in range(1, n + 1)]
        assert len(latest) <= 5  # the first few, then the newest of each key


def test_request_times_out_with_a_sentence_when_nobody_serves(bus):
    with pytest.raises(TimeoutError, match="No reply on ferry/sim/control"):
        bus.request(keys.SIM_CONTROL, SimRequest(request={"op": "clock"}), SimReply, timeout_s=0.3)
