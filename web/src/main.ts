// scout's replay viewer: reads the replay embedded in the page (script
// #scout-replay), builds one pane per episode, one timeline, the coverage
// chart, the keyboard shortcuts and the URL fragment (#step=N&pane=P&cand=K).

import uplotCss from "uplot/dist/uPlot.min.css";
import css from "./style.css";
import { CoverageChart } from "./chart";
import { base64Bytes, decodeReplay, type RawReplay, type Replay } from "./data";
import { Pane, type Layers } from "./pane";

const SPEEDS = [1, 2, 4, 8, 16, 32, 64];
const BASE_STEPS_PER_SECOND = 10;

interface TestApi {
  ready: boolean;
  error: string | null;
  step: () => number;
  setStep: (s: number) => void;
  maxStep: () => number;
  pick: (pane: number, k: number) => void;
  pane: (p: number) => { decision: number; selected: number; path: number[]; covered: number; frontier: number[]; explored: number; view: number[] };
  chartSeries: () => string[];
  setLayer: (name: keyof Layers, on: boolean) => void;
  measureScrub: (frames: number) => Promise<number>;
  openMs: number;
  scriptMs: number;
  timings: Record<string, number>;
}

declare global {
  interface Window { scoutViewer: TestApi }
}

function el<K extends keyof HTMLElementTagNameMap>(tag: K, attrs: Record<string, string> = {}, text = ""): HTMLElementTagNameMap[K] {
  const e = document.createElement(tag);
  for (const [k, v] of Object.entries(attrs)) e.setAttribute(k, v);
  if (text) e.textContent = text;
  return e;
}

class App {
  readonly panes: Pane[];
  readonly chart: CoverageChart;
  readonly maxStep: number;
  private step = 0;
  private playing = false;
  private speed = 1;
  private carry = 0;
  private last = 0;
  private readonly slider: HTMLInputElement;
  private readonly stepLabel: HTMLElement;
  private readonly playButton: HTMLButtonElement;
  private layers: Layers = { truth: false, belief: true, explored: false, coverable: false, frontier: true, candidates: true, trail: true };

  constructor(root: HTMLElement, readonly replay: Replay) {
    this.maxStep = Math.max(...replay.episodes.map((e) => e.steps));
    root.replaceChildren();
    const header = el("header");
    header.append(el("h1", {}, replay.episodes.length > 1
      ? `scout replay · compare ${replay.episodes.map((e) => e.name).join(" / ")}`
      : `scout replay · ${replay.episodes[0].name}`));
    header.append(el("span", { class: "map-size" }, `${replay.width} × ${replay.height} cells, |C| = ${replay.coverableCount}`));
    const layerBox = el("div", { class: "layers" });
    const names: [keyof Layers, string][] = [["truth", "truth"], ["belief", "belief"], ["explored", "explored mask"],
      ["coverable", "coverable set C"], ["frontier", "frontier"], ["candidates", "candidates"], ["trail", "path so far"]];
    for (const [key, label] of names) {
      const box = el("input", { type: "checkbox", id: `layer-${key}` });
      box.checked = this.layers[key];
      box.addEventListener("change", () => this.setLayer(key, box.checked));
      const lab = el("label", { for: `layer-${key}` });
      lab.append(box, document.createTextNode(" " + label));
      layerBox.append(lab);
    }
    header.append(layerBox);

    const controls = el("div", { class: "timeline" });
    const prev = el("button", { id: "prev-decision", title: "previous decision ([)" }, "⟨ decision");
    this.playButton = el("button", { id: "play", title: "play / pause (space)" }, "▶ play");
    const next = el("button", { id: "next-decision", title: "next decision (])" }, "decision ⟩");
    const speed = el("select", { id: "speed", title: "speed" });
    for (const s of SPEEDS) speed.append(el("option", { value: String(s) }, `${s}×`));
    speed.addEventListener("change", () => { this.speed = Number(speed.value); });
    this.slider = el("input", { type: "range", id: "step-slider", min: "0", max: String(this.maxStep), value: "0" });
    this.slider.addEventListener("input", () => this.setStep(Number(this.slider.value)));
    this.stepLabel = el("span", { id: "step-label" });
    prev.addEventListener("click", () => this.jumpDecision(-1));
    next.addEventListener("click", () => this.jumpDecision(1));
    this.playButton.addEventListener("click", () => this.toggle());
    controls.append(prev, this.playButton, next, speed, this.slider, this.stepLabel);

    const paneBox = el("div", { class: `panes n${replay.episodes.length}` });
    this.panes = replay.episodes.map((e, i) => new Pane(replay, e, i, this.layers, (p, k) => this.pick(p.index, k)));
    for (const p of this.panes) {
      paneBox.append(p.root);
      p.onView = (from) => { for (const q of this.panes) if (q !== from) q.follow(from); };
    }
    const chartBox = el("div", { class: "chart", id: "coverage-chart" });
    const help = el("footer", {}, "space play/pause · ←/→ one step (shift: 10) · [ / ] previous / next decision · " +
      "drag to pan, wheel to zoom, double-click to fit · hover a row or a candidate for its path, click to keep it");
    root.append(header, controls, paneBox, chartBox, help);
    this.chart = new CoverageChart(chartBox, replay, (s) => this.setStep(s));
    this.layout();
    window.addEventListener("resize", () => this.layout());
    window.addEventListener("keydown", (ev) => this.key(ev));
    window.addEventListener("hashchange", () => this.readHash());
    if (!this.readHash()) this.setStep(0);
  }

