"""Paper D §4.2: CPA, t_crit, sectors and the state machine's hysteresis (reference §5.4's vectors)."""

from __future__ import annotations

import math
from dataclasses import replace

import numpy as np
import pytest

from planners.colav.config import ClassifierConfig
from planners.colav.situation import SituationTracker, encounter, geometry, next_situation
from planners.colav.types import Encounter, Situation, TargetTrack

CFG = ClassifierConfig()
OWN_P, OWN_V = np.zeros(2), np.array([8.0, 0.0])  # reference §5.4: ownship at the origin, 8 m/s north


@pytest.mark.parametrize(
    "p_o, v_o, t_cpa, d_cpa, t_crit",
    [
        ([3000, 100], [-5, 0], 230.769, 100.0, (217.446, 209.012, 193.085)),  # head-on, 100 m offset
        ([1500, 1500], [0, -8], 187.5, 0.0, (169.822, 160.983, 143.306)),  # crossing from starboard
        ([800, 150], [4, 0], 200.0, 150.0, (166.928, 135.048, 80.758)),  # overtaking a slower vessel
        ([-500, 0], [-8, 0], -31.25, 0.0, (-43.75, -50.0, -62.5)),  # receding
        ([1500, 300], [5, 0], 500.0, 300.0, (math.inf, 500.0, 366.667)),  # parallel, slow closing
    ],
)
def test_cpa_and_critical_time_match_the_reference_vectors(p_o, v_o, t_cpa, d_cpa, t_crit):
    for d_crit, expected in zip((200.0, 300.0, 500.0), t_crit, strict=True):
        e = encounter(OWN_P, OWN_V, p_o, v_o, replace(CFG, d_crit=d_crit))
        assert e.t_cpa == pytest.approx(t_cpa, abs=1e-3)  # positive while closing: eq. (9)'s minus sign
        assert e.d_cpa == pytest.approx(d_cpa, abs=1e-3)
        assert e.t_crit == pytest.approx(expected, abs=1e-3)


def test_equal_velocities_give_no_cpa_time_and_no_critical_time():
    e = encounter(OWN_P, OWN_V, [300.0, 40.0], OWN_V, CFG)
    assert (e.t_cpa, e.t_crit) == (0.0, math.inf)
    assert e.d_cpa == pytest.approx(math.hypot(300.0, 40.0))


@pytest.mark.parametrize(
    "target, expected",
    [
        (TargetTrack("ho", 100.0, 5.0, math.pi, 1.5), Situation.HEAD_ON),
        (TargetTrack("gw", 50.0, 50.0, -math.pi / 2, 1.5), Situation.GIVE_WAY),
        (TargetTrack("so", 50.0, -50.0, math.pi / 2, 1.5), Situation.STAND_ON),
        (TargetTrack("ot", 40.0, 2.0, 0.0, 0.5), Situation.OVERTAKING),
        (TargetTrack("otn", -40.0, 2.0, 0.0, 2.5), Situation.OVERTAKEN),
        (TargetTrack("away", -40.0, 30.0, math.pi, 1.5), Situation.SAFE),
    ],
)
def test_the_sectors_pick_the_canonical_situations(target, expected):
    p, v = np.zeros(2), np.array([1.5, 0.0])
    e = encounter(p, v, target.position, target.velocity, CFG)
    assert geometry(p, 0.0, target, e.t_cpa, CFG) is expected


def _at(d_cpa: float, t_cpa: float, t_crit: float = math.inf) -> Encounter:
    return Encounter(t_cpa, d_cpa, t_crit)


def test_entry_needs_a_close_and_imminent_cpa_and_exit_has_hysteresis():
    lo, hi = CFG.t_cpa_enter
    close, soon = 0.5 * CFG.d_cpa_enter, 0.5 * (lo + hi)
    between = 0.5 * (CFG.d_cpa_enter + CFG.d_cpa_exit)
    assert next_situation(Situation.SAFE, Situation.HEAD_ON, _at(close, soon), CFG) is Situation.HEAD_ON
    assert next_situation(Situation.SAFE, Situation.HEAD_ON, _at(between, soon), CFG) is Situation.SAFE
    assert next_situation(Situation.HEAD_ON, Situation.HEAD_ON, _at(between, soon), CFG) is Situation.HEAD_ON
    late = 0.5 * (CFG.t_cpa_enter[1] + CFG.t_cpa_exit[1])  # reference: 280 s of [0, 270] and [-20, 290]
    assert next_situation(Situation.SAFE, Situation.GIVE_WAY, _at(close, late), CFG) is Situation.SAFE
    assert next_situation(Situation.GIVE_WAY, Situation.GIVE_WAY, _at(close, late), CFG) is Situation.GIVE_WAY
    passed = 0.5 * CFG.t_cpa_exit[0]  # reference: -10 s keeps the state, -25 s leaves it
    assert next_situation(Situation.GIVE_WAY, Situation.SAFE, _at(close, passed), CFG) is Situation.GIVE_WAY
    assert (
        next_situation(Situation.GIVE_WAY, Situation.SAFE, _at(close, 1.25 * CFG.t_cpa_exit[0]), CFG) is Situation.SAFE
    )
    assert next_situation(Situation.GIVE_WAY, Situation.SAFE, _at(CFG.d_cpa_exit, soon), CFG) is Situation.SAFE


