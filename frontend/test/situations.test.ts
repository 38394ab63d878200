import { describe, expect, it } from "vitest";
import { situationClass, situationDuty, situationLabel } from "../src/situations";
import type { TargetSituation } from "../src/messages";

const closing: TargetSituation = { id: "ho", situation: "give_way", t_cpa: 34.4, d_cpa: 12.3, t_crit: null, distance: 80 };

describe("situationLabel", () => {
  it("says the duty and, while the target closes, its closest approach", () => {
    expect(situationLabel(closing)).toBe("give way · CPA 12 m in 0:34");
    expect(situationLabel({ ...closing, situation: "emergency", t_cpa: 4.6, d_cpa: 0.4 })).toBe("emergency · CPA 0 m in 0:05");
  });

  it("says only the duty once the target is past or safe", () => {
    expect(situationLabel({ ...closing, situation: "stand_on", t_cpa: -2.0 })).toBe("stand on");
    expect(situationLabel({ ...closing, situation: "safe" })).toBe("safe");
  });
});

describe("situationDuty and situationClass", () => {
  it("name every state of Paper D's machine", () => {
    expect(situationDuty("head_on")).toBe("head-on: give way");
    expect(situationDuty("overtaken")).toBe("overtaken: stand on");
    expect(situationDuty("overtaking")).toBe("overtaking: keep clear");
    expect(["safe", "head_on", "give_way", "stand_on", "overtaking", "overtaken", "emergency"].map((s) =>
      situationClass(s as TargetSituation["situation"]))).toEqual(["situation-safe", "situation-give-way",
      "situation-give-way", "situation-stand-on", "situation-give-way", "situation-stand-on", "situation-emergency"]);
  });
});
