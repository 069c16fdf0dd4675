// The replay's data (include/scout/viewer/replay_document.hpp writes it;
// docs/viewer.md describes the format), decoded into typed arrays.

export interface RawEpisode {
  name: string;
  score_meaning: "heuristic" | "rollout_cost" | "cost_to_go";
  start: [number, number];
  moves: string;
  explored_counts: string;
  explored_cells: string;
  decisions: RawDecision[];
  summary: { result: { coverable_cells: number; steps: number;
    steps_to_90: number | null; steps_to_95: number | null; steps_to_99: number | null } } &
    Record<string, unknown>;
}

export interface RawDecision {
  step: number;
  agent: [number, number];
  frontier_added: string;
  frontier_removed: string;
  sampled: number[];
  chosen: number;
  fallback: boolean;
  exhaustive: boolean;
  candidates: [number, number, number, number, number, number, number, string][];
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
  sampled: number[];
  chosen: number;
  fallback: boolean;
  exhaustive: boolean;
  candidates: Candidate[];
}

export interface Episode {
  name: string;
  meaning: RawEpisode["score_meaning"];
  steps: number;
  xs: Int32Array; ys: Int32Array;  // agent at each step
  order: Uint32Array;              // explored cells in step order
  offsets: Uint32Array;            // order[offsets[s - 1] .. offsets[s]) are new at step s
  covered: Uint32Array;            // explored cells of C after each step, counted here
  decisions: Decision[];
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

function bytes(text: string): Uint8Array {
  const bin = atob(text);
  const out = new Uint8Array(bin.length);
  for (let i = 0; i < bin.length; i++) out[i] = bin.charCodeAt(i);
  return out;
}

export function varints(text: string): number[] {
  const b = bytes(text);
  const out: number[] = [];
  let v = 0;
  let scale = 1;
  for (let i = 0; i < b.length; i++) {
    v += (b[i] & 0x7f) * scale;
    if (b[i] & 0x80) {
      scale *= 128;
    } else {
      out.push(v);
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
  const out: number[] = [];
  for (let i = 0; i < text.length; i++) {
    const c = text.charCodeAt(i) - 48;
    if (text[i] === "a") {
      const end = text.indexOf(";", i);
      const [ax, ay] = text.slice(i + 1, end).split(",").map(Number);
      x = ax; y = ay; i = end;
    } else if (c >= 0 && c <= 8 && c !== 4) {
      x += (c % 3) - 1;
      y += Math.floor(c / 3) - 1;
    } else {
      throw new ReplayError(`'${text[i]}' is not a move`);
    }
    out.push(x, y);
  }
  return Int32Array.from(out);
}

function sortedCells(text: string): Uint32Array {
  const gaps = varints(text);
  const out = new Uint32Array(gaps.length);
  let v = 0;
  for (let i = 0; i < gaps.length; i++) { v += gaps[i]; out[i] = v; }
  return out;
}

/** (previous ∪ added) \ removed, all sorted. */
function applyDelta(previous: Uint32Array, added: Uint32Array, removed: Uint32Array): Uint32Array {
  const out = new Uint32Array(previous.length + added.length);
  let n = 0, i = 0, j = 0, k = 0;
  while (i < previous.length || j < added.length) {
    let v: number;
    if (j >= added.length || (i < previous.length && previous[i] < added[j])) v = previous[i++];
    else if (i >= previous.length || added[j] < previous[i]) v = added[j++];
    else { v = previous[i++]; j++; }
    while (k < removed.length && removed[k] < v) k++;
    if (k < removed.length && removed[k] === v) continue;
    out[n++] = v;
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

  let frontier: Uint32Array = new Uint32Array(0);
  const decisions: Decision[] = raw.decisions.map((d) => {
    frontier = applyDelta(frontier, sortedCells(d.frontier_added), sortedCells(d.frontier_removed));
    const cands: Candidate[] = d.candidates.map((c) => ({
      x: c[0], y: c[1], h1: c[2], h2: c[3], h3: c[4], h4: c[5], score: c[6], rank: 0,
      path: moves(d.agent[0], d.agent[1], c[7]),
    }));
    const byScore = cands.map((_, i) => i).sort((a, b) => cands[b].score - cands[a].score || a - b);
    byScore.forEach((i, k) => { cands[i].rank = k + 1; });
    return {
      step: d.step, ax: d.agent[0], ay: d.agent[1], frontier,
      sampled: d.sampled, chosen: d.chosen, fallback: d.fallback, exhaustive: d.exhaustive,
      candidates: cands,
    };
  });
  const decisionAt = new Int32Array(steps + 1).fill(-1);
  let k = -1;
  for (let s = 0; s <= steps; s++) {
    while (k + 1 < decisions.length && decisions[k + 1].step <= s) k++;
    decisionAt[s] = k;
  }
  const res = raw.summary.result;
  const milestones = [
    { label: "T90", step: res.steps_to_90 }, { label: "T95", step: res.steps_to_95 },
    { label: "T99", step: res.steps_to_99 },
  ].filter((m): m is { label: string; step: number } => m.step !== null && m.step !== undefined);
  return {
    name: raw.name, meaning: raw.score_meaning, steps, xs, ys, order, offsets, covered,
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
