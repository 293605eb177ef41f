// Prints the one table of the performance targets, each with its figure from this run and "met" or
// "NOT met", then the other figures of the run. A report, never a pass/fail test: the machine is
// shared and noisy, so only figures from one run are compared with each other.
//
//   node tests/bench/summary.mjs WASM.json SCIPY.json ROUNDS.txt BROWSER.json
//
// ROUNDS.txt holds interleaved "native full T", "native-kept full T" (glibc keeping freed memory)
// and "wasm full T" lines: the builds measured in turn, so that all see the same state of a noisy
// machine; each ratio is the median of the rounds'. BROWSER.json is tests/bench/browser.mjs's report.
import fs from "node:fs";
import zlib from "node:zlib";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("../../", import.meta.url));
const [wasmFile, scipyFile, roundsFile, browserFile] = process.argv.slice(2);
const readJson = (file) => (file && fs.existsSync(file) ? JSON.parse(fs.readFileSync(file, "utf8")) : null);
const wasm = readJson(wasmFile);
const scipy = readJson(scipyFile);
const browser = readJson(browserFile);
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
const kib = (n) => `${(n / 1024).toFixed(1)} KiB`;

// One record per "round N" line, so a round whose run failed leaves a gap instead of shifting the
// pairs after it.
const rounds = (roundsFile && fs.existsSync(roundsFile) ? fs.readFileSync(roundsFile, "utf8") : "").split(/^round \d+$/m).slice(1).map((text) => {
  const record = {};
  for (const line of text.split("\n")) {
    const [kind, what, value] = line.trim().split(" ");
    if (what === "full" && Number.isFinite(Number(value))) record[kind] = Number(value);
  }
  return record;
});
const roundWasm = rounds.map((r) => r.wasm).filter((t) => t > 0);
const wasmFull = roundWasm.length ? median(roundWasm) : wasm?.full;
const ratioOf = (kind) => {
  const paired = rounds.filter((r) => r.wasm > 0 && r[kind] > 0);
  return paired.length ? { ratio: median(paired.map((r) => r.wasm / r[kind])), rounds: paired } : null;
};

// The wasm modules a visit loads: the first-view module (when the build has one; else the solver
// is the first view), the solver, the text module.
const pkg = (file) => `${root}www/pkg/${file}`;
const moduleSize = (file) => {
  if (!fs.existsSync(pkg(file))) return null;
  const bytes = fs.readFileSync(pkg(file));
  return { raw: bytes.length, gzip: zlib.gzipSync(bytes, { level: 9 }).length, brotli: zlib.brotliCompressSync(bytes).length };
};
const modules = [["first-view module", "fullcar_first_bg.wasm"], ["solver module", "fullcar_bg.wasm"], ["text module", "fullcar_text_bg.wasm"]]
  .map(([label, file]) => ({ label, file, size: moduleSize(file) })).filter((m) => m.size);
const first = modules[0];
const allGzip = modules.reduce((sum, m) => sum + m.size.gzip, 0);

const rows = [];
const target = (measure, value, goal, ok) => rows.push({ measure, value, goal, verdict: ok === null || ok === undefined ? "not measured" : ok ? "met" : "NOT met" });
const missing = (measure, goal, why) => rows.push({ measure, value: why, goal, verdict: "not measured" });

