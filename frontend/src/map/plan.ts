/** What the planners said: the trajectory being followed, a previewed one, the docking convex set. */

import L from "leaflet";
import { type Ned, halfPlanePolygon } from "../geometry";
import type { ConvexSet } from "../messages";
import type { MapView } from "./view";

/** Choice: how far out a side the contacts leave open is drawn, m. */
const CONVEX_SET_EXTENT_M = 50;

export class PlanLayer {
  private readonly active: L.Polyline;
  private readonly preview: L.Polyline;
  private readonly convexSet: L.Polygon;

  constructor(private readonly view: MapView) {
    this.convexSet = L.polygon([], { color: "#2a9d8f", weight: 1.5, fillColor: "#2a9d8f", fillOpacity: 0.15, interactive: false })
      .addTo(view.map);
    this.preview = L.polyline([], { color: "#7b2cbf", weight: 2.5, dashArray: "6 5", interactive: false, className: "plan-preview" })
      .addTo(view.map);
    this.active = L.polyline([], { color: "#d62828", weight: 2.5, interactive: false, className: "plan-active" }).addTo(view.map);
  }

  showActive(points: readonly Ned[]): void {
    this.active.setLatLngs(points.map((p) => this.view.toLatLng(p)));
  }

  showPreview(points: readonly Ned[]): void {
    this.preview.setLatLngs(points.map((p) => this.view.toLatLng(p)));
  }

  /** The set, around the vessel (which it holds), out to 50 m where no half-plane closes it; a set
   * without rows is the backend saying that no docking plan keeps to one any more. */
  showConvexSet(set: ConvexSet, vessel: Ned): void {
    const polygon = set.A.length ? halfPlanePolygon(set.A, set.b, vessel, CONVEX_SET_EXTENT_M) : [];
    this.convexSet.setLatLngs(polygon.map((p) => this.view.toLatLng(p)));
  }
}
