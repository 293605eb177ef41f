// The road inputs' vocabulary, shared by the figures that edit them and the page's link (which
// carries them, so a link reproduces a view): the transient composer's signal kinds with their
// fields, its starting values and the list form a link writes, and the frequency response's
// harmonic input per wheel. The wheels are the model's (lib/model.js's `wheelNames`), in its order.

/** Fields of each signal kind, in the order a link lists them: [key, label, unit, default]. */
export const SIGNAL_FIELDS = {
  step: [["height", "height", "m", 0.05], ["delay", "delay", "s", 0]],
  pulse: [["height", "height", "m", 0.1], ["duration", "duration", "s", 0.05], ["delay", "delay", "s", 0]],
  halfSine: [["height", "height", "m", 0.05], ["duration", "duration", "s", 0.1], ["delay", "delay", "s", 0]],
  harmonic: [["amplitude", "amplitude", "m", 0.01], ["frequencyHz", "frequency", "Hz", 1.8], ["phaseDeg", "phase", "°", 0], ["delay", "delay", "s", 0]],
  impulse: [["velocity", "velocity", "m/s", 500], ["width", "width", "s", 0.001], ["delay", "delay", "s", 0]],
};

export const BUMP_SIDES = ["both", "right", "left"];
export const BUMP_SHAPES = ["halfSine", "pulse"];
export const ROAD_CLASSES = ["A", "B", "C", "D", "E", "F", "G", "H"];

/** The composer's starting input: the paper's pulse under the first wheel (the front right), nothing under the others. */
export function defaultSignals(wheels) {
  return Object.fromEntries(wheels.map((w, i) => [w, i === 0 ? { kind: "pulse", height: 0.1, duration: 0.05, delay: 0 } : { kind: "none" }]));
}
export function defaultBump() {
  return { length: 0.9, height: 0.07, speedKmh: 20, sides: "both", shape: "halfSine" };
}
export function defaultIso() {
  return { roadClass: "C", speedKmh: 72, seed: 1 };
}

/** The frequency response's input per wheel: a 1 cm sine at phase 0 (the paper's eq. 22). */
export function defaultHarmonics(wheels) {
  return Object.fromEntries(wheels.map((w) => [w, { amplitude: 0.01, phaseDeg: 0 }]));
}

const number = { number: true };

/**
 * Link rules (see lib/hash.js), with the ranges the composer's own fields enforce: a signal is its
 * kind and then its fields' numbers; a bump is length (m), height (m), speed (km/h), sides, shape;
 * a random road is class, speed (km/h), seed. The solver checks the rest and the transient panel
 * reports what it refuses at the field.
 */
export const SIGNAL_RULE = { variant: Object.fromEntries([["none", []], ...Object.entries(SIGNAL_FIELDS).map(([kind, fields]) => [kind, fields.map(() => number)])]) };
export const BUMP_RULE = { tuple: [{ number: true, min: 0.01 }, number, { number: true, min: 0.1 }, { values: BUMP_SIDES }, { values: BUMP_SHAPES }] };
export const ISO_RULE = { tuple: [{ values: ROAD_CLASSES }, { number: true, min: 0.1 }, { number: true, min: 0, integer: true }] };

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
