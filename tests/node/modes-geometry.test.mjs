// The mode view's geometry (www/figures/modes/geometry.js) and its ground grid (camera.js) against
// positions worked out by hand from the domain's conventions: y1 is the front right wheel, y2 front
// left, y3 rear right, y4 rear left; front body corners x3 + L1·λ ∓ B·γ, rear corners
// x3 − L2·λ ∓ B·γ, axle ends x1 ∓ B·γ1 and x2 ∓ B·γ2 (− on the right): λ > 0 raises the front,
// γ > 0 the left. The coordinates and wheels come from the solver's modelInfo(), so the test also
// checks that the model's order is the one the drawing assumes.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { initSync, modelInfo, defaultParameters } from "../../www/pkg/fullcar.js";
import {
  coordinateRoles, wheelLayout, cornerDisplacements, drawScale, modeMotion, forcedMotion, sceneAt, roadInputs,
  drivenChoices, wheelsOption, speedFor, CORNER_DRAWN,
} from "../../www/figures/modes/geometry.js";
import { groundGrid, viewCamera, niceStep } from "../../www/figures/modes/camera.js";

initSync({ module: fs.readFileSync(new URL("../../www/pkg/fullcar_bg.wasm", import.meta.url)) });
const info = modelInfo();
const roles = coordinateRoles(info.dofs);
const wheels = wheelLayout(info.inputs);
const car = defaultParameters(); // the paper's car: L1 = 1.0, L2 = 2.5, B = 0.75 m

/** A coordinate vector in the model's order from values by the paper's names. */
function vector(values) {
  return info.dofs.map((d) => values[d.name] ?? 0);
}

const close = (actual, expected, message) => assert.ok(Math.abs(actual - expected) < 1e-12, `${message}: ${actual} ≠ ${expected}`);

test("the paper's car has the geometry the hand calculation uses", () => {
  assert.deepEqual([car.L1, car.L2, car.B], [1.0, 2.5, 0.75]);
  assert.deepEqual(wheels.map((w) => [w.name, w.front, w.right]),
    [["y1", true, true], ["y2", true, false], ["y3", false, true], ["y4", false, false]]);
});

test("a body whose G3 lies e to the left rolls its right corners on the arm B + e and its left ones on B − e", () => {
  const offset = { ...car, e: 0.1 };
  const q = vector({ x3: 0.01, gamma: 0.03 });
  const { corners, axleEnds } = cornerDisplacements(q, roles, wheels, offset);
  // By hand, (B + e)·γ = 0.85·0.03 = 0.0255 on the right and (B − e)·γ = 0.65·0.03 = 0.0195 on the left.
  close(corners[0], 0.01 - 0.0255, "y1 front right");
  close(corners[1], 0.01 + 0.0195, "y2 front left");
  close(corners[3], 0.01 + 0.0195, "y4 rear left");
  assert.deepEqual(axleEnds, [0, 0, 0, 0], "the axles stay symmetric and still");
  const scene = sceneAt(modeMotion({ shape: q, frequencyHz: 1 }, 4), 1, 0, roles, wheels, offset);
  assert.deepEqual(scene.g3, [0, 0.1], "G3 is drawn e to the left of the centre line");
  close(scene.bodyDz(0, 0.1), 0.01, "G3 itself only bounces");
});

test("body corners move x3 ± L·λ ± B·γ: pitch raises the front, roll the left", () => {
  const q = vector({ x3: 0.01, lambda: 0.02, gamma: 0.03 });
  const { corners, axleEnds } = cornerDisplacements(q, roles, wheels, car);
  // By hand, L1·λ = 0.02, L2·λ = 0.05, B·γ = 0.0225:
  close(corners[0], 0.01 + 0.02 - 0.0225, "y1 front right"); // 0.0075
  close(corners[1], 0.01 + 0.02 + 0.0225, "y2 front left"); // 0.0525
  close(corners[2], 0.01 - 0.05 - 0.0225, "y3 rear right"); // −0.0625
  close(corners[3], 0.01 - 0.05 + 0.0225, "y4 rear left"); // −0.0175
  assert.deepEqual(axleEnds, [0, 0, 0, 0], "the axles stay still");
});

test("axle ends move x1 ∓ B·γ1 and x2 ∓ B·γ2, minus on the right", () => {
  const q = vector({ x1: 0.004, gamma1: 0.005, x2: -0.002, gamma2: 0.006 });
  const { corners, axleEnds } = cornerDisplacements(q, roles, wheels, car);
  // By hand, B·γ1 = 0.00375, B·γ2 = 0.0045:
  close(axleEnds[0], 0.004 - 0.00375, "front right end"); // 0.00025
  close(axleEnds[1], 0.004 + 0.00375, "front left end"); // 0.00775
  close(axleEnds[2], -0.002 - 0.0045, "rear right end"); // −0.0065
  close(axleEnds[3], -0.002 + 0.0045, "rear left end"); // 0.0025
  assert.deepEqual(corners, [0, 0, 0, 0], "the body stays still");
});

