// One episode's map: the layers drawn cell by cell into an offscreen canvas at
// one pixel per cell (updated incrementally as the step changes), shown
// zoomed and panned, with the overlays (trail, frontier, candidates, paths,
// agent) drawn on top in screen space; and the decision's candidate table.

import type { Candidate, Decision, Episode, Replay } from "./data";

export interface Layers {
  truth: boolean; belief: boolean; explored: boolean; coverable: boolean;
  frontier: boolean; candidates: boolean; trail: boolean;
}

type Rgb = [number, number, number];
const UNKNOWN: Rgb = [150, 150, 150];
const FREE: Rgb = [246, 243, 236];
const OCCUPIED: Rgb = [34, 34, 34];
const TRUTH_FREE: Rgb = [196, 196, 196];
const TRUTH_OCCUPIED: Rgb = [92, 92, 92];
const EXPLORED_TINT: Rgb = [59, 130, 246];
const COVERABLE_TINT: Rgb = [245, 158, 11];

function mix(a: Rgb, b: Rgb, t: number): Rgb {
  return [a[0] + (b[0] - a[0]) * t, a[1] + (b[1] - a[1]) * t, a[2] + (b[2] - a[2]) * t];
}

export class Pane {
  readonly root: HTMLElement;
  readonly canvas: HTMLCanvasElement;
  readonly coverageLabel: HTMLElement;
  readonly table: HTMLTableElement;
  private readonly info: HTMLElement;
  private readonly off: HTMLCanvasElement;
  private readonly image: ImageData;
  private readonly pixels: Uint32Array;
  private readonly explored: Uint8Array;
  private readonly visited: Uint8Array;
  /** Long episodes draw the path so far as cells of the image, not as a line of every step. */
  private readonly pixelTrail: boolean;
  private lut = new Uint32Array(32);
  private shown = 0;          // the step the offscreen image shows
  step = 0;
  hovered = -1;               // candidate under the pointer (table row or map)
  selected = -1;              // candidate clicked
  zoom = 1;
  panX = 0;
  panY = 0;
  private decisionShown = -2;

  /** Called after the user pans or zooms this pane (compare mode keeps the panes in step). */
  onView: (pane: Pane) => void = () => {};

  constructor(readonly replay: Replay, readonly episode: Episode, readonly index: number,
              private layers: Layers, private readonly onPick: (pane: Pane, k: number) => void) {
    this.root = document.createElement("section");
    this.root.className = "pane";
    this.root.dataset.pane = String(index);
    const title = document.createElement("h2");
    title.textContent = episode.name;
    this.coverageLabel = document.createElement("div");
    this.coverageLabel.className = "coverage";
    this.coverageLabel.id = `coverage-${index}`;
    this.canvas = document.createElement("canvas");
    this.canvas.className = "map";
    this.info = document.createElement("div");
    this.info.className = "decision-info";
    this.table = document.createElement("table");
    this.table.className = "candidates";
    this.table.id = `candidates-${index}`;
    const tableBox = document.createElement("div");
    tableBox.className = "table-box";
    tableBox.append(this.table);
    const side = document.createElement("div");
    side.className = "side";
    side.append(this.info, tableBox);
    const body = document.createElement("div");
    body.className = "pane-body";
    body.append(this.canvas, side);
    this.root.append(title, this.coverageLabel, body);

    const { width, height } = replay;
    this.off = document.createElement("canvas");
    this.off.width = width;
    this.off.height = height;
    const ctx = this.off.getContext("2d")!;
    this.image = ctx.createImageData(width, height);
    this.pixels = new Uint32Array(this.image.data.buffer);
    this.explored = new Uint8Array(width * height);
    this.visited = new Uint8Array(width * height);
    this.pixelTrail = episode.steps > 20000;
    // Step 0 shows the first scan and the start cell.
    for (let k = 0; k < episode.offsets[0]; k++) this.explored[episode.order[k]] = 1;
    for (let k = 0; k < episode.visitOffsets[0]; k++) this.visited[episode.visits[k]] = 1;
    this.bindPointer();
  }

