/**
 * Messages of the telemetry WebSocket (CONTRACT.md "WebSocket"): JSON `{"type", "t", ...}`, each a
 * `TelemetryMessage` of the backend's OpenAPI document (backend/api/messages.py), so these types are
 * generated as the REST client's are. Unknown types are ignored, so the backend can add types before
 * the console knows them.
 */

import type { Schemas } from "./api/client";

/** [north, east] in metres. */
export type NedPair = [number, number];

export type TelemetryMessage = Schemas["TelemetryMessage"];
export type MessageType = Exclude<TelemetryMessage["type"], "error">;
/** The message of one type, `type` included. */
export type MessageOf<K extends MessageType> = Extract<TelemetryMessage, { type: K }>;

export type Trajectory = Schemas["TrajectoryPublic"];
export type Mission = Schemas["MissionPublic"];
/** A target vessel, as GET /sim/traffic gives it. */
export type TrafficVessel = Schemas["TargetPublic"];
/** Another vessel as the ferry tracks it from AIS, as GET /traffic/tracks gives it. */
export type Track = Schemas["TrackPublic"];
/** The docking planner's convex permissible set, as POST /plans/docking gives it: A p <= b. */
export type ConvexSet = Schemas["ConvexSetPublic"];
/** One target as the vessel's collision avoidance reads it (bus/messages.py TargetSituation). */
export type TargetSituation = Schemas["TargetSituation"];
/** Paper D's COLREGs states of a target, as the collision avoidance names them. */
export type SituationName = TargetSituation["situation"];
/** An event as the WebSocket sends it or GET /events gives it: both carry its wall time `at`. */
export type EventMessage = Pick<Schemas["EventPublic"], "t" | "at" | "level" | "source" | "message">;

export type Handlers = { [K in MessageType]?: (message: MessageOf<K>) => void };

/** Every type the console takes: a type added to the schema fails the build here until it is listed. */
const KNOWN: Record<MessageType, true> = {
  state: true, plan: true, mission: true, lidar: true, obstacles: true, traffic: true, convex_set: true,
  event: true, situations: true, health: true, tracks: true, alarm: true, pong: true,
};

/** Hand a decoded message to the handler of its type; false when nothing handles it. */
export function dispatch(message: unknown, handlers: Handlers): boolean {
  if (!message || typeof message !== "object") return false;
  const type = (message as { type?: unknown }).type;
  if (typeof type !== "string" || !Object.hasOwn(KNOWN, type)) return false;
  const handler = handlers[type as MessageType] as ((body: unknown) => void) | undefined;
  if (!handler) return false;
  handler(message);
  return true;
}
