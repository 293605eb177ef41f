// Structured errors and the Car class: every export of both modules (and `new Car`) refuses bad
// input with an Error whose own `field` is the path the caller wrote, beside `value`, `expected`
// and `kind`; a Car's methods answer exactly what the functional exports answer; and one mode has
// one id and label in every result that names it.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as solver from "../../www/pkg/fullcar.js";
import * as text from "../../www/pkg/fullcar_text.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
solver.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });
text.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_text_bg.wasm") });
const fc = { ...solver, ...text };
const d = fc.defaultParameters();
const wheels = { y1: { amplitude: 0.01 } };
const pulse = (duration) => ({ kind: "pulse", height: 0.1, duration });

/** Runs `call`, which must throw a structured Error; returns it. */
function refusal(call, label) {
  try {
    call();
  } catch (e) {
    assert.ok(e instanceof Error && e.constructor === Error, `${label}: threw ${e?.constructor?.name}: ${e}`);
    for (const key of ["field", "value", "expected", "kind"]) {
      assert.equal(typeof e[key], "string", `${label}: ${key} is ${typeof e[key]} (${e.message})`);
      assert.ok(Object.hasOwn(e, key), `${label}: ${key} is an own property`);
    }
    // The four kinds of refusal, and the solver's named limits (an option refused by one of them).
    assert.ok(["parameter", "unknownField", "option", "numerical", "rk4StepLimit", "exactAccuracy"].includes(e.kind), `${label}: kind ${e.kind}`);
    return e;
  }
  assert.fail(`${label}: answered instead of refusing`);
}

// [label, call, field, kind]: the field is exactly what the caller wrote.
const params = (name) => [
  [`${name}: a bad parameter`, (p) => p({ ...d, m3: -1 }), "m3", "parameter"],
  [`${name}: a parameter of the wrong type`, (p) => p({ ...d, B: "wide" }), "B", "parameter"],
  [`${name}: a missing parameter`, (p) => { const q = { ...d }; delete q.m2; return p(q); }, "m2", "parameter"],
  [`${name}: an unknown parameter`, (p) => p({ ...d, k_2: 6e4 }), "k_2", "unknownField"],
  [`${name}: an unknown parameter on a null-prototype object`, (p) => p(Object.assign(Object.create(null), d, { k_2: 6e4 })), "k_2", "unknownField"],
  [`${name}: not an object`, (p) => p("car"), "params", "option"],
  [`${name}: a throwing getter`, (p) => p(Object.defineProperty({ ...d }, "k2", { get() { throw new Error("trap"); }, enumerable: true })), "k2", "parameter"],
];

const withParams = {
  validateParameters: (p) => fc.validateParameters(p),
  newCar: (p) => new fc.Car(p),
  systemMatrices: (p) => fc.systemMatrices(p),
  naturalModes: (p) => fc.naturalModes(p),
  dampedModes: (p) => fc.dampedModes(p),
  reducedModels: (p) => fc.reducedModels(p),
  derivation: (p) => fc.derivation(p),
  matrixIteration: (p) => fc.matrixIteration(p, { maxIterations: 10 }),
  frequencyResponse: (p) => fc.frequencyResponse(p, { frequenciesHz: [1], wheels }),
  frequencyResponseRk4: (p) => fc.frequencyResponseRk4(p, { frequenciesHz: [20], wheels }),
  forcedShape: (p) => fc.forcedShape(p, { frequencyHz: 2, wheels }),
  roadSpeedResponse: (p) => fc.roadSpeedResponse(p, { wavelength: 5, speedsMps: [10] }),
  transientResponse: (p) => fc.transientResponse(p, { duration: 0.05, timeStep: 1e-3 }),
  rideSpectrum: (p) => fc.rideSpectrum(p, { roadClass: "C", speedMps: 20 }),
  rideVsSpeed: (p) => fc.rideVsSpeed(p, { roadClass: "C", speedsMps: [20] }),
  rideMap: (p) => fc.rideMap(p, { roadClass: "C", speedMps: 20, x: { name: "k2", values: [5e4] }, y: { name: "c2", values: [2000] } }),
};

