"""API under load: 50 WebSocket clients for 60 s, then GET state at 500 requests/s.

    python -m bench.api [--seconds 60]

The backend runs as in `make run` (embedded simulator and DP node, time scale 1) in a child
process. This process also joins the bus, so it knows when each nav message was published
(loopback hop ~0.2 ms) and can time:
- delivery latency, simulator publish -> WebSocket client (goal p99 < 50 ms);
- the DP node's command period meanwhile, as jitter from 100 ms (goal p99 < 20 ms);
- GET /vessels/{id}/state latency at 500 req/s (goal p99 < 20 ms).
"""

from __future__ import annotations

import argparse
import asyncio
import json
import os
import subprocess
import sys
import time

import httpx
import numpy as np
import websockets

from bus import keys
from bus.messages import ActuatorCmd, Nav
from bus.session import Bus, BusConfig

PORT, ZENOH, VISER = 18765, "tcp/127.0.0.1:17765", 18766
TOKEN = "bench"
CLIENTS = 50
GET_RATE_HZ, GET_SECONDS = 500, 10


def percentiles(values, unit=1e3) -> str:
    v = np.asarray(values) * unit
    return f"p50 {np.percentile(v, 50):6.2f} ms   p99 {np.percentile(v, 99):6.2f} ms   (n={len(v)})"


async def websocket_clients(seconds: float, published: dict[float, float]) -> list[float]:
    latencies: list[float] = []

    async def client() -> None:
        url = f"ws://127.0.0.1:{PORT}/api/v1/ws/telemetry?vessel=milliampere&token={TOKEN}"
        async with websockets.connect(url, max_queue=None) as ws:
            end = time.monotonic() + seconds
            while time.monotonic() < end:
                message = json.loads(await ws.recv())
                sent = published.get(message.get("t")) if message["type"] == "state" else None
                if sent is not None:
                    latencies.append(time.monotonic() - sent)

    await asyncio.gather(*(client() for _ in range(CLIENTS)))
    return latencies


async def get_state_load() -> list[float]:
    latencies: list[float] = []
    async with httpx.AsyncClient(base_url=f"http://127.0.0.1:{PORT}/api/v1",
                                 headers={"Authorization": f"Bearer {TOKEN}"}) as http:
        async def one() -> None:
            start = time.monotonic()
            (await http.get("/vessels/milliampere/state")).raise_for_status()
            latencies.append(time.monotonic() - start)

        tasks, start = [], time.monotonic()
        for k in range(GET_RATE_HZ * GET_SECONDS):
            await asyncio.sleep(max(0.0, start + k / GET_RATE_HZ - time.monotonic()))
            tasks.append(asyncio.create_task(one()))
        await asyncio.gather(*tasks)
    return latencies


def wait_until_up() -> None:
    for _ in range(200):
        try:
            if httpx.get(f"http://127.0.0.1:{PORT}/api/v1/health", timeout=0.5).status_code == 200:
                return
        except httpx.TransportError:
            time.sleep(0.1)
    raise RuntimeError("the backend did not start")


def main(seconds: float = 60.0) -> None:
    env = {**os.environ, "FERRY_PORT": str(PORT), "FERRY_ZENOH_LISTEN": ZENOH, "FERRY_VISER_PORT": str(VISER),
           "FERRY_OPERATOR_TOKEN": TOKEN, "FERRY_OBSERVER_TOKEN": TOKEN + "-obs", "FERRY_LOG_LEVEL": "warning",
           "FERRY_DATA_DIR": "/tmp/ferry-bench-api"}
    backend = subprocess.Popen([sys.executable, "-m", "backend.run"], env=env, stdout=subprocess.DEVNULL)
    try:
        wait_until_up()
        published: dict[float, float] = {}
        commands: list[float] = []
        with Bus(BusConfig(listen=(), connect=(ZENOH,))) as bus:
            bus.subscribe(keys.nav("milliampere"), Nav, lambda _k, nav: published.__setitem__(nav.t, time.monotonic()))
            bus.subscribe(keys.actuators_cmd("milliampere"), ActuatorCmd, lambda _k, _c: commands.append(time.monotonic()))
            ws_latency = asyncio.run(websocket_clients(seconds, published))
            periods = np.diff(commands)
            get_latency = asyncio.run(get_state_load())
        print(f"API under load, {CLIENTS} WebSocket clients for {seconds:g} s, time scale 1")
        print(f"  delivery, sim publish -> client (goal p99 < 50 ms):   {percentiles(ws_latency)}")
        print(f"  DP command period jitter (goal p99 < 20 ms):          {percentiles(np.abs(periods - 0.1))}")
        print(f"  GET state at {GET_RATE_HZ} req/s (goal p99 < 20 ms):          {percentiles(get_latency)}")
    finally:
        backend.terminate()
        backend.wait(timeout=10)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--seconds", type=float, default=60.0)
    main(parser.parse_args().seconds)
