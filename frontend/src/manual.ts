/**
 * Manual control in safe mode, as numbers: the operator's stick and keys give axes in [-1, 1],
 * which scale to the body-frame forces of POST /vessels/{id}/manual (CONTRACT.md).
 */

import { MANUAL_HOLD_WALL_S, MANUAL_MAX } from "./config";

export interface Axes {
  surge: number;
  sway: number;
  yaw: number;
}

export const NO_INPUT: Axes = { surge: 0, sway: 0, yaw: 0 };

export interface ManualCommand {
  surge_n: number;
  sway_n: number;
  yaw_nm: number;
  hold_s: number;
  /** The link as this console measured it (link.ts linkFields), for the backend to judge. */
  rtt_s?: number;
  telemetry_age_s?: number;
}

/** Keys held -> axes: W/S or Up/Down surge, A/D sway, Q/E or Left/Right yaw (port is negative). */
export function axesFromKeys(held: ReadonlySet<string>): Axes {
  const axis = (plus: string[], minus: string[]) =>
    (plus.some((k) => held.has(k)) ? 1 : 0) - (minus.some((k) => held.has(k)) ? 1 : 0);
  return {
    surge: axis(["w", "ArrowUp"], ["s", "ArrowDown"]),
    sway: axis(["d"], ["a"]),
    yaw: axis(["e", "ArrowRight"], ["q", "ArrowLeft"]),
  };
}

/** Stick deflection (dx right, dy down, in pixels) within a radius -> surge forward-up, sway right. */
export function axesFromStick(dx: number, dy: number, radius: number): Pick<Axes, "surge" | "sway"> {
  const length = Math.hypot(dx, dy);
  const scale = length > radius ? radius / length : 1; // the stick stops at its rim
  return { surge: (-dy * scale) / radius, sway: (dx * scale) / radius };
}

export function isIdle(axes: Axes): boolean {
  return axes.surge === 0 && axes.sway === 0 && axes.yaw === 0;
}

/**
 * How long, in vessel time, a command should act: the wall-time hold at the simulator's time scale.
 * At "max" the clock has no wall-time rate; the wall-time figure is used as it is.
 */
export function holdS(timeScale: number | "max"): number {
  return timeScale === "max" ? MANUAL_HOLD_WALL_S : MANUAL_HOLD_WALL_S * timeScale;
}

/**
 * Axes to forces, scaled down as a whole into what the two azimuth thrusters can give. With
 * 500 N each at 1.8 m fore and aft (vessel/params.yaml), surge x, sway y and yaw n as fractions of
 * MANUAL_MAX are allocatable while x^2 + (|y| + |n|)^2 <= 1 (each pod gives (x, y +- n) x 500 N).
 * Past that, the allocation keeps yaw, then sway, and drops surge (control/allocation.py): W with
 * D went sideways only, W with E only spun. Scaled, the vessel goes where the operator pushes.
 */
export function manualCommand(axes: Axes, hold_s: number): ManualCommand {
  const clamp = (x: number) => Math.max(-1, Math.min(1, x));
  const [x, y, n] = [clamp(axes.surge), clamp(axes.sway), clamp(axes.yaw)];
  const scale = 1 / Math.max(1, Math.hypot(x, Math.abs(y) + Math.abs(n)));
  return {
    surge_n: x * scale * MANUAL_MAX.surge_n,
    sway_n: y * scale * MANUAL_MAX.sway_n,
    yaw_nm: n * scale * MANUAL_MAX.yaw_nm,
    hold_s,
  };
}
