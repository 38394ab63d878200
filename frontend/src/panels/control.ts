/**
 * Command authority in the header: who holds control of the vessel and since when, and "Take
 * control", which asks for a second press when another console holds it. While this console holds
 * control it renews its lease, and it gives control back as the page closes; when another takes it
 * over, the box turns to say who and when.
 */

import { CONFIRM_MS, CONTROL_RENEW_MS } from "../config";
import { type Control, describeControl } from "../control";

export interface ControlActions {
  control(): Promise<Control>;
  /** Take or renew control; `force` takes it from another console. Rejects with the 409's sentence. */
  take(force: boolean): Promise<Control>;
  /** Give control back (this console is closing). */
  release(): Promise<void>;
  /** This console held control and another took it; `text` says who and since when. */
  lost(text: string): void;
}

export class ControlPanel {
  private readonly holder: HTMLElement;
  private readonly button: HTMLButtonElement;
  private current: Control | null = null;
  private confirmTimer: number | undefined;

  constructor(root: HTMLElement, private readonly me: string, private readonly actions: ControlActions,
              private readonly run: (action: () => Promise<void>) => void, canCommand: boolean) {
    this.holder = root.querySelector(".control-holder")!;
    this.button = root.querySelector("button.take-control")!;
    this.button.hidden = !canCommand; // an observer never commands, so never takes control
    this.button.onclick = () => this.pressed();
    this.run(() => this.refresh());
    window.setInterval(() => this.run(() => this.refresh()), CONTROL_RENEW_MS);
    // A closed console frees the vessel at once, not a lease later; a reload takes it back on the
    // first press, as the id is kept for the tab.
    window.addEventListener("pagehide", () => {
      if (this.current && describeControl(this.current, this.me).mine) void this.actions.release().catch(() => undefined);
    });
  }

  /** Renew the lease while this console holds it; otherwise read who does. */
  private async refresh(): Promise<void> {
    if (this.current && describeControl(this.current, this.me).mine) {
      try {
        this.show(await this.actions.take(false));
      } catch {
        this.show(await this.actions.control()); // taken over: show by whom and since when
      }
    } else {
      this.show(await this.actions.control());
    }
  }

  private pressed(): void {
    const otherHolds = this.current !== null && describeControl(this.current, this.me).held
      && !describeControl(this.current, this.me).mine;
    if (otherHolds && !this.button.classList.contains("confirming")) {
      this.button.classList.add("confirming");
      this.button.textContent = `Take over from ${this.current!.holder!.client}?`;
      this.confirmTimer = window.setTimeout(() => this.resetButton(), CONFIRM_MS);
      return;
    }
    window.clearTimeout(this.confirmTimer);
    this.resetButton();
    this.run(async () => this.show(await this.actions.take(otherHolds)));
  }

  private resetButton(): void {
    this.button.classList.remove("confirming");
    this.button.textContent = "Take control";
  }

  private show(control: Control): void {
    const wasMine = this.current !== null && describeControl(this.current, this.me).mine;
    this.current = control;
    const { text, mine, held } = describeControl(control, this.me);
    if (wasMine && held && !mine) this.actions.lost(`Control lost: ${text}.`);
    this.holder.textContent = text;
    this.holder.parentElement!.dataset.state = mine ? "mine" : held ? "other" : "free";
    if (!this.button.classList.contains("confirming")) this.button.disabled = mine;
  }
}
