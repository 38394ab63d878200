"""The planners' shared result types."""

import numpy as np
import pytest

from planners.types import PlanResult, PlanStatus, Trajectory


def _straight(speed=1.0, thrust=100.0):
    t = np.array([0.0, 1.0, 2.0])
    eta = np.column_stack([speed * t, np.zeros(3), np.array([3.1, 3.2, 3.3])])  # heading past pi, unwrapped
    nu = np.tile([speed, 0.0, 0.0], (3, 1))
    return Trajectory(t=t, eta=eta, nu=nu, nu_dot=np.zeros((3, 3)), tau=np.tile([thrust, 0.0, 0.0], (3, 1)))


def test_sample_interpolates_and_holds_the_ends():
    trajectory = _straight()
    np.testing.assert_allclose(trajectory.sample(0.5).eta, [0.5, 0.0, 3.15])
    np.testing.assert_allclose(trajectory.sample(-1.0).eta, trajectory.eta[0])
    np.testing.assert_allclose(trajectory.sample(5.0).eta, trajectory.eta[-1])


def test_length_duration_and_energy():
    trajectory = _straight(speed=2.0, thrust=180.0)
    assert trajectory.length_m == pytest.approx(4.0)
    assert trajectory.duration_s == pytest.approx(2.0)
    assert trajectory.energy_wh == pytest.approx(2.0 * 180.0 * 2.0 / 3600.0)  # |u| |X| t


@pytest.mark.parametrize("status", list(PlanStatus))
def test_a_result_is_usable_only_when_solved_with_a_trajectory(status):
    assert bool(PlanResult(status, _straight())) is (status in (PlanStatus.EXACT, PlanStatus.APPROXIMATE))
    assert not PlanResult(status, None)
