"""The navigation observer on the simulator's sensor models: it follows the true state at the
sensors' noise, rejects a GNSS jump and coasts on the IMU, accepts an offset that persists after
ACCEPT_AFTER_S, coasts through a lost fix and gives up, and starts afresh, when nothing is left."""

from __future__ import annotations

import math
import re

import numpy as np
import pytest

from bus.messages import GnssFix, ImuSample
from navigation.config import ACCEPT_AFTER_S, VALID_POSITION_STD_M
from sim.config import IDEAL_SENSORS
from tests.navigation.sailing import sail

d = math.radians


def jump(start_t: float, duration_s: float, north_m: float = 3.0, east_m: float = 0.0):
    def tamper(t: float, fix: GnssFix, sample: ImuSample):
        if start_t <= t + 1e-9 < start_t + duration_s:
            fix = fix.model_copy(update={"north": fix.north + north_m, "east": fix.east + east_m})
        return fix, sample

    return tamper


def test_with_default_noise_the_estimate_is_within_the_sensors_noise_and_the_speed_has_no_spikes():
    run = sail(120.0)
    position, heading, speed = run.position_error(), run.heading_error(), run.speed_error()
    raw = np.array([math.hypot(f.north - x.north, f.east - x.east) for f, x in zip(run.fixes, run.truths, strict=True)])
    print(
        f"position rms {np.sqrt(np.mean(position**2)):.4f} m (raw GNSS {np.sqrt(np.mean(raw**2)):.4f} m), "
        f"heading max {math.degrees(heading.max()):.3f} deg, speed error max {speed.max():.3f} m/s"
    )
    assert np.sqrt(np.mean(position**2)) < np.sqrt(np.mean(raw**2))  # better than the fixes themselves
    assert position.max() < 0.05 and math.degrees(heading.max()) < 0.2
    # Differencing 2 cm fixes at 10 Hz would be 0.28 m/s of noise on the velocity.
    assert speed.max() < 0.06
    assert all(n is not None and n.valid for n in run.navs)
    assert run.messages() == ["Navigation started."]


def test_with_ideal_sensors_the_estimate_is_the_true_state():
    run = sail(60.0, sensors=IDEAL_SENSORS)
    assert run.position_error().max() < 1e-3 and run.heading_error().max() < 1e-6
    assert run.speed_error().max() < 1e-3


def test_a_gnss_jump_is_rejected_announced_and_coasted_through():
    run = sail(60.0, tamper=jump(30.0, 5.0))
    print(f"position error max {run.position_error().max():.3f} m, speed {run.speed_error()[20:].max():.3f} m/s")
    # 5 s on the IMU alone drifts centimetres (its noise), not the jump's 3 m.
    assert run.position_error().max() < 0.15 and run.speed_error()[20:].max() < 0.05
    during = [n for t, n in zip(run.t, run.navs, strict=True) if 30.0 <= t < 35.0]
    assert all(n is not None and n.quality is not None and n.quality.position_aiding == "rejected" for n in during)
    assert all(n.valid for n in during if n is not None)
    assert run.messages("warning") == ["GNSS position jumped 3.0 m from the estimate: rejected, coasting on the IMU."]
    assert run.messages("info")[-1] == "GNSS position agrees with the estimate again after 5.0 s."
    announced = next(t for t, (_lvl, text) in run.said if "jumped" in text)
    assert announced == pytest.approx(30.2)  # the third rejected fix


def test_a_single_wild_fix_is_skipped_without_an_event():
    run = sail(40.0, tamper=jump(20.0, 0.1, north_m=-2.0, east_m=2.0))
    assert run.position_error().max() < 0.05 and run.messages() == ["Navigation started."]


def test_an_offset_that_persists_is_accepted_after_the_stated_time():
    run = sail(50.0, tamper=jump(20.0, 1000.0, north_m=0.0, east_m=-3.0))
    accepted = [(t, text) for t, (level, text) in run.said if level == "warning" and "accepted" in text]
    assert len(accepted) == 1 and accepted[0][0] == pytest.approx(20.0 + ACCEPT_AFTER_S)
    # The offset it names is the GNSS's from the estimate, which has coasted 10 s by then.
    assert re.fullmatch(
        r"GNSS position stayed 3\.\d m off for 10 s: accepted, the estimate moves to it\.", accepted[0][1]
    )
    before = [e for t, e in zip(run.t, run.position_error(), strict=True) if t < 20.0 + ACCEPT_AFTER_S]
    after = [e for t, e in zip(run.t, run.position_error(), strict=True) if t >= 20.0 + ACCEPT_AFTER_S]
    print(f"coasting error max {max(before):.3f} m")
    assert max(before) < 0.5 and min(after) == pytest.approx(3.0, abs=0.1)  # it now follows the GNSS
    assert run.speed_error()[20:].max() < 0.05  # the step is in the position, not the velocity


def test_a_heading_jump_is_rejected_too():
    def tamper(t, fix, sample):
        return (fix.model_copy(update={"psi": fix.psi + d(10.0)}) if 20.0 <= t < 23.0 else fix), sample

    run = sail(40.0, tamper=tamper)
    assert math.degrees(run.heading_error().max()) < 0.3
    assert "GNSS heading jumped 10.0 deg from the estimate: rejected, coasting on the gyro." in run.messages("warning")


def test_a_lost_fix_is_coasted_through_on_the_imu_until_the_estimate_is_too_uncertain():
    def tamper(t, fix, sample):
        lost = t >= 20.0
        return fix.model_copy(update={"position_valid": not lost, "heading_valid": not lost}), sample

    run = sail(100.0, tamper=tamper)
    at_10_s = next(n for t, n in zip(run.t, run.navs, strict=True) if t >= 30.0)
    assert at_10_s is not None and at_10_s.valid and at_10_s.quality is not None
    assert at_10_s.quality.position_aiding == "lost" and at_10_s.quality.heading_aiding == "lost"
    assert math.hypot(at_10_s.north - run.truths[300].north, at_10_s.east - run.truths[300].east) < 0.5
    invalid = next(t for t, n in zip(run.t, run.navs, strict=True) if n is not None and not n.valid)
    print(f"coasted {invalid - 20.0:.1f} s on the IMU before the deviation passed {VALID_POSITION_STD_M} m")
    assert 15.0 < invalid - 20.0 < 60.0
    assert run.messages("warning")[:2] == [
        "GNSS heading lost: coasting on the gyro.",
        "GNSS position lost: coasting on the IMU.",
    ]


def test_with_no_valid_sensor_there_is_no_navigation_at_once_and_it_starts_afresh_after():
    def tamper(t, fix, sample):
        if 20.0 <= t < 24.0:
            return (
                fix.model_copy(update={"position_valid": False, "heading_valid": False}),
                sample.model_copy(update={"valid": False}),
            )
        return fix, sample

    run = sail(40.0, tamper=tamper)
    valid = {round(t, 1): n is not None and n.valid for t, n in zip(run.t, run.navs, strict=True)}
    assert valid[19.9] and not valid[20.0] and not valid[23.9] and valid[24.0]
    assert "Navigation started again from a GNSS fix." in run.messages("info")
    # It takes the fix whole (its 2 cm noise) and finds the velocity again within a second and a half.
    after = [(t, n, x) for t, n, x in zip(run.t, run.navs, run.truths, strict=True) if t >= 24.0]
    assert max(math.hypot(n.north - x.north, n.east - x.east) for _t, n, x in after) < 0.1
    assert max(math.hypot(n.u - x.u, n.v - x.v) for t, n, x in after if t >= 25.5) < 0.05
