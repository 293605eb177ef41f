// modelInfo()'s vocabulary against the paper's conventions (the project's domain brief): the order
// of the coordinates and the bodies they move, which wheel is y1, where the springs and dampers sit,
// the paper's transient cases among the signal kinds, eq. (24)'s scaling of the forced response, and
// the extension rule the page's model follows against the structure the solver finds in the matrices.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import * as solver from "../../www/pkg/fullcar.js";
import { createModel } from "../../www/lib/model.js";

solver.initSync({ module: fs.readFileSync(new URL("../../www/pkg/fullcar_bg.wasm", import.meta.url)) });
const info = solver.modelInfo();
const paper = solver.defaultParameters();
const model = createModel({ info, defaults: paper });
const withCar = (params, fn) => {
  const car = new solver.Car(params);
  try {
    return fn(car);
  } finally {
    car.free();
  }
};

test("the coordinates are the paper's X1..X7 in its order, each on its body, then the seat's", () => {
  // x1, γ1 the front axle; x2, γ2 the rear axle; x3, λ, γ the body (I3 its roll, I4 its pitch).
  const facts = info.dofs.map((d) => [d.name, d.role, d.axle ?? null, d.motion, d.inertia]);
  assert.deepEqual(facts, [
    ["x1", "axle", "front", "bounce", "m1"],
    ["x2", "axle", "rear", "bounce", "m2"],
    ["x3", "body", null, "bounce", "m3"],
    ["lambda", "body", null, "pitch", "I4"],
    ["gamma1", "axle", "front", "roll", "I1"],
    ["gamma2", "axle", "rear", "roll", "I2"],
    ["gamma", "body", null, "roll", "I3"],
    ["xs", "seat", null, "bounce", "ms"],
  ]);
  assert.equal(model.coordinateWhere({ role: "body", motion: "bounce" }).name, "x3");
  assert.equal(model.coordinateWhere({ role: "axle", axle: "rear", motion: "roll" }).name, "gamma2");
});

test("y1 is the front right wheel, and each wheel names its tyre, spring, damper and position", () => {
  const wheels = info.inputs.map((w) => [w.name, w.axle, w.side, w.tyreSpring, w.tyreDamper, w.spring, w.damper, w.axleDistance, w.halfTrack]);
  assert.deepEqual(wheels, [
    ["y1", "front", "right", "k1", "c1", "k2", "c2", "L1", "B"],
    ["y2", "front", "left", "k1", "c1", "k2", "c2", "L1", "B"],
    ["y3", "rear", "right", "k1", "c1", "k3", "c3", "L2", "B"],
    ["y4", "rear", "left", "k1", "c1", "k3", "c3", "L2", "B"],
  ]);
});

test("the signal kinds hold the paper's pulse and impulse, and each kind at its starting values is a valid input", () => {
  const kinds = Object.fromEntries(info.signals.map((k) => [k.kind, Object.fromEntries(k.fields.map((f) => [f.key, f]))]));
  // The paper's pulse y1(0) = 0.1 m and impulse ẏ1(0) = 500 m/s.
  assert.deepEqual([kinds.pulse.height.default, kinds.pulse.height.unit], [0.1, "m"]);
  assert.deepEqual([kinds.impulse.velocity.default, kinds.impulse.velocity.unit], [500, "m/s"]);
  for (const kind of info.signals) {
    const signal = { kind: kind.kind, ...Object.fromEntries(kind.fields.map((f) => [f.key, f.default])) };
    const r = solver.transientResponse(paper, { duration: 0.2, timeStep: 1e-3, wheels: { y1: [signal] } });
    assert.equal(r.time.length, 201, kind.kind);
    // A field of another kind is refused by name.
    const stranger = kind.kind === "harmonic" ? "width" : "frequencyHz";
    assert.throws(() => solver.transientResponse(paper, { duration: 0.2, timeStep: 1e-3, wheels: { y1: [{ ...signal, [stranger]: 1 }] } }), (e) => e.field === `wheels.y1[0].${stranger}`, kind.kind);
  }
});

test("the forced response's nondimensional amplitudes are eq. (24)'s x/ym, λ·L2/ym, B·γ/ym", () => {
  const ym = 0.01;
  const shape = withCar(paper, (car) => car.forcedShape({ frequencyHz: 2.1, wheels: { y1: { amplitude: ym, phaseDeg: 0 } } }));
  info.dofs.filter((d) => !d.optional).forEach((d, i) => {
    const factor = d.motion === "pitch" ? paper.L2 : d.motion === "roll" ? paper.B : 1;
    const expected = (shape.amplitude[i] * factor) / ym;
    assert.ok(Math.abs(shape.nondimensional[i] - expected) <= 1e-12 * Math.abs(expected), `${d.name}: ${shape.nondimensional[i]} vs ${expected}`);
  });
});

test("the extensions the page's model sees are the ones the solver's matrices show", () => {
  const cars = [
    paper,
    { ...paper, kr1: 20000 },
    { ...paper, e: -0.05 },
    { ...paper, ms: 80, ls: 0.3, bs: 0 },
    { ...paper, ms: 80, ls: 0, bs: 0.35 },
    { ...paper, ms: 0, ls: 0.5, bs: 0.35 },
  ];
  const keys = new Set();
  for (const params of cars) {
    const on = model.extensionsOf(params);
    const structure = withCar(params, (car) => car.structure());
    // The seat adds the eighth coordinate; a body or seat off the centre line joins the paper's two groups.
    assert.equal(on.has("seat"), structure.dofs.includes("xs"), JSON.stringify(params));
    assert.equal(on.has("offset") || on.has("seatAside"), structure.coupled, JSON.stringify(params));
    keys.add(model.structureKey(params));
  }
  // The seat's position without the seat changes nothing: the last car's key is the paper's.
  assert.equal(model.structureKey(cars.at(-1)), model.structureKey(paper));
  assert.equal(keys.size, cars.length - 1);
});

test("the page's speed range is one the solver drives at", () => {
  const { min, max, unit } = info.ranges.speedKmh;
  assert.equal(unit, "km/h");
  // 3.6 km/h per m/s.
  for (const kmh of [min, max]) {
    const r = withCar(paper, (car) => car.rideSpectrum({ roadClass: "C", speedMps: kmh / 3.6 }));
    assert.ok(Number.isFinite(r.rms.bodyAcceleration) && r.rms.bodyAcceleration > 0, `${kmh} km/h`);
  }
  // The plot's frequency range reaches past the paper's highest natural frequency (18.904 Hz).
  assert.ok(info.ranges.plotFrequencyHz.max > 18.904);
});
