// The replay's data (include/scout/viewer/replay_document.hpp writes it;
// docs/viewer.md describes the format), decoded into typed arrays.

export interface RawEpisode {
  name: string;
  score_meaning: "heuristic" | "rollout_cost" | "cost_to_go";
  start: [number, number];
  moves: string;
  explored_counts: string;
  explored_cells: string;
  decisions: RawDecisions;
  summary: { result: { coverable_cells: number; steps: number;
    steps_to_90: number | null; steps_to_95: number | null; steps_to_99: number | null } } &
    Record<string, unknown>;
}

export interface RawDecisions {
  count: number;
  step: string; agent: string; chosen: string; flags: string;
  sampled_counts: string; sampled: string;
  frontier_added_counts: string; frontier_added: string;
  frontier_removed_counts: string; frontier_removed: string;
  candidate_counts: string; point: string;
  h1: string; h2: string; h3: string; h4: string; score: string;  // comma-separated numbers
  paths: string;
}

export interface RawReplay {
  format: string;
  version: number;
  width: number;
  height: number;
  truth: string;
  coverable: string;
  episodes: RawEpisode[];
}

export interface Candidate {
  x: number; y: number;
  h1: number; h2: number; h3: number; h4: number; score: number;
  rank: number;            // 1 = the best score
  path: Int32Array;        // x0, y0, x1, y1, ... from the agent (excluded)
}

export interface Decision {
  step: number;
  ax: number; ay: number;
  frontier: Uint32Array;   // row-major indices
  sampled: number[];       // x0, y0, x1, y1, ...
  chosen: number;
  fallback: boolean;
  exhaustive: boolean;
  candidates: Candidate[];
}

/** Fields of a delimited text, found by one scan and cut out when asked for. */
class Fields {
  private readonly starts: Uint32Array;
  readonly length: number;
  constructor(private readonly text: string, separator: string, count: number) {
    const sep = separator.charCodeAt(0);
    this.starts = new Uint32Array(count + 1);
    let k = 0;
    if (count > 0) {
      for (let i = 0; i < text.length; i++) {
        if (text.charCodeAt(i) === sep) {
          if (++k > count - 1) break;
          this.starts[k] = i + 1;
        }
      }
      k++;
    }
    this.length = k;
    this.starts[count] = text.length + 1;
  }
  get(i: number): string { return this.text.slice(this.starts[i], this.starts[i + 1] - 1); }
  number(i: number): number { return Number(this.get(i)); }
}

/**
 * An episode's decisions, kept as the stored columns and decoded one at a
 * time when shown (a long episode makes hundreds of thousands). The frontier
 * of decision k is the stored changes applied from a checkpoint, kept every
 * 256 decisions as they are passed.
 */
export class Decisions {
  readonly count: number;
  readonly steps: Int32Array;
  private readonly agent: Float64Array;
  private readonly chosen: Float64Array;
  private readonly flags: Float64Array;
  private readonly sampledAt: Uint32Array;
  private readonly sampled: Float64Array;
  private readonly addedAt: Uint32Array;
  private readonly added: Float64Array;
  private readonly removedAt: Uint32Array;
  private readonly removed: Float64Array;
  private readonly candidateAt: Uint32Array;
  private readonly point: Float64Array;
  private readonly paths: Fields;
  private readonly terms: { h1: Fields; h2: Fields; h3: Fields; h4: Fields; score: Fields };
  private readonly checkpoints = new Map<number, Uint32Array>();
  private cache: { k: number; d: Decision } | null = null;
  private walk: { k: number; set: Set<number> } | null = null;

