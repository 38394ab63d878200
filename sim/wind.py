"""The world's wind: a mean speed and direction plus optional seeded gusts.

Gusts are a first-order Gauss-Markov process g on the speed, discretised exactly:
    g_{k+1} = a g_k + sigma sqrt(1 - a^2) w_k,   a = exp(-dt / T_g),   w_k ~ N(0, 1)
so the speed's standard deviation is sigma at any step size. Paper E's trial weather, 2-3 m/s with
rare 5 m/s gusts, is about speed=2.5, gust_std=1.0.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from sim.config import GUST_TIME_CONSTANT_S
from vessel.wind import wind_ne_from


@dataclass(frozen=True)
class WindSettings:
    speed: float = 0.0
    """mean speed, m/s"""
    from_angle: float = 0.0
    """direction it blows from, rad, clockwise from north"""
    gust_std: float = 0.0
    """m/s"""


class WindField:
    def __init__(self, settings: WindSettings, rng: np.random.Generator):
        self.settings = settings
        self._rng = rng
        self._gust = 0.0

    def step(self, dt: float) -> np.ndarray:
        """Advance the gusts by dt and return the air velocity [north, east] (m/s)."""
        s = self.settings
        if s.gust_std > 0.0:
            a = math.exp(-dt / GUST_TIME_CONSTANT_S)
            self._gust = a * self._gust + s.gust_std * math.sqrt(1.0 - a * a) * self._rng.standard_normal()
        return np.array(wind_ne_from(max(0.0, s.speed + self._gust), s.from_angle))
