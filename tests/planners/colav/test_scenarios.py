"""Issue 10's parametric scenario suite in closed loop (ColavPlanner over the DP controller, allocation
and the simulator plant at 10 Hz; targets from sim.traffic that never give way unless scripted to),
judged by the COLREGs evaluator. Pictures in /tmp/colav_<index in SUITE>.png."""

from __future__ import annotations

from dataclasses import replace

import numpy as np
import pytest

from planners.colav import ColavConfig, Situation
from planners.colav.config import ShortTermConfig
from tests.utils.colav import SUITE, run
from tests.utils.colreg_checks import evaluate, judged

HO, GW, SO, OT, OTN, EM = (
    Situation.HEAD_ON,
    Situation.GIVE_WAY,
    Situation.STAND_ON,
    Situation.OVERTAKING,
    Situation.OVERTAKEN,
    Situation.EMERGENCY,
)
EXPECTED = {
    "head-on": {"ho": [HO]},
    "head-on, target 3 m to port": {"ho": [HO]},
    "crossing from starboard (give way)": {"gw": [GW]},
    "crossing from fine on the starboard bow (give way)": {"gw": [GW]},
    "crossing from port (stand on)": {"so": [SO, EM]},  # it does not give way: Rule 17's emergency
    "overtaking": {"ot": [OT]},
    "being overtaken": {"otn": [OTN, EM]},
    "Imazu-style head-on + crossing from starboard": {"ho": [HO], "gw": [GW]},
    "Imazu-style head-on + give way + stand on (Paper D S2)": {"ho": [HO], "gw": [GW], "so": [SO]},
}
CHECKS = {
    "head-on": {"no collision", "turns to starboard", "passes port to port", "readily observable"},
    "head-on, target 3 m to port": {"no collision", "turns to starboard", "passes port to port", "readily observable"},
    "crossing from starboard (give way)": {"no collision", "turns to starboard", "passes astern", "readily observable"},
    "crossing from fine on the starboard bow (give way)": {
        "no collision",
        "turns to starboard",
        "passes astern",
        "readily observable",
    },
    "crossing from port (stand on)": {"no collision", "stands on", "no port turn (Rule 17(c))", "readily observable"},
    "overtaking": {"no collision", "keeps clear"},
    "being overtaken": {"no collision", "stands on", "readily observable"},
}


@pytest.mark.parametrize("scenario", SUITE, ids=[s.name for s in SUITE])
def test_scenario_is_collision_free_and_colregs_compliant(scenario):
    cfg = ColavConfig()
    result, evaluation = judged(scenario, f"/tmp/colav_{SUITE.index(scenario)}.png", cfg)
    print(f"time lost {evaluation.time_lost_s:.1f} s; mid-level CPU p50 {np.median(result.mid_cpu_s):.3f} s")
    detected = {tid: [s for s in roles if s is not Situation.SAFE] for tid, roles in evaluation.roles.items()}
    assert detected == EXPECTED[scenario.name]
    assert evaluation.min_distance > cfg.safety_radius_m
    assert CHECKS.get(scenario.name, set()) <= {v.check for v in evaluation.verdicts}
    assert evaluation.passed, evaluation.failures()
    assert all(np.isfinite(result.mid_solve_s)) and len(result.mid_solve_s) >= scenario.duration_s / 15.0


def test_the_evaluator_flags_a_port_turn_in_the_stand_on_emergency():
    """Rule 17(c) with the short-term layer's prohibition switched off: it then turns to port behind
    the target (as Paper D's S2 did), which the evaluator must catch."""
    cfg = ColavConfig(short=replace(ShortTermConfig(), w_rule_17c=0.0))
    scenario = next(s for s in SUITE if s.name == "crossing from port (stand on)")
    verdict = next(v for v in evaluate(run(scenario, cfg), cfg).verdicts if v.check == "no port turn (Rule 17(c))")
    assert not verdict.passed, verdict
