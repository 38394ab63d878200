/** The newest events first: what the vessel side and the mission runner said, with bus time. */

import { formatDuration } from "../format";
import type { EventMessage } from "../messages";

/** Choice: the list keeps the newest 100 events. */
const KEEP = 100;

export class EventList {
  constructor(private readonly list: HTMLOListElement) {}

  add(event: EventMessage): void {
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