  setLayers(layers: Layers): void {
    this.layers = layers;
    this.rebuildLut();
    this.repaintAll();
    this.off.getContext("2d")!.putImageData(this.image, 0, 0);
    this.draw();
  }

  private rebuildLut(): void {
    const L = this.layers;
    for (let key = 0; key < 32; key++) {
      const state = key >> 3;   // 0 unknown, 1 free, 2 occupied (truth)
      const known = (key >> 2) & 1;
      const inC = (key >> 1) & 1;
      const visited = key & 1;
      let c: Rgb = UNKNOWN;
      if (L.belief && known) c = state === 2 ? OCCUPIED : FREE;
      else if (L.truth) c = state === 2 ? (L.belief ? TRUTH_OCCUPIED : OCCUPIED)
                                        : state === 1 ? (L.belief ? TRUTH_FREE : FREE) : UNKNOWN;
      if (L.explored && known) c = mix(c, EXPLORED_TINT, 0.35);
      if (L.coverable && inC) c = mix(c, COVERABLE_TINT, 0.3);
      if (L.trail && this.pixelTrail && visited) c = mix(c, [220, 38, 38], 0.45);
      this.lut[key] = (255 << 24) | (Math.round(c[2]) << 16) | (Math.round(c[1]) << 8) | Math.round(c[0]);
    }
  }

  private repaintAll(): void {
    const { truth, coverable } = this.replay;
    const px = this.pixels;
    const ex = this.explored;
    const lut = this.lut;
    const vis = this.visited;
    for (let i = 0; i < px.length; i++) px[i] = lut[(truth[i] << 3) | (ex[i] << 2) | (coverable[i] << 1) | vis[i]];
  }

  // The rectangle of cells repainted since the last upload to the offscreen canvas.
  private dirty = { x0: Infinity, y0: Infinity, x1: -1, y1: -1 };

  private paintCell(i: number): void {
    const w = this.replay.width;
    const x = i % w;
    const y = (i - x) / w;
    const d = this.dirty;
    if (x < d.x0) d.x0 = x;
    if (x > d.x1) d.x1 = x;
    if (y < d.y0) d.y0 = y;
    if (y > d.y1) d.y1 = y;
    this.pixels[i] = this.lut[(this.replay.truth[i] << 3) | (this.explored[i] << 2) | (this.replay.coverable[i] << 1) | this.visited[i]];
  }

  /** Brings the explored mask from the shown step to `step`, touching only the cells that change. */
  private advance(step: number): void {
    const e = this.episode;
    const s = Math.min(step, e.steps);
    if (this.lut[0] === 0) {
      this.rebuildLut();
      this.repaintAll();
      this.off.getContext("2d")!.putImageData(this.image, 0, 0);
    }
    if (s > this.shown) {
      for (let k = e.offsets[this.shown]; k < e.offsets[s]; k++) { this.explored[e.order[k]] = 1; this.paintCell(e.order[k]); }
    } else if (s < this.shown) {
      for (let k = e.offsets[s]; k < e.offsets[this.shown]; k++) { this.explored[e.order[k]] = 0; this.paintCell(e.order[k]); }
    }
    if (s > this.shown) {
      for (let k = e.visitOffsets[this.shown]; k < e.visitOffsets[s]; k++) { this.visited[e.visits[k]] = 1; this.paintCell(e.visits[k]); }
    } else if (s < this.shown) {
      for (let k = e.visitOffsets[s]; k < e.visitOffsets[this.shown]; k++) { this.visited[e.visits[k]] = 0; this.paintCell(e.visits[k]); }
    }
    this.shown = s;
    const d = this.dirty;
    if (d.x1 >= d.x0) {
      this.off.getContext("2d")!.putImageData(this.image, 0, 0, d.x0, d.y0, d.x1 - d.x0 + 1, d.y1 - d.y0 + 1);
      this.dirty = { x0: Infinity, y0: Infinity, x1: -1, y1: -1 };
    }
  }

