"""The hull's footprint: a 5.0 m x 2.8 m rectangle about the control origin (thesis Table 2.1)."""

from __future__ import annotations

import numpy as np

from vessel.params import PARAMS, VesselParams


def footprint_body(p: VesselParams = PARAMS) -> np.ndarray:
    """Corners (x forward, y starboard), m, in order bow-starboard, stern-starboard, stern-port, bow-port."""
    hl, hb = p.geometry.length / 2, p.geometry.beam / 2
    return np.array([[hl, hb], [-hl, hb], [-hl, -hb], [hl, -hb]])


def footprint_ned(north: float, east: float, psi: float, p: VesselParams = PARAMS) -> np.ndarray:
    """Corners [north, east] of the footprint at a pose."""
    c, s = np.cos(psi), np.sin(psi)
    R = np.array([[c, -s], [s, c]])
    return footprint_body(p) @ R.T + np.array([north, east])
