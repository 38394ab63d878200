/**
 * Lidar points on one canvas. A scan is 2,000 points at 10 Hz: as Leaflet markers that would be
 * 20,000 layer updates a second, so instead the newest scan is kept and drawn once per animation
 * frame, through one affine NED-to-pixel map (the map is linear to a pixel over a scan's extent).
 * Two layers use it: the raw scan, and above it, larger and in another colour, the points the
 * vessel's perception keeps as obstacles for the docking planner (`obstacles` messages).
 */

import L from "leaflet";
import type { NedPair } from "../messages";
import type { MapView } from "./view";

const PROBE_M = 100;

/** How a layer of points looks: its own pane (stacked by zIndex), colour and square size in pixels. */
export interface PointStyle {
  pane: string;
  zIndex: number;
  color: string;
  sizePx: number;
}

export const RAW_SCAN: PointStyle = { pane: "lidar", zIndex: 450, color: "rgba(224, 0, 122, 0.7)", sizePx: 2 };
export const OBSTACLE_POINTS: PointStyle = { pane: "obstacles", zIndex: 455, color: "rgba(255, 196, 0, 0.95)", sizePx: 4 };

export class LidarLayer {
  private readonly canvas: HTMLCanvasElement;
  private points: readonly NedPair[] = [];
  private frame = 0;
  /** Scans drawn so far; the browser tests read it to know a scan reached the screen. */
  drawn = 0;

  constructor(
    private readonly view: MapView,
    private readonly style: PointStyle = RAW_SCAN,
  ) {
    const pane = view.map.createPane(style.pane);
    pane.style.zIndex = String(style.zIndex); // above land and plans (overlay pane 400), below markers (600)
    pane.style.pointerEvents = "none";
    this.canvas = L.DomUtil.create("canvas", "lidar-canvas", pane);
    view.map.on("moveend zoomend resize viewreset", () => this.request());
  }

  show(points: readonly NedPair[]): void {
    this.points = points;
    this.request();
  }

  private request(): void {
    if (!this.frame) this.frame = requestAnimationFrame(() => this.draw());
  }

  private draw(): void {
    this.frame = 0;
    const map = this.view.map;
    const size = map.getSize();
    // The pane moves with the map while it is dragged; put the canvas back over the view.
    L.DomUtil.setPosition(this.canvas, map.containerPointToLayerPoint([0, 0]));
    if (this.canvas.width !== size.x || this.canvas.height !== size.y) {
      this.canvas.width = size.x;
      this.canvas.height = size.y;
    }
    const ctx = this.canvas.getContext("2d")!;
    ctx.clearRect(0, 0, size.x, size.y);
    if (this.points.length === 0) return;
    const [n0, e0] = this.points[0];
    const at = (north: number, east: number) => map.latLngToContainerPoint(this.view.toLatLng({ north, east }));
    const p0 = at(n0, e0);
    const pn = at(n0 + PROBE_M, e0);
    const pe = at(n0, e0 + PROBE_M);
    const xn = (pn.x - p0.x) / PROBE_M, yn = (pn.y - p0.y) / PROBE_M;
    const xe = (pe.x - p0.x) / PROBE_M, ye = (pe.y - p0.y) / PROBE_M;
    // One path filled once: a fill per point costs the canvas a state change each.
    const side = this.style.sizePx, half = side / 2;
    ctx.beginPath();
    for (const [north, east] of this.points) {
      const dn = north - n0, de = east - e0;
      ctx.rect(p0.x + xn * dn + xe * de - half, p0.y + yn * dn + ye * de - half, side, side);
    }
    ctx.fillStyle = this.style.color;
    ctx.fill();
    this.drawn += 1;
  }
}
