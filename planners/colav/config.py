"""Every parameter of the COLREGs collision avoidance in one place (Paper D, Eriksen, Bitar et al. 2020).

Paper D sizes everything for the Telemtron, an 18 m/s boat run at 7-8 m/s in its scenarios (S3: 7.8
m/s, S1 >= 7.33 m/s; reference/thesis-paperD-colregs.md §5.1), at sea, with km-scale ellipses. Here
every distance is scaled by DISTANCE_SCALE and every time by TIME_SCALE, so speeds scale by their
ratio: the paper's 7.5 m/s becomes milliAmpere's 1.5 m/s nominal transit speed, and a scenario of
the paper keeps its geometry in units of time-to-go. Derived quantities follow: rates (1/s) by
1/TIME_SCALE, accelerations by DISTANCE_SCALE/TIME_SCALE², 1/m gains by 1/DISTANCE_SCALE. Each value
below is `paper value (citation) * scale`, so the thesis's number stays readable; values the thesis
does not give are marked as choices.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

DISTANCE_SCALE = 1.0 / 20.0
"""Choice: Paper D's metres to ours. Its 600 m x 225 m obstacle ellipse becomes 30 m x 11.25 m, six
ferry lengths by two, a domain a 10 m harbour boat can respect in Trondheim's canals."""

TIME_SCALE = 1.0 / 4.0
"""Choice: Paper D's seconds to ours, so speeds scale by DISTANCE_SCALE / TIME_SCALE = 1/5 (7.5 m/s
to 1.5 m/s). Its 60 s mid-level period becomes 15 s, about 20 m of travel, as at sea 450 m."""

SPEED_SCALE = DISTANCE_SCALE / TIME_SCALE
RATE_SCALE = 1.0 / TIME_SCALE
ACCELERATION_SCALE = DISTANCE_SCALE / TIME_SCALE**2


def metres(paper_m: float) -> float:
    return paper_m * DISTANCE_SCALE


def seconds(paper_s: float) -> float:
    return paper_s * TIME_SCALE


MAX_SPEED = 2.5
"""m/s, the fastest plan either layer makes: milliAmpere's top transit speed (issue 10: 1-2.5 m/s)."""

LAND_MARGIN_M = 3.0
"""m, Choice: a plan's centre keeps this far from land, half milliAmpere's 5 m length and 0.5 m; the
short-term layer's water check (ShortTermConfig.land_margin) and, with more, the mid-level's sets."""

RULE_8_COURSE_CHANGE = math.radians(20.0)
"""rad, Choice: the least course alteration a duty to act (HO, GW, EM) commits to, from the course it
began on. COLREGs Rule 8(b): an alteration "large enough to be readily apparent", and "a succession of
small alterations ... should be avoided"; Paper D §6.2 leaves its slow course changes to tuning. 5 deg
above the evaluator's 15 (tests/utils/colreg_checks), because the DP's tracking takes some of it off
(docs/tuning.md)."""


SAFETY_RADIUS_M = 10.0
"""Choice: centre-to-centre distance below which two hulls may touch: half milliAmpere's 5 m plus
half a 10 m harbour boat, and 2.5 m to spare. The evaluator's collision test and the short-term
layer's hard penalty; and the emergency distance of the classifier (ClassifierConfig.d_em)."""


# ---- situation classifier (Paper D §4.2, Table 2)


