import { describe, expect, it } from "vitest";

import { healthText, type VesselHealth } from "../src/panels/health";

const alive = { alive: true, age_s: 0.1, restarts: 0, detail: "" };

function health(overrides: Partial<VesselHealth>): VesselHealth {
  return { vessel: "milliampere", nav_age_s: 0.05, nav_stale: false, components: { simulator: alive, observer: alive, control: alive }, ...overrides };
}

describe("healthText", () => {
  it("is ok while every component beats and navigation is current", () => {
    expect(healthText(health({}))).toEqual({ ok: true, text: "vessel side ok" });
  });

  it("names each silent component with how long it has been silent, and stale navigation", () => {
    const dead = { alive: false, age_s: 3.4, restarts: 0, detail: "" };
    const text = healthText(health({ components: { simulator: dead, control: alive }, nav_stale: true, nav_age_s: 3.5 }));
    expect(text).toEqual({ ok: false, text: "simulator silent 3 s · navigation 4 s old" });
  });

  it("says when a component was never heard", () => {
    const never = { alive: false, age_s: null, restarts: 0, detail: "" };
    expect(healthText(health({ components: { simulator: alive, control: never } })).text).toBe("DP node not heard");
  });

  it("names a dead observer apart from the navigation it leaves stale", () => {
    const dead = { alive: false, age_s: 2.2, restarts: 0, detail: "" };
    const text = healthText(health({ components: { simulator: alive, observer: dead, control: alive }, nav_stale: true, nav_age_s: 2.3 }));
    expect(text).toEqual({ ok: false, text: "navigation observer silent 2 s · navigation 2 s old" });
  });
});
