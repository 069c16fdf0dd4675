// The replay viewer in a real browser (CTest: ViewerBrowser.*): Debian's
// Chromium, headless, driven by puppeteer-core. It writes replays with the
// built scout, opens them and checks what the page shows against the files
// scout wrote (summary.json, the replay data decoded here independently), and
// fails on any console error. Screenshots and measured times go to --out.
//
// node browser_test.mjs --scout BUILD/scout --out DIR [--chromium /usr/bin/chromium] [--levine MAP.yaml]

import { execFileSync, spawn } from "node:child_process";
import { existsSync, mkdirSync, readFileSync, rmSync, statSync, writeFileSync } from "node:fs";
import path from "node:path";
import { inflateSync } from "node:zlib";
import puppeteer from "puppeteer-core";

const args = Object.fromEntries(process.argv.slice(2).reduce((acc, a, i, all) => {
  if (a.startsWith("--")) acc.push([a.slice(2), all[i + 1]]);
  return acc;
}, []));
const scout = args.scout;
const out = path.resolve(args.out ?? "viewer-test");
const chromium = args.chromium ?? "/usr/bin/chromium";
const failures = [];
const measured = {};

function check(ok, what) {
  if (!ok) failures.push(what);
  console.log(`${ok ? "ok  " : "FAIL"} ${what}`);
}

if (!scout || !existsSync(scout)) throw new Error(`--scout: no scout binary at ${scout}`);
if (!existsSync(chromium)) {
  throw new Error(`no Chromium at ${chromium}: the browser tests need Debian's chromium (scripts/install-deps.sh installs it)`);
}

// --- the replay data, decoded here without the viewer's code ----------------
function replayData(file) {
  const html = readFileSync(file, "utf8");
  const at = html.indexOf('id="scout-replay"');
  if (at < 0) throw new Error(`${file}: no replay data`);
  const begin = html.indexOf(">", at) + 1;
  const text = html.slice(begin, html.indexOf("</script>", begin));
  const deflated = html.slice(at, begin).includes('data-encoding="deflate"');
  return JSON.parse(deflated ? inflateSync(Buffer.from(text, "base64")).toString("utf8") : text);
}
function moves(x, y, text) {
  const cells = [];
  for (let i = 0; i < text.length; i++) {
    if (text[i] === "a") {
      const end = text.indexOf(";", i);
      [x, y] = text.slice(i + 1, end).split(",").map(Number);
      i = end;
    } else {
      const c = Number(text[i]);
      x += (c % 3) - 1;
      y += Math.floor(c / 3) - 1;
    }
    cells.push(x, y);
  }
  return cells;
}

function varints(text) {
  const out = [];
  let v = 0, scale = 1;
  for (const b of Buffer.from(text, "base64")) {
    v += (b & 127) * scale;
    if (b & 128) scale *= 128; else { out.push(v); v = 0; scale = 1; }
  }
  return out;
}
// The stored decisions, one object per decision (the columns of replay_document.hpp).
function decisionsOf(data, ep) {
  const c = ep.decisions, w = data.width;
  const col = (k) => varints(c[k]);
  const [steps, agent, chosen, sc, sampled, ac, added, rc, removed, cc, point] =
    ["step", "agent", "chosen", "sampled_counts", "sampled", "frontier_added_counts", "frontier_added",
     "frontier_removed_counts", "frontier_removed", "candidate_counts", "point"].map(col);
  const paths = point.length === 0 ? [] : c.paths.split(" ");
  const num = (k) => (point.length === 0 ? [] : c[k].split(",").map(Number));
  const [h1, h2, h3, h4, score] = ["h1", "h2", "h3", "h4", "score"].map(num);
  const out = [];
  let step = 0, at = [0, 0, 0, 0];
  const frontier = new Set();
  for (let k = 0; k < c.count; k++) {
    step += steps[k];
    const take = (vals, n, i) => { const v = []; for (let j = 0; j < n; j++) v.push(j === 0 ? vals[at[i] + j] : v[j - 1] + vals[at[i] + j]); at[i] += n; return v; };
    for (const x of take(added, ac[k], 1)) frontier.add(x);
    for (const x of take(removed, rc[k], 2)) frontier.delete(x);
    const candidates = [];
    for (let j = 0; j < cc[k]; j++, at[3]++) {
      const i = at[3];
      candidates.push([point[i] % w, Math.floor(point[i] / w), h1[i], h2[i], h3[i], h4[i], score[i], paths[i]]);
    }
    at[0] += sc[k];
    out.push({ step, agent: [agent[k] % w, Math.floor(agent[k] / w)], chosen: chosen[k] - 1, candidates,
      frontier: [...frontier].sort((a, b) => a - b) });
  }
  return out;
}

