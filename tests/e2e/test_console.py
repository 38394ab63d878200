"""The console in a browser against `make run`'s shape (issue 9's "must show")."""

from __future__ import annotations

import math
import re

from playwright.sync_api import Page, expect
from shapely.geometry import LineString, Point, shape
from shapely.ops import unary_union

from tests.e2e.conftest import OPERATOR, VESSEL, Backend, look_at, screen_point, screenshot
from tests.utils.waiting import wait_for


def ownship_at(page: Page) -> tuple[float, float]:
    box = page.locator(".ownship").bounding_box()
    return box["x"] + box["width"] / 2, box["y"] + box["height"] / 2


def ahead(pose: dict, distances: list[float]) -> list[tuple[float, float]]:
    psi = math.radians(pose["heading_deg"])
    return [(pose["north"] + d * math.cos(psi), pose["east"] + d * math.sin(psi)) for d in distances]


def moved_m(backend: Backend, start: dict) -> float:
    now = backend.state()["pose"]
    return math.hypot(now["north"] - start["north"], now["east"] - start["east"])


def open_water_route(harbour: dict, leg_m: float, clearance_m: float) -> list[tuple[float, float]]:
    """A start and two waypoints, legs of leg_m with a 30° turn between them, the whole route at
    least clearance_m from land and the map's edge: the one nearest the first berth (NED, m)."""

    def union(kind):  # NED GeoJSON coordinates are [north, east]: x is north here
        return unary_union([shape(f["geometry"]) for f in harbour["features"] if f["properties"]["kind"] == kind])

    water = union("boundary").buffer(-clearance_m).difference(union("land").buffer(clearance_m))
    berth = next(Point(f["geometry"]["coordinates"]) for f in harbour["features"] if f["properties"]["kind"] == "berth")
    north0, east0, north1, east1 = water.bounds
    routes = []
    for north in range(int(north0), int(north1), 10):
        for east in range(int(east0), int(east1), 10):
            for heading_deg in range(0, 360, 15):
                route = [(float(north), float(east))]
                for turn_deg in (0, 30):
                    psi = math.radians(heading_deg + turn_deg)
                    route.append((route[-1][0] + leg_m * math.cos(psi), route[-1][1] + leg_m * math.sin(psi)))
                if water.contains(LineString(route)):
                    routes.append(route)
    assert routes, f"the harbour has no open water for two {leg_m:g} m legs {clearance_m:g} m from land"
    return min(routes, key=lambda route: berth.distance(Point(route[0])))


def test_console_loads_draws_the_harbour_and_the_moving_vessel(console: Page, backend: Backend):
    assert "token" not in console.url, "the token must leave the address bar"
    harbour = backend.harbour()
    lands = [f for f in harbour["features"] if f["properties"]["kind"] == "land"]
    berths = [f for f in harbour["features"] if f["properties"]["kind"] == "berth"]
    assert console.locator(".leaflet-overlay-pane path").count() >= len(lands)
    expect(console.locator(".berth-label")).to_have_count(len(berths))
    expect(console.locator(".ownship")).to_be_visible()
    expect(console.locator("#mode")).to_have_text("IDLE")
    # The 3D view's link goes to the port this backend runs it on (the fixture's, not a default).
    view_3d_port = backend.api.get("/health").json()["view_3d_port"]
    expect(console.locator("#view-3d")).to_have_attribute("href", f"http://127.0.0.1:{view_3d_port}/")
    # The events take what the other panels (and an alarm bar an earlier test left) leave of the
    # sidebar, down to its foot, and that is not a strip of a few lines.
    events, sidebar = (console.locator(s).bounding_box() for s in ("ol.events", "aside.sidebar"))
    assert events is not None and sidebar is not None
    assert abs(events["y"] + events["height"] - (sidebar["y"] + sidebar["height"])) < 20.0
    assert events["height"] > 200

    # Moved by hand (safe mode and dead-man pushes ahead), which needs no planner.
    start = backend.state()["pose"]
    backend.api.post(f"/vessels/{VESSEL}/safe-mode", json={"reason": "e2e: move the vessel"}).raise_for_status()
    before = ownship_at(console)

    for _ in range(120):  # pushes of 1 s of vessel time, a quarter of a second apart: at most 30 s
        backend.api.post(f"/vessels/{VESSEL}/manual", json={"surge_n": 600, "sway_n": 0, "yaw_nm": 0, "hold_s": 1.0})
        if moved_m(backend, start) > 3.0:
            break
        console.wait_for_timeout(250)
    assert moved_m(backend, start) > 3.0, "manual pushes should have moved the vessel 3 m"
    console.wait_for_timeout(300)  # a few state messages, so the screen has caught up
    after = ownship_at(console)
    assert math.dist(before, after) > 2.0, "the vessel moved, so must its drawing"
    expect(console.locator("#mode")).to_have_text("SAFE")
    screenshot(console, "1-harbour-and-vessel")

    console.get_by_role("button", name="Follow vessel").click()
    console.wait_for_timeout(300)
    centre = console.evaluate("""() => {
        const c = window.ferryConsole, ll = c.map.getCenter();
        return c.frame.toNed({lat: ll.lat, lon: ll.lng});
    }""")
    assert moved_m(backend, centre) < 3.0, "following keeps the vessel in the middle of the map"


