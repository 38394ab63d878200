/**
 * Link health: the round trip over the telemetry WebSocket (a `ping` the server answers with a
 * `pong` queued behind what this console has not yet read) and the age of the newest state, and
 * whether they are good enough to steer by hand. The limits are the backend's (GET /health
 * `link_limits`, backend/core/config.py), which refuses the same commands again.
 */

import type { Schemas } from "./api/client";

export type LinkLimits = Schemas["LinkLimits"];
export type Ping = Schemas["TelemetryClientMessage"];

/** Wall seconds; null: not measured yet. */
export interface LinkReading {
  rttS: number | null;
  telemetryAgeS: number | null;
}

/** Choice: past half a limit the header turns amber, a warning before manual control is refused. */
const WARN_FRACTION = 0.5;

export type LinkLevel = "good" | "warning" | "poor";

/**
 * Measures the link from this console's clock (performance.now(), ms). The round trip is the last
 * pong's, or, when a ping has waited longer than that, the wait: a stalled link shows as one at once.
 */
export class LinkMeter {
  private unanswered: number[] = [];
  private rttMs: number | null = null;
  private lastStateMs: number | null = null;

  /** The ping to send now; `sent` once it is on its way. */
  static ping(nowMs: number): Ping {
    return { type: "ping", client_t: nowMs };
  }

  sent(ping: Ping): void {
    this.unanswered.push(ping.client_t);
  }

  /** A pong came: pongs come in the order of their pings, so those sent up to it are answered. */
  pong(clientT: number, nowMs: number): void {
    if (!this.unanswered.includes(clientT)) return; // a ping of a connection since replaced
    this.unanswered = this.unanswered.filter((sent) => sent > clientT);
    this.rttMs = nowMs - clientT;
  }

  stateArrived(nowMs: number): void {
    this.lastStateMs = nowMs;
  }

  /** A new connection: nothing sent on the old one will be answered. */
  reset(): void {
    this.unanswered = [];
    this.rttMs = null;
  }

  reading(nowMs: number): LinkReading {
    const waitingMs = this.unanswered.length ? nowMs - this.unanswered[0] : null;
    const rttMs = waitingMs !== null && (this.rttMs === null || waitingMs > this.rttMs) ? waitingMs : this.rttMs;
    return {
      rttS: rttMs === null ? null : rttMs / 1000,
      telemetryAgeS: this.lastStateMs === null ? null : (nowMs - this.lastStateMs) / 1000,
    };
  }
}

/**
 * Why manual control is refused over this link, in one sentence; null when it is not. Without
 * limits (GET /health did not answer) the console cannot judge and leaves it to the backend.
 */
export function manualRefusal(link: LinkReading, limits: LinkLimits | null): string | null {
  if (limits === null) return null;
  if (link.rttS === null) return "Manual control refused: the round trip to the backend is not measured yet.";
  if (link.rttS > limits.max_rtt_s) {
    return `Manual control refused: the round trip is ${ms(link.rttS)}, over the ${ms(limits.max_rtt_s)} limit.`;
  }
  if (link.telemetryAgeS === null) return "Manual control refused: no telemetry has arrived yet.";
  if (link.telemetryAgeS > limits.max_telemetry_age_s) {
    return `Manual control refused: the newest telemetry is ${link.telemetryAgeS.toFixed(1)} s old, over the ${limits.max_telemetry_age_s} s limit.`;
  }
  return null;
}

/** The figures a manual command carries, for the backend to judge by the same limits. */
export function linkFields(link: LinkReading): { rtt_s?: number; telemetry_age_s?: number } {
  return {
    ...(link.rttS === null ? {} : { rtt_s: link.rttS }),
    ...(link.telemetryAgeS === null ? {} : { telemetry_age_s: link.telemetryAgeS }),
  };
}

export function linkLevel(link: LinkReading, limits: LinkLimits | null): LinkLevel {
  if (link.rttS === null || link.telemetryAgeS === null) return "warning";
  if (limits === null) return "good";
  const worst = Math.max(link.rttS / limits.max_rtt_s, link.telemetryAgeS / limits.max_telemetry_age_s);
  return worst > 1 ? "poor" : worst > WARN_FRACTION ? "warning" : "good";
}

/** The header's figures: "RTT 45 ms · 0.1 s". */
export function linkReadingText(link: LinkReading): string {
  const rtt = link.rttS === null ? "—" : ms(link.rttS);
  const age = link.telemetryAgeS === null ? "—" : `${link.telemetryAgeS.toFixed(1)} s`;
  return `RTT ${rtt} · ${age}`;
}

function ms(seconds: number): string {
  return `${Math.round(seconds * 1000)} ms`;
}
