// @vitest-environment happy-dom
import { readFileSync } from "node:fs";
import { URL as FileUrl } from "node:url";
import { beforeEach, describe, expect, it, vi } from "vitest";

import { type PointPicker, SimulatorPanel, type SimulatorPort } from "../src/panels/simulator";
import { readNumber, readTimeScale, readWind } from "../src/simInputs";

/** The console's own markup of the panel, as index.html has it (node's URL: the page's own is happy-dom's). */
const INDEX = readFileSync(new FileUrl("../index.html", import.meta.url), "utf8");

function fakeSim(): SimulatorPort {
  return {
    setTimeScale: vi.fn(async (scale) => ({ t: 0, time_scale: scale, running: true })),
    wind: vi.fn(async () => ({ speed: 0, from_deg: 0, gust_std: 0 })),
    setWind: vi.fn(async (wind) => wind),
    traffic: vi.fn(async () => []),
    addTarget: vi.fn(),
    removeTarget: vi.fn(),
    resetToBerth: vi.fn(),
  };
}

const picker: PointPicker = { pickPoint: vi.fn(async () => ({ north: 10, east: 20 })), cancelPick: vi.fn() };

describe("the simulator panel's fields", () => {
  let sim: SimulatorPort;
  const root = () => document.querySelector<HTMLElement>("#sim-panel")!;
  const input = (name: string) => root().querySelector<HTMLInputElement>(`input[name=${name}]`)!;
  const press = (action: string) => root().querySelector<HTMLButtonElement>(`button[data-action=${action}]`)!.click();
  const error = () => root().querySelector(".sim-error")!.textContent;

  beforeEach(() => {
    const panel = new DOMParser().parseFromString(INDEX, "text/html").querySelector("#sim-panel")!;
    document.body.replaceChildren(document.importNode(panel, true));
    sim = fakeSim();
    new SimulatorPanel(root(), sim, picker, [], true, (action) => void action());
  });

  it("refuses a wind speed beyond the simulator's range with a sentence, and sends nothing", () => {
    input("wind-speed").value = "55";
    input("wind-from").value = "270";
    input("wind-gust").value = "1";
    press("wind");
    expect(error()).toBe('Wind speed (m/s) must be a number from 0 to 40; "55" is not.');
    expect(sim.setWind).not.toHaveBeenCalled();
  });

  it("refuses an empty direction and negative gusts, naming the field", () => {
    input("wind-speed").value = "5";
    input("wind-from").value = "";
    press("wind");
    expect(error()).toBe("Wind direction (deg, from) must be a number; the field is empty.");
    input("wind-from").value = "90";
    input("wind-gust").value = "-2";
    press("wind");
    expect(error()).toBe('Gusts (m/s, standard deviation) must be a number from 0 to 20; "-2" is not.');
    expect(sim.setWind).not.toHaveBeenCalled();
  });

  it("sends good wind and clears the refusal", () => {
    input("wind-speed").value = "55";
    press("wind");
    input("wind-speed").value = "6.5";
    input("wind-from").value = "225";
    input("wind-gust").value = "1.5";
    press("wind");
    expect(error()).toBe("");
    expect(sim.setWind).toHaveBeenCalledWith({ speed: 6.5, from_deg: 225, gust_std: 1.5 });
  });

  it("refuses a time scale out of range, and takes max", () => {
    input("time-scale").value = "0";
    press("time-scale");
    expect(error()).toBe('Time scale must be a number from 0.01 to 1000, or "max"; "0" is not.');
    expect(sim.setTimeScale).not.toHaveBeenCalled();
    input("time-scale").value = "max";
    press("time-scale");
    expect(sim.setTimeScale).toHaveBeenCalledWith("max");
  });

  it("refuses a target too fast before asking for a point on the map", () => {
    input("target-speed").value = "31";
    press("place-target");
    expect(error()).toBe('Target speed (m/s) must be a number from 0 to 30; "31" is not.');
    expect(picker.pickPoint).not.toHaveBeenCalled();
    expect(sim.addTarget).not.toHaveBeenCalled();
  });
});

describe("readNumber and friends", () => {
  it("take numbers with spaces and refuse words", () => {
    expect(readNumber(" 2.5 ", "x")).toBe(2.5);
    expect(() => readNumber("abc", "Speed", [0, 1])).toThrow('Speed must be a number from 0 to 1; "abc" is not.');
    expect(readTimeScale("MAX")).toBe("max");
    expect(readWind({ speed: "0", fromDeg: "-45", gustStd: "0" })).toEqual({ speed: 0, from_deg: -45, gust_std: 0 });
  });
});
