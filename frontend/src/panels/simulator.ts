/**
 * The simulator panel (issue 22): time scale, wind with gusts, traffic placed by a click on the map
 * and listed with a delete button each, and the reset of the vessel to a berth. It is shown only
 * where a simulator answers (main.ts asks GET /sim): a real vessel has no such controls. It opens
 * and closes by its heading (a <details>), closed at first so the events keep their room. An
 * observer sees the settings but its controls are disabled, as the backend would refuse them.
 * Every field is checked here first (simInputs.ts); a wrong one is named on the panel, nothing sent.
 */

import type { Clock, SimControls, Target, Wind } from "../api/sim";
import { formatDegrees, formatNumber } from "../format";
import type { Ned } from "../geometry";
import type { Berth } from "../map/harbour";
import type { MapView } from "../map/view";
import { InputError, freeTargetId, readTargetMotion, readTimeScale, readWind } from "../simInputs";
import { textElement } from "../ui/dom";

/** What the panel asks of the simulator: SimControls, or a stand-in in a test. */
export type SimulatorPort = Pick<SimControls, "setTimeScale" | "wind" | "setWind" | "traffic" | "addTarget" | "removeTarget" | "resetToBerth">;
/** Where a target is placed: the map. */
export type PointPicker = Pick<MapView, "pickPoint" | "cancelPick">;

const PLACE_TEXT = "Place";

export class SimulatorPanel {
  private readonly clock: HTMLElement;
  private readonly error: HTMLElement;
  private readonly list: HTMLOListElement;
  private readonly place: HTMLButtonElement;
  private readonly berth: HTMLSelectElement;
  private targets: readonly Target[] = [];
  private shownTargets = "";

  constructor(
    private readonly root: HTMLElement,
    private readonly sim: SimulatorPort,
    private readonly picker: PointPicker,
    berths: readonly Berth[],
    canCommand: boolean,
    private readonly run: (action: () => Promise<void>) => void,
  ) {
    this.clock = root.querySelector(".sim-clock")!;
    this.error = root.querySelector(".sim-error")!;
    this.list = root.querySelector("ol.sim-targets")!;
    this.place = this.button("place-target");
    this.berth = root.querySelector("select[name=reset-berth]")!;
    // Options built as elements: a berth's name is the map's text, never markup.
    this.berth.replaceChildren(...berths.map((b) => new Option(b.name, b.id)));
    root.querySelector<HTMLFieldSetElement>("fieldset.sim-controls")!.disabled = !canCommand;
    root.querySelector<HTMLElement>(".sim-readonly")!.hidden = canCommand;

    this.button("time-scale").onclick = () => this.checked(() => readTimeScale(this.field("time-scale")), (scale) =>
      this.run(async () => this.show(await this.sim.setTimeScale(scale))));
    this.button("wind").onclick = () => this.checked(() => readWind({
      speed: this.field("wind-speed"), fromDeg: this.field("wind-from"), gustStd: this.field("wind-gust"),
    }), (wind) => this.run(async () => this.showWind(await this.sim.setWind(wind))));
    this.place.onclick = () => this.placePressed();
    this.button("reset").onclick = () => this.run(async () => {
      if (!this.berth.value) throw new Error("There is no berth to reset to: the harbour map has none, or did not load.");
      await this.sim.resetToBerth(this.berth.value);
    });
    this.list.addEventListener("click", (event) => {
      const id = (event.target as HTMLElement).closest<HTMLElement>("[data-delete]")?.dataset.delete;
      if (id !== undefined) this.run(async () => {
        await this.sim.removeTarget(id);
        this.showTraffic(await this.sim.traffic());
      });
    });
  }

  /** Show the panel, a simulator having answered with its clock, and read its wind and traffic. */
  open(clock: Clock): void {
    this.root.hidden = false;
    this.show(clock);
    this.run(async () => this.showWind(await this.sim.wind()));
    this.run(async () => this.showTraffic(await this.sim.traffic()));
  }

  show(clock: Clock): void {
    const scale = clock.time_scale === "max" ? "max" : `×${clock.time_scale}`;
    this.clock.textContent = `${scale}${clock.running ? "" : " · paused"}`;
    this.setField("time-scale", String(clock.time_scale));
  }

  showWind(wind: Wind): void {
    this.setField("wind-speed", String(wind.speed));
    this.setField("wind-from", String(wind.from_deg));
    this.setField("wind-gust", String(wind.gust_std ?? 0));
  }

  /** The simulator's targets (GET /sim/traffic, or the telemetry's `traffic` at 10 Hz). */
  showTraffic(targets: readonly Target[]): void {
    this.targets = targets;
    // Redrawn only when what it says changes: at 10 Hz a redraw would swallow a click on delete.
    const rows = targets.map((t) => [t.id, `${formatDegrees(t.course_deg)} · ${formatNumber(t.speed, 1, "m/s")}`]);
    const key = JSON.stringify(rows);
    if (key === this.shownTargets) return;
    this.shownTargets = key;
    this.list.replaceChildren(...rows.map(([id, motion]) => {
      const item = document.createElement("li");
      const remove = textElement("button", "✕", "icon");
      remove.type = "button";
      remove.dataset.delete = id;
      remove.title = `Remove ${id}`;
      remove.ariaLabel = `Remove ${id}`;
      item.append(textElement("span", id, "target-id"), textElement("span", motion, "target-motion"), remove);
      return item;
    }));
  }

  /** Check the fields first: a refusal is shown on the panel and nothing is sent. */
  private checked<T>(read: () => T, send: (value: T) => void): void {
    let value: T;
    try {
      value = read();
    } catch (error) {
      if (!(error instanceof InputError)) throw error;
      this.error.textContent = error.message;
      return;
    }
    this.error.textContent = "";
    send(value);
  }

  /** First press: the next map click places a target; pressed again before that, it cancels. */
  private placePressed(): void {
    if (this.place.classList.contains("armed")) {
      this.picker.cancelPick();
      return;
    }
    this.checked(() => readTargetMotion({ courseDeg: this.field("target-course"), speed: this.field("target-speed") }),
      (motion) => this.run(async () => {
        this.place.classList.add("armed");
        this.place.textContent = "Cancel"; // until the map is clicked
        let at: Ned | null;
        try {
          at = await this.picker.pickPoint();
        } finally {
          this.place.classList.remove("armed");
          this.place.textContent = PLACE_TEXT;
        }
        if (!at) return;
        await this.sim.addTarget({
          id: freeTargetId(this.targets.map((t) => t.id)),
          pose: { north: at.north, east: at.east, heading_deg: motion.course_deg },
          ...motion,
        });
        this.showTraffic(await this.sim.traffic());
      }));
  }

  private button(action: string): HTMLButtonElement {
    return this.root.querySelector<HTMLButtonElement>(`button[data-action=${action}]`)!;
  }

  private field(name: string): string {
    return this.root.querySelector<HTMLInputElement>(`input[name=${name}]`)!.value;
  }

  /** Fill a field with the simulator's value, unless the operator is typing in it. */
  private setField(name: string, value: string): void {
    const input = this.root.querySelector<HTMLInputElement>(`input[name=${name}]`)!;
    if (document.activeElement !== input) input.value = value;
  }
}