const car = new fc.Car(d);
// Each options-taking call, functional and as a method, with options the caller got wrong.
const withOptions = {
  matrixIteration: [
    [{ maxIterations: 0 }, "maxIterations"],
    [{ maxIterations: 2.5 }, "maxIterations"],
    [{ tolerance: 2 }, "tolerance"],
    [{ tolerance: "tight" }, "tolerance"],
    [{ maxIter: 5 }, "maxIter", "unknownField"],
  ],
  frequencyResponse: [
    [{ frequenciesHz: [1, NaN], wheels }, "frequenciesHz[1]"],
    [{ frequenciesHz: [1, "2"], wheels }, "frequenciesHz[1]"],
    [{ frequenciesHz: [], wheels }, "frequenciesHz"],
    [{ frequenciesHz: [1], wheels: { y1: { amplitude: -1 } } }, "wheels.y1.amplitude"],
    [{ frequenciesHz: [1], wheels: { y1: { get amplitude() { throw new Error("trap"); } } } }, "wheels.y1.amplitude"],
    [{ frequenciesHz: [1], wheels: { y9: { amplitude: 0.01 } } }, "wheels.y9", "unknownField"],
    [{ frequenciesHz: [1] }, "wheels"],
    ["fast", "options"],
  ],
  frequencyResponseRk4: [
    [{ frequenciesHz: [0], wheels }, "frequenciesHz[0]"],
    [{ frequenciesHz: [20], wheels: { y2: { amplitude: 0.01, phaseDeg: Infinity } } }, "wheels.y2.phaseDeg"],
  ],
  forcedShape: [
    [{ frequencyHz: -1, wheels }, "frequencyHz"],
    [{ wheels }, "frequencyHz"],
    [{ frequencyHz: 2, wheels: { y3: 1 } }, "wheels.y3"],
  ],
  roadSpeedResponse: [
    [{ wavelength: 0, speedsMps: [10] }, "wavelength"],
    [{ wavelength: 5, speedsMps: [] }, "speedsMps"],
    [{ wavelength: 5, speedsMps: [10, 300] }, "speedsMps[1]"],
    [{ wavelength: 5, speedsMps: [10], tracks: "sideways" }, "tracks"],
    [{ wavelength: 5, speedsMps: [10], amplitude: 0 }, "amplitude"],
  ],
  transientResponse: [
    [{ duration: 1, timeStep: 1e-3, wheels: { y2: pulse(-1) } }, "wheels.y2.duration"],
    [{ duration: 1, timeStep: 1e-3, wheels: { y1: [pulse(0.1), pulse(-1)] } }, "wheels.y1[1].duration"],
    [{ duration: 1, timeStep: 1e-3, wheels: { y1: { kind: "bogus" } } }, "wheels.y1.kind"],
    [{ duration: 1e12, timeStep: 1 }, "duration"],
    [{ duration: 100, timeStep: 1e-6 }, "timeStep"],
    [{ duration: 1, timeStep: 1e-3, road: { kind: "bump", length: 0.5, height: 0.05, speed: 500 } }, "road.speed"],
    [{ duration: 1, timeStep: 1e-3, road: { kind: "iso8608", roadClass: "Z", speed: 20 } }, "road.roadClass"],
    [{ duration: 1, timeStep: 1e-3, road: { kind: "mars" } }, "road.kind"],
    [{ duration: 1, timeStep: 1e-3, initial: { displacement: [1] } }, "initial.displacement"],
    [{ duration: 1, timeStep: 1e-3, initial: { velocity: [0, 0, 0, 0, 0, 0, 1e9] } }, "initial.velocity[6]"],
    [Object.assign(Object.create(null), { duration: 1, timeStep: 1e-3, metod: "rk4" }), "metod", "unknownField"],
    [{ duration: 1, timeStep: 0.05, method: "rk4", wheels: { y1: { kind: "step", height: 0.01 } } }, "timeStep", "rk4StepLimit"],
  ],
  rideSpectrum: [
    [{ roadClass: "Z", speedMps: 20 }, "roadClass"],
    [{ speedMps: 20 }, "roadClass"],
    [{ roadClass: "C", gd0: 1e-4, speedMps: 20 }, "gd0"],
    [{ gd0: -1, speedMps: 20 }, "gd0"],
    [{ roadClass: "C", speedMps: 0 }, "speedMps"],
    [{ roadClass: "C", speedMps: 20, waviness: 9 }, "waviness"],
    [{ roadClass: "C", speedMps: 20, bandHz: [50, 1] }, "bandHz"],
    [{ roadClass: "C", speedMps: 20, bandHz: [1] }, "bandHz"],
    [{ roadClass: "C", speedMps: 20, frequenciesHz: [1, -2] }, "frequenciesHz[1]"],
    [{ roadClass: "C", speedMps: 20, tracks: "crossed" }, "tracks"],
    [{ roadClass: "C", speedMps: 20, speed: 3 }, "speed", "unknownField"],
  ],
  rideVsSpeed: [
    [{ roadClass: "C", speedsMps: [] }, "speedsMps"],
    [{ roadClass: "C", speedsMps: [10, 300] }, "speedsMps[1]"],
    [{ roadClass: "C", speedsMps: [10, "fast"] }, "speedsMps[1]"],
  ],
  rideMap: [
    [{ roadClass: "C", speedMps: 20, x: { name: "k9", values: [1] }, y: { name: "c2", values: [1] } }, "x.name"],
    [{ roadClass: "C", speedMps: 20, x: { name: "k2", values: [1] }, y: { name: "k2", values: [1] } }, "y.name"],
    [{ roadClass: "C", speedMps: 20, x: { name: "k2", values: [5e4, -1] }, y: { name: "c2", values: [1] } }, "x.values[1]"],
    [{ roadClass: "C", speedMps: 20, x: { name: "k2", values: [5e4] }, y: { name: "c2", values: [] } }, "y.values"],
    [{ roadClass: "C", speedMps: 20, x: { name: "k2", values: [5e4] } }, "y"],
    [{ roadClass: "C", speedMps: 20, x: { name: "k2", values: [5e4], step: 1 }, y: { name: "c2", values: [1] } }, "x.step", "unknownField"],
  ],
};

