// Exercises (www/lib/exercise.js) against the built solver: the link round-trips and holds no answer,
// a student id always draws the same car within the ranges, and the checks judge answers whose
// expected values come from the paper (its table of natural frequencies, its printed stiffness
// entries) and from closed forms (V = f·L, ω = 2πf, 1 m/s = 3.6 km/h).
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as solver from "../../www/pkg/fullcar.js";
import { createModel } from "../../www/lib/model.js";
import {
  encodeExercise, decodeExercise, exerciseCar, answerOf, checkNumber, checkExpression, probeCars, parseExpression,
  READY_EXERCISES, scoreOf, withinTolerance, readNumber, exerciseCarProblem,
} from "../../www/lib/exercise.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
solver.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });
const model = createModel({ info: solver.modelInfo(), presets: solver.presets(), transientPresets: solver.transientPresets(), defaults: solver.defaultParameters() });
const names = model.parameters.map((p) => p.name);
const schema = { parameters: names, panels: ["parameters", "frequencies", "matrices", "road", "transient"], dofs: model.dofNames, matrices: model.matrixColumns(), wheels: model.wheelNames, roads: model.roads };
const solve = (params, fn) => {
  const car = new solver.Car(params);
  try {
    return fn(car);
  } finally {
    car.free();
  }
};
const paper = solver.defaultParameters();
// The paper's table of natural frequencies (section 3), Hz.
const PAPER = { "1.1": 1.795, "1.2": 3.870, "2.1": 2.129 };

test("a link round-trips, holds only questions, and a damaged one is refused with the reason", () => {
  for (const spec of READY_EXERCISES) {
    const text = encodeExercise(spec);
    assert.match(text, /^[A-Za-z0-9_-]+$/, "base64url");
    const { spec: back, error } = decodeExercise(text, schema);
    assert.equal(error, undefined);
    assert.equal(back.questions.length, spec.questions.length);
    assert.equal(back.title, spec.title);
  }
  const json = JSON.stringify(READY_EXERCISES[1]);
  assert.ok(!/64\.6|6[45]\.\d/.test(json), "the road exercise's link does not hold its answer (about 64.6 km/h)");
  assert.match(decodeExercise("%%%", schema).error, /damaged/);
  assert.match(decodeExercise(encodeExercise({ v: 1, questions: [{ kind: "frequency" }] }), schema).error, /Question 1: it names no mode/);
  assert.match(decodeExercise(encodeExercise({ v: 1, params: { k_2: 1 }, questions: [{ kind: "frequency", mode: "1.1" }] }), schema).error, /k_2.*not a parameter/);
  assert.match(decodeExercise(encodeExercise({ v: 2, questions: [] }), schema).error, /version 2/);
});

test("a student id draws the same car every time, another id another car, within the ranges at 3 significant figures", () => {
  const spec = decodeExercise(encodeExercise(READY_EXERCISES[0]), schema).spec;
  const a = exerciseCar(spec, paper, "s1001");
  const again = exerciseCar(spec, paper, " S1001 ");
  const b = exerciseCar(spec, paper, "s1002");
  assert.deepEqual(a, again, "ids are read without case or surrounding spaces");
  assert.notDeepEqual(a, b);
  for (const [name, [low, high]] of Object.entries(spec.random)) {
    for (const car of [a, b]) {
      assert.ok(car[name] >= low && car[name] <= high, `${name} = ${car[name]} in [${low}, ${high}]`);
      assert.equal(Number(car[name].toPrecision(3)), car[name]);
    }
  }
  assert.equal(a.k1, paper.k1, "the parameters not drawn are the preset's");
});

