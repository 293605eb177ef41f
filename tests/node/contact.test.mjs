// Tyres that can lift, through the JS API (transientResponse with tyreContact "unilateral"): the
// expectations are the contact law itself, not numbers from the solver. A 2 cm hump lifts no wheel,
// so the answer is the linear one, sample for sample; a 15 cm pothole at 60 km/h under the right
// wheels lifts them, every tyre's total force (static plus dynamic) stays non-negative, each
// lift-off is followed by a touch-down, the times agree as the step halves, and the car's energy
// above the tyres changes by exactly the tyres' work less the dampers' dissipation.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { initSync, transientResponse, defaultParameters, modelInfo } from "../../www/pkg/fullcar.js";

initSync({ module: fs.readFileSync(new URL("../../www/pkg/fullcar_bg.wasm", import.meta.url)) });
const car = defaultParameters();
const WHEELS = modelInfo().inputs.map((wheel) => wheel.name);

test("a 2 cm hump lifts no wheel: the unilateral answer is the linear one exactly", () => {
  const road = { kind: "bump", length: 0.9, height: 0.02, speed: 20 / 3.6, sides: "right", shape: "halfSine" };
  const linear = transientResponse(car, { duration: 2, timeStep: 1e-3, road });
  const unilateral = transientResponse(car, { duration: 2, timeStep: 1e-3, road, tyreContact: "unilateral" });
  assert.equal(linear.tyreContact, "linear");
  assert.equal(unilateral.tyreContact, "unilateral");
  assert.deepEqual(unilateral.contactEvents, []);
  assert.equal(unilateral.energyBalance, null);
  for (const name of Object.keys(linear.response)) assert.deepEqual(unilateral.response[name], linear.response[name], name);
});

const pothole = (timeStep) => transientResponse(car, {
  duration: 1.5, timeStep, tyreContact: "unilateral",
  road: { kind: "bump", length: 0.6, height: -0.15, speed: 60 / 3.6, sides: "right", shape: "pulse", start: 0.1 },
});

test("a 15 cm pothole at 60 km/h: the right wheels lift and land, no tyre pulls, the energy closes, and the times converge", () => {
  const runs = [1e-3, 5e-4, 2.5e-4].map(pothole);
  for (const r of runs) {
    const lifted = new Set(r.contactEvents.filter((e) => e.kind === "liftOff").map((e) => e.wheel));
    assert.deepEqual([...lifted].sort(), ["y1", "y3"], "the right wheels, front and rear, leave the road");
    for (const wheel of lifted) {
      const kinds = r.contactEvents.filter((e) => e.wheel === wheel).map((e) => e.kind);
      kinds.forEach((kind, i) => assert.equal(kind, i % 2 ? "touchDown" : "liftOff", `${wheel} alternates: ${kinds}`));
      assert.equal(kinds.at(-1), "touchDown", `${wheel} is back on the road`);
    }
    r.contactEvents.forEach((e, i) => assert.ok(i === 0 || e.time >= r.contactEvents[i - 1].time, "in time order"));
    WHEELS.forEach((wheel, i) => {
      const total = Math.min(...r.tyreLoad[`f${i + 1}`].map((f) => r.staticTyreLoad[i] + f));
      assert.ok(total >= -1e-9 * r.staticTyreLoad[i], `${wheel}: total tyre force ${total} N`);
    });
    const { tyreWork, dissipated } = r.energyBalance;
    const scale = Math.max(...r.energy.map(Math.abs));
    const miss = Math.max(...r.energy.map((e, k) => Math.abs(e - r.energy[0] - tyreWork[k] + dissipated[k])));
    assert.ok(miss <= 1e-4 * scale, `energy misses by ${miss} J of ${scale} J`);
    assert.equal(r.ride.wheelLift, true);
  }
  const times = runs.map((r) => r.contactEvents.map((e) => e.time));
  assert.ok(times.every((t) => t.length === times[0].length), JSON.stringify(times));
  const gap = (a, b) => Math.max(...a.map((t, i) => Math.abs(t - b[i])));
  assert.ok(gap(times[1], times[2]) <= gap(times[0], times[1]) + 1e-12 && gap(times[1], times[2]) < 1e-5, JSON.stringify(times));
});

test("tyreContact is checked like every option", () => {
  assert.throws(() => transientResponse(car, { duration: 1, timeStep: 1e-3, tyreContact: "sticky" }), (e) => e.field === "tyreContact" && /"linear" or "unilateral"/.test(e.expected));
});
