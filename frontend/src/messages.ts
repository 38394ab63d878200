/**
 * Messages of the telemetry WebSocket (CONTRACT.md "WebSocket"): JSON `{"type", "t", ...}`.
 * `state` is the REST VesselState, typed from the generated schema. CONTRACT.md names the other
 * types without their fields; the shapes below are the console's reading of them, SI and NED as the
 * contract's units say, and each one is declared only here. Unknown types are ignored, so the
 * backend can add types before the console knows them.
 */

import type { Schemas, VesselState } from "./api/client";

/** [north, east] in metres. */
export type NedPair = [number, number];

export interface TrajectoryPoint {
  t: number;
  north: number;
  east: number;
  heading_deg: number;
}

export interface Trajectory {
  points: TrajectoryPoint[];
  duration_s: number;
  energy_wh: number;
  length_m: number;
}

export interface TrafficVessel {
  id: string;
  pose: { north: number; east: number; heading_deg: number };
  speed: number;
  course_deg: number;
  length_m: number;
}

export interface MissionMetrics {
  elapsed_s: number;
  distance_m: number;
  energy_wh: number;
  min_clearance_m?: number | null;
}

/** GET /missions/{id} (CONTRACT.md). */
export interface Mission {
  id: string;
  kind: string;
  state: string;
  active_states: string[];
  history: { state: string; entered_t: number; left_t: number | null }[];
  plan: Trajectory | null;
  metrics: MissionMetrics;
  error: string | null;
}

export interface EventMessage {
  t: number;
  level: Schemas["EventPublic"]["level"];
  source: string;
  message: string;
}

export interface MessageBodies {
  state: VesselState;
  plan: Trajectory;
  mission: Mission;
  lidar: { t: number; points: NedPair[] };
  traffic: { t: number; vessels: TrafficVessel[] };
  convex_set: { t: number; vertices: NedPair[] };
  event: EventMessage;
}

export type MessageType = keyof MessageBodies;
export type Handlers = { [K in MessageType]?: (message: MessageBodies[K]) => void };

const KNOWN: ReadonlySet<string> = new Set<MessageType>(["state", "plan", "mission", "lidar", "traffic", "convex_set", "event"]);

/** Hand a decoded message to the handler of its type; false when nothing handles it. */
export function dispatch(message: unknown, handlers: Handlers): boolean {
  if (!message || typeof message !== "object") return false;
  const type = (message as { type?: unknown }).type;
  if (typeof type !== "string" || !KNOWN.has(type)) return false;
  const handler = handlers[type as MessageType] as ((body: unknown) => void) | undefined;
  if (!handler) return false;
  handler(message);
  return true;
}
