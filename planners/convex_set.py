"""Convex permissible set around the vessel: Paper G §IV-A (Martinsen et al. 2020), eqs. (14)-(29).

    convex_set(seed, segments, points, *, k, sigma=None) -> ConvexSet     A @ p <= b, unit-normal rows
    accept_new_set(current, candidate, plan_corners) -> ConvexSet         the recursive-feasibility rule

An ellipse {p : (p - seed)' Σ (p - seed) <= r^2} grows about the seed until it touches obstacles:
each segment (map edge, ultrasonic) touches it at its closest point in the Σ-metric (eqs. 14-18), each
point (lidar) is its own contact point (§IV-B). The tangent half-plane at a contact point is
(p_ab - seed)' Σ p <= (p_ab - seed)' Σ p_ab (eqs. 19-22), scaled to a unit normal (eqs. 24-25) so
that b - A p is a distance in metres. Redundant half-planes are removed (eqs. 26-29) and the K with the
nearest contact points are kept: fewer rows, so an outer approximation of the full set (Paper G).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from maps.geometry import closest_points

K_DOCKING = 8   # Paper G Table 2
K_TRANSIT = 12  # Paper F: at most 12 half-spaces per corridor region

# ---- choices (not from the thesis)
FAR_M = 1e5               # a square this far from the seed bounds the set where no obstacle does
CONTACT_GRID_M = 1e-6     # contact points closer than this are one point
RAY_TOLERANCE_RAD = 1e-12  # dual points this close in angle are one ray; the nearer ones dropped shift
                           # a boundary by at most RAY_TOLERANCE_RAD * FAR_M = 0.1 um inside the far square
PLAN_TOLERANCE_M = 1e-3   # a previous plan may lie this far outside a new set (solver tolerance)

OCTAGON_DIRECTIONS = np.column_stack([np.cos(np.arange(8) * np.pi / 4), np.sin(np.arange(8) * np.pi / 4)])


@dataclass(frozen=True)
class ConvexSet:
    """{p : A p <= b}: rows are unit outward normals in NED (north, east), ordered by normal angle."""

    A: np.ndarray         # (M, 2), M <= K
    b: np.ndarray         # (M,) m
    seed: np.ndarray      # (2,) the ellipse centre, strictly inside
    contacts: np.ndarray  # (M, 2) the contact point p_ab of each row, on its boundary line

    def contains(self, points: np.ndarray, tolerance: float = 0.0) -> np.ndarray:
        """Per point (n, 2): inside, allowing `tolerance` metres outside each boundary."""
        return np.all(np.atleast_2d(points) @ self.A.T <= self.b + tolerance, axis=1)


def convex_set(seed: np.ndarray, segments: np.ndarray = np.empty((0, 2, 2)), points: np.ndarray = np.empty((0, 2)),
               *, k: int | None, sigma: np.ndarray | None = None) -> ConvexSet:
    """The K-nearest non-redundant tangent half-planes about `seed`; k=None keeps all non-redundant ones.

    segments (N, 2, 2) [[north, east], [north, east]]; points (P, 2); sigma the SPD matrix Σ (Paper G
    Table 2: I).
    """
    seed = np.asarray(seed, float)
    sigma = np.eye(2) if sigma is None else np.asarray(sigma, float)
    contacts = _distinct(np.concatenate([closest_points(seed, segments, sigma), np.reshape(points, (-1, 2))]))
    offset = contacts - seed
    distance_sq = np.einsum("ij,jk,ik->i", offset, sigma, offset)
    contacts, offset, distance_sq = contacts[distance_sq > 0], offset[distance_sq > 0], distance_sq[distance_sq > 0]
    gradient = offset @ sigma
    A = gradient / np.linalg.norm(gradient, axis=1, keepdims=True)
    b = np.einsum("ij,ij->i", A, contacts)
    kept = non_redundant(A, b, seed)
    if k is not None:
        kept = kept[np.sort(np.argsort(distance_sq[kept], kind="stable")[:k])]
    return ConvexSet(A=A[kept], b=b[kept], seed=seed, contacts=contacts[kept])


def non_redundant(A: np.ndarray, b: np.ndarray, seed: np.ndarray) -> np.ndarray:
    """Indices, in order of normal angle, of the rows of A p <= b that bound the set (Paper G eqs. 26-29).

    Row i is needed iff its dual point d_i = A_i / (b_i - A_i seed) is a vertex of the convex hull of all
    dual points (Paper G, via qhull). In 2-D: sorted by angle about the origin, one point per ray, the
    dual points form a star-shaped polygon, and a reflex vertex of it is never a hull vertex, so peeling
    reflex vertices until none is left leaves the hull. A far square keeps the origin strictly inside.
    """
    far_A = np.array([[1.0, 1.0], [-1.0, 1.0], [-1.0, -1.0], [1.0, -1.0]]) / np.sqrt(2)
    A_all = np.concatenate([A, far_A])
    dual = A_all / (np.concatenate([b, far_A @ seed + FAR_M]) - A_all @ seed)[:, None] + 0.0  # no -0.0
    radius_sq = np.einsum("ij,ij->i", dual, dual)
    candidates = np.flatnonzero(radius_sq >= _inner_radius(dual) ** 2)
    hull = _farthest_per_ray(candidates, np.arctan2(dual[candidates, 1], dual[candidates, 0]), radius_sq[candidates])
    while True:
        vertex = dual[hull]
        into, out_of = vertex - np.roll(vertex, 1, axis=0), np.roll(vertex, -1, axis=0) - vertex
        convex = into[:, 0] * out_of[:, 1] - into[:, 1] * out_of[:, 0] > 0
        if convex.all():
            return hull[hull < len(A)]
        hull = hull[convex]


def _farthest_per_ray(indices: np.ndarray, angle: np.ndarray, radius_sq: np.ndarray) -> np.ndarray:
    """The farthest point of each ray from the origin, in order of angle. A nearer point on a ray is
    inside the hull, and with two of them beside the farthest its turn would be rounding noise."""
    by_angle = np.argsort(angle)
    ray = np.cumsum(np.r_[0, np.diff(angle[by_angle]) > RAY_TOLERANCE_RAD])
    if angle[by_angle[0]] + 2 * np.pi - angle[by_angle[-1]] <= RAY_TOLERANCE_RAD:
        ray[ray == ray[-1]] = 0
    farthest_first = by_angle[np.lexsort((-radius_sq[by_angle], ray))]
    first_of_ray = np.r_[True, np.diff(np.sort(ray)) > 0]
    return indices[farthest_first[first_of_ray]]


def _inner_radius(dual: np.ndarray) -> float:
    """The radius of a disc about the origin inside the dual hull, from the octagon of the extreme dual
    points in eight directions (Akl-Toussaint). Dual points inside it are not hull vertices; in the primal
    this says the set lies within 1/radius of the seed, so farther contacts cannot cut it."""
    octagon = dual[np.argmax(dual @ OCTAGON_DIRECTIONS.T, axis=0)]
    edge = np.roll(octagon, -1, axis=0) - octagon
    length = np.hypot(edge[:, 0], edge[:, 1])
    origin_side = (edge[:, 1] * octagon[:, 0] - edge[:, 0] * octagon[:, 1])[length > 0] / length[length > 0]
    return max(float(origin_side.min()), 0.0)


def _distinct(points: np.ndarray) -> np.ndarray:
    """One of each point found twice (a polygon vertex is the contact point of both its edges). Two
    copies of a row would look collinear to the peeling and neither would survive it; points on distinct
    grid cells are far enough apart for its turn signs to be exact."""
    cell = np.round(points / CONTACT_GRID_M)
    _, first = np.unique(cell[:, 0] + 1j * cell[:, 1], return_index=True)
    return points[np.sort(first)]


def accept_new_set(current: ConvexSet, candidate: ConvexSet, plan_corners: np.ndarray) -> ConvexSet:
    """Paper G §IV-A: take the new set only if the previous plan (its footprint corners, (n, 2)) stays
    feasible in it, which keeps the replanning recursively feasible."""
    return candidate if candidate.contains(plan_corners, PLAN_TOLERANCE_M).all() else current
