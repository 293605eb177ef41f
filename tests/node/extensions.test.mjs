// The model's extensions through the JS API: with their defaults the car is exactly the paper's;
// a seat adds the coordinate xs to every result and nowhere else; the structure names what couples
// the groups (the expectations are the model's physics: symmetry about the centre line splits
// bounce–pitch from roll, an off-centre seat or mass centre joins them, a centred seat joins
// bounce and pitch).
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import * as fc from "../../www/pkg/fullcar.js";

fc.initSync({ module: fs.readFileSync(new URL("../../www/pkg/fullcar_bg.wasm", import.meta.url)) });
const d = fc.defaultParameters();
const paper16 = Object.fromEntries(["m1", "m2", "m3", "I1", "I2", "I3", "I4", "k1", "k2", "k3", "c1", "c2", "c3", "L1", "L2", "B"].map((k) => [k, d[k]]));
const seat = { ...d, ms: 80, ks: 40000, cs: 800, ls: 0.3, bs: 0.35 };

test("the paper's 16 parameters alone are the paper's car, and the extensions' defaults change nothing", () => {
  assert.deepEqual(fc.systemMatrices(paper16), fc.systemMatrices(d));
  assert.deepEqual(fc.naturalModes(paper16), fc.naturalModes(d));
  for (const name of ["kr1", "kr2", "e", "ms"]) assert.equal(d[name], 0, `${name} defaults to 0`);
  assert.equal(fc.systemMatrices(d).M.length, 7);
});

test("the structure says which groups split and what couples them", () => {
  const paper = new fc.Car(d).structure();
  assert.equal(paper.coupled, false);
  assert.deepEqual(paper.groups.map((g) => g.name), ["bounce and pitch", "roll"]);
  const centred = new fc.Car({ ...seat, bs: 0 }).structure();
  assert.equal(centred.coupled, false);
  assert.deepEqual(centred.groups[0].dofs, ["x1", "x2", "x3", "lambda", "xs"], "a seat on the centre line joins bounce and pitch");
  const offCentre = new fc.Car(seat).structure();
  assert.equal(offCentre.coupled, true);
  assert.deepEqual(offCentre.coupledBy, ["seat spring", "seat damper"], "only the seat joins roll to bounce and pitch");
  assert.match(offCentre.explanation, /bs = 0\.35 m to the left/);
  const offset = new fc.Car({ ...d, e: -0.05 }).structure();
  assert.match(offset.explanation, /e = -0\.05 m to the right/);
});

test("a seat adds xs to every result, the seat's accelerations to the ride, and a seatless car has none", () => {
  const options = { duration: 1, timeStep: 1e-3, road: { kind: "bump", length: 0.9, height: 0.05, speed: 5, sides: "both", shape: "halfSine" } };
  const withSeat = fc.transientResponse(seat, options);
  const without = fc.transientResponse(d, options);
  assert.deepEqual(Object.keys(withSeat.response), ["x1", "x2", "x3", "lambda", "gamma1", "gamma2", "gamma", "xs"]);
  assert.deepEqual(Object.keys(without.response), ["x1", "x2", "x3", "lambda", "gamma1", "gamma2", "gamma"]);
  assert.equal(withSeat.seatAcceleration.length, withSeat.time.length);
  assert.equal(without.seatAcceleration.length, 0);
  assert.equal(without.ride.seat, null);
  assert.ok(withSeat.ride.seat.weightedRms > 0);
  const ride = fc.rideSpectrum(seat, { roadClass: "C", speedMps: 20 });
  assert.ok("xs" in ride.rms && "weightedSeatAcceleration" in ride.rms && "seatAcceleration" in ride.psd);
  const bare = fc.rideSpectrum(d, { roadClass: "C", speedMps: 20 });
  assert.ok(!("xs" in bare.rms) && !("weightedSeatAcceleration" in bare.rms));
  assert.equal(fc.naturalModes(seat)[0].shape.length, 8);
  assert.equal(fc.forcedShape(seat, { frequencyHz: 2, wheels: { y1: { amplitude: 0.01, phaseDeg: 0 } } }).amplitude.length, 8);
  assert.ok("xs" in fc.frequencyResponse(seat, { frequenciesHz: [1, 2], wheels: { y1: { amplitude: 0.01, phaseDeg: 0 } } }).amplitude);
});

test("an initial state has one number per coordinate of the car", () => {
  const start = (car, n) => fc.transientResponse(car, { duration: 0.1, timeStep: 1e-3, initial: { displacement: Array(n).fill(0.001) } });
  assert.equal(start(seat, 8).response.xs[0], 0.001);
  assert.throws(() => start(seat, 7), (e) => e.field === "initial.displacement" && /8 numbers/.test(e.expected));
  assert.throws(() => start(d, 8), (e) => e.field === "initial.displacement" && /7 numbers/.test(e.expected));
});

test("the extensions' parameters are refused like the paper's", () => {
  for (const [name, value] of [["kr1", -1], ["ms", -1], ["ks", 0], ["e", Infinity], ["bs", NaN]]) {
    assert.throws(() => new fc.Car({ ...d, [name]: value }), (e) => e.field === name && e.kind === "parameter", name);
  }
  assert.ok(new fc.Car({ ...d, e: -0.1, ls: -1, bs: -0.3 }), "offsets may point either way");
});