  private layout(): void {
    const n = this.panes.length;
    const width = document.documentElement.clientWidth - 32;
    // One episode: the map beside its table. Compare: up to four panes in a row
    // while each keeps 300 pixels, else two per row.
    const perRow = n === 1 ? 1 : (width - 16 * (n - 1)) / n >= 300 ? n : 2;
    const aspect = this.replay.height / this.replay.width;
    let paneWidth = Math.floor(n === 1 ? Math.min(width * 0.6, 900) : (width - 16 * (perRow - 1)) / perRow - 4);
    const maxHeight = n === 1 ? Math.max(300, window.innerHeight - 260) : 560;
    let paneHeight = Math.round(paneWidth * aspect);
    if (paneHeight > maxHeight) {
      paneHeight = maxHeight;
      if (n === 1) paneWidth = Math.max(200, Math.round(paneHeight / aspect));
    }
    for (const p of this.panes) {
      p.resize(paneWidth, Math.max(paneHeight, 160));
      p.root.style.width = n === 1 ? "" : `${paneWidth}px`;
    }
    this.chart.resize(width);
  }

  setLayer(key: keyof Layers, on: boolean): void {
    this.layers = { ...this.layers, [key]: on };
    const box = document.getElementById(`layer-${key}`) as HTMLInputElement | null;
    if (box) box.checked = on;
    for (const p of this.panes) p.setLayers(this.layers);
  }

  get current(): number { return this.step; }

  setStep(step: number, keepHash = false): void {
    this.step = Math.max(0, Math.min(Math.round(step), this.maxStep));
    this.slider.value = String(this.step);
    this.stepLabel.textContent = `step ${this.step} / ${this.maxStep}`;
    for (const p of this.panes) p.setStep(this.step);
    this.chart.setStep(this.step);
    if (!keepHash) this.writeHash();
  }

  pick(pane: number, k: number): void {
    this.panes[pane].select(k);
    this.writeHash();
  }

  private writeHash(): void {
    let hash = `#step=${this.step}`;
    const sel = this.panes.findIndex((p) => p.selected >= 0);
    if (sel >= 0) hash += `&pane=${sel}&cand=${this.panes[sel].selected}`;
    if (location.hash !== hash) history.replaceState(null, "", hash);
  }

  private readHash(): boolean {
    const params = new URLSearchParams(location.hash.slice(1));
    if (!params.has("step")) return false;
    this.setStep(Number(params.get("step")) || 0, true);
    const pane = Number(params.get("pane") ?? -1);
    const cand = Number(params.get("cand") ?? -1);
    if (pane >= 0 && pane < this.panes.length && cand >= 0) this.panes[pane].select(cand);
    return true;
  }

  /** The next (dir 1) or previous (dir -1) step at which any pane decides. */
  jumpDecision(dir: number): void {
    let best = dir > 0 ? Infinity : -Infinity;
    for (const p of this.panes) {
      const steps = p.episode.decisions.steps;
      // The first decision after the step, by bisection (the steps are sorted).
      let lo = 0, hi = steps.length;
      while (lo < hi) { const mid = (lo + hi) >> 1; if (steps[mid] <= this.step) lo = mid + 1; else hi = mid; }
      if (dir > 0 && lo < steps.length) best = Math.min(best, steps[lo]);
      let j = lo - 1;
      while (j >= 0 && steps[j] >= this.step) j--;
      if (dir < 0 && j >= 0) best = Math.max(best, steps[j]);
    }
    if (Number.isFinite(best)) this.setStep(best);
  }

  toggle(): void {
    this.playing = !this.playing;
    this.playButton.textContent = this.playing ? "❚❚ pause" : "▶ play";
    if (this.playing) {
      if (this.step >= this.maxStep) this.setStep(0);
      this.last = performance.now();
      this.carry = 0;
      requestAnimationFrame((t) => this.tick(t));
    }
  }

