"""The solvers a server's plans will need, built before its first plan (issue 20: no slow first plan).

    STEPS                      the builds, most needed first: docking, colav, the search's tables, the
                               transit size classes of config.PREBUILT_INTERVAL_CLASSES
    build(harbour, step)       build one of them (a no-op once built: each builder is built_once or cached)

A step is named by a string so that a server can ask a worker process for it. Each is one builder at
a time, seconds of CPU at most (the largest class about 11 s at N = 500), so a plan asked for while
they are built waits for the one under way, not for all of them. Building is cheaper than loading: a
transit class's nlpsol saved with CasADi's serializer took 2.4 s of a 4.1 s build to load (N = 300,
198 MB on disk), and its derivative functions loaded into a new nlpsol 2.9 s (docs/tuning.md), so
nothing is cached across runs.
"""

from __future__ import annotations

from maps import HarbourMap
from planners.colav.config import ColavConfig
from planners.colav.midlevel import shared_ocp as colav_ocp
from planners.docking.config import DockingWeights, Transcription
from planners.docking.mpc import shared_ocp as docking_ocp
from planners.transit.clearance import clearance_raster
from planners.transit.config import COLLOCATION_DEGREE, PREBUILT_INTERVAL_CLASSES
from planners.transit.heuristics import nonholonomic_table
from planners.transit.planner import Pipeline, solvers
from planners.transit.problem import map_clearance
from planners.transit.transcription import Collocation

TRANSIT_TABLES = "transit tables"

STEPS = ("docking", "colav", TRANSIT_TABLES, *(f"transit {n}" for n in PREBUILT_INTERVAL_CLASSES))
"""Docking and colav first: one small solver each, and a crossing's first phase is an undocking."""


def build(harbour: HarbourMap, step: str) -> None:
    """Build the solver (or table) `step` names, for plans in `harbour`, as the planners' defaults use it."""
    if step == "docking":
        docking_ocp(DockingWeights(), Transcription())
    elif step == "colav":
        colav_ocp(ColavConfig().mid, True)  # with land: a transit's ColavPlanner is given the map's water
    elif step == TRANSIT_TABLES:
        clearance_raster(harbour, map_clearance(harbour))
        nonholonomic_table()
    elif step.startswith("transit "):
        solvers(Pipeline.PAPER_F, Collocation(COLLOCATION_DEGREE), int(step.removeprefix("transit ")))
    else:
        raise ValueError(f"No prebuild step '{step}'; the steps are {', '.join(STEPS)}.")
