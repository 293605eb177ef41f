// The controllers through the JS API: the passive option is the passive car bit for bit; a linear
// controller reaches every response and the closed loop's poles; a semi-active damper is refused
// where a frequency response is asked for, and integrated in the transient; refusals name their
// field with its range as numbers; the quarter car meets its invariant points (closed forms:
// kt/ms at √(kt/mu), (ms + mu)/ms at √(kt/(ms + mu))).
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import * as fc from "../../www/pkg/fullcar.js";

fc.initSync({ module: fs.readFileSync(new URL("../../www/pkg/fullcar_bg.wasm", import.meta.url)) });
const d = fc.defaultParameters();
const car = new fc.Car(d);
const frequenciesHz = [0.5, 1.2, 1.8, 3, 8, 11.3, 19];
const wheels = { y1: { amplitude: 0.01 }, y2: { amplitude: 0.01, phaseDeg: 30 } };
const bump = fc.transientPresets().find((p) => p.id === "speedBump").options;

test("control: { kind: \"passive\" } is the passive car bit for bit", () => {
  const passive = { kind: "passive" };
  assert.deepEqual(car.frequencyResponse({ frequenciesHz, wheels, control: passive }), car.frequencyResponse({ frequenciesHz, wheels }));
  assert.deepEqual(car.rideSpectrum({ roadClass: "C", speedMps: 20, control: passive }), car.rideSpectrum({ roadClass: "C", speedMps: 20 }));
  const a = car.transientResponse({ ...bump, control: passive });
  const b = car.transientResponse(bump);
  assert.deepEqual(a.response, b.response);
  assert.equal(a.ride.actuator, null);
  assert.equal(car.frequencyResponse({ frequenciesHz, wheels }).actuatorForce, null);
});

test("a linear controller reaches every response, with its forces", () => {
  const control = { kind: "skyhook", gain: 2000 };
  const frf = car.frequencyResponse({ frequenciesHz, wheels, control });
  assert.equal(frf.actuatorForce.magnitude.F1.length, frequenciesHz.length);
  assert.ok(frf.bodyAcceleration[0] > 0 && frf.suspensionTravel.y1[2] > 0);
  const ride = car.rideSpectrum({ roadClass: "C", speedMps: 20, control });
  const passive = car.rideSpectrum({ roadClass: "C", speedMps: 20 });
  assert.ok(ride.rms.weightedBodyAcceleration < passive.rms.weightedBodyAcceleration, "skyhook rides smoother");
  assert.ok(ride.rms.actuatorForce.F1 > 0 && Number.isFinite(ride.meanActuatorPower));
  assert.ok(ride.psd.actuatorPower.length > 0 && !("actuatorPower" in ride.rms));
  const run = car.transientResponse({ ...bump, control });
  assert.equal(run.control, "skyhook");
  assert.equal(run.actuatorForce.F1.length, run.time.length);
  assert.ok(run.ride.actuator.forceRms[0] > 0);
  const sweep = car.rideVsSpeed({ roadClass: "C", speedsMps: [10, 20], control });
  assert.equal(sweep.meanActuatorPower.length, 2);
  const map = car.rideMap({ roadClass: "C", speedMps: 20, x: { name: "k2", values: [4e4, 5e4] }, y: { name: "c2", values: [2000] }, control: { kind: "lqr" } });
  assert.equal(map.actuatorForce.length, 2);
  // The closed loop's poles: the skyhook damps the body's bounce more than the passive damper.
  const bounce = (modes) => modes.find((m) => m.mode === "1.1");
  assert.ok(bounce(car.dampedModes({ control })).dampingRatio > bounce(car.dampedModes()).dampingRatio);
});

