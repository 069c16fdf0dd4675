// The coverage curves (uPlot): one series per episode, a cursor line at the
// current step and each episode's T90 / T95 / T99 marked.

import uPlot from "uplot";
import type { Replay } from "./data";

export const COLORS = ["#2563eb", "#dc2626", "#16a34a", "#9333ea"];

export class CoverageChart {
  readonly plot: uPlot;
  private step = 0;

  constructor(host: HTMLElement, replay: Replay, onSeek: (step: number) => void) {
    const longest = Math.max(...replay.episodes.map((e) => e.steps));
    // At most about 20000 points per curve (uPlot draws each): a long episode's
    // curve every k-th step, and its last.
    const stride = Math.max(1, Math.ceil(longest / 20000));
    const xs: number[] = [];
    for (let s = 0; s < longest; s += stride) xs.push(s);
    xs.push(longest);
    const total = replay.coverableCount || 1;
    const data: uPlot.AlignedData = [
      xs,
      ...replay.episodes.map((e) => xs.map((s) => (s <= e.steps ? (100 * e.covered[s]) / total : null))),
    ];
    const chart = this;
    const opts: uPlot.Options = {
      width: Math.max(300, host.clientWidth),
      height: 200,
      scales: { x: { time: false }, y: { range: [0, 100] } },
      axes: [{ label: "step" }, { label: "coverage of C [%]" }],
      legend: { live: false },
      cursor: { drag: { x: false, y: false } },
      series: [
        { label: "step" },
        ...replay.episodes.map((e, i) => ({ label: e.name, stroke: COLORS[i % COLORS.length], width: 2, points: { show: false } })),
      ],
      hooks: {
        draw: [(u: uPlot) => chart.drawMarks(u, replay)],
        ready: [(u: uPlot) => {
          u.over.addEventListener("click", () => {
            const idx = u.cursor.idx;
            if (idx !== null && idx !== undefined) onSeek(xs[idx]);
          });
        }],
      },
    };
    this.plot = new uPlot(opts, data, host);
  }

  /** Moves the cursor line (a positioned element: the curves are not redrawn). */
  setStep(step: number): void {
    this.step = step;
    this.placeCursor();
  }

  private cursor: HTMLDivElement | null = null;

  private placeCursor(): void {
    const u = this.plot;
    if (!this.cursor) {
      this.cursor = document.createElement("div");
      this.cursor.className = "step-cursor";
      this.cursor.style.cssText = "position:absolute;top:0;bottom:0;width:2px;background:#111;pointer-events:none";
      u.over.append(this.cursor);
    }
    this.cursor.style.left = `${Math.round(u.valToPos(this.step, "x")) - 1}px`;
  }

  resize(width: number): void {
    this.plot.setSize({ width: Math.max(300, width), height: 200 });
    this.placeCursor();
  }

  private drawMarks(u: uPlot, replay: Replay): void {
    const ctx = u.ctx;
    const { top, height } = u.bbox;
    const dpr = uPlot.pxRatio;
    ctx.save();
    ctx.font = `${10 * dpr}px sans-serif`;
    replay.episodes.forEach((e, i) => {
      for (const m of e.milestones) {
        const x = u.valToPos(m.step, "x", true);
        ctx.strokeStyle = COLORS[i % COLORS.length];
        ctx.globalAlpha = 0.6;
        ctx.setLineDash([4 * dpr, 3 * dpr]);
        ctx.lineWidth = dpr;
        ctx.beginPath();
        ctx.moveTo(x, top);
        ctx.lineTo(x, top + height);
        ctx.stroke();
        ctx.globalAlpha = 1;
        ctx.fillStyle = COLORS[i % COLORS.length];
        ctx.fillText(m.label, x + 2 * dpr, top + (12 + 11 * i) * dpr);
      }
    });
    ctx.restore();
  }
}
