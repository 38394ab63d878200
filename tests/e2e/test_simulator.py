"""The simulator panel and the vessel selector (issue 22 items 5 and 6): what the panel sets reaches
the simulator's REST view; the panel is absent where no simulator answers (a real vessel) and
read-only for an observer."""

from __future__ import annotations

from playwright.sync_api import Browser, Page, expect

from tests.e2e.conftest import (
    OBSERVER,
    OPERATOR,
    VESSEL,
    VIEWPORT,
    Backend,
    look_at,
    open_console,
    screen_point,
    screenshot,
)
from tests.utils.waiting import wait_for


def crossing_middle(backend: Backend) -> tuple[float, float]:
    """Halfway between the harbour's first two berths: open water (NED, m)."""
    berths = [f["geometry"]["coordinates"] for f in backend.harbour()["features"] if f["properties"]["kind"] == "berth"]
    (n1, e1), (n2, e2) = berths[:2]
    return (n1 + n2) / 2, (e1 + e2) / 2


def test_wind_time_scale_and_a_target_set_in_the_panel_reach_the_simulator(console: Page, backend: Backend):
    panel = console.locator("#sim-panel")
    expect(panel).to_be_visible()
    expect(panel.get_by_label("Wind speed")).to_be_hidden()  # closed until opened
    panel.locator("summary").click()
    # One vessel known: the header names it, with no selector.
    expect(console.locator("#vessel-choice")).to_have_text(VESSEL)
    assert console.locator("#vessel-choice select").count() == 0
    before_wind = backend.api.get("/sim/wind").raise_for_status().json()
    before_scale = backend.api.get("/sim").raise_for_status().json()["time_scale"]
    expect(panel.get_by_label("Wind speed")).to_have_value(f"{before_wind['speed']:g}")  # read from the simulator
    try:
        panel.get_by_label("Wind speed").fill("6.5")
        panel.get_by_label("Wind from").fill("225")
        panel.get_by_label("Gusts").fill("1.5")
        panel.locator("button[data-action=wind]").click()
        wait_for(
            lambda: backend.api.get("/sim/wind").json() == {"speed": 6.5, "from_deg": 225.0, "gust_std": 1.5},
            timeout_s=5,
            what="the panel's wind in GET /sim/wind",
        )
        expect(console.locator(".wind .dial-text")).to_contain_text("from 225°")  # and back on the wind dial

        panel.get_by_label("Time scale").fill("5")
        panel.locator("button[data-action=time-scale]").click()
        wait_for(lambda: backend.api.get("/sim").json()["time_scale"] == 5.0, timeout_s=5, what="time scale 5")
        expect(panel.locator(".sim-clock")).to_have_text("×5")

        # A bad number is refused on the panel and nothing is sent.
        panel.get_by_label("Target speed").fill("45")
        panel.locator("button[data-action=place-target]").click()
        expect(panel.locator(".sim-error")).to_have_text(
            'Target speed (m/s) must be a number from 0 to 30; "45" is not.'
        )
        assert backend.api.get("/sim/traffic").json() == []
        screenshot(console, "sim-panel-refusal")

        north, east = crossing_middle(backend)
        look_at(console, north, east, zoom=18)
        panel.get_by_label("Target course").fill("90")
        panel.get_by_label("Target speed").fill("1.5")
        panel.locator("button[data-action=place-target]").click()
        expect(panel.locator(".sim-error")).to_be_hidden()
        expect(panel.locator("button[data-action=place-target]")).to_have_class("armed")
        waypoints_before = console.locator(".waypoint-marker").count()
        console.mouse.click(*screen_point(console, north, east))
        expect(panel.locator("ol.sim-targets li")).to_have_count(1)
        expect(panel.locator("ol.sim-targets li")).to_contain_text("target-1")
        assert console.locator(".waypoint-marker").count() == waypoints_before  # the click placed no waypoint
        (target,) = backend.api.get("/sim/traffic").raise_for_status().json()
        assert target["id"] == "target-1" and target["speed"] == 1.5 and target["course_deg"] == 90.0
        # Where the click was, give or take the pixel and the distance it sailed since (m).
        assert abs(target["pose"]["north"] - north) < 2 and abs(target["pose"]["east"] - east) < 8
        screenshot(console, "sim-panel")

        panel.get_by_role("button", name="Remove target-1").click()
        expect(panel.locator("ol.sim-targets li")).to_have_count(0)
        assert backend.api.get("/sim/traffic").json() == []
    finally:  # the package's backend is shared: leave its world as the other tests expect it
        backend.api.put("/sim/wind", json=before_wind).raise_for_status()
        backend.api.put("/sim/time-scale", json={"scale": before_scale}).raise_for_status()
        for t in backend.api.get("/sim/traffic").json():
            backend.api.delete(f"/sim/traffic/{t['id']}")


def test_the_panel_is_absent_where_no_simulator_answers(page: Page, backend: Backend):
    # A real vessel: the backend answers GET /sim with 503, as it does with no simulator on the bus.
    page.route(
        "**/api/v1/sim",
        lambda route: route.fulfill(
            status=503, json={"detail": "The simulator did not answer within 2 s; is it running?"}
        ),
    )
    with page.expect_response("**/api/v1/sim") as answer:
        console = open_console(page, backend)
    assert answer.value.status == 503
    expect(console.locator("#sim-panel")).to_be_hidden()
    expect(console.locator("#notice")).to_be_hidden()  # no simulator is no error


def test_an_observer_sees_the_simulator_read_only(backend: Backend, browser: Browser):
    context = browser.new_context(viewport=VIEWPORT)
    try:
        observer = open_console(context.new_page(), backend, OBSERVER)
        panel = observer.locator("#sim-panel")
        panel.locator("summary").click()
        expect(panel.locator(".sim-readonly")).to_be_visible()
        for control in ("Wind speed", "Time scale", "Target speed"):
            expect(panel.get_by_label(control)).to_be_disabled()
        expect(panel.locator("button[data-action=wind]")).to_be_disabled()
        expect(panel.locator("button[data-action=reset]")).to_be_disabled()
        screenshot(observer, "sim-panel-observer")
    finally:
        context.close()


def test_with_two_vessels_known_the_header_is_a_selector_showing_the_one_asked_for(page: Page, backend: Backend):
    # A second vessel as GET /vessels would list it once heard on the bus; this backend runs one.
    page.route("**/api/v1/vessels", lambda route: route.fulfill(json=[VESSEL, "second-ferry"]))
    page.goto(f"{backend.url}/?token={OPERATOR}&vessel={VESSEL}")
    page.wait_for_function("document.querySelector('#link').dataset.kind === 'live'")
    selector = page.locator("#vessel-choice select")
    expect(selector).to_have_value(VESSEL)
    assert selector.locator("option").all_inner_texts() == [VESSEL, "second-ferry"]
    assert f"vessel={VESSEL}" in page.url and "token=" not in page.url  # kept in the address, the token dropped