test("LQR: a gain over every state, a stable closed loop, weights refused at their field", () => {
  const design = car.lqrDesign({ travel: 1e4, tyre: 1e5, force: 1e-7 });
  assert.equal(design.gain.length, 4);
  assert.equal(design.gain[0].length, 14);
  assert.deepEqual(design.states.slice(0, 3), ["x1", "x2", "x3"]);
  assert.ok(design.closedLoopPoles.every((p) => p.re < 0));
  assert.ok(design.residual < 1e-9, `residual ${design.residual}`);
  assert.throws(() => car.lqrDesign({ force: 0 }), (e) => e.field === "weights.force" && e.kind === "option");
  assert.throws(() => car.frequencyResponse({ frequenciesHz, wheels, control: { kind: "lqr", weights: { heave: 0, pitch: 0, roll: 0, travel: 0, tyre: 0 } } }), (e) => e.field === "control.weights");
});

test("refusals name the field and carry their range as numbers", () => {
  assert.throws(() => car.frequencyResponse({ frequenciesHz, wheels, control: { kind: "skyhook", gain: -5 } }),
    (e) => e.field === "control.gain" && e.min === 0 && e.max === 1e6 && e.unit === "N·s/m");
  assert.throws(() => car.rideSpectrum({ roadClass: "C", speedMps: 20, control: { kind: "hybrid", gain: 1000, alpha: 2 } }), (e) => e.field === "control.alpha" && e.max === 1);
  assert.throws(() => car.frequencyResponse({ frequenciesHz, wheels, control: { kind: "skyhoook", gain: 1 } }), (e) => e.field === "control.kind");
  assert.throws(() => car.frequencyResponse({ frequenciesHz, wheels, control: { kind: "skyhook", gain: 1, alpha: 1 } }), (e) => e.field === "control.alpha" && e.kind === "unknownField");
  assert.throws(() => new fc.Car({ ...d, m3: -1 }), (e) => e.field === "m3" && e.min === 1e-9 && e.max === 1e12 && e.unit === "kg");
});

test("semi-active dampers: refused by the frequency domain, integrated in the transient, dissipating only", () => {
  const control = { kind: "semiActive", law: "skyhook", switching: "onOff", cMin: 300, cMax: 5000 };
  assert.throws(() => car.frequencyResponse({ frequenciesHz, wheels, control }), (e) => e.field === "control.kind" && /nonlinear/.test(e.message));
  assert.throws(() => car.rideSpectrum({ roadClass: "C", speedMps: 20, control }), (e) => e.field === "control.kind");
  const run = car.transientResponse({ ...bump, control });
  assert.equal(run.stats.method, "rk4");
  assert.ok(run.warnings.some((w) => /RK4/.test(w)), "the exact method asked for is replaced, and said so");
  assert.ok(Array.from(run.actuatorPower).every((p) => p <= 1e-9), "a damper never gives energy");
  assert.ok(run.ride.actuator.meanPower < 0);
});

test("the quarter car passes through its invariant points whatever the controller", () => {
  const p = d;
  const ms = (p.m3 * p.L2) / (2 * (p.L1 + p.L2));
  const mu = p.m1 / 2;
  const kt = p.k1;
  const f1 = Math.sqrt(kt / mu) / (2 * Math.PI);
  const f2 = Math.sqrt(kt / (ms + mu)) / (2 * Math.PI);
  for (const control of [{ kind: "passive" }, { kind: "skyhook", gain: 3000 }, { kind: "groundhook", gain: 1500 }, { kind: "lqr" }]) {
    const r = car.quarterCarResponse({ frequenciesHz: [f1, f2], control });
    assert.ok(Math.abs(r.bodyAcceleration[0] / (kt / ms) - 1) < 1e-9, `${control.kind}: ${r.bodyAcceleration[0]}`);
    assert.ok(Math.abs(r.suspensionTravel[1] / ((ms + mu) / ms) - 1) < 1e-9, `${control.kind}: ${r.suspensionTravel[1]}`);
    assert.ok(Math.abs(r.invariantPoints.bodyAccelerationHz / f1 - 1) < 1e-12);
  }
});
