"""Issue 21: an encounter still running when the leg's nominal has ended at rest ends in a stop, then a
move to the leg's end pose and a hold there, not in circles. With the mid-level's old least speed,
0.5 m/s, the vessel kept going along the canal's bank at 0.5 m/s, 62 m and 35 m from the end pose
after 150 s, having turned 60 and 96 deg since the leg's end."""

from __future__ import annotations

import numpy as np
import pytest

from planners.colav import ColavConfig, Situation
from planners.colav.config import LAND_MARGIN_M
from tests.utils.colav import LEG_ENDS, run
from tests.utils.colreg_checks import evaluate

AT_REST = 0.1  # m/s
NO_CIRCLE = np.radians(90.0)
"""rad: the most the heading may turn, all told, once the leg has ended (a circle is 2 pi)."""


@pytest.mark.parametrize("scenario", LEG_ENDS, ids=[s.name for s in LEG_ENDS])
def test_an_encounter_at_a_legs_end_ends_in_a_stop(scenario):
    cfg = ColavConfig()
    result = run(scenario, cfg)
    nominal = scenario.nominal()
    ended = float(nominal.t[np.argmax(nominal.nu[:, 0] <= 0.0)])  # when the nominal comes to rest at its end
    after = result.t >= ended
    states = [s[int(np.argmax(after))] for s in result.situations.values()]
    assert any(s is not Situation.SAFE for s in states), f"the encounter was over by the leg's end: {states}"
    turned = np.sum(np.abs(np.diff(np.unwrap(result.eta[after, 2]))))
    print(f"turned {np.degrees(turned):.0f} deg after the leg's end; land clearance {result.land_clearance_m:.1f} m")
    assert turned < NO_CIRCLE
    speed = np.hypot(result.nu[-1, 0], result.nu[-1, 1])
    goal = nominal.eta[-1, :2]
    assert speed < AT_REST and np.hypot(*(result.eta[-1, :2] - goal)) < 2.0
    # it may stop short of the target's track and let it pass ahead, which the evaluator's crossing
    # checks do not expect; what must hold is the distance to the target and to land
    assert evaluate(result, cfg).min_distance > cfg.safety_radius_m
    assert result.land_clearance_m > LAND_MARGIN_M
