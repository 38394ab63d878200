"""Alarms above everything else in the console (issue 22's "must show"), from a real cause: the DP
node of `make run`'s supervised topology hung with SIGSTOP (alive to the supervisor, silent on the
bus), then woken with SIGCONT."""

from __future__ import annotations

import os
import signal
import time
from datetime import datetime

from playwright.sync_api import Browser, Page, expect

from tests.e2e.conftest import OBSERVER, VIEWPORT, Backend, open_console, screenshot
from tests.utils.processes import child
from tests.utils.waiting import wait_for

DEAD = "The DP node is silent: no heartbeat for 0.8 s."
ROW = "#alarm-bar .alarm-row"


def watch_bar(page: Page) -> None:
    """Note in the page the wall time (ms) at which each alarm first appears in the bar."""
    page.evaluate(
        """() => {
        window.alarmSeen = {};
        const bar = document.querySelector('#alarm-bar');
        new MutationObserver(() => {
            for (const row of bar.querySelectorAll('.alarm-row')) window.alarmSeen[row.dataset.id] ??= Date.now();
        }).observe(bar, {childList: true});
    }"""
    )


def colours(page: Page, selector: str, duration_ms: int = 1300) -> set[str]:
    """The background colours an element shows over duration_ms, read at every animation frame."""
    return set(
        page.evaluate(
            """([selector, duration]) => new Promise((resolve) => {
            const seen = new Set(), end = performance.now() + duration;
            const look = () => {
                const element = document.querySelector(selector);
                if (element) seen.add(getComputedStyle(element).backgroundColor);
                if (performance.now() < end) requestAnimationFrame(look); else resolve([...seen]);
            };
            look();
        })""",
            [selector, duration_ms],
        )
    )


def caught_up(page: Page, backend: Backend) -> bool:
    """The page shows the bus time the backend has now, to its clock's second (a quarter of a wall
    second at TIME_SCALE 4): it is not working through a backlog of messages."""
    minutes, seconds = page.locator("#clock").text_content().removeprefix("t ").split(":")
    return abs(int(minutes) * 60 + int(seconds) - backend.api.get("/sim").json()["t"]) <= 1.5


def dp_alarm(backend: Backend, since: float) -> dict | None:
    """The DP node's alarm raised after `since` (wall s), not yet cleared."""
    alarms = backend.api.get("/alarms", params={"active": True}).json()
    return next(
        (
            a
            for a in alarms
            if a["key"] == "health/control" and datetime.fromisoformat(a["raised_at"]).timestamp() > since
        ),
        None,
    )


def no_alarm_left(backend: Backend) -> bool:
    """Acknowledge what is unacknowledged; true once no alarm is left on the operator's list (a DP
    heartbeat that a loaded machine delayed past 0.8 s is an alarm too, rectified when it comes)."""
    alarms = backend.api.get("/alarms", params={"active": True}).json()
    for alarm in alarms:
        if alarm["state"] != "active_acknowledged":
            backend.api.post(f"/alarms/{alarm['id']}/acknowledge").raise_for_status()
    return not alarms


def test_a_hung_dp_node_is_an_alarm_that_flashes_until_an_operator_acknowledges_it(
    console: Page, backend: Backend, browser: Browser
):
    dp = wait_for(lambda: child(backend.pid, "control"), timeout_s=10, what="the DP node's process")
    observer_context = browser.new_context(viewport=VIEWPORT)
    observer = open_console(observer_context.new_page(), backend, OBSERVER)
    watch_bar(console)
    for page in (console, observer):  # the observer's page load must not leave the console behind
        wait_for(lambda page=page: caught_up(page, backend), timeout_s=10, what="the console to show the bus time now")
    wait_for(lambda: no_alarm_left(backend), timeout_s=10, what="an empty alarm bar")
    os.kill(dp, signal.SIGSTOP)
    stopped = time.time()
    try:
        alarm = wait_for(lambda: dp_alarm(backend, stopped), timeout_s=5, what="the DP node's alarm")
        row = f"{ROW}[data-id='{alarm['id']}']"
        expect(console.locator(row)).to_have_attribute("data-state", "active_unacknowledged")
        raised = datetime.fromisoformat(alarm["raised_at"]).timestamp()
        seen = console.evaluate(f"window.alarmSeen['{alarm['id']}']") / 1000
        print(f"alarm raised {raised - stopped:.2f} s after SIGSTOP, in the console {seen - raised:.3f} s later")
        assert seen - raised < 1.0
        expect(console.locator(row)).to_contain_text(DEAD)
        expect(console.locator(row)).to_contain_text("ALARM")
        assert len(colours(console, row)) == 2  # flashing: it alternates between two backgrounds
        screenshot(console, "alarm-1-unacknowledged")

        expect(observer.locator(row)).to_contain_text(DEAD)
        assert observer.locator(".alarm-ack").count() == 0  # an observer sees no acknowledge button
        assert len(colours(console, row)) == 2  # still flashing, unacknowledged

        console.locator(row).get_by_role("button", name="Acknowledge").click()
        expect(console.locator(row)).to_have_attribute("data-state", "active_acknowledged")
        assert len(colours(console, row)) == 1  # steady once acknowledged, while the node stays silent
        expect(console.locator(row)).to_contain_text("acknowledged by operator")
        expect(observer.locator(row)).to_have_attribute("data-state", "active_acknowledged")
        screenshot(console, "alarm-2-acknowledged")
        audit = backend.api.get("/audit").json()
        acknowledgements = [r for r in audit if r["path"] == f"/api/v1/alarms/{alarm['id']}/acknowledge"]
        assert [(r["role"], r["status"]) for r in acknowledgements] == [("operator", 200)]
        assert dp_alarm(backend, stopped)["acknowledged_by"] == "operator"
    finally:
        os.kill(dp, signal.SIGCONT)

    # Beating again, its acknowledged alarm clears: off the bar, into the history.
    expect(console.locator("#alarm-bar")).to_be_hidden(timeout=5000)
    entry = console.locator(".alarm-history [data-state=cleared]", has_text=DEAD).first
    expect(entry).to_contain_text("by operator")

    # Silent and back before anyone acknowledged: it stays, flashing with a tick, until acknowledged.
    wait_for(lambda: no_alarm_left(backend), timeout_s=10, what="an empty alarm bar")
    os.kill(dp, signal.SIGSTOP)
    stopped = time.time()
    try:
        again = wait_for(lambda: dp_alarm(backend, stopped), timeout_s=5, what="the DP node's second alarm")
    finally:
        os.kill(dp, signal.SIGCONT)
    row = f"{ROW}[data-id='{again['id']}']"
    expect(console.locator(row)).to_have_attribute("data-state", "rectified_unacknowledged", timeout=5000)
    expect(console.locator(row)).to_contain_text("ALARM ✓")
    assert len(colours(console, row)) == 2
    screenshot(console, "alarm-3-rectified")
    screenshot(observer, "alarm-4-observer")
    console.locator(row).get_by_role("button", name="Acknowledge").click()
    expect(console.locator("#alarm-bar")).to_be_hidden()
    expect(observer.locator("#alarm-bar")).to_be_hidden()
    observer_context.close()