test("every export that takes parameters refuses bad ones with the field the caller wrote", () => {
  for (const [name, call] of Object.entries(withParams)) {
    for (const [label, make, field, kind] of params(name)) {
      const e = refusal(() => make(call), label);
      assert.equal(e.field, field, `${label}: field ${e.field} (${e.message})`);
      assert.equal(e.kind, kind, `${label}: kind ${e.kind}`);
      if (kind === "parameter" && field !== "params") assert.equal(e.parameter, field, `${label}: parameter`);
      else assert.equal(e.parameter, undefined, `${label}: no parameter`);
    }
  }
  // The message is the one the page always showed, and names the field.
  const e = refusal(() => fc.naturalModes({ ...d, m3: -1 }), "m3");
  assert.match(e.message, /^parameter m3 = -1 is invalid: expected /);
  assert.equal(e.value, "-1");
});

test("every options-taking call and Car method refuses bad options with the path the caller wrote", () => {
  for (const [name, cases] of Object.entries(withOptions)) {
    for (const [options, field, kind = "option"] of cases) {
      for (const [how, call] of [["function", () => fc[name](d, options)], ["method", () => car[name](options)]]) {
        const label = `${name} (${how}) ${field}`;
        const e = refusal(call, label);
        assert.equal(e.field, field, `${label}: field ${e.field} (${e.message})`);
        assert.equal(e.kind, kind, `${label}: kind`);
        assert.ok(e.message.includes(field), `${label}: the message names the field: ${e.message}`);
      }
    }
  }
});

test("the exports without input ignore whatever they are given", () => {
  for (const name of ["defaultParameters", "modelInfo", "presets", "transientPresets", "errata"]) {
    assert.deepEqual(fc[name]({ get x() { throw new Error("trap"); } }, new Proxy({}, {})), fc[name](), name);
  }
});

