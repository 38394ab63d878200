"""Docking and undocking, replanned MPC-style from the measured state: Paper G §IV-V, Paper E §3-4.

    DockingProblem(harbour, goal, weights)        where to go (OMPL's problem definition)
    DockingMPC(problem, replan_period_s=10, transcription=Transcription())
        .due(now) -> bool                         is a replan due (every replan_period_s)
        .replan(now, eta, nu, obstacle_points) -> PlanResult
        .reference(now) -> Setpoint | None the plan to track, for the DP controller at 10 Hz
        .convex_set, .trajectory                  the set and the plan in use
    usable(solution) -> bool                      converged, or feasible at the iteration limit
    mapped(points, land) -> mask                  the obstacle points the map's coast explains
    aligned_rows(A, b, previous_A) -> (A, b)      a set's rows in the order of the previous set's faces

Each replan builds the convex set about the vessel from the map's edges and the current obstacle
points (lidar), takes it if the previous plan stays feasible in it (Paper G §IV-A), and solves the OCP
from the measured state (Paper G eq. 10e), warm-started from the previous solution shifted to now, the
set's faces kept in the rows they had (aligned_rows). A warm solve has an iteration budget: one that
spends it still gives its plan if that is feasible (usable). A failed solve keeps the previous
trajectory in use and reports the failure as the result's status.
Undocking is the same problem towards an undock pose. Pure: no I/O, no clock of its own.
"""

from __future__ import annotations

import math
import time
from dataclasses import dataclass, field

import numpy as np
import shapely
from shapely.geometry import MultiPolygon, Point

from maps import HarbourMap
from planners.convex_set import ConvexSet, accept_new_set, convex_set
from planners.docking import config
from planners.docking.config import DockingWeights, Transcription
from planners.docking.ocp import DockingOCP, OcpSolution
from planners.nlp import plan_status
from planners.symbolic import built_once
from planners.types import PlanResult, PlanStatus, Trajectory
from vessel.angles import wrap_angle
from vessel.footprint import footprint_ned
from vessel.params import PARAMS
from vessel.setpoint import Setpoint
from vessel.thrusters import thrust_matrix

NO_POINTS = np.empty((0, 2))


@dataclass(frozen=True)
class DockingProblem:
    """Bring the vessel to `goal` = [north, east, ψ] (m, rad) in `harbour`."""

    harbour: HarbourMap
    goal: np.ndarray
    weights: DockingWeights = field(default_factory=DockingWeights)


@built_once
def shared_ocp(weights: DockingWeights, transcription: Transcription) -> DockingOCP:
    """One built solver per weights and transcription: the goal and the set are its parameters."""
    return DockingOCP(weights, transcription)


