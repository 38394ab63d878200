/** The newest events first: what the vessel side and the mission runner said, with bus time. */

import { formatDuration } from "../format";
import type { EventMessage } from "../messages";

/** Choice: the list keeps the newest 100 events. */
const KEEP = 100;
/**
 * Choice: an event this much earlier than the one before it is from a new run of the simulator,
 * whose clock started again at 0 (the list begins with the backend's stored events, of earlier runs
 * too); events of one run come in order, give or take the publishers' few tenths of a second.
 */
const RESTART_S = 5;

/** Whether the bus clock started again between an event at `previousT` and the next one, at `t`. */
export function clockRestarted(previousT: number | null, t: number): boolean {
  return previousT !== null && t < previousT - RESTART_S;
}

export class EventList {
  private lastT: number | null = null;

  constructor(private readonly list: HTMLOListElement) {}

  /** Add the next event, in the order they happened. */
  add(event: EventMessage): void {
    if (clockRestarted(this.lastT, event.t)) {
      // Times of two runs side by side read as one jumbled clock: say where one ends.
      const divider = document.createElement("li");
      divider.className = "event-divider";
      divider.textContent = "The simulator restarted: below, an earlier run and its clock.";
      this.list.prepend(divider);
    }
    this.lastT = event.t;
    const item = document.createElement("li");
    item.className = `event ${event.level}`;
    const time = document.createElement("time");
    time.textContent = formatDuration(event.t);
    const text = document.createElement("span");
    text.textContent = `${event.source}: ${event.message}`;
    item.append(time, text);
    this.list.prepend(item);
    while (this.list.children.length > KEEP) this.list.lastElementChild!.remove();
  }
}
