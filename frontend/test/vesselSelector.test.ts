import { describe, expect, it } from "vitest";

import { addressFor, chooseVessel } from "../src/panels/vesselSelector";

describe("chooseVessel", () => {
  it("takes the vessel the address names when the backend knows it", () => {
    expect(chooseVessel(["a", "b"], "http://host/?vessel=b")).toBe("b");
  });

  it("falls back to the first known vessel for none or an unknown one", () => {
    expect(chooseVessel(["a", "b"], "http://host/")).toBe("a");
    expect(chooseVessel(["a", "b"], "http://host/?vessel=zz")).toBe("a");
  });

  it("makes the address of another vessel, keeping the rest", () => {
    expect(addressFor("b", "http://host/?vessel=a&x=1#m")).toBe("http://host/?vessel=b&x=1#m");
  });
});
