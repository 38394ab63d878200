"""The first plan after `make run` reports its planners ready, against later plans of the same leg (issue 20).

    python -m bench.first_plan [--later 3] [--compare]

Starts `make run`'s shape (backend/run.py) with the solvers built at start-up (FERRY_PREBUILD_PLANNERS)
and times how long until GET /health says `planners_ready`; then asks POST /plans/transit for each
Paper H leg and POST /plans/docking for bench.docking's docking from 43 m, each once and then `--later`
times more, timed at this client (wall s, the HTTP hop included). Per plan: the first's wall seconds,
the later ones' median, their ratio (goal: at most 1.5) and the first's build_s as the server reports
it. `--compare` runs the same with the prebuild off, the shape before issue 20, where a first plan
builds its own solvers. The load average is printed: on a shared machine read the ratios.
"""

from __future__ import annotations

import argparse
import math
import os
import statistics
import subprocess
import sys
import time

import httpx

from bench.docking import START as DOCKING_START
from bench.transit import LEGS
from maps import load_map

PORT, ZENOH = 18775, "tcp/127.0.0.1:17775"
TOKEN = "bench"
RATIO_GOAL = 1.5  # issue 20: a first plan at most 1.5x a later one of the same leg
READY_TIMEOUT_S = 900.0


def pose(north: float, east: float, heading_deg: float) -> dict:
    return {"north": north, "east": east, "heading_deg": heading_deg}


def requests() -> dict[str, tuple[str, dict]]:
    """Each plan by name: its path and body."""
    plans = {
        f"transit, Paper H {name}": ("/plans/transit", {"map": "brattora", "start": pose(*a), "goal": pose(*b)})
        for name, (a, b) in LEGS.items()
    }
    (north, east, psi), (n, e, p) = DOCKING_START, load_map("brattora").berths["breakwater_quay"].eta
    plans["docking from 43 m"] = (
        "/plans/docking",
        {"map": "brattora", "start": pose(north, east, math.degrees(psi)), "goal": pose(n, e, math.degrees(p))},
    )
    return plans


def main(later: int = 3, compare: bool = False) -> None:
    for prebuild in (True, False) if compare else (True,):
        measure(prebuild, later)


def measure(prebuild: bool, later: int) -> None:
    env = {
        **os.environ,
        "FERRY_PORT": str(PORT),
        "FERRY_ZENOH_LISTEN": ZENOH,
        "FERRY_VISER_PORT": "0",
        "FERRY_OPERATOR_TOKEN": TOKEN,
        "FERRY_OBSERVER_TOKEN": TOKEN + "-obs",
        "FERRY_LOG_LEVEL": "warning",
        "FERRY_DATA_DIR": "/tmp/ferry-bench-first-plan",
        "FERRY_PREBUILD_PLANNERS": str(prebuild).lower(),
    }
    started = time.monotonic()
    backend = subprocess.Popen([sys.executable, "-m", "backend.run"], env=env, stdout=subprocess.DEVNULL)
    try:
        with httpx.Client(
            base_url=f"http://127.0.0.1:{PORT}/api/v1", headers={"Authorization": f"Bearer {TOKEN}"}
        ) as api:
            up_s, ready_s = wait_ready(api, started)
            print(
                f"prebuild {'on' if prebuild else 'off'}: up after {up_s:.1f} s, planners ready after {ready_s:.1f} s "
                f"(load average {os.getloadavg()[0]:.1f})",
                flush=True,
            )
            for name, (path, body) in requests().items():
                first, first_build = timed(api, path, body)
                times = [timed(api, path, body)[0] for _ in range(later)]
                median = statistics.median(times)
                verdict = "ok" if first <= RATIO_GOAL * median else f"over {RATIO_GOAL}x"
                built = "" if first_build is None else f"  first's build_s {first_build:5.2f}"
                print(
                    f"  {name:28s} first {first:6.2f} s  later median {median:6.2f} s (n={later})  "
                    f"ratio {first / median:4.2f} ({verdict}){built}",
                    flush=True,
                )
    finally:
        backend.terminate()
        backend.wait(timeout=30)


def wait_ready(api: httpx.Client, started: float) -> tuple[float, float]:
    """Wall seconds from the start until GET /health answers, and until it says planners_ready."""
    up_s = None
    while time.monotonic() - started < READY_TIMEOUT_S:
        try:
            health = api.get("/health", timeout=1.0).json()
        except httpx.TransportError:
            time.sleep(0.2)
            continue
        up_s = up_s if up_s is not None else time.monotonic() - started
        if health["planners_ready"]:
            return up_s, time.monotonic() - started
        time.sleep(0.2)
    raise RuntimeError(f"the planners were not ready within {READY_TIMEOUT_S:g} s")


def timed(api: httpx.Client, path: str, body: dict) -> tuple[float, float | None]:
    """One plan's wall seconds at this client, and its build_s (transit; docking does not say)."""
    asked = time.monotonic()
    response = api.post(path, json=body, timeout=300.0)
    wall = time.monotonic() - asked
    response.raise_for_status()
    plan = response.json()
    if plan["status"] != "exact":
        raise RuntimeError(f"{path} answered {plan['status']}: {plan.get('message')}")
    return wall, plan["stages"]["build_s"] if "stages" in plan else None


if __name__ == "__main__":
    parser = argparse.ArgumentParser(prog="python -m bench.first_plan", description=(__doc__ or "").partition("\n")[0])
    parser.add_argument("--later", type=int, default=3, help="later plans of each leg, after the first")
    parser.add_argument("--compare", action="store_true", help="also run with the prebuild off")
    args = parser.parse_args()
    main(args.later, args.compare)
