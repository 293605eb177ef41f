// The page's state in the URL hash, under the paper's names: #m3=1500&k2=60000.
// Only values that differ from the chosen preset (or, for view settings, from their defaults) are
// written, so a link stays short and readable. Parsing never trusts the text: every value must be
// a finite number (or one of a view setting's allowed words); anything else is reported, not applied.

/** Split "#a=1&b=2" into [[key, value]] with percent-decoding; "+" stays a plus (1e+5 is a number). */
export function splitHash(hash) {
  const text = String(hash || "").replace(/^#/, "");
  if (!text) return [];
  const pairs = [];
  for (const part of text.split("&")) {
    if (!part) continue;
    const equals = part.indexOf("=");
    const rawKey = equals < 0 ? part : part.slice(0, equals);
    const rawValue = equals < 0 ? "" : part.slice(equals + 1);
    pairs.push([safeDecode(rawKey), safeDecode(rawValue)]);
  }
  return pairs;
}

function safeDecode(text) {
  try {
    return decodeURIComponent(text);
  } catch {
    return text;
  }
}

/** Shorten a reported value so a hostile or garbled hash cannot flood the banner. */
function shown(value) {
  const text = String(value);
  return text.length > 60 ? `${text.slice(0, 57)}…` : text;
}

/**
 * Parse a hash against what the page knows.
 * schema: { parameters: [names], presets: [ids], view: { key: rule } }, a rule being one of
 * { values: [words] }, { list: [words] } (any of them, comma-separated), { number: true, min?, max?, integer? },
 * { tuple: [rules] } (comma-separated, one item per rule) or { variant: { word: [rules] } } (a
 * word, then one item per rule of that word).
 * With `schema.keepUnknown`, a key that is neither a parameter nor a view setting goes to `unknown`
 * ([[key, value]]) instead of `problems` (its owner may not be loaded yet).
 * Returns { preset, params: {name: number}, view: {key: value}, unknown, problems: [message] }.
 */
export function parseHash(hash, schema) {
  const result = { preset: null, params: {}, view: {}, unknown: [], problems: [] };
  const parameterNames = new Set(schema.parameters);
  for (const [key, value] of splitHash(hash)) {
    if (key === "preset") {
      if (schema.presets.includes(value)) result.preset = value;
      else result.problems.push(`preset “${shown(value)}” is not one of the presets (${schema.presets.join(", ")}); the link's preset was ignored.`);
    } else if (parameterNames.has(key)) {
      const number = value.trim() === "" ? NaN : Number(value);
      if (Number.isFinite(number)) result.params[key] = number;
      else result.problems.push(`${key} = “${shown(value)}” is not a number; ${key} was left unchanged.`);
    } else if (schema.view && Object.hasOwn(schema.view, key)) {
      const rule = schema.view[key];
      const parsed = parseViewValue(value, rule);
      if (parsed === undefined) result.problems.push(invalidViewProblem(key, value));
      else result.view[key] = parsed;
    } else if (schema.keepUnknown) {
      result.unknown.push([key, value]);
    } else {
      result.problems.push(unknownKeyProblem(key, schema.parameters));
    }
  }
  return result;
}

/** The banner's line for a link key that nothing on the page reads. */
export function unknownKeyProblem(key, parameters) {
  return `“${shown(key)}” in the link is not a parameter of the model (${parameters.join(", ")}); it was ignored.`;
}

/** The banner's line for a view setting whose text its rule refuses. */
export function invalidViewProblem(key, value) {
  return `view setting ${key} = “${shown(value)}” is not valid; it was ignored.`;
}

/** One view setting's text read by its rule (see parseHash); undefined when the text breaks the rule. */
export function parseViewSetting(value, rule) {
  return parseViewValue(value, rule);
}

function parseViewValue(value, rule) {
  if (rule.tuple) {
    const items = value.split(",");
    if (items.length !== rule.tuple.length) return undefined;
    const parsed = items.map((item, i) => parseViewValue(item, rule.tuple[i]));
    return parsed.includes(undefined) ? undefined : parsed;
  }
  if (rule.variant) {
    const [kind, ...rest] = value.split(",");
    if (!Object.hasOwn(rule.variant, kind)) return undefined;
    const fields = rule.variant[kind];
    if (rest.length !== fields.length) return undefined;
    const parsed = rest.map((item, i) => parseViewValue(item, fields[i]));
    return parsed.includes(undefined) ? undefined : [kind, ...parsed];
  }
  if (rule.values) return rule.values.includes(value) ? value : undefined;
  if (rule.list) {
    const items = value === "" ? [] : value.split(",");
    return items.every((item) => rule.list.includes(item)) ? items : undefined;
  }
  if (rule.number) {
    const number = value.trim() === "" ? NaN : Number(value);
    if (!Number.isFinite(number)) return undefined;
    if (rule.min !== undefined && number < rule.min) return undefined;
    if (rule.max !== undefined && number > rule.max) return undefined;
    if (rule.integer && !Number.isInteger(number)) return undefined;
    return number;
  }
  return undefined;
}

/**
 * Build the hash text (without "#") from the current state.
 * preset is written only when it differs from defaultPreset; params only where they differ from
 * base; view settings only where they differ from viewDefaults.
 */
export function buildHash({ preset, defaultPreset, params, base, view = {}, viewDefaults = {} }) {
  const parts = [];
  if (preset && preset !== defaultPreset) parts.push(`preset=${encodeURIComponent(preset)}`);
  for (const [name, value] of Object.entries(params)) {
    if (base && Object.is(base[name], value)) continue;
    parts.push(`${encodeURIComponent(name)}=${encodeURIComponent(String(value))}`);
  }
  for (const [key, value] of Object.entries(view)) {
    const fallback = viewDefaults[key];
    const text = Array.isArray(value) ? value.join(",") : String(value);
    const fallbackText = Array.isArray(fallback) ? fallback.join(",") : String(fallback);
    if (text === fallbackText) continue;
    parts.push(`${encodeURIComponent(key)}=${encodeURIComponent(text).replace(/%2C/g, ",")}`);
  }
  return parts.join("&");
}
