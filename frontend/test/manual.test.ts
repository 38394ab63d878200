import { describe, expect, it } from "vitest";
import { axesFromKeys, axesFromStick, holdS, isIdle, manualCommand } from "../src/manual";

describe("axesFromKeys", () => {
  it("maps held keys to surge, sway and yaw, opposite keys cancelling", () => {
    expect(axesFromKeys(new Set(["w", "d", "q"]))).toEqual({ surge: 1, sway: 1, yaw: -1 });
    expect(axesFromKeys(new Set(["ArrowDown", "ArrowRight"]))).toEqual({ surge: -1, sway: 0, yaw: 1 });
    expect(axesFromKeys(new Set(["w", "s"])).surge).toBe(0);
    expect(isIdle(axesFromKeys(new Set(["x"])))).toBe(true);
  });
});

describe("axesFromStick", () => {
  it("reads up as ahead and right as starboard, and stops at the rim", () => {
    expect(axesFromStick(0, -30, 60)).toEqual({ surge: 0.5, sway: 0 });
    const rim = axesFromStick(300, 400, 50);
    expect(rim.surge).toBeCloseTo(-0.8);
    expect(rim.sway).toBeCloseTo(0.6);
  });
});

describe("manualCommand", () => {
  it("scales axes to Paper F's force limits, clamping beyond them", () => {
    expect(manualCommand({ surge: 0.5, sway: -0.5, yaw: 0 }, 0.5)).toEqual({ surge_n: 500, sway_n: -500, yaw_nm: 0, hold_s: 0.5 });
    expect(manualCommand({ surge: 0, sway: 0, yaw: 2 }, 0.5)).toEqual({ surge_n: 0, sway_n: 0, yaw_nm: 1800, hold_s: 0.5 });
  });

  it("scales a combination the thrusters cannot give down as a whole, keeping its direction", () => {
    // W and D: 707 N ahead and 707 N to starboard, both pods at 45 deg and 500 N, not 1000 N sideways only.
    const diagonal = manualCommand({ surge: 1, sway: 1, yaw: 0 }, 0.5);
    expect(diagonal.surge_n).toBeCloseTo(1000 / Math.SQRT2);
    expect(diagonal.sway_n).toBeCloseTo(1000 / Math.SQRT2);
    // W, D and E: each pod's demand (x, y + n) sits on its 500 N circle.
    const all = manualCommand({ surge: 1, sway: 1, yaw: 1 }, 0.5);
    const [x, y, n] = [all.surge_n / 1000, all.sway_n / 1000, all.yaw_nm / 1800];
    expect(Math.hypot(x, y + n)).toBeCloseTo(1);
    expect(x).toBeCloseTo(y);
    expect(n).toBeCloseTo(y);
  });
});

describe("holdS", () => {
  it("holds half a second of wall time, counted in vessel time", () => {
    expect(holdS(1)).toBe(0.5);
    expect(holdS(10)).toBe(5);
    expect(holdS("max")).toBe(0.5);
  });
});
