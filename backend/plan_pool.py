"""The API's plans in worker processes, at a lower CPU priority, with a bounded queue.

    PlanPool(workers, max_waiting, preload).run(fn, *args) -> fn(*args)   awaited; else PlannersUnavailable
    PlanPool.prebuild(build, steps)    start the workers now and run build(step) for each step, in turn
    PlanPool.ready, .built             whether (and how many of) those steps are done
    PlanPool.close()

A plan takes seconds of CPU: in the web server's process it would hold the GIL from the event loop (and,
where the vessel side runs in the same process, as in the API tests, from it), and two plans on threads
once crashed libcasadi (issue 16). So each runs in a worker process, forked on the first plan (or
prebuild step) from multiprocessing's fork server, a fresh interpreter that has imported the `preload`
modules once (not from the server itself, whose Zenoh and CasADi threads a fork would copy mid-flight).
A worker so starts in milliseconds, and a server never asked for a plan, nor to prebuild, never pays
for one. More than `max_waiting` plans waiting, or a worker that dies, is PlannersUnavailable (a 503
with a sentence and Retry-After); a dead worker's pool is replaced. A server that dies however it dies
(a crash, a `kill -9`) takes its workers and their fork server with it: neither notices on its own,
and a plan running on for nobody takes the CPU the vessel side shares.

`prebuild` builds a server's solvers ahead of its first plan (issue 20), one step a job, each submitted
when the one before is done: a plan asked for meanwhile queues behind the step under way only, and the
job itself forgives its deadline that wait (backend.plan_jobs). The steps run in whichever worker is
free (with PLAN_WORKERS = 1, in the one); a worker that replaces a dead one builds on demand.
"""

from __future__ import annotations

import asyncio
import logging
import multiprocessing
import os
import select
import signal
import threading
import time
from collections.abc import Callable, Sequence
from concurrent.futures import ProcessPoolExecutor
from concurrent.futures.process import BrokenProcessPool
from typing import TypeVar

from backend.core.config import PLAN_NICENESS, PLAN_RETRY_AFTER_S

T = TypeVar("T")
log = logging.getLogger(__name__)


class PlannersUnavailable(RuntimeError):
    """No plan now; try again in `retry_after_s` seconds."""

    def __init__(self, message: str, retry_after_s: int = PLAN_RETRY_AFTER_S):
        super().__init__(message)
        self.retry_after_s = retry_after_s


class PlanPool:
    def __init__(self, workers: int, max_waiting: int, preload: tuple[str, ...] = ()):
        self.workers, self.max_waiting, self.preload = workers, max_waiting, preload
        self._executor: ProcessPoolExecutor | None = None
        self._asked = 0  # plans submitted and not yet answered; read and written on the event loop only
        self._prebuild: asyncio.Task | None = None
        self.steps: tuple[str, ...] = ()
        """The prebuild's steps (none unless prebuild was called)."""
        self.built = 0
        """How many of the steps are done."""

    @property
    def asked(self) -> int:
        """Plans submitted and not yet answered (running or waiting)."""
        return self._asked

    @property
    def ready(self) -> bool:
        """No prebuild under way: every step built (or none asked for; plans then build their own)."""
        return self.built == len(self.steps)

    def prebuild(self, build: Callable[[str], object], steps: Sequence[str]) -> None:
        """Start the workers now and run build(step) for each step in turn, in the background of the
        event loop (call from it); build must pickle (a module-level function, or a partial of one)."""
        self.steps, self.built = tuple(steps), 0
        self._prebuild = asyncio.get_running_loop().create_task(self._build(build))

    async def _build(self, build: Callable[[str], object]) -> None:
        started = time.monotonic()
        for step in self.steps:
            executor = self._current()
            try:
                await asyncio.wrap_future(executor.submit(build, step))
            except BrokenProcessPool:
                self._replace(executor)  # the steps before are lost with it: their plans build on demand
            except Exception:  # a failed build is a plan's build later, not a server that never gets ready
                log.exception("building %s ahead failed; its first plan builds it", step)
            self.built += 1
        log.info("the API's planner solvers are built, in %.1f s", time.monotonic() - started)

    async def run(self, fn: Callable[..., T], *args) -> T:
        """fn(*args) in a worker; fn and its arguments must pickle (a module-level function)."""
        if self._asked >= self.workers + self.max_waiting:
            raise PlannersUnavailable(
                f"The planners are busy with {self._asked} requests; try again in {PLAN_RETRY_AFTER_S} s."
            )
        self._asked += 1
        executor = self._current()
        try:
            return await asyncio.wrap_future(executor.submit(fn, *args))
        except BrokenProcessPool as error:
            self._replace(executor)
            raise PlannersUnavailable(
                "The planner's worker process stopped during the plan and has been restarted; try again."
            ) from error
        finally:
            self._asked -= 1

    def _current(self) -> ProcessPoolExecutor:
        if self._executor is None:
            context = multiprocessing.get_context("forkserver")
            context.set_forkserver_preload(list(self.preload))  # only the fork server's first start reads it
            self._executor = ProcessPoolExecutor(
                self.workers,
                mp_context=context,
                initializer=_start_worker,
                initargs=(PLAN_NICENESS, logging.getLogger().getEffectiveLevel(), os.getpid()),
            )
        return self._executor

    def _replace(self, broken: ProcessPoolExecutor) -> None:
        """A broken pool runs nothing more: the next plan starts a new one (every waiting plan failed with it)."""
        if self._executor is broken:
            log.warning("a planner worker process died; starting a new one for the next plan")
            self._executor = None
            broken.shutdown(wait=False, cancel_futures=True)

    def close(self) -> None:
        """Stop the workers now, plans under way too: a server that stops answers no more of them."""
        if self._prebuild is not None:
            self._prebuild.cancel()
        executor, self._executor = self._executor, None
        if executor is not None:
            # ProcessPoolExecutor.terminate_workers is Python 3.14's; until then its process table.
            for process in list(executor._processes.values()):
                process.terminate()
            executor.shutdown(wait=True, cancel_futures=True)


def _start_worker(niceness: int, log_level: int, server_pid: int) -> None:
    """Each worker: a lower CPU priority than the vessel side's, the server's log level to stderr, and
    an end when the server's process ends."""
    os.nice(niceness)
    logging.basicConfig(level=log_level, format="%(asctime)s %(levelname)s planner-worker %(name)s: %(message)s")
    watch = threading.Thread(target=_end_with, args=(server_pid, os.getppid()), name="end-with-server", daemon=True)
    watch.start()


def _end_with(server_pid: int, fork_server_pid: int) -> None:
    """Wait for the server's process to end, then end the fork server (this worker's parent, unless
    another worker ended it first) and this worker."""
    try:
        select.select([os.pidfd_open(server_pid)], [], [])
    except ProcessLookupError:
        pass  # it ended before we looked
    if os.getppid() == fork_server_pid:
        os.kill(fork_server_pid, signal.SIGTERM)
    os._exit(0)