@dataclass(frozen=True)
class ClassifierConfig:
    d_cpa_enter: float = metres(900.0)  # m, Paper D eq. (14), Table 2
    d_cpa_exit: float = metres(2000.0)  # m, eq. (15), Table 2
    t_cpa_enter: tuple[float, float] = (seconds(0.0), seconds(270.0))  # s, [lo, hi], eq. (14), Table 2
    t_cpa_exit: tuple[float, float] = (seconds(-20.0), seconds(290.0))  # s, eq. (15), Table 2
    t_crit_em_enter: float = seconds(20.0)  # s, eq. (12), Table 2
    t_crit_em_exit: float = seconds(25.0)  # s, eq. (13), Table 2 (the text's "enter" is a misprint)
    d_crit: float = metres(600.0)
    """m, Paper D eq. (11) leaves d_crit without a value. Choice: the mid-level ellipse's semi-major
    axis x_a, 600 m at sea and 30 m here: an emergency begins when a target would come that close
    within t_crit^EM (5 s), room for milliAmpere to stop (about 4 s from 1.5 m/s) or turn away; less
    let an overtaking target pass too close (docs/tuning.md)."""
    d_em: float = SAFETY_RADIUS_M
    """m, the emergency distance: a target in any situation whose predicted d_CPA is below it, when
    the range falls to d_crit within t_crit^EM (eq. 12), is an emergency (issue 21; Paper D §6, future
    work 2 and limitation 3: from HO, GW and OT, and from an overtaking geometry, not only through SF
    from GW or HO). Choice: the safety radius, as a predicted CPA inside it is a collision on the
    present courses; the duties' own manoeuvres pass wider (17-25 m, bench.colav), so they stay
    theirs. The stand-on states need no such distance: a give-way vessel that lets the range fall to
    d_crit has failed to act (Rule 17's second part)."""
    theta: tuple[float, float, float] = (math.radians(22.5), math.radians(90.0), math.radians(112.5))
    """θ1, θ2, θ3, Paper D §4.2.3 (Fig. 5, after Tam & Bucknall 2010)."""
    eps_speed: float = 1e-3  # m/s, the ε of eq. (9): below it t_CPA = 0. Choice.


# ---- mid-level MPC (Paper D §4.3-4.5, Table 2; Paper B for what D cites)


