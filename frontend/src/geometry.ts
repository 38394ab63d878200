/**
 * Plane geometry of the console, in the map's NED frame: metres, radians, heading clockwise from
 * north (ARCHITECTURE.md "Conventions"). Degrees appear only in format.ts and at the API edge.
 */

export interface Ned {
  north: number;
  east: number;
}

export interface LatLon {
  lat: number;
  lon: number;
}

/** A pose in NED with the heading psi in radians. */
export interface NedPose extends Ned {
  psi: number;
}

export const degToRad = (deg: number): number => (deg * Math.PI) / 180;
export const radToDeg = (rad: number): number => (rad * 180) / Math.PI;

/** An angle wrapped to (-pi, pi], as the backend wraps headings. */
export function wrapAngle(rad: number): number {
  const wrapped = rad - 2 * Math.PI * Math.floor((rad + Math.PI) / (2 * Math.PI));
  return wrapped === -Math.PI ? Math.PI : wrapped;
}

// WGS84 ellipsoid, as pymap3d uses on the backend.
const A = 6378137.0;
const F = 1 / 298.257223563;
const E2 = F * (2 - F);

/**
 * Conversion between WGS84 and the map's NED plane around its origin. A tangent plane scaled by
 * the ellipsoid's radii of curvature at the origin: over a harbour (about 1 km) it differs from the
 * backend's exact geodesy by millimetres, far below what a click or a screen pixel resolves.
 */
export class LocalFrame {
  private readonly metresPerRadLat: number;
  private readonly metresPerRadLon: number;

  constructor(readonly origin: LatLon) {
    const phi = degToRad(origin.lat);
    const w = Math.sqrt(1 - E2 * Math.sin(phi) ** 2);
    this.metresPerRadLat = (A * (1 - E2)) / w ** 3; // meridional radius M
    this.metresPerRadLon = (A / w) * Math.cos(phi); // prime-vertical radius N, times cos(lat)
  }

  toNed(point: LatLon): Ned {
    return {
      north: degToRad(point.lat - this.origin.lat) * this.metresPerRadLat,
      east: degToRad(point.lon - this.origin.lon) * this.metresPerRadLon,
    };
  }

  toLatLon(point: Ned): LatLon {
    return {
      lat: this.origin.lat + radToDeg(point.north / this.metresPerRadLat),
      lon: this.origin.lon + radToDeg(point.east / this.metresPerRadLon),
    };
  }
}

/** The origin of a NED frame in which the point at `at` has coordinates `ned`. */
export function originOf(at: LatLon, ned: Ned): LatLon {
  return new LocalFrame(at).toLatLon({ north: -ned.north, east: -ned.east });
}

export function distance(a: Ned, b: Ned): number {
  return Math.hypot(b.north - a.north, b.east - a.east);
}

/** Bearing from a to b, clockwise from north, in (-pi, pi]. */
export function bearing(a: Ned, b: Ned): number {
  return Math.atan2(b.east - a.east, b.north - a.north);
}

export interface Leg {
  from: Ned;
  to: Ned;
  length: number;
  bearing: number;
}

/** The legs joining consecutive points of a route. */
export function legs(points: readonly Ned[]): Leg[] {
  return points.slice(1).map((to, i) => {
    const from = points[i];
    return { from, to, length: distance(from, to), bearing: bearing(from, to) };
  });
}

/**
 * Waypoint poses for a route from `start` through `points`: each waypoint is headed along the leg
 * that arrives at it, so the vessel reaches it bow first rather than turning on the spot there.
 */
export function routePoses(start: Ned, points: readonly Ned[]): NedPose[] {
  return legs([start, ...points]).map((leg) => ({ ...leg.to, psi: leg.bearing }));
}

/** A body-frame point (x forward, y starboard) placed at a pose. */
export function bodyToNed(pose: NedPose, x: number, y: number): Ned {
  const c = Math.cos(pose.psi);
  const s = Math.sin(pose.psi);
  return { north: pose.north + c * x - s * y, east: pose.east + s * x + c * y };
}

/**
 * The hull's outline at a pose: the rectangle of vessel/footprint.py (bow-starboard, stern-starboard,
 * stern-port, bow-port), with a bow point added on the centre line so the heading can be read.
 */
export function hullOutline(pose: NedPose, length: number, beam: number, bowPoint = 0.6): Ned[] {
  const hl = length / 2;
  const hb = beam / 2;
  return [
    bodyToNed(pose, hl + bowPoint, 0),
    bodyToNed(pose, hl, hb),
    bodyToNed(pose, -hl, hb),
    bodyToNed(pose, -hl, -hb),
    bodyToNed(pose, hl, -hb),
  ];
}

/** Where a vessel at `from` moving at `speed` on `course` (rad) will be after `horizonS`. */
export function courseVectorEnd(from: Ned, speed: number, course: number, horizonS: number): Ned {
  const d = speed * horizonS;
  return { north: from.north + d * Math.cos(course), east: from.east + d * Math.sin(course) };
}

/**
 * The polygon { p : A p <= b } (rows of A are outward normals [north, east]), clipped from a square
 * of half-width `extent` around `centre`: the docking convex set is given by its half-planes, the
 * map draws vertices. Sutherland-Hodgman, one half-plane at a time; empty when infeasible.
 */
export function halfPlanePolygon(A: readonly (readonly [number, number])[], b: readonly number[], centre: Ned, extent: number): Ned[] {
  let polygon: Ned[] = [
    { north: centre.north - extent, east: centre.east - extent },
    { north: centre.north - extent, east: centre.east + extent },
    { north: centre.north + extent, east: centre.east + extent },
    { north: centre.north + extent, east: centre.east - extent },
  ];
  A.forEach(([an, ae], i) => {
    const slack = (p: Ned) => b[i] - (an * p.north + ae * p.east); // >= 0 inside
    const clipped: Ned[] = [];
    polygon.forEach((p, j) => {
      const q = polygon[(j + 1) % polygon.length];
      const sp = slack(p), sq = slack(q);
      if (sp >= 0) clipped.push(p);
      if (sp >= 0 !== sq >= 0) {
        const f = sp / (sp - sq);
        clipped.push({ north: p.north + f * (q.north - p.north), east: p.east + f * (q.east - p.east) });
      }
    });
    polygon = clipped;
  });
  return polygon;
}
