/** The mission panel: the state machine with its active states lit, and the mission's numbers. */

import { PLAN_ARRIVED_DEG, PLAN_ARRIVED_M } from "../config";
import { formatDistance, formatDuration, formatEnergy } from "../format";
import type { Mission, Trajectory } from "../messages";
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

  /** Draw a mission (null: none) as of sim time `now`. */
  show(mission: Mission | null, now: number | null = null): void {
    const { phases, planning, outside } = stateDiagram(mission);
    this.diagram.innerHTML =
      `<div class="state-row phases">${phases.map(boxHtml).join('<span class="arrow">→</span>')}</div>` +
      `<div class="state-row planning">${planning.map(boxHtml).join("")}</div>` +
      `<div class="state-row outside">${outside.map(boxHtml).join("")}</div>`;
    const m = mission?.metrics;
    this.stats.kind.textContent = mission ? `${mission.kind} ${mission.id}` : "none";
    this.stats.elapsed.textContent = formatDuration(m?.elapsed_s);
    this.stats.eta.textContent = formatDuration(mission && now !== null ? remainingS(mission, now) : null);
    this.stats.distance.textContent = formatDistance(m?.distance_m);
    this.stats.energy.textContent = formatEnergy(m?.energy_wh);
    this.stats.error.textContent = mission?.error ?? "";
  }
}

/**
 * Time left on the plan being followed (of a crossing: the current leg's), at sim time `now`: to the
 * first sample from which the plan stays at its last pose. Plan samples are stamped on the bus
 * clock. A transit plan comes to rest at its last sample; a docking plan has a fixed horizon and
 * spends its last minute or so creeping the final centimetres, so its last sample would overstate
 * the time left by as much (and, held at the pose while a transit is planned, never come nearer).
 */
export function remainingS(mission: Pick<Mission, "plan">, now: number): number | null {
  const points = mission.plan?.points;
  if (!points?.length) return null;
  const last = points[points.length - 1];
  const there = (p: Sample) => Math.hypot(p.north - last.north, p.east - last.east) <= PLAN_ARRIVED_M &&
    Math.abs(((p.heading_deg - last.heading_deg) % 360 + 540) % 360 - 180) <= PLAN_ARRIVED_DEG;
  let k = points.length - 1;
  while (k > 0 && there(points[k - 1])) k--;
  return Math.max(0, points[k].t - now);
}

type Sample = Trajectory["points"][number];

function boxHtml(box: StateBox): string {
  return `<span class="state ${box.status}" data-state="${box.family}">${box.label}</span>`;
}
