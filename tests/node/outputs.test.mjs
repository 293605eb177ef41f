// transientResponse's `outputs` option: only the series named come back (the contact law's fields and
// the summaries always), the ride measures are those of the full run, and an unknown name is refused at its index.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as solver from "../../www/pkg/fullcar.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
solver.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });
const params = solver.defaultParameters();
const run = { duration: 2, timeStep: 1e-3, method: "exact", wheels: { y1: { kind: "halfSine", height: 0.05, duration: 0.1, delay: 0 } } };
const SERIES = ["time", "response", "road", "corners", "z2", "bodyAcceleration", "weightedAcceleration", "seatAcceleration", "weightedSeatAcceleration", "suspensionTravel", "tyreLoad", "staticTyreLoad", "energy"];
/** What every result carries whatever `outputs` asks: the contact law, the controller, the contact events and balance, and the summaries. */
const ALWAYS = ["tyreContact", "control", "contactEvents", "energyBalance", "ride", "stats", "warnings"];

test("without outputs every series is there; with outputs only those named, beside ride, stats and warnings", () => {
  const all = solver.transientResponse(params, run);
  assert.deepEqual(Object.keys(all), [...SERIES, ...ALWAYS]);
  const some = solver.transientResponse(params, { ...run, outputs: ["energy", "response"] });
  assert.deepEqual(Object.keys(some), ["response", "energy", ...ALWAYS]);
  assert.deepEqual([...some.energy], [...all.energy]);
  assert.deepEqual([...some.response.x3], [...all.response.x3]);
  const none = solver.transientResponse(params, { ...run, outputs: [] });
  assert.deepEqual(Object.keys(none), ALWAYS);
  assert.deepEqual(none.ride, all.ride, "the ride measures do not depend on what is returned");
  // The body's peak bounce from the series agrees with a half-sine bump lifting the car: positive and below the 5 cm input.
  const peak = Math.max(...all.response.x3);
  assert.ok(peak > 0 && peak < 0.05, `peak body bounce ${peak} m`);
});

test("an unknown output is refused at its index, naming the names allowed", () => {
  assert.throws(() => solver.transientResponse(params, { ...run, outputs: ["time", "speed"] }), (e) => e.field === "outputs[1]" && e.kind === "option" && /"energy"/.test(e.expected));
  assert.throws(() => solver.transientResponse(params, { ...run, outputs: "time" }), (e) => e.field === "outputs");
});
