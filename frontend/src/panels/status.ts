/** The top bar's readings: the vessel's mode, its mission, sim time and the telemetry link. */

import type { VesselState } from "../api/client";
import { formatDuration } from "../format";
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

  constructor(root: HTMLElement) {
    this.mode = root.querySelector("#mode")!;
    this.mission = root.querySelector("#mission-ref")!;
    this.clock = root.querySelector("#clock")!;
    this.link = root.querySelector("#link")!;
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
}
