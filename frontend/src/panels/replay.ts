/**
 * Replay of a past mission: the ended missions to pick from (the mission panel's "Past missions"), and a
 * player under the map that plays one back from its recording on its own layer at 1x to 20x, with a
 * timeline to scrub, the mission's states, alarms and events at the time shown. The live vessel,
 * its panels and its commands go on as they were.
 */

import { formatDuration } from "../format";
import type { ReplayLayer } from "../map/replay";
import type { Mission } from "../messages";
import { hasEnded } from "../missionStates";
import { type MissionReplay, REPLAY_SPEEDS, Timeline, advance } from "../replay";
import type { NedPose } from "../geometry";
import { textElement } from "../ui/dom";

export interface ReplaySource {
  /** Every mission the backend knows of, newest first. */
  missions(): Promise<Mission[]>;
  replay(id: string): Promise<MissionReplay>;
}

/** Choice: the replay speed a player starts at. */
const DEFAULT_SPEED = 10;
/** Choice: the events listed under the timeline, newest first. */
const EVENTS_SHOWN = 3;

export class ReplayPanel {
  private timeline: Timeline | null = null;
  private time = 0;
  private playing = false;
  private lastFrameMs: number | null = null;
  private drawn: NedPose | null = null;
  private readonly play: HTMLButtonElement;
  private readonly speed: HTMLSelectElement;
  private readonly scrub: HTMLInputElement;
  private readonly parts: Record<"title" | "clock" | "states" | "alarms" | "events", HTMLElement>;

  constructor(
    private readonly toggle: HTMLButtonElement,
    private readonly list: HTMLOListElement,
    private readonly bar: HTMLElement,
    private readonly layer: ReplayLayer,
    private readonly source: ReplaySource,
    private readonly run: (action: () => Promise<void>) => void,
  ) {
    this.play = bar.querySelector("button.replay-play")!;
    this.speed = bar.querySelector("select.replay-speed")!;
    this.scrub = bar.querySelector("input.replay-scrub")!;
    const part = (name: string) => bar.querySelector<HTMLElement>(`.replay-${name}`)!;
    this.parts = { title: part("title"), clock: part("clock"), states: part("states"), alarms: part("alarms"), events: part("events") };
    this.speed.replaceChildren(...REPLAY_SPEEDS.map((s) => new Option(`${s}×`, String(s), s === DEFAULT_SPEED, s === DEFAULT_SPEED)));
    toggle.addEventListener("click", () => this.showList(list.hidden));
    this.play.addEventListener("click", () => (this.playing ? this.pause() : this.resume()));
    this.scrub.addEventListener("input", () => this.seek(Number(this.scrub.value)));
    bar.querySelector("button.replay-close")!.addEventListener("click", () => this.close());
  }

  /** The recording time shown, and the pose drawn there (null: no replay open). */
  get shown(): { t: number; pose: NedPose | null } | null {
    return this.timeline ? { t: this.time, pose: this.drawn } : null;
  }

  /** Open (listing the ended missions afresh) or close the list. */
  showList(open: boolean): void {
    this.list.hidden = !open;
    this.toggle.setAttribute("aria-expanded", String(open));
    this.toggle.textContent = `Past missions ${open ? "▾" : "▸"}`;
    if (open) this.run(() => this.refresh());
  }

  /** List the ended missions again. */
  async refresh(): Promise<void> {
    const ended = (await this.source.missions()).filter(hasEnded);
    if (!ended.length) {
      this.list.replaceChildren(textElement("li", "No mission has ended yet.", "empty"));
      return;
    }
    this.list.replaceChildren(...ended.map((mission) => this.item(mission)));
  }

  /** Open a mission's replay at its start, playing. */
  async open(id: string): Promise<void> {
    const replay = await this.source.replay(id);
    this.pause();
    this.timeline = new Timeline(replay);
    this.scrub.min = String(replay.start_t);
    this.scrub.max = String(replay.end_t);
    this.scrub.step = "0.1";
    this.parts.title.textContent = `Replay ${replay.kind} ${replay.mission_id}`;
    this.bar.hidden = false;
    this.layer.fit(this.timeline);
    this.seek(replay.start_t);
    this.resume();
  }

  close(): void {
    this.pause();
    this.timeline = this.drawn = null;
    this.layer.clear();
    this.bar.hidden = true;
  }

  /** Show recording time t (clamped to the recording). */
  seek(t: number): void {
    const timeline = this.timeline;
    if (!timeline) return;
    this.time = Math.min(timeline.end, Math.max(timeline.start, t));
    this.drawn = this.layer.show(timeline, this.time);
    this.scrub.value = String(this.time);
    this.parts.clock.textContent = `${formatDuration(this.time - timeline.start)} / ${formatDuration(timeline.end - timeline.start)}`;
    this.parts.states.textContent = timeline.statesAt(this.time).join(" · ") || "—";
    const alarms = timeline.alarmsAt(this.time);
    this.parts.alarms.textContent = alarms.length ? `${alarms.length} alarm${alarms.length > 1 ? "s" : ""}: ${alarms[0].text}` : "no alarms";
    this.parts.alarms.dataset.severity = alarms[0]?.severity ?? "none";
    this.parts.events.replaceChildren(...timeline.eventsUntil(this.time, EVENTS_SHOWN).map((e) =>
      textElement("li", `${formatDuration(e.t - timeline.start)} ${e.source}: ${e.message}`, `event ${e.level}`)));
    this.bar.dataset.t = this.time.toFixed(2);
  }

  private resume(): void {
    const timeline = this.timeline;
    if (!timeline) return;
    if (this.time >= timeline.end) this.seek(timeline.start);  // play again from the start
    this.playing = true;
    this.lastFrameMs = null;
    this.play.textContent = "❚❚";
    this.play.title = "Pause";
    requestAnimationFrame(this.frame);
  }

  private pause(): void {
    this.playing = false;
    this.play.textContent = "▶";
    this.play.title = "Play";
  }

  private readonly frame = (nowMs: number) => {
    const timeline = this.timeline;
    if (!this.playing || !timeline) return;
    const wallS = this.lastFrameMs === null ? 0 : (nowMs - this.lastFrameMs) / 1000;
    this.lastFrameMs = nowMs;
    this.seek(advance(this.time, wallS, Number(this.speed.value), timeline.end));
    if (this.time >= timeline.end) this.pause();
    else requestAnimationFrame(this.frame);
  };

  private item(mission: Mission): HTMLLIElement {
    const item = textElement("li", "", `past-mission ${mission.state.toLowerCase()}`);
    const history = mission.history;
    const span = history.length ? (history[history.length - 1].entered_t - history[0].entered_t) : null;
    item.append(
      textElement("span", `${mission.kind} ${mission.id}`, "past-mission-name"),
      textElement("span", `${mission.state} · ${formatDuration(span)}`, "past-mission-state"),
    );
    if (mission.error) item.title = mission.error;
    const button = textElement("button", "Replay", "replay-open");
    button.type = "button";
    button.addEventListener("click", () => this.run(() => this.open(mission.id)));
    item.append(button);
    return item;
  }
}
