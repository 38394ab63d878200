"""Every parameter of the transit planner in one place: Paper F's values, cited, and ours, marked as choices.

Paper F = Bitar et al., "Two-stage optimized trajectory planning for ASVs under polygonal obstacle
constraints", IEEE Access 2020 (thesis lines 2861-3493).
"""

from __future__ import annotations

import dataclasses
import math
from dataclasses import dataclass

from planners.nlp import Profile

# ---- motion primitives (Paper F Table 1: name, length L m, turn angle chi rad; right = positive)
PRIMITIVES = (
    ("extra long straight", 200.0, 0.0),
    ("long straight", 100.0, 0.0),
    ("medium right", 50.0, math.radians(30)),
    ("medium left", 50.0, math.radians(-30)),
    ("medium straight", 50.0, 0.0),
    ("short right", 25.0, math.radians(30)),
    ("short left", 25.0, math.radians(-30)),
    ("short slight right", 25.0, math.radians(15)),
    ("short slight left", 25.0, math.radians(-15)),
    ("short straight", 25.0, 0.0),
    ("tiny straight", 10.0, 0.0),
)


@dataclass(frozen=True)
class Bounds:
    """Paper F Table 2: velocity and force bounds of primitives and stage 2."""

    u_nom: float = 1.5  # m/s, nominal primitive speed
    u_min: float = 0.0  # m/s, no reversing
    u_max: float = 2.5  # m/s
    v_max: float = 1.5  # m/s
    r_max: float = math.radians(5.0)  # rad/s
    X_min: float = -1000.0  # N
    X_max: float = 1000.0  # N
    Y_max: float = 1000.0  # N
    N_max: float = 1800.0  # N m


BOUNDS = Bounds()

# ---- cost-to-go weights (Paper F eq. 12): 1000 on normalised v², r²; 100 on normalised X², Y², N²
VELOCITY_WEIGHT = 1000.0
FORCE_WEIGHT = 100.0
ABS_SMOOTHING_W = 1.0
"""Choice: |a| ~ sqrt(a² + ε²) - ε with ε in watts, so |ν_i τ_i| is smooth for Ipopt (Paper F: 'smoothed')."""

# ---- search (Paper F §III-B, §III-D)
GRID_M = 10.0  # r_p, positional resolution
HEADING_BIN = math.radians(15.0)  # r_h: not stated in Paper F; the primitives' angles are its multiples
CLEARANCE_M = 10.0  # r_c, clearance radius; a map may set its own (`TransitProblem.clearance_m`)
SAME_POSE_M, SAME_HEADING_RAD = 0.5, math.radians(1.0)
"""Choice: a goal this close to the start, in position and heading, is the start: nothing to plan."""
RASTER_M = 1.0
"""Choice: cell size of the clearance raster that the search's collision checks look up."""
CHECK_DEADLINE_EVERY = 64
"""Choice: the search looks at the clock every this many expansions (a few milliseconds)."""
TURN_RATE = math.radians(2.5)
"""Choice: yaw rate (rad/s, half of r_ub) of the warm start's turns on the spot at the start and goal."""
NONHOLONOMIC_HALF_WIDTH_M = 100.0
"""Choice: the obstacle-free nonholonomic heuristic table covers ±this about the goal (Paper F: 'limited')."""
PRIMITIVE_STEP_S = 1.0
"""Choice: shooting interval of the primitive OCPs (Paper F does not say; h* of stage 2)."""

