/**
 * Command authority (docs/command-authority.md): this console's id, sent with every request, and how
 * the holder of a vessel's control reads in the header.
 */

import type { Schemas } from "./api/client";
import { formatClockTime } from "./format";

export type Control = Schemas["ControlPublic"];

const KEY = "ferry.client";

/**
 * This console's id: made once per tab and kept for it (sessionStorage), so a tab that crashed and
 * reloads within the lease still holds its control, and another tab is another console.
 */
export function consoleId(storage: Storage = sessionStorage, random: () => number = Math.random): string {
  const kept = storage.getItem(KEY);
  if (kept) return kept;
  const id = `console-${Math.floor(random() * 0x10000).toString(16).padStart(4, "0")}`;
  storage.setItem(KEY, id);
  return id;
}

/** What the header says of a vessel's control, seen from console `me`. */
export function describeControl(control: Control, me: string, timeZone?: string): { text: string; mine: boolean; held: boolean } {
  const holder = control.holder;
  if (!holder) return { text: "No console has control", mine: false, held: false };
  const since = control.since ? ` since ${formatClockTime(control.since, timeZone)}` : "";
  if (holder.client === me) return { text: `You have control${since}`, mine: true, held: true };
  return { text: `${holder.client} (${holder.operator}) has control${since}`, mine: false, held: true };
}
