/**
 * What the operator can ask of one vessel, as calls of the typed client: start, resume and abort missions,
 * preview a transit plan, enter safe mode, steer by hand, re-arm, read and acknowledge alarms, and
 * read and take command authority.
 * Each refusal surfaces as an ApiError carrying the backend's sentence.
 */

import { type ApiClient, type Schemas, unwrap } from "./client";
import type { Alarm } from "../alarms";
import type { Control } from "../control";
import type { ManualCommand } from "../manual";
import type { Mission, Trajectory } from "../messages";
import type { MissionReplay } from "../replay";

type Pose = Schemas["Pose"];

export class VesselCommands {
  /** `mapId` null: the harbour map could not be read, so nothing can be planned on it. */
  constructor(private readonly api: ApiClient, readonly vessel: string, private readonly mapId: string | null) {}

  /** Create a mission and start it; resolves to its id. */
  async startMission(mission: { kind: "waypoints"; waypoints: Pose[] } | { kind: "crossing"; to_berth: string }): Promise<string> {
    const created = await unwrap(this.api.POST("/api/v1/missions", { body: { vessel: this.vessel, ...mission } }));
    await unwrap(this.api.POST("/api/v1/missions/{mission_id}/start", { params: { path: { mission_id: created.id } } }));
    return created.id;
  }

  /** End a Hold: the backend refuses, with its sentence, while a fault still holds it. */
  async resume(missionId: string): Promise<void> {
    await unwrap(this.api.POST("/api/v1/missions/{mission_id}/resume", { params: { path: { mission_id: missionId } } }));
  }

  /** The vessel's missions, newest first (the ended ones from earlier runs of the backend too). */
  async missions(): Promise<Mission[]> {
    const { data } = await unwrap(this.api.GET("/api/v1/missions"));
    return data.filter((m) => m.vessel === this.vessel);
  }

  async replay(missionId: string): Promise<MissionReplay> {
    return unwrap(this.api.GET("/api/v1/missions/{mission_id}/replay", { params: { path: { mission_id: missionId } } }));
  }

  async abort(missionId: string): Promise<void> {
    await unwrap(this.api.POST("/api/v1/missions/{mission_id}/abort", { params: { path: { mission_id: missionId } } }));
  }

  mission(missionId: string): Promise<Mission> {
    return unwrap(this.api.GET("/api/v1/missions/{mission_id}", { params: { path: { mission_id: missionId } } }));
  }

  async previewTransit(start: Pose, goal: Pose): Promise<Trajectory> {
    if (this.mapId === null) throw new Error("A transit is planned on the harbour map, which did not load.");
    return unwrap(this.api.POST("/api/v1/plans/transit", { body: { map: this.mapId, start, goal } }));
  }

  async enterSafeMode(reason: string): Promise<void> {
    await unwrap(this.api.POST("/api/v1/vessels/{vessel_id}/safe-mode", { params: { path: { vessel_id: this.vessel } }, body: { reason } }));
  }

  async manual(command: ManualCommand): Promise<void> {
    await unwrap(this.api.POST("/api/v1/vessels/{vessel_id}/manual", { params: { path: { vessel_id: this.vessel } }, body: command }));
  }

  /** The vessel's newest alarms, in every state. */
  alarms(): Promise<Alarm[]> {
    return unwrap(this.api.GET("/api/v1/alarms", { params: { query: { vessel: this.vessel } } }));
  }

  acknowledgeAlarm(alarmId: number): Promise<Alarm> {
    return unwrap(this.api.POST("/api/v1/alarms/{alarm_id}/acknowledge", { params: { path: { alarm_id: alarmId } } }));
  }

  control(): Promise<Control> {
    return unwrap(this.api.GET("/api/v1/vessels/{vessel_id}/control", { params: { path: { vessel_id: this.vessel } } }));
  }

  /** Take or renew control as console `client`; `force` takes it from another console. */
  takeControl(client: string, force: boolean): Promise<Control> {
    return unwrap(this.api.POST("/api/v1/vessels/{vessel_id}/control", { params: { path: { vessel_id: this.vessel } }, body: { client, force } }));
  }

  /** Give control back; sent even as the page closes (keepalive), so the vessel is free at once. */
  async releaseControl(): Promise<void> {
    await unwrap(this.api.DELETE("/api/v1/vessels/{vessel_id}/control", { params: { path: { vessel_id: this.vessel } }, keepalive: true }));
  }

  async rearm(): Promise<void> {
    await unwrap(this.api.POST("/api/v1/vessels/{vessel_id}/rearm", { params: { path: { vessel_id: this.vessel } } }));
  }
}