def test_waypoints_drag_to_move_and_right_click_to_delete(console: Page, backend: Backend):
    pose = backend.state()["pose"]
    first, second = ahead({**pose, "heading_deg": 0.0}, [15.0, 30.0])
    look_at(console, *first)
    console.mouse.click(*screen_point(console, *first))
    console.mouse.click(*screen_point(console, *second))
    legs = console.locator("ol.waypoints li .wp-leg")
    expect(legs.nth(1)).to_contain_text("000° · ")

    # Drag the second waypoint 15 m east: its leg turns to north-east and lengthens, live.
    marker = console.locator(".waypoint-marker").nth(1)
    box = marker.bounding_box()
    console.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    console.mouse.down()
    console.mouse.move(*screen_point(console, second[0], second[1] + 15.0), steps=8)
    console.mouse.up()
    bearing, length = re.fullmatch(r"(\d{3})° · ([\d.]+) m", legs.nth(1).inner_text()).groups()
    # The leg shown is the leg between where the waypoints now are (a pixel or two from the drop).
    (n1, e1), (n2, e2) = (
        map(float, re.fullmatch(r"N (-?[\d.]+) E (-?[\d.]+)", p).groups())
        for p in console.locator("ol.waypoints li .wp-pos").all_inner_texts()
    )
    assert abs(int(bearing) - math.degrees(math.atan2(e2 - e1, n2 - n1)) % 360) <= 1
    assert abs(float(length) - math.hypot(n2 - n1, e2 - e1)) <= 0.15
    assert abs(int(bearing) - 45) <= 5 and abs(float(length) - 15 * math.sqrt(2)) <= 1.5  # north-east, longer
    screenshot(console, "2b-waypoints-edited")

    # A vessel at a waypoint is drawn over its marker, not hidden under it.
    z_index = "e => Number(getComputedStyle(e).zIndex)"
    assert console.locator(".ownship").evaluate(z_index) > max(
        m.evaluate(z_index) for m in console.locator(".waypoint-marker").all()
    )

    console.locator(".waypoint-marker").nth(0).click(button="right")
    expect(console.locator("ol.waypoints li")).to_have_count(1)
    console.get_by_role("button", name="Delete WP1").click()
    expect(console.locator("ol.waypoints li")).to_have_count(0)