function run(argv) {
  const t0 = process.hrtime.bigint();
  execFileSync(scout, argv, { stdio: ["ignore", "ignore", "inherit"] });
  return Number(process.hrtime.bigint() - t0) / 1e9;
}

rmSync(out, { recursive: true, force: true });
mkdirSync(out, { recursive: true });
const single = path.join(out, "single");
const compare = path.join(out, "compare");
const big = path.join(out, "big");
run(["run", "--size", "50", "--seed", "3", "--planner", "paper", "--out", single, "--quiet"]);
run(["run", "--size", "50", "--seed", "3", "--compare", "paper", "cost-utility", "nearest", "--out", compare, "--quiet", "--no-gif"]);
run(["run", "--size", "200", "--seed", "2", "--planner", "cost-utility", "--out", big, "--quiet", "--no-gif", "--snapshots", "end"]);
measured.replay_50x50_bytes = statSync(path.join(single, "replay.html")).size;
measured.replay_200x200_bytes = statSync(path.join(big, "replay.html")).size;

const browser = await puppeteer.launch({
  executablePath: chromium,
  headless: true,
  args: ["--no-sandbox", "--disable-gpu", "--disable-dev-shm-usage"],
  defaultViewport: { width: 1500, height: 940 },
});
const consoleErrors = [];
async function open(url, { expectError = false } = {}) {
  const page = await browser.newPage();
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(String(e)));
  const t0 = Date.now();
  await page.goto(url, { waitUntil: "load" });
  await page.waitForFunction(() => window.scoutViewer && (window.scoutViewer.ready || window.scoutViewer.error), { timeout: 60000 });
  const ms = Date.now() - t0;
  if (!expectError) page.on("close", () => consoleErrors.push(...errors));
  return { page, ms, errors };
}
const fileUrl = (f, hash = "") => "file://" + f + hash;
const covered = (page, p) => page.$eval(`#coverage-${p}`, (e) => Number(e.dataset.covered));

