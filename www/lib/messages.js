// The solver's refusals said in a student's words: what was typed, what the field takes, and what
// the page shows meanwhile. The solver's Error carries `field`, `value` and `expected` (see the
// README); this module only rewords them, so every limit it quotes is the solver's own.

import { inputValue } from "./format.js";

/** A plain JS number as typed back to the reader ("1000", "1e-12"): the form the inputs show. */
export function typed(value) {
  return Number.isFinite(value) ? inputValue(value) : String(value);
}

/** "must be …" from the solver's `expected` ("a finite number ≥ 0 and ≤ 1.00×10¹² N/m"). */
function mustBe(expected) {
  return String(expected ?? "").replace(/^a finite number /, "").replace(/^> 0 \(([^)]*) at least\)/, "at least $1");
}

/**
 * A refused parameter: "m3 = −5 kg is refused: the body mass must be at least 1e-9 and ≤ … kg.
 * The figures still show m3 = 1000 kg." `parameter` is modelInfo()'s entry, `error` the solver's.
 */
export function parameterRefused(parameter, error, kept) {
  const unit = parameter.unit ? ` ${parameter.unit}` : "";
  const value = error?.value ?? "";
  const rule = error?.expected ? `it must be ${mustBe(error.expected)}` : String(error?.message ?? error);
  return `${parameter.name} = ${value}${unit} is refused (${parameter.description}): ${rule}. The figures still show ${parameter.name} = ${typed(kept)}${unit}.`;
}

/** What was typed is not a number yet (empty, or "1e-"). */
export function notANumber(parameter, text, kept) {
  const unit = parameter.unit ? ` ${parameter.unit}` : "";
  const what = text === "" ? "is empty" : `“${text}” is not a number`;
  return `${parameter.name} ${what}: type a number in${unit || " its unit"} (such as ${typed(kept)}). The figures still show ${parameter.name} = ${typed(kept)}${unit}.`;
}

/** The first number in a solver's `expected` text after `word` ("limit 0.0219 s" → 0.0219), or NaN. */
export function numberAfter(text, word) {
  const match = new RegExp(`${word}\\s+([-+]?\\d[\\d.]*(?:e[-+]?\\d+)?)`).exec(String(text ?? ""));
  return match ? Number(match[1]) : NaN;
}
