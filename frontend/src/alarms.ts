/**
 * The alarms the console knows (backend/alarms.py, docs/alarms.md): from GET /alarms at start and
 * the `alarm` messages after, each kept at its highest `revision`, so an answer that arrives after
 * a newer message cannot undo it. The operator's list is the alarms not cleared, by severity (IMO
 * bridge alert management: alarm, warning, caution), the unacknowledged first, the newest first.
 */

import type { Schemas } from "./api/client";

export type Alarm = Schemas["AlarmPublic"];
export type Severity = Alarm["severity"];

const RANK: Record<Severity, number> = { alarm: 0, warning: 1, caution: 2 };

/** Choice: the history keeps the newest 50 alarms. */
export const HISTORY_KEPT = 50;

/** Acknowledging is still to do: it flashes until it is done (IEC 62923-1). */
export function unacknowledged(alarm: Alarm): boolean {
  return alarm.state === "active_unacknowledged" || alarm.state === "rectified_unacknowledged";
}

/** The state as the operator reads it. */
export function stateText(alarm: Alarm): string {
  switch (alarm.state) {
    case "active_unacknowledged": return "active, unacknowledged";
    case "active_acknowledged": return `active, acknowledged by ${alarm.acknowledged_by ?? "operator"}`;
    case "rectified_unacknowledged": return "condition gone, unacknowledged";
    case "cleared": return "cleared";
  }
}

/** The operator's order: severity, then unacknowledged before acknowledged, then newest first. */
export function byPriority(a: Alarm, b: Alarm): number {
  return RANK[a.severity] - RANK[b.severity]
    || Number(unacknowledged(b)) - Number(unacknowledged(a))
    || b.id - a.id;
}

export class AlarmBook {
  private readonly alarms = new Map<number, Alarm>();

  /** Take an alarm as the backend gave it; false when an equal or newer copy is already known. */
  apply(alarm: Alarm): boolean {
    const known = this.alarms.get(alarm.id);
    if (known && known.revision >= alarm.revision) return false;
    this.alarms.set(alarm.id, alarm);
    this.forgetOld();
    return true;
  }

  /** The alarms not cleared, in the operator's order. */
  live(): Alarm[] {
    return [...this.alarms.values()].filter((a) => a.state !== "cleared").sort(byPriority);
  }

  /** Every alarm known, newest raised first. */
  history(): Alarm[] {
    return [...this.alarms.values()].sort((a, b) => b.id - a.id);
  }

  private forgetOld(): void {
    const cleared = this.history().filter((a) => a.state === "cleared");
    for (const old of cleared.slice(Math.max(0, HISTORY_KEPT - (this.alarms.size - cleared.length)))) {
      this.alarms.delete(old.id);
    }
  }
}