try {
  // --- one episode: coverage at step N, keys, decisions, candidates, layers --
  const summary = JSON.parse(readFileSync(path.join(single, "summary.json"), "utf8"));
  const curve = summary.result.coverage_curve;
  const data = replayData(path.join(single, "replay.html"));
  const ep = data.episodes[0];
  const decisions = decisionsOf(data, ep);
  const N = Math.floor(summary.result.steps / 2);
  const { page, ms } = await open(fileUrl(path.join(single, "replay.html"), `#step=${N}`));
  measured.open_50x50_ms = ms;
  measured.open_50x50_page_ms = await page.evaluate(() => window.scoutViewer.openMs);
  measured.open_50x50_script_ms = await page.evaluate(() => window.scoutViewer.scriptMs);
  check(await page.evaluate(() => window.scoutViewer.ready), "single replay loads without an error");
  check(await page.evaluate(() => window.scoutViewer.step()) === N, `#step=${N} opens step ${N}`);
  check(await covered(page, 0) === curve[N], `coverage shown at step ${N} = summary.json's curve (${curve[N]})`);
  const label = await page.$eval("#coverage-0", (e) => e.textContent);
  const pct = ((100 * curve[N]) / summary.result.coverable_cells).toFixed(2);
  check(label.includes(`${pct} %`), `the coverage text says ${pct} % (${label})`);
  // trajectory.csv: step,x,y,explored,covered
  const csv = readFileSync(path.join(single, "trajectory.csv"), "utf8").trim().split("\n").slice(1).map((l) => l.split(",").map(Number));
  for (const s of [0, 1, 7, N, 7, 0, summary.result.steps]) {
    await page.evaluate((t) => window.scoutViewer.setStep(t), s);
    check(await covered(page, 0) === curve[s], `coverage at step ${s} = ${curve[s]}`);
    const shown = await page.evaluate(() => window.scoutViewer.pane(0));
    check(shown.explored === csv[s][3], `the map shows ${csv[s][3]} explored cells at step ${s} (trajectory.csv)`);
  }
  await page.evaluate((t) => window.scoutViewer.setStep(t), N);
  await page.keyboard.press("ArrowRight");
  await page.keyboard.press("ArrowRight");
  check(await page.evaluate(() => window.scoutViewer.step()) === N + 2, "→ → moves two steps");
  check(await covered(page, 0) === curve[N + 2], "and the coverage follows");
  await page.keyboard.press("]");
  const nextDecision = decisions.find((d) => d.step > N + 2);
  check(await page.evaluate(() => window.scoutViewer.step()) === nextDecision.step, `] jumps to the next decision (step ${nextDecision.step})`);
  await page.keyboard.press("[");
  const prevDecision = [...decisions].reverse().find((d) => d.step < nextDecision.step);
  check(await page.evaluate(() => window.scoutViewer.step()) === prevDecision.step, `[ jumps back (step ${prevDecision.step})`);
  check((await page.evaluate(() => location.hash)) === `#step=${prevDecision.step}`, "the URL fragment follows the step");

  // The frontier shown at a decision: the stored changes applied here.
  for (const at of [0, 20, decisions.length - 1]) {
    await page.evaluate((t) => window.scoutViewer.setStep(t), decisions[at].step);
    const shownFrontier = await page.evaluate(() => window.scoutViewer.pane(0).frontier);
    check(JSON.stringify(shownFrontier) === JSON.stringify(decisions[at].frontier), `the frontier at decision ${at + 1} = the stored one (${decisions[at].frontier.length} cells)`);
  }

  // A decision with several candidates: click the second-ranked row.
  const k = decisions.findIndex((d) => d.candidates.length >= 6 && d.step >= N / 2);
  const dec = decisions[k];
  await page.evaluate((t) => window.scoutViewer.setStep(t), dec.step);
  check((await page.evaluate(() => window.scoutViewer.pane(0).decision)) === k, `step ${dec.step} shows decision ${k + 1}`);
  const rows = await page.$$eval("#candidates-0 tr[data-candidate]", (trs) => trs.map((tr) => ({
    index: Number(tr.dataset.candidate), cells: [...tr.children].map((td) => td.textContent), chosen: tr.classList.contains("chosen") })));
  check(rows.length === dec.candidates.length, `the table has a row per candidate (${rows.length})`);
  check(rows.filter((r) => r.chosen).length === 1 && rows.find((r) => r.chosen).index === dec.chosen, "the chosen candidate is marked");
  check(rows[0].index === dec.chosen || dec.candidates[rows[0].index][6] === dec.candidates[dec.chosen][6], "rank 1 is the chosen candidate");
  const target = rows[1].index;
  await page.click(`#candidates-0 tr[data-candidate="${target}"]`);
  await page.mouse.move(5, 5);  // leave the row: the click keeps the path, not the hover
  const shown = await page.evaluate(() => window.scoutViewer.pane(0));
  const raw = dec.candidates[target];
  const expectedPath = moves(dec.agent[0], dec.agent[1], raw[7]);
  check(shown.selected === target, `clicking row ${target} selects it`);
  check(JSON.stringify(shown.path) === JSON.stringify(expectedPath), `its path is drawn (${expectedPath.length / 2} cells, ends at ${raw[0]},${raw[1]})`);
  check(expectedPath.at(-2) === raw[0] && expectedPath.at(-1) === raw[1], "the path ends at the candidate");
  const row = rows[1].cells;
  check(row[1] === `${raw[0]},${raw[1]}`, "the row's point is the stored one");
  const close = (text, v) => Math.abs(Number(text) - v) <= 5e-4 * Math.max(1, Math.abs(v));
  check(close(row[2], raw[2]) && close(row[3], raw[3]) && close(row[4], raw[4]) && close(row[5], raw[5]), `H1..H4 shown = stored (${row.slice(2, 6).join(" ")})`);
  check(close(row[7], raw[6]), `score shown = stored (${row[7]} vs ${raw[6]})`);
  check(Number(row[6]) === expectedPath.length / 2, "path length shown = stored");
  check(Number(row[0]) === 2, "it is ranked 2");
  check((await page.evaluate(() => location.hash)).includes(`cand=${target}`), "the URL fragment names the candidate");
  // Hovering another row draws that one's path.
  const other = rows[2].index;
  await page.hover(`#candidates-0 tr[data-candidate="${other}"]`);
  const hovered = await page.evaluate(() => window.scoutViewer.pane(0).path);
  check(JSON.stringify(hovered) === JSON.stringify(moves(dec.agent[0], dec.agent[1], dec.candidates[other][7])), "hovering a row draws its path");
  await page.hover(`#candidates-0 tr[data-candidate="${target}"]`);
  await page.screenshot({ path: path.join(out, "decision.png"), fullPage: true });

  // Layers: each switch changes the map's pixels, and switching back restores them.
  const pixels = () => page.$eval("canvas.map", (c) => {
    const d = c.getContext("2d").getImageData(0, 0, c.width, c.height).data;
    let h = 0;
    for (let i = 0; i < d.length; i += 4) h = (h * 31 + d[i] * 7 + d[i + 1] * 3 + d[i + 2]) >>> 0;
    return h;
  });
  await page.mouse.move(5, 5);
  const before = await pixels();
  for (const layer of ["truth", "belief", "explored", "coverable", "frontier", "candidates", "trail"]) {
    await page.click(`#layer-${layer}`);
    const changed = await pixels();
    await page.click(`#layer-${layer}`);
    check(changed !== before && (await pixels()) === before, `layer '${layer}' switches on and off`);
  }
  await page.click("#layer-truth");
  await page.click("#layer-coverable");
  await page.screenshot({ path: path.join(out, "layers.png") });
  await page.close();

  // --- compare mode -------------------------------------------------------
  const names = ["paper", "cost-utility", "nearest"];
  const curves = names.map((n) => JSON.parse(readFileSync(path.join(compare, n, "summary.json"), "utf8")).result.coverage_curve);
  const M = Math.floor(Math.min(...curves.map((c) => c.length)) * 0.4);
  const cmp = await open(fileUrl(path.join(compare, "replay.html"), `#step=${M}`));
  measured.open_compare_ms = cmp.ms;
  check((await cmp.page.$$("section.pane")).length === 3, "compare mode shows three panes");
  for (let p = 0; p < 3; p++) {
    check(await covered(cmp.page, p) === curves[p][M], `compare pane ${names[p]}: coverage at step ${M} = its summary.json (${curves[p][M]})`);
  }
  const longest = Math.max(...curves.map((c) => c.length - 1));
  await cmp.page.evaluate((t) => window.scoutViewer.setStep(t), longest);
  for (let p = 0; p < 3; p++) {
    check(await covered(cmp.page, p) === curves[p].at(-1), `compare pane ${names[p]} holds its last step at the end`);
  }
  const series = await cmp.page.evaluate(() => window.scoutViewer.chartSeries());
  check(JSON.stringify(series) === JSON.stringify(names), `one chart with a curve per planner (${series.join(", ")})`);
  // Zooming and panning one pane moves the others with it.
  const box = await (await cmp.page.$("section.pane canvas.map")).boundingBox();
  await cmp.page.mouse.move(box.x + box.width / 3, box.y + box.height / 3);
  await cmp.page.mouse.wheel({ deltaY: -400 });
  await cmp.page.mouse.down();
  await cmp.page.mouse.move(box.x + box.width / 2, box.y + box.height / 2, { steps: 5 });
  await cmp.page.mouse.up();
  const views = await cmp.page.evaluate(() => [0, 1, 2].map((p) => window.scoutViewer.pane(p).view));
  check(views[0][0] > 1.5 && views.every((v) => JSON.stringify(v) === JSON.stringify(views[0])), `the panes zoom and pan together (zoom ${views[0][0].toFixed(2)})`);
  await cmp.page.mouse.click(box.x + 2, box.y + 2, { clickCount: 2 });
  await cmp.page.evaluate((t) => window.scoutViewer.setStep(t), M);
  await cmp.page.screenshot({ path: path.join(out, "compare.png"), fullPage: true });
  await cmp.page.close();

  // --- a 200 x 200 episode: scrubbing speed ---------------------------------
  check(readFileSync(path.join(big, "replay.html"), "utf8").includes('data-encoding="deflate"'), "the 200 x 200 replay stores its data deflated");
  const bigPage = await open(fileUrl(path.join(big, "replay.html")));
  measured.open_200x200_ms = bigPage.ms;
  measured.open_200x200_page_ms = await bigPage.page.evaluate(() => window.scoutViewer.openMs);
  measured.scrub_200x200_fps = await bigPage.page.evaluate(() => window.scoutViewer.measureScrub(240));
  const bigSummary = JSON.parse(readFileSync(path.join(big, "summary.json"), "utf8"));
  const s200 = Math.floor(bigSummary.result.steps * 0.7);
  await bigPage.page.evaluate((t) => window.scoutViewer.setStep(t), s200);
  check(await covered(bigPage.page, 0) === bigSummary.result.coverage_curve[s200], "200 x 200: coverage at 70 % of the steps = summary.json");
  const bigData = replayData(path.join(big, "replay.html"));
  check(await bigPage.page.evaluate(() => window.scoutViewer.maxStep()) === bigData.episodes[0].moves.length, "and its steps = the inflated data's");
  await bigPage.page.close();

  // --- bad input: a damaged replay says what is wrong, and does not crash ----
  const damaged = path.join(out, "damaged.html");
  writeFileSync(damaged, readFileSync(path.join(single, "replay.html"), "utf8").replace(/"explored_counts":"[^"]*"/, '"explored_counts":"AAAA"'));
  const bad = await open(fileUrl(damaged), { expectError: true });
  const message = await bad.page.evaluate(() => window.scoutViewer.error);
  check(message !== null && message.includes("explored counts"), `a damaged replay shows an error (${message})`);
  check((await bad.page.$eval("#scout-app", (e) => e.textContent)).includes("cannot show this replay"), "the page says so");
  await bad.page.close();

  // --- scout view: serves a replay over HTTP ----------------------------------
  // --levine MAP: a Levine episode (nearest frontier, about a minute), served
  // by scout view; --levine-dir DIR: one written before.
  let levine = args["levine-dir"];
  if (args.levine) {
    levine = path.join(out, "levine");
    measured.levine_run_s = run(["run", "--map", args.levine, "--planner", "nearest", "--out", levine, "--quiet", "--no-gif", "--snapshots", "end"]);
  }
  if (levine) {
    args.levine = levine;
    measured.replay_levine_bytes = statSync(path.join(levine, "replay.html")).size;
  }
  const served = levine ?? big;
  const port = 18000 + (process.pid % 1000);
  const server = spawn(scout, ["view", served, "--port", String(port)], { stdio: ["ignore", "pipe", "inherit"] });
  try {
    const first = await new Promise((resolve, reject) => {
      server.stdout.once("data", (d) => resolve(String(d)));
      server.once("exit", (c) => reject(new Error(`scout view exited with ${c}`)));
    });
    check(first.includes(`http://127.0.0.1:${port}/replay.html`), `scout view prints its address (${first.trim()})`);
    let viewed = null;
    for (let i = 0; i < 50 && !viewed; i++) {
      try { viewed = await open(`http://127.0.0.1:${port}/replay.html`); } catch { await new Promise((r) => setTimeout(r, 100)); }
    }
    check(viewed !== null && await viewed.page.evaluate(() => window.scoutViewer.ready), "the served replay opens");
    measured[args.levine ? "open_levine_view_ms" : "open_200x200_view_ms"] = viewed.ms;
    measured[args.levine ? "open_levine_view_page_ms" : "open_200x200_view_page_ms"] = await viewed.page.evaluate(() => window.scoutViewer.openMs);
    measured[args.levine ? "open_levine_view_parts" : "open_200x200_view_parts"] = await viewed.page.evaluate(() => window.scoutViewer.timings);
    if (args.levine) {
      await viewed.page.evaluate(() => window.scoutViewer.setStep(Math.floor(window.scoutViewer.maxStep() / 2)));
      await viewed.page.screenshot({ path: path.join(out, "levine.png") });
      measured.scrub_levine_fps = await viewed.page.evaluate(() => window.scoutViewer.measureScrub(60));
    }
    await viewed.page.close();
  } finally {
    server.kill();
  }
} catch (e) {
  failures.push(String(e.stack ?? e));
  console.log(`FAIL ${e.stack ?? e}`);
} finally {
  await browser.close();
}
for (const e of consoleErrors) failures.push(`console error: ${e}`);
check(consoleErrors.length === 0, `no console errors (${consoleErrors.length})`);
writeFileSync(path.join(out, "measured.json"), JSON.stringify(measured, null, 2) + "\n");
console.log("measured:", JSON.stringify(measured));
if (failures.length > 0) {
  console.log(`\n${failures.length} failure(s):\n  ${failures.join("\n  ")}`);
  process.exit(1);
}