@dataclass(frozen=True)
class MidLevelConfig:
    step_s: float = seconds(10.0)  # h, Table 2
    steps: int = 36  # N_p, Table 2: horizon 90 s here, 360 s at sea
    replan_steps: int = 6  # Paper D §6.1: 6 steps of each plan run before the next solve
    k_p: float = (
        0.02 / DISTANCE_SCALE**2
    )  # Table 2; with σ scaled, K_p H(ρ) is scale-invariant (H(sρ; sσ) = s² H(ρ; σ))
    sigma: float = metres(1.0)  # m, Huber threshold σ, Table 2
    k_u_dot: float = 0.3  # K_U̇, Table 2
    k_chi_dot: float = 2.5  # K_χ̇, Table 2
    a_u_dot: float = 8.0 / ACCELERATION_SCALE**2  # s⁴/m², Paper B eq. (26) a_U̇ (Paper D gives none)
    b_u_dot: float = 2.5e-4 * ACCELERATION_SCALE**2  # m²/s⁴, Paper B b_U̇
    a_chi_dot: float = 112.0 / RATE_SCALE**2  # s², Paper B a_χ̇
    b_chi_dot: float = 4 * 1.875e-4 * RATE_SCALE**2  # 1/s², Paper B b_χ̇ scaled, times 4
    """Choice: four times Paper B's b_χ̇ at our time scale, √b = 6.3 deg/s (about chi_dot_max), because at
    3.1 deg/s the head-on turns stayed short of readily observable, the slow course change Paper D §6.2
    itself calls a tuning issue; see docs/tuning.md."""
    u_dot_max: float = 0.2  # m/s², normalises q_U̇ (Paper B eq. 26). Choice: milliAmpere's planned acceleration
    chi_dot_max: float = math.radians(6.0)  # rad/s, normalises q_χ̇ and bounds r. Choice: a brisk turn for milliAmpere
    k_ho: float = 40.0  # Table 2
    alpha_ho: tuple[float, float] = (1.0 / metres(500.0), 1.0 / metres(400.0))  # 1/m, [α_x, α_y], Table 2
    x0_ho: float = metres(1000.0)  # m, Table 2
    k_gw: float = 40.0  # Table 2
    alpha_gw: tuple[float, float] = (1.0 / metres(400.0), 1.0 / metres(500.0))  # 1/m, [α_x, α_y], Table 2
    y0_gw: float = metres(-500.0)  # m, Table 2
    min_course_change: float = RULE_8_COURSE_CHANGE
    min_course_step: int = 3
    """Rule 8(b): the first plan of a HO or GW duty is at least min_course_change to starboard (Rules
    14, 15) of the heading the duty began on by this step, 7.5 s (|r| <= chi_dot_max turns 45 deg in it);
    later plans are free to come back. Choice: because with Paper D's potentials alone the attenuated
    start of a turn was the whole of it (§6.2's slow course change; docs/tuning.md)."""
    k_so: float = 3.0  # Table 2
    k_em: float = 3.0  # Table 2
    k_xi: tuple[float, ...] = (0.1, 1.0, 10.0, 100.0, math.inf)  # homotopy, eq. (29), Table 2 (printed "K_s")
    steady_k_xi: tuple[float, ...] = (math.inf,)
    """Choice: the homotopy steps when every target's situation is what it was at the last solve. The
    homotopy is there to let a newly constrained obstacle be passed on its better side (§4.5); a plan
    warm from the last solution is on that side already, and one step keeps the solve time low."""
    homotopy_iterations: int = 15
    homotopy_tol: float = 1e-4
    """Choice: Ipopt's iteration limit and tolerance for the finite-K_ξ steps after the first, which
    only carry the plan round the obstacle for the next; the K_ξ = ∞ step is solved to the default."""
    slack_tolerance: float = 1e-6
    """Choice: a homotopy step whose solution uses no more slack than this ends the homotopy early
    (straight to K_ξ = ∞, which then finds the same plan)."""
    ellipse_axes: tuple[float, float] = (metres(600.0), metres(225.0))  # m, [x_a, y_a] of a moving obstacle, §6.1
    ellipse_eps: float = 1e-2  # ε of eq. (4), absent from Paper D. Choice
    speed_bounds: tuple[float, float] = (0.0, MAX_SPEED)
    """m/s, u_r in X_r (Paper D eq. 33, whose four rows it does not give), and |r| <= chi_dot_max. Choice:
    milliAmpere's transit speeds up to 2.5 m/s, down to a stop, which its azimuths and DP hold (Paper D's
    Telemtron needs steerage). With 0.5 m/s, as before issue 21, an encounter running past a leg's end
    left the vessel circling or, with the sets of water, going on along the bank; in open water the
    suite's verdicts are the same either way (bench.colav)."""
    land_rows: int = 8
    """K, the half-planes of each step's convex set of water (planners.colav.water), as the docking
    MPC's K (Paper G Table 2). Choice: the harbour maps' sets have at most 8 non-redundant rows."""
    land_margin: float = LAND_MARGIN_M + 0.5
    """m, how far inside its sets of water the plan keeps. Choice: 0.5 m more than the short-term layer's
    water check asks, so that the mid-level plan itself always passes it."""
    land_reach: float = 15.0
    """m, Choice: a face of a set farther than this beyond the warm start's path is left out of the NLP,
    whose every Ipopt iteration grows with its rows (all 8 of every step doubled the solve time in open
    water); a plan that crosses one is solved once more with every face."""
    k_land: float = 1e4
    """Choice: the cost per metre a step's segment lies outside its set of water (an exact penalty: a
    plan that can keep inside does; one that cannot, from a start already too near land, comes back
    in instead of failing, as the docking OCP's set slack does, Paper G §IV-A). Far above every other
    cost's gradient (K_ξ up to 100, the potentials' K = 40)."""
    max_targets: int = 3
    """Choice: obstacle slots in the NLP, built once; unused slots are switched off by a parameter."""
    max_iterations: int = 100  # Choice: Ipopt's limit per homotopy step, twice what a converging one takes
    max_cpu_s: float = 1.0  # Choice: Ipopt's CPU limit per homotopy step
    warm_mu_init: float = 1e-6  # Ipopt's initial barrier when warm, as Paper F §IV-B
    warm_bound_push: float = 1e-9  # Choice: how far Ipopt may push a warm point off its bounds


# ---- short-term layer (Paper D §5, BC-MPC after Eriksen & Breivik 2019; none of its numbers are in the thesis)


