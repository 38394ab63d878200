"""The observer fed from the simulator's own sensor models along a manoeuvring run of the plant, in
the test's process (no bus): what it estimates beside what is true."""

from __future__ import annotations

import math
from collections.abc import Callable
from dataclasses import dataclass, field

import numpy as np

from bus.messages import GnssFix, ImuSample, Nav
from navigation.gate import Said
from navigation.observer import Observer
from sim.config import SensorSettings
from sim.plant import Plant, SimState, ThrusterCmd
from sim.sensors import gnss, imu, truth
from vessel.angles import wrap_angle

STEP_S, PERIOD_S = 0.05, 0.1

Tamper = Callable[[float, GnssFix, ImuSample], tuple[GnssFix, ImuSample]]
"""What a fault makes of one instant's sensors."""


def command(t: float) -> ThrusterCmd:
    """Ahead at about 1 m/s with a slow weave of the pods: the hull accelerates, turns and sways."""
    swing = 0.4 * math.sin(2 * math.pi * t / 40.0)
    return ThrusterCmd(force=(120.0, 120.0), azimuth=(swing, -swing))


@dataclass
class Sailing:
    t: list[float] = field(default_factory=list)
    navs: list[Nav | None] = field(default_factory=list)
    truths: list[Nav] = field(default_factory=list)
    fixes: list[GnssFix] = field(default_factory=list)
    said: list[tuple[float, Said]] = field(default_factory=list)

    def position_error(self) -> np.ndarray:
        return np.array([math.hypot(n.north - x.north, n.east - x.east) for n, x in self.pairs()])

    def heading_error(self) -> np.ndarray:
        return np.array([abs(wrap_angle(n.psi - x.psi)) for n, x in self.pairs()])

    def speed_error(self) -> np.ndarray:
        return np.array([math.hypot(n.u - x.u, n.v - x.v) for n, x in self.pairs()])

    def pairs(self) -> list[tuple[Nav, Nav]]:
        """(estimate, truth) wherever the estimate is navigation (valid)."""
        return [(n, x) for n, x in zip(self.navs, self.truths, strict=True) if n is not None and n.valid]

    def messages(self, level: str | None = None) -> list[str]:
        return [text for _t, (lvl, text) in self.said if level is None or lvl == level]


def sail(
    duration_s: float,
    sensors: SensorSettings = SensorSettings(),
    tamper: Tamper | None = None,
    seed: int = 1,
    observer: Observer | None = None,
) -> Sailing:
    plant, rng, observer = Plant(), np.random.default_rng(seed), observer or Observer()
    state = SimState(eta=np.array([0.0, 0.0, 0.3]))
    run = Sailing()
    first = gnss(0.0, state, sensors, rng, restart=True)
    nav, said = observer.step(0.0, first, None)
    run.t.append(0.0), run.navs.append(nav), run.truths.append(truth(0.0, state)), run.fixes.append(first)
    run.said += [(0.0, s) for s in said]
    before = state
    for k in range(1, round(duration_s / PERIOD_S) + 1):
        t = k * PERIOD_S
        for _ in range(round(PERIOD_S / STEP_S)):
            state = plant.step(state, command(t), np.zeros(2), STEP_S)
        fix, sample = gnss(t, state, sensors, rng, restart=False), imu(t, state, before, PERIOD_S, sensors, rng)
        before = state
        if tamper is not None:
            fix, sample = tamper(t, fix, sample)
        nav, said = observer.step(t, fix, sample)
        run.t.append(t), run.navs.append(nav), run.truths.append(truth(t, state)), run.fixes.append(fix)
        run.said += [(t, s) for s in said]
    return run
