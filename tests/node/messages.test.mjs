// The page's words for the solver's refusals (www/lib/messages.js), driven by the real solver: a
// range refusal says "between … and …" (or "at least …", "greater than 0") from the numbers the
// solver's Error carries, in its unit; the exact method's refusal of a car whose time scales lie too
// far apart says what is wrong with the car and which parameter lies beyond road cars; every
// message is a sentence that names its field, with no "≤", no "expected …", no "it must be a car
// whose …".
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as solver from "../../www/pkg/fullcar.js";
import { parameterRefused, solverRefusal, beyondRoadCars, rangeWords, plainExpected } from "../../www/lib/messages.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
solver.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });
const paper = solver.defaultParameters();
const { parameters } = solver.modelInfo();
const parameter = (name) => parameters.find((p) => p.name === name);
const step = { y1: { kind: "step", height: 0.05, delay: 0.1 } };

/** The Error the solver throws for `call`. */
function refusal(call) {
  try {
    call();
  } catch (error) {
    return error;
  }
  assert.fail("the solver answered instead of refusing");
}

/** What every message must be: a sentence, with none of the solver's symbols or phrasing. */
function assertSentence(message, label) {
  assert.match(message, /^[A-Z“a-z]/, `${label}: starts a sentence: ${message}`);
  assert.match(message, /\.$/, `${label}: ends with a full stop: ${message}`);
  for (const banned of ["≤", "≥", " > ", " < ", "expected ", "is invalid", "it must be a car whose", "a finite number", "1e12", "1e-9"]) {
    assert.ok(!message.includes(banned), `${label}: no “${banned}” in: ${message}`);
  }
}

test("a negative mass, a mass too small and a stiffness too large are refused between the solver's bounds, in the unit", () => {
  for (const [name, value, shown, unit] of [["m3", -5, "-5", "kg"], ["m3", 1e-12, "1e-12", "kg"], ["k2", 1e13, "1×10¹³", "N/m"], ["I1", 0, "0", "kg·m²"]]) {
    const error = refusal(() => solver.validateParameters({ ...paper, [name]: value }));
    // The solver's own numbers: a strictly positive value from 1e-9 up to 1e12.
    assert.equal(error.min, 1e-9);
    assert.equal(error.max, 1e12);
    assert.equal(error.unit, unit);
    const message = parameterRefused(parameter(name), error, paper[name]);
    assertSentence(message, `${name} = ${value}`);
    assert.ok(message.startsWith(`${name} = ${shown} ${unit} is refused (${parameter(name).description})`), message);
    assert.ok(message.includes(`it must be between 1×10⁻⁹ and 1×10¹² ${unit}.`), message);
    assert.ok(message.endsWith(`The figures still show ${name} = ${paper[name]} ${unit}.`), message);
  }
});

test("a seat mass below zero reads from 0; an offset may be negative down to minus the largest", () => {
  const seat = refusal(() => solver.validateParameters({ ...paper, ms: -1 }));
  assert.equal(seat.min, 0);
  assert.match(parameterRefused(parameter("ms"), seat, 0), /: it must be between 0 and 1×10¹² kg\. /);
  const offset = refusal(() => solver.validateParameters({ ...paper, e: -2e12 }));
  assert.equal(offset.min, -offset.max);
  const message = parameterRefused(parameter("e"), offset, 0);
  assertSentence(message, "e = -2e12");
  assert.match(message, /^e = −2×10¹² m is refused .*: it must be between −1×10¹² and 1×10¹² m\. /);
});

test("a value that is not a number says what the field takes", () => {
  const error = refusal(() => solver.validateParameters({ ...paper, B: "wide" }));
  const message = parameterRefused(parameter("B"), error, paper.B);
  assertSentence(message, "B = wide");
  assert.match(message, /^B = the string "wide" is refused .*: it must be a number\. /);
});

