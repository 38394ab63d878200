import { describe, expect, it } from "vitest";
import { Route } from "../src/route";

describe("Route", () => {
  it("adds, moves and removes waypoints in order, telling its watchers each time", () => {
    const route = new Route();
    let changes = 0;
    route.onChange(() => changes++);
    route.add({ north: 1, east: 1 });
    route.add({ north: 2, east: 2 });
    route.add({ north: 3, east: 3 });
    route.move(1, { north: 20, east: -20 });
    route.remove(0);
    expect(route.waypoints).toEqual([{ north: 20, east: -20 }, { north: 3, east: 3 }]);
    expect(changes).toBe(5);
    route.clear();
    expect(route.waypoints).toEqual([]);
  });

  it("hands out a new list on change, so a held copy is never altered under its holder", () => {
    const route = new Route();
    route.add({ north: 0, east: 0 });
    const before = route.waypoints;
    route.add({ north: 5, east: 5 });
    expect(before).toHaveLength(1);
  });
});

describe("Route.next", () => {
  it("is the first waypoint not reached, never past the end, and telling watchers when it moves", () => {
    const route = new Route();
    let changes = 0;
    route.add({ north: 1, east: 1 });
    route.add({ north: 2, east: 2 });
    route.onChange(() => changes++);
    expect(route.next).toBe(0);
    route.setReached(1);
    route.setReached(1);
    expect(route.next).toBe(1);
    route.setReached(5);
    expect(route.next).toBe(2);
    expect(changes).toBe(2);
  });
});
