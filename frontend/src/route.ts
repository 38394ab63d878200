/** The waypoints the operator is drawing, in NED; the map layer and the plan panel both watch it. */

import type { Ned } from "./geometry";

export class Route {
  private points: Ned[] = [];
  private sailed = 0;
  private readonly listeners: (() => void)[] = [];

  get waypoints(): readonly Ned[] {
    return this.points;
  }

  /** The index of the waypoint the vessel goes to next (the route's length when all are reached). */
  get next(): number {
    return Math.min(this.sailed, this.points.length);
  }

  /** How many waypoints, from the first, a mission sailing this route has reached (0: none sails it). */
  setReached(count: number): void {
    if (count === this.sailed) return;
    this.sailed = count;
    this.changed();
  }

  onChange(listener: () => void): void {
    this.listeners.push(listener);
  }

  add(point: Ned): void {
    this.points = [...this.points, point];
    this.changed();
  }

  move(index: number, point: Ned): void {
    this.points = this.points.map((p, i) => (i === index ? point : p));
    this.changed();
  }

  remove(index: number): void {
    this.points = this.points.filter((_, i) => i !== index);
    this.changed();
  }

  clear(): void {
    this.points = [];
    this.changed();
  }

  private changed(): void {
    for (const listener of this.listeners) listener();
  }
}
