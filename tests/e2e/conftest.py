"""Browser end-to-end tests: `python -m backend.run` (what `make run` starts: the supervisor and its children),
and Debian's chromium driven by Playwright (never a browser download of Playwright's own).
Screenshots go to tests/e2e/artifacts/ for a person to look at."""

from __future__ import annotations

import time
from pathlib import Path

import httpx
import pytest
from playwright.sync_api import Browser, Page, sync_playwright

from missions.mission import TERMINAL
from tests.utils.network import free_port, loopback_endpoint
from tests.utils.processes import ROOT, component
from tests.utils.waiting import wait_for

OPERATOR, OBSERVER = "e2e-operator", "e2e-observer"
VESSEL = "milliampere"
ARTIFACTS = Path(__file__).parent / "artifacts"
CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox",
    "--enable-unsafe-swiftshader",
    "--use-angle=swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
    # The console draws with SVG and 2-D canvas, no WebGL: compositing in software without
    # GL paints about three times faster here than through SwiftShader's GL.
    "--disable-gpu",
]
VIEWPORT = {"width": 1440, "height": 900}
START_WAIT_S = 15.0
"""Choice: wall seconds a test's mission start may wait for the alarms of a reset to clear."""
TIME_SCALE = "4"
"""Choice: the simulator runs four times real time, so a mission gets somewhere within a test."""


class Backend:
    def __init__(self, url: str, pid: int):
        self.url = url
        self.pid = pid
        """The supervisor's (backend.run): its children are the simulator, the DP node and the server."""
        self.api = httpx.Client(base_url=f"{url}/api/v1", headers={"Authorization": f"Bearer {OPERATOR}"}, timeout=10)

    def state(self) -> dict:
        return self.api.get(f"/vessels/{VESSEL}/state").raise_for_status().json()

    def reset(self, pose: dict | None = None) -> None:
        """Out of safe mode, with no mission running, at `pose` (default: the first berth)."""
        state = self.state()
        if state["mode"] == "safe":
            self.api.post(f"/vessels/{VESSEL}/rearm").raise_for_status()
        elif state["mode"] == "auto":
            aborted = self.api.post(f"/missions/{state['mission']['id']}/abort")
            if aborted.status_code != 409:  # 409: it ended on its own since the state was read
                aborted.raise_for_status()
        if pose is None:
            first_berth = next(f for f in self.harbour()["features"] if f["properties"]["kind"] == "berth")
            self.api.post(
                "/sim/reset", json={"vessel": VESSEL, "berth": first_berth["properties"]["id"]}
            ).raise_for_status()
        else:
            self.api.post("/sim/reset", json={"vessel": VESSEL, "pose": pose}).raise_for_status()

    def start_waypoints(self, waypoints: list[dict]) -> dict:
        """A waypoint mission created and started; the mission as created. A start refused while an
        alarm of the reset before it is still raised (409, "start once it is rectified") is asked
        again until it is not, for START_WAIT_S."""
        body = {"vessel": VESSEL, "kind": "waypoints", "waypoints": waypoints}
        mission = self.api.post("/missions", json=body).raise_for_status().json()
        deadline = time.monotonic() + START_WAIT_S
        while (response := self.api.post(f"/missions/{mission['id']}/start")).status_code == 409:
            assert time.monotonic() < deadline, f"The start was refused: {response.json()['detail']}"
            time.sleep(0.5)
        response.raise_for_status()
        return mission

    def wait_for_mission(self, mission_id: str, state: str, timeout_s: float) -> dict:
        """The mission once it is in `state`. Fails at once if it ends first, or after timeout_s, saying
        where it is (`whereabouts`)."""
        deadline = time.monotonic() + timeout_s
        while (mission := self.api.get(f"/missions/{mission_id}").raise_for_status().json())["state"] != state:
            ended = mission["state"] in TERMINAL
            assert not ended and time.monotonic() < deadline, (
                f"Mission {mission_id} not in {state} {'(it ended)' if ended else f'after {timeout_s} s'}: "
                f"{self.whereabouts(mission)}"
            )
            time.sleep(0.1)
        return mission

    def whereabouts(self, mission: dict) -> str:
        """A mission's state, error and history, with the newest events and active alarms: what a
        failed wait shows of the backend."""
        history = " -> ".join(f"{h['state']}@{h['entered_t']:.0f}" for h in mission["history"])
        events = [f"{e['source']}: {e['message']}" for e in self.api.get("/events", params={"limit": 8}).json()]
        alarms = [f"{a['key']} {a['state']}" for a in self.api.get("/alarms", params={"active": True}).json()]
        return (
            f"state {mission['state']}, error {mission['error']!r}; history {history}; "
            f"newest events {events}; active alarms {alarms}."
        )

    def map_id(self) -> str:
        """The harbour map the backend runs."""
        return self.api.get("/health").raise_for_status().json()["map"]

    def harbour(self) -> dict:
        return self.api.get(f"/maps/{self.map_id()}", params={"frame": "ned"}).raise_for_status().json()


