// A seeded campaign of 100 000 hostile calls over every export of both modules, `new Car` and the
// Car's methods: revoked Proxies, Proxies whose traps throw, throwing getters at every depth,
// Float64Arrays with a lying or throwing own `length`, over detached buffers or behind a Proxy,
// null-prototype objects with unknown keys, huge sparse arrays, huge strings, deep and wide
// objects. Every refusal must be a plain `Error` with `field`, `value` and `expected`, its `field`
// a path the caller passed; no RuntimeError, no bare TypeError or RangeError. Afterwards the module
// must still reproduce the paper's table, and neither wasm memory nor the externref table may have
// grown over the run (after a warm-up that has met every kind of input once and made the largest
// answers the campaign can get, so that the memory has reached its working size).
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as solver from "../../www/pkg/fullcar.js";
import * as text from "../../www/pkg/fullcar_text.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
const solverWasm = solver.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });
const textWasm = text.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_text_bg.wasm") });
const fc = { ...solver, ...text };
const CALLS = 100_000;

// Deterministic generator (mulberry32) so that a failure can be replayed.
function rng(seed) {
  return () => {
    seed |= 0; seed = (seed + 0x6d2b79f5) | 0;
    let t = Math.imul(seed ^ (seed >>> 15), 1 | seed);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}
const random = rng(17);
const pick = (list) => list[Math.floor(random() * list.length)];

const trap = () => { throw new Error("trap"); };
const allTraps = { get: trap, ownKeys: trap, getOwnPropertyDescriptor: trap, has: trap, getPrototypeOf: trap };
function revoked(target) {
  const { proxy, revoke } = Proxy.revocable(target, {});
  revoke();
  return proxy;
}
function detached(length) {
  const buffer = new ArrayBuffer(8 * length);
  const view = new Float64Array(buffer);
  structuredClone(buffer, { transfer: [buffer] });
  return view;
}
function lying(length) {
  const a = new Float64Array([1, 2]);
  Object.defineProperty(a, "length", { value: length });
  return a;
}
function nested(depth) {
  let o = { a: 1 };
  for (let i = 0; i < depth; i++) o = { a: o };
  return o;
}
function wide(keys) {
  return Object.fromEntries(Array.from({ length: keys }, (_, i) => [`k${i}`, i]));
}
function sparse(length) {
  const a = [];
  a.length = length;
  return a;
}

/** Hostile values, each made fresh (a detached buffer or a revoked Proxy is used once). */
const hostile = [
  () => revoked({}),
  () => revoked([1, 2]),
  () => revoked(new Float64Array(2)),
  () => new Proxy({}, allTraps),
  () => new Proxy([1, 2, 3], { get: trap }),
  () => new Proxy([1, 2], { ownKeys: trap }),
  () => new Proxy({ amplitude: 0.01 }, { getOwnPropertyDescriptor: trap }),
  () => Object.defineProperty({}, "amplitude", { get: trap, enumerable: true }),
  () => Object.defineProperty([1, 2], 1, { get: trap }),
  () => lying(1000),
  () => lying(-1),
  () => Object.defineProperty(new Float64Array([1, 2]), "length", { get: trap }),
  () => Object.defineProperty(new Float64Array([1, 2]), "byteLength", { value: 8000 }),
  () => detached(3),
  () => detached(0),
  () => new Proxy(new Float64Array(3), {}),
  () => Object.setPrototypeOf({ length: 3 }, Float64Array.prototype),
  () => Object.assign(Object.create(null), { k_2: 1, metod: "rk4" }),
  () => Object.create(null),
  () => sparse(2 ** 32 - 1),
  () => sparse(100_001),
  () => sparse(5),
  () => new Float64Array(100_001),
  () => "x".repeat(200_000),
  () => 10n,
  () => Symbol("s"),
  () => () => 1,
  () => new Int32Array(3),
  () => new BigInt64Array(2),
  () => new DataView(new ArrayBuffer(8)),
  () => nested(40),
  () => wide(200),
  () => new Date(0),
  () => new Map([[1, 2]]),
  () => new Number(3),
  () => ({ valueOf: trap, toString: trap }),
  () => ({ [Symbol.toPrimitive]: trap }),
  () => NaN, () => -Infinity, () => 1e308, () => -0, () => null, () => undefined, () => "", () => true,
];

// The valid inputs the mutations start from: cheap to compute when a mutation leaves them valid.
const d = fc.defaultParameters();
const wheels = () => ({ y1: { amplitude: 0.01, phaseDeg: 10 }, y3: { amplitude: 0.01 } });
const templates = {
  matrixIteration: () => ({ tolerance: 1e-6, maxIterations: 50 }),
  frequencyResponse: () => ({ frequenciesHz: [0.5, 1.8, 11], wheels: wheels() }),
  frequencyResponseRk4: () => ({ frequenciesHz: [20], wheels: wheels() }),
  forcedShape: () => ({ frequencyHz: 2, wheels: wheels() }),
  roadSpeedResponse: () => ({ wavelength: 5, speedsMps: [5, 10], amplitude: 0.01, tracks: "antiPhase" }),
  transientResponse: () => ({
    duration: 0.05, timeStep: 2e-3, method: pick(["exact", "rk4"]),
    wheels: { y1: { kind: "halfSine", height: 0.05, duration: 0.02 }, y2: [{ kind: "step", height: 0.01, delay: 0.01 }, { kind: "impulse", velocity: 1, width: 1e-3 }] },
    ...(random() < 0.5 ? { road: random() < 0.5 ? { kind: "bump", length: 0.5, height: 0.05, speed: 10, sides: "left", shape: "pulse" } : { kind: "iso8608", roadClass: "C", speed: 20, seed: 3 } } : {}),
    initial: { displacement: [0, 0, 0.01, 0, 0, 0, 0] },
  }),
};

/** Every path in a plain template, in the notation of the errors ("wheels.y1[0].height"). */
function pathsOf(value, path, out) {
  out.add(path);
  if (Array.isArray(value)) value.forEach((v, i) => pathsOf(v, `${path}[${i}]`, out));
  else if (value && typeof value === "object") for (const [k, v] of Object.entries(value)) pathsOf(v, path ? `${path}.${k}` : k, out);
  return out;
}

/** The containers of a template with their paths, to choose where to strike. */
function containers(value, path, out) {
  if (value && typeof value === "object") {
    out.push([value, path]);
    for (const [k, v] of Object.entries(value)) containers(v, Array.isArray(value) ? `${path}[${k}]` : path ? `${path}.${k}` : k, out);
  }
  return out;
}

const join = (path, key, isArray) => (isArray ? `${path}[${key}]` : path ? `${path}.${key}` : String(key));

/**
 * One hostile input from a template: returns { value, paths, leaves } where `paths` are the
 * paths the caller wrote and `leaves` the paths holding a hostile value (errors may name a path
 * inside one).
 */
function strike(template, rootName) {
  const paths = pathsOf(template, "", new Set());
  const leaves = new Set();
  if (random() < 0.06) {
    leaves.add("");
    return { value: pick(hostile)(), paths, leaves };
  }
  const [container, path] = pick(containers(template, "", []));
  const isArray = Array.isArray(container);
  const keys = Object.keys(container);
  const key = keys.length && random() < 0.85 ? pick(keys) : isArray ? container.length : pick(["typo", "k_2", "__proto__", "constructor"]);
  const where = join(path, key, isArray);
  const r = random();
  if (r < 0.6) {
    container[key] = pick(hostile)();
    paths.add(where);
    leaves.add(where);
  } else if (r < 0.72) {
    Object.defineProperty(container, key, { get: trap, enumerable: true, configurable: true });
    paths.add(where);
  } else if (r < 0.8) {
    delete container[key];
  } else if (r < 0.9 && !isArray) {
    // The same object without a prototype, with one key the model does not know.
    const bare = Object.assign(Object.create(null), container, { typo: 1 });
    paths.add(join(path, "typo", false));
    return { value: replace(template, container, bare), paths, leaves };
  } else {
    // A Proxy that passes everything through: the input stays what it was.
    return { value: replace(template, container, new Proxy(container, {})), paths, leaves };
  }
  return { value: template, paths, leaves };
}

/** The template with one container swapped for another object. */
function replace(template, old, substitute) {
  if (template === old) return substitute;
  for (const [c] of containers(template, "", [])) {
    for (const k of Object.keys(c)) if (c[k] === old) c[k] = substitute;
  }
  return template;
}

const car = new fc.Car(d);
const withParams = ["validateParameters", "systemMatrices", "naturalModes", "dampedModes", "reducedModels", "derivation", "symbolicMatrices", "newCar"];
const noInput = ["defaultParameters", "modelInfo", "presets", "transientPresets", "errata"];
const withOptions = Object.keys(templates);

/** One generated call: the thunk, and the paths its arguments hold. */
function generate() {
  const r = random();
  if (r < 0.04) {
    const name = pick(noInput);
    return { name, call: () => fc[name](pick(hostile)(), pick(hostile)()), paths: new Set(), leaves: new Set() };
  }
  if (r < 0.3) {
    const name = pick(withParams);
    const { value, paths, leaves } = strike({ ...d }, "params");
    const call = name === "newCar" ? () => new fc.Car(value).free() : () => fc[name](value);
    return { name, call, paths, leaves };
  }
  // The RK4 cross-check runs to steady state, milliseconds per answer: a third as often as the rest.
  let name = pick(withOptions);
  if (name === "frequencyResponseRk4" && random() < 2 / 3) name = pick(withOptions.filter((n) => n !== name));
  const onCar = random() < 0.4;
  if (!onCar && random() < 0.25) {
    const { value, paths, leaves } = strike({ ...d }, "params");
    return { name, call: () => fc[name](value, templates[name]()), paths, leaves };
  }
  const { value, paths, leaves } = strike(templates[name](), "options");
  return { name: onCar ? `car.${name}` : name, call: onCar ? () => car[name](value) : () => fc[name](d, value), paths, leaves };
}

/** Whether an error's field is a path of the caller's input. */
function passedPath(e, paths, leaves) {
  if (e.field === "params" || e.field === "options" || paths.has(e.field)) return true;
  for (const leaf of leaves) {
    if (leaf === "" || e.field.startsWith(`${leaf}.`) || e.field.startsWith(`${leaf}[`)) return true;
  }
  // A required field the caller left out is named where it belongs: at the top, or in an object
  // the caller passed.
  if (e.value !== "missing") return false;
  const parent = e.field.replace(/(\.[^.[\]]+|\[\d+\])$/, "");
  return parent === e.field || paths.has(parent);
}

const usage = () => [solverWasm.memory.buffer.byteLength, solverWasm.__wbindgen_externrefs.length, textWasm.memory.buffer.byteLength, textWasm.__wbindgen_externrefs.length];

test(`${CALLS} hostile calls: every refusal is a structured Error naming a path, and the module lives on unchanged`, () => {
  // Warm-up: every hostile value once at every export's top level, so the largest inputs have
  // been met before the measurement starts.
  for (const make of hostile) {
    for (const name of [...withParams.filter((n) => n !== "newCar"), ...withOptions]) {
      try { withOptions.includes(name) ? fc[name](d, make()) : fc[name](make()); } catch { /* refusals are checked below */ }
      // And inside a whole car (24 keys), where a struck value is read beside all the others.
      try { withOptions.includes(name) ? fc[name]({ ...d, bs: make() }, templates[name]()) : fc[name]({ ...d, bs: make() }); } catch { /* likewise */ }
    }
  }
  // And the largest answers the campaign can get: each template as it is, and the RK4 cross-check
  // (whose run to steady state is longest with the least damping) with each damper at zero (-0 is
  // among the hostile values) and at the lowest frequencies a lying Float64Array leaves (its two
  // real values, 1 and 2 Hz).
  for (const name of noInput) fc[name]();
  for (const name of withParams.filter((n) => n !== "newCar")) fc[name](d);
  // A struck car may switch on any of the model's extensions (a value of 1 for kr1, e or ms), each
  // with a model and texts of its own, built once: meet every combination, and the largest answers
  // (eight coordinates, one coupled group) of every analysis, before the measurement.
  const switches = fc.modelInfo().parameters.filter((p) => p.optional && !["ks", "cs"].includes(p.name)).map((p) => p.name);
  for (let mask = 0; mask < 1 << switches.length; mask++) {
    const p = { ...d };
    switches.forEach((name, i) => { p[name] = mask & (1 << i) ? 1 : 0; });
    for (const name of withParams.filter((n) => n !== "newCar")) try { fc[name](p); } catch { /* a refusal is fine here */ }
  }
  const extended = Object.fromEntries(switches.map((name) => [name, 1]));
  for (const name of withOptions) for (let i = 0; i < 4; i++) try { fc[name]({ ...d, ...extended }, templates[name]()); } catch { /* likewise */ }
  for (const name of withOptions) for (let i = 0; i < 4; i++) fc[name](d, templates[name]());
  for (const p of [d, { ...d, c1: 0 }, { ...d, c2: 0 }, { ...d, c3: 0 }]) {
    for (const frequenciesHz of [[20], [1, 2]]) fc.frequencyResponseRk4(p, { frequenciesHz, wheels: wheels() });
  }
  // The campaign's first calls finish the warm-up: a car it strikes may switch on an extension
  // whose larger answers (and the strings they name) the module meets there for the first time,
  // raising the externref table's high-water mark once; from then on nothing may grow.
  const WARM = 2000;
  let started = usage();
  const t0 = performance.now();
  const tally = { answered: 0, refused: 0 };
  const byName = {};
  for (let i = 0; i < CALLS; i++) {
    if (i === WARM) started = usage();
    const { name, call, paths, leaves } = generate();
    byName[name] = (byName[name] ?? 0) + 1;
    try {
      call();
      tally.answered++;
    } catch (e) {
      tally.refused++;
      const where = `call ${i} (${name})`;
      assert.ok(!(e instanceof WebAssembly.RuntimeError), `${where}: RuntimeError ${e?.message}`);
      assert.ok(e instanceof Error && e.constructor === Error, `${where}: threw ${e?.constructor?.name ?? typeof e}: ${e?.message ?? e}`);
      for (const key of ["field", "value", "expected"]) assert.equal(typeof e[key], "string", `${where}: ${key} missing (${e.message})`);
      assert.ok(passedPath(e, paths, leaves), `${where}: field ${JSON.stringify(e.field)} is not a path the caller passed (${e.message}; paths ${[...paths].join(" ")})`);
      assert.ok(!/unreachable|panicked|RuntimeError/i.test(e.message), `${where}: ${e.message}`);
    }
  }
  const seconds = (performance.now() - t0) / 1000;
  const ended = usage();
  console.log(`hostile: ${CALLS} calls in ${seconds.toFixed(1)} s, ${tally.refused} refused, ${tally.answered} answered; memory and externref tables [solver, text] ${started} → ${ended}`);
  console.log(`hostile: calls per export ${JSON.stringify(byName)}`);
  assert.deepEqual(ended, started, "neither module's memory nor its externref table grew");
  // Paper, section 3: 1.795, 3.869, 11.290, 11.446 Hz (group 1) and 2.129, 18.873, 18.904 Hz (group 2).
  const paper = { "1.1": 1.795, "1.2": 3.869, "1.3": 11.290, "1.4": 11.446, "2.1": 2.129, "2.2": 18.873, "2.3": 18.904 };
  const modes = fc.naturalModes(fc.defaultParameters());
  assert.equal(modes.length, 7);
  for (const m of modes) assert.ok(Math.abs(m.frequencyHz - paper[m.id]) / paper[m.id] < 2e-3, `${m.id}: ${m.frequencyHz} Hz`);
  assert.ok(tally.answered > 1000 && tally.refused > 50_000, "the campaign both answered and refused");
  car.free();
});
