// The solver's refusals said in a student's words: what was typed, what the field takes, and what
// the page shows meanwhile. The solver's Error carries `field`, `value`, `expected` and `kind`, and
// for a range refusal its bounds as numbers, `min` and/or `max`, or for a refusal by one of the
// solver's limits (`kind` "rk4StepLimit", "exactAccuracy") the `limit` passed, with `unit` (see the
// README); this module words them from those fields, never from the solver's English, so every
// limit it quotes is the solver's own.

import { inputValue, formatNumber } from "./format.js";

/** A plain JS number as typed back to the reader ("1000", "1e-12"): the form the inputs show. */
export function typed(value) {
  return Number.isFinite(value) ? inputValue(value) : String(value);
}

/** A number of the solver's as a sentence writes it ("1×10⁻⁹", "0.5", "1 000"), with its unit. */
function quantity(value, unit = "") {
  return `${formatNumber(value, 6)}${unit ? ` ${unit}` : ""}`;
}

/**
 * The range a refusal carries, in words, from its numbers: "between 1×10⁻⁹ and 1×10¹² N/m",
 * "at least 0 kg", "at most 0.02 s", "greater than 0"; "" when the refusal has no range.
 */
export function rangeWords({ min, max, unit = "" } = {}) {
  const hasMin = typeof min === "number" && Number.isFinite(min);
  const hasMax = typeof max === "number" && Number.isFinite(max);
  // A least value at the smallest positive double is the solver's "greater than zero".
  const aboveZero = hasMin && min > 0 && min < 1e-300;
  if (aboveZero) return hasMax ? `greater than 0 and at most ${quantity(max, unit)}` : `greater than 0${unit ? ` ${unit}` : ""}`;
  if (hasMin && hasMax) return `between ${quantity(min)} and ${quantity(max, unit)}`;
  if (hasMin) return `at least ${quantity(min, unit)}`;
  if (hasMax) return `at most ${quantity(max, unit)}`;
  return "";
}

/**
 * The solver's `expected` text for a refusal without range numbers, with its symbols in words:
 * "a duration > 0 and ≤ 3600 s" → "a duration greater than 0 and at most 3600 s", "1e-7" → "1×10⁻⁷".
 */
export function plainExpected(expected) {
  return String(expected ?? "")
    .replace(/^a finite number /, "a number ")
    .replace(/\|value\| ≤/g, "a size of at most")
    .replace(/≤/g, "at most")
    .replace(/≥/g, "at least")
    .replace(/(^|\s)>(?=\s)/g, "$1greater than")
    .replace(/(^|\s)<(?=\s)/g, "$1less than")
    .replace(/\b(a [a-z]+) (at (?:least|most))/g, "$1 of $2")
    .replace(/(?<![\w.])-?\d+(?:\.\d+)?e[-+]?\d+(?![\w.])/g, (number) => formatNumber(Number(number), 6));
}

/**
 * A value as the solver quotes it (as JavaScript writes it, "1e-12", the form the reader typed),
 * a million or more written with its power of ten ("1×10¹³", not "10000000000000"), with its unit
 * when it is a number.
 */
function valueWithUnit(value, unit) {
  const text = String(value ?? "");
  const number = text.trim() === "" ? NaN : Number(text);
  if (!Number.isFinite(number)) return text;
  const shown = Math.abs(number) >= 1e6 ? formatNumber(number, 6) : text;
  return unit ? `${shown} ${unit}` : shown;
}

/**
 * A refused parameter: "m3 = -5 kg is refused (body mass: …): it must be between 1×10⁻⁹ and
 * 1×10¹² kg. The figures still show m3 = 1000 kg." `parameter` is modelInfo()'s entry, `error`
 * the solver's; `fromLink` says it came with the page's address.
 */
