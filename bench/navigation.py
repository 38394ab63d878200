"""Navigation and perception figures (issue 18), one section each:

    python -m bench.navigation [--transit paper-f]

- observer: the navigation observer on Paper H's Brattøra crossing in 3 m/s gusty wind with the
  default sensor noise, without and with two 3 m GNSS jumps (at 170 s and 660 s, 5 s each):
  position and heading error of the estimate (RMS and max) beside the raw GNSS's, and the speed error.
- perception: the lidar perception's time per scan (p50 and p95, wall and CPU) for a quay scan at
  Ravnkloa with a moored boat and at Brattøra, in 2 % rain (bench._perception).
- tracker: the AIS tracker's position error per target at 5 s and 10 s report periods
  (bench._tracking).

The crossing runs in lockstep with Paper G's docking MPC and, by default, the tests' stand-in
transit planner (tests/utils/planners.py), which is faster than Paper F's and leaves the figures
about the observer alone; `--transit paper-f` runs Paper F's.
"""

from __future__ import annotations

import argparse
import math
import os
import time
from collections.abc import Callable

import numpy as np

from bench import _perception, _tracking
from bench.crossing import LIMIT_S, SETTLE_S, planners_for
from bus import keys
from bus.messages import GnssFix, Nav
from bus.session import Bus
from maps.loader import load_map
from missions.trials import DOCK, START, TRANSIT, UNDOCK
from tests.utils.gnss_jumps import GUSTY_3, inject_jumps
from tests.utils.harness import Harness, V
from tests.utils.network import loopback_endpoint, peer_config
from vessel.angles import wrap_angle


def errors(estimates: list, truth: dict[float, Nav], since_t: float) -> tuple[np.ndarray, np.ndarray]:
    """Position (m) and heading (deg) errors of estimates or fixes against the true state at their instant."""
    pairs = [(e, truth[round(e.t, 1)]) for e in estimates if e.t >= since_t and round(e.t, 1) in truth]
    position = np.array([math.hypot(e.north - x.north, e.east - x.east) for e, x in pairs])
    heading = np.array([math.degrees(abs(wrap_angle(e.psi - x.psi))) for e, x in pairs])
    return position, heading


def rms(values: np.ndarray) -> float:
    return float(np.sqrt(np.mean(values**2)))


def row(name: str, position: np.ndarray, heading: np.ndarray) -> str:
    return (
        f"    {name:18s} position rms {rms(position):6.3f} m, max {position.max():6.3f} m;  "
        f"heading rms {rms(heading):6.3f} deg, max {heading.max():6.3f} deg"
    )


def crossing(transit: str, jumps: bool) -> None:
    harbour = load_map("brattora")
    with Bus(peer_config(listen=loopback_endpoint())) as bus:
        fixes: list[GnssFix] = []
        harness = Harness(bus, harbour, planners_for(harbour, transit), START, wind=GUSTY_3)
        bus.subscribe(keys.sensors_gnss(V), GnssFix, lambda _k, fix: fixes.append(fix))
        harness.run_for(SETTLE_S)
        mission = harness.runner.create_crossing(V, UNDOCK, TRANSIT, DOCK)
        wall = time.perf_counter()
        assert harness.runner.start(mission.id) is None and mission.started_t is not None
        if jumps:
            inject_jumps(harness, mission.started_t)
        harness.run_until(lambda: mission.terminal, limit_s=LIMIT_S, chunk_s=5.0)
        wall = time.perf_counter() - wall
        harness.close()
    truth = {round(x.t, 1): x for x in harness.truth}
    navs = [n for n in harness.navs if n.valid]
    speed = np.array(
        [
            abs(math.hypot(n.u, n.v) - math.hypot(truth[round(n.t, 1)].u, truth[round(n.t, 1)].v))
            for n in navs
            if n.t >= mission.started_t and round(n.t, 1) in truth
        ]
    )
    what = "two 3 m GNSS jumps" if jumps else "no jumps"
    print(
        f"  Paper H crossing with {what}: {mission.state}, {mission.history[-1].entered_t - mission.started_t:.0f} s "
        f"of sim time in {wall:.0f} s of wall time"
    )
    print(row("observer estimate", *errors(navs, truth, mission.started_t)))
    print(row("raw GNSS fixes", *errors(fixes, truth, mission.started_t)))
    print(f"    {'speed':18s} error rms {rms(speed):6.3f} m/s, max {speed.max():6.3f} m/s")


def observer(args: argparse.Namespace) -> None:
    print(f"Navigation observer, transit planner {args.transit}, load average {os.getloadavg()[0]:.1f} at the start")
    for jumps in (False, True):
        crossing(args.transit, jumps)


def perception(_args: argparse.Namespace) -> None:
    _perception.report()


def tracker(_args: argparse.Namespace) -> None:
    _tracking.report()


SECTIONS: list[Callable[[argparse.Namespace], None]] = [observer, perception, tracker]
"""The sections, in order, one function each, as the module docstring lists them."""


def main(argv: list[str] | None = None) -> None:
    parser = argparse.ArgumentParser(prog="python -m bench.navigation", description=(__doc__ or "").partition("\n")[0])
    parser.add_argument("--transit", choices=["paper-f", "stand-in"], default="stand-in")
    args = parser.parse_args(argv)
    for section in SECTIONS:
        section(args)


if __name__ == "__main__":
    main()
