"""Paper H's field trial near Brattøra, Trondheim, 30 Sep 2020: the poses of its Table III, in the
map's NED frame (m) with headings in radians. The crossing undocks, transits out of the harbour,
turns on the spot, transits back and docks with its back to the breakwater quay."""

from __future__ import annotations

import math

START = (24.0, 31.0, math.radians(-80.0))
UNDOCK = (80.0, -10.0, math.radians(-135.0))
TRANSIT_1 = (-155.0, -430.0, math.radians(0.0))
REORIENT = (-155.0, -430.0, math.radians(180.0))
TRANSIT_2 = (30.0, -70.0, math.radians(45.0))
DOCK = (51.71, -74.60, math.radians(138.7))
TRANSIT = [TRANSIT_1, REORIENT, TRANSIT_2]
"""The crossing's transit poses: a pose at the position of the one before is Reorient (missions.legs)."""