export function parameterRefused(parameter, error, kept, { fromLink = false } = {}) {
  const unit = parameter.unit ? ` ${parameter.unit}` : "";
  const range = rangeWords(error ?? {});
  const rule = range ? `it must be ${range}` : error?.expected ? `it must be ${plainExpected(error.expected)}` : String(error?.message ?? error);
  const refused = fromLink ? "from the link was not applied" : "is refused";
  return `${parameter.name} = ${valueWithUnit(error?.value, parameter.unit)} ${refused} (${parameter.description}): ${rule}. The figures still show ${parameter.name} = ${typed(kept)}${unit}.`;
}

/** What was typed is not a number yet (empty, or "1e-"). */
export function notANumber(parameter, text, kept) {
  const unit = parameter.unit ? ` ${parameter.unit}` : "";
  const what = text === "" ? "is empty" : `“${text}” is not a number`;
  return `${parameter.name} ${what}: type a number in${unit || " its unit"} (such as ${typed(kept)}). The figures still show ${parameter.name} = ${typed(kept)}${unit}.`;
}

/**
 * The parameters of a car that lie beyond road cars' values (modelInfo()'s physicalRange), each as
 * "B = 1×10⁶ m, where road cars have 0.4 to 1.2 m": the likely cause of a car the solver cannot
 * follow. A switch parameter at 0 (no seat, no bar) is the model without that part, not beyond.
 */
export function beyondRoadCars(parameters, params) {
  return parameters
    .filter((p) => Array.isArray(p.physicalRange) && Number.isFinite(params?.[p.name]) && params[p.name] !== 0 && (params[p.name] < p.physicalRange[0] || params[p.name] > p.physicalRange[1]))
    .map((p) => `${p.name} = ${valueWithUnit(typed(params[p.name]), p.unit)}, where road cars have ${formatNumber(p.physicalRange[0], 3)} to ${quantity(p.physicalRange[1], p.unit)}`);
}

/**
 * A solver refusal as a sentence a student can act on. `info` holds the Error's fields (the
 * scheduler's errorInfo, or the Error itself); `label` names the field as the page labels it
 * ("Time step"), else the solver's path is used; `unit` is the field's unit when the refusal has
 * none; `beyond` lists the car's parameters beyond road cars (beyondRoadCars), for a refusal that
 * comes from the car as a whole.
 */
export function solverRefusal(info, { label, unit, beyond = [] } = {}) {
  if (!info) return "The solver refused these settings.";
  const name = label ?? info.field ?? "a setting";
  const expected = String(info.expected ?? "");
  const value = valueWithUnit(info.value, info.unit || unit);
  const check = beyond.length ? `check the car's parameters (${beyond.join("; ")})` : "check the car's parameters for a value far from a road car's";
  if (info.kind === "exactAccuracy") {
    // The exact method's step map loses its accuracy when the car's time scales lie many orders
    // apart (crate/analysis/transient/exact.rs): the car is the cause. A shorter step only adds
    // steps, each with its rounding, and RK4 would have to step within the fastest of those
    // scales, far more steps than a run may take.
    return `The exact method cannot compute this car accurately with a time step of ${value}: the car's fastest and slowest motions lie too many orders of magnitude apart. This comes from the car, not from the step, and neither a shorter step nor RK4 gets round it: ${check}.`;
  }
  if (info.kind === "rk4StepLimit") {
    const limit = Number.isFinite(info.limit) ? ` (it must be below ${formatNumber(info.limit, 3)}${info.unit ? ` ${info.unit}` : ""})` : "";
    return `${label ?? "Time step"} ${value} is too long for RK4 on this car${limit}: use a shorter step or the exact method.`;
  }
  if (info.kind === "unknownField") {
    return `“${info.field}” is not a setting the solver knows here: it takes ${plainExpected(expected).replace(/^one of /, "one of ")}.`;
  }
  if (info.kind === "numerical") {
    return `The solver could not compute this car (${String(info.message ?? expected).replace(/\.$/, "")}): ${check}.`;
  }
  const range = rangeWords(info);
  const rule = range ? `it must be ${range}` : expected ? `it must be ${plainExpected(expected)}` : String(info.message ?? "it is out of range");
  return `${name} = ${value} is refused: ${rule}.`;
}
