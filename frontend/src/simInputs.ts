/**
 * What the simulator panel's fields say, read and checked before anything is sent: each wrong
 * field is refused with one sentence naming it, its unit and its range, so a typo never reaches
 * the simulator (and the backend's own validation stays a second line, not the first).
 */

import { SIM_LIMITS } from "./config";

/** A field's text refused; the message is the sentence shown to the operator. */
export class InputError extends Error {}

/**
 * The number a field holds, within [min, max] when given; `what` names it in the refusal and
 * `otherwise` says what else the field would take.
 */
export function readNumber(text: string, what: string, range?: readonly [number, number], otherwise = ""): number {
  const trimmed = text.trim();
  const value = trimmed === "" ? NaN : Number(trimmed);
  if (Number.isFinite(value) && (!range || (range[0] <= value && value <= range[1]))) return value;
  const within = range ? ` from ${range[0]} to ${range[1]}` : "";
  const given = trimmed === "" ? "the field is empty" : `"${trimmed}" is not`;
  throw new InputError(`${what} must be a number${within}${otherwise}; ${given}.`);
}

/** A time scale: sim seconds per wall second, or "max" (lockstep, as fast as computation allows). */
export function readTimeScale(text: string): number | "max" {
  if (text.trim().toLowerCase() === "max") return "max";
  return readNumber(text, "Time scale", SIM_LIMITS.timeScale, ', or "max"');
}

export interface WindFields {
  speed: string;
  fromDeg: string;
  gustStd: string;
}

/** CONTRACT.md's wind, with the gusts' standard deviation. */
export function readWind(fields: WindFields): { speed: number; from_deg: number; gust_std: number } {
  return {
    speed: readNumber(fields.speed, "Wind speed (m/s)", SIM_LIMITS.windSpeed),
    from_deg: readNumber(fields.fromDeg, "Wind direction (deg, from)"),
    gust_std: readNumber(fields.gustStd, "Gusts (m/s, standard deviation)", SIM_LIMITS.gustStd),
  };
}

export interface TargetFields {
  courseDeg: string;
  speed: string;
}

/** How a target placed on the map is to move. */
export function readTargetMotion(fields: TargetFields): { course_deg: number; speed: number } {
  return {
    course_deg: readNumber(fields.courseDeg, "Target course (deg)"),
    speed: readNumber(fields.speed, "Target speed (m/s)", SIM_LIMITS.targetSpeed),
  };
}

/** The first id of the form target-N that no target in `taken` has (the API wants a unique id). */
export function freeTargetId(taken: readonly string[]): string {
  const used = new Set(taken);
  let n = 1;
  while (used.has(`target-${n}`)) n++;
  return `target-${n}`;
}
