/** The own vessel: its hull at the pose now, and the track it has sailed. */

import L from "leaflet";
import type { NedPose } from "../geometry";
import { Track } from "../track";
import { Hull, OWN_SHIP } from "./hull";
import type { MapView } from "./view";

export class VesselLayer {
  private readonly hull: Hull;
  private readonly track: L.Polyline;
  private readonly trackPoints = new Track();

  constructor(private readonly view: MapView) {
    this.track = L.polyline([], { color: "#1f6fb2", weight: 2, opacity: 0.7, interactive: false }).addTo(view.map);
    this.hull = new Hull(view, OWN_SHIP);
  }

  /** The vessel at `pose` at sim time `t`. */
  update(pose: NedPose, t: number): void {
    this.hull.show(pose);
    const change = this.trackPoints.add(pose, t);
    if (change === "appended") this.track.addLatLng(this.view.toLatLng(pose));
    else if (change === "redrawn") this.track.setLatLngs(this.trackPoints.points.map((p) => this.view.toLatLng(p)));
  }
}