  private tick(now: number): void {
    if (!this.playing) return;
    this.carry += ((now - this.last) / 1000) * BASE_STEPS_PER_SECOND * this.speed;
    this.last = now;
    const whole = Math.floor(this.carry);
    if (whole > 0) {
      this.carry -= whole;
      this.setStep(this.step + whole);
    }
    if (this.step >= this.maxStep) { this.toggle(); return; }
    requestAnimationFrame((t) => this.tick(t));
  }

  private key(ev: KeyboardEvent): void {
    const target = ev.target as HTMLElement | null;
    if (target && (target.tagName === "SELECT" || (target.tagName === "INPUT" && (target as HTMLInputElement).type !== "range" && (target as HTMLInputElement).type !== "checkbox"))) return;
    const big = ev.shiftKey ? 10 : 1;
    if (ev.key === " ") { this.toggle(); ev.preventDefault(); }
    else if (ev.key === "ArrowRight") { this.setStep(this.step + big); ev.preventDefault(); }
    else if (ev.key === "ArrowLeft") { this.setStep(this.step - big); ev.preventDefault(); }
    else if (ev.key === "]") this.jumpDecision(1);
    else if (ev.key === "[") this.jumpDecision(-1);
    else if (ev.key === "Home") this.setStep(0);
    else if (ev.key === "End") this.setStep(this.maxStep);
  }

  /** Scrubs `frames` animation frames, one step per frame; resolves to frames per second. */
  measureScrub(frames: number): Promise<number> {
    return new Promise((resolve) => {
      let k = 0;
      let t0 = 0;
      const frame = (t: number) => {
        if (k === 0) t0 = t;
        if (k === frames) { resolve((1000 * frames) / (t - t0)); return; }
        this.setStep((this.step + 1) % (this.maxStep + 1));
        k++;
        requestAnimationFrame(frame);
      };
      requestAnimationFrame(frame);
    });
  }
}

/** The replay's JSON text: as stored, or inflated (large replays, replay_document.hpp). */
async function replayText(source: HTMLElement): Promise<string> {
  const text = source.textContent ?? "";
  if (source.dataset.encoding !== "deflate") return text;
  const stream = new Blob([base64Bytes(text) as Uint8Array<ArrayBuffer>]).stream().pipeThrough(new DecompressionStream("deflate"));
  return await new Response(stream).text();
}

async function start(): Promise<void> {
  const t0 = performance.now();
  const api: TestApi = {
    ready: false, error: null, step: () => 0, setStep: () => {}, maxStep: () => 0, pick: () => {},
    pane: () => ({ decision: -1, selected: -1, path: [], covered: 0, frontier: [], explored: 0, view: [] }), setLayer: () => {},
    chartSeries: () => [],
    measureScrub: () => Promise.resolve(0), openMs: 0, scriptMs: 0, timings: {},
  };
  window.scoutViewer = api;
  const style = el("style");
  style.textContent = uplotCss + "\n" + css;
  document.head.append(style);
  const root = document.getElementById("scout-app") ?? document.body.appendChild(el("div", { id: "scout-app" }));
  try {
    const source = document.getElementById("scout-replay");
    if (!source || !source.textContent) throw new Error("this page holds no replay data (script#scout-replay)");
    const t1 = performance.now();
    const raw = JSON.parse(await replayText(source)) as RawReplay;
    const t2 = performance.now();
    const replay = decodeReplay(raw);
    const t3 = performance.now();
    const app = new App(root, replay);
    api.timings = { before_script_ms: t0, parse_ms: t2 - t1, decode_ms: t3 - t2, build_ms: performance.now() - t3 };
    Object.assign(api, {
      step: () => app.current,
      setStep: (s: number) => app.setStep(s),
      maxStep: () => app.maxStep,
      pick: (p: number, k: number) => app.pick(p, k),
      pane: (p: number) => {
        const pane = app.panes[p];
        const hl = pane.highlighted();
        return { decision: pane.decisionIndex, selected: pane.selected, path: hl ? Array.from(hl.path) : [],
          covered: Number(pane.coverageLabel.dataset.covered), frontier: Array.from(pane.decision?.frontier ?? []),
          explored: pane.exploredShown(), view: [pane.zoom, pane.panX, pane.panY] };
      },
      chartSeries: () => app.chart.plot.series.slice(1).map((s) => String(s.label)),
      setLayer: (name: keyof Layers, on: boolean) => app.setLayer(name, on),
      measureScrub: (frames: number) => app.measureScrub(frames),
    });
    // From the navigation's start (performance's time origin) to the first frame drawn.
    api.openMs = performance.now();
    api.scriptMs = performance.now() - t0;
    api.ready = true;
  } catch (e) {
    const message = e instanceof Error ? e.message : String(e);
    api.error = message;
    root.replaceChildren(el("p", { class: "error" }, `scout replay: cannot show this replay: ${message}`));
    console.error(`scout replay: ${message}`);
  }
}

if (document.readyState === "loading") document.addEventListener("DOMContentLoaded", () => void start());
else void start();
