/**
 * The telemetry WebSocket, kept open: on a drop it reconnects with a growing delay (so a restarting
 * backend is not hammered), and it reports its status for the connection indicator. A close code
 * 4401 means the token is wrong: retrying cannot help, so it stops and says so.
 */

import type { Ping } from "./link";
import { type Handlers, dispatch } from "./messages";

export type LinkStatus =
  | { kind: "connecting" }
  | { kind: "live" }
  | { kind: "stale"; silentS: number }
  | { kind: "retrying"; inS: number; reason: string }
  | { kind: "refused"; reason: string };

export const CLOSE_UNAUTHORIZED = 4401;

const RETRY_MIN_S = 0.5;
const RETRY_MAX_S = 8;
/** Choice: state comes at 10 Hz, so 2 s without a message means the stream has stalled. */
const STALE_AFTER_S = 2;

/** The delay before reconnect attempt n (0-based): doubling from 0.5 s, at most 8 s. */
export function retryDelayS(attempt: number): number {
  return Math.min(RETRY_MAX_S, RETRY_MIN_S * 2 ** attempt);
}

export class TelemetrySocket {
  private socket: WebSocket | null = null;
  private attempt = 0;
  private lastMessageMs = 0;
  private live = false;
  private retryTimer: number | undefined;

  constructor(
    private readonly url: () => string,
    private readonly handlers: Handlers,
    private readonly onStatus: (status: LinkStatus) => void,
  ) {
    window.setInterval(() => this.checkStale(), 500);
  }

  open(): void {
    window.clearTimeout(this.retryTimer);
    this.onStatus({ kind: "connecting" });
    const socket = new WebSocket(this.url());
    this.socket = socket;
    socket.onmessage = (event) => {
      if (!this.live) {
        this.live = true;
        this.onStatus({ kind: "live" });
      }
      this.attempt = 0;
      this.lastMessageMs = performance.now();
      dispatch(JSON.parse(event.data as string), this.handlers);
    };
    socket.onclose = (event) => {
      if (socket !== this.socket) return; // an old socket, replaced by open()
      this.lastMessageMs = 0;
      this.live = false;
      if (event.code === CLOSE_UNAUTHORIZED) {
        this.onStatus({ kind: "refused", reason: event.reason || "The token was refused." });
        return;
      }
      const inS = retryDelayS(this.attempt++);
      this.onStatus({ kind: "retrying", inS, reason: event.reason || "connection lost" });
      this.retryTimer = window.setTimeout(() => this.open(), inS * 1000);
    };
  }

  /** Send on the open connection; false when there is none (the message is dropped). */
  send(message: Ping): boolean {
    if (this.socket?.readyState !== WebSocket.OPEN) return false;
    this.socket.send(JSON.stringify(message));
    return true;
  }

  private checkStale(): void {
    if (this.lastMessageMs === 0) return;
    const silentS = (performance.now() - this.lastMessageMs) / 1000;
    if (silentS > STALE_AFTER_S) {
      this.live = false;
      this.onStatus({ kind: "stale", silentS });
    }
  }
}
