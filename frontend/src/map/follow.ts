/**
 * "Follow vessel": keeps the vessel in the middle of the map as it moves, zoomed to where its hull
 * reads. Dragging the map hands the view back to the operator.
 */

import L from "leaflet";
import type { Ned } from "../geometry";
import type { MapView } from "./view";

/** Choice: the zoom following starts at, about 0.15 m per pixel at Trondheim's latitude. */
const FOLLOW_ZOOM = 19;

export class FollowControl extends L.Control {
  private following = false;
  private button: HTMLButtonElement | null = null;
  private last: Ned | null = null;

  constructor(private readonly view: MapView) {
    super({ position: "topleft" });
    view.map.on("dragstart", () => this.set(false));
  }

  onAdd(): HTMLElement {
    const button = L.DomUtil.create("button", "follow-vessel") as HTMLButtonElement;
    button.type = "button";
    button.textContent = "Follow vessel";
    button.title = "Keep the vessel centred; drag the map to stop";
    L.DomEvent.disableClickPropagation(button); // not a waypoint
    button.onclick = () => this.set(!this.following);
    this.button = button;
    return button;
  }

  /** Called with each new vessel position. */
  update(position: Ned): void {
    this.last = position;
    if (this.following) this.view.map.panTo(this.view.toLatLng(position), { animate: false });
  }

  private set(following: boolean): void {
    this.following = following;
    this.button?.classList.toggle("on", following);
    if (following && this.last) this.view.map.setView(this.view.toLatLng(this.last), Math.max(this.view.map.getZoom(), FOLLOW_ZOOM));
  }
}
