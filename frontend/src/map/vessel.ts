/**
 * The own vessel: its footprint oriented by heading, and the track it has sailed. A 5 m hull is a
 * few pixels across when the whole harbour is in view, so a fixed-size chevron, turned to the
 * heading, marks it at every zoom; the true footprint takes over as one zooms in.
 */

import L from "leaflet";
import { type NedPose, hullOutline, radToDeg } from "../geometry";
import { VESSEL_BEAM_M, VESSEL_LENGTH_M } from "../config";
import { Track } from "../track";
import type { MapView } from "./view";

const CHEVRON_PX = 28;
/** Above the waypoint markers (zIndexOffset 1000): a vessel at a waypoint must still be seen. */
const CHEVRON_Z_OFFSET = 2000;

export class VesselLayer {
  private readonly hull: L.Polygon;
  private readonly chevron: L.Marker;
  private readonly track: L.Polyline;
  private readonly trackPoints = new Track();

  constructor(private readonly view: MapView) {
    this.track = L.polyline([], { color: "#1f6fb2", weight: 2, opacity: 0.7, interactive: false }).addTo(view.map);
    this.hull = L.polygon([], { color: "#08263f", weight: 2, fillColor: "#ffb000", fillOpacity: 0.95, interactive: false })
      .addTo(view.map);
    this.chevron = L.marker([0, 0], {
      interactive: false,
      keyboard: false,
      zIndexOffset: CHEVRON_Z_OFFSET,
      icon: L.divIcon({
        className: "ownship",
        iconSize: [CHEVRON_PX, CHEVRON_PX],
        html: '<svg viewBox="-14 -14 28 28" width="28" height="28"><path d="M0 -12 L8 10 L0 5 L-8 10 Z"/></svg>',
      }),
    });
    view.map.on("zoomend", () => this.fitChevron());
  }

  /** The chevron steps aside once the true hull is drawn larger than it. */
  private fitChevron(): void {
    const hullPx = VESSEL_LENGTH_M / this.view.metresPerPixel();
    this.chevron.getElement()?.classList.toggle("hull-visible", hullPx > CHEVRON_PX);
  }

  /** The vessel at `pose` at sim time `t`. */
  update(pose: NedPose, t: number): void {
    this.hull.setLatLngs(hullOutline(pose, VESSEL_LENGTH_M, VESSEL_BEAM_M).map((p) => this.view.toLatLng(p)));
    this.chevron.setLatLng(this.view.toLatLng(pose));
    if (!this.chevron.getElement()) {
      this.chevron.addTo(this.view.map);
      this.fitChevron();
    }
    this.chevron.getElement()!.querySelector("svg")!.style.transform = `rotate(${radToDeg(pose.psi)}deg)`;
    const change = this.trackPoints.add(pose, t);
    if (change === "appended") this.track.addLatLng(this.view.toLatLng(pose));
    else if (change === "redrawn") this.track.setLatLngs(this.trackPoints.points.map((p) => this.view.toLatLng(p)));
  }
}
