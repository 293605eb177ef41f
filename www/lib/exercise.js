// Exercises as links. An exercise is a plain object (the car, or a seeded random car; the questions
// with their tolerances and units; which panels are shown and which parameters are locked) carried
// in the page's address as `?exercise=` base64url JSON. The link holds only the questions, never an
// answer: every answer is computed with the solver when the student asks for a check (answerOf), so
// neither the address nor the page's markup holds it before then. This module knows no DOM.

import { solverRefusal } from "./messages.js";

/** The exercise format's version; a link of another version is refused with the reason. */
export const VERSION = 1;

/**
 * The question kinds, with what each asks, its unit, and the derivation step or panel a hint opens;
 * `shows` marks a panel that shows the answer itself (the matrices with numbers, a table of critical speeds).
 */
export const KINDS = {
  frequency: { name: "natural frequency of a mode", unit: "Hz", hint: { step: "eigenproblem", panel: "derivation" } },
  dominant: { name: "which coordinate a mode moves most", unit: "", hint: { step: "eigenproblem", panel: "derivation" } },
  matrix: { name: "an entry of a matrix", unit: "SI", hint: { step: "matrix-form", panel: "derivation", shows: true } },
  criticalSpeed: { name: "critical speed on a wavy road", unit: "km/h", hint: { panel: "road", shows: true } },
  amplitudeRatio: { name: "amplitude ratio at a frequency", unit: "", hint: { panel: "frf", shows: true } },
  transient: { name: "peak or RMS of a transient", unit: "", hint: { panel: "transient", shows: true } },
  ride: { name: "RMS ride measure on a random road", unit: "", hint: { panel: "ride", shows: true } },
  control: { name: "ride measure with an active controller", unit: "", hint: { panel: "control", shows: true } },
};

/** The transient measures a question can ask for: where they sit in transientResponse()'s result, and their units. */
export const TRANSIENT_MEASURES = {
  peakAcceleration: { name: "peak body acceleration", unit: "m/s²", read: (r) => r.ride.peakAcceleration },
  weightedRms: { name: "Wk-weighted RMS body acceleration (ISO 2631-1)", unit: "m/s²", read: (r) => r.ride.weightedRms },
  unweightedRms: { name: "RMS body acceleration", unit: "m/s²", read: (r) => r.ride.unweightedRms },
  suspensionTravelPeak: { name: "peak suspension travel", unit: "m", read: (r) => r.ride.suspensionTravelPeak },
  peakBounce: { name: "peak body bounce |x₃|", unit: "m", read: (r) => peakAbs(r.response.x3) },
};

/** The ride measures (rideSpectrum()'s rms keys that are numbers) a question can ask for. */
export const RIDE_MEASURES = {
  weightedBodyAcceleration: { name: "Wk-weighted RMS body acceleration", unit: "m/s²" },
  bodyAcceleration: { name: "RMS body acceleration", unit: "m/s²" },
  x3: { name: "RMS body bounce", unit: "m" },
};

/** The controllers a control question can name (velocity feedback, one gain in N·s/m). */
export const CONTROLLERS = { skyhook: "skyhook (a damper to the sky on each body corner)", groundhook: "groundhook (a damper to the ground on each axle end)" };

/** What a control question can ask for on the controlled car's ride: rideSpectrum()'s values, and their units. */
export const CONTROL_MEASURES = {
  weightedBodyAcceleration: { name: "Wk-weighted RMS body acceleration", unit: "m/s²", read: (r) => r.rms.weightedBodyAcceleration },
  actuatorForce: { name: "RMS force of the front right actuator", unit: "N", read: (r) => r.rms.actuatorForce.F1 },
};

function peakAbs(series) {
  let peak = 0;
  for (const v of series) peak = Math.max(peak, Math.abs(v));
  return peak;
}

// ---------------------------------------------------------------- the link