  /** Explored cells in the image now (the test compares it with trajectory.csv). */
  exploredShown(): number {
    let n = 0;
    for (let i = 0; i < this.explored.length; i++) n += this.explored[i];
    return n;
  }

  /** The step actually shown (an episode shorter than the timeline stays at its end). */
  get localStep(): number { return Math.min(this.step, this.episode.steps); }

  get decisionIndex(): number { return this.episode.decisionAt[this.localStep]; }

  get decision(): Decision | null {
    const k = this.decisionIndex;
    return k < 0 ? null : this.episode.decisions.get(k);
  }

  setStep(step: number): void {
    this.step = step;
    if (this.decisionIndex !== this.decisionShown) {
      this.hovered = -1;
      this.selected = -1;
    }
    this.advance(step);
    this.updateLabels();
    this.draw();
  }

  private updateLabels(): void {
    const s = this.localStep;
    const covered = this.episode.covered[s];
    const total = this.replay.coverableCount;
    const pct = total === 0 ? 100 : (100 * covered) / total;
    this.coverageLabel.dataset.covered = String(covered);
    this.coverageLabel.dataset.step = String(s);
    this.coverageLabel.textContent =
      `step ${s} / ${this.episode.steps} · coverage ${pct.toFixed(2)} % (${covered} / ${total} cells of C)`;
    const k = this.decisionIndex;
    if (k !== this.decisionShown) {
      this.decisionShown = k;
      this.fillTable();
    }
  }

  private fillTable(): void {
    const d = this.decision;
    const e = this.episode;
    const extra = e.meaning === "rollout_cost" ? "rollout cost" : e.meaning === "cost_to_go" ? "cost-to-go" : "";
    if (!d) {
      this.info.textContent = "before the first decision";
      this.table.replaceChildren();
      return;
    }
    this.info.textContent =
      `decision ${this.decisionIndex + 1} / ${e.decisions.count} at step ${d.step} · ` +
      `${d.frontier.length} frontier cells, ${d.sampled.length / 2} sampled, ${d.candidates.length} reachable` +
      (d.fallback ? " · fallback" : "") + (d.exhaustive ? " · exhaustive" : "");
    const head = document.createElement("tr");
    for (const h of ["rank", "point", "H1", "H2", "H3", "H4", "path", "score", ...(extra ? [extra] : [])]) {
      const th = document.createElement("th");
      th.textContent = h;
      head.append(th);
    }
    const rows: HTMLTableRowElement[] = [head];
    const order = d.candidates.map((_, i) => i).sort((a, b) => d.candidates[a].rank - d.candidates[b].rank);
    for (const i of order) {
      const c = d.candidates[i];
      const tr = document.createElement("tr");
      tr.dataset.candidate = String(i);
      if (i === d.chosen) tr.classList.add("chosen");
      const cells = [String(c.rank), `${c.x},${c.y}`, fmt(c.h1), fmt(c.h2), fmt(c.h3), fmt(c.h4),
        String(c.path.length / 2), fmt(c.score)];
      if (extra) cells.push(fmt(e.meaning === "rollout_cost" ? -c.score : -c.h3));
      for (const text of cells) {
        const td = document.createElement("td");
        td.textContent = text;
        tr.append(td);
      }
      tr.addEventListener("mouseenter", () => { this.hovered = i; this.draw(); });
      tr.addEventListener("mouseleave", () => { this.hovered = -1; this.draw(); });
      tr.addEventListener("click", () => this.onPick(this, i));
      rows.push(tr);
    }
    this.table.replaceChildren(...rows);
  }

  select(k: number): void {
    this.selected = k;
    for (const tr of Array.from(this.table.querySelectorAll("tr[data-candidate]")) as HTMLElement[]) {
      tr.classList.toggle("selected", Number(tr.dataset.candidate) === k);
    }
    this.draw();
  }

  /** The path drawn as highlighted: the hovered candidate's, else the selected one's. */
  highlighted(): Candidate | null {
    const d = this.decision;
    const k = this.hovered >= 0 ? this.hovered : this.selected;
    return d && k >= 0 && k < d.candidates.length ? d.candidates[k] : null;
  }