class DockingMPC:
    def __init__(
        self,
        problem: DockingProblem,
        *,
        replan_period_s: float = config.REPLAN_PERIOD_S,
        transcription: Transcription = Transcription(),
    ):
        if not config.MIN_REPLAN_PERIOD_S <= replan_period_s <= transcription.horizon_s:
            raise ValueError(
                f"replan_period_s must lie in [{config.MIN_REPLAN_PERIOD_S}, {transcription.horizon_s}] s, "
                f"not {replan_period_s}."
            )
        self.problem, self.replan_period_s, self.transcription = problem, replan_period_s, transcription
        self.goal = np.asarray(problem.goal, dtype=float)
        self.convex_set: ConvexSet | None = None
        self.trajectory: Trajectory | None = None
        self._ocp = shared_ocp(problem.weights, transcription)
        self._solution: OcpSolution | None = None
        self._rows: np.ndarray | None = None  # the set's normals (A) in the order the last solve had them
        self._solved_at = -math.inf
        self._tried_at = -math.inf

    def due(self, now: float) -> bool:
        return now >= self._tried_at + self.replan_period_s

    def reference(self, now: float) -> Setpoint | None:
        return None if self.trajectory is None else self.trajectory.sample(now)

    def replan(self, now: float, eta, nu, obstacle_points=NO_POINTS) -> PlanResult:
        """One replan from the measured pose eta and body velocity nu; obstacle_points (P, 2) NED, e.g. lidar."""
        self._tried_at = now
        eta, nu = np.asarray(eta, float), np.asarray(nu, float)
        points = np.reshape(np.asarray(obstacle_points, float), (-1, 2))
        harbour = self.problem.harbour
        if not harbour.is_in_water(footprint_ned(*self.goal)):
            return PlanResult(
                PlanStatus.INVALID_GOAL,
                None,
                message="The goal pose's footprint is not in water; choose a pose clear of land.",
            )
        if not harbour.water.contains(Point(eta[0], eta[1])):
            return PlanResult(
                PlanStatus.INVALID_START,
                None,
                message="The vessel's position is not in water; the planner needs a start in the harbour.",
            )
        started = time.perf_counter()
        self.convex_set = self._next_set(now, eta[:2], unmapped_points(points, harbour))
        set_s = time.perf_counter() - started
        x0 = np.concatenate([self._continuous(now, eta), nu])
        A, b = _padded(self.convex_set, config.HALF_PLANES)
        if self._rows is not None:
            A, b = aligned_rows(A, b, self._rows)
        self._rows = A
        solution, solve_times = self._solve(now, x0, A, b)
        solve_times["convex_set_s"] = set_s
        if not usable(solution):
            status = plan_status(solution.return_status, solution.success)
            return PlanResult(
                status,
                None,
                solution.cost,
                solve_times=solve_times,
                message=f"The docking OCP failed ({solution.return_status}); the previous plan stays in use.",
            )
        self._solution, self._solved_at = solution, now
        self.trajectory = _trajectory(now, solution)
        status, message = self._judge(solution)
        return PlanResult(status, self.trajectory, solution.cost, self.trajectory.energy_wh, solve_times, message)

    def _next_set(self, now: float, seed: np.ndarray, points: np.ndarray) -> ConvexSet:
        """Paper G §IV-A: the new set if the previous plan stays feasible in it, else the current one.
        Choices: obstacle points are taken POINT_MARGIN_M nearer the vessel (their rows back off that much
        more than the map's); a current set that holds an obstacle point is replaced regardless, since an
        obstacle seen now outranks recursive feasibility."""
        towards = seed - points
        nearer = points + config.POINT_MARGIN_M * towards / np.linalg.norm(towards, axis=1, keepdims=True)
        candidate = convex_set(seed, self.problem.harbour.edges, nearer, k=config.HALF_PLANES, sigma=config.SIGMA)
        if self.convex_set is None or self.trajectory is None or self.convex_set.contains(points).any():
            return candidate
        ahead = self.trajectory.t >= now
        corners = footprint_ned(*self.trajectory.eta[ahead].T).reshape(-1, 2)
        return accept_new_set(self.convex_set, candidate, corners)

    def _continuous(self, now: float, eta: np.ndarray) -> np.ndarray:
        """The measured pose with its heading unwrapped next to the plan's, so the warm start holds."""
        if self.trajectory is None:
            return eta
        planned = self.trajectory.sample(now).eta[2]
        return np.array([eta[0], eta[1], planned + wrap_angle(eta[2] - planned)])

    def _solve(self, now: float, x0: np.ndarray, A: np.ndarray, b: np.ndarray) -> tuple[OcpSolution, dict[str, float]]:
        """Warm from the previous solution shifted by the time since it was solved; when that gives no
        usable plan, from its shifted primal with the cold start's options; cold when there is none."""
        times, previous = {}, None
        if self._solution is not None and now - self._solved_at < self.transcription.horizon_s:
            previous = self._solution, (now - self._solved_at) / self.transcription.step_s
            started = time.perf_counter()
            solution = self._ocp.solve(x0, self.goal, A, b, warm=previous[0], shift=previous[1])
            times["ocp_warm_s"] = time.perf_counter() - started
            if usable(solution):
                return solution, times
        started = time.perf_counter()
        solution = (
            self._ocp.solve(x0, self.goal, A, b)
            if previous is None
            else self._ocp.solve(x0, self.goal, A, b, warm=previous[0], shift=previous[1], duals=False)
        )
        times["ocp_cold_s"] = time.perf_counter() - started
        return solution, times

    def _judge(self, solution: OcpSolution) -> tuple[PlanStatus, str]:
        """EXACT if the plan ends at the goal, APPROXIMATE (saying how far short) if not."""
        end = solution.x[-1, :3]
        distance, heading = math.hypot(*(end[:2] - self.goal[:2])), abs(wrap_angle(end[2] - self.goal[2]))
        notes = (
            ""
            if solution.max_slack <= config.SLACK_TOLERANCE
            else f" It bends a constraint by {solution.max_slack:.3f}."
        )
        if not solution.success:
            notes += (
                f" It is the solver's iterate at its limit of {solution.iterations} iterations, feasible to "
                f"{solution.violation:.0e}; the next replan carries on from it."
            )
        position_tolerance, heading_tolerance = config.GOAL_TOLERANCE
        if distance <= position_tolerance and heading <= heading_tolerance:
            return PlanStatus.EXACT, notes.strip()
        return PlanStatus.APPROXIMATE, (
            f"The plan ends {distance:.2f} m and {math.degrees(heading):.1f} deg short of the "
            f"goal, which lies outside the reachable convex set.{notes}"
        )