  constructor(raw: RawDecisions, private readonly width: number, name: string) {
    this.count = raw.count;
    const column = (key: keyof RawDecisions, n: number): Float64Array => {
      const v = varints(raw[key] as string);
      if (v.length !== n) throw new ReplayError(`episode ${name}: decisions.${key} holds ${v.length} values, ${n} expected`);
      return v;
    };
    const prefix = (counts: Float64Array): Uint32Array => {
      const at = new Uint32Array(counts.length + 1);
      for (let k = 0; k < counts.length; k++) at[k + 1] = at[k] + counts[k];
      return at;
    };
    const n = this.count;
    const gaps = column("step", n);
    this.steps = new Int32Array(n);
    let step = 0;
    for (let k = 0; k < n; k++) { step += gaps[k]; this.steps[k] = step; }
    this.agent = column("agent", n);
    this.chosen = column("chosen", n);
    this.flags = column("flags", n);
    this.sampledAt = prefix(column("sampled_counts", n));
    this.sampled = column("sampled", this.sampledAt[n]);
    this.addedAt = prefix(column("frontier_added_counts", n));
    this.added = column("frontier_added", this.addedAt[n]);
    this.removedAt = prefix(column("frontier_removed_counts", n));
    this.removed = column("frontier_removed", this.removedAt[n]);
    this.candidateAt = prefix(column("candidate_counts", n));
    const m = this.candidateAt[n];
    this.point = column("point", m);
    this.paths = new Fields(raw.paths, " ", m);
    const numbers = (key: "h1" | "h2" | "h3" | "h4" | "score"): Fields => {
      const v = new Fields(raw[key], ",", m);
      if (v.length !== m) throw new ReplayError(`episode ${name}: decisions.${key} holds ${v.length} values, ${m} expected`);
      return v;
    };
    this.terms = { h1: numbers("h1"), h2: numbers("h2"), h3: numbers("h3"), h4: numbers("h4"), score: numbers("score") };
    if (this.paths.length !== m) throw new ReplayError(`episode ${name}: ${this.paths.length} paths for ${m} candidates`);
  }

  /** The cells of a sorted list stored as the first value, then the gaps. */
  private cells(values: Float64Array, from: number, to: number): number[] {
    const out: number[] = [];
    let v = 0;
    for (let i = from; i < to; i++) { v = i === from ? values[i] : v + values[i]; out.push(v); }
    return out;
  }

  private applyTo(set: Set<number>, k: number): void {
    for (const c of this.cells(this.added, this.addedAt[k], this.addedAt[k + 1])) set.add(c);
    for (const c of this.cells(this.removed, this.removedAt[k], this.removedAt[k + 1])) set.delete(c);
  }

  /** Decision k's frontier (sorted row-major indices). */
  frontier(k: number): Uint32Array {
    let walk = this.walk;
    if (!walk || walk.k > k) {
      let from = -1;
      for (const c of this.checkpoints.keys()) if (c <= k && c > from) from = c;
      walk = from < 0 ? { k: -1, set: new Set() } : { k: from, set: new Set(this.checkpoints.get(from)) };
    }
    while (walk.k < k) {
      walk.k++;
      this.applyTo(walk.set, walk.k);
      if (walk.k % 256 === 0 && !this.checkpoints.has(walk.k)) {
        this.checkpoints.set(walk.k, Uint32Array.from(walk.set).sort());
      }
    }
    this.walk = walk;
    return Uint32Array.from(walk.set).sort();
  }

  get(k: number): Decision {
    if (this.cache && this.cache.k === k) return this.cache.d;
    const w = this.width;
    const r = this.terms;
    const ax = this.agent[k] % w;
    const ay = Math.floor(this.agent[k] / w);
    const sampled: number[] = [];
    for (let i = this.sampledAt[k]; i < this.sampledAt[k + 1]; i++) sampled.push(this.sampled[i] % w, Math.floor(this.sampled[i] / w));
    const cands: Candidate[] = [];
    for (let i = this.candidateAt[k]; i < this.candidateAt[k + 1]; i++) {
      cands.push({
        x: this.point[i] % w, y: Math.floor(this.point[i] / w),
        h1: r.h1.number(i), h2: r.h2.number(i), h3: r.h3.number(i), h4: r.h4.number(i),
        score: r.score.number(i), rank: 0, path: moves(ax, ay, this.paths.get(i)),
      });
    }
    const byScore = cands.map((_, i) => i).sort((a, b) => cands[b].score - cands[a].score || a - b);
    byScore.forEach((i, rank) => { cands[i].rank = rank + 1; });
    const d: Decision = {
      step: this.steps[k], ax, ay, frontier: this.frontier(k), sampled,
      chosen: this.chosen[k] - 1, fallback: (this.flags[k] & 1) !== 0, exhaustive: (this.flags[k] & 2) !== 0,
      candidates: cands,
    };
    this.cache = { k, d };
    return d;
  }
}

