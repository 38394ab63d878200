/**
 * The top bar's readings: the vessel's mode, its mission, sim time, the telemetry link's status and
 * its health (round trip and telemetry age, amber then red as they near and pass manual control's limits).
 */

import type { VesselState } from "../api/client";
import { formatDuration } from "../format";
import { type LinkLimits, type LinkReading, linkLevel, linkReadingText } from "../link";
import type { LinkStatus } from "../telemetry";

export function linkText(status: LinkStatus): string {
  switch (status.kind) {
    case "connecting": return "connecting…";
    case "live": return "live";
    case "stale": return `no data for ${Math.round(status.silentS)} s`;
    case "retrying": return `reconnecting in ${status.inS} s (${status.reason})`;
    case "refused": return `refused: ${status.reason}`;
  }
}

export class StatusBar {
  private readonly mode: HTMLElement;
  private readonly mission: HTMLElement;
  private readonly clock: HTMLElement;
  private readonly link: HTMLElement;
  private readonly linkHealth: HTMLElement;

  constructor(root: HTMLElement) {
    this.mode = root.querySelector("#mode")!;
    this.mission = root.querySelector("#mission-ref")!;
    this.clock = root.querySelector("#clock")!;
    this.link = root.querySelector("#link")!;
    this.linkHealth = root.querySelector("#link-health")!;
  }

  showState(state: VesselState): void {
    this.mode.dataset.mode = state.mode;
    this.mode.textContent = state.mode.toUpperCase();
    this.mission.textContent = state.mission ? `${state.mission.state} · ${state.mission.id}` : "no mission";
    this.clock.textContent = `t ${formatDuration(state.t)}`;
  }

  showLink(status: LinkStatus): void {
    this.link.dataset.kind = status.kind;
    this.link.textContent = linkText(status);
  }

  showLinkHealth(reading: LinkReading, limits: LinkLimits | null): void {
    this.linkHealth.dataset.level = linkLevel(reading, limits);
    this.linkHealth.textContent = linkReadingText(reading);
  }
}
