"""The COLREGs evaluator of a closed-loop encounter run (issue 10; reference §5.4's acceptance checks).

    evaluate(run, cfg) -> Evaluation(min_distance, roles, verdicts, time_lost_s)
    judged(scenario, picture, cfg) -> (Run, Evaluation)   run, drawn to `picture`, evaluated, verdicts printed

Per run: no collision (least centre distance above the safety radius); in a harbour, no grounding (the
hull never touches land); the encounters over by the run's end, the vessel back on its nominal. Per
target, by the role the
classifier gave it (its first state other than SF and EM):
    head-on     the first course change is to starboard; the target is on the port side at CPA (Rule 14)
    give-way    the first course change is to starboard; the ownship crosses the target's track astern
                of it (Rules 15-16)
    stand-on / overtaken   no course or speed change while it is the only duty, until the emergency
                (Rule 17 first part)
    stand-on, in its emergency   no turn to port (by the heading) while the target is on the port side
                (Rule 17(c); the circumstances of these scenarios admit a starboard turn or slowing down)
    overtaking  keeps clear: passes no nearer than the mid-level ellipse's lateral semi-axis (Rule 13)
    head-on, give-way and emergency   the manoeuvre is readily observable (Rule 8)
Courses are over ground, from the body velocity; the nominal course is north (tests.utils.colav).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from planners.colav import ColavConfig, Situation
from tests.utils.colav import NOMINAL_SPEED, Run, Scenario, run
from tests.utils.colav_drawing import draw_encounter

COURSE_CHANGE_RAD = math.radians(5.0)
"""Choice: a course this far off the nominal one is a course change (the DP tracks within about 1 deg)."""
STAND_ON_COURSE_RAD, STAND_ON_SPEED_M_S = math.radians(3.0), 0.1
"""Choice: a stand-on vessel 'keeps her course and speed' within these (DP tracking noise is below them)."""
OBSERVABLE_COURSE_RAD, OBSERVABLE_SPEED_FRACTION = math.radians(15.0), 0.5
"""Choice: Rule 8(b)'s "large enough to be readily apparent": a course change of at least 15 deg or a
speed change of at least half the nominal speed. COLREGs gives no number."""
MOVING_FRACTION = 0.3
"""Choice: below this fraction of the nominal speed the course over ground is not judged."""
TRACKING_TOLERANCE_M = 1.0
"""Choice: how far the DP controller may let the vessel inside a planned clearance."""
ACTIVE = (Situation.HEAD_ON, Situation.GIVE_WAY, Situation.OVERTAKING, Situation.EMERGENCY)
"""States in which the ownship has a duty to act."""


@dataclass(frozen=True)
class Verdict:
    target: str
    check: str
    passed: bool
    detail: str


@dataclass(frozen=True)
class Evaluation:
    min_distance: float
    roles: dict[str, list[Situation]]  # id -> its states in the order entered
    verdicts: list[Verdict]
    time_lost_s: float

    @property
    def passed(self) -> bool:
        return all(v.passed for v in self.verdicts)

    def failures(self) -> list[Verdict]:
        return [v for v in self.verdicts if not v.passed]


def course(run: Run) -> np.ndarray:
    """χ = ψ + atan2(v, u), unwrapped about the nominal course 0."""
    chi = run.eta[:, 2] + np.arctan2(run.nu[:, 1], run.nu[:, 0])
    return np.angle(np.exp(1j * chi))


def speed(run: Run) -> np.ndarray:
    return np.hypot(run.nu[:, 0], run.nu[:, 1])


def in_target_frame(run: Run, tid: str) -> tuple[np.ndarray, np.ndarray]:
    """The ownship's position along (x) and to starboard of (y) the target's course (Paper D eq. 25)."""
    track = run.targets[tid]
    d = run.eta[:, :2] - track[:, :2]
    c, s = np.cos(track[:, 2]), np.sin(track[:, 2])
    return c * d[:, 0] + s * d[:, 1], -s * d[:, 0] + c * d[:, 1]


def sequence(states: list[Situation]) -> list[Situation]:
    return [s for k, s in enumerate(states) if k == 0 or states[k - 1] is not s]


def evaluate(run: Run, cfg: ColavConfig = ColavConfig()) -> Evaluation:
    distances = {tid: np.hypot(*(run.eta[:, :2] - track[:, :2]).T) for tid, track in run.targets.items()}
    least = min(float(d.min()) for d in distances.values())
    verdicts = [
        Verdict(
            "all",
            "no collision",
            least > cfg.safety_radius_m,
            f"least distance {least:.1f} m against a safety radius of {cfg.safety_radius_m:.1f} m",
        )
    ]
    if math.isfinite(run.hull_clearance_m):
        verdicts.append(
            Verdict(
                "all",
                "no grounding",
                run.hull_clearance_m > 0.0,
                f"hull {run.hull_clearance_m:.1f} m off land at the least",
            )
        )
    verdicts.append(
        Verdict(
            "all", "back on its plan", run.clear, "the encounters over" if run.clear else "still avoiding at the end"
        )
    )
    roles = {tid: sequence(states) for tid, states in run.situations.items()}
    chi, U = course(run), speed(run)
    for tid, states in run.situations.items():
        states = np.array(states)
        role = next((s for s in roles[tid] if s not in (Situation.SAFE, Situation.EMERGENCY)), None)
        if role in (Situation.HEAD_ON, Situation.GIVE_WAY):
            verdicts.append(_first_turn_to_starboard(tid, chi, states == role))
        if role is Situation.HEAD_ON:
            verdicts.append(_port_to_port(run, tid, distances[tid]))
        if role is Situation.GIVE_WAY:
            verdicts.append(_astern(run, tid))
        if role is Situation.OVERTAKING:
            verdicts.append(_keeps_clear(tid, distances[tid], cfg.mid.ellipse_axes[1]))
        if role in (Situation.STAND_ON, Situation.OVERTAKEN):
            others = [np.isin(np.array(s), ACTIVE) for i, s in run.situations.items() if i != tid]
            alone = (states == role) & ~np.any(others, axis=0) if others else states == role
            verdicts.append(_stands_on(tid, chi, U, alone))
        if role is Situation.STAND_ON and Situation.EMERGENCY in roles[tid]:
            verdicts.append(_not_to_port(run, tid, states == Situation.EMERGENCY))
        acting = np.isin(states, (Situation.HEAD_ON, Situation.GIVE_WAY, Situation.EMERGENCY))
        if acting.any():
            verdicts.append(_observable(tid, chi, U, acting))
    return Evaluation(least, roles, verdicts, run.time_lost_s)


def _first_turn_to_starboard(tid: str, chi: np.ndarray, during: np.ndarray) -> Verdict:
    changed = during & (np.abs(chi) > COURSE_CHANGE_RAD)
    if not changed.any():
        return Verdict(tid, "turns to starboard", False, "no course change while the duty lasted")
    first = chi[np.argmax(changed)]
    return Verdict(tid, "turns to starboard", bool(first > 0.0), f"first course change {math.degrees(first):+.1f} deg")


def _port_to_port(run: Run, tid: str, distance: np.ndarray) -> Verdict:
    k = int(np.argmin(distance))
    d = run.targets[tid][k, :2] - run.eta[k, :2]
    bearing = math.remainder(math.atan2(d[1], d[0]) - course(run)[k], 2 * math.pi)
    return Verdict(
        tid, "passes port to port", bearing < 0.0, f"target at {math.degrees(bearing):+.0f} deg relative at CPA"
    )


def _astern(run: Run, tid: str) -> Verdict:
    x, y = in_target_frame(run, tid)
    crossing = np.flatnonzero(np.sign(y[1:]) != np.sign(y[:-1]))
    if not len(crossing):
        return Verdict(tid, "passes astern", False, "never crossed the target's track")
    ahead = x[crossing]
    return Verdict(
        tid,
        "passes astern",
        bool(np.all(ahead < 0.0)),
        f"crossed its track {-float(ahead.max()):.1f} m astern"
        if np.all(ahead < 0.0)
        else f"crossed its track {float(ahead.max()):.1f} m ahead",
    )


def _keeps_clear(tid: str, distance: np.ndarray, lateral: float) -> Verdict:
    least = float(distance.min())
    return Verdict(
        tid,
        "keeps clear",
        least >= lateral - TRACKING_TOLERANCE_M,
        f"passed {least:.1f} m off, against a lateral semi-axis of {lateral:.2f} m",
    )


def _stands_on(tid: str, chi: np.ndarray, U: np.ndarray, alone: np.ndarray) -> Verdict:
    if not alone.any():
        return Verdict(tid, "stands on", True, "never the only duty (another vessel's rule came first)")
    course_off = float(np.max(np.abs(chi[alone])))
    speed_off = float(np.max(np.abs(U[alone] - NOMINAL_SPEED)))
    passed = course_off <= STAND_ON_COURSE_RAD and speed_off <= STAND_ON_SPEED_M_S
    return Verdict(
        tid,
        "stands on",
        passed,
        f"course within {math.degrees(course_off):.1f} deg and speed within "
        f"{speed_off:.2f} m/s for {alone.sum() / 10:.0f} s",
    )


def _not_to_port(run: Run, tid: str, acting: np.ndarray) -> Verdict:
    """Judged by the heading: stopping, the course over ground swings with the DP's metre-scale lateral
    corrections (tens of degrees at 0.5 m/s), while the bow, which the other vessel sees, stays put."""
    psi = np.angle(np.exp(1j * run.eta[:, 2]))
    d = run.targets[tid][:, :2] - run.eta[:, :2]
    window = acting & (np.angle(np.exp(1j * (np.arctan2(d[:, 1], d[:, 0]) - psi))) < 0.0)
    if not window.any():
        return Verdict(tid, "no port turn (Rule 17(c))", True, "the target was never on the port side while acting")
    most = float(np.min(psi[window]))
    return Verdict(
        tid,
        "no port turn (Rule 17(c))",
        most >= -COURSE_CHANGE_RAD,
        f"heading {math.degrees(most):+.0f} deg at its most to port (port negative) while the target was "
        "on the port side",
    )


def _observable(tid: str, chi: np.ndarray, U: np.ndarray, acting: np.ndarray) -> Verdict:
    window = acting.copy()
    window[np.argmax(acting) :] = True  # the manoeuvre may peak after the state has ended
    moving = window & (U > MOVING_FRACTION * NOMINAL_SPEED)  # a stopped vessel's course means nothing
    turn = float(np.max(np.abs(chi[moving]), initial=0.0))
    slowed = float(np.max(NOMINAL_SPEED - U[window])) / NOMINAL_SPEED
    passed = turn >= OBSERVABLE_COURSE_RAD or slowed >= OBSERVABLE_SPEED_FRACTION
    return Verdict(
        tid,
        "readily observable",
        passed,
        f"course change {math.degrees(turn):.0f} deg, speed change {100 * slowed:.0f} %",
    )


def judged(scenario: Scenario, picture: str, cfg: ColavConfig = ColavConfig()) -> tuple[Run, Evaluation]:
    """The scenario run in closed loop, drawn to `picture` for a person, and evaluated; the verdicts printed."""
    result = run(scenario, cfg)
    draw_encounter(result, picture, cfg)
    evaluation = evaluate(result, cfg)
    for verdict in evaluation.verdicts:
        print(verdict)
    return result, evaluation