export interface Episode {
  name: string;
  meaning: RawEpisode["score_meaning"];
  steps: number;
  xs: Int32Array; ys: Int32Array;  // agent at each step
  order: Uint32Array;              // explored cells in step order
  offsets: Uint32Array;            // order[offsets[s - 1] .. offsets[s]) are new at step s
  covered: Uint32Array;            // explored cells of C after each step, counted here
  visits: Uint32Array;             // cells in the order first visited
  visitOffsets: Uint32Array;       // visits[visitOffsets[s - 1] .. visitOffsets[s]) first visited at step s
  decisions: Decisions;
  decisionAt: Int32Array;          // index of the decision in force at each step, -1 before
  milestones: { label: string; step: number }[];
  summary: RawEpisode["summary"];
}

export interface Replay {
  width: number; height: number;
  truth: Uint8Array;       // 0 unknown, 1 free, 2 occupied
  coverable: Uint8Array;   // 1 in C
  coverableCount: number;
  episodes: Episode[];
}

export class ReplayError extends Error {}

const BASE64 = (() => {
  const t = new Uint8Array(256).fill(255);
  const a = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  for (let i = 0; i < a.length; i++) t[a.charCodeAt(i)] = i;
  return t;
})();

/** Base64 to bytes, without atob's intermediate string (replays reach tens of MB). */
export function base64Bytes(text: string): Uint8Array {
  let n = text.length;
  while (n > 0 && text.charCodeAt(n - 1) === 61) n--;  // '='
  const out = new Uint8Array(Math.floor((n * 3) / 4));
  let o = 0, buf = 0, bits = 0;
  for (let i = 0; i < n; i++) {
    const v = BASE64[text.charCodeAt(i)];
    if (v === 255) throw new ReplayError(`'${text[i]}' is not base64`);
    buf = ((buf << 6) | v) & 0xffffff;
    bits += 6;
    if (bits >= 8) { bits -= 8; out[o++] = (buf >> bits) & 0xff; }
  }
  return out.subarray(0, o);
}

/** LEB128 varints (base64) as numbers. */
export function varints(text: string): Float64Array {
  const b = base64Bytes(text);
  let count = 0;
  for (let i = 0; i < b.length; i++) count += (b[i] & 0x80) === 0 ? 1 : 0;
  const out = new Float64Array(count);
  let v = 0, scale = 1, k = 0;
  for (let i = 0; i < b.length; i++) {
    const x = b[i];
    if (x < 0x80 && scale === 1) { out[k++] = x; continue; }
    v += (x & 0x7f) * scale;
    if (x & 0x80) {
      scale *= 128;
    } else {
      out[k++] = v;
      v = 0;
      scale = 1;
    }
  }
  if (scale !== 1) throw new ReplayError("a varint list is cut off");
  return out;
}

function runs(text: string, n: number, what: string): Uint8Array {
  const v = varints(text);
  const out = new Uint8Array(n);
  let at = 0;
  for (let k = 0; k + 1 < v.length; k += 2) {
    out.fill(v[k], at, at + v[k + 1]);
    at += v[k + 1];
  }
  if (at !== n) throw new ReplayError(`${what}: ${at} cells for a ${n}-cell map`);
  return out;
}

