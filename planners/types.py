"""The planners' shared result types (OMPL's triad: problem, planner, result; STYLE.md).

    PlanStatus                       how a planning query ended (planners.nlp.plan_status for a solve's)
    Trajectory(t, eta, nu, nu_dot, tau)   a planned motion; .sample(t) -> vessel.setpoint.Setpoint
    PlanResult(status, trajectory, cost, energy_wh, solve_times, message)   bool(result): a usable plan

NED, SI and radians throughout; headings in a trajectory are continuous (not wrapped), so that
interpolating between samples never turns the long way round.
"""

from __future__ import annotations

import enum
from dataclasses import dataclass, field

import numpy as np

from vessel.setpoint import Setpoint

JOULES_PER_WH = 3600.0


class PlanStatus(enum.Enum):
    EXACT = "exact"  # solved to the goal
    APPROXIMATE = "approximate"  # a usable plan that stops short of the goal (e.g. the goal is infeasible)
    TIMEOUT = "timeout"  # the deadline or iteration limit came first
    INFEASIBLE = "infeasible"  # no plan exists, or the solver found none
    INVALID_START = "invalid_start"  # the start pose is on land, outside the map or otherwise unusable
    INVALID_GOAL = "invalid_goal"  # likewise the goal
    CRASH = "crash"  # the planner raised; the message says what

    @property
    def usable(self) -> bool:
        return self in (PlanStatus.EXACT, PlanStatus.APPROXIMATE)


@dataclass(frozen=True)
class Trajectory:
    """Samples of a planned motion at increasing times t (s, the clock the planner was given)."""

    t: np.ndarray  # (N,) s
    eta: np.ndarray  # (N, 3) north, east (m), psi (rad, continuous)
    nu: np.ndarray  # (N, 3) u, v (m/s), r (rad/s)
    nu_dot: np.ndarray  # (N, 3) m/s², m/s², rad/s²
    tau: np.ndarray  # (N, 3) X, Y (N), N (N m): the generalised control force

    @property
    def duration_s(self) -> float:
        return float(self.t[-1] - self.t[0])

    @property
    def length_m(self) -> float:
        return float(np.sum(np.hypot(*np.diff(self.eta[:, :2], axis=0).T)))

    @property
    def energy_wh(self) -> float:
        """∫ |nu|ᵀ|tau| dt, the mechanical work of the thrusters (Paper F eq. 12, read as |ν|ᵀ|τ|)."""
        power = np.sum(np.abs(self.nu) * np.abs(self.tau), axis=1)
        return float(np.sum(0.5 * (power[1:] + power[:-1]) * np.diff(self.t)) / JOULES_PER_WH)

    def sample(self, t: float) -> Setpoint:
        """Linear interpolation between samples. Before the start, the first state; from the end on, the
        end pose held, at rest and unaccelerated: a plan's last acceleration (a collocation end's braking)
        would otherwise stay in the DP's feed-forward and cancel its pull towards the pose."""
        if t >= self.t[-1]:
            return Setpoint(eta=self.eta[-1].copy(), nu=np.zeros(3), nu_dot=np.zeros(3))
        t = float(max(t, self.t[0]))

        def at(values: np.ndarray) -> np.ndarray:
            return np.array([np.interp(t, self.t, column) for column in values.T])

        return Setpoint(eta=at(self.eta), nu=at(self.nu), nu_dot=at(self.nu_dot))


@dataclass(frozen=True)
class PlanResult:
    status: PlanStatus
    trajectory: Trajectory | None
    cost: float = float("nan")
    energy_wh: float = float("nan")
    solve_times: dict[str, float] = field(default_factory=dict)  # "<stage>_s" -> wall seconds ("_cpu_s": CPU)
    message: str = ""  # one sentence on what went wrong, empty when all is well

    def __bool__(self) -> bool:
        """A usable plan: solved (exactly or approximately) and carrying a trajectory."""
        return self.status.usable and self.trajectory is not None
