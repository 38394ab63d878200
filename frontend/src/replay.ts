/**
 * A past mission's replay as data (GET /api/v1/missions/{id}/replay, docs/recordings.md): where the
 * vessel was, the plan it tracked, its states, the events and the alarms at any time of the
 * recording, and the clock that plays it.
 */

import type { Schemas } from "./api/client";
import { type Ned, type NedPose, degToRad, wrapAngle } from "./geometry";

export type MissionReplay = Schemas["MissionReplay"];
export type ReplayEvent = Schemas["ReplayEvent"];
type Alarm = Schemas["AlarmPublic"];

/** Playback speeds offered (the 1x to 20x). */
export const REPLAY_SPEEDS = [1, 2, 5, 10, 20] as const;

export class Timeline {
  constructor(readonly replay: MissionReplay) {}

  get start(): number {
    return this.replay.start_t;
  }

  get end(): number {
    return this.replay.end_t;
  }

  /** The vessel at t, between the two samples around it (the first or last outside them); null without a track. */
  poseAt(t: number): NedPose | null {
    const { t: ts, north, east, heading_deg } = this.replay.track;
    const i = lastAtOrBefore(ts, t);
    if (ts.length === 0) return null;
    if (i < 0 || i === ts.length - 1) {
      const k = Math.max(i, 0);
      return { north: north[k], east: east[k], psi: wrapAngle(degToRad(heading_deg[k])) };
    }
    const s = (t - ts[i]) / (ts[i + 1] - ts[i]);
    const psi0 = degToRad(heading_deg[i]);
    return {
      north: north[i] + s * (north[i + 1] - north[i]),
      east: east[i] + s * (east[i + 1] - east[i]),
      psi: wrapAngle(psi0 + s * wrapAngle(degToRad(heading_deg[i + 1]) - psi0)),
    };
  }

  /** The track sailed up to t. */
  trackUntil(t: number): Ned[] {
    const { north, east } = this.replay.track;
    return north.slice(0, lastAtOrBefore(this.replay.track.t, t) + 1).map((n, i) => ({ north: n, east: east[i] }));
  }

  /** The plan being tracked at t (none: empty). */
  planAt(t: number): Ned[] {
    const plans = this.replay.plans;
    const plan = plans[lastAtOrBefore(plans.map((p) => p.t), t)];
    return plan ? plan.north.map((n, i) => ({ north: n, east: plan.east[i] })) : [];
  }

  /** The mission's states at t, in the order entered. */
  statesAt(t: number): string[] {
    return this.replay.history.filter((h) => h.entered_t <= t && (h.left_t === null || t < h.left_t)).map((h) => h.state);
  }

  /** The newest `n` events up to t, newest first. */
  eventsUntil(t: number, n: number): ReplayEvent[] {
    const events = this.replay.events;
    const upTo = lastAtOrBefore(events.map((e) => e.t), t) + 1;
    return events.slice(Math.max(0, upTo - n), upTo).reverse();
  }

  /** The alarms active at t (raised, not yet cleared), the most severe first. */
  alarmsAt(t: number): Alarm[] {
    const rank = { alarm: 0, warning: 1, caution: 2 };
    return this.replay.alarms
      .filter((a) => a.raised_t <= t && (a.cleared_t === null || a.cleared_t === undefined || t < a.cleared_t))
      .sort((a, b) => rank[a.severity] - rank[b.severity]);
  }
}

/** Where a replay at `speed` is `wallS` wall seconds after t, stopping at the end. */
export function advance(t: number, wallS: number, speed: number, end: number): number {
  return Math.min(end, t + wallS * speed);
}

/** Index of the last of the sorted times at or before t; -1 if none is. */
export function lastAtOrBefore(times: readonly number[], t: number): number {
  let lo = 0;
  let hi = times.length;
  while (lo < hi) {
    const mid = (lo + hi) >> 1;
    if (times[mid] <= t) lo = mid + 1;
    else hi = mid;
  }
  return lo - 1;
}
