/**
 * Alarms above everything else (issue 22): a bar under the top bar with the alarms not cleared, by
 * severity, the unacknowledged ones flashing until acknowledged, each with an acknowledge button for
 * an operator (an observer's console has none); a history in the sidebar; a sound, off by default.
 * The bar sits below the top bar, not above it, so that safe mode never moves under the operator's
 * hand; it is hidden while no alarm is live.
 */

import { type Alarm, AlarmBook, stateText, unacknowledged } from "../alarms";
import { formatClockTime } from "../format";
import { textElement } from "../ui/dom";

export interface AlarmActions {
  /** null: this console may not acknowledge (an observer's token). */
  acknowledge: ((alarm: Alarm) => Promise<Alarm>) | null;
  run: (action: () => Promise<void>) => void;
}

const SEVERITY_TEXT = { alarm: "ALARM", warning: "WARNING", caution: "CAUTION" } as const;
/** Choice: an unacknowledged alarm beeps every 2 s while the sound is on. */
const BEEP_EVERY_S = 2;

export class AlarmBoard {
  readonly book = new AlarmBook();
  private readonly sound = new AlarmSound();

  constructor(
    private readonly bar: HTMLElement,
    private readonly historyList: HTMLOListElement,
    soundToggle: HTMLInputElement,
    private readonly actions: AlarmActions,
  ) {
    soundToggle.checked = false;
    soundToggle.addEventListener("change", () => this.sound.enable(soundToggle.checked));
    window.setInterval(() => this.sound.sound(this.book.live()), 1000);
  }

  /** An alarm from the backend (GET /alarms, an `alarm` message, an acknowledge's answer). */
  show(alarm: Alarm): void {
    if (this.book.apply(alarm)) this.render();
  }

  private render(): void {
    const live = this.book.live();
    this.bar.hidden = live.length === 0;
    this.bar.replaceChildren(...live.map((alarm) => this.row(alarm)));
    this.historyList.replaceChildren(...this.book.history().map(historyItem));
  }

  private row(alarm: Alarm): HTMLElement {
    const row = document.createElement("div");
    row.className = "alarm-row";
    row.classList.toggle("unacknowledged", unacknowledged(alarm));
    row.dataset.severity = alarm.severity;
    row.dataset.id = String(alarm.id);
    row.dataset.state = alarm.state;
    row.setAttribute("role", unacknowledged(alarm) ? "alert" : "status");
    const mark = alarm.state === "rectified_unacknowledged" ? " ✓" : "";
    row.append(
      textElement("span", SEVERITY_TEXT[alarm.severity] + mark, "alarm-severity"),
      textElement("span", alarm.text, "alarm-text"),
      textElement("span", `${alarm.source} · ${formatClockTime(alarm.raised_at)} · ${stateText(alarm)}`, "alarm-meta"),
    );
    const acknowledge = this.actions.acknowledge;
    if (acknowledge && unacknowledged(alarm)) {
      const button = textElement("button", "Acknowledge", "alarm-ack");
      button.type = "button";
      button.addEventListener("click", () => this.actions.run(async () => {
        button.disabled = true;
        try {
          this.show(await acknowledge(alarm));
        } finally {
          button.disabled = false;
        }
      }));
      row.append(button);
    }
    return row;
  }
}

function historyItem(alarm: Alarm): HTMLLIElement {
  const item = document.createElement("li");
  item.className = "alarm-entry";
  item.dataset.severity = alarm.severity;
  item.dataset.state = alarm.state;
  const time = textElement("time", formatClockTime(alarm.raised_at));
  time.dateTime = alarm.raised_at;
  const steps = [
    alarm.acknowledged_at && `acknowledged ${formatClockTime(alarm.acknowledged_at)} by ${alarm.acknowledged_by ?? "operator"}`,
    alarm.rectified_at && `condition gone ${formatClockTime(alarm.rectified_at)}`,
    alarm.cleared_at && `cleared ${formatClockTime(alarm.cleared_at)}`,
  ].filter(Boolean);
  item.append(
    time,
    textElement("span", SEVERITY_TEXT[alarm.severity], "alarm-severity"),
    textElement("span", alarm.text, "alarm-text"),
    textElement("span", steps.length ? steps.join(" · ") : stateText(alarm), "alarm-meta"),
  );
  return item;
}

/**
 * The optional sound: off until the operator turns it on (a browser plays sound only after a
 * gesture anyway). While on, an unacknowledged alarm beeps twice every BEEP_EVERY_S and a new
 * unacknowledged warning beeps once; cautions are silent (IMO bridge alert management: a caution
 * is for awareness only).
 */
class AlarmSound {
  private context: AudioContext | null = null;
  private warned = new Set<number>();
  private tick = 0;

  enable(on: boolean): void {
    if (on && !this.context) this.context = new AudioContext();
    if (!on && this.context) {
      void this.context.close();
      this.context = null;
    }
  }

  /** Called once a second with the live alarms. */
  sound(live: Alarm[]): void {
    const waiting = live.filter(unacknowledged);
    this.warned = new Set([...this.warned].filter((id) => waiting.some((a) => a.id === id)));
    if (!this.context) return;
    const newWarning = waiting.some((a) => a.severity === "warning" && !this.warned.has(a.id));
    waiting.filter((a) => a.severity === "warning").forEach((a) => this.warned.add(a.id));
    if (waiting.some((a) => a.severity === "alarm") && this.tick++ % BEEP_EVERY_S === 0) this.beep(2);
    else if (newWarning) this.beep(1);
  }

  private beep(times: number): void {
    const context = this.context!;
    for (let k = 0; k < times; k++) {
      const start = context.currentTime + k * 0.3;
      const tone = context.createOscillator();
      const gain = context.createGain();
      tone.frequency.value = 880;
      gain.gain.setValueAtTime(0.2, start);
      gain.gain.setValueAtTime(0, start + 0.18);
      tone.connect(gain).connect(context.destination);
      tone.start(start);
      tone.stop(start + 0.2);
    }
  }
}
