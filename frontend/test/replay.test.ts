import { describe, expect, it } from "vitest";
import { type MissionReplay, Timeline, advance, lastAtOrBefore } from "../src/replay";

const alarm = (id: number, severity: "alarm" | "warning" | "caution", raised_t: number, cleared_t: number | null) => ({
  id, vessel: "milliampere", key: `k${id}`, source: "missions", severity, state: "cleared" as const, text: `alarm ${id}`,
  revision: 1, raised_t, raised_at: "2026-12-25T00:00:00Z", cleared_t,
});

const replay: MissionReplay = {
  mission_id: "m1", vessel: "milliampere", kind: "waypoints", start_t: 10, end_t: 20,
  track: { t: [10, 12, 14], north: [0, 2, 4], east: [0, 0, 10], heading_deg: [350, 10, 90], speed: [0, 1, 1] },
  plans: [{ t: 10, north: [0, 4], east: [0, 0] }, { t: 15, north: [], east: [] }],
  history: [
    { state: "Transit1", entered_t: 10, left_t: 14 },
    { state: "PlanTransit2", entered_t: 10, left_t: 12 },
    { state: "Finished", entered_t: 14, left_t: null },
  ],
  events: [
    { t: 11, level: "info", source: "runner", message: "a" },
    { t: 13, level: "warning", source: "control", message: "b" },
    { t: 19, level: "info", source: "runner", message: "c" },
  ],
  alarms: [alarm(1, "caution", 9, 12), alarm(2, "alarm", 11, null)],
};

describe("Timeline", () => {
  const timeline = new Timeline(replay);

  it("interpolates the pose between samples, the heading the short way round", () => {
    const pose = timeline.poseAt(11)!;
    expect(pose.north).toBeCloseTo(1);
    expect(pose.east).toBeCloseTo(0);
    expect(pose.psi).toBeCloseTo(0);  // halfway from 350 to 10 degrees: north, not south
    const late = timeline.poseAt(13)!;
    expect(late.east).toBeCloseTo(5);
    expect(late.psi).toBeCloseTo((50 * Math.PI) / 180);
  });

  it("holds the first and last pose outside the track", () => {
    expect(timeline.poseAt(5)!.north).toBe(0);
    expect(timeline.poseAt(20)!.east).toBe(10);
    expect(new Timeline({ ...replay, track: { t: [], north: [], east: [], heading_deg: [], speed: [] } }).poseAt(12)).toBeNull();
  });

  it("gives the track so far, the plan in use and the states at a time", () => {
    expect(timeline.trackUntil(12.5)).toEqual([{ north: 0, east: 0 }, { north: 2, east: 0 }]);
    expect(timeline.planAt(12)).toEqual([{ north: 0, east: 0 }, { north: 4, east: 0 }]);
    expect(timeline.planAt(16)).toEqual([]);
    expect(timeline.statesAt(11)).toEqual(["Transit1", "PlanTransit2"]);
    expect(timeline.statesAt(14)).toEqual(["Finished"]);
  });

  it("lists the newest events up to a time, and the alarms active then, the most severe first", () => {
    expect(timeline.eventsUntil(15, 5).map((e) => e.message)).toEqual(["b", "a"]);
    expect(timeline.eventsUntil(20, 1).map((e) => e.message)).toEqual(["c"]);
    expect(timeline.alarmsAt(11.5).map((a) => a.id)).toEqual([2, 1]);
    expect(timeline.alarmsAt(12).map((a) => a.id)).toEqual([2]);
    expect(timeline.alarmsAt(10).map((a) => a.id)).toEqual([1]);
  });
});

describe("the replay clock", () => {
  it("moves speed times wall time and stops at the end", () => {
    expect(advance(10, 0.5, 10, 20)).toBe(15);
    expect(advance(18, 1, 20, 20)).toBe(20);
  });

  it("finds the last time at or before t", () => {
    expect(lastAtOrBefore([1, 2, 3], 2)).toBe(1);
    expect(lastAtOrBefore([1, 2, 3], 0.5)).toBe(-1);
    expect(lastAtOrBefore([], 1)).toBe(-1);
  });
});