def test_waypoints_added_by_clicks_start_a_waypoint_mission_and_the_vessel_moves(console: Page, backend: Backend):
    start, *waypoints = open_water_route(backend.harbour(), leg_m=45.0, clearance_m=25.0)
    heading_deg = math.degrees(math.atan2(waypoints[0][1] - start[1], waypoints[0][0] - start[0]))
    backend.reset({"north": start[0], "east": start[1], "heading_deg": heading_deg})
    wait_for(
        lambda: moved_m(backend, {"north": start[0], "east": start[1]}) < 0.5,
        timeout_s=10,
        what="the vessel at the route's start",
    )
    look_at(console, *waypoints[0], zoom=18)  # the whole route in view
    for waypoint in waypoints:
        console.mouse.click(*screen_point(console, *waypoint))
    expect(console.locator("ol.waypoints li")).to_have_count(len(waypoints))
    expect(console.locator("ol.waypoints li .wp-leg").nth(0)).to_contain_text(" · 45.")

    # At the suite's x4: at x10, with the browser beside it on two cores, the backend heard the
    # simulator up to 0.6 s of wall time late, and the DP node held for want of fresh references.
    with console.expect_request(lambda r: r.method == "POST" and r.url.endswith("/api/v1/missions")) as asked:
        console.get_by_role("button", name="Start waypoints").click()
    sent = asked.value.post_data_json
    assert sent["kind"] == "waypoints" and len(sent["waypoints"]) == len(waypoints)
    for pose, (north, east) in zip(
        sent["waypoints"], waypoints, strict=True
    ):  # where the clicks were, to a pixel or so
        assert math.dist((pose["north"], pose["east"]), (north, east)) < 1.0
    mission_id = asked.value.response().json()["id"]

    def mission():
        return backend.api.get(f"/missions/{mission_id}").raise_for_status().json()

    assert mission()["kind"] == "waypoints"
    expect(console.locator("#mode")).to_have_text("AUTO")
    # The first leg sailed: the mission moves on to the second, the vessel some 45 m from its start.
    underway = backend.wait_for_mission(mission_id, "Transit2", timeout_s=120)
    assert "Transit1" in [entry["state"] for entry in underway["history"]]
    assert moved_m(backend, {"north": start[0], "east": start[1]}) > 30.0
    assert underway["metrics"]["distance_m"] > 30.0
    # The console shows the first waypoint reached, and the second leg's time left.
    expect(console.locator("ol.waypoints li").nth(0)).to_contain_text("reached")
    expect(console.locator("ol.waypoints li").nth(1)).not_to_contain_text("reached")
    eta = console.locator("[data-stat=eta]")
    expect(eta).to_have_text(re.compile(r"\d+:\d\d"))
    minutes, seconds = map(int, eta.inner_text().split(":"))
    assert 60 * minutes + seconds > 5, "the second leg has some 45 m to go"
    screenshot(console, "2-waypoint-mission")


def test_transit_preview_shows_energy_and_duration_and_draws_the_plan(console: Page, backend: Backend):
    """The planner's answer is given by the test (a real transit plan takes tens of seconds here):
    what is checked is what the console asks and what it does with the answer."""
    pose = backend.state()["pose"]
    goal = ahead({**pose, "heading_deg": 0.0}, [30.0])[0]
    plan = {
        "points": [
            {
                "t": t,
                "north": pose["north"] + (goal[0] - pose["north"]) * t / 40,
                "east": pose["east"],
                "heading_deg": 0.0,
                "u": 0.75,
                "v": 0.0,
                "r_deg_s": 0.0,
            }
            for t in range(41)
        ],
        "duration_s": 40.0,
        "energy_wh": 3.25,
        "length_m": 30.0,
        "solve_time_s": 1.2,
        "status": "exact",
        "stages": {"search_s": 0.2, "ocp_s": 1.0},
    }
    asked = []

    def planner(route):
        asked.append(route.request.post_data_json)
        route.fulfill(json=plan)

    console.route("**/api/v1/plans/transit", planner)
    look_at(console, *goal)
    console.mouse.click(*screen_point(console, *goal))
    console.get_by_role("button", name="Preview transit").click()
    expect(console.locator(".preview-result")).to_have_text("Preview to WP1: 0:40 · 3.25 Wh · 30.0 m")
    assert asked[0]["map"] == backend.map_id() and set(asked[0]["start"]) == {"north", "east", "heading_deg"}
    assert math.dist((asked[0]["goal"]["north"], asked[0]["goal"]["east"]), goal) < 0.5
    preview = console.locator(".leaflet-overlay-pane path.plan-preview")
    expect(preview).to_have_count(1)
    assert len(preview.get_attribute("d")) > 10, "the previewed trajectory is drawn"
    screenshot(console, "2c-transit-preview")

    # Another waypoint: the preview no longer answers the route drawn, so it goes.
    console.mouse.click(*screen_point(console, goal[0], goal[1] + 10.0))
    expect(console.locator(".preview-result")).to_have_text("")
    expect(preview).to_have_attribute("d", "M0 0")  # Leaflet's path of a line with no points


