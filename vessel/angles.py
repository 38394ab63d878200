"""Heading arithmetic: ARCHITECTURE.md wraps headings to (-pi, pi]."""

from __future__ import annotations

import numpy as np


def wrap_angle(a):
    """Wrap to (-pi, pi]."""
    return np.pi - np.mod(np.pi - a, 2 * np.pi)
