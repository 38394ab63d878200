"""Paper F's motion primitives (§III-B, eqs. 10-11, Tables 1-2): one small OCP each, solved once.

    Primitive(name, length, chi, t, x, tau, water_work)   x (n, 6) at t (n,), in the primitive's frame
    load_primitives() -> tuple[Primitive, ...]             from the shipped cache, built if missing
    solve_primitive(name, length, chi) -> Primitive         the OCP of eqs. (10)-(11)

    python -m planners.transit.primitives                   rebuild the cache (data/primitives.npz)

Every primitive starts and ends at surge speed U_nom with v = r = 0, so they chain (Paper F §III-B).
They are solved without wind; the wind enters the search through the online edge cost (eq. 15).
"""

from __future__ import annotations

import logging
import math
from dataclasses import dataclass
from functools import cache
from pathlib import Path

import casadi as ca
import numpy as np

from planners.transit.config import BOUNDS, COLLOCATION_DEGREE, PRIMITIVE_STEP_S, PRIMITIVES
from planners.transit.cost import stage_cost, water_work
from planners.transit.model import bound_velocity_and_force, planning_dynamics
from planners.transit.transcription import Collocation, collocation_guess, discretize

CACHE_FILE = Path(__file__).with_name("data") / "primitives.npz"
log = logging.getLogger(__name__)


@dataclass(frozen=True)
class Primitive:
    name: str
    length: float  # m
    chi: float  # rad, turn angle (right positive)
    t: np.ndarray  # (n,) s
    x: np.ndarray  # (n, 6) [north, east, psi, u, v, r] from the origin, heading 0
    tau: np.ndarray  # (n, 3) [X, Y, N], the last repeated
    water_work: float  # J, eq. (16): the wind-free part of the edge cost

    @property
    def duration(self) -> float:
        return float(self.t[-1])

    @property
    def end(self) -> np.ndarray:
        """End pose [north, east, psi] in the primitive's frame."""
        return self.x[-1, :3]


def solve_primitive(name: str, length: float, chi: float) -> Primitive:
    """min int F dt s.t. x_dot = f(x, tau, 0), bounds (11b-e), x(0) = [0, 0, 0, U, 0, 0], x(t_f) =
    [L cos chi, L sin chi, chi, U, 0, 0], t_f = L / U_nom (Paper F eqs. 10-11)."""
    b = BOUNDS
    t_f = length / b.u_nom  # (11a)
    N = math.ceil(t_f / PRIMITIVE_STEP_S)
    end = [length * math.cos(chi), length * math.sin(chi), chi]
    opti = ca.Opti()
    X, T = opti.variable(6, N + 1), opti.variable(3, N)

    # ---- objective (Paper F eq. 12), no wind (10b)
    d = discretize(
        opti,
        Collocation(COLLOCATION_DEGREE),
        planning_dynamics,
        lambda x, tau, _wind: stage_cost(x, tau),
        X,
        T,
        t_f / N,
        ca.DM.zeros(2),
    )
    opti.minimize(d.objective)

    # ---- path constraints (11b-e): the box from start to end, monotone heading. A straight primitive's
    # box has no width across; it is left out, since the wind-free optimum is straight by symmetry and
    # zero-width bounds would be equality constraints that over-determine the NLP.
    north, east, psi = d.points[0, :], d.points[1, :], d.points[2, :]
    opti.subject_to(opti.bounded(min(0.0, end[0]), north, max(0.0, end[0])))
    if chi != 0.0:
        opti.subject_to(opti.bounded(min(0.0, end[1]), east, max(0.0, end[1])))
        opti.subject_to(opti.bounded(min(0.0, chi), psi, max(0.0, chi)))
    bound_velocity_and_force(opti, d.points, T)

    # ---- boundary conditions (11f-g)
    opti.subject_to(X[:, 0] == [0.0, 0.0, 0.0, b.u_nom, 0.0, 0.0])
    opti.subject_to(X[:, -1] == end + [b.u_nom, 0.0, 0.0])

    # ---- initial guess: the straight line from start to end pose at U_nom
    s = np.linspace(0.0, 1.0, N + 1)
    X_guess = np.vstack([s * end[0], s * end[1], s * chi, np.full_like(s, b.u_nom), 0 * s, 0 * s])
    opti.set_initial(X, X_guess)
    assert d.Xc is not None  # collocation
    opti.set_initial(d.Xc, collocation_guess(d, X_guess))
    opti.set_initial(T, np.tile([[340.0], [0.0], [0.0]], (1, N)))

    opti.solver("ipopt", {"print_time": False}, {"print_level": 0, "sb": "yes"})
    solution = opti.solve()
    x = np.asarray(solution.value(X)).T
    tau = np.asarray(solution.value(T)).T
    t = np.linspace(0.0, t_f, N + 1)
    return Primitive(name, length, chi, t, x, np.vstack([tau, tau[-1]]), water_work(x, t_f / N))


def build_cache(path: Path = CACHE_FILE) -> tuple[Primitive, ...]:
    primitives = []
    for i, (name, length, chi) in enumerate(PRIMITIVES):
        log.info(
            "motion primitive %d/%d: %s (%g m, %+.0f deg)", i + 1, len(PRIMITIVES), name, length, math.degrees(chi)
        )
        primitives.append(solve_primitive(name, length, chi))
    path.parent.mkdir(parents=True, exist_ok=True)
    arrays = {}
    for i, p in enumerate(primitives):
        arrays.update({f"{i}_t": p.t, f"{i}_x": p.x, f"{i}_tau": p.tau})
    np.savez_compressed(path, **arrays)
    return tuple(primitives)


@cache
def load_primitives(path: Path = CACHE_FILE) -> tuple[Primitive, ...]:
    """The primitives of Paper F Table 1, from the cache; built (a few seconds) on first use if missing."""
    if not path.exists():
        log.info("no motion-primitive cache at %s; solving the %d primitive OCPs", path, len(PRIMITIVES))
        return build_cache(path)
    data = np.load(path)
    return tuple(
        Primitive(
            name,
            length,
            chi,
            data[f"{i}_t"],
            data[f"{i}_x"],
            data[f"{i}_tau"],
            water_work(data[f"{i}_x"], float(data[f"{i}_t"][1])),
        )
        for i, (name, length, chi) in enumerate(PRIMITIVES)
    )


if __name__ == "__main__":
    logging.basicConfig(level=logging.INFO, format="%(message)s")
    for p in build_cache():
        print(
            f"{p.name:>20}: {p.duration:6.1f} s, water work {p.water_work / 3600:5.2f} Wh, "
            f"max |r| {np.degrees(np.abs(p.x[:, 5]).max()):.2f} deg/s"
        )
