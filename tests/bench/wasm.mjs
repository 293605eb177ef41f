// Benchmark of the wasm module under Node, through the public JS API: prints medians and the
// growth with problem size. Timing lives here, never in tests. Run by `make bench`.
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as fc from "../../www/pkg/fullcar.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
fc.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });

// V8 first runs wasm from its baseline compiler and moves hot functions to the optimising one in
// the background: warm up for half a second (and at least five runs) so the medians are of the
// code a page runs once it has been used, not of the first calls.
function median(runs, f) {
  const warm = performance.now();
  for (let i = 0; i < 5 || performance.now() - warm < 500; i++) f();
  const times = [];
  for (let i = 0; i < runs; i++) {
    const t = performance.now();
    f();
    times.push(performance.now() - t);
  }
  times.sort((a, b) => a - b);
  return times[Math.floor(runs / 2)];
}

const params = fc.defaultParameters();
const grid = (n) => Float64Array.from({ length: n }, (_, i) => 0.1 + (30 - 0.1) * i / (n - 1));
const wheels = { y1: { amplitude: 0.01, phaseDeg: 0 } };
const f1000 = grid(1000);
const pulse = { y1: { kind: "pulse", height: 0.1, duration: 0.05, delay: 0 } };
const transient = (duration, method) => fc.transientResponse(params, { duration, timeStep: 1e-3, method, wheels: pulse });

const seat = { ...params, ms: 80, ks: 40000, cs: 800, ls: 0.3, bs: 0.35 };
const skyhook = { kind: "skyhook", gain: 2000 };
const mapAxis = (name, low, high) => ({ name, values: Array.from({ length: 40 }, (_, i) => low + (high - low) * i / 39) });

const full = () => {
  fc.naturalModes(params);
  fc.frequencyResponse(params, { frequenciesHz: f1000, wheels });
  transient(10, "exact");
};
// `--full-only`: one line, for the interleaved wasm/native rounds of `make bench`.
if (process.argv.includes("--full-only")) {
  console.log(`wasm full ${median(50, full).toFixed(4)}`);
  process.exit(0);
}

const results = {
  modes: median(200, () => fc.naturalModes(params)),
  iteration: median(50, () => fc.matrixIteration(params)),
  frf: median(100, () => fc.frequencyResponse(params, { frequenciesHz: f1000, wheels })),
  exact: median(30, () => transient(10, "exact")),
  rk4: median(30, () => transient(10, "rk4")),
  full: median(50, full),
  rideSpectrum: median(100, () => fc.rideSpectrum(params, { roadClass: "C", speedMps: 20 })),
  rideVsSpeed: median(20, () => fc.rideVsSpeed(params, { roadClass: "C", speedsMps: Array.from({ length: 30 }, (_, i) => 2.8 + 1.3 * i) })),
  rideMap: median(3, () => fc.rideMap(params, { roadClass: "C", speedMps: 20, x: mapAxis("k2", 15000, 120000), y: mapAxis("c2", 300, 6000) })),
  // Control: an LQR design (14 states; 16 with a seat, coupled), and what a controller adds to the
  // calls it joins (skyhook: no design, only the closed loop's matrices and the actuators' outputs).
  lqrPaper: median(30, () => fc.lqrDesign(params, {})),
  lqrSeat: median(30, () => fc.lqrDesign(seat, {})),
  frfSkyhook: median(100, () => fc.frequencyResponse(params, { frequenciesHz: f1000, wheels, control: skyhook })),
  exactSkyhook: median(30, () => fc.transientResponse(params, { duration: 10, timeStep: 1e-3, method: "exact", wheels: pulse, control: skyhook })),
  rideSpectrumSkyhook: median(100, () => fc.rideSpectrum(params, { roadClass: "C", speedMps: 20, control: skyhook })),
};
const line = (label, ms) => console.log(`  ${label.padEnd(40)} ${ms.toFixed(4).padStart(9)}`);
console.log("wasm in Node (median ms)");
line("modal analysis (naturalModes)", results.modes);
line("matrix iteration with sweeping", results.iteration);
line("FRF, 1000 frequencies", results.frf);
line("transient 10 s at 1 ms, exact", results.exact);
line("transient 10 s at 1 ms, rk4", results.rk4);
line("full recompute (modes+FRF+exact)", results.full);
line("rideSpectrum, 400 frequencies + RMS", results.rideSpectrum);
line("rideVsSpeed, 30 speeds", results.rideVsSpeed);
line("rideMap, 40 × 40", results.rideMap);
line("LQR design, paper's car (14 states)", results.lqrPaper);
line("LQR design, car with a seat (16 states)", results.lqrSeat);
line("FRF, 1000 frequencies, skyhook", results.frfSkyhook);
line("transient 10 s at 1 ms, exact, skyhook", results.exactSkyhook);
line("rideSpectrum, skyhook", results.rideSpectrumSkyhook);
console.log("growth (median ms)");
for (const n of [250, 500, 1000, 2000, 4000]) {
  const f = grid(n);
  const t = median(30, () => fc.frequencyResponse(params, { frequenciesHz: f, wheels }));
  console.log(`  FRF ${String(n).padStart(5)} frequencies                  ${t.toFixed(4).padStart(9)}  (${(t * 1e3 / n).toFixed(2)} µs each)`);
}
for (const d of [2.5, 5, 10, 20, 40]) {
  const t = median(10, () => transient(d, "exact"));
  console.log(`  transient ${String(d / 1e-3).padStart(6)} steps, exact         ${t.toFixed(4).padStart(9)}  (${(t * 1e3 / (d / 1e-3)).toFixed(3)} µs each)`);
}
const size = fs.statSync(root + "www/pkg/fullcar_bg.wasm").size;
console.log(`wasm size ${(size / 1024).toFixed(1)} KiB`);
if (process.env.BENCH_JSON) fs.writeFileSync(process.env.BENCH_JSON, JSON.stringify({ ...results, wasmBytes: size }));
