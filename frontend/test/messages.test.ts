import { describe, expect, it, vi } from "vitest";
import { dispatch } from "../src/messages";
import { retryDelayS } from "../src/telemetry";
import { linkText } from "../src/panels/status";

describe("dispatch", () => {
  it("hands a message to the handler of its type", () => {
    const lidar = vi.fn();
    const state = vi.fn();
    const message = { type: "lidar", t: 1.5, points: [[1, 2]] };
    expect(dispatch(message, { lidar, state })).toBe(true);
    expect(lidar).toHaveBeenCalledWith(message);
    expect(state).not.toHaveBeenCalled();
  });

  it("keeps the raw scan and the perceived obstacle points apart", () => {
    const lidar = vi.fn();
    const obstacles = vi.fn();
    const message = { type: "obstacles", t: 2.0, points: [[47, 25]] };
    expect(dispatch(message, { lidar, obstacles })).toBe(true);
    expect(obstacles).toHaveBeenCalledWith(message);
    expect(lidar).not.toHaveBeenCalled();
  });

  it("ignores unknown types, unhandled types and non-messages", () => {
    const state = vi.fn();
    expect(dispatch({ type: "weather_forecast", t: 0 }, { state })).toBe(false);
    expect(dispatch({ type: "traffic", t: 0, vessels: [] }, { state })).toBe(false);
    expect(dispatch({ type: "constructor" }, { state })).toBe(false);
    expect(dispatch(null, { state })).toBe(false);
    expect(dispatch("state", { state })).toBe(false);
    expect(state).not.toHaveBeenCalled();
  });
});

describe("retryDelayS", () => {
  it("doubles from half a second up to eight seconds", () => {
    expect([0, 1, 2, 3, 4, 5, 9].map(retryDelayS)).toEqual([0.5, 1, 2, 4, 8, 8, 8]);
  });
});

describe("linkText", () => {
  it("says what the link is doing in a few words", () => {
    expect(linkText({ kind: "live" })).toBe("live");
    expect(linkText({ kind: "stale", silentS: 3.4 })).toBe("no data for 3 s");
    expect(linkText({ kind: "retrying", inS: 2, reason: "connection lost" })).toBe("reconnecting in 2 s (connection lost)");
  });
});
