"""API under load: 50 WebSocket clients for 60 s, then GET state at 500 requests/s, with transit
plans asked for throughout and two busy processes beside it (load average above 4 on two cores).

    python -m bench.api [--seconds 60] [--shape supervised|embedded|both]

Two shapes, one after the other in the same run: `supervised` is `make run` (backend/run.py: the
simulator, the DP node and the web server in processes of their own), `embedded` the shape before
issue 16 (the simulator and the DP node inside the web server's process, bench/_embedded.py), for
comparison, each timed once GET /health says its planners are ready (issue 20). This process only
joins the bus, so it knows when each nav message was published (loopback hop ~0.2 ms) and when each
DP command went out; the load runs in a process of its own, so its work never delays those
timestamps (time.monotonic is the system-wide monotonic clock, the same in every process). It times:
- delivery latency, simulator publish -> WebSocket client (goal p99 < 50 ms);
- the DP node's command period meanwhile, as jitter from 100 ms (goal p99 < 20 ms), and its largest
  gap (goal < 150 ms);
- GET /vessels/{id}/state latency at 500 req/s (goal p99 < 20 ms), open loop: requests are due
  at a fixed rate whatever the answers, and each is timed from when it was due, so a stalled
  server is charged for the requests queued behind the stall. A plain asyncio client on
  keep-alive connections: an HTTP client library costs ~2 ms of CPU a request, and at 500 req/s
  that alone fills a core of this machine.
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import subprocess
import sys
import time
from concurrent.futures import ProcessPoolExecutor
from multiprocessing import get_context

import httpx
import numpy as np
import websockets

from bus import keys
from bus.messages import ActuatorCmd, Nav
from bus.session import Bus, BusConfig

PORT, ZENOH, VISER = 18765, "tcp/127.0.0.1:17765", 18766
TOKEN = "bench"
VESSEL = "milliampere"
CLIENTS = 50
GET_RATE_HZ, GET_SECONDS = 500, 10
READY_TIMEOUT_S = 900.0
"""How long the backend may take to start and build its planners' solvers (minutes under load)."""
GET_CONNECTIONS = 32
"""Keep-alive connections the GET load spreads over: at 20 ms a request, 500 req/s needs 10 busy."""


def percentiles(values, unit=1e3) -> str:
    v = np.asarray(values) * unit
    return f"p50 {np.percentile(v, 50):6.2f} ms   p99 {np.percentile(v, 99):6.2f} ms   (n={len(v)})"


def websocket_clients(seconds: float) -> list[tuple[float, float]]:
    """(nav time, when it arrived) for every state message each of the clients received."""
    received: list[tuple[float, float]] = []

    async def client() -> None:
        url = f"ws://127.0.0.1:{PORT}/api/v1/ws/telemetry?vessel={VESSEL}&token={TOKEN}"
        async with websockets.connect(url, max_queue=None) as ws:
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                text = await ws.recv(decode=True)
                arrived = time.monotonic()
                if text.startswith('{"type": "state"'):  # only states are timed; lidar needs no parsing
                    received.append((json.loads(text)["t"], arrived))

    async def clients() -> None:
        await asyncio.gather(*(client() for _ in range(CLIENTS)))

    asyncio.run(clients())
    return received


def get_state_load() -> list[float]:
    """Latency of each GET state, from when it was due, at GET_RATE_HZ for GET_SECONDS."""
    request = (
        f"GET /api/v1/vessels/{VESSEL}/state HTTP/1.1\r\nHost: 127.0.0.1:{PORT}\r\n"
        f"Authorization: Bearer {TOKEN}\r\n\r\n"
    ).encode()
    latencies: list[float] = []

    async def connection(due: asyncio.Queue) -> None:
        reader, writer = await asyncio.open_connection("127.0.0.1", PORT)
        while (t := await due.get()) is not None:
            writer.write(request)
            head = await reader.readuntil(b"\r\n\r\n")
            if not head.startswith(b"HTTP/1.1 200"):
                raise RuntimeError(f"GET state answered {head.splitlines()[0].decode()}")
            length = next(
                int(line.split(b":")[1]) for line in head.split(b"\r\n") if line.lower().startswith(b"content-length:")
            )
            await reader.readexactly(length)
            latencies.append(time.monotonic() - t)
        writer.close()

    async def load() -> None:
        due: asyncio.Queue = asyncio.Queue()
        connections = [asyncio.create_task(connection(due)) for _ in range(GET_CONNECTIONS)]
        start = time.monotonic() + 0.2  # the connections open first
        for k in range(GET_RATE_HZ * GET_SECONDS):
            t = start + k / GET_RATE_HZ
            await asyncio.sleep(max(0.0, t - time.monotonic()))
            due.put_nowait(t)
        for _ in connections:
            due.put_nowait(None)
        await asyncio.gather(*connections)

    asyncio.run(load())
    return latencies


