"""COLREGs interpretation, per target vessel: Paper D §4.2 (after Kufoalor et al. 2018, Tam & Bucknall 2010).

    encounter(p, v, p_o, v_o, cfg) -> Encounter      t_CPA, d_CPA (eqs. 9-10), t_crit (eq. 11)
    geometry(p, chi, target, t_cpa, cfg) -> Situation  Fig. 5's sectors
    next_situation(state, geometry, encounter, cfg)  Fig. 4's state machine with eqs. (12)-(15), and an
                                                     emergency from every situation (issue 21)
    SituationTracker.update(eta, nu, targets)        the state of every target, kept between calls

p, v are the ownship's position and velocity over ground (NED); a target moves at constant velocity.
"""

from __future__ import annotations

import math

import numpy as np

from planners.colav.config import ClassifierConfig
from planners.colav.types import Encounter, Situation, TargetSituation, TargetTrack
from vessel.angles import wrap_angle
from vessel.kinetics import rotation


def encounter(p, v, p_o, v_o, cfg: ClassifierConfig) -> Encounter:
    """Paper D eqs. (9)-(11). t_CPA carries the minus sign the printed eq. (9) lost, so that an
    approaching vessel has t_CPA > 0; t_crit is the smaller root of |r + t w| = d_crit."""
    r, w = np.asarray(p, float) - np.asarray(p_o, float), np.asarray(v, float) - np.asarray(v_o, float)
    ww = float(w @ w)
    t_cpa = 0.0 if math.sqrt(ww) <= cfg.eps_speed else -float(r @ w) / ww
    d_cpa = float(np.hypot(*(r + t_cpa * w)))
    discriminant = float(r @ w) ** 2 - ww * (float(r @ r) - cfg.d_crit**2)
    if math.sqrt(ww) <= cfg.eps_speed or discriminant < 0.0:
        t_crit = math.inf  # the range never falls to d_crit (reference §2.4.2)
    else:
        t_crit = (-float(r @ w) - math.sqrt(discriminant)) / ww
    return Encounter(t_cpa, d_cpa, t_crit)


def geometry(p, chi: float, target: TargetTrack, t_cpa: float, cfg: ClassifierConfig) -> Situation:
    """Fig. 5 as reconstructed in reference §2.4.5: the target's relative bearing β and relative course
    γ pick the sector; the ownship's bearing seen from the target, β_o, tells who overtakes whom."""
    theta1, _, theta3 = cfg.theta
    d = target.position - np.asarray(p, float)
    beta = wrap_angle(math.atan2(d[1], d[0]) - chi)
    gamma = wrap_angle(target.course - chi)
    beta_o = wrap_angle(math.atan2(-d[1], -d[0]) - target.course)
    if abs(beta) <= theta1 and abs(wrap_angle(gamma - math.pi)) <= theta1:
        return Situation.HEAD_ON
    if t_cpa < 0.0:
        return Situation.SAFE
    if abs(beta_o) > theta3:
        return Situation.OVERTAKING
    if abs(beta) > theta3:
        return Situation.OVERTAKEN
    return Situation.GIVE_WAY if beta >= 0.0 else Situation.STAND_ON


def entry(e: Encounter, cfg: ClassifierConfig) -> bool:
    """Eq. (14): close enough at CPA, and CPA soon enough."""
    lo, hi = cfg.t_cpa_enter
    return e.d_cpa < cfg.d_cpa_enter and lo <= e.t_cpa <= hi


def exit_(e: Encounter, cfg: ClassifierConfig) -> bool:
    """Eq. (15): the negation of eq. (14) with the wider exit thresholds (the hysteresis)."""
    lo, hi = cfg.t_cpa_exit
    return e.d_cpa >= cfg.d_cpa_exit or not lo <= e.t_cpa <= hi


def entry_em(e: Encounter, cfg: ClassifierConfig) -> bool:
    """Eq. (12)."""
    return e.t_crit < cfg.t_crit_em_enter and e.t_cpa > 0.0


def dangerous(e: Encounter, cfg: ClassifierConfig) -> bool:
    """Eq. (12) with the predicted closest approach inside the emergency distance d_em (issue 21)."""
    return entry_em(e, cfg) and e.d_cpa < cfg.d_em


def exit_em(e: Encounter, cfg: ClassifierConfig) -> bool:
    """Eq. (13)."""
    return e.t_crit >= cfg.t_crit_em_exit or e.t_cpa <= 0.0


def next_situation(state: Situation, geometry_now: Situation, e: Encounter, cfg: ClassifierConfig) -> Situation:
    """Fig. 4: every transition passes through SF, except that any situation turns into an emergency
    directly. Paper D routes SO -> EM through SF, which a give-way vessel that never acts keeps from
    ever happening (its d_CPA stays small, so SO never exits); Rule 17's second part is exactly this
    transition, taken when the range is about to fall to d_crit (eq. 12). From HO, GW and OT, and from
    SF in any geometry, a target whose CPA also falls inside the emergency distance is an emergency
    too (`dangerous`: Paper D's future work, "transitions from HO/GW/OT to EM for dangerous or hostile
    obstacles", and EM from an overtaking geometry, its limitation 3), whatever the ownship's own duty
    is doing. From SF, Paper D's EM in a GW or HO geometry (§4.2.2) stays and comes first (reference
    §2.4.4). The geometry is not re-checked in a state."""
    if state is Situation.SAFE:
        if geometry_now in (Situation.GIVE_WAY, Situation.HEAD_ON) and entry_em(e, cfg):
            return Situation.EMERGENCY
        if geometry_now is not Situation.SAFE and dangerous(e, cfg):
            return Situation.EMERGENCY
        return geometry_now if geometry_now is not Situation.SAFE and entry(e, cfg) else Situation.SAFE
    if state is Situation.EMERGENCY:
        return Situation.SAFE if exit_em(e, cfg) else state
    if (state.stands_on and entry_em(e, cfg)) or dangerous(e, cfg):
        return Situation.EMERGENCY
    return Situation.SAFE if exit_(e, cfg) else state


def ground_velocity(eta, nu) -> np.ndarray:
    """[v_N, v_E] from the body velocity, thesis eq. (2.1)."""
    return (rotation(eta[2]) @ np.asarray(nu, float))[:2]


def course_over_ground(eta, nu, min_speed: float) -> float:
    """χ = atan2(v_E, v_N), or the heading when too slow for a course to mean anything."""
    v = ground_velocity(eta, nu)
    return math.atan2(v[1], v[0]) if np.hypot(*v) > min_speed else float(eta[2])


class SituationTracker:
    """Each target's state between calls (the hysteresis needs it); targets no longer reported are forgotten."""

    def __init__(self, cfg: ClassifierConfig = ClassifierConfig()):
        self.cfg = cfg
        self.states: dict[str, Situation] = {}

    def update(self, eta, nu, targets: tuple[TargetTrack, ...]) -> tuple[TargetSituation, ...]:
        p, v = np.asarray(eta[:2], float), ground_velocity(eta, nu)
        chi = course_over_ground(eta, nu, self.cfg.eps_speed)
        situations = []
        for target in targets:
            e = encounter(p, v, target.position, target.velocity, self.cfg)
            g = geometry(p, chi, target, e.t_cpa, self.cfg)
            state = next_situation(self.states.get(target.id, Situation.SAFE), g, e, self.cfg)
            situations.append(TargetSituation(target.id, state, g, e, float(np.hypot(*(target.position - p)))))
        self.states = {s.id: s.situation for s in situations}
        return tuple(situations)
