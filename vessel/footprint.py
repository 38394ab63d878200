"""The hull's footprint: a 5.0 m x 2.8 m rectangle about the control origin (thesis Table 2.1)."""

from __future__ import annotations

import numpy as np

from vessel.params import PARAMS, VesselParams


def footprint_body(p: VesselParams = PARAMS) -> np.ndarray:
    """Corners (x forward, y starboard), m, in order bow-starboard, stern-starboard, stern-port, bow-port."""
    hl, hb = p.geometry.length / 2, p.geometry.beam / 2
    return np.array([[hl, hb], [-hl, hb], [-hl, -hb], [hl, -hb]])


def footprint_ned(north, east, psi, p: VesselParams = PARAMS) -> np.ndarray:
    """Corners [north, east] of the footprint at a pose, (4, 2); at n poses given as arrays, (n, 4, 2)."""
    x, y = footprint_body(p).T
    north, east, psi = (np.asarray(a, float)[..., None] for a in (north, east, psi))
    c, s = np.cos(psi), np.sin(psi)
    return np.stack([north + c * x - s * y, east + s * x + c * y], axis=-1)