test("symbolicMatrices takes an optional car, whose extensions it writes, and refuses a bad one like every call", () => {
  assert.deepEqual(fc.symbolicMatrices(d), fc.symbolicMatrices(), "the paper's car is the default");
  // An anti-roll bar adds k_{r1} to the body roll's stiffness (½k_r1(γ − γ1)², differentiated twice).
  assert.ok(fc.symbolicMatrices({ ...d, kr1: 20000 }).symbolic.K.latex[6][6].includes("k_{r1}"));
  assert.ok(!fc.symbolicMatrices().symbolic.K.latex[6][6].includes("k_{r1}"));
  const e = refusal(() => fc.symbolicMatrices({ ...d, kr1: -1 }), "parameter");
  assert.equal(e.field, "kr1");
});

test("a numerical failure of the car names params", () => {
  // Masses and stiffnesses twenty decades apart (a 2e11 kg front axle on a 5e-9 N/m spring):
  // double precision cannot resolve the softest mode, and the refusal is about the car as a whole.
  const p = { m1: 220536334169.4798, m2: 100, m3: 1000, I1: 0.00004767732400503617, I2: 712.2407820929146, I3: 14384455.368616547, I4: 1000, k1: 200000, k2: 4.8680102779995295e-9, k3: 19935261698.26498, c1: 2707392901.593898, c2: 470765392.7386438, c3: 2000, L1: 1, L2: 2.5, B: 0.00016311267594631496 };
  for (const call of [() => fc.naturalModes(p), () => new fc.Car(p).naturalModes()]) {
    const e = refusal(call, "numerical");
    assert.equal(e.kind, "numerical");
    assert.equal(e.field, "params");
    assert.match(e.message, /^modal analysis failed: /);
    assert.equal(e.parameter, undefined);
  }
});

test("a Car's methods answer what the functional exports answer", () => {
  const p = { ...d, k2: 61000, c1: 50 };
  const built = new fc.Car(p);
  assert.deepEqual(built.params(), fc.validateParameters(p));
  assert.deepEqual(fc.validateParameters(p), p);
  const calls = [
    ["systemMatrices"], ["naturalModes"], ["dampedModes"], ["reducedModels"],
    ["matrixIteration", { tolerance: 1e-8 }],
    ["frequencyResponse", { frequenciesHz: new Float64Array([0.5, 1.8, 11]), wheels: { y1: { amplitude: 0.01 }, y4: { amplitude: 0.02, phaseDeg: 90 } } }],
    ["frequencyResponseRk4", { frequenciesHz: [2, 20], wheels }],
    ["forcedShape", { frequencyHz: 2.1, wheels }],
    ["roadSpeedResponse", { wavelength: 6, speedsMps: [5, 10, 20], tracks: "antiPhase" }],
    ["transientResponse", { duration: 0.5, timeStep: 2e-3, wheels: { y1: { kind: "halfSine", height: 0.05, duration: 0.1 } }, road: { kind: "iso8608", roadClass: "B", speed: 15, seed: 4 } }],
    ["rideSpectrum", { roadClass: "D", speedMps: 25, frequenciesHz: [1, 2, 10] }],
    ["rideVsSpeed", { gd0: 5e-5, speedsMps: [10, 30], tracks: "identical" }],
    ["rideMap", { roadClass: "B", speedMps: 15, x: { name: "k3", values: [4e4, 6e4] }, y: { name: "c3", values: [1500] } }],
  ];
  for (const [name, options] of calls) {
    const functional = options === undefined ? fc[name](p) : fc[name](p, options);
    const method = options === undefined ? built[name]() : built[name](options);
    assert.deepEqual(method, functional, name);
    // A second call on the same car answers the same (its modes are computed once).
    assert.deepEqual(options === undefined ? built[name]() : built[name](options), functional, `${name}, again`);
  }
  built.free();
});

