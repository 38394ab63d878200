"""The plan pool's workers and their fork server end with the server's process, however it ends."""

from __future__ import annotations

import signal
import subprocess
import sys
from pathlib import Path

from tests.utils.processes import ROOT
from tests.utils.waiting import wait_for

SERVER = """
import asyncio, os, time
from backend.plan_pool import PlanPool
pool = PlanPool(1, 0)
print(asyncio.run(pool.run(os.getpid)), flush=True)
time.sleep(120)
"""


def alive(pid: int) -> bool:
    try:
        return Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[0] != "Z"
    except OSError:
        return False


def test_a_killed_server_leaves_no_planner_process_behind():
    server = subprocess.Popen([sys.executable, "-c", SERVER], cwd=ROOT, stdout=subprocess.PIPE, text=True)
    try:
        assert server.stdout is not None
        worker = int(server.stdout.readline())
        fork_server = int(Path(f"/proc/{worker}/stat").read_text().rsplit(")", 1)[1].split()[1])
        assert alive(worker) and alive(fork_server)
        server.send_signal(signal.SIGKILL)
        server.wait(timeout=5)
        wait_for(lambda: not alive(worker) and not alive(fork_server), timeout_s=10, what="the planners gone")
    finally:
        server.kill()
        server.wait()
