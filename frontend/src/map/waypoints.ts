/**
 * The route on the map: a click adds a waypoint, dragging one moves it, a right click deletes it,
 * and each leg is labelled with its bearing and length as it changes (also while dragging).
 */

import L from "leaflet";
import { type Ned, legs } from "../geometry";
import { formatBearing, formatDistance } from "../format";
import type { Route } from "../route";
import type { MapView } from "./view";

/** About the width of a leg label, px. */
const LABEL_PX = 110;

export class WaypointLayer {
  private markers: L.Marker[] = [];
  private readonly line: L.Polyline;
  private readonly vesselLeg: L.Polyline;
  private readonly labels: L.LayerGroup;
  private vessel: Ned | null = null;

  constructor(private readonly view: MapView, private readonly route: Route) {
    this.line = L.polyline([], { color: "#023e8a", weight: 2, dashArray: "8 4", interactive: false }).addTo(view.map);
    this.vesselLeg = L.polyline([], { color: "#023e8a", weight: 1.5, dashArray: "2 5", interactive: false }).addTo(view.map);
    this.labels = L.layerGroup().addTo(view.map);
    view.onClick((at) => route.add(at));
    route.onChange(() => this.render());
    view.map.on("zoomend", () => this.render());
  }

  /** The leg into the next waypoint starts where the vessel is. */
  setVessel(position: Ned): void {
    this.vessel = position;
    this.drawVesselLeg();
  }

  private drawVesselLeg(): void {
    const next = this.route.waypoints[this.route.next];
    this.vesselLeg.setLatLngs(next && this.vessel ? [this.view.toLatLng(this.vessel), this.view.toLatLng(next)] : []);
  }

  private render(): void {
    const points = this.route.waypoints;
    // Markers are rebuilt only when their number changes: rebuilding the one being dragged would drop it.
    if (this.markers.length !== points.length) {
      this.markers.forEach((m) => m.remove());
      this.markers = points.map((_, i) => this.marker(i));
    }
    points.forEach((p, i) => {
      this.markers[i].setLatLng(this.view.toLatLng(p));
      this.markers[i].getElement()?.classList.toggle("reached", i < this.route.next);
    });
    this.line.setLatLngs(points.map((p) => this.view.toLatLng(p)));
    this.drawVesselLeg();
    this.labels.clearLayers();
    const metresPerPixel = this.view.metresPerPixel();
    // A label longer than its leg on screen would cover the waypoints; the plan panel lists it anyway.
    for (const leg of legs(points).filter((l) => l.length / metresPerPixel > LABEL_PX)) {
      const middle = { north: (leg.from.north + leg.to.north) / 2, east: (leg.from.east + leg.to.east) / 2 };
      L.marker(this.view.toLatLng(middle), {
        interactive: false,
        keyboard: false,
        icon: L.divIcon({ className: "leg-label", html: `<span>${formatBearing(leg.bearing)} · ${formatDistance(leg.length)}</span>`, iconSize: [0, 0] }),
      }).addTo(this.labels);
    }
  }

  private marker(index: number): L.Marker {
    const marker = L.marker([0, 0], {
      draggable: true,
      autoPan: true,
      zIndexOffset: 1000, // above the leg labels
      title: `Waypoint ${index + 1}: drag to move, right-click to delete`,
      icon: L.divIcon({ className: "waypoint-marker", html: String(index + 1), iconSize: [22, 22] }),
    });
    marker.on("drag", () => this.route.move(index, this.view.toNed(marker.getLatLng())));
    marker.on("contextmenu", () => this.route.remove(index));
    return marker.addTo(this.view.map);
  }
}
