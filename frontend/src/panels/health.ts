/**
 * The vessel side's health in the top bar (backend/health.py, WebSocket type `health`): green while
 * the simulator, the navigation observer and the DP node beat and navigation is current, red and naming what failed as soon
 * as one goes silent, so the operator sees at once what failed and for how long.
 */

import type { Schemas } from "../api/client";

export type VesselHealth = Schemas["VesselHealth"];

const NAMES: Record<string, string> = { simulator: "simulator", observer: "navigation observer", control: "DP node" };

/** What the indicator says, and whether all is well. */
export function healthText(health: VesselHealth): { ok: boolean; text: string } {
  const failed = Object.entries(health.components)
    .filter(([, c]) => !c.alive)
    .map(([name, c]) => `${NAMES[name] ?? name} ${c.age_s == null ? "not heard" : `silent ${Math.round(c.age_s)} s`}`);
  if (health.nav_stale) {
    failed.push(health.nav_age_s == null ? "no navigation" : `navigation ${Math.round(health.nav_age_s)} s old`);
  }
  return failed.length ? { ok: false, text: failed.join(" · ") } : { ok: true, text: "vessel side ok" };
}

export class HealthIndicator {
  constructor(private readonly element: HTMLElement) {}

  show(health: VesselHealth): void {
    const { ok, text } = healthText(health);
    this.element.dataset.ok = String(ok);
    this.element.textContent = text;
    this.element.title = ok ? "Simulator, observer and DP node heard within 0.8 s; navigation current" : `Vessel side: ${text}`;
  }
}
