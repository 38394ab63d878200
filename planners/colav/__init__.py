"""COLREGs-compliant collision avoidance with moving vessels: Paper D's hybrid architecture below the
transit planner (Eriksen, Bitar, Breivik & Lekkas 2020), scaled to milliAmpere.

    ColavPlanner(cfg).step(now, own_eta, own_nu, nominal, targets) -> ColavResult    planners.colav.planner
    TargetTrack, Situation, TargetSituation, Encounter, ColavResult                   planners.colav.types
    ColavConfig and every parameter, cited or marked as a choice                      planners.colav.config

Modules, one job each: situation (CPA, t_crit, sectors, state machine), costs (the paper's potentials
and penalties), mid_ocp (the NLP, built once), midlevel (one MPC iteration with homotopy and warm
start), short_term (the finite-candidate search), reference (relative tracking, kinematic trajectories),
evaluation (the COLREGs compliance checks of a run).
"""

from planners.colav.config import ColavConfig
from planners.colav.planner import ColavPlanner
from planners.colav.types import ColavResult, Encounter, Situation, TargetSituation, TargetTrack

__all__ = ["ColavConfig", "ColavPlanner", "ColavResult", "Encounter", "Situation", "TargetSituation", "TargetTrack"]