test("one mode has one id and label in every result that names it", () => {
  const modes = fc.naturalModes(d);
  // Paper, section 3: the table by id.
  const paper = { "1.1": 1.795, "1.2": 3.869, "1.3": 11.290, "1.4": 11.446, "2.1": 2.129, "2.2": 18.873, "2.3": 18.904 };
  assert.deepEqual(Object.fromEntries(fc.modelInfo().paperTable.map((r) => [r.id, r.frequencyHz])), paper);
  for (const m of modes) {
    assert.equal(m.id, `${m.group}.${m.order}`);
    assert.equal(m.label, `${m.id} ${m.name}`);
    assert.equal(m.paperFrequencyHz, paper[m.id]);
    assert.ok(Math.abs(m.frequencyHz - paper[m.id]) / paper[m.id] < 2e-3, m.id);
    assert.ok(Math.abs(m.energyShare.reduce((a, b) => a + b, 0) - 1) < 1e-12);
    assert.equal(m.dominant, fc.modelInfo().dofs[m.energyShare.indexOf(Math.max(...m.energyShare))].name);
  }
  const byGroupOrder = new Map(modes.map((m) => [`${m.group}/${m.order}`, m]));
  for (const it of fc.matrixIteration(d, { tolerance: 1e-8 })) {
    const m = byGroupOrder.get(`${it.group}/${it.order}`);
    assert.equal(it.id, m.id);
    assert.equal(it.label, m.label);
  }
  const critical = fc.roadSpeedResponse(d, { wavelength: 5, speedsMps: [10] }).criticalSpeeds;
  assert.deepEqual(critical.map((c) => c.label), modes.map((m) => m.label));
  for (const c of critical) assert.ok(Math.abs(c.speedMps - c.frequencyHz * 5) < 1e-12, "eq. (21): V = f·L");
  // Each paired damped mode names its undamped mode, and the pair is the same seen from both sides.
  const damped = fc.dampedModes(d);
  for (const m of modes) {
    const partner = damped.filter((x) => x.mode === m.id);
    assert.equal(partner.length, 1, m.id);
    assert.equal(partner[0].group, m.group);
    assert.equal(partner[0].dampingRatio, m.damped.dampingRatio);
  }
  // Overdamped roots pair with nothing: a huge tyre damper makes the axle-hop roots overdamped.
  const heavy = fc.dampedModes({ ...d, c1: 1e6 });
  const overdamped = heavy.filter((x) => !x.oscillatory);
  assert.ok(overdamped.length > 0);
  assert.ok(overdamped.every((x) => x.mode === null));
});

test("modelInfo names coordinates, wheels and groups once, from the model", () => {
  const info = fc.modelInfo();
  // The paper's seven, then the seat's bounce, which a car has only with a seat (ms > 0).
  assert.deepEqual(info.dofs.map((x) => x.plain), ["x₁", "x₂", "x₃", "λ", "γ₁", "γ₂", "γ", "xₛ"]);
  assert.deepEqual(info.dofs.map((x) => x.nondimensional), ["x̃₁", "x̃₂", "x̃₃", "λ̃", "γ̃₁", "γ̃₂", "γ̃", "x̃ₛ"]);
  assert.deepEqual(info.dofs.map((x) => x.unit), ["m", "m", "m", "rad", "rad", "rad", "rad", "m"]);
  assert.deepEqual(info.dofs.map((x) => x.optional), [false, false, false, false, false, false, false, true]);
  assert.equal(info.dofs[0].description, "front axle bounce");
  assert.equal(info.dofs[3].nondimensionalLatex, "\\tilde{\\lambda}");
  assert.deepEqual(info.inputs.map((w) => [w.axle, w.side, w.short]), [["front", "right", "FR"], ["front", "left", "FL"], ["rear", "right", "RR"], ["rear", "left", "RL"]]);
  assert.deepEqual(info.groups, [
    { group: 1, name: "bounce and pitch", dofs: ["x1", "x2", "x3", "lambda"] },
    { group: 2, name: "roll", dofs: ["gamma1", "gamma2", "gamma"] },
  ]);
  // The mode names are built from the same descriptions.
  const descriptions = info.dofs.map((x) => x.description);
  for (const m of fc.naturalModes(d)) assert.ok(descriptions.some((text) => m.name.startsWith(text.split(" ")[0])), m.name);
});