test("the drawing scale makes the largest corner move 15 cm", () => {
  const shape = vector({ x1: 0.004, x3: 0.01, lambda: 0.02, gamma: 0.03 });
  const mode = { shape, frequencyHz: 2 };
  const scale = drawScale(modeMotion(mode, wheels.length), roles, wheels, car);
  // The largest is the rear right corner, |0.01 − 0.05 − 0.0225| = 0.0625 m: 0.15 / 0.0625 = 2.4.
  close(scale, 2.4, "scale");
  assert.equal(CORNER_DRAWN, 0.15);
  const scene = sceneAt(modeMotion(mode, wheels.length), scale, 0, roles, wheels, car);
  close(scene.wheels[2].corner, -0.15, "rear right corner as drawn at ωt = 0");
  close(scene.wheels[0].corner, 2.4 * 0.0075, "front right corner as drawn");
  const half = sceneAt(modeMotion(mode, wheels.length), scale, Math.PI, roles, wheels, car);
  close(half.wheels[2].corner, 0.15, "half a period later the corner is at the other extreme");
});

test("a forced motion is scaled by its largest amplitude, the road's included, and moves as a·cos(ωt + φ)", () => {
  // Road 1 cm at y1 only; x3 amplitude 4 mm at phase 90°: a quarter period later it is at −4 mm.
  const amplitude = vector({ x3: 0.004 });
  const phaseDeg = vector({ x3: 90 });
  const option = wheelsOption(drivenChoices(wheels)[0], wheels);
  assert.deepEqual(option, { y1: { amplitude: 0.01, phaseDeg: 0 } });
  const motion = forcedMotion({ amplitude, phaseDeg, frequencyHz: 3 }, roadInputs(wheels, option));
  const scale = drawScale(motion, roles, wheels, car);
  close(scale, 0.15 / 0.01, "the road's 1 cm is the largest motion");
  const quarter = sceneAt(motion, 1, Math.PI / 2, roles, wheels, car);
  close(quarter.wheels[1].corner, -0.004, "cos(π/2 + π/2) = −1");
  close(quarter.wheels[0].road, 0, "the road at y1 crosses zero a quarter period on");
  close(sceneAt(motion, 1, 0, roles, wheels, car).wheels[0].road, 0.01, "and is at its crest at ωt = 0");
});

test("the pure roll input drives the right wheels up and the left ones down", () => {
  const roll = drivenChoices(wheels).find((c) => c.kind === "roll");
  assert.deepEqual(wheelsOption(roll, wheels), {
    y1: { amplitude: 0.01, phaseDeg: 0 }, y2: { amplitude: 0.01, phaseDeg: 180 },
    y3: { amplitude: 0.01, phaseDeg: 0 }, y4: { amplitude: 0.01, phaseDeg: 180 },
  });
});

test("auto speed slows a mode to at most about 1 Hz on screen", () => {
  assert.equal(speedFor(0.9, "auto"), 1);
  assert.equal(speedFor(1.8, "auto"), 1 / 2);
  assert.equal(speedFor(11.29, "auto"), 1 / 20); // 11.29/10 = 1.13 Hz is above 1.05
  assert.equal(speedFor(11.29, "3"), 1 / 10);
});

test("the ground grid is bounded by the screen, not the metres", () => {
  assert.equal(niceStep(0.39), 0.5);
  assert.equal(niceStep(3), 5);
  assert.equal(niceStep(1), 1);
  const size = { width: 1200, height: 750 };
  const count = (params) => {
    const scene = sceneAt(modeMotion({ shape: vector({ x3: 1 }), frequencyHz: 1 }, wheels.length), 0.15, 0, roles, wheels, params);
    const camera = viewCamera("main", scene, size, { yaw: -0.72, elevation: 0.42 });
    return groundGrid(scene, camera.pixelsPerMetre);
  };
  const paper = count(car);
  // The paper's car, 6.2 m × 3.3 m of ground at about 120 px/m: lines every 0.5 m.
  assert.ok(paper.length >= 10 && paper.length <= 40, `${paper.length} lines for the paper's car`);
  for (const params of [{ ...car, B: 1e12 }, { ...car, L1: 1e7 }, { ...car, L1: 1e12, L2: 1e12, B: 1e12 }]) {
    const lines = count(params);
    assert.ok(lines.length <= 2 * 64 + 4, `${lines.length} lines for L1 = ${params.L1}, B = ${params.B}`);
    assert.ok(lines.every(([a, b]) => [...a, ...b].every(Number.isFinite)), "every line has finite ends");
  }
});
