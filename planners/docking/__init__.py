"""Docking and undocking: the convex-set MPC planner of Papers E and G (see mpc.py, ocp.py)."""

from planners.docking.config import DockingWeights, Transcription
from planners.docking.mpc import DockingMPC, DockingProblem

__all__ = ["DockingMPC", "DockingProblem", "DockingWeights", "Transcription"]
