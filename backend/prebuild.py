"""The solvers a server's plans will need, built at start-up in the background (issue 20), when
Settings.prebuild_planners is on (FERRY_PREBUILD_PLANNERS: on by default, so for `make run` and
docker-compose; the test suite's apps have it off unless a test turns it on).

    Prebuild(map_id, pool)     start both builds of planners.prebuild's steps (call from the event loop)
        .ready -> bool         both done
        .detail -> str         how far each has come, for GET /health
        .close()

Two sets, because plans run in two places: the mission runner's on threads of this process
(missions.planning), the API's in the plan pool's worker (backend.plan_pool, at PLAN_NICENESS). This
process's are built on one thread, so on at most one core, at the process's own priority; CasADi
releases the GIL while it builds (the event loop's longest wait during a class's build was 13 ms).
Each builder takes planners.symbolic's lock for one step, so a runner's plan (a transit, a docking
replan, a colav step) asked for meanwhile waits for the step under way, and its transit planner
counts that wait as build time, not against its deadline. That is why this thread is not niced: a
step built at low priority on a busy machine holds the lock for as long as the busy ones let it (a
priority inversion), and a crossing's first plan waited minutes for it (the e2e tests' transit, with
a browser and the simulator at x4 beside it).
"""

from __future__ import annotations

import functools
import logging
import threading
import time

from backend import plan_jobs
from backend.plan_pool import PlanPool
from maps import load_map
from planners import prebuild as prebuilt

log = logging.getLogger(__name__)


class Prebuild:
    def __init__(self, map_id: str, pool: PlanPool):
        self.map_id, self.pool = map_id, pool
        self.built = 0  # of planners.prebuild.STEPS, in this process
        self._stop = threading.Event()
        pool.prebuild(functools.partial(plan_jobs.prebuild, map_id), prebuilt.STEPS)
        self._thread = threading.Thread(target=self._run, name="planner-prebuild", daemon=True)
        self._thread.start()

    @property
    def ready(self) -> bool:
        return self.built == len(prebuilt.STEPS) and self.pool.ready

    @property
    def detail(self) -> str:
        steps = len(prebuilt.STEPS)
        return f"solvers built: {self.built} of {steps} for the runner, {self.pool.built} of {steps} for the API"

    def close(self) -> None:
        """Build no further step (the one under way ends with the process, or finishes first)."""
        self._stop.set()

    def _run(self) -> None:
        harbour, started = load_map(self.map_id), time.monotonic()
        for step in prebuilt.STEPS:
            if self._stop.is_set():
                return
            try:
                prebuilt.build(harbour, step)
            except Exception:  # a failed build is a plan's build later, not a server that never gets ready
                log.exception("building %s ahead failed; its first plan builds it", step)
            self.built += 1
        log.info("the runner's planner solvers are built, in %.1f s", time.monotonic() - started)
