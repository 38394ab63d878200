/**
 * Which vessel this console shows and commands (issue 22): the header names it, and where the
 * backend knows more than one it is a selector. The choice is the address's `?vessel=` and a
 * change reloads the console for it, so the telemetry subscription, map, panels and commands all
 * start afresh for that one vessel, and a reload or a shared link keeps it.
 */

import { textElement } from "../ui/dom";

const PARAM = "vessel";

/** The vessel the address asks for, if the backend knows it; else the first it knows. */
export function chooseVessel(known: readonly string[], address: string): string {
  const asked = new URL(address).searchParams.get(PARAM);
  return asked !== null && known.includes(asked) ? asked : known[0];
}

/** The address of this console showing `vessel`. */
export function addressFor(vessel: string, address: string): string {
  const url = new URL(address);
  url.searchParams.set(PARAM, vessel);
  return url.toString();
}

/** Name the vessel in `element`; with more than one known, as a selector that reloads for the choice. */
export function showVesselChoice(element: HTMLElement, known: readonly string[], chosen: string): void {
  if (known.length < 2) {
    element.replaceChildren(textElement("span", chosen, "vessel-name"));
    return;
  }
  const select = document.createElement("select");
  select.name = "vessel";
  select.title = "The vessel this console shows and commands";
  select.replaceChildren(...known.map((id) => new Option(id, id, id === chosen, id === chosen)));
  select.onchange = () => location.assign(addressFor(select.value, location.href));
  element.replaceChildren(select);
}