def usable(solution: OcpSolution) -> bool:
    """Converged, or stopped at the iteration limit on a plan feasible to FEASIBILITY_TOL
    (config.WARM_MAX_ITERATIONS says why that is enough)."""
    return solution.success or (
        solution.return_status == "Maximum_Iterations_Exceeded" and solution.violation <= config.FEASIBILITY_TOL
    )


def unmapped_points(points: np.ndarray, harbour: HarbourMap) -> np.ndarray:
    """The obstacle points the map does not explain, thinned to one per grid cell (the nearest the
    vessel is not needed: any point of a cell stands for it). Choice: Paper G fuses map and lidar as a
    union, but a straight quay seen as hundreds of points gives as many non-redundant half-planes, and
    the K = 8 nearest then all come from one stretch of coast, dropping the map's other edges."""
    if not len(points):
        return points
    far = ~mapped(points, harbour.land)
    _, first = np.unique(np.floor(points[far] / config.POINT_CELL_M), axis=0, return_index=True)
    return points[far][np.sort(first)]


def mapped(points: np.ndarray, land: MultiPolygon) -> np.ndarray:
    """Per point (n, 2): the map's own coast explains it (within MAPPED_TOLERANCE_M of land)."""
    distance = np.asarray(shapely.distance(land, shapely.points(np.reshape(points, (-1, 2)))))
    return distance <= config.MAPPED_TOLERANCE_M


def _padded(convex: ConvexSet, rows: int) -> tuple[np.ndarray, np.ndarray]:
    """A and b backed off by the margin (rows are unit normals, Paper G §IV-A), with exactly `rows`
    rows: missing ones are 0ᵀp <= 1 (Paper G: a fixed K)."""
    A, b = np.zeros((rows, 2)), np.full(rows, config.INACTIVE_ROW_B_M)
    A[: len(convex.A)], b[: len(convex.b)] = convex.A[:rows], convex.b[:rows] - config.SET_MARGIN_M
    return A, b


def aligned_rows(A: np.ndarray, b: np.ndarray, previous_A: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """The rows reordered so that each face of the previous set keeps its row: the warm start's
    multipliers belong to rows, and a set generator lists its faces nearest first, so a face that the
    vessel moved away from would otherwise start with the multiplier of another (measured on the first
    replan off the quay when undocking: 20 iterations unconverged, then 17 more from the shifted primal;
    18 with the rows aligned)."""
    similarity = A @ previous_A.T  # cosines of unit normals; padding rows are 0
    order, free = np.full(len(A), -1), list(range(len(A)))
    for i, j in zip(*np.unravel_index(np.argsort(-similarity, axis=None), similarity.shape), strict=True):
        if similarity[i, j] < config.SAME_FACE_COS:
            break
        if i not in order and j in free:
            order[j] = i
            free.remove(j)
    rest = [i for i in range(len(A)) if i not in order]
    order[free] = rest
    return A[order], b[order]


def _trajectory(now: float, solution: OcpSolution) -> Trajectory:
    x = solution.x
    return Trajectory(
        t=now + solution.t,
        eta=x[:, :3],
        nu=x[:, 3:],
        nu_dot=solution.x_dot[:, 3:],
        tau=solution.forces @ thrust_matrix(PARAMS).T,
    )