@dataclass(frozen=True)
class ShortTermConfig:
    period_s: float = seconds(5.0)  # Paper D §5
    horizon_s: float = 30.0  # Choice: 45 m at 1.5 m/s, twice the emergency range d_crit
    sample_s: float = 0.5  # Choice: the candidates' time step
    course_changes: tuple[float, ...] = tuple(math.radians(d) for d in (-90, -60, -40, -25, -12, 0, 12, 25, 40, 60, 90))
    """rad, the course branches (BC-MPC's χ̈ samples, with exactly zero among them, Paper D §5). Choice."""
    min_course_change: float = RULE_8_COURSE_CHANGE
    """rad, Rule 8: while a duty to act lasts, the branches are laid about the course it began on and
    those that would alter it by less than this, other than not at all, are left out."""
    speed_factors: tuple[float, ...] = (0.0, 0.5, 1.0, 1.35)
    """Fractions of the current reference speed (BC-MPC's U̇ samples, 1.0 = keep it). Choice."""
    turn_rate: float = math.radians(8.0)  # rad/s, how fast a branch turns. Choice, within milliAmpere's ability
    acceleration: float = 0.3  # m/s², how fast a branch changes speed. Choice
    max_speed: float = MAX_SPEED
    domain: tuple[float, float, float, float] = (metres(500.0), metres(250.0), metres(250.0), metres(150.0))
    """m, the COLREGs-shaped domain about a target in its own frame: [ahead, astern, starboard, port]
    (BC-MPC's non-symmetric domain, Paper D §5, "a smaller clearance when passing behind"). Choice of
    numbers: inside the mid-level's ellipse, so the short-term layer acts only when that one is
    breached; the starboard side larger, so passing the target on its port side is favoured (Rules 14-15).
    Astern 12.5 m rather than 7.5 m, because a stand-on vessel that stopped for a target crossing ahead
    resumed too close behind it (docs/tuning.md)."""
    w_align: float = 1.0  # Choice: per metre of mean distance from the mid-level plan
    w_avoid: float = 400.0  # Choice: per unit of the deepest domain intrusion (0..1)
    w_collision: float = 1e5  # Choice: a candidate that comes within the safety radius
    w_course: float = 5.0  # Choice: per rad of course change from the previous choice (anti-chatter)
    w_speed: float = 5.0  # Choice: per m/s of speed change from the previous choice
    w_port: float = 10.0
    """Choice: per rad of port turn while a target is HO, GW, SO or EM (Rules 14, 15): starboard is
    favoured, not enforced."""
    w_rule_17c: float = 1e5
    """Choice: a port branch while a crossing target on the port side is an emergency costs as much as
    a collision (w_collision), so it wins only if every other candidate comes inside the safety radius:
    Rule 17(c)'s "shall, if the circumstances of the case admit, not alter course to port for a vessel
    on her own port side", which reference §7 #10 leaves to the project (Paper D's S2 turned to port).
    Starboard branches then cost w_port per rad as well, so the vessel slows down first (Rule 17 as the
    thesis background reads it: starboard and/or slowing down), because a starboard turn runs alongside a
    target crossing to starboard; see docs/tuning.md and tests/planners/colav."""
    land_margin: float = LAND_MARGIN_M  # m, a candidate's centre keeps this far from land
    uncertainty_sigmas: float = 2.0
    """How many of a target's 1-sigma position uncertainty (TargetTrack.sigma, its tracker's) the safety
    radius and the domain grow by about it: the ownship keeps its distance from where the target may
    be, not only from where it is believed to be (Paper D's limitation 6: its estimates were exact).
    Choice: 2, about 2.5 m for an AIS track at 5 s and 3 m noise (sigma about 1.3 m), which the track's
    error exceeds at about 4 % of instants (bench/_tracking.py); none for exact targets. Measured
    (tests/missions/test_colav.py, stand-on through AIS): with none the ownship passed 9.9 m astern
    of the target that never gave way, inside the 10 m safety radius, against 10.7 m on ground truth."""


REJOIN_TOLERANCE_M = 2.0
"""Choice: with no target reported and the vessel this near the nominal trajectory, ColavPlanner hands
back the nominal itself (time-shifted by the delay the encounter cost) instead of planning."""


LEG_END_MOVE = (0.5, 0.2)
"""m/s, m/s², Choice: how the vessel moves to a leg's end pose after an encounter that ran past the
leg's end (ColavPlanner): at a docking approach's 0.5 m/s, speeding up and slowing down at the
mid-level's planned 0.2 m/s² (MidLevelConfig.u_dot_max)."""


@dataclass(frozen=True)
class ColavConfig:
    classifier: ClassifierConfig = ClassifierConfig()
    mid: MidLevelConfig = MidLevelConfig()
    short: ShortTermConfig = ShortTermConfig()
    safety_radius_m: float = SAFETY_RADIUS_M
    rejoin_tolerance_m: float = REJOIN_TOLERANCE_M
    leg_end: tuple[float, float] = LEG_END_MOVE