# Package scope: the server's simulator runs at TIME_SCALE until torn down, and would slow every later test.
@pytest.fixture(scope="package")
def backend(tmp_path_factory):
    if not (ROOT / "frontend" / "dist" / "index.html").exists():
        pytest.fail("The console is not built: `make test` builds it (cd frontend && npm ci && npm run build).")
    port = free_port()
    env = {
        "FERRY_PORT": str(port),
        "FERRY_ZENOH_LISTEN": loopback_endpoint(),
        "FERRY_TIME_SCALE": TIME_SCALE,
        "FERRY_OPERATOR_TOKEN": OPERATOR,
        "FERRY_OBSERVER_TOKEN": OBSERVER,
        "FERRY_VISER_PORT": str(free_port()),
        "FERRY_DATA_DIR": str(tmp_path_factory.mktemp("data")),
        # Nobody reads the process's output pipe during the tests: per-request logging would fill it.
        "FERRY_LOG_LEVEL": "warning",
    }
    with component("backend.run", env=env) as process:
        server = Backend(f"http://127.0.0.1:{port}", process.pid)

        def up():
            try:
                return server.api.get(f"/vessels/{VESSEL}/state").status_code == 200
            except httpx.TransportError:
                return False

        wait_for(up, timeout_s=60, what="the backend to serve navigation")
        yield server


@pytest.fixture(scope="package")
def browser():
    ARTIFACTS.mkdir(exist_ok=True)
    with sync_playwright() as playwright:
        chromium = playwright.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield chromium
        chromium.close()


@pytest.fixture
def page(backend: Backend, browser: Browser) -> Page:
    """A fresh page, the vessel back at its berth; fails the test if the page raised an error."""
    backend.reset()
    context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    yield page
    context.close()
    assert not errors, f"the console raised: {errors}"


def open_console(page: Page, backend: Backend, token: str = OPERATOR) -> Page:
    """The console signed in (with the operator token by default), its map drawn and its telemetry live."""
    page.goto(f"{backend.url}/?token={token}")
    page.wait_for_selector(".leaflet-overlay-pane path")
    page.wait_for_function("document.querySelector('#link').dataset.kind === 'live'")
    return page


@pytest.fixture
def console(page: Page, backend: Backend) -> Page:
    return open_console(page, backend)


def screen_point(page: Page, north: float, east: float) -> tuple[float, float]:
    """Where a NED point of the map is drawn, in page pixels."""
    x, y = page.evaluate(
        """([north, east]) => {
        const c = window.ferryConsole, ll = c.frame.toLatLon({north, east});
        const p = c.map.latLngToContainerPoint([ll.lat, ll.lon]);
        const box = c.map.getContainer().getBoundingClientRect();
        return [box.left + p.x, box.top + p.y];
    }""",
        [north, east],
    )
    return x, y


def look_at(page: Page, north: float, east: float, zoom: float = 19) -> None:
    """Centre the map on a NED point, still (following the vessel would move it under the mouse)."""
    page.evaluate(
        """([north, east, zoom]) => {
        const c = window.ferryConsole, ll = c.frame.toLatLon({north, east});
        c.map.setView([ll.lat, ll.lon], zoom, {animate: false});
    }""",
        [north, east, zoom],
    )


def screenshot(page: Page, name: str) -> None:
    page.screenshot(path=ARTIFACTS / f"{name}.png")
