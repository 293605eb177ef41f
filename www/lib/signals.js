// The road inputs' vocabulary, shared by the figures that edit them and the page's link (which
// carries them, so a link reproduces a view): the transient composer's signal kinds with their
// fields, its starting values and the list form a link writes, and the frequency response's
// harmonic input per wheel. The kinds, their fields, units and starting values, the bump's sides
// and shapes, the road classes and the driving speeds are the solver's (modelInfo().signals, .roads
// and .ranges), learnt once by learnSignals when lib/model.js builds the model; the wheels are the
// model's (`wheelNames`).

/** Fields of each signal kind, in the order a link lists them: { kind: [[key, label, unit, default]] }. */
export const SIGNAL_FIELDS = {};
/** The sides a bump can be met by, and its shapes (modelInfo().roads.bumpSides, .bumpShapes). */
export const BUMP_SIDES = [];
export const BUMP_SHAPES = [];
/** ISO 8608's road classes, "A" … (modelInfo().roads.classes). */
export const ROAD_CLASSES = [];
const classQuality = new Map();

/** A road class with the quality it is named by: "A (very good)", "F". */
export function roadClassName(c) {
  const quality = classQuality.get(c);
  return quality ? `${c} (${quality})` : c;
}

/** The driving speeds the page's speed fields take, km/h (modelInfo().ranges.speedKmh). */
export const SPEED_KMH = { min: NaN, max: NaN, unit: "km/h" };
/** A link's speed in km/h, within SPEED_KMH. */
export const SPEED_RULE = { number: true, min: NaN, max: NaN };

const number = { number: true };

/**
 * Link rules (see lib/hash.js), with the ranges the composer's own fields enforce: a signal is its
 * kind and then its fields' numbers; a bump is length (m), height (m), speed (km/h), sides, shape;
 * a random road is class, speed (km/h), seed. The solver checks the rest and the transient panel
 * reports what it refuses at the field. They hold the lists above, so they follow learnSignals.
 */
export const SIGNAL_RULE = { variant: { none: [] } };
export const BUMP_RULE = { tuple: [{ number: true, min: 0.01 }, number, { number: true, min: 0.1 }, { values: BUMP_SIDES }, { values: BUMP_SHAPES }] };
export const ISO_RULE = { tuple: [{ values: ROAD_CLASSES }, { number: true, min: 0.1 }, { number: true, min: 0, integer: true }] };

/** Take the vocabulary from the solver's modelInfo(), in place. */
export function learnSignals(info) {
  for (const kind of Object.keys(SIGNAL_FIELDS)) delete SIGNAL_FIELDS[kind];
  for (const kind of info.signals) SIGNAL_FIELDS[kind.kind] = kind.fields.map((f) => [f.key, f.label, f.unit, f.default]);
  SIGNAL_RULE.variant = Object.fromEntries([["none", []], ...Object.entries(SIGNAL_FIELDS).map(([kind, fields]) => [kind, fields.map(() => number)])]);
  BUMP_SIDES.splice(0, BUMP_SIDES.length, ...info.roads.bumpSides);
  BUMP_SHAPES.splice(0, BUMP_SHAPES.length, ...info.roads.bumpShapes);
  ROAD_CLASSES.splice(0, ROAD_CLASSES.length, ...info.roads.classes.map((c) => c.class));
  classQuality.clear();
  for (const c of info.roads.classes) if (c.quality) classQuality.set(c.class, c.quality);
  Object.assign(SPEED_KMH, info.ranges.speedKmh);
  Object.assign(SPEED_RULE, { min: SPEED_KMH.min, max: SPEED_KMH.max });
}

/** A new signal of a kind at its starting values ({ kind: "none" } for an unknown kind). */
export function newSignal(kind) {
  if (!Object.hasOwn(SIGNAL_FIELDS, kind)) return { kind: "none" };
  return signalFromList([kind, ...SIGNAL_FIELDS[kind].map(([, , , fallback]) => fallback)]);
}

/** The composer's starting input: the paper's pulse under the first wheel (the front right), nothing under the others. */
export function defaultSignals(wheels) {
  return Object.fromEntries(wheels.map((w, i) => [w, i === 0 ? newSignal("pulse") : { kind: "none" }]));
}
export function defaultBump() {
  return { length: 0.9, height: 0.07, speedKmh: 20, sides: BUMP_SIDES[0], shape: BUMP_SHAPES[0] };
}
export function defaultIso() {
  return { roadClass: "C", speedKmh: 72, seed: 1 };
}

/** The frequency response's input per wheel: a 1 cm sine at phase 0 (the paper's eq. 22). */
export function defaultHarmonics(wheels) {
  return Object.fromEntries(wheels.map((w) => [w, { amplitude: 0.01, phaseDeg: 0 }]));
}

/** A signal as a link lists it: ["pulse", 0.1, 0.05, 0]. */
export function signalToList(signal) {
  return [signal.kind, ...(SIGNAL_FIELDS[signal.kind] || []).map(([key, , , fallback]) => signal[key] ?? fallback)];
}
export function signalFromList([kind, ...values]) {
  const signal = { kind };
  (SIGNAL_FIELDS[kind] || []).forEach(([key], i) => { signal[key] = values[i]; });
  return signal;
}
export const bumpToList = (b) => [b.length, b.height, b.speedKmh, b.sides, b.shape];
export const bumpFromList = ([length, height, speedKmh, sides, shape]) => ({ length, height, speedKmh, sides, shape });
export const isoToList = (r) => [r.roadClass, r.speedKmh, r.seed];
export const isoFromList = ([roadClass, speedKmh, seed]) => ({ roadClass, speedKmh, seed });