def test_crossing_started_from_the_berth_picker_advances_the_state_panel(console: Page, backend: Backend):
    berths = [f["properties"] for f in backend.harbour()["features"] if f["properties"]["kind"] == "berth"]
    destination = berths[-1]
    console.locator("select[name=berth]").select_option(destination["id"])
    console.get_by_role("button", name="Start crossing").click()
    # What the console says about it stands over the map, clear of the mission panel it is about.
    notice = console.locator("#notice")
    expect(notice).to_contain_text("started")
    box, sidebar = notice.bounding_box(), console.locator("aside.sidebar").bounding_box()
    assert box["x"] + box["width"] <= sidebar["x"]
    # The crossing plans its transit while it undocks (Paper H): the panel lights the planning
    # state, then the phase row moves on from Ready through Undock.
    expect(console.locator(".planning .state[data-state=PlanTransit]")).to_have_class(re.compile("active|done"))
    expect(console.locator(".phases .state[data-state=Undock]")).to_have_class(
        re.compile("active|done"), timeout=30_000
    )
    expect(console.locator(".phases .state[data-state=Ready]")).to_have_class(re.compile("done"))
    mission = backend.api.get(f"/missions/{backend.state()['mission']['id']}").json()
    assert "Undock" in [entry["state"] for entry in mission["history"]]
    screenshot(console, "3-crossing-state-panel")


def test_safe_mode_needs_the_guard_then_the_api_reports_safe(console: Page, backend: Backend):
    button = console.locator("button.safe-mode")
    button.click()  # a click is not a hold
    console.wait_for_timeout(1500)
    assert backend.state()["mode"] != "safe"

    box = button.bounding_box()
    console.mouse.move(box["x"] + box["width"] / 2, box["y"] + box["height"] / 2)
    console.mouse.down()
    console.wait_for_timeout(1500)
    console.mouse.up()
    wait_for(lambda: backend.state()["mode"] == "safe", timeout_s=5, what="the API to report safe mode")
    expect(console.locator("#manual-panel")).to_be_visible()
    expect(console.locator("#mode")).to_have_text("SAFE")

    # Manual control: holding W pushes ahead; the dead-man idles the thrusters once it is let go.
    console.keyboard.down("w")
    wait_for(
        lambda: sum(th["force_n"] for th in backend.state()["thrusters"]) > 100,
        timeout_s=5,
        what="thrust ahead while W is held",
    )
    screenshot(console, "4-safe-mode-manual")
    console.keyboard.up("w")
    wait_for(
        lambda: all(abs(th["force_n"]) < 20 for th in backend.state()["thrusters"]),
        timeout_s=5,
        what="the thrusters to idle after W is let go",
    )

    # The on-screen stick likewise: pushed up, ahead; let go, idle.
    stick = console.locator(".stick").bounding_box()
    centre = (stick["x"] + stick["width"] / 2, stick["y"] + stick["height"] / 2)
    console.mouse.move(*centre)
    console.mouse.down()
    console.mouse.move(centre[0], centre[1] - stick["height"] / 2, steps=4)
    wait_for(
        lambda: sum(th["force_n"] for th in backend.state()["thrusters"]) > 100,
        timeout_s=5,
        what="thrust ahead while the stick is pushed up",
    )
    console.mouse.up()
    wait_for(
        lambda: all(abs(th["force_n"]) < 20 for th in backend.state()["thrusters"]),
        timeout_s=5,
        what="the thrusters to idle after the stick is let go",
    )

    rearm = console.get_by_role("button", name="Re-arm")
    rearm.click()
    console.get_by_role("button", name="Confirm re-arm").click()
    wait_for(lambda: backend.state()["mode"] == "idle", timeout_s=5, what="re-arm to leave safe mode")


def test_console_asks_for_a_token_and_refuses_a_wrong_one(backend: Backend, browser):
    page = browser.new_page()
    page.goto(backend.url)
    dialog = page.locator("dialog#login")
    expect(dialog).to_be_visible()
    page.fill("input[name=token]", "not-the-token")
    page.keyboard.press("Enter")
    expect(dialog.locator(".login-reason")).to_contain_text("refused")
    page.fill("input[name=token]", OPERATOR)
    page.keyboard.press("Enter")
    page.wait_for_selector(".ownship")
    page.close()
