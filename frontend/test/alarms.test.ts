import { describe, expect, it } from "vitest";

import { type Alarm, AlarmBook, HISTORY_KEPT, stateText, unacknowledged } from "../src/alarms";

let next = 1;
function alarm(overrides: Partial<Alarm> = {}): Alarm {
  return {
    id: next++, vessel: "milliampere", key: "health/control", source: "health", severity: "alarm",
    state: "active_unacknowledged", text: "The DP node is silent: no heartbeat for 0.8 s.", revision: 1,
    raised_t: 10, raised_at: "2026-12-20T10:00:00Z", ...overrides,
  };
}

describe("AlarmBook", () => {
  it("lists the alarms not cleared by severity, the unacknowledged first, then the newest", () => {
    const book = new AlarmBook();
    const caution = alarm({ severity: "caution" });
    const acknowledged = alarm({ state: "active_acknowledged", revision: 2 });
    const warning = alarm({ severity: "warning", state: "rectified_unacknowledged" });
    const older = alarm();
    const newest = alarm();
    const cleared = alarm({ state: "cleared" });
    [caution, acknowledged, warning, older, newest, cleared].forEach((a) => book.apply(a));
    expect(book.live().map((a) => a.id)).toEqual([newest.id, older.id, acknowledged.id, warning.id, caution.id]);
    expect(book.history()[0].id).toBe(cleared.id);
  });

  it("keeps each alarm at its highest revision, whatever order the copies come in", () => {
    const book = new AlarmBook();
    const raised = alarm();
    const acknowledged = { ...raised, state: "active_acknowledged" as const, revision: 2, acknowledged_by: "anna" };
    expect(book.apply(acknowledged)).toBe(true);
    expect(book.apply(raised)).toBe(false); // an older answer that arrived late
    expect(book.apply(acknowledged)).toBe(false);
    expect(book.live()).toEqual([acknowledged]);
    expect(book.apply({ ...raised, state: "cleared", revision: 3 })).toBe(true);
    expect(book.live()).toEqual([]);
  });

  it("forgets the oldest cleared alarms beyond the history kept, never a live one", () => {
    const book = new AlarmBook();
    const live = alarm();
    book.apply(live);
    for (let k = 0; k < HISTORY_KEPT + 10; k++) book.apply(alarm({ state: "cleared" }));
    expect(book.history()).toHaveLength(HISTORY_KEPT);
    expect(book.live()).toEqual([live]);
  });
});

describe("alarm states", () => {
  it("are unacknowledged until acknowledged, active or rectified", () => {
    expect(unacknowledged(alarm())).toBe(true);
    expect(unacknowledged(alarm({ state: "rectified_unacknowledged" }))).toBe(true);
    expect(unacknowledged(alarm({ state: "active_acknowledged" }))).toBe(false);
    expect(unacknowledged(alarm({ state: "cleared" }))).toBe(false);
  });

  it("read as the operator says them, with who acknowledged", () => {
    expect(stateText(alarm({ state: "active_acknowledged", acknowledged_by: "anna" }))).toBe("active, acknowledged by anna");
    expect(stateText(alarm({ state: "rectified_unacknowledged" }))).toBe("condition gone, unacknowledged");
  });
});
