/**
 * Safe mode (Paper H): one button, apart from the others and held to act, that stops autonomy at
 * once. In safe mode the manual panel takes over: an on-screen stick and the keyboard drive the
 * vessel through dead-man commands, and re-arming (a two-step confirm) hands it back, idle.
 */

import { CONFIRM_MS, MANUAL_PERIOD_MS, SAFE_MODE_HOLD_MS } from "../config";
import { type Axes, type ManualCommand, NO_INPUT, axesFromKeys, axesFromStick, holdS, isIdle, manualCommand } from "../manual";
import { guardWithHold } from "../ui/hold";

export interface SafeModeActions {
  enterSafeMode(): Promise<void>;
  /** The simulator's time scale, which turns the dead-man's wall-time hold into vessel time. */
  timeScale(): Promise<number | "max">;
  sendManual(command: ManualCommand): Promise<void>;
  /** Why the link is too poor to steer by now, in one sentence; null when it is good enough. */
  manualRefusal(): string | null;
  rearm(): Promise<void>;
}

export class SafeModeControl {
  private readonly button: HTMLButtonElement;
  private readonly manual: HTMLElement;
  private readonly knob: HTMLElement;
  private readonly rearmButton: HTMLButtonElement;
  private readonly readout: HTMLElement;
  private readonly refusal: HTMLElement;
  private safe = false;
  private stick: Pick<Axes, "surge" | "sway"> = { surge: 0, sway: 0 };
  private readonly keys = new Set<string>();
  private sentMoving = false;
  private holdForS = holdS(1);
  private confirmTimer: number | undefined;

  constructor(header: HTMLElement, manualPanel: HTMLElement, private readonly actions: SafeModeActions,
              private readonly run: (action: () => Promise<void>) => void) {
    this.button = header.querySelector("button.safe-mode")!;
    this.manual = manualPanel;
    this.knob = manualPanel.querySelector(".stick-knob")!;
    this.rearmButton = manualPanel.querySelector("button[data-action=rearm]")!;
    this.readout = manualPanel.querySelector(".manual-readout")!;
    this.refusal = manualPanel.querySelector(".manual-refusal")!;
    guardWithHold(this.button, SAFE_MODE_HOLD_MS, () => run(() => actions.enterSafeMode()));
    this.rearmButton.onclick = () => this.rearmPressed();
    this.bindStick(manualPanel.querySelector(".stick")!);
    this.bindKeys();
    window.setInterval(() => this.sendTick(), MANUAL_PERIOD_MS);
  }

  /** Follow the vessel's mode as telemetry reports it. */
  setMode(mode: string): void {
    const safe = mode === "safe";
    if (safe === this.safe) return;
    this.safe = safe;
    this.button.disabled = safe;
    this.button.querySelector(".label")!.textContent = safe ? "SAFE MODE ON" : "SAFE MODE";
    this.manual.hidden = !safe;
    if (safe) this.run(async () => void (this.holdForS = holdS(await this.actions.timeScale())));
    else this.release();
  }

  private axes(): Axes {
    const keys = axesFromKeys(this.keys);
    return { surge: this.stick.surge || keys.surge, sway: this.stick.sway || keys.sway, yaw: keys.yaw };
  }

  /**
   * Send while there is input, then one zero command, so letting go stops the thrust at once. Over
   * a poor link the input counts as let go, and the panel says why.
   */
  private sendTick(): void {
    if (!this.safe) return;
    const axes = this.axes();
    const refusal = this.actions.manualRefusal();
    this.refusal.hidden = refusal === null;
    this.refusal.textContent = refusal ?? "";
    const moving = !isIdle(axes) && refusal === null;
    this.readout.textContent = `surge ${pct(axes.surge)}  sway ${pct(axes.sway)}  yaw ${pct(axes.yaw)}`;
    if (!moving && !this.sentMoving) return;
    this.sentMoving = moving;
    this.run(() => this.actions.sendManual(manualCommand(moving ? axes : NO_INPUT, this.holdForS)));
  }

  private release(): void {
    this.stick = { surge: 0, sway: 0 };
    this.keys.clear();
    this.knob.style.transform = "";
  }

  private rearmPressed(): void {
    if (this.rearmButton.classList.contains("confirming")) {
      window.clearTimeout(this.confirmTimer);
      this.resetRearm();
      this.run(() => this.actions.rearm());
      return;
    }
    this.rearmButton.classList.add("confirming");
    this.rearmButton.textContent = "Confirm re-arm";
    this.confirmTimer = window.setTimeout(() => this.resetRearm(), CONFIRM_MS);
  }

  private resetRearm(): void {
    this.rearmButton.classList.remove("confirming");
    this.rearmButton.textContent = "Re-arm";
  }

  private bindStick(stick: HTMLElement): void {
    const move = (event: PointerEvent) => {
      const box = stick.getBoundingClientRect();
      const radius = box.width / 2;
      const dx = event.clientX - (box.left + radius);
      const dy = event.clientY - (box.top + radius);
      this.stick = axesFromStick(dx, dy, radius);
      this.knob.style.transform = `translate(${this.stick.sway * radius}px, ${-this.stick.surge * radius}px)`;
    };
    stick.addEventListener("pointerdown", (event) => {
      stick.setPointerCapture(event.pointerId);
      move(event);
      stick.addEventListener("pointermove", move);
    });
    const end = () => {
      stick.removeEventListener("pointermove", move);
      this.stick = { surge: 0, sway: 0 };
      this.knob.style.transform = "";
    };
    stick.addEventListener("pointerup", end);
    stick.addEventListener("pointercancel", end);
  }

  private bindKeys(): void {
    const typing = (event: KeyboardEvent) => (event.target as HTMLElement).closest("input, select, textarea") !== null;
    window.addEventListener("keydown", (event) => {
      if (!this.safe || typing(event)) return;
      const key = event.key.length === 1 ? event.key.toLowerCase() : event.key;
      this.keys.add(key);
      if (key.startsWith("Arrow")) event.preventDefault(); // not scroll the page while steering
    });
    window.addEventListener("keyup", (event) => this.keys.delete(event.key.length === 1 ? event.key.toLowerCase() : event.key));
    // Keys released while the window had no focus never send keyup: forget them.
    window.addEventListener("blur", () => this.keys.clear());
  }
}

function pct(x: number): string {
  return `${Math.round(x * 100)}%`.padStart(5);
}