def test_emergency_enters_from_safe_in_a_crossing_or_head_on_geometry_and_otherwise_when_dangerous():
    em_enter, em_exit = CFG.t_crit_em_enter, CFG.t_crit_em_exit
    critical = _at(0.0, 2 * em_exit, 0.95 * em_enter)
    wide = _at(1.5 * CFG.d_em, 2 * em_exit, 0.95 * em_enter)  # the range falls to d_crit, the CPA outside d_em
    assert next_situation(Situation.SAFE, Situation.GIVE_WAY, wide, CFG) is Situation.EMERGENCY  # Paper D's SF -> EM
    assert next_situation(Situation.SAFE, Situation.HEAD_ON, wide, CFG) is Situation.EMERGENCY
    assert next_situation(Situation.SAFE, Situation.OVERTAKING, wide, CFG) is Situation.OVERTAKING
    assert next_situation(Situation.SAFE, Situation.OVERTAKING, critical, CFG) is Situation.EMERGENCY
    assert next_situation(Situation.SAFE, Situation.SAFE, critical, CFG) is Situation.SAFE  # receding or parallel
    held = _at(0.0, 2 * em_exit, 0.5 * (em_enter + em_exit))
    assert next_situation(Situation.EMERGENCY, Situation.GIVE_WAY, held, CFG) is Situation.EMERGENCY
    assert (
        next_situation(Situation.EMERGENCY, Situation.GIVE_WAY, _at(0.0, 2 * em_exit, em_exit), CFG) is Situation.SAFE
    )
    assert next_situation(Situation.EMERGENCY, Situation.GIVE_WAY, _at(0.0, 0.0, 0.0), CFG) is Situation.SAFE


@pytest.mark.parametrize("duty", [Situation.HEAD_ON, Situation.GIVE_WAY, Situation.OVERTAKING])
def test_a_duty_whose_cpa_falls_inside_the_emergency_distance_becomes_an_emergency(duty):
    """Issue 21 (Paper D's future work 2): HO, GW and OT turn into EM directly when the target comes
    too close whatever the ownship does; a duty whose manoeuvre passes wider than d_em stays its own."""
    critical = _at(0.5 * CFG.d_em, 10.0, 0.95 * CFG.t_crit_em_enter)
    assert next_situation(duty, Situation.SAFE, critical, CFG) is Situation.EMERGENCY
    wide = _at(1.5 * CFG.d_em, 10.0, 0.95 * CFG.t_crit_em_enter)
    assert next_situation(duty, Situation.SAFE, wide, CFG) is duty
    not_yet = _at(0.5 * CFG.d_em, 10.0, 2 * CFG.t_crit_em_exit)
    assert next_situation(duty, Situation.SAFE, not_yet, CFG) is duty


@pytest.mark.parametrize("stand_on", [Situation.STAND_ON, Situation.OVERTAKEN])
def test_a_stand_on_target_that_does_not_give_way_becomes_an_emergency(stand_on):
    """The one direct transition added to Fig. 4: Rule 17's second part."""
    critical = _at(0.0, 10.0, 0.95 * CFG.t_crit_em_enter)
    assert next_situation(stand_on, Situation.SAFE, critical, CFG) is Situation.EMERGENCY
    assert next_situation(stand_on, Situation.SAFE, _at(0.0, 10.0, 2 * CFG.t_crit_em_exit), CFG) is stand_on


def test_the_tracker_keeps_each_target_state_and_forgets_the_departed():
    tracker = SituationTracker(CFG)
    eta, nu = np.zeros(3), np.array([1.5, 0.0, 0.0])
    ho = TargetTrack("ho", 100.0, 5.0, math.pi, 1.5)
    (first,) = tracker.update(eta, nu, (ho,))
    assert first.situation is Situation.HEAD_ON and first.distance == pytest.approx(math.hypot(100.0, 5.0))
    turned = replace(
        ho, course=math.pi / 2
    )  # it turns away to its port: the state is kept, the geometry not re-checked
    (second,) = tracker.update(eta, nu, (turned,))
    assert second.situation is Situation.HEAD_ON and second.geometry is not Situation.HEAD_ON
    assert tracker.update(eta, nu, ()) == () and tracker.states == {}
