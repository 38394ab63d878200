/**
 * A replayed mission on the map, beside the live vessel and apart from it: the hull where the
 * recording had it, the track up to then and the plan it was tracking, in the replay's colours.
 */

import L from "leaflet";
import type { NedPose } from "../geometry";
import type { Timeline } from "../replay";
import { Hull } from "./hull";
import type { MapView } from "./view";

const REPLAY_COLOR = "#6a4c93";

export class ReplayLayer {
  private readonly hull: Hull;
  private readonly track: L.Polyline;
  private readonly plan: L.Polyline;

  constructor(private readonly view: MapView) {
    this.plan = L.polyline([], { color: REPLAY_COLOR, weight: 2, dashArray: "2 6", interactive: false, className: "replay-plan" })
      .addTo(view.map);
    this.track = L.polyline([], { color: REPLAY_COLOR, weight: 3, opacity: 0.8, interactive: false, className: "replay-track" })
      .addTo(view.map);
    this.hull = new Hull(view, { stroke: "#2b1a40", fill: "#c9a7eb", chevronClass: "replay-ship" });
  }

  /** The replay at recording time t; returns the pose drawn (null: the recording has no track). */
  show(timeline: Timeline, t: number): NedPose | null {
    const pose = timeline.poseAt(t);
    const latLng = (p: { north: number; east: number }) => this.view.toLatLng(p);
    this.track.setLatLngs(timeline.trackUntil(t).map(latLng));
    this.plan.setLatLngs(timeline.planAt(t).map(latLng));
    if (pose) this.hull.show(pose);
    else this.hull.hide();
    return pose;
  }

  /** The whole of the replay's track in view. */
  fit(timeline: Timeline): void {
    const track = timeline.trackUntil(timeline.end).map((p) => this.view.toLatLng(p));
    if (track.length) this.view.map.fitBounds(L.latLngBounds(track), { padding: [40, 40], maxZoom: 19 });
  }

  clear(): void {
    this.track.setLatLngs([]);
    this.plan.setLatLngs([]);
    this.hull.hide();
  }
}
