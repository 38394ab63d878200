import { describe, expect, it } from "vitest";
import { TRACK_POINTS } from "../src/config";
import { Track, isJump } from "../src/track";

const at = (north: number, east = 0) => ({ north, east });

describe("isJump", () => {
  it("takes a long move in a long sim time as sailing, the same move in an instant as a reset", () => {
    // A page drawing twice a second at time scale 10 sees 5 s of sim time between poses: 10 m at 2 m/s.
    expect(isJump(at(0), 100, at(30), 105)).toBe(false);
    expect(isJump(at(0), 100, at(30), 100.1)).toBe(true);
    expect(isJump(at(0), 100, at(19), 100.1)).toBe(false);
  });

  it("takes the clock going back as a new simulation", () => {
    expect(isJump(at(0), 100, at(0), 99)).toBe(true);
  });
});

describe("Track", () => {
  it("keeps a point per half metre moved", () => {
    const track = new Track();
    expect(track.add(at(0), 0)).toBe("appended");
    expect(track.add(at(0.3), 0.1)).toBe("none");
    expect(track.add(at(0.6), 0.2)).toBe("appended");
    expect(track.points).toEqual([at(0), at(0.6)]);
  });

  it("keeps sailing through a 40 m gap of 10 s, and starts again after a reset", () => {
    const track = new Track();
    track.add(at(0), 0);
    expect(track.add(at(40), 10)).toBe("appended");
    expect(track.points).toHaveLength(2);
    expect(track.add(at(400), 10.1)).toBe("redrawn");
    expect(track.points).toEqual([at(400)]);
  });

  it("keeps the newest points only", () => {
    const track = new Track();
    for (let i = 0; i <= TRACK_POINTS; i++) track.add(at(i), i);
    expect(track.points).toHaveLength(TRACK_POINTS);
    expect(track.points[0]).toEqual(at(1));
  });
});
