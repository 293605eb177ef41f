// Prints the benchmark figures side by side with the targets of the performance work: the ratio
// to SciPy, wasm against native, the modules' sizes. A report, never a pass/fail test.
//
//   node tests/bench/summary.mjs WASM.json SCIPY.json ROUNDS.txt
//
// ROUNDS.txt holds interleaved "native full T", "native-kept full T" (glibc keeping freed memory)
// and "wasm full T" lines: the builds measured in turn, so that all see the same state of a noisy
// machine; each ratio is the median of the rounds'.
import fs from "node:fs";
import zlib from "node:zlib";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("../../", import.meta.url));
const [wasmFile, scipyFile, roundsFile] = process.argv.slice(2);
const wasm = JSON.parse(fs.readFileSync(wasmFile, "utf8"));
const scipy = fs.existsSync(scipyFile) ? JSON.parse(fs.readFileSync(scipyFile, "utf8")) : null;
const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];

const row = (label, value, target, ok) => console.log(`  ${label.padEnd(48)} ${value.padStart(12)}   target ${target.padEnd(10)} ${ok === null ? "" : ok ? "met" : "NOT met"}`);

// One record per "round N" line, so a round whose run failed leaves a gap instead of shifting the
// pairs after it.
const rounds = (fs.existsSync(roundsFile) ? fs.readFileSync(roundsFile, "utf8") : "").split(/^round \d+$/m).slice(1).map((text) => {
  const record = {};
  for (const line of text.split("\n")) {
    const [kind, what, value] = line.trim().split(" ");
    if (what === "full" && Number.isFinite(Number(value))) record[kind] = Number(value);
  }
  return record;
});

// The full recompute in wasm: the median of the rounds' medians when there are rounds (each in its
// own process, so one slow spell of the machine moves one of them, not the verdict), else the
// main run's median.
const roundWasm = rounds.map((r) => r.wasm).filter((t) => t > 0);
const wasmFull = roundWasm.length ? median(roundWasm) : wasm.full;
const fullLabel = roundWasm.length ? `full recompute in wasm (median of ${roundWasm.length} rounds)` : "full recompute in wasm (median)";
console.log("summary");
row(fullLabel, `${wasmFull.toFixed(3)} ms`, "≤ 3 ms", wasmFull <= 3);
if (roundWasm.length) console.log(`    main run: ${wasm.full.toFixed(3)} ms`);
if (scipy) row("SciPy / wasm", `${(scipy.full / wasmFull).toFixed(1)}×`, "≥ 20×", scipy.full / wasmFull >= 20);
else console.log("  SciPy / wasm: SciPy was not available");

for (const [kind, label] of [["native", "glibc defaults"], ["native-kept", "memory kept"]]) {
  const paired = rounds.filter((r) => r.wasm > 0 && r[kind] > 0);
  const [nativeTimes, wasmTimes] = [paired.map((r) => r[kind]), paired.map((r) => r.wasm)];
  const ratios = nativeTimes.map((n, i) => wasmTimes[i] / n);
  if (!ratios.length) continue;
  const ratio = median(ratios);
  row(`wasm / native, ${label} (median of ${ratios.length} rounds)`, `${ratio.toFixed(2)}×`, "≤ 1.5×", ratio <= 1.5);
  console.log(`    rounds (wasm/native ms): ${ratios.map((r, i) => `${wasmTimes[i].toFixed(2)}/${nativeTimes[i].toFixed(2)}`).join(", ")}`);
}

for (const [label, file, budget] of [["solver module (first view)", "fullcar_bg.wasm", 150], ["text module (equation panels, lazy)", "fullcar_text_bg.wasm", null]]) {
  const path = root + "www/pkg/" + file;
  if (!fs.existsSync(path)) continue;
  const bytes = fs.readFileSync(path);
  const kib = (n) => `${(n / 1024).toFixed(1)} KiB`;
  row(`${label}, uncompressed`, kib(bytes.length), budget ? `≤ ${budget} KiB` : "-", budget ? bytes.length <= budget * 1024 : null);
  const gzip = zlib.gzipSync(bytes, { level: 9 }).length;
  const brotli = zlib.brotliCompressSync(bytes).length;
  row(`${label}, as sent gzip / brotli`, `${kib(gzip)} / ${kib(brotli)}`, budget ? `≤ ${budget} KiB` : "-", budget ? gzip <= budget * 1024 : null);
}

// Ride on a random road in the frequency domain (the spectral calls of the ride panels).
if (wasm.rideSpectrum !== undefined) {
  row("rideSpectrum, 400 frequencies + RMS, wasm", `${wasm.rideSpectrum.toFixed(3)} ms`, "≤ 0.3 ms", wasm.rideSpectrum <= 0.3);
  row("rideVsSpeed, 30 speeds, wasm", `${wasm.rideVsSpeed.toFixed(2)} ms`, "≤ 5 ms", wasm.rideVsSpeed <= 5);
  row("rideMap, 40 × 40, wasm", `${wasm.rideMap.toFixed(1)} ms`, "≤ 150 ms", wasm.rideMap <= 150);
  if (scipy?.rideMap) row("NumPy design map / wasm rideMap", `${(scipy.rideMap / wasm.rideMap).toFixed(1)}×`, "≥ 20×", scipy.rideMap / wasm.rideMap >= 20);
}
