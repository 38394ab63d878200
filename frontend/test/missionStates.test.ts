import { describe, expect, it } from "vitest";
import { familyOf, hasEnded, legsSailed, stateDiagram } from "../src/missionStates";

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

  it("lights a wait for traffic beside the phase it stops", () => {
    const diagram = stateDiagram({ kind: "crossing", active_states: ["WaitForTraffic", "Dock"], history: history("Ready", "Undock") });
    expect(diagram.outside.find((b) => b.family === "WaitForTraffic")!.status).toBe("active");
    expect(diagram.phases.find((b) => b.family === "Dock")!.status).toBe("active");
    expect(diagram.phases.map((b) => b.family)).not.toContain("WaitForTraffic");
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
