"""Command authority (issue 22 item 2's "must show"): of two operator consoles, the second takes
control with a confirmation; the first then shows who has control and since when, and its command
(re-arm) is refused with the backend's sentence, changing nothing. The holder's page closing frees
the vessel at once."""

from __future__ import annotations

import re

from playwright.sync_api import Browser, Page, expect

from tests.e2e.conftest import VESSEL, VIEWPORT, Backend, open_console
from tests.utils.waiting import wait_for

CONTROL = f"/vessels/{VESSEL}/control"
CONSOLE_ID = re.compile(r"^console-[0-9a-f]{4}$")


def console_id(page: Page) -> str:
    client = page.evaluate("sessionStorage.getItem('ferry.client')")
    assert CONSOLE_ID.match(client)
    return client


def test_a_second_console_takes_control_and_the_first_is_refused(page: Page, backend: Backend, browser: Browser):
    first = open_console(page, backend)
    context = browser.new_context(viewport=VIEWPORT)
    second = open_console(context.new_page(), backend)
    a, b = console_id(first), console_id(second)
    try:
        first.click("#control button.take-control")
        expect(first.locator("#control .control-holder")).to_have_text(re.compile(r"^You have control since \d\d:"))
        # The second reads who holds control every 3 s.
        expect(second.locator("#control")).to_have_attribute("data-state", "other", timeout=5000)
        expect(second.locator("#control .control-holder")).to_contain_text(f"{a} (operator) has control since")

        take = second.locator("#control button.take-control")
        take.click()
        expect(take).to_have_text(f"Take over from {a}?")
        assert backend.api.get(CONTROL).json()["holder"]["client"] == a  # nothing taken before the confirmation
        take.click()
        expect(second.locator("#control .control-holder")).to_have_text(re.compile(r"^You have control since"))
        assert backend.api.get(CONTROL).json()["holder"]["client"] == b

        # The first learns at its next renewal who took it, and when.
        holder = first.locator("#control .control-holder")
        expect(holder).to_have_text(re.compile(rf"^{b} \(operator\) has control since \d\d:\d\d:\d\d$"), timeout=5000)
        # Safe mode, which any console or script may set; the DP node's confirmation can miss its second
        # on a loaded machine (503, as in one CI-like run beside another suite), and it is set all the same.
        answer = backend.api.post(f"/vessels/{VESSEL}/safe-mode", json={"reason": "authority test"})
        assert answer.status_code in (200, 503), answer.text
        wait_for(lambda: backend.state()["mode"] == "safe", timeout_s=5, what="safe mode")
        rearm = first.locator("#manual-panel button[data-action=rearm]")
        rearm.click()
        rearm.click()
        expect(first.locator("#notice")).to_have_text(
            re.compile(
                rf"^Console '{b}' \(operator 'operator'\) has had control of '{VESSEL}' since \d\d:\d\d:\d\d UTC; "
                rf"take control \(POST /api/v1/vessels/{VESSEL}/control\) to command it\.$"
            )
        )
        assert backend.state()["mode"] == "safe"  # refused: nothing changed
        first.screenshot(path="/tmp/authority-first.png")
        second.screenshot(path="/tmp/authority-second.png")
        second.goto("about:blank")  # the holder's page closes: it gives control back at once
        wait_for(lambda: backend.api.get(CONTROL).json()["holder"] is None, timeout_s=2, what="control released")
    finally:
        # The next test's reset commands as a script, which a held lease would refuse; the holder
        # closes first, as it would renew what it held.
        context.close()
        for client in (b, a):
            backend.api.delete(CONTROL, headers={"X-Ferry-Client": client}).raise_for_status()