/** Moves ('0'..'8' = (dy + 1) * 3 + (dx + 1), or "a<x>,<y>;") from (x, y). */
export function moves(x: number, y: number, text: string): Int32Array {
  const out = new Int32Array(2 * text.length);
  let n = 0;
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i) - 48;
    if (c >= 0 && c <= 8 && c !== 4) {
      x += (c % 3) - 1;
      y += ((c / 3) | 0) - 1;
    } else if (text[i] === "a") {
      const end = text.indexOf(";", i);
      if (end < 0) throw new ReplayError("an absolute move without ';'");
      const [ax, ay] = text.slice(i + 1, end).split(",").map(Number);
      x = ax; y = ay; i = end;
    } else {
      throw new ReplayError(`'${text[i]}' is not a move`);
    }
    out[n++] = x;
    out[n++] = y;
  }
  return out.slice(0, n);
}

function decodeEpisode(raw: RawEpisode, r: Replay): Episode {
  const path = moves(raw.start[0], raw.start[1], raw.moves);
  const steps = path.length / 2;
  const xs = new Int32Array(steps + 1);
  const ys = new Int32Array(steps + 1);
  xs[0] = raw.start[0]; ys[0] = raw.start[1];
  for (let s = 0; s < steps; s++) { xs[s + 1] = path[2 * s]; ys[s + 1] = path[2 * s + 1]; }

  const counts = varints(raw.explored_counts);
  if (counts.length !== steps + 1) {
    throw new ReplayError(`episode ${raw.name}: ${counts.length} explored counts for ${steps + 1} steps`);
  }
  const gaps = varints(raw.explored_cells);
  const order = new Uint32Array(gaps.length);
  const offsets = new Uint32Array(steps + 1);
  const covered = new Uint32Array(steps + 1);
  let at = 0;
  let inC = 0;
  for (let s = 0; s <= steps; s++) {
    let v = 0;
    for (let k = 0; k < counts[s]; k++, at++) {
      v = k === 0 ? gaps[at] : v + gaps[at];
      if (v >= r.truth.length) throw new ReplayError(`episode ${raw.name}: cell ${v} outside the map`);
      order[at] = v;
      inC += r.coverable[v];
    }
    offsets[s] = at;
    covered[s] = inC;
  }
  if (at !== gaps.length) throw new ReplayError(`episode ${raw.name}: explored cells left over`);

  const decisions = new Decisions(raw.decisions, r.width, raw.name);
  const seen = new Uint8Array(r.truth.length);
  const visitList = new Uint32Array(steps + 1);
  let visited = 0;
  const visitOffsets = new Uint32Array(steps + 1);
  for (let s = 0; s <= steps; s++) {
    const i = ys[s] * r.width + xs[s];
    if (!seen[i]) { seen[i] = 1; visitList[visited++] = i; }
    visitOffsets[s] = visited;
  }
  const decisionAt = new Int32Array(steps + 1).fill(-1);
  let k = -1;
  for (let s = 0; s <= steps; s++) {
    while (k + 1 < decisions.count && decisions.steps[k + 1] <= s) k++;
    decisionAt[s] = k;
  }
  const res = raw.summary.result;
  const milestones = [
    { label: "T90", step: res.steps_to_90 }, { label: "T95", step: res.steps_to_95 },
    { label: "T99", step: res.steps_to_99 },
  ].filter((m): m is { label: string; step: number } => m.step !== null && m.step !== undefined);
  return {
    name: raw.name, meaning: raw.score_meaning, steps, xs, ys, order, offsets, covered,
    visits: visitList.slice(0, visited), visitOffsets,
    decisions, decisionAt, milestones, summary: raw.summary,
  };
}

export function decodeReplay(raw: RawReplay): Replay {
  if (raw.format !== "scout-replay" || raw.version !== 1) {
    throw new ReplayError(`not a scout replay of version 1 (format ${raw.format}, version ${raw.version})`);
  }
  const n = raw.width * raw.height;
  const truth = runs(raw.truth, n, "truth");
  const coverable = runs(raw.coverable, n, "coverable set");
  let coverableCount = 0;
  for (let i = 0; i < n; i++) coverableCount += coverable[i];
  const r: Replay = { width: raw.width, height: raw.height, truth, coverable, coverableCount, episodes: [] };
  r.episodes = raw.episodes.map((e) => decodeEpisode(e, r));
  return r;
}