/** UTF-8 text to base64url (no padding), the form an exercise takes in an address. */
export function encodeExercise(spec) {
  const bytes = new TextEncoder().encode(JSON.stringify(spec));
  let binary = "";
  for (const b of bytes) binary += String.fromCharCode(b);
  return btoa(binary).replace(/\+/g, "-").replace(/\//g, "_").replace(/=+$/, "");
}

/** The largest exercise text read from a link (characters): a link is not a place for more. */
const MAX_LINK = 8000;

/**
 * Read an exercise from its link text. Returns { spec } or { error } naming what is wrong; nothing
 * in the text is run or rendered as markup, and only the known fields of known shapes are kept.
 */
export function decodeExercise(text, { parameters = [], panels = [], dofs = [], matrices = {}, wheels = [], roads = null } = {}) {
  if (typeof text !== "string" || !text.length) return { error: "The exercise link is empty." };
  if (text.length > MAX_LINK) return { error: `The exercise link is ${text.length} characters long; at most ${MAX_LINK} are read.` };
  let raw;
  try {
    const binary = atob(text.replace(/-/g, "+").replace(/_/g, "/"));
    raw = JSON.parse(new TextDecoder("utf-8", { fatal: true }).decode(Uint8Array.from(binary, (c) => c.charCodeAt(0))));
  } catch {
    return { error: "The exercise link is damaged (it is not the base64 text of an exercise); ask for the link again." };
  }
  return validateExercise(raw, { parameters, panels, dofs, matrices, wheels, roads });
}

const isObject = (x) => x !== null && typeof x === "object" && !Array.isArray(x);
const finite = (x) => typeof x === "number" && Number.isFinite(x);
const shortText = (x, max = 400) => (typeof x === "string" ? x.slice(0, max) : "");

/**
 * Check an exercise's shape against the model: its parameters, panels, coordinates, matrices' columns,
 * wheels (model.wheelNames) and road vocabulary (modelInfo().roads: its classes and track patterns).
 * Returns { spec } (a clean copy) or { error }.
 */
export function validateExercise(raw, { parameters = [], panels = [], dofs = [], matrices = {}, wheels = [], roads = null } = {}) {
  if (!isObject(raw)) return { error: "The exercise is not an object." };
  if (raw.v !== VERSION) return { error: `The exercise is of version ${String(raw.v).slice(0, 10)}; this page reads version ${VERSION}.` };
  const known = new Set(parameters);
  const spec = { v: VERSION, title: shortText(raw.title, 120) || "Exercise", intro: shortText(raw.intro, 1000), params: {}, random: {}, seed: shortText(raw.seed, 60) };
  if (raw.preset !== undefined) spec.preset = shortText(raw.preset, 40);
  for (const [name, value] of Object.entries(isObject(raw.params) ? raw.params : {})) {
    if (!known.has(name)) return { error: `The exercise sets “${name.slice(0, 20)}”, which is not a parameter of the model.` };
    if (!finite(value)) return { error: `The exercise's ${name} is not a number.` };
    spec.params[name] = value;
  }
  for (const [name, range] of Object.entries(isObject(raw.random) ? raw.random : {})) {
    if (!known.has(name)) return { error: `The exercise draws “${name.slice(0, 20)}”, which is not a parameter of the model.` };
    if (!Array.isArray(range) || range.length !== 2 || !range.every(finite) || !(range[0] <= range[1])) return { error: `The exercise's range for ${name} is not [low, high].` };
    spec.random[name] = [range[0], range[1]];
  }
  spec.panels = (Array.isArray(raw.panels) ? raw.panels : []).filter((p) => panels.includes(p));
  spec.lock = raw.lock === true ? true : (Array.isArray(raw.lock) ? raw.lock.filter((p) => known.has(p)) : []);
  spec.tries = Number.isInteger(raw.tries) && raw.tries >= 0 && raw.tries <= 20 ? raw.tries : 3;
  spec.solution = raw.solution !== false;
  spec.pass = finite(raw.pass) && raw.pass >= 0 && raw.pass <= 100 ? raw.pass : 80;
  const questions = Array.isArray(raw.questions) ? raw.questions.slice(0, 20) : [];
  if (!questions.length) return { error: "The exercise asks no question." };
  spec.questions = [];
  for (const [index, q] of questions.entries()) {
    const checked = validateQuestion(q, { dofs, matrices, known, wheels, roads });
    if (checked.error) return { error: `Question ${index + 1}: ${checked.error}` };
    spec.questions.push(checked.question);
  }
  return { spec };
}

/** Check one question; returns { question } or { error }. */
function validateQuestion(q, { dofs, matrices, known, wheels, roads }) {
  if (!isObject(q) || !Object.hasOwn(KINDS, q.kind)) return { error: `the kind must be one of ${Object.keys(KINDS).join(", ")}.` };
  const out = { kind: q.kind };
  if (q.text !== undefined) out.text = shortText(q.text, 400);
  const tol = isObject(q.tol) ? q.tol : {};
  if (finite(tol.sig) && Number.isInteger(tol.sig) && tol.sig >= 1 && tol.sig <= 8) out.tol = { sig: tol.sig };
  else out.tol = { rel: finite(tol.rel) && tol.rel > 0 && tol.rel < 1 ? tol.rel : 0.01 };
  if (isObject(q.car)) {
    out.car = {};
    for (const [name, value] of Object.entries(q.car)) {
      if (!known.has(name) || !finite(value)) return { error: `its car sets ${String(name).slice(0, 20)} to something that is not a parameter value.` };
      out.car[name] = value;
    }
  }
  const modeId = (x) => typeof x === "string" && /^\d{1,2}\.\d{1,2}$/.test(x);
  const classes = (roads?.classes ?? []).map((c) => c.class);
  const roadClass = (x) => classes.includes(x);
  const classError = { error: `its road class must be one of ${classes.join(", ")}.` };
  const patterns = roads?.trackPatterns ?? [];
  switch (q.kind) {
    case "frequency":
    case "dominant":
      if (!modeId(q.mode)) return { error: "it names no mode (an id such as \"1.1\")." };
      out.mode = q.mode;
      if (q.kind === "frequency") out.unit = q.unit === "rad/s" ? "rad/s" : "Hz";
      break;
    case "matrix":
      if (!Object.hasOwn(matrices, q.matrix)) return { error: `the matrix must be one of ${Object.keys(matrices).join(", ")}.` };
      if (!dofs.includes(q.row)) return { error: "its row is not a coordinate of the model." };
      if (!matrices[q.matrix].includes(q.col)) return { error: "its column is not one of the matrix's columns." };
      Object.assign(out, { matrix: q.matrix, row: q.row, col: q.col, form: q.form === "symbolic" ? "symbolic" : "numeric" });
      break;
    case "criticalSpeed":
      if (!modeId(q.mode)) return { error: "it names no mode." };
      if (!finite(q.wavelength) || q.wavelength <= 0 || q.wavelength > 1000) return { error: "its wavelength must be a positive number of metres." };
      Object.assign(out, { mode: q.mode, wavelength: q.wavelength, unit: q.unit === "m/s" ? "m/s" : "km/h", tracks: patterns.includes(q.tracks) ? q.tracks : patterns[0] });
      break;
    case "amplitudeRatio":
      if (!dofs.includes(q.coordinate)) return { error: "its coordinate is not one of the model's." };
      if (!finite(q.frequencyHz) || q.frequencyHz <= 0 || q.frequencyHz > 1000) return { error: "its frequency must be positive (Hz)." };
      if (!Array.isArray(q.wheels) || !q.wheels.length || !q.wheels.every((w) => wheels.includes(w))) return { error: `it drives no wheel (${wheels.join(", ")}).` };
      Object.assign(out, { coordinate: q.coordinate, frequencyHz: q.frequencyHz, wheels: [...new Set(q.wheels)] });
      break;
    case "transient":
      if (typeof q.case !== "string" || !/^\w{1,30}$/.test(q.case)) return { error: "it names no transient case." };
      if (!Object.hasOwn(TRANSIENT_MEASURES, q.measure)) return { error: `its measure must be one of ${Object.keys(TRANSIENT_MEASURES).join(", ")}.` };
      Object.assign(out, { case: q.case, measure: q.measure });
      break;
    case "control":
      if (!Object.hasOwn(CONTROLLERS, q.controller)) return { error: `its controller must be one of ${Object.keys(CONTROLLERS).join(", ")}.` };
      if (!finite(q.gain) || q.gain < 0 || q.gain > 1e5) return { error: "its gain must be a number from 0 to 100 000 N·s/m." };
      if (!roadClass(q.roadClass)) return classError;
      if (!finite(q.speedKmh) || q.speedKmh <= 0 || q.speedKmh > 300) return { error: "its speed must be positive (km/h)." };
      if (!Object.hasOwn(CONTROL_MEASURES, q.measure)) return { error: `its measure must be one of ${Object.keys(CONTROL_MEASURES).join(", ")}.` };
      Object.assign(out, { controller: q.controller, gain: q.gain, roadClass: q.roadClass, speedKmh: q.speedKmh, measure: q.measure });
      break;
    case "ride":
      if (!roadClass(q.roadClass)) return classError;
      if (!finite(q.speedKmh) || q.speedKmh <= 0 || q.speedKmh > 300) return { error: "its speed must be positive (km/h)." };
      if (!Object.hasOwn(RIDE_MEASURES, q.measure)) return { error: `its measure must be one of ${Object.keys(RIDE_MEASURES).join(", ")}.` };
      Object.assign(out, { roadClass: q.roadClass, speedKmh: q.speedKmh, measure: q.measure });
      break;
    default:
      break;
  }
  return { question: out };
}

// ---------------------------------------------------------------- the seeded car

/**
 * Check the cars an exercise can give against the solver's own parameter rules, before any is used:
 * the preset with the fixed values, and that car with each random parameter at either end of its range
 * (a parameter's valid values form an interval, so the ends stand for the whole range).
 * validate(params) returns the checked car or throws the solver's error. Returns null, or why the link is refused.
 */
export function exerciseCarProblem(spec, presetParams, validate) {
  const fixed = { ...presetParams, ...spec.params };
  // The solver's refusal in the page's words, from its fields (messages.js), not its raw message.
  const reason = (error) => (error?.field ? solverRefusal(error) : `${String(error?.message ?? error).replace(/\.$/, "")}.`);
  try {
    validate(fixed);
  } catch (error) {
    return `The exercise's car cannot be built. ${reason(error)}`;
  }
  for (const [name, [low, high]] of Object.entries(spec.random)) {
    if (!Number.isFinite(high - low)) return `The exercise's range for ${name} [${low}, ${high}] is too wide to draw from.`;
    for (const end of [low, high]) {
      try {
        validate({ ...fixed, [name]: end });
      } catch (error) {
        return `The exercise draws ${name} from [${low}, ${high}], but the solver refuses one end of that range. ${reason(error)}`;
      }
    }
  }
  for (const [index, q] of spec.questions.entries()) {
    if (!q.car) continue;
    try {
      validate({ ...fixed, ...q.car });
    } catch (error) {
      return `The exercise's question ${index + 1} sets a car that cannot be built. ${reason(error)}`;
    }
  }
  return null;
}


/** A 32-bit hash of text (FNV-1a), the seed of a student's car. */
export function hashText(text) {
  let h = 0x811c9dc5;
  for (const byte of new TextEncoder().encode(String(text))) {
    h ^= byte;
    h = Math.imul(h, 0x01000193) >>> 0;
  }
  return h >>> 0;
}

/** A small seeded generator of uniform numbers in [0, 1) (mulberry32). */
export function randomFrom(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

/**
 * The exercise's car for one student: the preset, the fixed values, then each randomised parameter
 * drawn uniformly in its range from the exercise's seed and the student's id, rounded to three
 * significant figures so that the student can read and type it. The same id always gives the same car.
 */
export function exerciseCar(spec, presetParams, studentId = "") {
  const params = { ...presetParams, ...spec.params };
  const names = Object.keys(spec.random).sort();
  if (!names.length) return params;
  const next = randomFrom(hashText(`${spec.seed}|${String(studentId).trim().toLowerCase()}`));
  for (const name of names) {
    const [low, high] = spec.random[name];
    const value = low + next() * (high - low);
    // Rounding can step past an end ([1234, 1236] gives 1240): the value stays within the range.
    params[name] = value === 0 ? 0 : Math.min(high, Math.max(low, Number(value.toPrecision(3))));
  }
  return params;
}

// ---------------------------------------------------------------- answers, from the solver

/** "the 2nd mode of group 1 (bounce and pitch)", from a mode id and the model. */
export function modeWords(id, model) {
  const [group, order] = id.split(".").map(Number);
  const ordinal = ["lowest", "2nd", "3rd", "4th", "5th", "6th", "7th", "8th"][order - 1] ?? `${order}th`;
  const name = model.group(group)?.name;
  return `the ${ordinal} mode of group ${group}${name ? ` (${name})` : ""}`;
}

/** The question as the student reads it (the instructor's own wording if given). */
export function questionText(q, model, transientPresets = model.transientPresets ?? []) {
  if (q.text) return q.text;
  const carNote = q.car ? ` (with ${Object.entries(q.car).map(([k, v]) => `${k} = ${v}`).join(", ")})` : "";
  switch (q.kind) {
    case "frequency": return `What is the undamped natural frequency of ${modeWords(q.mode, model)}${carNote}, in ${q.unit}?`;
    case "dominant": return `Which coordinate moves most (by kinetic energy) in ${modeWords(q.mode, model)}${carNote}?`;
    case "matrix": {
      const row = model.dof(q.row)?.plain ?? q.row;
      const col = model.dof(q.col)?.plain ?? model.wheel(q.col)?.plain ?? q.col;
      return q.form === "symbolic"
        ? `Write the entry of ${q.matrix} in row ${row}, column ${col} in the parameters' names (e.g. 2*(k1 + k2)*B^2).`
        : `What is the entry of ${q.matrix} in row ${row}, column ${col}${carNote}, in SI units?`;
    }
    case "criticalSpeed": return `At what road speed does a sinusoidal road of wavelength ${q.wavelength} m${q.tracks === "inPhase" ? "" : ` (${q.tracks === "antiPhase" ? "left and right tracks in anti-phase" : "right track only"})`} excite ${modeWords(q.mode, model)}${carNote}? Answer in ${q.unit}.`;
    case "amplitudeRatio": {
      const coordinate = model.dof(q.coordinate);
      return `The road drives ${q.wheels.join(", ")} sinusoidally at ${q.frequencyHz} Hz, all in phase with the same amplitude ym. What is the steady amplitude ratio of ${coordinate?.plain ?? q.coordinate} (${coordinate?.description ?? ""}), nondimensional as in eq. (24)${carNote}?`;
    }
    case "transient": {
      const preset = transientPresets.find((p) => p.id === q.case);
      return `${preset ? preset.name : q.case}: what is the ${TRANSIENT_MEASURES[q.measure].name}${carNote}, in ${TRANSIENT_MEASURES[q.measure].unit}?`;
    }
    case "ride": return `On an ISO 8608 class ${q.roadClass} road at ${q.speedKmh} km/h (two independent tracks), what is the ${RIDE_MEASURES[q.measure].name}${carNote}, in ${RIDE_MEASURES[q.measure].unit}?`;
    case "control": return `An actuator at each corner acts as ${CONTROLLERS[q.controller]} with a gain of ${q.gain} N·s/m. On an ISO 8608 class ${q.roadClass} road at ${q.speedKmh} km/h (two independent tracks), what is the ${CONTROL_MEASURES[q.measure].name}${carNote}, in ${CONTROL_MEASURES[q.measure].unit}?`;
    default: return "";
  }
}

/** The unit an answer is asked in. */
export function unitOf(q) {
  if (q.kind === "frequency" || q.kind === "criticalSpeed") return q.unit;
  if (q.kind === "transient") return TRANSIENT_MEASURES[q.measure].unit;
  if (q.kind === "ride") return RIDE_MEASURES[q.measure].unit;
  if (q.kind === "control") return CONTROL_MEASURES[q.measure].unit;
  if (q.kind === "matrix") return q.form === "symbolic" ? "" : "SI";
  return "";
}

const fmt = (x) => (Number.isFinite(x) ? Number(x.toPrecision(5)).toString() : String(x));

/**
 * The answer to a question for the exercise's car, computed now with the solver.
 * solve(params, fn) builds a Car from params, calls fn(car) and frees it; text() gives the text
 * module (for symbolic entries) or null. Returns { value | choice | expression, unit, steps: [lines] }.
 */
export function answerOf(q, { params, model, solve, text = null, transientPresets = model.transientPresets ?? [] }) {
  const car = { ...params, ...(q.car ?? {}) };
  if (!Object.hasOwn(ANSWERS, q.kind)) throw new Error(`unknown question kind ${q.kind}`);
  return ANSWERS[q.kind](q, car, { model, solve, text, transientPresets });
}

/** The mode `id` among `modes`, or an error that says this car has none. */
function findMode(modes, id) {
  const mode = modes.find((m) => m.id === id);
  if (!mode) throw new Error(`this car has no mode ${id}`);
  return mode;
}

/**
 * Each kind's answer, from the question `q`, the car's parameters `car` and answerOf's `model`,
 * `solve`, `text` and `transientPresets`.
 */
const ANSWERS = {
  frequency(q, car, { model, solve }) {
    const mode = solve(car, (c) => findMode(c.naturalModes(), q.mode));
    const group = model.group(mode.group);
    const value = q.unit === "rad/s" ? mode.omega : mode.frequencyHz;
    return {
      value, unit: q.unit,
      steps: [
        `Mode ${mode.id} belongs to group ${mode.group}${group ? ` (${group.dofs.map((d) => model.dof(d).plain).join(", ")})` : ""}: its equations split from the rest (eq. 9${mode.group === 1 ? "a" : "b"}).`,
        `Free motion q = φ·sin ωt turns M q̈ + K q = 0 into (K − ω²M) φ = 0; non-zero φ needs det(K − ω²M) = 0 (eq. 20).`,
        `Its roots, in ascending order, give ω = ${fmt(mode.omega)} rad/s for the ${mode.order === 1 ? "lowest" : `mode of order ${mode.order}`}.`, // not its label: that would answer "which coordinate"
        `f = ω/2π = ${fmt(mode.omega)}/(2π) = ${fmt(mode.frequencyHz)} Hz.`,
      ],
    };
  },
  dominant(q, car, { model, solve }) {
    const mode = solve(car, (c) => findMode(c.naturalModes(), q.mode));
    const dof = model.dof(mode.dominant);
    const shares = mode.energyShare.map((s, i) => `${model.dofs[i].plain} ${(100 * s).toFixed(1)} %`).join(", ");
    return {
      choice: mode.dominant, unit: "",
      steps: [
        `Solve det(K − ω²M) = 0 for the group and take the mode shape φ of ${mode.id} (f = ${fmt(mode.frequencyHz)} Hz).`,
        `Each coordinate's share of the kinetic energy is mᵢφᵢ² / Σ mⱼφⱼ²: ${shares}.`,
        `The largest is ${dof.plain}, the ${dof.description}: the mode is “${mode.name}”.`,
      ],
    };
  },
  matrix(q, car, { model, solve, text }) {
    const i = model.dofs.findIndex((d) => d.name === q.row);
    const j = model.matrixColumns()[q.matrix].indexOf(q.col);
    const value = solve(car, (c) => c.systemMatrices()[q.matrix][i][j]);
    const symbolic = text?.symbolicMatrices(car).symbolic[q.matrix].text[i][j] ?? null;
    return {
      value, expression: symbolic, unit: "SI", index: [i, j],
      steps: [
        `Write the kinetic and potential energies (and the dissipation function for C) in the coordinates, then apply Lagrange's equation (eqs. 1–7).`,
        `Collect the terms of the equation of ${model.dofs[i].description} (row ${model.dofs[i].plain}) that multiply the column's coordinate (eq. 8).`,
        symbolic ? `${q.matrix}[${model.dofs[i].plain}, ${q.col}] = ${symbolic} = ${fmt(value)} for this car.` : `${q.matrix}[${model.dofs[i].plain}, ${q.col}] = ${fmt(value)} for this car.`,
      ],
    };
  },
  criticalSpeed(q, car, { solve }) {
    const result = solve(car, (c) => c.roadSpeedResponse({ wavelength: q.wavelength, speedsMps: [1], tracks: q.tracks }));
    const critical = result.criticalSpeeds.find((s) => s.id === q.mode);
    if (!critical) throw new Error(`this car has no mode ${q.mode}`);
    const value = q.unit === "km/h" ? critical.speedMps * 3.6 : critical.speedMps;
    return {
      value, unit: q.unit,
      steps: [
        `A road of wavelength L driven at speed V shakes the wheels at f = V/L (eq. 21).`,
        `Mode ${critical.id} has f = ${fmt(critical.frequencyHz)} Hz, so it is excited at V = f·L = ${fmt(critical.frequencyHz)} × ${q.wavelength} = ${fmt(critical.speedMps)} m/s${q.unit === "km/h" ? ` = ${fmt(value)} km/h (× 3.6)` : ""}.`,
        q.tracks === "inPhase" ? "With both tracks in phase only the bounce and pitch modes (group 1) are driven." : "A track pattern that differs between left and right also drives the roll modes.",
      ],
    };
  },
  amplitudeRatio(q, car, { model, solve }) {
    const wheels = Object.fromEntries(q.wheels.map((w) => [w, { amplitude: 0.01, phaseDeg: 0 }]));
    const result = solve(car, (c) => c.frequencyResponse({ frequenciesHz: [q.frequencyHz], wheels }));
    const value = result.amplitude[q.coordinate][0];
    return {
      value, unit: "",
      steps: [
        `With y = ym·sin ωt at the driven wheels, the steady motion solves (K − ω²M + iωC) X = (Ky + iωCy) Y (eqs. 22–23) at ω = 2π·${q.frequencyHz} rad/s.`,
        `The amplitude of ${model.dof(q.coordinate).plain} divided by ym (eq. 24${model.dof(q.coordinate).unit === "rad" ? ", an angle made a length by its lever" : ""}) is ${fmt(value)}.`,
      ],
    };
  },
  transient(q, car, { solve, transientPresets }) {
    const preset = transientPresets.find((p) => p.id === q.case);
    if (!preset) throw new Error(`there is no transient case “${q.case}”`);
    const measure = TRANSIENT_MEASURES[q.measure];
    const value = solve(car, (c) => measure.read(c.transientResponse(preset.options)));
    return {
      value, unit: measure.unit,
      steps: [
        `${preset.explanation}`,
        `Integrate M q̈ + C q̇ + K q = Ky y + Cy ẏ from rest over ${preset.options.duration} s (time step ${preset.options.timeStep} s, ${preset.options.method === "exact" ? "matrix exponential" : "RK4"}).`,
        `The ${measure.name} over the run is ${fmt(value)} ${measure.unit}.`,
      ],
    };
  },
  ride(q, car, { solve }) {
    const measure = RIDE_MEASURES[q.measure];
    const result = solve(car, (c) => c.rideSpectrum({ roadClass: q.roadClass, speedMps: q.speedKmh / 3.6 }));
    const value = result.rms[q.measure];
    return {
      value, unit: measure.unit,
      steps: [
        `At V = ${fmt(q.speedKmh / 3.6)} m/s the road's PSD Gd(n) becomes G(f) = Gd(f/V)/V at each wheel; the rear wheels see it (L1 + L2)/V later.`,
        `Each response's PSD is Σ |H(f)|²·G(f) over the two independent tracks; its RMS is the square root of the PSD's integral over 0.5–50 Hz.`,
        `The ${measure.name} is ${fmt(value)} ${measure.unit}.`,
      ],
    };
  },
  control(q, car, { solve }) {
    const measure = CONTROL_MEASURES[q.measure];
    const control = { kind: q.controller, gain: q.gain };
    const result = solve(car, (c) => c.rideSpectrum({ roadClass: q.roadClass, speedMps: q.speedKmh / 3.6, control }));
    const value = measure.read(result);
    const law = q.controller === "skyhook" ? "F_i = −g·ż_i, the body corner's absolute velocity" : "F_i = g·u̇_i, the axle end's absolute velocity";
    return {
      value, unit: measure.unit,
      steps: [
        `Each actuator pushes its body corner up and its axle end down with ${law}: M q̈ + C q̇ + K q = Ky y + Cy ẏ + Bu F, with Bu's column the corner's row minus the axle end's.`,
        `The feedback is linear in q̇, so the controlled car is the passive one with C + g·Bu·${q.controller === "skyhook" ? "Z" : "(−U)"} in place of C: a damping matrix that is no longer symmetric.`,
        `On the road the response PSDs are |H(f)|²·G(f) as for the passive car, the force's too (F = −g·${q.controller === "skyhook" ? "ż" : "(−u̇)"}); the ${measure.name} over 0.5–50 Hz is ${fmt(value)} ${measure.unit}.`,
      ],
    };
  },
};

// ---------------------------------------------------------------- checking

/** Units a student may type after a number, each as a factor to the SI unit of its quantity. */
const UNITS = {
  "hz": ["frequency", 1], "rad/s": ["frequency", 1 / (2 * Math.PI)],
  "km/h": ["speed", 1 / 3.6], "m/s": ["speed", 1],
  "m/s²": ["acceleration", 1], "m/s^2": ["acceleration", 1], "m/s2": ["acceleration", 1], "g": ["acceleration", 9.80665],
  "m": ["length", 1], "mm": ["length", 1e-3], "cm": ["length", 1e-2],
  "n": ["force", 1], "kn": ["force", 1e3],
};

/** Read "1.23", "1,23", "1.2e3", optionally followed by a unit. Returns { number, unit } or null. */
export function readNumber(input) {
  const text = String(input ?? "").trim().replace(/\u2212/g, "-");
  const match = /^([-+]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:e[-+]?\d+)?)\s*(.*)$/i.exec(text);
  if (!match) return null;
  const number = Number(match[1].replace(",", "."));
  if (!Number.isFinite(number)) return null;
  return { number, unit: match[2].trim() };
}

/** Whether `x` matches `answer` within the question's tolerance. */
export function withinTolerance(x, answer, tol) {
  if (!Number.isFinite(x) || !Number.isFinite(answer)) return false;
  if (tol.sig) {
    if (answer === 0) return x === 0;
    const half = 0.5 * 10 ** (Math.floor(Math.log10(Math.abs(answer))) - tol.sig + 1);
    return Math.abs(x - answer) <= half * (1 + 1e-9);
  }
  return Math.abs(x - answer) <= tol.rel * Math.abs(answer) + 1e-300;
}

/** What the asked unit means (a quantity and its factor to SI), or null for a ratio or SI. */
function askedUnit(unit) {
  return UNITS[String(unit).toLowerCase()] ?? null;
}

/**
 * Check a numeric answer. Returns { verdict, message }: "right"; "unit" (right in another unit:
 * the value matches once converted); "twopi" (off by 2π, the classic slip between Hz and rad/s);
 * "sign"; "wrong"; "invalid" (not a number, or a unit of another quantity).
 */
export function checkNumber(input, answer, { tol, unit }) {
  const read = readNumber(input);
  if (!read) return { verdict: "invalid", message: "That is not a number. Type a number, e.g. 1.25 (a unit after it is optional)." };
  const asked = askedUnit(unit);
  let x = read.number;
  let typedUnit = null;
  if (read.unit) {
    const given = askedUnit(read.unit);
    if (!given) return { verdict: "invalid", message: `“${read.unit.slice(0, 12)}” is not a unit this page reads; give the number in ${unit || "the units asked"}.` };
    if (!asked || given[0] !== asked[0]) return { verdict: "invalid", message: `${read.unit} is not a unit of this quantity; the answer is asked ${unit ? `in ${unit}` : "as a ratio"}.` };
    x = (read.number * given[1]) / asked[1];
    typedUnit = read.unit;
  }
  if (withinTolerance(x, answer, tol)) {
    return { verdict: "right", message: typedUnit && typedUnit.toLowerCase() !== String(unit).toLowerCase() ? `Right (your ${read.number} ${typedUnit} is ${fmt(x)} ${unit}).` : "Right." };
  }
  // Right in another unit of the same quantity, typed without its unit.
  if (asked && !typedUnit) {
    for (const [name, [quantity, factor]] of Object.entries(UNITS)) {
      if (quantity !== asked[0] || factor === asked[1] || name === "m/s^2" || name === "m/s2") continue;
      if (withinTolerance((x * factor) / asked[1], answer, tol)) {
        const twoPi = quantity === "frequency";
        return { verdict: twoPi ? "twopi" : "unit", message: `Your number is right in ${name}, but the question asks for ${unit}${twoPi ? " (a factor of 2π: ω = 2πf)" : ""}.` };
      }
    }
  }
  for (const factor of [2 * Math.PI, 1 / (2 * Math.PI)]) {
    if (withinTolerance(x / factor, answer, tol)) return { verdict: "twopi", message: `Off by a factor of 2π: you have ${factor > 1 ? "multiplied" : "divided"} by 2π once too often (ω = 2πf, in rad/s; f in Hz).` };
  }
  if (withinTolerance(-x, answer, tol)) return { verdict: "sign", message: "Right size, wrong sign: check which way each coordinate is positive." };
  const factor = answer !== 0 ? x / answer : Infinity;
  const hint = Number.isFinite(factor) && factor > 0 ? (factor > 1.02 ? " Too large." : factor < 0.98 ? " Too small." : "") : "";
  return { verdict: "wrong", message: `Not right.${hint}` };
}

/**
 * A student's expression in the parameters' names: numbers, names, + − * / ^ (or **), parentheses
 * and implicit products ("2k1" or "2(k1 + k2)B^2"). Returns a function of the parameters, or
 * throws with the reason. Parsed by hand: nothing the student types is ever run as code.
 */
export function parseExpression(text, names) {
  const source = String(text).replace(/\*\*/g, "^").replace(/[·×]/g, "*").replace(/−/g, "-").replace(/²/g, "^2").replace(/³/g, "^3");
  const tokens = [];
  const known = new Set(names);
  const re = /\s*(?:(\d+(?:\.\d*)?(?:e[-+]?\d+)?|\.\d+)|([A-Za-z]\w*)|([-+*/^()]))/gy;
  let at = 0;
  while (at < source.length) {
    if (/^\s*$/.test(source.slice(at))) break;
    re.lastIndex = at;
    const m = re.exec(source);
    if (!m) throw new Error(`cannot read “${source.slice(at, at + 8)}”`);
    if (m[1] !== undefined) tokens.push({ t: "num", v: Number(m[1]) });
    else if (m[2] !== undefined) {
      if (!known.has(m[2])) throw new Error(`“${m[2].slice(0, 12)}” is not a parameter (use ${names.slice(0, 6).join(", ")}, …)`);
      tokens.push({ t: "name", v: m[2] });
    } else tokens.push({ t: m[3] });
    at = re.lastIndex;
  }
  if (!tokens.length) throw new Error("the expression is empty");
  let i = 0;
  const peek = () => tokens[i];
  const startsFactor = (tok) => tok && (tok.t === "num" || tok.t === "name" || tok.t === "(");
  function expr() {
    let node = term();
    while (peek() && (peek().t === "+" || peek().t === "-")) {
      const op = tokens[i++].t;
      const right = term();
      const left = node;
      node = op === "+" ? (p) => left(p) + right(p) : (p) => left(p) - right(p);
    }
    return node;
  }
  function term() {
    let node = unary();
    for (;;) {
      const tok = peek();
      if (tok && (tok.t === "*" || tok.t === "/")) {
        i += 1;
        const right = unary();
        const left = node;
        node = tok.t === "*" ? (p) => left(p) * right(p) : (p) => left(p) / right(p);
      } else if (startsFactor(tok)) {
        const right = power();
        const left = node;
        node = (p) => left(p) * right(p);
      } else return node;
    }
  }
  function unary() {
    if (peek() && (peek().t === "-" || peek().t === "+")) {
      const negative = tokens[i++].t === "-";
      const inner = unary();
      return negative ? (p) => -inner(p) : inner;
    }
    return power();
  }
  function power() {
    const base = atom();
    if (peek() && peek().t === "^") {
      i += 1;
      const exponent = unary();
      return (p) => base(p) ** exponent(p);
    }
    return base;
  }
  function atom() {
    const tok = tokens[i++];
    if (!tok) throw new Error("the expression ends too early");
    if (tok.t === "num") return () => tok.v;
    if (tok.t === "name") return (p) => p[tok.v];
    if (tok.t === "(") {
      const inner = expr();
      if (!peek() || peek().t !== ")") throw new Error("a parenthesis is not closed");
      i += 1;
      return inner;
    }
    throw new Error(`unexpected “${tok.t}”`);
  }
  const fn = expr();
  if (i < tokens.length) throw new Error(`unexpected “${tokens[i].t === "num" ? tokens[i].v : tokens[i].v ?? tokens[i].t}”`);
  return fn;
}

/**
 * Check a symbolic matrix entry: the student's expression is evaluated at several cars (this one
 * and cars with every parameter moved by a different factor) and compared with the solver's entry
 * of each car's matrix. entryAt(params) gives the solver's value. Returns { verdict, message }.
 */
export function checkExpression(input, { names, cars, entryAt }) {
  let fn;
  try {
    fn = parseExpression(input, names);
  } catch (error) {
    return { verdict: "invalid", message: `The expression cannot be read: ${error.message}.` };
  }
  let scaled = 0;
  for (const params of cars) {
    const expected = entryAt(params);
    const got = fn(params);
    const scale = Math.max(Math.abs(expected), 1e-12 * Math.max(...Object.values(params).map(Math.abs)));
    if (Math.abs(got - expected) <= 1e-8 * scale) continue;
    if (Math.abs(got + expected) <= 1e-8 * scale) { scaled += 1; continue; }
    return { verdict: "wrong", message: "Not right: for this car (or a car with other values) your expression gives another number than the matrix." };
  }
  if (scaled) return { verdict: "sign", message: "Right size, wrong sign: check the lever arms' signs (which side of the centre of mass each point lies)." };
  return { verdict: "right", message: "Right." };
}

/**
 * Cars to test an expression at: the car itself and two with each parameter moved by its own factor.
 * A parameter at zero stays at zero: moving it would switch a part of the model on (an anti-roll bar,
 * a seat, a body offset), which changes the matrices' form and size, not just their numbers.
 */
export function probeCars(params) {
  const names = Object.keys(params).sort();
  const next = randomFrom(hashText(names.join(",")));
  const probes = [{ ...params }];
  for (let k = 0; k < 2; k += 1) {
    const moved = {};
    for (const name of names) moved[name] = params[name] * (0.6 + 0.8 * next());
    probes.push(moved);
  }
  return probes;
}

/** The score (0–100) and state of an exercise from its questions' states ({ right, revealed, tries }). */
export function scoreOf(states, pass = 80) {
  const total = states.length;
  const right = states.filter((s) => s.right && !s.revealedFirst).length;
  const done = states.every((s) => s.right || s.revealed);
  const score = total ? Math.round((100 * right) / total) : 0;
  return { score, right, total, done, status: !done ? "incomplete" : score >= pass ? "passed" : "failed" };
}

// ---------------------------------------------------------------- ready exercises

/**
 * Three exercises on the paper's content, ready to hand out (and the builder's starting points).
 * Mode ids are the solver's: group 1 is bounce and pitch, group 2 roll, numbered by frequency.
 */
export const READY_EXERCISES = [
  {
    v: VERSION,
    title: "Natural frequencies and mode identification",
    intro: "Your car differs from the paper's in its body mass and its front and rear springs. From its matrices, find the frequencies of its three lowest body modes and say what moves in each.",
    seed: "modes-1",
    random: { m3: [850, 1250], k2: [38000, 62000], k3: [38000, 62000] },
    panels: ["parameters", "matrices"],
    lock: true,
    tries: 3,
    solution: true,
    pass: 80,
    questions: [
      { kind: "frequency", mode: "1.1", unit: "Hz", tol: { rel: 0.01 } },
      { kind: "dominant", mode: "1.1" },
      { kind: "frequency", mode: "1.2", unit: "Hz", tol: { rel: 0.01 } },
      { kind: "dominant", mode: "1.2" },
      { kind: "frequency", mode: "2.1", unit: "Hz", tol: { rel: 0.01 } },
      { kind: "dominant", mode: "2.1" },
    ],
  },
  {
    v: VERSION,
    title: "The road speed that excites body bounce on a 10 m wave",
    intro: "A road with a sinusoidal profile of wavelength 10 m shakes the paper's car at f = V/L. Read the natural frequencies and find the speeds at which the body bounces and pitches most.",
    panels: ["parameters", "frequencies"],
    lock: true,
    tries: 3,
    solution: true,
    pass: 80,
    questions: [
      { kind: "criticalSpeed", mode: "1.1", wavelength: 10, unit: "km/h", tol: { rel: 0.02 } },
      { kind: "criticalSpeed", mode: "1.2", wavelength: 10, unit: "km/h", tol: { rel: 0.02 } },
    ],
  },
  {
    v: VERSION,
    title: "A bump's peak body acceleration, with and without damping",
    intro: "The paper's car crosses a 7 cm speed bump at 20 km/h. Run it in the transient panel and read the peak body acceleration, then take the dampers out (c1 = c2 = c3 = 0) and run it again.",
    panels: ["parameters", "transient"],
    lock: [],
    tries: 3,
    solution: true,
    pass: 80,
    questions: [
      { kind: "transient", case: "speedBump", measure: "peakAcceleration", tol: { rel: 0.03 } },
      { kind: "transient", case: "speedBump", measure: "peakAcceleration", car: { c1: 0, c2: 0, c3: 0 }, tol: { rel: 0.03 } },
    ],
  },
];

/** The address of an exercise on the page at `page` (index.html's address). */
export function exerciseLink(page, spec) {
  return `${page}?exercise=${encodeExercise(spec)}`;
}