if (scipy && wasmFull) target("full recompute, SciPy / wasm in the same run", `${(scipy.full / wasmFull).toFixed(1)}× (${scipy.full.toFixed(1)} / ${wasmFull.toFixed(2)} ms)`, "≥ 50×", scipy.full / wasmFull >= 50);
else missing("full recompute, SciPy / wasm in the same run", "≥ 50×", "SciPy not available");
const kept = ratioOf("native-kept");
if (kept) target(`wasm / native, same work, memory kept (median of ${kept.rounds.length} rounds)`, `${kept.ratio.toFixed(2)}×`, "≤ 1.25×", kept.ratio <= 1.25);
else missing("wasm / native, memory kept", "≤ 1.25×", "no rounds");
if (wasm) target("modes in wasm (naturalModes(params) via the API)", `${(wasm.modes * 1000).toFixed(1)} µs`, "≤ 8 µs", wasm.modes * 1000 <= 8);
target(`first-view wasm (${first.file}) as sent, gzip`, kib(first.size.gzip), "≤ 60 KiB", first.size.gzip <= 60 * 1024);
target(`first-view wasm (${first.file}), raw`, kib(first.size.raw), "≤ 150 KiB", first.size.raw <= 150 * 1024);
target(`all wasm a full visit loads, gzip (${modules.length} modules)`, kib(allGzip), "≤ 150 KiB", allGzip <= 150 * 1024);
const local = browser?.firstView?.localhost;
const slow = browser?.firstView?.fast3g;
if (local) target("frequencies drawn after navigation, localhost (median of 5)", `${local.ms.toFixed(0)} ms`, "≤ 200 ms", local.ms <= 200);
else missing("frequencies drawn, localhost", "≤ 200 ms", "browser run missing");
if (slow) target("frequencies drawn, Fast 3G + 4× CPU (CDP, median of 3)", `${(slow.ms / 1000).toFixed(2)} s`, "≤ 1.3 s", slow.ms <= 1300);
else missing("frequencies drawn, Fast 3G + 4× CPU", "≤ 1.3 s", "browser run missing");
if (wasm?.lqrSeat !== undefined) {
  target("LQR design in wasm, 8-coordinate car (16 states)", `${wasm.lqrSeat.toFixed(2)} ms (14 states: ${wasm.lqrPaper.toFixed(2)} ms)`, "≤ 1 ms", wasm.lqrSeat <= 1);
  const added = [["FRF", wasm.frfSkyhook / wasm.frf], ["exact transient", wasm.exactSkyhook / wasm.exact], ["ride spectrum", wasm.rideSpectrumSkyhook / wasm.rideSpectrum]];
  const worst = added.reduce((a, b) => (b[1] > a[1] ? b : a));
  target("a control option's cost on the call it joins (skyhook, worst)", `+${((worst[1] - 1) * 100).toFixed(0)} % (${worst[0]}; ${added.map(([k, r]) => `${k} +${((r - 1) * 100).toFixed(0)} %`).join(", ")})`, "≤ +15 %", worst[1] <= 1.15);
}
if (browser?.ticks?.length) {
  const worst = browser.ticks.reduce((a, b) => (b.p95 > a.p95 ? b : a));
  target(`slider recompute+redraw p95, every panel mounted (worst of ${browser.ticks.length} views)`, `${worst.p95.toFixed(1)} ms`, "≤ 16 ms", worst.p95 <= 16);
} else missing("slider recompute+redraw p95, every panel mounted", "≤ 16 ms", "browser run missing");

const width = (key, min) => Math.max(min, ...rows.map((r) => r[key].length));
const [wm, wv, wg] = [width("measure", 10), width("value", 8), width("goal", 6)];
console.log("\nperformance targets (one run; the machine is shared, compare only within a run)");
console.log(`  ${"measure".padEnd(wm)}  ${"this run".padStart(wv)}  ${"target".padEnd(wg)}  verdict`);
for (const r of rows) console.log(`  ${r.measure.padEnd(wm)}  ${r.value.padStart(wv)}  ${r.goal.padEnd(wg)}  ${r.verdict}`);

// The figures behind the table and the other measures of the run.
console.log("\nother figures of this run");
const info = (label, value) => console.log(`  ${label.padEnd(56)} ${value}`);
if (wasmFull) info(`full recompute in wasm (median of ${roundWasm.length || 1} ${roundWasm.length ? "rounds" : "run"})`, `${wasmFull.toFixed(3)} ms${wasm ? ` (main run ${wasm.full.toFixed(3)} ms)` : ""}`);
for (const [kind, label] of [["native", "glibc defaults"], ["native-kept", "memory kept"]]) {
  const r = ratioOf(kind);
  if (r) info(`wasm / native, ${label}, rounds (wasm/native ms)`, `${r.ratio.toFixed(2)}×: ${r.rounds.map((x) => `${x.wasm.toFixed(2)}/${x[kind].toFixed(2)}`).join(", ")}`);
}
for (const m of modules) info(`${m.label} (${m.file}) raw / gzip / brotli`, `${kib(m.size.raw)} / ${kib(m.size.gzip)} / ${kib(m.size.brotli)}`);
if (local) info("first view on localhost: loaded by the frequencies, as sent", `${local.sentKib.toFixed(0)} KiB (${local.kib.toFixed(0)} KiB decoded, wasm ${local.wasmSentKib.toFixed(0)} KiB sent)`);
if (slow) info("first view on Fast 3G + 4× CPU: runs (ms)", slow.runs.map((ms) => ms.toFixed(0)).join(", "));
for (const t of browser?.ticks ?? []) info(`slider p95 / median, ${t.label}`, `${t.p95.toFixed(1)} / ${t.median.toFixed(1)} ms, ${t.callsPerTick.toFixed(2)} wasm calls per tick`);
if (wasm?.rideSpectrum !== undefined) {
  info("rideSpectrum, 400 frequencies + RMS, wasm", `${wasm.rideSpectrum.toFixed(3)} ms`);
  info("rideVsSpeed, 30 speeds, wasm", `${wasm.rideVsSpeed.toFixed(2)} ms`);
  info("rideMap, 40 × 40, wasm", `${wasm.rideMap.toFixed(1)} ms${scipy?.rideMap ? ` (NumPy ${scipy.rideMap.toFixed(0)} ms, ${(scipy.rideMap / wasm.rideMap).toFixed(1)}×)` : ""}`);
}
