"""Navigation output: the vessel's true state as a GNSS/INS would report it, with seeded noise."""

from __future__ import annotations

import numpy as np

from bus.messages import Nav
from sim.config import GnssNoise
from sim.plant import SimState
from vessel.angles import wrap_angle


def measure(t: float, state: SimState, noise: GnssNoise, rng: np.random.Generator) -> Nav:
    """One navigation message at time t; noise is drawn only where its deviation is non-zero, so a
    noiseless run consumes no random numbers and stays identical when noise is added elsewhere."""

    def noisy(values: np.ndarray, std: float) -> np.ndarray:
        return values + rng.normal(0.0, std, values.shape) if std > 0.0 else values

    north, east = noisy(state.eta[:2], noise.position_m)
    psi = wrap_angle(noisy(state.eta[2:3], noise.heading_rad)[0])
    u, v = noisy(state.nu[:2], noise.velocity_m_s)
    return Nav(t=t, north=north, east=east, psi=psi, u=u, v=v, r=state.nu[2])
