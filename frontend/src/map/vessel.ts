/**
 * The own vessel: its footprint oriented by heading, and the track it has sailed. A 5 m hull is a
 * few pixels across when the whole harbour is in view, so a fixed-size chevron, turned to the
 * heading, marks it at every zoom; the true footprint takes over as one zooms in.
 */

import L from "leaflet";
import { type NedPose, distance, hullOutline, radToDeg } from "../geometry";
import { TRACK_POINTS, TRACK_STEP_M, VESSEL_BEAM_M, VESSEL_LENGTH_M } from "../config";
import type { MapView } from "./view";

const CHEVRON_PX = 28;
/** Choice: more than this between updates (10 Hz; milliAmpere makes about 2 m/s) is a reset, m. */
const TRACK_JUMP_M = 20;

export class VesselLayer {
  private readonly hull: L.Polygon;
  private readonly chevron: L.Marker;
  private readonly track: L.Polyline;
  private readonly trackNed: NedPose[] = [];

  constructor(private readonly view: MapView) {
    this.track = L.polyline([], { color: "#1f6fb2", weight: 2, opacity: 0.7, interactive: false }).addTo(view.map);
    this.hull = L.polygon([], { color: "#08263f", weight: 2, fillColor: "#ffb000", fillOpacity: 0.95, interactive: false })
      .addTo(view.map);
    this.chevron = L.marker([0, 0], {
      interactive: false,
      keyboard: false,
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

  update(pose: NedPose): void {
    this.hull.setLatLngs(hullOutline(pose, VESSEL_LENGTH_M, VESSEL_BEAM_M).map((p) => this.view.toLatLng(p)));
    this.chevron.setLatLng(this.view.toLatLng(pose));
    if (!this.chevron.getElement()) {
      this.chevron.addTo(this.view.map);
      this.fitChevron();
    }
    this.chevron.getElement()!.querySelector("svg")!.style.transform = `rotate(${radToDeg(pose.psi)}deg)`;
    const last = this.trackNed[this.trackNed.length - 1];
    // A jump no hull can make between two updates is a reset of the simulator: the track restarts
    // rather than draw a line across the harbour.
    if (last && distance(last, pose) > TRACK_JUMP_M) this.clearTrack();
    if (!last || distance(last, pose) >= TRACK_STEP_M) {
      this.trackNed.push(pose);
      this.track.addLatLng(this.view.toLatLng(pose));
      if (this.trackNed.length > TRACK_POINTS) {
        this.trackNed.splice(0, this.trackNed.length - TRACK_POINTS);
        this.track.setLatLngs(this.trackNed.map((p) => this.view.toLatLng(p)));
      }
    }
  }

  private clearTrack(): void {
    this.trackNed.length = 0;
    this.track.setLatLngs([]);
  }
}