test("the paper's car: a frequency answer is right, right in rad/s, off by 2π, or wrong, as the paper's table says", () => {
  for (const [mode, printed] of Object.entries(PAPER)) {
    const { value } = answerOf({ kind: "frequency", mode, unit: "Hz" }, { params: paper, model, solve });
    const tol = { rel: 0.01 };
    assert.equal(checkNumber(String(printed), value, { tol, unit: "Hz" }).verdict, "right", `mode ${mode}: ${printed} Hz`);
    assert.equal(checkNumber(`${printed * 2 * Math.PI} rad/s`, value, { tol, unit: "Hz" }).verdict, "right", "a unit typed after the number is converted");
    assert.equal(checkNumber(String(printed * 2 * Math.PI), value, { tol, unit: "Hz" }).verdict, "twopi", "ω given for f");
    assert.equal(checkNumber(String(printed / (2 * Math.PI)), value, { tol, unit: "Hz" }).verdict, "twopi");
    assert.equal(checkNumber(String(printed * 1.2), value, { tol, unit: "Hz" }).verdict, "wrong");
    assert.equal(checkNumber("abc", value, { tol, unit: "Hz" }).verdict, "invalid");
  }
  const pitch = answerOf({ kind: "dominant", mode: "1.2" }, { params: paper, model, solve });
  assert.equal(pitch.choice, "lambda", "the paper's second bounce-pitch mode is the body's pitch");
});

test("critical speed on a 10 m wave: V = f·L from the paper's 1.795 Hz, and a speed in m/s is named as such", () => {
  const { value } = answerOf({ kind: "criticalSpeed", mode: "1.1", wavelength: 10, unit: "km/h", tracks: "inPhase" }, { params: paper, model, solve });
  const expected = PAPER["1.1"] * 10 * 3.6; // eq. (21), km/h
  const tol = { rel: 0.01 };
  assert.equal(checkNumber(expected.toFixed(1), value, { tol, unit: "km/h" }).verdict, "right");
  assert.equal(checkNumber((expected / 3.6).toFixed(2), value, { tol, unit: "km/h" }).verdict, "unit");
  assert.equal(checkNumber(`${(expected / 3.6).toFixed(2)} m/s`, value, { tol, unit: "km/h" }).verdict, "right");
  assert.equal(checkNumber((2 * Math.PI * expected).toFixed(0), value, { tol, unit: "km/h" }).verdict, "twopi");
});

test("a symbolic stiffness entry: the paper's printed 2(k1 + k2)B² and 2(k2L1² + k3L2²) are right, wrong forms are not", () => {
  const entry = (i, j) => (params) => solve(params, (c) => c.systemMatrices().K[i][j]);
  const gamma1 = model.dofs.findIndex((d) => d.name === "gamma1");
  const lambda = model.dofs.findIndex((d) => d.name === "lambda");
  const cars = probeCars(paper);
  assert.equal(checkExpression("2(k1 + k2)B^2", { names, cars, entryAt: entry(gamma1, gamma1) }).verdict, "right");
  assert.equal(checkExpression("2*k1*B**2 + 2 k2 B²", { names, cars, entryAt: entry(gamma1, gamma1) }).verdict, "right");
  assert.equal(checkExpression("2*(k2*L1^2 + k3*L2^2)", { names, cars, entryAt: entry(lambda, lambda) }).verdict, "right");
  assert.equal(checkExpression("2*(k2*L1 + k3*L2)", { names, cars, entryAt: entry(lambda, lambda) }).verdict, "wrong");
  assert.equal(checkExpression("-2(k1 + k2)B^2", { names, cars, entryAt: entry(gamma1, gamma1) }).verdict, "sign");
  assert.equal(checkExpression("2*(k1 + k9)", { names, cars, entryAt: entry(gamma1, gamma1) }).verdict, "invalid");
  assert.throws(() => parseExpression("alert(1)", names), /not a parameter/);
  assert.throws(() => parseExpression("(k1 + k2", names), /not closed/);
});

test("tolerances: relative and significant figures", () => {
  assert.ok(withinTolerance(1.0099, 1, { rel: 0.01 }));
  assert.ok(!withinTolerance(1.0101, 1, { rel: 0.01 }));
  assert.ok(withinTolerance(1.7949, 1.795, { sig: 3 }) && withinTolerance(1.7951, 1.7954, { sig: 3 }));
  assert.ok(!withinTolerance(1.806, 1.795, { sig: 3 }));
  assert.deepEqual(readNumber("1,25 Hz"), { number: 1.25, unit: "Hz" });
  assert.equal(readNumber("Hz"), null);
});

test("score and status: a question whose solution was shown before it was answered counts nothing", () => {
  assert.deepEqual(scoreOf([{ right: true }, { right: false }], 80), { score: 50, right: 1, total: 2, done: false, status: "incomplete" });
  assert.equal(scoreOf([{ right: true }, { right: true }], 80).status, "passed");
  assert.equal(scoreOf([{ right: true }, { revealed: true, revealedFirst: true }], 80).status, "failed");
});