test("B = 1e6 on the exact method: the car, not the step, is the cause, and B is named with road cars' range", () => {
  const car = { ...paper, B: 1e6 };
  const error = refusal(() => solver.transientResponse(car, { duration: 1, timeStep: 1e-3, method: "exact", wheels: step }));
  assert.equal(error.field, "timeStep");
  assert.match(error.expected, /matrix exponential/, "the solver's refusal is the exact method's");
  // What the message claims, checked with the solver: a shorter step and RK4 are refused too.
  assert.equal(refusal(() => solver.transientResponse(car, { duration: 1, timeStep: 1e-4, method: "exact", wheels: step })).field, "timeStep");
  assert.match(refusal(() => solver.transientResponse(car, { duration: 1, timeStep: 1e-3, method: "rk4", wheels: step })).expected, /RK4's stability limit/);
  const beyond = beyondRoadCars(parameters, car);
  const [low, high] = parameter("B").physicalRange;
  assert.deepEqual(beyond, [`B = 1×10⁶ m, where road cars have ${low} to ${high} m`], "only B lies beyond road cars");
  const message = solverRefusal(error, { label: "Time step", unit: "s", beyond });
  assertSentence(message, "B = 1e6");
  assert.ok(message.startsWith("The exact method cannot compute this car accurately with a time step of 0.001 s:"), message);
  assert.match(message, /fastest and slowest motions lie too many orders of magnitude apart/);
  assert.match(message, /neither a shorter step nor RK4 gets round it/);
  assert.ok(message.includes(`check the car's parameters (B = 1×10⁶ m, where road cars have ${low} to ${high} m).`), message);
  assert.ok(!/matrix exponential/.test(message), "no matrix exponential in a student's message");
});

/**
 * RK4's stability limit from its definition: the longest step h for which every eigenvalue s of the
 * damped car (dampedModes: s = real ± i·imag) has |R(hs)| ≤ 1, R(z) = 1 + z + z²/2 + z³/6 + z⁴/24
 * the method's amplification, found by bisection on that inequality alone.
 */
function rk4LimitByDefinition(params) {
  const modes = solver.dampedModes(params);
  assert.ok(modes.length === 7 && modes.every((m) => m.oscillatory), "every mode of the paper's car is a conjugate pair, so one of each pair stands for both");
  const amplification = (re, im) => {
    // R(z) for z = re + i·im, by Horner's rule in complex arithmetic.
    let [a, b] = [1 / 24, 0];
    for (const c of [1 / 6, 1 / 2, 1, 1]) [a, b] = [a * re - b * im + c, a * im + b * re];
    return Math.hypot(a, b);
  };
  const stable = (h) => modes.every((m) => amplification(h * m.real, h * m.imag) <= 1);
  let [lo, hi] = [0, 1];
  while (stable(hi)) [lo, hi] = [hi, 2 * hi];
  for (let i = 0; i < 200 && hi - lo > 1e-15 * hi; i++) {
    const mid = (lo + hi) / 2;
    if (stable(mid)) lo = mid;
    else hi = mid;
  }
  return lo;
}

/** The Error's own fields as a plain object, without its message and `expected` text. */
const fieldsOnly = ({ field, value, kind, min, max, limit, unit, parameter }) => ({ field, value, kind, min, max, limit, unit, parameter });

test("the RK4 refusal carries its kind and its limit, the step RK4's stability region allows, in seconds", () => {
  const error = refusal(() => solver.transientResponse(paper, { duration: 1, timeStep: 0.05, method: "rk4", wheels: step }));
  assert.equal(error.field, "timeStep");
  assert.equal(error.kind, "rk4StepLimit");
  assert.equal(error.unit, "s");
  const limit = rk4LimitByDefinition(paper);
  assert.ok(Math.abs(error.limit / limit - 1) < 1e-6, `the limit ${error.limit} s is RK4's ${limit} s`);
  assert.equal(error.min, undefined, "a limit, not a range");
  assert.equal(error.max, undefined, "a limit, not a range");
  // The page words it from the fields alone: the same sentence without the solver's English.
  const options = { label: "Time step", unit: "s" };
  assert.equal(solverRefusal(fieldsOnly(error), options), solverRefusal(error, options));
  assert.ok(solverRefusal(error, options).includes(`it must be below ${limit.toPrecision(3)} s`), solverRefusal(error, options));
  // Just within the limit RK4 runs.
  assert.ok(solver.transientResponse(paper, { duration: 0.2, timeStep: limit * 0.999, method: "rk4", wheels: step }).time.length > 1);
});

test("the exact method's refusal carries its kind, and its limit is one of the method's stated bounds", () => {
  const car = { ...paper, B: 1e6 };
  const error = refusal(() => solver.transientResponse(car, { duration: 1, timeStep: 1e-3, method: "exact", wheels: step }));
  assert.equal(error.kind, "exactAccuracy");
  // The bounds the README states: a step may raise the free car's energy by a factor 1 + 1e-8 at
  // most, drift from equilibrium by 1e-5 of it over the run, gain 1e-6 of its peak energy.
  if (error.limit !== undefined) {
    assert.ok([1 + 1e-8, 1e-5, 1e-6].includes(error.limit), `limit ${error.limit}`);
    assert.equal(error.unit, "");
  }
  const beyond = beyondRoadCars(parameters, car);
  assert.equal(solverRefusal(fieldsOnly(error), { label: "Time step", unit: "s", beyond }), solverRefusal(error, { label: "Time step", unit: "s", beyond }));
});

test("an RK4 step beyond the stability limit quotes the solver's limit", () => {
  const run = solver.transientResponse(paper, { duration: 0.2, timeStep: 1e-3, method: "rk4", wheels: step });
  const limit = run.stats.stabilityLimit;
  const error = refusal(() => solver.transientResponse(paper, { duration: 1, timeStep: 0.05, method: "rk4", wheels: step }));
  const message = solverRefusal(error, { label: "Time step", unit: "s" });
  assertSentence(message, "RK4 0.05 s");
  const [, quoted] = /it must be below ([\d.]+) s/.exec(message) ?? [];
  assert.ok(Math.abs(Number(quoted) / limit - 1) < 5e-3, `the limit ${quoted} s is the run's ${limit} s`);
  assert.match(message, /^Time step 0\.05 s is too long for RK4 on this car .*: use a shorter step or the exact method\.$/);
});

test("option refusals read as sentences: ranges from the numbers, other limits with their symbols in words", () => {
  const cases = [
    ["a duration too long", () => solver.transientResponse(paper, { duration: 1e6, timeStep: 1e-3 }), { label: "Duration", unit: "s" }, /^Duration = 1×10⁶ s is refused: it must be greater than 0 and at most 3\s600 s\.$/],
    ["a negative time step", () => solver.transientResponse(paper, { duration: 1, timeStep: -1 }), { label: "Time step", unit: "s" }, /^Time step = -1 s is refused: it must be between 1×10⁻⁷ and 1 s\.$/],
    ["a negative skyhook gain", () => solver.transientResponse(paper, { duration: 1, timeStep: 1e-3, control: { kind: "skyhook", gain: -5 } }), {}, /^control\.gain = -5 N·s\/m is refused: it must be between 0 and 1×10⁶ N·s\/m\.$/],
    ["a free LQR force", () => new solver.Car(paper).rideSpectrum({ roadClass: "C", speedMps: 20, control: { kind: "lqr", weights: { travel: 1, tyre: 1, force: 0 } } }), {}, /^control\.weights\.force = 0 is refused: it must be greater than 0\.$/],
    ["a negative frequency", () => solver.frequencyResponse(paper, { frequenciesHz: [-1], wheels: { y1: { amplitude: 0.01 } } }), {}, /^frequenciesHz\[0\] = -1 Hz is refused: it must be between 0 and 10\s000 Hz\.$/],
    ["an unknown option", () => solver.transientResponse(paper, { duration: 1, timeStep: 1e-3, metod: "rk4" }), {}, /^“metod” is not a setting the solver knows here: it takes one of duration, timeStep, method, /],
  ];
  for (const [label, call, options, pattern] of cases) {
    const error = refusal(call);
    const message = solverRefusal(error, options);
    assertSentence(message, label);
    assert.match(message, pattern, `${label}: ${message}`);
  }
});

test("option refusals carry their range as numbers: the API's documented limits (README), in the field's unit", () => {
  // README, "Limits": 200 000 time steps of at least 10⁻⁷ s, durations up to 3600 s; a harmonic
  // signal up to 10 kHz; a bump driven at 0.01 to 200 m/s; a ride on a road at up to 200 m/s.
  const cases = [
    ["duration", () => solver.transientResponse(paper, { duration: 1e6, timeStep: 1e-3 }), { min: Number.MIN_VALUE, max: 3600, unit: "s" }],
    ["timeStep", () => solver.transientResponse(paper, { duration: 2, timeStep: 5e-8 }), { min: 1e-7, max: 2, unit: "s" }],
    ["timeStep", () => solver.transientResponse(paper, { duration: 10, timeStep: 1e-6 }), { min: 10 / 200000, unit: "s" }],
    ["wheels.y1.frequencyHz", () => solver.transientResponse(paper, { duration: 1, timeStep: 1e-3, wheels: { y1: { kind: "harmonic", amplitude: 0.01, frequencyHz: 2e4 } } }), { min: 0, max: 1e4, unit: "Hz" }],
    ["road.speed", () => solver.transientResponse(paper, { duration: 1, timeStep: 1e-3, road: { kind: "bump", length: 0.5, height: 0.05, speed: 300 } }), { min: 0.01, max: 200, unit: "m/s" }],
    ["speedMps", () => solver.rideSpectrum(paper, { roadClass: "C", speedMps: 0 }), { min: Number.MIN_VALUE, max: 200, unit: "m/s" }],
  ];
  for (const [field, call, want] of cases) {
    const error = refusal(call);
    assert.equal(error.field, field);
    assert.equal(error.unit, want.unit, `${field}: unit`);
    if (want.min === Number.MIN_VALUE) assert.ok(error.min > 0 && error.min < 1e-300, `${field}: greater than 0 (${error.min})`);
    else assert.ok(Math.abs(error.min - want.min) <= 1e-12 * want.min, `${field}: min ${error.min}, want ${want.min}`);
    if ("max" in want) assert.equal(error.max, want.max, `${field}: max`);
    else assert.equal(error.max, undefined, `${field}: no max`);
    assertSentence(solverRefusal(error), field);
  }
});

test("the range words follow the numbers alone", () => {
  assert.equal(rangeWords({ min: 1e-9, max: 1e12, unit: "N/m" }), "between 1×10⁻⁹ and 1×10¹² N/m");
  assert.equal(rangeWords({ min: 0, unit: "kg" }), "at least 0 kg");
  assert.equal(rangeWords({ max: 0.02, unit: "s" }), "at most 0.02 s");
  assert.equal(rangeWords({ min: Number.MIN_VALUE, unit: "" }), "greater than 0");
  assert.equal(rangeWords({}), "");
  assert.equal(plainExpected("a speed > 0 and ≤ 200 m/s"), "a speed greater than 0 and at most 200 m/s");
  assert.equal(plainExpected("a step ≥ 1e-7 s"), "a step of at least 1×10⁻⁷ s");
  assert.equal(plainExpected("ISO 2631-1 class y1"), "ISO 2631-1 class y1", "names and standards are left as they are");
});
