import { describe, expect, it } from "vitest";
import { clockRestarted } from "../src/panels/events";

describe("clockRestarted", () => {
  it("takes a clock going back to near 0 as a new run, not the publishers' small disorder", () => {
    expect(clockRestarted(5246.1, 0.0)).toBe(true);
    expect(clockRestarted(100.3, 100.2)).toBe(false);
    expect(clockRestarted(100.0, 130.0)).toBe(false);
    expect(clockRestarted(null, 0.0)).toBe(false);
  });
});
