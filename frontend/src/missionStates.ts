/**
 * The mission's state machine as the console draws it: boxes for the crossing's phases in sailing
 * order (Paper H Table II), the planning region beside them, and the states outside the crossing.
 * Numbered variants (Transit1, Transit2, PlanTransit1) light the box of their family, labelled with
 * the variant, so the drawing fits however many legs a crossing has.
 */

import type { Mission } from "./messages";

export type BoxStatus = "pending" | "active" | "done";

export interface StateBox {
  family: string;
  label: string;
  status: BoxStatus;
}

export interface StateDiagram {
  phases: StateBox[];
  planning: StateBox[];
  outside: StateBox[];
}

const PHASES = ["Ready", "Undock", "Transit", "Reorient", "Dock", "Finished"];
const PLANNING = ["PlanTransit"];
const OUTSIDE = ["Hold", "WaitForTraffic", "SafeMode", "Failed", "NavLost"];
/** The states a mission ends in (missions/mission.py TERMINAL). */
const TERMINAL = ["Finished", "Failed", "SafeMode"];

export function hasEnded(mission: Pick<Mission, "state">): boolean {
  return TERMINAL.includes(mission.state);
}

/**
 * How many of a waypoint mission's legs are sailed: one leg per waypoint (a Transit, or a Reorient
 * for a turn on the spot), each done once left and not the state now (a leg left for NavLost
 * or a Hold and resumed is the same leg).
 */
export function legsSailed(mission: Pick<Mission, "state" | "history">): number {
  const legs = mission.history.filter((h) => h.left_t !== null && h.state !== mission.state &&
    ["Transit", "Reorient"].includes(familyOf(h.state)));
  return new Set(legs.map((h) => h.state)).size;
}

/** "Transit2" -> "Transit"; names without a number are their own family. */
export function familyOf(state: string): string {
  return state.replace(/\d+$/, "");
}

/** The diagram of a mission (null: none yet, drawn as a crossing waiting to start). */
export function stateDiagram(mission: Pick<Mission, "kind" | "active_states" | "history"> | null): StateDiagram {
  const active = mission?.active_states ?? [];
  const visited = (mission?.history ?? []).map((h) => h.state);
  const crossing = !mission || mission.kind === "crossing";
  // A crossing sails its known phases; another kind (waypoints) is drawn from the phases it reports,
  // in the order met. States the console does not know of still appear, before Finished.
  const drawnElsewhere = new Set([...(crossing ? PHASES : ["Ready", "Finished"]), ...PLANNING, ...OUTSIDE]);
  const extra = [...new Set([...visited, ...active].map(familyOf))].filter((f) => !drawnElsewhere.has(f));
  const box = (family: string): StateBox => {
    const current = active.find((s) => familyOf(s) === family);
    const seen = [...visited].reverse().find((s) => familyOf(s) === family);
    return {
      family,
      label: current ?? seen ?? family,
      status: current ? "active" : seen ? "done" : "pending",
    };
  };
  const middle = crossing ? PHASES.slice(1, -1) : [];
  return {
    phases: ["Ready", ...middle, ...extra, "Finished"].map(box),
    planning: PLANNING.map(box),
    outside: OUTSIDE.map(box),
  };
}
