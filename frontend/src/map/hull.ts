/**
 * A vessel drawn on the map: its footprint oriented by heading. A 5 m hull is a few pixels across
 * when the whole harbour is in view, so a fixed-size chevron, turned to the heading, marks it at
 * every zoom; the true footprint takes over as one zooms in.
 */

import L from "leaflet";
import { type NedPose, hullOutline, radToDeg } from "../geometry";
import { VESSEL_BEAM_M, VESSEL_LENGTH_M } from "../config";
import type { MapView } from "./view";

const CHEVRON_PX = 28;
/** Above the waypoint markers (zIndexOffset 1000): a vessel at a waypoint must still be seen. */
const CHEVRON_Z_OFFSET = 2000;

/** How one vessel is drawn: its colours (footprint and chevron), and its chevron's CSS class. */
export interface HullStyle {
  stroke: string;
  fill: string;
  chevronClass: string;
}

export const OWN_SHIP: HullStyle = { stroke: "#08263f", fill: "#ffb000", chevronClass: "ownship" };

export class Hull {
  private readonly footprint: L.Polygon;
  private readonly chevron: L.Marker;

  constructor(private readonly view: MapView, style: HullStyle) {
    this.footprint = L.polygon([], { color: style.stroke, weight: 2, fillColor: style.fill, fillOpacity: 0.95, interactive: false })
      .addTo(view.map);
    this.chevron = L.marker([0, 0], {
      interactive: false,
      keyboard: false,
      zIndexOffset: CHEVRON_Z_OFFSET,
      icon: L.divIcon({
        className: `hull-chevron ${style.chevronClass}`,
        iconSize: [CHEVRON_PX, CHEVRON_PX],
        html: '<svg viewBox="-14 -14 28 28" width="28" height="28">'
          + `<path d="M0 -12 L8 10 L0 5 L-8 10 Z" fill="${style.fill}" stroke="${style.stroke}"/></svg>`,
      }),
    });
    view.map.on("zoomend", () => this.fitChevron());
  }

  /** The chevron steps aside once the true hull is drawn larger than it. */
  private fitChevron(): void {
    const hullPx = VESSEL_LENGTH_M / this.view.metresPerPixel();
    this.chevron.getElement()?.classList.toggle("hull-visible", hullPx > CHEVRON_PX);
  }

  show(pose: NedPose): void {
    this.footprint.setLatLngs(hullOutline(pose, VESSEL_LENGTH_M, VESSEL_BEAM_M).map((p) => this.view.toLatLng(p)));
    this.chevron.setLatLng(this.view.toLatLng(pose));
    if (!this.chevron.getElement()) {
      this.chevron.addTo(this.view.map);
      this.fitChevron();
    }
    this.chevron.getElement()!.querySelector("svg")!.style.transform = `rotate(${radToDeg(pose.psi)}deg)`;
  }

  hide(): void {
    this.footprint.setLatLngs([]);
    this.chevron.remove();
  }
}
