/** The own vessel: its footprint oriented by heading, and the track it has sailed. */

import L from "leaflet";
import { type NedPose, distance, hullOutline } from "../geometry";
import { TRACK_POINTS, TRACK_STEP_M, VESSEL_BEAM_M, VESSEL_LENGTH_M } from "../config";
import type { MapView } from "./view";

export class VesselLayer {
  private readonly hull: L.Polygon;
  private readonly track: L.Polyline;
  private readonly trackNed: NedPose[] = [];

  constructor(private readonly view: MapView) {
    this.track = L.polyline([], { color: "#1f6fb2", weight: 2, opacity: 0.7, interactive: false }).addTo(view.map);
    this.hull = L.polygon([], { color: "#08263f", weight: 2, fillColor: "#ffb000", fillOpacity: 0.95, interactive: false })
      .addTo(view.map);
  }

  update(pose: NedPose): void {
    this.hull.setLatLngs(hullOutline(pose, VESSEL_LENGTH_M, VESSEL_BEAM_M).map((p) => this.view.toLatLng(p)));
    const last = this.trackNed[this.trackNed.length - 1];
    if (!last || distance(last, pose) >= TRACK_STEP_M) {
      this.trackNed.push(pose);
      this.track.addLatLng(this.view.toLatLng(pose));
      if (this.trackNed.length > TRACK_POINTS) {
        this.trackNed.splice(0, this.trackNed.length - TRACK_POINTS);
        this.track.setLatLngs(this.trackNed.map((p) => this.view.toLatLng(p)));
      }
    }
  }

  /** A reset moves the vessel without sailing: the old track would draw a line across land. */
  clearTrack(): void {
    this.trackNed.length = 0;
    this.track.setLatLngs([]);
  }
}