def wait_until_up() -> None:
    """Until the backend answers and says its planners are ready: the figures are of a server at work,
    not of one still building its solvers at start-up (backend.prebuild, a minute or more of CPU)."""
    deadline = time.monotonic() + READY_TIMEOUT_S
    while time.monotonic() < deadline:
        try:
            if httpx.get(f"http://127.0.0.1:{PORT}/api/v1/health", timeout=0.5).json()["planners_ready"]:
                return
        except httpx.TransportError:
            pass
        time.sleep(0.1)
    raise RuntimeError(f"the backend was not up with its planners ready within {READY_TIMEOUT_S:g} s")


def jitter(commands: list[float], start: float, end: float) -> str:
    periods = np.diff([c for c in commands if start <= c <= end])
    return f"{percentiles(np.abs(periods - 0.1))}   largest gap {periods.max() * 1e3:6.1f} ms"


def busy(stop_at: float) -> None:
    """One core's worth of load that is not ours (a second process on the machine)."""
    while time.monotonic() < stop_at:
        pass


def plans(stop_at: float) -> int:
    """Transit plans asked for back to back (a Paper H leg), as an operator previewing would: how many."""
    body = {
        "map": "brattora",
        "start": {"north": 80.0, "east": -10.0, "heading_deg": 225.0},
        "goal": {"north": -155.0, "east": -430.0, "heading_deg": 0.0},
    }
    done = 0
    with httpx.Client(base_url=f"http://127.0.0.1:{PORT}/api/v1", headers={"Authorization": f"Bearer {TOKEN}"}) as api:
        while time.monotonic() < stop_at:
            api.post("/plans/transit", json=body, timeout=120.0)
            done += 1
    return done


SHAPES = {
    "supervised": [sys.executable, "-m", "backend.run"],
    "embedded": [sys.executable, "-m", "bench._embedded"],
}


def main(seconds: float = 60.0, shape: str = "both") -> None:
    for name in SHAPES if shape == "both" else [shape]:
        measure(name, seconds)


def measure(shape: str, seconds: float) -> None:
    env = {
        **os.environ,
        "FERRY_PORT": str(PORT),
        "FERRY_ZENOH_LISTEN": ZENOH,
        "FERRY_VISER_PORT": str(VISER),
        "FERRY_OPERATOR_TOKEN": TOKEN,
        "FERRY_OBSERVER_TOKEN": TOKEN + "-obs",
        "FERRY_LOG_LEVEL": "warning",
        "FERRY_DATA_DIR": "/tmp/ferry-bench-api",
    }
    backend = subprocess.Popen(SHAPES[shape], env=env, stdout=subprocess.DEVNULL)
    spawn = get_context("spawn")
    try:
        wait_until_up()
        published: dict[float, float] = {}
        commands: list[float] = []
        # spawn, not fork: this process holds a Zenoh session, whose threads a fork would not copy.
        mode = "client" if shape == "supervised" else "peer"
        with (
            Bus(BusConfig(mode=mode, listen=(), connect=(ZENOH,))) as bus,
            ProcessPoolExecutor(1, mp_context=spawn) as load,
            ProcessPoolExecutor(3, mp_context=spawn) as others,
        ):
            bus.subscribe(keys.nav(VESSEL), Nav, lambda _k, nav: published.__setitem__(nav.t, time.monotonic()))
            bus.subscribe(keys.actuators_cmd(VESSEL), ActuatorCmd, lambda _k, _c: commands.append(time.monotonic()))
            for pool, workers in ((load, 1), (others, 3)):
                list(pool.map(int, range(workers)))  # the workers are up before anything is timed
            stop_at = time.monotonic() + seconds + GET_SECONDS + 5.0
            beside = [others.submit(busy, stop_at), others.submit(busy, stop_at), others.submit(plans, stop_at)]
            ws_start = time.monotonic()
            received = load.submit(websocket_clients, seconds).result()
            get_start = time.monotonic()
            get_latency = load.submit(get_state_load).result()
            get_end = time.monotonic()
            load_average = os.getloadavg()[0]
            planned = beside[2].result()
        ws_latency = [arrived - published[t] for t, arrived in received if t in published]
        print(
            f"API under load, {shape}: {CLIENTS} WebSocket clients for {seconds:g} s, time scale 1, two busy"
            f" processes and {planned} transit plans beside it (load average {load_average:.1f})"
        )
        print(f"  delivery, sim publish -> client (goal p99 < 50 ms):   {percentiles(ws_latency)}")
        print(f"  DP command period jitter (goal p99 < 20 ms):          {jitter(commands, ws_start, get_start)}")
        print(f"  GET state at {GET_RATE_HZ} req/s (goal p99 < 20 ms):          {percentiles(get_latency)}")
        print(f"  DP command period jitter meanwhile:                   {jitter(commands, get_start, get_end)}")
    finally:
        backend.terminate()
        backend.wait(timeout=10)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=60.0)
    parser.add_argument("--shape", choices=[*SHAPES, "both"], default="both")
    arguments = parser.parse_args()
    main(arguments.seconds, arguments.shape)
