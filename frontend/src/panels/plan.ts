/**
 * Plan and operate: the route's waypoints with each leg's bearing and length, a transit preview
 * (energy, duration), the destination berth for a crossing, and the buttons that start, resume a
 * Hold (docs/fault-responses.md) and abort.
 * The panel only gathers what the operator chose; the console's actions talk to the backend.
 */

import { type Ned, type NedPose, legs, routePoses } from "../geometry";
import { formatBearing, formatDistance, formatDuration, formatEnergy } from "../format";
import type { Berth } from "../map/harbour";
import type { Trajectory } from "../messages";
import type { Route } from "../route";

export interface PlanActions {
  startWaypoints(poses: NedPose[]): Promise<void>;
  previewTransit(goal: NedPose): Promise<Trajectory>;
  /** The preview no longer answers what is drawn (the route or berth changed, a mission started). */
  dropPreview(): void;
  startCrossing(berth: Berth): Promise<void>;
  resume(): Promise<void>;
  abort(): Promise<void>;
}

export class PlanPanel {
  private readonly list: HTMLOListElement;
  private readonly berthSelect: HTMLSelectElement;
  private readonly previewText: HTMLElement;
  private readonly buttons: Record<"waypoints" | "preview" | "clear" | "crossing" | "resume" | "abort", HTMLButtonElement>;
  private missionActive = false;
  private held = false;

  constructor(
    root: HTMLElement,
    private readonly route: Route,
    private readonly berths: Berth[],
    private readonly vessel: () => Ned | null,
    actions: PlanActions,
    run: (action: () => Promise<void>) => void,
  ) {
    this.list = root.querySelector("ol.waypoints")!;
    this.berthSelect = root.querySelector("select[name=berth]")!;
    this.previewText = root.querySelector(".preview-result")!;
    const button = (name: string) => root.querySelector<HTMLButtonElement>(`button[data-action=${name}]`)!;
    this.buttons = {
      waypoints: button("start-waypoints"), preview: button("preview"), clear: button("clear"),
      crossing: button("start-crossing"), resume: button("resume"), abort: button("abort"),
    };
    // Options built as elements: a berth's name is the map's text, never markup.
    this.berthSelect.replaceChildren(...berths.map((b) => new Option(b.name, b.id)));

    const dropPreview = () => {
      this.previewText.textContent = "";
      actions.dropPreview();
    };
    this.buttons.clear.onclick = () => route.clear();
    this.buttons.waypoints.onclick = () => run(async () => {
      await actions.startWaypoints(this.poses());
      dropPreview();
    });
    this.buttons.preview.onclick = () => run(async () => {
      const { pose, name } = this.previewGoal();
      this.previewText.textContent = `planning to ${name}…`;
      try {
        const plan = await actions.previewTransit(pose);
        this.previewText.textContent = `Preview to ${name}: ${formatDuration(plan.duration_s)} · ` +
          `${formatEnergy(plan.energy_wh)} · ${formatDistance(plan.length_m)}`;
      } catch (error) {
        this.previewText.textContent = "";
        throw error;
      }
    });
    this.buttons.crossing.onclick = () => run(async () => {
      await actions.startCrossing(this.selectedBerth());
      dropPreview();
    });
    // A preview with no route went to the berth picked: another berth makes it stale.
    this.berthSelect.onchange = () => {
      if (!route.waypoints.length) dropPreview();
    };
    route.onChange(dropPreview);
    this.buttons.resume.onclick = () => run(() => actions.resume());
    this.buttons.abort.onclick = () => run(() => actions.abort());
    this.list.addEventListener("click", (event) => {
      const index = (event.target as HTMLElement).closest<HTMLElement>("[data-delete]")?.dataset.delete;
      if (index !== undefined) route.remove(Number(index));
    });
    route.onChange(() => this.render());
    this.render();
  }

  /** Buttons that make sense now: no second mission while one runs, no abort without one, no
   * resume but from a Hold. */
  setMissionActive(active: boolean, held = false): void {
    this.missionActive = active;
    this.held = held;
    this.render();
  }

  /**
   * Show the list. Rows are rebuilt only when their number changes, and otherwise only their text,
   * so that the vessel moving (which changes the first leg) never swaps a button under the pointer.
   */
  render(): void {
    const points = this.route.waypoints;
    const start = this.vessel();
    if (this.list.children.length !== points.length) {
      this.list.innerHTML = points.map((_, i) =>
        `<li><span class="wp-name">WP${i + 1}</span><span class="wp-leg"></span><span class="wp-pos"></span>` +
        `<button type="button" class="icon" data-delete="${i}" title="Delete WP${i + 1}" aria-label="Delete WP${i + 1}">×</button></li>`,
      ).join("");
    }
    // Each waypoint's row shows the leg into it; the leg into the next waypoint starts at the
    // vessel, when known (the first, unless a mission sailing the route has reached some).
    const into = [null, ...legs(points)];
    const next = this.route.next;
    if (start && next < points.length) into[next] = legs([start, points[next]])[0];
    [...this.list.children].forEach((row, i) => {
      const leg = into[i];
      row.classList.toggle("reached", i < next);
      row.querySelector(".wp-leg")!.textContent = i < next ? "reached"
        : leg ? `${formatBearing(leg.bearing)} · ${formatDistance(leg.length)}` : "";
      row.querySelector(".wp-pos")!.textContent = `N ${points[i].north.toFixed(1)} E ${points[i].east.toFixed(1)}`;
    });
    const total = into.slice(next).reduce((sum, leg) => sum + (leg?.length ?? 0), 0);
    this.list.dataset.total = points.length ? `total ${formatDistance(total)}` : "Click the map to add waypoints.";
    this.buttons.waypoints.disabled = this.missionActive || points.length === 0 || !start;
    this.buttons.clear.disabled = points.length === 0;
    this.buttons.crossing.disabled = this.missionActive;
    this.buttons.resume.disabled = !this.held;
    this.buttons.abort.disabled = !this.missionActive;
  }

  private poses(): NedPose[] {
    return routePoses(this.vessel()!, this.route.waypoints);
  }

  /**
   * The preview goes straight from the vessel to the route's last waypoint (a mission plans leg by
   * leg), or to the berth picked when there is no route; `name` says which, as the answer will.
   */
  private previewGoal(): { pose: NedPose; name: string } {
    const poses = this.vessel() ? this.poses() : [];
    if (poses.length) return { pose: poses[poses.length - 1], name: `WP${poses.length}` };
    const berth = this.selectedBerth();
    return { pose: berth, name: berth.name };
  }

  private selectedBerth(): Berth {
    const berth = this.berths.find((b) => b.id === this.berthSelect.value);
    if (!berth) throw new Error("There is no berth to go to: the harbour map has none, or did not load.");
    return berth;
  }
}
