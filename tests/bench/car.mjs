// The cost of building a car at the boundary: each export per call with the parameters (a new car
// every call) against the same analysis on a `Car` built once, and the number of properties each
// call reads from its arguments (counted by Proxy traps). Measures only; asserts nothing.
//   node tests/bench/car.mjs [path/to/pkg]   (default www/pkg)
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = fileURLToPath(new URL("../../", import.meta.url));
const pkg = path.resolve(process.argv[2] ?? path.join(root, "www/pkg"));
const fc = await import(pathToFileURL(path.join(pkg, "fullcar.js")));
fc.initSync({ module: fs.readFileSync(path.join(pkg, "fullcar_bg.wasm")) });

const params = fc.defaultParameters();
const wheels = { y1: { amplitude: 0.01, phaseDeg: 0 } };
const options = {
  systemMatrices: undefined,
  naturalModes: undefined,
  dampedModes: undefined,
  reducedModels: undefined,
  matrixIteration: { tolerance: 1e-8 },
  frequencyResponse: { frequenciesHz: Array.from({ length: 200 }, (_, i) => 0.1 + i * 0.1), wheels },
  forcedShape: { frequencyHz: 2, wheels },
  roadSpeedResponse: { wavelength: 5, speedsMps: Array.from({ length: 100 }, (_, i) => 0.5 + i * 0.5) },
  transientResponse: { duration: 1, timeStep: 1e-3, method: "exact", wheels: { y1: { kind: "halfSine", height: 0.05, duration: 0.1 } } },
};

/** Median time per call, µs, of `fn` over rounds of about 100 ms. */
function time(fn) {
  for (let i = 0; i < 5; i++) fn();
  let n = 1;
  for (let t0 = performance.now(); performance.now() - t0 < 20; n *= 2) for (let i = 0; i < n; i++) fn();
  const rounds = [];
  for (let r = 0; r < 7; r++) {
    const t0 = performance.now();
    for (let i = 0; i < n; i++) fn();
    rounds.push(((performance.now() - t0) * 1000) / n);
  }
  return rounds.sort((a, b) => a - b)[3];
}

/** A proxy over a value, nested, counting every read its traps see. */
function counted(value, counter) {
  if (value === null || typeof value !== "object" || ArrayBuffer.isView(value)) return value;
  return new Proxy(value, {
    get(target, key, receiver) { counter.reads++; return counted(Reflect.get(target, key, receiver), counter); },
    ownKeys(target) { counter.keys++; return Reflect.ownKeys(target); },
    getOwnPropertyDescriptor(target, key) { counter.descriptors++; return Reflect.getOwnPropertyDescriptor(target, key); },
  });
}

const rows = [];
const car = typeof fc.Car === "function" ? new fc.Car(params) : null;
for (const [name, opts] of Object.entries(options)) {
  const call = () => (opts === undefined ? fc[name](params) : fc[name](params, opts));
  const counter = { reads: 0, keys: 0, descriptors: 0 };
  try { opts === undefined ? fc[name](counted(params, counter)) : fc[name](counted(params, counter), counted(opts, counter)); } catch (e) { counter.error = e.message; }
  const row = { call: name, perCallUs: time(call), reads: counter.reads, ownKeys: counter.keys, descriptors: counter.descriptors };
  if (car) row.carMethodUs = time(() => (opts === undefined ? car[name]() : car[name](opts)));
  rows.push(row);
}
if (car) rows.push({ call: "new Car(params)", perCallUs: time(() => new fc.Car(params).free()) });
console.log(`pkg: ${path.relative(root, pkg) || pkg}`);
console.table(rows.map((r) => ({ ...r, perCallUs: r.perCallUs.toFixed(1), carMethodUs: r.carMethodUs?.toFixed(1) })));
