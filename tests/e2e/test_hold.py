"""A Hold in the console (issue 19 item 3, docs/fault-responses.md): a wind above the vessel's limit
holds a transit; the state panel lights Hold, the Resume button is offered and refused with the
backend's sentence while the wind holds it, and the transit resumes by itself once the wind drops."""

from __future__ import annotations

import re

from playwright.sync_api import Page, expect

from tests.e2e.conftest import Backend, screenshot
from tests.e2e.test_situations import START, WAYPOINT
from tests.utils.waiting import wait_for


def test_a_wind_above_the_limit_holds_the_transit_and_the_console_shows_it(console: Page, backend: Backend):
    backend.reset(START)
    mission = backend.start_waypoints([WAYPOINT])
    url = f"/missions/{mission['id']}"
    resume = console.get_by_role("button", name="Resume")
    try:
        backend.wait_for_mission(mission["id"], "Transit", timeout_s=240.0)
        expect(resume).to_be_disabled()
        backend.api.put("/sim/wind", json={"speed": 11.0, "from_deg": 90.0}).raise_for_status()
        expect(console.locator(".outside .state[data-state=Hold]")).to_have_class(re.compile("active"), timeout=10_000)
        expect(console.locator(".phases .state[data-state=Transit]")).to_have_class(re.compile("active"))
        expect(resume).to_be_enabled()
        resume.click()
        expect(console.locator("#notice")).to_contain_text(f"Mission {mission['id']} is held by the wind condition")
        screenshot(console, "hold")
        assert backend.api.get(url).json()["state"] == "Hold"
        backend.api.put("/sim/wind", json={"speed": 0.0, "from_deg": 0.0}).raise_for_status()
        expect(console.locator(".outside .state[data-state=Hold]")).not_to_have_class(
            re.compile("active"), timeout=20_000
        )
        expect(resume).to_be_disabled()
        assert backend.api.get(url).json()["state"] == "Transit"
    finally:
        backend.api.put("/sim/wind", json={"speed": 0.0, "from_deg": 0.0})
        backend.reset()
        # The next test's start is refused while the wind alarm is active (rectified 2 s after the drop).
        wait_for(lambda: not wind_alarm(backend), timeout_s=10, what="the wind alarm rectified")


def wind_alarm(backend: Backend) -> bool:
    alarms = backend.api.get("/alarms", params={"active": True}).json()
    return any(a["key"] == "monitor/wind" and a["state"].startswith("active") for a in alarms)
