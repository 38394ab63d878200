"""Issue 21 item 5: the encounter set with one to three targets (tests.utils.colav's ENCOUNTER_SET:
the multi-vessel MULTI in open water, and issue 10's suite with MULTI placed in the harbour maps, land
to one side: Brattøra both ways along its reach and Ravnkloa's canal), in closed loop with the
mid-level's sets of water, judged by the COLREGs evaluator: no distance below the safety radius, no
grounding, the Rule 8 manoeuvres to starboard for head-on and give-way, the stand-on vessel keeping
course and speed until its emergency, and every encounter over by the end, the vessel back on its
plan. Pictures in /tmp/colav_set_<index>.png.

The encounters that fail a verdict today are marked as expected failures, strictly (one that starts
to pass fails the run until its mark is taken off), each with what it does wrong: they are issue 21's
open part, not green."""

from __future__ import annotations

import pytest

from planners.colav import Situation
from tests.utils.colav import ENCOUNTER_SET, MULTI
from tests.utils.colreg_checks import judged

RETURNING = (
    "stands on: it is still turning back to its plan from the give-way manoeuvre when the vessel on "
    "its port side becomes its only duty (Paper D's stand-on weight pulls it back to the nominal)"
)
CANAL = (
    "in Ravnkloa's 100 m canal the room to starboard runs out: it stops by the bank, turns to port "
    "with a vessel on its port side (Rule 17(c)) and is still avoiding at the end"
)
FAILING = {
    "three: head-on and two crossing from port, fine on the bow": RETURNING,
    "three: a slow vessel ahead and two crossing from port": (
        "it turns 10 deg to port with a vessel on its port side (Rule 17(c)), and its manoeuvre for the "
        "second crossing vessel is too small to be readily observable (14 deg, 49 % slower)"
    ),
    "three: from both bows and astern": RETURNING,
    "two slow boats crossing, from starboard and from port": RETURNING,
    "brattora -124 deg: two slow boats crossing, from starboard and from port": RETURNING,
    "brattora 56 deg: two slow boats crossing, from starboard and from port": RETURNING,
    "brattora 56 deg: three: head-on and two crossing from port, fine on the bow": RETURNING,
    "ravnkloa 90 deg: two slow boats crossing, from starboard and from port": CANAL,
    "ravnkloa 90 deg: three: head-on, overtaking a slow vessel, and a slow boat crossing from port": CANAL
    + "; the head-on vessel passes starboard to starboard",
}


def test_the_set_has_one_to_three_targets_in_open_water_and_both_harbours():
    counts = {(s.place.map_id if s.place else "open water", len(s.targets)) for s in ENCOUNTER_SET}
    assert {(where, n) for where in ("open water", "brattora", "ravnkloa") for n in (1, 2, 3)} <= counts
    assert set(MULTI) <= set(ENCOUNTER_SET)
    assert set(FAILING) <= {s.name for s in ENCOUNTER_SET}


@pytest.mark.parametrize(
    "scenario",
    [
        pytest.param(s, marks=pytest.mark.xfail(strict=True, reason=FAILING[s.name]) if s.name in FAILING else ())
        for s in ENCOUNTER_SET
    ],
    ids=[s.name for s in ENCOUNTER_SET],
)
def test_an_encounter_passes_every_verdict(scenario):
    _, evaluation = judged(scenario, f"/tmp/colav_set_{ENCOUNTER_SET.index(scenario)}.png")
    checks = {v.check for v in evaluation.verdicts}
    assert {"no collision", "back on its plan"} <= checks
    assert scenario.place is None or "no grounding" in checks
    acted_on = {tid for tid, roles in evaluation.roles.items() if set(roles) - {Situation.SAFE}}
    assert acted_on, "no target was ever a danger: the scenario tests nothing"
    assert evaluation.passed, evaluation.failures()
