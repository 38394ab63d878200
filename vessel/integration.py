"""Time integration shared by the simulator's plant and the planners' transcriptions.

    rk4_step(f, x, h) -> x(t + h)     one classical Runge-Kutta step of x_dot = f(x)

f is a closure over whatever is held over the step (inputs, wind); x may be a numpy array or a
CasADi expression, so the same step integrates the plant (sim/) and builds shooting constraints
(planners/).
"""

from __future__ import annotations

from collections.abc import Callable


def rk4_step(f: Callable, x, h):
    """x + h/6 (k1 + 2 k2 + 2 k3 + k4), the classical fourth-order Runge-Kutta step."""
    k1 = f(x)
    k2 = f(x + h / 2 * k1)
    k3 = f(x + h / 2 * k2)
    k4 = f(x + h * k3)
    return x + h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
