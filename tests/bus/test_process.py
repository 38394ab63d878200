"""A vessel-side process stops on SIGTERM (what its supervisor's death sends it) whichever of its
threads the kernel hands the signal to."""

from __future__ import annotations

import ctypes
import os
import signal
import subprocess
from pathlib import Path

import pytest

from tests.utils.network import loopback_endpoint
from tests.utils.processes import component
from tests.utils.waiting import wait_for

_LIBC = ctypes.CDLL(None, use_errno=True)


def threads(pid: int) -> list[int]:
    return sorted(int(task.name) for task in Path(f"/proc/{pid}/task").iterdir())


@pytest.mark.parametrize("module", ["sim", "control", "navigation"])
def test_a_stop_signal_on_any_thread_stops_the_process(module):
    with component(module, env={"FERRY_ZENOH_LISTEN": loopback_endpoint()}) as process:
        wait_for(lambda: "milliampere" in process.log.read_text(), timeout_s=30, what=f"{module} running")
        worker = next(tid for tid in threads(process.pid) if tid != process.pid)
        assert _LIBC.tgkill(process.pid, worker, signal.SIGTERM) == 0, os.strerror(ctypes.get_errno())
        try:
            code = process.wait(timeout=10)
        except subprocess.TimeoutExpired:
            pytest.fail(f"python -m {module} still runs 10 s after a SIGTERM to its thread {worker}.")
        assert code == 0
