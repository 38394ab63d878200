/** How a target's COLREGs situation reads on the map: what the ferry does about it, in a few words. */

import { formatDuration, formatNumber } from "./format";
import type { SituationName, TargetSituation } from "./messages";

/** The ferry's duty towards the target (Paper D Fig. 4; COLREGs Rules 13-17). */
const DUTY: Record<SituationName, string> = {
  safe: "safe",
  head_on: "head-on: give way",
  give_way: "give way",
  stand_on: "stand on",
  overtaking: "overtaking: keep clear",
  overtaken: "overtaken: stand on",
  emergency: "emergency",
};

export function situationDuty(situation: SituationName): string {
  return DUTY[situation];
}

/** The label beside a target: its duty and, while it closes, where and when the closest approach is. */
export function situationLabel(s: TargetSituation): string {
  const duty = situationDuty(s.situation);
  if (s.situation === "safe" || !(s.t_cpa > 0)) return duty;
  return `${duty} · CPA ${formatNumber(s.d_cpa, 0, "m")} in ${formatDuration(s.t_cpa)}`;
}

/** A CSS class per kind of duty, so an emergency stands out. */
export function situationClass(situation: SituationName): string {
  if (situation === "emergency") return "situation-emergency";
  if (situation === "safe") return "situation-safe";
  return situation === "stand_on" || situation === "overtaken" ? "situation-stand-on" : "situation-give-way";
}
