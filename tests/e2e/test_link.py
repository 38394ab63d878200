"""Link health (issue 22 item 3's "must show"): with what the backend sends delayed by a proxy, the
console's header shows the round trip over its limit and manual control is refused on screen, and
nothing reaches the backend; with the delay gone, the same key steers again."""

from __future__ import annotations

import re

from playwright.sync_api import Page, expect

from tests.e2e.conftest import OPERATOR, VESSEL, Backend, screenshot
from tests.utils.delay_proxy import DelayProxy
from tests.utils.waiting import wait_for

DELAY_S = 0.8
"""Choice: what the backend sends is held 0.8 s, so the round trip is well over the 500 ms limit."""
SHOTS = "/tmp/link-shots"


def manual_commands(backend: Backend) -> list[dict]:
    return [e for e in backend.api.get("/audit", params={"limit": 1000}).json() if e["path"].endswith("/manual")]


def test_manual_control_is_refused_over_a_delayed_link(page: Page, backend: Backend):
    health = page.locator("#link-health")
    refusal = page.locator("#manual-panel .manual-refusal")
    port = int(backend.url.rsplit(":", 1)[1])
    with DelayProxy(port).running() as proxy:
        page.goto(f"http://127.0.0.1:{proxy.port}/?token={OPERATOR}")
        page.wait_for_function("document.querySelector('#link').dataset.kind === 'live'")
        expect(health).to_have_attribute("data-level", "good", timeout=10_000)
        expect(health).to_have_text(re.compile(r"^RTT \d+ ms · 0\.\d s$"))
        backend.api.post(f"/vessels/{VESSEL}/safe-mode", json={"reason": "link test"}).raise_for_status()
        expect(page.locator("#manual-panel")).to_be_visible()
        page.locator("header.topbar").screenshot(path=f"{SHOTS}/header-good.png")

        proxy.delay_s = DELAY_S
        # A ping unanswered for 500 ms turns it red; the pong through the delay then gives the round trip.
        expect(health).to_have_attribute("data-level", "poor", timeout=10_000)
        page.wait_for_function(
            "ms => parseInt(document.querySelector('#link-health').textContent.slice(4)) >= ms", arg=DELAY_S * 1000
        )
        before = len(manual_commands(backend))
        page.keyboard.down("w")
        expect(refusal).to_be_visible()
        expect(refusal).to_contain_text(
            re.compile(r"Manual control refused: the round trip is \d+ ms, over the 500 ms limit\.")
        )
        page.wait_for_timeout(1500)  # seven of the 5 Hz manual ticks
        page.locator("header.topbar").screenshot(path=f"{SHOTS}/header-poor.png")
        screenshot(page, "link-refused")
        assert len(manual_commands(backend)) == before, "a manual command was sent over the delayed link"
        assert all(abs(th["force_n"]) < 20 for th in backend.state()["thrusters"])
        page.keyboard.up("w")

        proxy.delay_s = 0.0
        expect(health).to_have_attribute("data-level", "good", timeout=10_000)
        expect(refusal).to_be_hidden()
        page.keyboard.down("w")
        wait_for(
            lambda: len(manual_commands(backend)) > before, timeout_s=5, what="a manual command once the link is good"
        )
        page.keyboard.up("w")
        sent = manual_commands(backend)[0]
        assert sent["accepted"] and '"rtt_s"' in sent["body"] and '"telemetry_age_s"' in sent["body"]
