"""Every parameter of the docking planner in one place: the thesis's values, cited, and the values
chosen here, each marked as a choice."""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from planners.nlp import Profile


@dataclass(frozen=True)
class DockingWeights:
    """Stage-cost weights, Paper G eq. (11) and Table 2."""

    q_xy: float = 1.0  # pseudo-Huber position cost, Table 2
    q_psi: float = 20.0  # heading cost, Table 2
    delta_m: float = 10.0  # pseudo-Huber slope and Gaussian width δ, m, Table 2 (Paper E eq. 3)
    Q: tuple[float, float, float] = (0.0, 200.0, 100.0)  # on [u, v, r]², Table 2
    R: tuple[float, float, float, float] = (1.0, 1.0, 1.0, 1.0)  # on the forces / 150 N, Table 2 (see R_FORCE_SCALE_N)
    k_s: float = 1.0e3  # every slack weight, Paper E §3.1


@dataclass(frozen=True)
class Transcription:
    """Direct collocation, Paper G §III-C and Table 2."""

    horizon_s: float = 120.0
    intervals: int = 60
    degree: int = 3  # Legendre collocation polynomials

    @property
    def step_s(self) -> float:
        return self.horizon_s / self.intervals


INERTIA_SCALE = (2.5, 2.5, 5.0)
"""S in the planning model (S M) nu_dot = ..., Paper E eq. (A.10): sluggish, conservative plans."""

SPEED_LIMITS = np.array([1.0, 1.0, math.radians(5.0)])
"""|u|, |v| <= 1 m/s and |r| <= 5 deg/s, Paper E §3.3."""

R_FORCE_SCALE_N = 150.0
"""Choice: R = I (Paper G Table 2) acts on the thruster forces in units of 150 N, a scaling the paper
leaves implicit, because a smaller thrust cost (Paper E's m11, or f_max) lets the plan brake late and
hard at saturated thrust, which the vessel follows late (reversing a thruster takes 5 s at 35 deg/s),
and in closed loop it came into or near the quay; see docs/tuning.md."""

HALF_PLANES = 8
"""K, the convex set's rows kept for the OCP (a fixed NLP size), Paper G Table 2."""

SIGMA = np.eye(2)
"""The expansion ellipse Σ, Paper G Table 2."""

REPLAN_PERIOD_S = 10.0
"""Paper G §V-A and Paper E §4: replan at 0.1 Hz; the loop allows down to MIN_REPLAN_PERIOD_S."""

MIN_REPLAN_PERIOD_S = 1.0
"""Choice (issue 6): the fastest replanning the loop accepts."""

SET_MARGIN_M = 0.45
"""Choice: the OCP keeps the footprint this far inside the convex set (the back-off Paper G §IV-A
allows, its value a gap there), room for the DP controller's tracking error in gusts. It must stay
below a berth's clearance from the quay (0.5 m for every berth in maps/data), or the berth cannot be
reached. Less was too little in closed loop (docs/tuning.md)."""

MAPPED_TOLERANCE_M = 1.0
"""Choice: an obstacle point this close to mapped land is the map's own coast, already an edge."""

POINT_CELL_M = 1.0
"""Choice: unmapped obstacle points are thinned to one per cell of this size before set generation."""

POINT_MARGIN_M = 0.7
"""Choice: half-planes from obstacle points back off this much more than SET_MARGIN_M: a moored boat
swings on its lines and lidar hits are noisy, and when the goal lies beyond such a row the plan waits
pressed against it. (A map edge keeps SET_MARGIN_M, or the berth would be out of reach.)"""

INACTIVE_ROW_B_M = 1.0
"""Choice: a set with fewer than K rows is padded with 0ᵀp <= 1, which no pose can violate."""

SAME_FACE_COS = math.cos(math.radians(10.0))
"""Choice: a row of a new set whose normal lies within 10 deg of a row of the previous set is taken for
the same face and keeps that row's place, so that a warm start's multipliers stay with their face."""

GOAL_TOLERANCE = (0.1, math.radians(1.0))
"""Choice: a plan whose end lies within 0.1 m and 1 deg of the goal reaches it (EXACT); else APPROXIMATE."""

SLACK_TOLERANCE = 1e-3
"""Choice: slack beyond this (m or fraction of a limit) on a planned node means a constraint is bent."""

SOLVER_TIME_LIMIT_S = 5.0
"""Choice: Ipopt gives up after this much CPU time (TIMEOUT), so an impossible query never hangs."""

MAX_ITERATIONS = 1000
"""Choice: Ipopt's iteration limit for a cold start (its default is 3000)."""

WARM_MAX_ITERATIONS = 12
"""Choice: the iteration budget of a warm replan, because it bounds the replan's solve time. A replan
that reaches it still gives the plan if that meets every constraint to FEASIBILITY_TOL: suboptimal MPC
needs a feasible plan, not an optimal one (Scokaert, Mayne & Rawlings 1999), and the next replan carries
on from it. Else it starts again from its shifted primal with the cold start's options. See
docs/tuning.md and `bench.docking`."""

FEASIBILITY_TOL = 1e-3
"""Choice: a plan that meets every constraint to this (m, rad, m/s, or fraction of a limit) is feasible:
1 mm of collocation defect is far inside SET_MARGIN_M and the DP controller's tracking error."""

WARM_TOL = 1e-5
"""Choice: Ipopt's tolerance for warm replans (its default 1e-8 stays for cold starts), because a plan that
is replanned within 1-10 s needs no more; see docs/tuning.md and `bench.docking`."""

WARM_MU_INIT = 1e-6
"""Initial barrier for warm starts, as in Paper F §IV-B: a shifted solution is already near-optimal,
so a small barrier keeps Ipopt from pushing it back into the interior. Cold starts keep Ipopt's default."""

WARM_BOUND_PUSH = 1e-9
"""Choice: how far Ipopt may move a warm-start point and its multipliers off their bounds."""

MUMPS_OPTIONS = {"mumps_pivot_order": 2, "mumps_scaling": 0, "mumps_permuting_scaling": 0}
"""Choice: AMF ordering with MUMPS's scalings off, because it was the fastest on the slowest warm replans
and every ordering was slower with MUMPS's scaling; see docs/tuning.md and `bench.docking`. Ipopt's own
NLP scaling stays on."""

COLD = Profile(max_iter=MAX_ITERATIONS, max_cpu_s=SOLVER_TIME_LIMIT_S, mumps=MUMPS_OPTIONS)
"""Ipopt's profile for a cold start, and for the fallback from a warm replan's shifted primal."""

WARM = COLD.warmed(
    WARM_MU_INIT, WARM_BOUND_PUSH, slack_bound_push=WARM_BOUND_PUSH, max_iter=WARM_MAX_ITERATIONS, tol=WARM_TOL
)
"""A warm replan: from the shifted primal and dual solution, with its iteration budget and tolerance."""
