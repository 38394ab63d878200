/**
 * Each azimuth thruster as a dial: the arrow points where it pushes the hull (azimuth, relative to
 * the bow, up), its length is the force against the limit; numbers beside it. Wind likewise, as the
 * direction it blows from.
 */

import { THRUSTER_FORCE_MAX_N } from "../config";
import { formatDegrees, formatNumber } from "../format";
import type { Schemas } from "../api/client";

const NAMES = ["fore", "aft"];

export class ThrusterPanel {
  private readonly dials: { arrow: SVGGElement; text: HTMLElement }[];

  constructor(element: HTMLElement) {
    element.innerHTML = NAMES.map((name) => dialHtml(name)).join("");
    this.dials = [...element.querySelectorAll(".dial")].map((dial) => ({
      arrow: dial.querySelector<SVGGElement>("g.dial-arrow")!,
      text: dial.querySelector(".dial-text") as HTMLElement,
    }));
  }

  update(thrusters: readonly Schemas["ThrusterPublic"][]): void {
    this.dials.forEach((dial, i) => {
      const th = thrusters[i];
      if (!th) {
        dial.text.textContent = "no data";
        return;
      }
      pointArrow(dial.arrow, th.azimuth_deg, Math.min(1, Math.abs(th.force_n) / THRUSTER_FORCE_MAX_N) * (th.force_n < 0 ? -1 : 1));
      dial.text.textContent = `${formatDegrees(th.azimuth_deg)}  ${formatNumber(th.force_n, 0, "N")}  ${formatNumber(th.rpm, 0, "rpm")}`;
    });
  }
}

export class WindPanel {
  private readonly arrow: SVGGElement;
  private readonly text: HTMLElement;

  constructor(element: HTMLElement) {
    element.innerHTML = dialHtml("wind");
    this.arrow = element.querySelector<SVGGElement>("g.dial-arrow")!;
    this.text = element.querySelector(".dial-text") as HTMLElement;
  }

  update(wind: Schemas["WindPublic"] | null): void {
    if (!wind) {
      this.text.textContent = "no wind data";
      return;
    }
    // The arrow shows where the air goes, from the side it comes from: 180 deg off "from".
    pointArrow(this.arrow, wind.from_deg + 180, Math.min(1, wind.speed / 10));
    this.text.textContent = `${formatNumber(wind.speed, 1, "m/s")} from ${formatDegrees(wind.from_deg)}`;
  }
}

function dialHtml(name: string): string {
  return `<figure class="dial"><svg viewBox="-22 -22 44 44" width="64" height="64" aria-hidden="true">
    <circle r="20" class="dial-face"/><g class="dial-arrow"><line x1="0" y1="0" x2="0" y2="0"/><path d="M-4 3 L0 -3 L4 3 Z"/></g></svg>
    <figcaption><b>${name}</b><span class="dial-text">no data</span></figcaption></figure>`;
}

/** Point a dial's arrow at `deg` (clockwise from up) with length `fraction` of the radius (negative: reversed). */
function pointArrow(arrow: SVGGElement, deg: number, fraction: number): void {
  const length = 17 * Math.abs(fraction);
  arrow.setAttribute("transform", `rotate(${(deg + (fraction < 0 ? 180 : 0)).toFixed(1)})`);
  arrow.querySelector("line")!.setAttribute("y2", (-length).toFixed(2));
  arrow.querySelector("path")!.setAttribute("transform", `translate(0 ${(-length).toFixed(2)})`);
  // Too little force for a shaft: an arrowhead alone at the hub would still seem to point somewhere.
  arrow.style.visibility = length < 4 ? "hidden" : "visible";
}
