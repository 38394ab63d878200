/**
 * Each azimuth thruster as a dial, bow up: a thin line shows where the pod points (azimuth), the
 * arrow along it the force, its length growing with the square root of force over the limit so
 * the tens of newtons of station keeping still show beside the 500 N of a transit. Wind likewise,
 * as where the air goes.
 */

import { THRUSTER_FORCE_MAX_N } from "../config";
import { formatDegrees, formatNumber } from "../format";
import type { Schemas } from "../api/client";

const NAMES = ["fore", "aft"];
/** Choice: the wind arrow is full length from this speed on, m/s (a strong breeze). */
const WIND_FULL_SCALE = 12;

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
      pointArrow(dial.arrow, th.azimuth_deg, Math.sign(th.force_n) * Math.sqrt(Math.min(1, Math.abs(th.force_n) / THRUSTER_FORCE_MAX_N)));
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
    pointArrow(this.arrow, wind.from_deg + 180, Math.sqrt(Math.min(1, wind.speed / WIND_FULL_SCALE)));
    this.text.textContent = `${formatNumber(wind.speed, 1, "m/s")} from ${formatDegrees(wind.from_deg)}`;
  }
}

function dialHtml(name: string): string {
  return `<figure class="dial"><svg viewBox="-22 -22 44 44" width="64" height="64" aria-hidden="true">
    <circle r="20" class="dial-face"/><g class="dial-arrow"><line class="pod" x1="0" y1="0" x2="0" y2="-19"/><line class="force" x1="0" y1="0" x2="0" y2="0"/><path d="M-4 3 L0 -3 L4 3 Z"/></g></svg>
    <figcaption><b>${name}</b><span class="dial-text">no data</span></figcaption></figure>`;
}

/** Point a dial at `deg` (clockwise from up), the arrow `fraction` of the radius long (negative: reversed). */
function pointArrow(arrow: SVGGElement, deg: number, fraction: number): void {
  const length = 17 * Math.abs(fraction);
  arrow.setAttribute("transform", `rotate(${deg.toFixed(1)})`);
  const tip = (fraction < 0 ? length : -length).toFixed(2);
  arrow.querySelector("line.force")!.setAttribute("y2", tip);
  const head = arrow.querySelector("path")!;
  head.setAttribute("transform", `translate(0 ${tip})${fraction < 0 ? " rotate(180)" : ""}`);
  // Too little force for a shaft: an arrowhead alone at the hub would still seem to point somewhere.
  head.style.visibility = length < 4 ? "hidden" : "visible";
}
