/** One line at the top of the map telling the operator what was refused and why. */

/** Choice: long enough to read a refusal's sentence twice. */
const SHOW_MS = 10_000;

export class Notice {
  private timer: number | undefined;

  constructor(private readonly element: HTMLElement) {}

  error(text: string): void {
    this.show(text, "error");
  }

  info(text: string): void {
    this.show(text, "info");
  }

  private show(text: string, level: "error" | "info"): void {
    this.element.textContent = text;
    this.element.dataset.level = level;
    this.element.hidden = false;
    window.clearTimeout(this.timer);
    this.timer = window.setTimeout(() => (this.element.hidden = true), SHOW_MS);
  }
}

/** Run an action of a button, reporting a refusal instead of throwing it away. */
export async function attempt(notice: Notice, action: () => Promise<void>): Promise<void> {
  try {
    await action();
  } catch (error) {
    notice.error(error instanceof Error ? error.message : String(error));
  }
}
