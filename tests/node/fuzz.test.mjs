// Fuzz test of the JS boundary: thousands of generated bad (and some good) inputs thrown at every
// export. Each call must return finite numbers or throw an Error that says what is wrong; no call
// may kill the module (a Rust panic would make every later call fail), hang, or allocate without
// bound. Afterwards the module must still answer correctly.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as solver from "../../www/pkg/fullcar.js";
import * as text from "../../www/pkg/fullcar_text.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
solver.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });
text.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_text_bg.wasm") });
// The two modules' exports do not overlap, so one namespace holds them all.
const fc = { ...solver, ...text };

// Deterministic generator (mulberry32) so that a failure can be replayed.
function rng(seed) {
  return () => {
    seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const random = rng(2026);
const pick = (list) => list[Math.floor(random() * list.length)];

const nasty = [
  undefined, null, NaN, Infinity, -Infinity, 0, -0, -1, 1e308, -1e308, 5e-324, 1e12, 2 ** 53, "1", "", "abc",
  "<img src=x onerror=alert(1)>", true, false, [], [1, 2], {}, { valueOf: () => 3 }, () => 1, Symbol.iterator.description,
  new Float64Array(3), 1e-12, 0.5, 3, 100,
];
const value = () => (random() < 0.5 ? pick(nasty) : (random() - 0.5) * 10 ** Math.floor(random() * 12 - 4));

const defaults = fc.defaultParameters();
function params() {
  const p = { ...defaults };
  const r = random();
  if (r < 0.6) p[pick(Object.keys(p))] = value();
  else if (r < 0.7) delete p[pick(Object.keys(p))];
  else if (r < 0.8) p[pick(["m4", "k_2", "__proto__", "constructor", "x"])] = value();
  else if (r < 0.9) return pick(nasty);
  return p;
}
const wheelNames = ["y1", "y2", "y3", "y4", "y5", "front"];
function harmonicWheels() {
  if (random() < 0.15) return pick(nasty);
  const w = {};
  const n = Math.floor(random() * 3);
  for (let i = 0; i < n; i++) w[pick(wheelNames)] = random() < 0.2 ? pick(nasty) : { amplitude: value(), phaseDeg: value() };
  return w;
}
const kinds = ["step", "pulse", "halfSine", "harmonic", "impulse", "bogus", undefined, 3];
function signal() {
  if (random() < 0.1) return pick(nasty);
  return { kind: pick(kinds), height: value(), duration: value(), delay: value(), amplitude: value(), frequencyHz: value(), phaseDeg: value(), velocity: value(), width: value() };
}
function signals() {
  if (random() < 0.1) return pick(nasty);
  const w = {};
  for (let i = 0; i < 2; i++) {
    const s = random() < 0.3 ? Array.from({ length: Math.floor(random() * 4) }, signal) : signal();
    w[pick(wheelNames)] = s;
  }
  return w;
}
function frequencies() {
  const r = random();
  if (r < 0.2) return pick(nasty);
  if (r < 0.3) return { length: 1e9 };
  if (r < 0.35) return new Float64Array(200001);
  return Array.from({ length: Math.floor(random() * 6) }, value);
}
function road() {
  if (random() < 0.2) return pick(nasty);
  return random() < 0.5
    ? { kind: "bump", length: value(), height: value(), speed: value(), sides: pick(["both", "left", "up", undefined]), shape: pick(["pulse", "halfSine", "x"]) }
    : { kind: pick(["iso8608", "mars"]), roadClass: pick(["A", "C", "H", "Z", "", "CC", 3]), speed: value(), seed: value() };
}
function transientOptions() {
  if (random() < 0.1) return pick(nasty);
  const o = { duration: random() < 0.5 ? value() : random() * 2, timeStep: random() < 0.5 ? value() : 1e-3 * (1 + random() * 10), method: pick(["rk4", "exact", "euler", undefined, 1]) };
  if (random() < 0.7) o.wheels = signals();
  if (random() < 0.3) o.road = road();
  if (random() < 0.2) o.initial = { displacement: pick([[0, 0, 0, 0, 0, 0, 0], [1], value(), Array(7).fill(value())]), velocity: value() };
  if (random() < 0.1) o[pick(["durations", "dt"])] = 1;
  return o;
}

const calls = {
  defaultParameters: () => fc.defaultParameters(),
  modelInfo: () => fc.modelInfo(),
  presets: () => fc.presets(),
  transientPresets: () => fc.transientPresets(),
  errata: () => fc.errata(),
  symbolicMatrices: () => fc.symbolicMatrices(),
  systemMatrices: () => fc.systemMatrices(params()),
  naturalModes: () => fc.naturalModes(params()),
  dampedModes: () => fc.dampedModes(params()),
  reducedModels: () => fc.reducedModels(params()),
  derivation: () => fc.derivation(params()),
  matrixIteration: () => fc.matrixIteration(params(), random() < 0.5 ? undefined : { tolerance: value(), maxIterations: value() }),
  frequencyResponse: () => fc.frequencyResponse(params(), random() < 0.1 ? pick(nasty) : { frequenciesHz: frequencies(), wheels: harmonicWheels() }),
  frequencyResponseRk4: () => fc.frequencyResponseRk4(random() < 0.5 ? defaults : params(), { frequenciesHz: random() < 0.5 ? [1 + random() * 5] : frequencies(), wheels: harmonicWheels() }),
  forcedShape: () => fc.forcedShape(params(), random() < 0.1 ? pick(nasty) : { frequencyHz: value(), wheels: harmonicWheels() }),
  roadSpeedResponse: () => fc.roadSpeedResponse(params(), random() < 0.1 ? pick(nasty) : { wavelength: value(), speedsMps: frequencies(), amplitude: value(), tracks: pick(["inPhase", "antiPhase", "rightOnly", "sideways"]) }),
  transientResponse: () => fc.transientResponse(random() < 0.5 ? defaults : params(), transientOptions()),
};

/** Every number reachable in a result is finite, except the FRF's documented unbounded markers. */
function checkFinite(result, path, allowInfinity) {
  if (typeof result === "number") {
    assert.ok(!Number.isNaN(result), `NaN at ${path}`);
    if (!allowInfinity) assert.ok(Number.isFinite(result), `non-finite ${result} at ${path}`);
  } else if (ArrayBuffer.isView(result)) {
    for (let i = 0; i < result.length; i += Math.max(1, Math.floor(result.length / 64))) checkFinite(result[i], `${path}[${i}]`, allowInfinity);
  } else if (Array.isArray(result)) {
    result.forEach((v, i) => checkFinite(v, `${path}[${i}]`, allowInfinity));
  } else if (result && typeof result === "object") {
    for (const [k, v] of Object.entries(result)) checkFinite(v, `${path}.${k}`, allowInfinity);
  }
}

test("thousands of generated inputs never break the module", () => {
  let tried = 0;
  let rejected = 0;
  const perCall = 400;
  for (const [name, call] of Object.entries(calls)) {
    const rounds = name === "frequencyResponseRk4" || name === "transientResponse" || name === "derivation" ? perCall / 4 : perCall;
    for (let i = 0; i < rounds; i++) {
      tried++;
      let result;
      try {
        result = call();
      } catch (e) {
        rejected++;
        assert.ok(e instanceof Error, `${name} threw a non-Error: ${e}`);
        assert.ok(e.message.length > 10 && !/unreachable|RuntimeError|panicked/i.test(e.message), `${name}: unhelpful message ${e.message}`);
        continue;
      }
      // Unbounded FRF amplitudes (undamped resonance) are reported as +Infinity with `unbounded`.
      checkFinite(result, name, name === "frequencyResponse" || name === "roadSpeedResponse" || name === "forcedShape");
    }
  }
  // The module is alive and right: the paper's fundamental, 1.795 Hz within 0.2 %.
  const modes = fc.naturalModes(fc.defaultParameters());
  assert.ok(Math.abs(modes[0].frequencyHz - 1.795) / 1.795 < 2e-3);
  console.log(`fuzz: ${tried} calls, ${rejected} rejected with an Error, ${tried - rejected} answered`);
  assert.ok(tried >= 4000);
});

test("error messages name the offending field", () => {
  const cases = [
    [() => fc.naturalModes({ ...defaults, m3: -5 }), "m3"],
    [() => fc.naturalModes({ ...defaults, B: "wide" }), "B"],
    [() => fc.frequencyResponse(defaults, { frequenciesHz: [1, NaN], wheels: { y1: { amplitude: 0.01 } } }), "frequenciesHz[1]"],
    [() => fc.frequencyResponse(defaults, { frequenciesHz: [1], wheels: { y9: { amplitude: 0.01 } } }), "y9"],
    [() => fc.transientResponse(defaults, { duration: 1, timeStep: 1e-3, wheels: { y2: { kind: "pulse", height: 0.1, duration: -1 } } }), "wheels.y2.duration"],
    [() => fc.transientResponse(defaults, { duration: 1e12, timeStep: 1 }), "duration"],
    [() => fc.transientResponse(defaults, { duration: 100, timeStep: 1e-6 }), "timeStep"],
    [() => fc.roadSpeedResponse(defaults, { wavelength: 0, speedsMps: [10] }), "wavelength"],
  ];
  for (const [call, field] of cases) {
    assert.throws(call, (e) => e instanceof Error && e.message.includes(field), `expected a message naming ${field}`);
  }
});

test("hostile objects: throwing proxies, getters and huge sparse arrays are refused, and the module lives", () => {
  const trap = () => { throw new Error("trap"); };
  const proxy = new Proxy({}, { ownKeys: trap, get: trap, getOwnPropertyDescriptor: trap });
  const getter = Object.defineProperty({ ...defaults }, "k2", { get: trap, enumerable: true });
  const sparse = [];
  sparse.length = 2 ** 32 - 1;
  const wheels = { y1: { amplitude: 0.01 } };
  const calls = [
    () => fc.naturalModes(proxy),
    () => fc.naturalModes(getter),
    () => fc.frequencyResponse(defaults, proxy),
    () => fc.frequencyResponse(defaults, { frequenciesHz: sparse, wheels }),
    () => fc.frequencyResponse(defaults, { frequenciesHz: new Proxy([1, 2], { get: trap }), wheels }),
    () => fc.roadSpeedResponse(defaults, { wavelength: 5, speedsMps: sparse }),
    () => fc.transientResponse(defaults, { duration: 1, timeStep: 1e-3, wheels: { y1: sparse } }),
    () => fc.transientResponse(defaults, { duration: 1, timeStep: 1e-3, initial: { displacement: sparse } }),
    () => fc.frequencyResponse(defaults, { frequenciesHz: new BigInt64Array(3), wheels }),
  ];
  for (const call of calls) {
    const started = performance.now();
    assert.throws(call, (e) => e instanceof Error, String(call));
    assert.ok(performance.now() - started < 1000, `refused at once: ${call}`);
  }
  assert.ok(Math.abs(fc.naturalModes(defaults)[0].frequencyHz - 1.795) / 1.795 < 2e-3);
});