  private cellSize(): number {
    const { width, height } = this.replay;
    const fit = Math.min(this.canvas.width / width, this.canvas.height / height);
    return fit * this.zoom;
  }

  /** Screen position of a cell's centre. */
  private toScreen(x: number, y: number): [number, number] {
    const c = this.cellSize();
    return [this.panX + (x + 0.5) * c, this.panY + (y + 0.5) * c];
  }

  resize(cssWidth: number, cssHeight: number): void {
    const dpr = window.devicePixelRatio || 1;
    this.canvas.style.width = `${cssWidth}px`;
    this.canvas.style.height = `${cssHeight}px`;
    this.canvas.width = Math.round(cssWidth * dpr);
    this.canvas.height = Math.round(cssHeight * dpr);
    this.fit();
  }

  /** Shows the same part of the map as `other`. */
  follow(other: Pane): void {
    this.zoom = other.zoom;
    this.panX = other.panX;
    this.panY = other.panY;
    this.draw();
  }

  fit(): void {
    this.zoom = 1;
    const c = this.cellSize();
    this.panX = (this.canvas.width - c * this.replay.width) / 2;
    this.panY = (this.canvas.height - c * this.replay.height) / 2;
    this.draw();
  }

  draw(): void {
    const ctx = this.canvas.getContext("2d")!;
    const c = this.cellSize();
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.fillStyle = "#2a2a2a";
    ctx.fillRect(0, 0, this.canvas.width, this.canvas.height);
    ctx.imageSmoothingEnabled = false;
    ctx.drawImage(this.off, this.panX, this.panY, c * this.replay.width, c * this.replay.height);
    const e = this.episode;
    const s = this.localStep;
    const L = this.layers;
    const d = this.decision;
    const lw = Math.max(1.5, Math.min(c * 0.35, 4));
    if (L.trail && s > 0 && !this.pixelTrail) {
      ctx.strokeStyle = "rgba(220, 38, 38, 0.8)";
      ctx.lineWidth = lw;
      ctx.lineJoin = "round";
      ctx.beginPath();
      ctx.moveTo(...this.toScreen(e.xs[0], e.ys[0]));
      for (let k = 1; k <= s; k++) ctx.lineTo(...this.toScreen(e.xs[k], e.ys[k]));
      ctx.stroke();
    }
    if (d && L.frontier) {
      ctx.fillStyle = "rgba(16, 185, 129, 0.85)";
      const w = this.replay.width;
      const size = Math.max(c, 1.5);
      for (const i of d.frontier) {
        const [x, y] = this.toScreen(i % w, Math.floor(i / w));
        ctx.fillRect(x - size / 2, y - size / 2, size, size);
      }
    }
    if (d && L.candidates) {
      const chosen = d.chosen >= 0 ? d.candidates[d.chosen] : null;
      if (chosen) this.strokePath(ctx, d, chosen, "rgba(147, 51, 234, 0.9)", lw);
      const r = Math.max(3, Math.min(c * 0.8, 8));
      ctx.lineWidth = 1.5;
      for (let k = 0; k < d.sampled.length; k += 2) {
        const [x, y] = this.toScreen(d.sampled[k], d.sampled[k + 1]);
        ctx.strokeStyle = "#0f172a";
        ctx.beginPath();
        ctx.arc(x, y, r * 0.7, 0, 2 * Math.PI);
        ctx.stroke();
      }
      d.candidates.forEach((cand, k) => {
        const [x, y] = this.toScreen(cand.x, cand.y);
        ctx.fillStyle = k === d.chosen ? "#9333ea" : "#f59e0b";
        ctx.beginPath();
        ctx.arc(x, y, k === d.chosen ? r * 1.2 : r * 0.8, 0, 2 * Math.PI);
        ctx.fill();
      });
    }
    const hl = this.highlighted();
    if (d && hl) {
      this.strokePath(ctx, d, hl, "rgba(234, 88, 12, 1)", lw * 1.4);
      const [x, y] = this.toScreen(hl.x, hl.y);
      ctx.strokeStyle = "#ea580c";
      ctx.lineWidth = 2.5;
      ctx.beginPath();
      ctx.arc(x, y, Math.max(6, c), 0, 2 * Math.PI);
      ctx.stroke();
    }
    const [ax, ay] = this.toScreen(e.xs[s], e.ys[s]);
    ctx.fillStyle = "#dc2626";
    ctx.strokeStyle = "#fff";
    ctx.lineWidth = 2;
    ctx.beginPath();
    ctx.arc(ax, ay, Math.max(4, Math.min(c * 0.9, 10)), 0, 2 * Math.PI);
    ctx.fill();
    ctx.stroke();
  }

