"""A simulated 2-D lidar: rays cast against obstacle segments (land edges, traffic hulls).

    Lidar(config).scan(eta, segments, rng) -> LidarScan(angles, ranges, points_ned)

Rays leave the vessel's control origin at body-frame bearings from -pi in `step`s (clockwise from
the bow, as headings are). A ray o + t d meets the segment a + u (b - a) at

    t = (w x e) / (d x e),  u = (w x d) / (d x e),  with w = a - o, e = b - a,

and returns the nearest t in (0, range_max] with 0 <= u <= 1. Returns get Gaussian range noise and
random dropouts; an option adds spurious near returns, the raindrop Paper G (§V-B, t = 25.8 s in E1)
saw as an obstacle.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cached_property

import numpy as np

from maps.geometry import closest_points


@dataclass(frozen=True)
class LidarConfig:
    """Every value here is a choice: the thesis names the sensor (Velodyne VLP-16, Paper G Table 1)
    but not how it was used, and the mount offset is not given, so the lidar sits at the control origin."""

    range_max: float = 100.0  # m (issue 4)
    step: float = np.radians(0.2)  # rad between rays (issue 4)
    range_noise_std: float = 0.03  # m, the VLP-16 datasheet's +-3 cm
    dropout_probability: float = 0.0  # per ray: no return
    # Per ray: a near return from rain instead (PUT /sim/sensors' lidar_rain_rate). Dry by default:
    # Paper G's trials met one spurious return in one run (E1 at 25.8 s), too rare to call a rate;
    # rain is a condition an operator or a test sets (the lidar docking test: 0.02).
    spurious_probability: float = 0.0
    spurious_range: tuple[float, float] = (0.5, 5.0)  # m, where such a return lies (uniform)


@dataclass(frozen=True)
class LidarScan:
    angles: np.ndarray  # (n,) rad, body-frame bearing of each ray
    ranges: np.ndarray  # (n,) m, nan where a ray has no return
    points_ned: np.ndarray  # (m, 2) [north, east] of the returns, in ray order


class Lidar:
    def __init__(self, config: LidarConfig = LidarConfig()):
        self.config = config

    @cached_property
    def angles(self) -> np.ndarray:
        return np.arange(-np.pi, np.pi, self.config.step)

    def scan(self, eta: np.ndarray, segments: np.ndarray, rng: np.random.Generator) -> LidarScan:
        """One scan from pose eta = [north, east, psi] against segments (N, 2, 2) [[north, east], [north, east]]."""
        c = self.config
        origin = np.asarray(eta[:2], float)
        bearing = eta[2] + self.angles
        direction = np.column_stack([np.cos(bearing), np.sin(bearing)])
        ranges = cast(origin, direction, _within(origin, segments, c.range_max), c.range_max)
        ranges = ranges + rng.normal(0.0, c.range_noise_std, ranges.shape)
        spurious = rng.random(ranges.shape) < c.spurious_probability
        ranges[spurious] = rng.uniform(*c.spurious_range, np.count_nonzero(spurious))
        ranges[rng.random(ranges.shape) < c.dropout_probability] = np.nan
        hit = np.isfinite(ranges)
        return LidarScan(angles=self.angles, ranges=ranges, points_ned=origin + ranges[hit, None] * direction[hit])


def cast(origin: np.ndarray, direction: np.ndarray, segments: np.ndarray, range_max: float) -> np.ndarray:
    """Nearest hit per ray (n,), m, nan where nothing lies within range_max; directions are unit vectors."""
    w = segments[:, 0] - origin
    e = segments[:, 1] - segments[:, 0]
    d_cross_e = np.outer(direction[:, 0], e[:, 1]) - np.outer(direction[:, 1], e[:, 0])
    with np.errstate(divide="ignore", invalid="ignore"):
        t = (w[:, 0] * e[:, 1] - w[:, 1] * e[:, 0]) / d_cross_e
        u = (np.outer(direction[:, 1], w[:, 0]) - np.outer(direction[:, 0], w[:, 1])) / d_cross_e
    t[~((t > 0) & (u >= 0) & (u <= 1))] = np.inf
    nearest = t.min(axis=1, initial=np.inf)
    return np.where(nearest <= range_max, nearest, np.nan)


def _within(origin: np.ndarray, segments: np.ndarray, reach: float) -> np.ndarray:
    """The segments that come within `reach` of the origin: no other can be hit."""
    offset = closest_points(origin, segments) - origin
    return segments[np.einsum("ij,ij->i", offset, offset) <= reach**2]
