"""The console labels a traffic vessel with the COLREGs situation the ferry's collision avoidance
gives it, while a transit (Paper F's planner, in the backend) meets it on Brattøra's reach. The
label is on the vessel's AIS track, named as its AIS static report names it (upper case: AIS's
six-bit characters)."""

from __future__ import annotations

import math

from playwright.sync_api import Page
from playwright.sync_api import TimeoutError as PlaywrightTimeout

from tests.e2e.conftest import Backend, screenshot
from tests.utils.waiting import wait_for

COURSE_DEG = -124.3
"""Along Brattøra's long reach, open water to starboard."""
START = {"north": -15.7, "east": -226.2, "heading_deg": COURSE_DEG}
WAYPOINT = {"north": -151.0, "east": -424.5, "heading_deg": COURSE_DEG}
AHEAD_M = 120.0
UNDER_WAY_M_S = 0.5
"""Choice: the surge at which the ferry counts as under way, its course its own (the plan cruises faster)."""


def test_a_traffic_vessel_is_labelled_with_its_situation(console: Page, backend: Backend):
    backend.reset(START)
    mission = backend.start_waypoints([WAYPOINT])
    backend.wait_for_mission(mission["id"], "Transit", timeout_s=240.0)
    # Under way along the reach, so that its course over ground is the reach's: at rest, or easing in
    # from it, the course is anybody's, and the target was once read as crossing (give way), not head-on.
    wait_for(lambda: backend.state()["velocity"]["u"] > UNDER_WAY_M_S, timeout_s=60.0, what="the ferry under way")
    pose, course = backend.state()["pose"], math.radians(COURSE_DEG)
    head_on = {
        "id": "ho",
        "pose": {
            "north": pose["north"] + AHEAD_M * math.cos(course),
            "east": pose["east"] + AHEAD_M * math.sin(course),
            "heading_deg": COURSE_DEG + 180.0,
        },
        "speed": 1.0,
        "course_deg": COURSE_DEG + 180.0,
        "length_m": 10.0,
    }
    backend.api.post("/sim/traffic", json=head_on).raise_for_status()
    try:
        try:
            label = console.wait_for_selector(".leaflet-tooltip.situation-give-way", timeout=60_000)
        except PlaywrightTimeout:
            mission = backend.api.get(f"/missions/{mission['id']}").json()
            raise AssertionError(f"No give-way label in 60 s: {backend.whereabouts(mission)}") from None
        screenshot(console, "situations")
        assert label.inner_text().startswith("HO: head-on: give way · CPA "), label.inner_text()
    finally:
        backend.api.delete("/sim/traffic/ho")
        backend.reset()
