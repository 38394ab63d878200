"""Paper H's crossing with its GNSS jumps (its Fig. 7: velocity spikes at about 170 s and 660 s from
naive differencing), as issue 18's must-show and bench.navigation run it."""

from __future__ import annotations

import math

from bus.messages import AddFault, SimRequest
from sim.wind import WindSettings
from tests.utils.harness import Harness, V

GUSTY_3 = WindSettings(speed=3.0, from_angle=math.radians(45.0), gust_std=0.5)
"""The crossing tests' 3 m/s from 45 deg, with gusts: 0.5 m/s deviation (a sixth of the mean)."""
JUMPS = [(170.0, {"north_m": 3.0, "east_m": 0.0}), (660.0, {"north_m": 0.0, "east_m": -3.0})]
"""(s into the crossing, the jump's offset): 3 m each, one north, one west."""
JUMP_S = 5.0
"""Choice: each jump lasts 5 s, then the fix is right again: Paper H's spikes were brief, and 5 s of
coasting is a real test of the model while staying below the 10 s after which an offset is accepted
(navigation.config.ACCEPT_AFTER_S)."""


def inject_jumps(harness: Harness, started_t: float) -> list[float]:
    """Schedule the jumps in the simulator (gnss_jump faults); returns their sim times."""
    jump_t = [started_t + after_s for after_s, _ in JUMPS]
    for t, (_, offset) in zip(jump_t, JUMPS, strict=True):
        request = AddFault(vessel=V, kind="gnss_jump", params=offset, start_t=t, duration_s=JUMP_S)
        assert harness.sim.submit(SimRequest(request=request)).ok
    return jump_t
