import { describe, expect, it } from "vitest";
import { type Control, consoleId, describeControl } from "../src/control";

class MemoryStorage {
  private readonly items = new Map<string, string>();
  getItem(key: string): string | null {
    return this.items.get(key) ?? null;
  }
  setItem(key: string, value: string): void {
    this.items.set(key, value);
  }
}

const held = (client: string): Control => ({
  vessel: "milliampere",
  holder: { client, operator: "operator" },
  since: "2026-12-24T20:58:03+00:00",
  lease_s: 10,
  expires_in_s: 9.2,
});

describe("consoleId", () => {
  it("is made once per tab and kept", () => {
    const storage = new MemoryStorage() as unknown as Storage;
    const id = consoleId(storage, () => 0.25);
    expect(id).toBe("console-4000");
    expect(consoleId(storage, () => 0.75)).toBe(id);
  });
});

describe("describeControl", () => {
  it("says who holds control and since when", () => {
    expect(describeControl(held("console-b"), "console-a", "UTC")).toEqual({
      text: "console-b (operator) has control since 20:58:03", mine: false, held: true,
    });
    expect(describeControl(held("console-a"), "console-a", "UTC")).toEqual({
      text: "You have control since 20:58:03", mine: true, held: true,
    });
    expect(describeControl({ ...held("x"), holder: null, since: null }, "console-a").held).toBe(false);
  });
});
