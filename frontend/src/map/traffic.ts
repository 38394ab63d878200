/** Target vessels: each hull at its heading and a course vector to where it will be in a minute. */

import L from "leaflet";
import { courseVectorEnd, degToRad, hullOutline } from "../geometry";
import { formatNumber } from "../format";
import { COURSE_VECTOR_S } from "../config";
import type { TrafficVessel } from "../messages";
import type { MapView } from "./view";

export class TrafficLayer {
  private readonly group: L.LayerGroup;

  constructor(private readonly view: MapView) {
    this.group = L.layerGroup().addTo(view.map);
  }

  show(vessels: readonly TrafficVessel[]): void {
    this.group.clearLayers();
    for (const target of vessels) {
      const pose = { ...target.pose, psi: degToRad(target.pose.heading_deg) };
      const outline = hullOutline(pose, target.length_m, target.beam_m, 0);
      const end = courseVectorEnd(pose, target.speed, degToRad(target.course_deg), COURSE_VECTOR_S);
      L.polyline([this.view.toLatLng(pose), this.view.toLatLng(end)], { color: "#9d0208", weight: 2, dashArray: "2 4", interactive: false })
        .addTo(this.group);
      L.polygon(outline.map((p) => this.view.toLatLng(p)), { color: "#6a040f", weight: 1.5, fillColor: "#e85d04", fillOpacity: 0.85 })
        .bindTooltip(`${target.id}  ${formatNumber(target.speed, 1, "m/s")}`, { direction: "top" })
        .addTo(this.group);
    }
  }
}