# ---- stage 2 (Paper F §IV)
RAMP_S = 20.0
"""Choice: the warm start's speed ramps from rest to U_nom in this long (about m11 U_nom / 200 N)."""
SMOOTHING_M = 15.0
"""Choice: the width (Gaussian sigma, m along the path) over which the warm start's zigzag is smoothed
inside the corridor (planners.transit.warm_start.straightened), about 10 s at U_nom."""
SMOOTHING_STEP_M = 1.0
"""Choice: the spacing of the path samples that the smoothing works on."""
MOVING_MS = 0.2
"""Choice: below this speed a warm-start point is turning at rest: it keeps the search's heading, not the course."""
SMOOTH_ABS_EPS = 1e-3
"""Choice: |a| ~ sqrt(a² + ε²) in the planning model's damping and wind load (planners.transit.model)."""
WIND_NUDGE_MS = (1e-6, 0.0)
"""Choice: added to the planned-for wind so that the relative wind at rest in calm air is not exactly zero."""
MAX_HALF_PLANES = 12  # m_k <= 12, Paper F §IV-A
STEP_S = 1.0  # h*, Paper F §IV-B; N = floor(t_f*/h*) + 1
COLLOCATION_DEGREE = 3  # Legendre points per interval, Paper F §IV-B
MU_INIT_WARM = 1e-6  # Ipopt mu_init for a warm start, Paper F §IV-B (the Paper C baseline's)
MU_INIT_PATH = 1e-4
"""Choice, not Paper F's 1e-6: Ipopt's mu_init for the coarse solve of Paper F's pipeline, whose guess is
the search's path at rest (warm_start.straightened), because from a guess that far from optimal a larger
barrier solved the to_berth legs several times faster; see docs/tuning.md."""
COARSE_FACTOR = 5
"""Choice: Paper F's stage 2 is first solved on every 5th interval boundary (h about 5 s, its corridor
regions those of the full grid), from the search's path, and then on the full grid from that solution at
Paper F's mu_init (planner._coarse_to_fine), because the coarse solve costs a fifth an iteration and makes
the guess of the full one dynamically consistent; see docs/tuning.md and `bench.transit`."""
FINE_MAX_ITERATIONS = 80
"""Choice: the full-grid solve from the coarse solution is given up after this many iterations (twice the
most the Paper H legs took) and started again from that solution's path at rest, because from a poor
coarse state it can wander for hundreds of iterations where its path converges in tens; see docs/tuning.md."""
INTERVAL_CLASSES = (50, 100, 150, 200, 250, 300, 350, 400, 450, 500, 600, 700, 800, 1000, 1200)
"""Choice: the fixed interval counts a stage-2 solver is built for. A plan takes the smallest class with
N >= floor(t_f*/h*) + 1 (so h = t_f/N <= h*); each is a multiple of COARSE_FACTOR and is built once
(seconds of CPU, mostly CasADi expanding the NLP to SX for fast derivatives; docs/tuning.md), then
re-solved with new parameters. Every 50 up to 500, so that a leg solves at most ~10 % more intervals
than it needs (an Ipopt iteration costs about in proportion to N) while a harbour's legs still share a
handful of solvers."""
PREBUILT_INTERVAL_CLASSES = (250, 300, 200, 150, 350, 400, 450, 500)
"""Choice: the size classes a server builds at start-up (planners.prebuild), most used first: those of
`bench.transit_legs`' 40 seeded legs of 80-600 m on brattora and ravnkloa (250: 12 legs, 300: 9, 200: 5,
150: 5, 350: 4, 450: 3, 500: 2) and of the Paper H legs (400, 500). About 50-60 s of CPU and 1.6 GB
of memory in all (2.2 s and about 60 MB per 100 intervals; docs/tuning.md); the longer classes, for
legs past 600 m, are built on their first plan."""
MUMPS_OPTIONS = {"mumps_scaling": 0, "mumps_permuting_scaling": 0}
"""Choice: MUMPS's own scalings off (Ipopt's NLP scaling stays on), because the solves were faster in the
same iterations without them; see docs/tuning.md."""
IPOPT_TOL = 1e-5
"""Choice: Ipopt's convergence tolerance (Paper F gives no other Ipopt option), because a plan is tracked
to about a metre, far coarser than the difference from 1e-6 (the same energy to 0.01 Wh; docs/tuning.md)."""
IPOPT_MAX_ITER = 1000
"""Choice: a cold start needs several hundred iterations; the deadline stops it earlier."""
COLD = Profile(max_iter=IPOPT_MAX_ITER, tol=IPOPT_TOL, mumps=MUMPS_OPTIONS)
"""Ipopt's profile for a solve without a guess (Pipeline.COLD), at its default barrier."""
FROM_PATH = dataclasses.replace(COLD, mu_init=MU_INIT_PATH)
"""The coarse solve from the search's path (see MU_INIT_PATH)."""
WARM = dataclasses.replace(COLD, mu_init=MU_INIT_WARM)
"""A solve from a dynamically consistent guess: Paper F §IV-B's small barrier, without the multipliers."""
OUTPUT_STEP_S = 0.5
"""Choice: the returned trajectory is sampled every this many seconds along the collocation polynomials."""

# ---- Paper C baseline (thesis lines 1473-1863, Table 2)
PAPER_C_ACCEPTANCE_M = 10.0  # R_acc, radius of acceptance of the circular-arc connection
PAPER_C_RK4_STEPS = 1  # K_ocp, RK4 steps per shooting interval
ARC_SAMPLE_M = 0.5
"""Choice: spacing of the dense polyline the Paper C path's arc-length parametrisation is read from."""

BUILD_SHOWN_S = 0.1
"""Choice: a solver build at least this long is named in the plan's progress (a shorter one was a
lookup of solvers built before)."""
