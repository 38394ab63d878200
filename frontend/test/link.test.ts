import { describe, expect, it } from "vitest";
import { LinkMeter, linkFields, linkLevel, linkReadingText, manualRefusal } from "../src/link";

const LIMITS = { max_rtt_s: 0.5, max_telemetry_age_s: 1.0 };

/** A meter that has had a pong `rttMs` after a ping at 1000 ms, and a state at `stateMs`. */
function measured(rttMs: number, stateMs: number): LinkMeter {
  const meter = new LinkMeter();
  meter.sent(LinkMeter.ping(1000));
  meter.pong(1000, 1000 + rttMs);
  meter.stateArrived(stateMs);
  return meter;
}

describe("LinkMeter", () => {
  it("measures the round trip from ping to pong and the age from the last state", () => {
    expect(measured(45, 1020).reading(1100)).toEqual({ rttS: 0.045, telemetryAgeS: 0.08 });
  });

  it("counts a ping left unanswered as a round trip at least that long", () => {
    const meter = measured(45, 1020);
    meter.sent(LinkMeter.ping(2000));
    expect(meter.reading(2030).rttS).toBeCloseTo(0.045); // not yet longer than the last
    expect(meter.reading(2700).rttS).toBeCloseTo(0.7);
    meter.pong(2000, 2750);
    expect(meter.reading(3000).rttS).toBeCloseTo(0.75);
  });

  it("ignores a pong it did not ping for, and forgets pings on reconnecting", () => {
    const meter = measured(45, 1020);
    meter.pong(5, 1200);
    expect(meter.reading(1200).rttS).toBeCloseTo(0.045);
    meter.sent(LinkMeter.ping(2000));
    meter.reset();
    expect(meter.reading(9000)).toEqual({ rttS: null, telemetryAgeS: 7.98 });
  });
});

describe("manualRefusal", () => {
  it("takes a link within both limits, the limits themselves included", () => {
    expect(manualRefusal({ rttS: 0.5, telemetryAgeS: 1.0 }, LIMITS)).toBeNull();
  });

  it("refuses a long round trip or old telemetry, saying which and by how much", () => {
    expect(manualRefusal({ rttS: 0.8, telemetryAgeS: 0.1 }, LIMITS))
      .toBe("Manual control refused: the round trip is 800 ms, over the 500 ms limit.");
    expect(manualRefusal({ rttS: 0.05, telemetryAgeS: 1.43 }, LIMITS))
      .toBe("Manual control refused: the newest telemetry is 1.4 s old, over the 1 s limit.");
  });

  it("refuses a link not yet measured", () => {
    expect(manualRefusal({ rttS: null, telemetryAgeS: 0.1 }, LIMITS))
      .toBe("Manual control refused: the round trip to the backend is not measured yet.");
    expect(manualRefusal({ rttS: 0.05, telemetryAgeS: null }, LIMITS))
      .toBe("Manual control refused: no telemetry has arrived yet.");
  });

  it("leaves the judgement to the backend when the limits are unknown", () => {
    expect(manualRefusal({ rttS: 9, telemetryAgeS: 9 }, null)).toBeNull();
  });
});

describe("the link's figures", () => {
  it("go with a manual command only once measured", () => {
    expect(linkFields({ rttS: 0.045, telemetryAgeS: 0.1 })).toEqual({ rtt_s: 0.045, telemetry_age_s: 0.1 });
    expect(linkFields({ rttS: null, telemetryAgeS: 0.1 })).toEqual({ telemetry_age_s: 0.1 });
  });

  it("show in the header, amber past half a limit and red past it", () => {
    expect(linkReadingText({ rttS: 0.045, telemetryAgeS: 0.08 })).toBe("RTT 45 ms · 0.1 s");
    expect(linkReadingText({ rttS: null, telemetryAgeS: null })).toBe("RTT — · —");
    expect(linkLevel({ rttS: 0.045, telemetryAgeS: 0.08 }, LIMITS)).toBe("good");
    expect(linkLevel({ rttS: 0.3, telemetryAgeS: 0.08 }, LIMITS)).toBe("warning");
    expect(linkLevel({ rttS: 0.045, telemetryAgeS: 1.2 }, LIMITS)).toBe("poor");
    expect(linkLevel({ rttS: null, telemetryAgeS: 0.1 }, LIMITS)).toBe("warning");
  });
});
