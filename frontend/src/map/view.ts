/**
 * The Leaflet map with no tile server: the harbour's own GeoJSON is the whole picture, so the
 * console works offline. It carries the NED frame of the map, so every layer speaks metres.
 */

import L from "leaflet";
import { type LatLon, LocalFrame, type Ned } from "../geometry";
import { formatLatLon, formatNed } from "../format";

export class MapView {
  readonly map: L.Map;
  readonly frame: LocalFrame;
  private readonly clickHandlers: ((at: Ned) => void)[] = [];
  private pick: ((at: Ned | null) => void) | null = null;

  constructor(element: HTMLElement, origin: LatLon) {
    this.frame = new LocalFrame(origin);
    // No tiles, so zoom is not bound to tile levels: fine steps, down to a boat length per screen.
    this.map = L.map(element, {
      zoomSnap: 0.25,
      zoomDelta: 0.5,
      maxZoom: 22,
      attributionControl: false,
      doubleClickZoom: false, // a double click would also add two waypoints
      boxZoom: false,
    });
    L.control.scale({ metric: true, imperial: false, maxWidth: 160, position: "bottomleft" }).addTo(this.map);
    new NorthArrow({ position: "topright" }).addTo(this.map);
    new CursorReadout(this, { position: "bottomright" }).addTo(this.map);
    this.map.setView(this.toLatLng({ north: 0, east: 0 }), 17);
    // One click, one meaning: while a point is being picked it is that point, not also a waypoint.
    this.map.on("click", (event: L.LeafletMouseEvent) => {
      const at = this.toNed(event.latlng);
      if (this.pick) this.endPick(at);
      else this.clickHandlers.forEach((handler) => handler(at));
    });
  }

  /** Call `handler` with each click on the map that is not picking a point. */
  onClick(handler: (at: Ned) => void): void {
    this.clickHandlers.push(handler);
  }

  /** The next click on the map, in NED; null when cancelled (cancelPick, or another pick). */
  pickPoint(): Promise<Ned | null> {
    this.endPick(null);
    this.map.getContainer().classList.add("picking");
    return new Promise((resolve) => (this.pick = resolve));
  }

  cancelPick(): void {
    this.endPick(null);
  }

  private endPick(at: Ned | null): void {
    const pick = this.pick;
    this.pick = null;
    this.map.getContainer().classList.remove("picking");
    pick?.(at);
  }

  toLatLng(p: Ned): L.LatLng {
    const { lat, lon } = this.frame.toLatLon(p);
    return L.latLng(lat, lon);
  }

  /** Metres per screen pixel at the centre of the view (for deciding what is too small to draw). */
  metresPerPixel(): number {
    const centre = this.map.getSize().divideBy(2);
    return this.map.distance(this.map.containerPointToLatLng(centre), this.map.containerPointToLatLng(centre.add([100, 0]))) / 100;
  }

  toNed(latLng: L.LatLng): Ned {
    return this.frame.toNed({ lat: latLng.lat, lon: latLng.lng });
  }
}

/** The map is always north-up (Web Mercator), so the arrow is fixed; it is there to be read. */
class NorthArrow extends L.Control {
  onAdd(): HTMLElement {
    const el = L.DomUtil.create("div", "north-arrow");
    el.title = "North";
    el.innerHTML =
      '<svg viewBox="0 0 24 36" width="24" height="36" aria-hidden="true">' +
      '<path d="M12 2 L20 26 L12 21 L4 26 Z" fill="#1b2733" stroke="#fff" stroke-width="1.2"/>' +
      '<text x="12" y="35" text-anchor="middle" font-size="10" font-weight="700">N</text></svg>';
    return el;
  }
}

/** Where the cursor is, in the map's NED frame and in WGS84. */
class CursorReadout extends L.Control {
  constructor(private readonly view: MapView, options: L.ControlOptions) {
    super(options);
  }

  onAdd(map: L.Map): HTMLElement {
    const el = L.DomUtil.create("div", "cursor-readout");
    el.textContent = "cursor off map";
    map.on("mousemove", (event: L.LeafletMouseEvent) => {
      const ned = this.view.toNed(event.latlng);
      el.textContent = `${formatNed(ned)}   ${formatLatLon({ lat: event.latlng.lat, lon: event.latlng.lng })}`;
    });
    map.on("mouseout", () => (el.textContent = "cursor off map"));
    return el;
  }
}