test("a drawn value rounded to 3 significant figures stays within a narrow range", () => {
  // Every value of [1234, 1236] rounds to 1230 or 1240 at three figures, both outside: the ends bound it.
  const spec = { params: {}, seed: "narrow", random: { m3: [1234, 1236] } };
  for (let i = 0; i < 50; i += 1) {
    const { m3 } = exerciseCar(spec, paper, `s${i}`);
    assert.ok(m3 >= 1234 && m3 <= 1236, `m3 = ${m3} in [1234, 1236]`);
  }
});

test("an exercise whose car the solver refuses is named with the parameter, before any car is used", () => {
  const validate = (params) => solver.validateParameters(params);
  const base = { params: {}, random: {}, questions: [{ kind: "frequency", mode: "1.1" }] };
  assert.equal(exerciseCarProblem(base, paper, validate), null);
  assert.equal(exerciseCarProblem({ ...base, random: { m3: [850, 1250] } }, paper, validate), null);
  assert.match(exerciseCarProblem({ ...base, params: { m3: 1e308 } }, paper, validate), /m3/);
  assert.match(exerciseCarProblem({ ...base, random: { m3: [-1e308, 1e308] } }, paper, validate), /range for m3.*too wide/);
  // The solver's refusal is worded from its fields (its range in numbers, in the unit), never quoted raw.
  const end = exerciseCarProblem({ ...base, random: { k2: [-1, 5e4] } }, paper, validate);
  assert.match(end, /^The exercise draws k2 from \[-1, 50000\], but the solver refuses one end of that range\. k2 = -1 N\/m is refused: it must be between 1×10⁻⁹ and 1×10¹² N\/m\.$/, end);
  const question = exerciseCarProblem({ ...base, questions: [{ kind: "frequency", mode: "1.1", car: { m1: 0 } }] }, paper, validate);
  assert.match(question, /^The exercise's question 1 sets a car that cannot be built\. m1 = 0 kg is refused: it must be between/, question);
  for (const message of [end, question]) assert.ok(!/is invalid|expected |≤/.test(message), `no raw solver text: ${message}`);
});

test("the worked solutions of a frequency and of a critical speed do not say what moves (another question asks that)", () => {
  const modes = solve(paper, (c) => c.naturalModes());
  for (const mode of modes) {
    const said = [
      answerOf({ kind: "frequency", mode: mode.id, unit: "Hz" }, { params: paper, model, solve }),
      answerOf({ kind: "criticalSpeed", mode: mode.id, wavelength: 10, unit: "km/h", tracks: "antiPhase" }, { params: paper, model, solve }),
    ].flatMap((worked) => worked.steps).join(" ");
    for (const words of [mode.label, mode.name, model.dof(mode.dominant).description]) assert.ok(!said.includes(words), `mode ${mode.id}'s solutions say “${words}”`);
  }
});

test("a control question is answered on the controlled car's ride, and its force is checked in newtons", () => {
  const question = { kind: "control", controller: "skyhook", gain: 2000, roadClass: "C", speedKmh: 72, measure: "actuatorForce", tol: { rel: 0.02 } };
  const { spec, error } = decodeExercise(encodeExercise({ v: 1, questions: [question] }), schema);
  assert.equal(error, undefined);
  const answer = answerOf(spec.questions[0], { params: paper, model, solve });
  // The question's path (link, validation, answer) reaches the controlled ride spectrum itself,
  // whose numbers the crate's tests check against the independent reference (tests/reference/control.py).
  const direct = solve(paper, (c) => c.rideSpectrum({ roadClass: "C", speedMps: 20, control: { kind: "skyhook", gain: 2000 } }).rms.actuatorForce.F1);
  assert.ok(Math.abs(answer.value - direct) <= 1e-12 * direct, `${answer.value} vs ${direct}`);
  assert.equal(checkNumber(`${answer.value / 1000} kN`, answer.value, { tol: { rel: 0.02 }, unit: "N" }).verdict, "right");
  assert.match(decodeExercise(encodeExercise({ v: 1, questions: [{ ...question, controller: "lqr" }] }), schema).error, /controller must be one of/);
  assert.match(decodeExercise(encodeExercise({ v: 1, questions: [{ ...question, gain: -1 }] }), schema).error, /gain/);
});
