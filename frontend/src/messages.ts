/**
 * Messages of the telemetry WebSocket (CONTRACT.md "WebSocket"): JSON `{"type", "t", ...}`.
 * Bodies are the REST schemas where one exists (state, mission, plan, traffic targets, convex set),
 * typed from the generated schema; `lidar` carries `points: [[north, east]...]` and `traffic` its
 * `targets`, as backend/services.py sends them. Unknown types are ignored, so the backend can add
 * types before the console knows them.
 */

import type { Schemas, VesselState } from "./api/client";

/** [north, east] in metres. */
export type NedPair = [number, number];

export type Trajectory = Schemas["TrajectoryPublic"];
export type Mission = Schemas["MissionPublic"];
/** A target vessel, as GET /sim/traffic gives it. */
export type TrafficVessel = Schemas["TargetPublic"];
/** The docking planner's convex permissible set, as POST /plans/docking gives it: A p <= b. */
export type ConvexSet = Schemas["ConvexSetPublic"];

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
  traffic: { t: number; targets: TrafficVessel[] };
  convex_set: ConvexSet & { t: number };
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