  private strokePath(ctx: CanvasRenderingContext2D, d: Decision, c: Candidate, color: string, width: number): void {
    ctx.strokeStyle = color;
    ctx.lineWidth = width;
    ctx.lineJoin = "round";
    ctx.beginPath();
    ctx.moveTo(...this.toScreen(d.ax, d.ay));
    for (let k = 0; k < c.path.length; k += 2) ctx.lineTo(...this.toScreen(c.path[k], c.path[k + 1]));
    ctx.stroke();
  }

  /** The candidate nearest to a screen point, within a few pixels; -1 when none. */
  private candidateAt(px: number, py: number): number {
    const d = this.decision;
    if (!d || !this.layers.candidates) return -1;
    let best = -1;
    let bestD = Math.max(10, this.cellSize()) ** 2;
    d.candidates.forEach((c, k) => {
      const [x, y] = this.toScreen(c.x, c.y);
      const dd = (x - px) ** 2 + (y - py) ** 2;
      if (dd <= bestD) { bestD = dd; best = k; }
    });
    return best;
  }

  private bindPointer(): void {
    let drag: { x: number; y: number; px: number; py: number; moved: boolean } | null = null;
    const pos = (ev: MouseEvent): [number, number] => {
      const r = this.canvas.getBoundingClientRect();
      const k = this.canvas.width / r.width;
      return [(ev.clientX - r.left) * k, (ev.clientY - r.top) * k];
    };
    this.canvas.addEventListener("mousedown", (ev) => {
      const [x, y] = pos(ev);
      drag = { x, y, px: this.panX, py: this.panY, moved: false };
    });
    window.addEventListener("mouseup", (ev) => {
      if (drag && !drag.moved && ev.target === this.canvas) {
        const [x, y] = pos(ev);
        const k = this.candidateAt(x, y);
        if (k >= 0) this.onPick(this, k);
      }
      drag = null;
    });
    this.canvas.addEventListener("mousemove", (ev) => {
      const [x, y] = pos(ev);
      if (drag) {
        if (Math.abs(x - drag.x) + Math.abs(y - drag.y) > 4) drag.moved = true;
        if (drag.moved) {
          this.panX = drag.px + x - drag.x;
          this.panY = drag.py + y - drag.y;
          this.draw();
          this.onView(this);
        }
        return;
      }
      const k = this.candidateAt(x, y);
      if (k !== this.hovered) { this.hovered = k; this.draw(); }
    });
    this.canvas.addEventListener("wheel", (ev) => {
      ev.preventDefault();
      const [x, y] = pos(ev);
      const factor = Math.exp(-ev.deltaY * 0.0015);
      const zoom = Math.min(Math.max(this.zoom * factor, 0.5), 256);
      const f = zoom / this.zoom;
      this.panX = x - (x - this.panX) * f;
      this.panY = y - (y - this.panY) * f;
      this.zoom = zoom;
      this.draw();
      this.onView(this);
    }, { passive: false });
    this.canvas.addEventListener("dblclick", () => { this.fit(); this.onView(this); });
  }
}

export function fmt(v: number): string {
  if (Number.isInteger(v)) return String(v);
  return Math.abs(v) >= 100 ? v.toFixed(1) : v.toFixed(3);
}
