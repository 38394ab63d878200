import { describe, expect, it } from "vitest";
import { familyOf, hasEnded, legsSailed, stateDiagram } from "../src/missionStates";
import { remainingS } from "../src/panels/mission";

const history = (...states: string[]) => states.map((state, i) => ({ state, entered_t: i, left_t: i + 1 }));

describe("familyOf", () => {
  it("drops a leg number", () => {
    expect(familyOf("Transit2")).toBe("Transit");
    expect(familyOf("PlanTransit1")).toBe("PlanTransit");
    expect(familyOf("Dock")).toBe("Dock");
  });
});

describe("stateDiagram", () => {
  it("draws every phase pending before a mission", () => {
    const diagram = stateDiagram(null);
    expect(diagram.phases.map((b) => b.family)).toEqual(["Ready", "Undock", "Transit", "Reorient", "Dock", "Finished"]);
    expect(diagram.phases.every((b) => b.status === "pending")).toBe(true);
  });

  it("lights the active phase and planning state, marks the visited ones done", () => {
    const diagram = stateDiagram({
      kind: "crossing",
      active_states: ["Transit2", "PlanTransit2"],
      history: history("Ready", "Undock", "Transit1", "Reorient", "PlanTransit1"),
    });
    const status = Object.fromEntries(diagram.phases.map((b) => [b.family, b.status]));
    expect(status).toEqual({ Ready: "done", Undock: "done", Transit: "active", Reorient: "done", Dock: "pending", Finished: "pending" });
    expect(diagram.phases[2].label).toBe("Transit2");
    expect(diagram.planning[0]).toEqual({ family: "PlanTransit", label: "PlanTransit2", status: "active" });
  });

  it("shows safe mode outside the crossing", () => {
    const diagram = stateDiagram({ kind: "crossing", active_states: ["SafeMode"], history: history("Ready", "Undock") });
    expect(diagram.outside.find((b) => b.family === "SafeMode")!.status).toBe("active");
    expect(diagram.phases.find((b) => b.family === "Undock")!.status).toBe("done");
  });

  it("draws another kind of mission from the states it reports, in the order met", () => {
    const diagram = stateDiagram({ kind: "waypoints", active_states: ["Transit2"], history: history("Ready", "Transit1", "Reorient") });
    expect(diagram.phases.map((b) => b.family)).toEqual(["Ready", "Transit", "Reorient", "Finished"]);
    expect(diagram.phases[1]).toEqual({ family: "Transit", label: "Transit2", status: "active" });
  });

  it("keeps a crossing's unknown states before Finished", () => {
    const diagram = stateDiagram({ kind: "crossing", active_states: ["Connect"], history: history("Ready", "Undock") });
    expect(diagram.phases.map((b) => b.family).slice(-2)).toEqual(["Connect", "Finished"]);
  });
});

describe("remainingS", () => {
  type Point = { t: number; north?: number; heading_deg?: number };
  const plan = (...samples: Point[]) => ({
    points: samples.map(({ t, north = 0, heading_deg = 0 }) => ({ t, north, east: 0, heading_deg, u: 0, v: 0, r_deg_s: 0 })),
    duration_s: samples[samples.length - 1].t - samples[0].t, energy_wh: 1, length_m: 1, solve_time_s: null, status: "exact",
  });

  it("is the time from now to a transit plan's last sample, never negative", () => {
    const transit = plan({ t: 100, north: 0 }, { t: 130, north: 30 }, { t: 160, north: 60 });
    expect(remainingS({ plan: transit }, 120)).toBe(40);
    expect(remainingS({ plan: transit }, 200)).toBe(0);
    expect(remainingS({ plan: null }, 120)).toBeNull();
  });

  it("ends a docking plan where it stays within 0.2 m and 2 deg of its last pose", () => {
    // A 120 s horizon: 10 m in 40 s, then 15 cm crept over the 80 s left.
    const docking = plan({ t: 0, north: 0 }, { t: 40, north: 9.85 }, { t: 60, north: 9.9 }, { t: 120, north: 10 });
    expect(remainingS({ plan: docking }, 10)).toBe(30);
    // Still turning at 40 s: arrived only once the heading is within 2 deg too (across 0/360 here).
    const turning = plan({ t: 0, heading_deg: 300 }, { t: 40, heading_deg: 355 }, { t: 60, heading_deg: 359 }, { t: 120, heading_deg: 0.5 });
    expect(remainingS({ plan: turning }, 10)).toBe(50);
  });

  it("is nothing left for a plan holding the vessel where it is", () => {
    expect(remainingS({ plan: plan({ t: 100 }, { t: 220 }) }, 110)).toBe(0);
  });
});

describe("legsSailed", () => {
  it("counts the legs left, not the one sailed now, nor planning states", () => {
    const now = { state: "Transit3", entered_t: 9, left_t: null };
    const mission = { state: "Transit3", history: [...history("Ready", "PlanTransit1", "Transit1", "PlanTransit2", "Transit2"), now] };
    expect(legsSailed(mission)).toBe(2);
    expect(legsSailed({ state: "Transit1", history: history("Ready", "PlanTransit1") })).toBe(0);
  });

  it("counts a leg left for NavLost and resumed once, and a turn on the spot as a leg", () => {
    const mission = { state: "Transit2", history: history("Ready", "Transit1", "NavLost", "Transit1", "Reorient1", "Transit2") };
    expect(legsSailed(mission)).toBe(2);
  });
});

describe("hasEnded", () => {
  it("is true in the states a mission ends in", () => {
    expect(["Finished", "Failed", "SafeMode"].map((state) => hasEnded({ state }))).toEqual([true, true, true]);
    expect(["Ready", "Transit2", "NavLost"].map((state) => hasEnded({ state }))).toEqual([false, false, false]);
  });
});
