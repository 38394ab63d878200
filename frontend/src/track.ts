/**
 * The track the vessel has sailed, as data: a point per TRACK_STEP_M moved, the newest
 * TRACK_POINTS kept. A jump no hull can make in the sim time between two positions (a reset of the
 * simulator), or the clock going back (a new simulation), starts it again rather than draw a line
 * across the harbour.
 */

import { TRACK_JUMP_M, TRACK_JUMP_SPEED_M_S, TRACK_POINTS, TRACK_STEP_M } from "./config";
import { type Ned, distance } from "./geometry";

/** How the points changed: nothing, one appended, or more (draw them all again). */
export type TrackChange = "none" | "appended" | "redrawn";

export function isJump(from: Ned, fromT: number, to: Ned, toT: number): boolean {
  return toT < fromT || distance(from, to) > TRACK_JUMP_M + TRACK_JUMP_SPEED_M_S * (toT - fromT);
}

export class Track {
  private readonly kept: Ned[] = [];
  private last: { at: Ned; t: number } | null = null;

  get points(): readonly Ned[] {
    return this.kept;
  }

  /** The vessel is at `at` at sim time `t`. */
  add(at: Ned, t: number): TrackChange {
    const restarted = this.last !== null && isJump(this.last.at, this.last.t, at, t);
    this.last = { at, t };
    if (restarted) this.kept.length = 0;
    const end = this.kept[this.kept.length - 1];
    if (end && distance(end, at) < TRACK_STEP_M) return "none";  // after a restart there is no end yet
    this.kept.push({ north: at.north, east: at.east });
    if (this.kept.length > TRACK_POINTS) {
      this.kept.splice(0, this.kept.length - TRACK_POINTS);
      return "redrawn";
    }
    return restarted ? "redrawn" : "appended";
  }
}
