"""Vessel-side alarm reports (bus/alarms.py): numbered as events are, and an active report without
its severity or text refused at decoding."""

from __future__ import annotations

import pytest
from pydantic import ValidationError

from bus.alarms import AlarmLog
from bus.catalog import message_type
from bus.messages import AlarmReport
from bus.session import Bus
from tests.utils.network import loopback_endpoint, peer_config


def test_reports_are_numbered_by_boot_and_seq_on_the_vessels_alarm_key():
    with Bus(peer_config(listen=loopback_endpoint())) as bus:
        log = AlarmLog(bus, "v", "control")
        raised = log.raise_(1.0, "azimuth/fore", "alarm", "The fore azimuth is stuck.")
        rectified = log.rectify(2.0, "azimuth/fore")
    assert (raised.boot, raised.seq, raised.active, raised.severity) == (log.boot, 0, True, "alarm")
    assert (rectified.seq, rectified.active, rectified.severity, rectified.text) == (1, False, None, "")
    assert message_type("ferry/v/alarms") is AlarmReport


@pytest.mark.parametrize(
    "fields, error",
    [
        ({"active": True, "text": "No severity."}, "an active alarm report needs a severity and a text"),
        ({"active": True, "severity": "alarm"}, "an active alarm report needs a severity and a text"),
        ({"active": True, "severity": "fatal", "text": "A."}, "Input should be 'alarm', 'warning' or 'caution'"),
        ({"active": False, "key": "has space"}, "String should match pattern"),
    ],
)
def test_a_malformed_report_is_refused_whole(fields, error):
    report = {"t": 0.0, "source": "control", "key": "k", "boot": "b", "seq": 0, **fields}
    with pytest.raises(ValidationError, match=error):
        AlarmReport.model_validate(report)
