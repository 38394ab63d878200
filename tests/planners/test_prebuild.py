"""planners.prebuild builds the very solvers the planners' defaults use (issue 20): after its steps, a
docking MPC and a colav planner build nothing (a transit class: tests/backend/test_prebuild.py)."""

from __future__ import annotations

import pytest

from maps import load_map
from planners import prebuild
from planners.colav import ColavPlanner, midlevel
from planners.docking import DockingMPC, DockingProblem, mpc


def refuse_to_build(*_args, **_kwargs):
    raise AssertionError("a planner built a solver that the prebuild should have built")


def test_prebuilt_docking_and_colav_solvers_are_the_planners_own(monkeypatch):
    harbour = load_map("brattora")
    for step in ("docking", "colav"):
        prebuild.build(harbour, step)
    monkeypatch.setattr(mpc, "DockingOCP", refuse_to_build)
    monkeypatch.setattr(midlevel, "MidLevelOCP", refuse_to_build)
    DockingMPC(DockingProblem(harbour, harbour.berths["breakwater_quay"].eta))
    ColavPlanner(water=harbour.water)


def test_an_unknown_step_is_refused_with_the_steps():
    with pytest.raises(ValueError, match="No prebuild step 'tugboat'; the steps are docking, colav, transit tables"):
        prebuild.build(load_map("brattora"), "tugboat")
