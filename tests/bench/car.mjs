// The cost of building a car at the boundary: each export per call with the parameters (a new car
// every call) against the same analysis on a `Car` built once, and the number of properties each
// call reads from its arguments (counted by Proxy traps). Measures only; asserts nothing.
//   node tests/bench/car.mjs [pkg …]   (default www/pkg; BENCH_JSON=file also writes the rows)
// Given several builds (say one of an older commit), it loads each into the same process and
// alternates their timed rounds, so that a busy machine slows them alike.
import fs from "node:fs";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const root = fileURLToPath(new URL("../../", import.meta.url));
const dirs = (process.argv.length > 2 ? process.argv.slice(2) : [path.join(root, "www/pkg")]).map((d) => path.resolve(d));
const builds = [];
for (const dir of dirs) {
  const fc = await import(pathToFileURL(path.join(dir, "fullcar.js")));
  fc.initSync({ module: fs.readFileSync(path.join(dir, "fullcar_bg.wasm")) });
  builds.push({ dir, fc, label: path.relative(root, dir) || dir });
}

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

/** Median time per call, µs, of each function, their rounds of about 30 ms alternating. */
function time(fns) {
  const counts = fns.map((fn) => {
    for (let i = 0; i < 20; i++) fn();
    let n = 1;
    for (let t0 = performance.now(); performance.now() - t0 < 30; n *= 2) for (let i = 0; i < n; i++) fn();
    return n;
  });
  const rounds = fns.map(() => []);
  for (let r = 0; r < 9; r++) {
    fns.forEach((fn, k) => {
      const t0 = performance.now();
      for (let i = 0; i < counts[k]; i++) fn();
      rounds[k].push(((performance.now() - t0) * 1000) / counts[k]);
    });
  }
  return rounds.map((times) => times.sort((a, b) => a - b)[4]);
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
for (const [name, opts] of Object.entries(options)) {
  const row = { call: name };
  const calls = builds.map(({ fc }) => {
    const params = fc.defaultParameters();
    return () => (opts === undefined ? fc[name](params) : fc[name](params, opts));
  });
  const cars = builds.map(({ fc }) => (typeof fc.Car === "function" ? new fc.Car(fc.defaultParameters()) : null));
  const methods = cars.map((car) => car && (() => (opts === undefined ? car[name]() : car[name](opts))));
  const timed = time([...calls, ...methods.filter(Boolean)]);
  builds.forEach(({ fc, label }, k) => {
    const counter = { reads: 0, keys: 0, descriptors: 0 };
    const params = counted(fc.defaultParameters(), counter);
    opts === undefined ? fc[name](params) : fc[name](params, counted(opts, counter));
    row[`${label} µs`] = timed[k].toFixed(1);
    row[`${label} reads`] = `${counter.reads} get, ${counter.keys} ownKeys, ${counter.descriptors} descriptors`;
  });
  let m = builds.length;
  builds.forEach(({ label }, k) => { if (methods[k]) row[`${label} car.${name}() µs`] = timed[m++].toFixed(1); });
  cars.forEach((car) => car?.free());
  rows.push(row);
}
for (const { fc, label } of builds) {
  if (typeof fc.Car !== "function") continue;
  const params = fc.defaultParameters();
  const [built, validated] = time([() => new fc.Car(params).free(), () => fc.validateParameters(params)]);
  rows.push({ call: "new Car(params).free()", [`${label} µs`]: built.toFixed(1) }, { call: "validateParameters(params)", [`${label} µs`]: validated.toFixed(1) });
}
// One slider tick of the page with the panels that compute numbers: the parameters validated,
// then each panel's computation. As functional calls every one builds its own car (eleven in
// all); with a Car, one car serves them all and its modes are computed once.
const tick = {
  functional: (fc, p) => {
    fc.systemMatrices(p);
    fc.systemMatrices(p);
    fc.naturalModes(p);
    fc.dampedModes(p);
    fc.matrixIteration(p, {});
    fc.reducedModels(p);
    fc.naturalModes(p);
    fc.frequencyResponse(p, options.frequencyResponse);
    fc.naturalModes(p);
    fc.roadSpeedResponse(p, options.roadSpeedResponse);
    fc.transientResponse(p, options.transientResponse);
  },
  car: (fc, p) => {
    const car = new fc.Car(p);
    car.systemMatrices();
    car.naturalModes();
    car.dampedModes();
    car.matrixIteration({});
    car.reducedModels();
    car.naturalModes();
    car.frequencyResponse(options.frequencyResponse);
    car.naturalModes();
    car.roadSpeedResponse(options.roadSpeedResponse);
    car.transientResponse(options.transientResponse);
    car.free();
  },
};
const ticks = [];
for (const { fc, label } of builds) {
  ticks.push([`${label}: tick, functional calls`, () => tick.functional(fc, fc.defaultParameters())]);
  if (typeof fc.Car === "function") ticks.push([`${label}: tick, one Car`, () => tick.car(fc, fc.defaultParameters())]);
}
const tickTimes = time(ticks.map(([, fn]) => fn));
ticks.forEach(([what], k) => rows.push({ call: what, "µs": tickTimes[k].toFixed(1) }));
if (process.env.BENCH_JSON) fs.writeFileSync(process.env.BENCH_JSON, JSON.stringify(rows, null, 1));
for (const row of rows) console.log(JSON.stringify(row));
