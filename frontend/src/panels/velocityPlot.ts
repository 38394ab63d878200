/**
 * Surge u and sway v (m/s, left axis) and yaw rate r (deg/s, right axis) over the last minutes,
 * as the thesis's GUI plotted them (Ch. 3.1). Samples arrive at 10 Hz; the plot redraws at most
 * once per animation frame.
 */

import uPlot from "uplot";
import { PLOT_WINDOW_S } from "../config";
import type { VesselState } from "../api/client";

const atLeastHalf = (_: uPlot, min: number | null, max: number | null): uPlot.Range.MinMax => {
  const lo = Math.min(min ?? 0, -0.5);
  const hi = Math.max(max ?? 0, 0.5);
  const pad = 0.1 * (hi - lo);
  return [lo - pad, hi + pad];
};

export class VelocityPlot {
  private readonly plot: uPlot;
  private readonly columns: number[][] = [[], [], [], []];
  private frame = 0;

  constructor(element: HTMLElement) {
    const width = Math.max(element.clientWidth, 280);
    this.plot = new uPlot(
      {
        width,
        height: 150,
        legend: { live: false },
        cursor: { show: false },
        // At rest every value is 0: keep a span of at least ±0.5 (m/s, deg/s) so the axes still read.
        scales: { x: { time: false }, ms: { range: atLeastHalf }, degs: { range: atLeastHalf } },
        axes: [
          { label: "sim time (s)", size: 30, labelSize: 14 },
          { scale: "ms", label: "m/s", size: 44, labelSize: 14 },
          { scale: "degs", label: "deg/s", side: 1, size: 44, labelSize: 14, grid: { show: false } },
        ],
        series: [
          {},
          { label: "u (m/s)", scale: "ms", stroke: "#1f6fb2", width: 1.5, points: { show: false } },
          { label: "v (m/s)", scale: "ms", stroke: "#2a9d8f", width: 1.5, points: { show: false } },
          { label: "r (deg/s)", scale: "degs", stroke: "#d62828", width: 1.5, points: { show: false } },
        ],
      },
      this.columns as uPlot.AlignedData,
      element,
    );
    new ResizeObserver(() => this.plot.setSize({ width: Math.max(element.clientWidth, 280), height: 150 })).observe(element);
  }

  add(state: VesselState): void {
    const [t, u, v, r] = this.columns;
    // A reset or a new simulation starts the clock again: start the plot again with it.
    if (t.length > 0 && state.t < t[t.length - 1]) this.columns.forEach((c) => (c.length = 0));
    t.push(state.t);
    u.push(state.velocity.u);
    v.push(state.velocity.v);
    r.push(state.velocity.r_deg_s);
    const old = t.findIndex((x) => x >= state.t - PLOT_WINDOW_S);
    if (old > 0) this.columns.forEach((c) => c.splice(0, old));
    if (!this.frame) {
      this.frame = requestAnimationFrame(() => {
        this.frame = 0;
        this.plot.setData(this.columns as uPlot.AlignedData);
      });
    }
  }
}
