import { describe, expect, it } from "vitest";
import {
  LocalFrame,
  bearing,
  courseVectorEnd,
  degToRad,
  halfPlanePolygon,
  hullOutline,
  legs,
  originOf,
  routePoses,
  wrapAngle,
} from "../src/geometry";

const close = (a: number, b: number, tol = 1e-9) => expect(Math.abs(a - b)).toBeLessThan(tol);

describe("wrapAngle", () => {
  it("wraps into (-pi, pi] and keeps pi itself", () => {
    close(wrapAngle(3 * Math.PI), Math.PI);
    close(wrapAngle(-Math.PI), Math.PI);
    close(wrapAngle(degToRad(350)), degToRad(-10));
    close(wrapAngle(degToRad(-190)), degToRad(170));
  });
});

describe("LocalFrame", () => {
  const frame = new LocalFrame({ lat: 63.44, lon: 10.4 });

  // Reference values from the backend's geodesy (pymap3d.geodetic2ned, WGS84, origin 63.44 N 10.4 E).
  it("agrees with the backend's geodesy across the harbour", () => {
    const corner = frame.toNed({ lat: 63.437, lon: 10.395 });
    close(corner.north, -334.396, 0.05);
    close(corner.east, -249.569, 0.05);
    const east = frame.toNed({ lat: 63.44, lon: 10.41 });
    close(east.north, 0);
    close(east.east, 499.086, 0.05);
  });

  it("finds the origin back from one point known in both frames", () => {
    const origin = originOf(frame.toLatLon({ north: 240, east: -310 }), { north: 240, east: -310 });
    // The tangent plane at the point, not at the origin: off by centimetres over 400 m (1e-6 deg of
    // longitude is 5 cm here), which no screen pixel shows.
    close(origin.lat, 63.44, 1e-6);
    close(origin.lon, 10.4, 1e-6);
  });

  it("round-trips a harbour-sized offset", () => {
    const back = frame.toNed(frame.toLatLon({ north: -312.5, east: 487.25 }));
    close(back.north, -312.5, 1e-6);
    close(back.east, 487.25, 1e-6);
  });
});

describe("legs and bearings", () => {
  it("measures each leg's length and compass bearing", () => {
    const route = legs([
      { north: 0, east: 0 },
      { north: 0, east: 30 },
      { north: -40, east: 0 },
    ]);
    expect(route).toHaveLength(2);
    close(route[0].length, 30);
    close(route[0].bearing, Math.PI / 2); // due east
    close(route[1].length, 50);
    close(route[1].bearing, -Math.PI + Math.atan2(30, 40)); // south-west-ish: 216.87 deg
  });

  it("heads every waypoint along the leg that reaches it", () => {
    const poses = routePoses({ north: 0, east: 0 }, [
      { north: 10, east: 0 },
      { north: 10, east: -10 },
    ]);
    close(poses[0].psi, 0);
    close(poses[1].psi, -Math.PI / 2);
  });

  it("gives no legs for fewer than two points", () => {
    expect(legs([{ north: 1, east: 2 }])).toEqual([]);
    expect(routePoses({ north: 0, east: 0 }, [])).toEqual([]);
  });

  it("gives bearing 180 deg for due south", () => {
    close(bearing({ north: 5, east: 0 }, { north: -5, east: 0 }), Math.PI);
  });
});

describe("hullOutline", () => {
  it("points the bow along the heading and keeps the 5 m x 2.8 m rectangle", () => {
    const [bow, bowStbd, sternStbd, sternPort, bowPort] = hullOutline(
      { north: 100, east: 50, psi: Math.PI / 2 }, 5, 2.8, 0.5);
    close(bow.north, 100);
    close(bow.east, 53); // 2.5 m + 0.5 m east of centre
    close(bowStbd.north, 98.6); // starboard of an east-heading hull is south
    close(bowStbd.east, 52.5);
    close(sternStbd.east, 47.5);
    close(Math.hypot(sternPort.north - sternStbd.north, sternPort.east - sternStbd.east), 2.8);
    close(bowPort.north, 101.4);
  });
});

describe("courseVectorEnd", () => {
  it("is where constant velocity takes a vessel", () => {
    const end = courseVectorEnd({ north: 0, east: 0 }, 2, degToRad(135), 60);
    close(end.north, -120 / Math.SQRT2, 1e-9);
    close(end.east, 120 / Math.SQRT2, 1e-9);
  });
});

describe("halfPlanePolygon", () => {
  it("is the rectangle four half-planes bound", () => {
    // 0 <= north <= 10, -2 <= east <= 3
    const polygon = halfPlanePolygon([[1, 0], [-1, 0], [0, 1], [0, -1]], [10, 0, 3, 2], { north: 0, east: 0 }, 100);
    const norths = polygon.map((p) => p.north).sort((a, b) => a - b);
    const easts = polygon.map((p) => p.east).sort((a, b) => a - b);
    expect(polygon).toHaveLength(4);
    [norths[0], norths[3], easts[0], easts[3]].forEach((x, i) => close(x, [0, 10, -2, 3][i], 1e-9));
  });

  it("cuts a corner with a diagonal half-plane, and is empty when infeasible", () => {
    const s = Math.SQRT1_2;
    const triangle = halfPlanePolygon([[-1, 0], [0, -1], [s, s]], [0, 0, 10 * s], { north: 0, east: 0 }, 50);
    expect(triangle).toHaveLength(3); // north >= 0, east >= 0, north + east <= 10
    expect(halfPlanePolygon([[1, 0], [-1, 0]], [-1, -1], { north: 0, east: 0 }, 50)).toEqual([]);
  });
});
