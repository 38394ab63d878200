"""Energy-optimised transit planner: hybrid A* warm start, convex corridor, collocation OCP (Paper F).

    plan_transit(problem, *, deadline_s, on_progress, pipeline) -> PlanResult    planners.transit.planner
    TransitProblem(harbour, start, goal, wind_ne, clearance_m)                   planners.transit.problem
    map_clearance(harbour) -> r_c                                                the map's, or Paper F's 10 m
    Pipeline.PAPER_F | COLD | PAPER_C                                            the baselines, same code path

Modules, one job each: config (every parameter), primitives (Paper F Table 1 OCPs, cached in data/),
cost (eqs. 12, 14-16), clearance (r_c raster), heuristics (§III-E), search (Algorithm 1), warm_start,
corridor (§IV-A), transcription (collocation / RK4 shooting), model (planning dynamics), ocp (eq. 20),
paper_c (the Paper C guess), plot (PNG), __main__ (CLI).
"""

from planners.transit.planner import Pipeline, plan_transit
from planners.transit.problem import TransitProblem, check_poses, map_clearance

__all__ = ["Pipeline", "TransitProblem", "check_poses", "map_clearance", "plan_transit"]
