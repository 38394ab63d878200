"""Replay of a past mission (issue 22 item 4): a finished crossing, picked from the console's past
missions, plays back on the map at 10x with its timeline, the vessel where the recording has it.

The crossing sails on its own backend, the vessel side in this process in lockstep with the test
planners (tests/api/conftest.py), so that it is done in seconds; its console is the one `make run`
serves."""

from __future__ import annotations

import io
import json
import math

import httpx
import numpy as np
import pytest
from mcap.reader import make_reader
from playwright.sync_api import Browser, Page, expect

from tests.api.conftest import OPERATOR, embedded_app
from tests.e2e.conftest import VIEWPORT, screenshot
from tests.utils.planners import fake_planners
from tests.utils.serving import serving
from tests.utils.waiting import wait_for

V = "milliampere"
SPEED = 10
POSITION_M, HEADING_DEG, PIXELS = 0.5, 3.0, 3.0
"""How close the replayed vessel is to the recording: what it draws, and where on the screen."""


@pytest.fixture(scope="module")
def finished(tmp_path_factory):
    """A backend serving the console, with a crossing finished on it: (url, mission, recorded nav)."""
    with embedded_app(tmp_path_factory.mktemp("replay"), time_scale="max") as app, serving(app) as url:
        services = app.state.services
        services.runner.planners = fake_planners(services.harbour)
        api = httpx.Client(base_url=f"{url}/api/v1", headers={"Authorization": f"Bearer {OPERATOR}"}, timeout=10)
        wait_for(lambda: services.runner.nav(V) is not None, what="navigation at the runner")
        body = {"vessel": V, "kind": "crossing", "to_berth": "breakwater_quay"}
        mission_id = api.post("/missions", json=body).raise_for_status().json()["id"]
        api.post(f"/missions/{mission_id}/start").raise_for_status()
        mission = wait_for(
            lambda: (m := api.get(f"/missions/{mission_id}").json())["state"] in ("Finished", "Failed") and m,
            timeout_s=240,
            what="the crossing's end",
        )
        assert mission["state"] == "Finished", mission["error"]
        api.put("/sim/time-scale", json={"scale": 1.0}).raise_for_status()  # no lockstep spinning beside the browser
        recording = api.get(f"/missions/{mission_id}/recording").raise_for_status().content
        yield url, mission, recorded_nav(recording)


def recorded_nav(mcap: bytes) -> np.ndarray:
    """(k, 4) [t, north, east, psi] of the recording's valid navigation, t its log time."""
    rows = []
    for _schema, _channel, message in make_reader(io.BytesIO(mcap)).iter_messages(topics=[f"ferry/{V}/nav"]):
        nav = json.loads(message.data)
        if nav["valid"]:
            rows.append([message.log_time / 1e9, nav["north"], nav["east"], nav["psi"]])
    return np.array(rows)


def recorded_pose(nav: np.ndarray, t: float) -> tuple[float, float, float]:
    """The recording's pose at t: position interpolated, heading of the nearest sample."""
    nearest = int(np.argmin(np.abs(nav[:, 0] - t)))
    return float(np.interp(t, nav[:, 0], nav[:, 1])), float(np.interp(t, nav[:, 0], nav[:, 2])), float(nav[nearest, 3])


SHOWN = """() => {
    const c = window.ferryConsole, shown = c.replay.shown;
    if (!shown || !shown.pose) return null;
    const chevron = document.querySelector('.replay-ship').getBoundingClientRect();
    const ll = c.frame.toLatLon(shown.pose), p = c.map.latLngToContainerPoint([ll.lat, ll.lon]);
    const box = c.map.getContainer().getBoundingClientRect();
    return {t: shown.t, north: shown.pose.north, east: shown.pose.east, psi: shown.pose.psi,
            wall: performance.now() / 1000,
            chevron: [chevron.left + chevron.width / 2, chevron.top + chevron.height / 2],
            expected: [box.left + p.x, box.top + p.y]};
}"""


def assert_at_recorded_pose(shown: dict, nav: np.ndarray) -> None:
    north, east, psi = recorded_pose(nav, shown["t"])
    off = math.hypot(shown["north"] - north, shown["east"] - east)
    assert off < POSITION_M, f"at t={shown['t']:.1f} s the replay draws the vessel {off:.2f} m from the recording"
    turn = abs(math.degrees(math.remainder(shown["psi"] - psi, math.tau)))
    assert turn < HEADING_DEG, f"at t={shown['t']:.1f} s the replay's heading is {turn:.1f} deg off"
    (x, y), (ex, ey) = shown["chevron"], shown["expected"]
    assert math.hypot(x - ex, y - ey) < PIXELS, "the chevron is not drawn where the replayed pose is"


@pytest.fixture
def console(browser: Browser, finished) -> Page:
    url, _mission, _nav = finished
    context = browser.new_context(viewport=VIEWPORT)
    page = context.new_page()
    errors: list[str] = []
    page.on("pageerror", lambda error: errors.append(str(error)))
    page.goto(f"{url}/?token={OPERATOR}")
    page.wait_for_selector(".leaflet-overlay-pane path")
    yield page
    context.close()
    assert not errors, f"the console raised: {errors}"


def test_a_finished_crossing_replays_at_10x_where_the_recording_has_it(console: Page, finished):
    _url, mission, nav = finished
    console.get_by_role("button", name="Past missions").click()
    item = console.locator(".past-mission", has_text=mission["id"])
    expect(item).to_contain_text("Finished")
    item.get_by_role("button", name="Replay").click()
    bar = console.locator("#replay-bar")
    expect(bar).to_be_visible()
    expect(bar.get_by_label("Replay speed")).to_have_value(str(SPEED))
    start, end = nav[0, 0], nav[-1, 0]

    # Playing: three positions of the timeline as it passes them.
    seen = []
    for fraction in (0.1, 0.2, 0.3):
        at = start + fraction * (end - start)
        console.wait_for_function(f"(window.ferryConsole.replay.shown?.t ?? 0) >= {at}", timeout=60_000)
        shown = console.evaluate(SHOWN)
        assert_at_recorded_pose(shown, nav)
        seen.append(shown)
    rate = (seen[-1]["t"] - seen[0]["t"]) / (seen[-1]["wall"] - seen[0]["wall"])
    assert 0.5 * SPEED < rate < 1.3 * SPEED, f"the replay ran at {rate:.1f}x, not {SPEED}x"
    expect(bar.locator(".replay-states")).not_to_have_text("—")
    screenshot(console, "replay")

    # Paused and scrubbed: back and forth on the timeline, the vessel follows.
    bar.get_by_role("button", name="❚❚").click()
    for fraction in (0.8, 0.05):
        console.evaluate(
            """(t) => { const s = document.querySelector('.replay-scrub');
                        s.value = String(t); s.dispatchEvent(new Event('input')); }""",
            float(start + fraction * (end - start)),
        )
        shown = console.evaluate(SHOWN)
        assert abs(shown["t"] - (start + fraction * (end - start))) < 0.2
        assert_at_recorded_pose(shown, nav)
    console.wait_for_timeout(300)
    assert console.evaluate(SHOWN)["t"] == shown["t"], "a paused replay moved"

    bar.get_by_role("button", name="Close").click()
    expect(bar).to_be_hidden()
    assert console.locator(".replay-ship").count() == 0
