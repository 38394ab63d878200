/** The mission panel: the state machine with its active states lit, and the mission's numbers. */

import { formatDistance, formatDuration, formatEnergy } from "../format";
import type { Mission } from "../messages";
import { type StateBox, stateDiagram } from "../missionStates";

export class MissionPanel {
  private readonly diagram: HTMLElement;
  private readonly stats: Record<"kind" | "elapsed" | "eta" | "distance" | "energy" | "error", HTMLElement>;

  constructor(root: HTMLElement) {
    this.diagram = root.querySelector(".state-diagram")!;
    const stat = (name: string) => root.querySelector<HTMLElement>(`[data-stat=${name}]`)!;
    this.stats = {
      kind: stat("kind"), elapsed: stat("elapsed"), eta: stat("eta"),
      distance: stat("distance"), energy: stat("energy"), error: stat("error"),
    };
    this.show(null);
  }

  /** Draw a mission (null: none). */
  show(mission: Mission | null): void {
    const { phases, planning, outside } = stateDiagram(mission);
    this.diagram.innerHTML =
      `<div class="state-row phases">${phases.map(boxHtml).join('<span class="arrow">→</span>')}</div>` +
      `<div class="state-row planning">${planning.map(boxHtml).join("")}</div>` +
      `<div class="state-row outside">${outside.map(boxHtml).join("")}</div>`;
    const m = mission?.metrics;
    this.stats.kind.textContent = mission ? `${mission.kind} ${mission.id}` : "none";
    this.stats.elapsed.textContent = formatDuration(m?.elapsed_s);
    this.stats.eta.textContent = formatDuration(m?.eta_s);
    this.stats.distance.textContent = formatDistance(m?.distance_m);
    this.stats.energy.textContent = formatEnergy(m?.energy_wh);
    this.stats.error.textContent = mission?.error ?? "";
  }
}

function boxHtml(box: StateBox): string {
  return `<span class="state ${box.status}" data-state="${box.family}">${box.label}</span>`;
}
