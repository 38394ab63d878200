/**
 * The simulator's controls (CONTRACT.md `/sim`): its clock and time scale, wind, traffic and the
 * reset of one vessel to a berth. Against a real vessel no simulator answers, and the backend says
 * so with a 503: `available()` is how the console tells the two apart.
 */

import { ApiError, type ApiClient, type Schemas, unwrap } from "./client";

export type Clock = Schemas["ClockPublic"];
export type Wind = Schemas["WindPublic"];
export type Target = Schemas["TargetPublic"];
export type TargetCreate = Schemas["TargetCreate"];

/** The status of GET /sim with no simulator behind the backend (backend/api/routes/sim.py). */
const NO_SIMULATOR = 503;

export class SimControls {
  constructor(private readonly api: ApiClient, readonly vessel: string) {}

  /** The clock, or null when no simulator answers: the vessel is real (or its simulator is down). */
  async available(): Promise<Clock | null> {
    try {
      return await unwrap(this.api.GET("/api/v1/sim"));
    } catch (error) {
      if (error instanceof ApiError && error.status === NO_SIMULATOR) return null;
      throw error;
    }
  }

  setTimeScale(scale: number | "max"): Promise<Clock> {
    return unwrap(this.api.PUT("/api/v1/sim/time-scale", { body: { scale } }));
  }

  wind(): Promise<Wind> {
    return unwrap(this.api.GET("/api/v1/sim/wind"));
  }

  setWind(wind: Wind): Promise<Wind> {
    return unwrap(this.api.PUT("/api/v1/sim/wind", { body: wind }));
  }

  traffic(): Promise<Target[]> {
    return unwrap(this.api.GET("/api/v1/sim/traffic"));
  }

  addTarget(target: TargetCreate): Promise<Target> {
    return unwrap(this.api.POST("/api/v1/sim/traffic", { body: target }));
  }

  async removeTarget(id: string): Promise<void> {
    await unwrap(this.api.DELETE("/api/v1/sim/traffic/{target_id}", { params: { path: { target_id: id } } }));
  }

  async resetToBerth(berth: string): Promise<void> {
    await unwrap(this.api.POST("/api/v1/sim/reset", { body: { vessel: this.vessel, berth } }));
  }
}
