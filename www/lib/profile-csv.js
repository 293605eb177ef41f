// Road profiles from CSV text, as measured profiles come: a distance column and one or two
// elevation columns (left, right), separated by commas, semicolons, tabs or spaces, with decimal
// points or decimal commas, with or without a header line, in metres or millimetres. No DOM: the
// page hands it a file's text and passes the result to the solver (road: { kind: "profile" } or
// roadAnalysis). A file it cannot read is refused with the line and column at fault.

/** Most data rows (the solver's limit on a profile's points). */
export const MAX_ROWS = 1_000_000;

/** A refusal, with the 1-based line and column it names (column 0: the line as a whole). */
export class ProfileCsvError extends Error {
  constructor(line, column, message) {
    super(column > 0 ? `line ${line}, column ${column}: ${message}` : `line ${line}: ${message}`);
    this.name = "ProfileCsvError";
    this.line = line;
    this.column = column;
  }
}

const NUMBER = /^[+-]?(?:\d+\.?\d*|\.\d+)(?:[eE][+-]?\d+)?$/;
const DELIMITERS = [
  { name: "tab", split: (line) => line.split("\t") },
  { name: "semicolon", split: (line) => line.split(";") },
  { name: "comma", split: (line) => line.split(",") },
  { name: "whitespace", split: (line) => line.trim().split(/\s+/) },
];
const LENGTH_UNITS = { m: 1, mm: 1e-3 };
const OTHER_UNITS = new Set(["km", "cm", "dm", "um", "µm", "ft", "in", "mi", "yd"]);

/** A field without its surrounding spaces and one pair of double quotes. */
function clean(field) {
  const f = field.trim();
  return f.length >= 2 && f.startsWith('"') && f.endsWith('"') ? f.slice(1, -1).trim() : f;
}

/** The number a field holds, or undefined. */
function number(field, decimalComma) {
  const f = decimalComma ? clean(field).replace(",", ".") : clean(field);
  if (!NUMBER.test(f)) return undefined;
  const value = Number(f);
  return Number.isFinite(value) ? value : undefined;
}

/** The fields of a line as numbers, or null if one is not a number. */
function numbers(fields, decimalComma) {
  const out = [];
  for (const f of fields) {
    const v = number(f, decimalComma);
    if (v === undefined) return null;
    out.push(v);
  }
  return out;
}

/**
 * The unit a header name states: "distance_m", "left_mm", "x [m]", "z (mm)". Returns "m", "mm",
 * null (none stated) or throws for a length unit other than m and mm.
 */
function unitOf(name, line, column) {
  const bracketed = /[[(]\s*([A-Za-zµ]+)\s*[\])]/.exec(name);
  const suffix = /(?:^|[\s_\-/])([A-Za-zµ]+)\s*$/.exec(name);
  const token = bracketed ? bracketed[1] : suffix && name.trim() !== suffix[1] ? suffix[1] : null;
  if (token === null) return null;
  const unit = token.toLowerCase();
  if (unit in LENGTH_UNITS) return unit;
  if (bracketed || OTHER_UNITS.has(unit)) throw new ProfileCsvError(line, column, `unit "${token}" in "${name.trim()}" is not one this reader knows: give metres (m) or millimetres (mm)`);
  return null;
}

/** The role a header name gives its column: "left", "right" or null. */
function roleOf(name) {
  // Words end at anything but a letter ("left_mm", "z-right [m]").
  const n = name.toLowerCase();
  if (/(?:^|[^a-z])(?:left|links|gauche|izquierda)(?:[^a-z]|$)|^l(?:[^a-z]|$)/.test(n)) return "left";
  if (/(?:^|[^a-z])(?:right|rechts|droite|derecha)(?:[^a-z]|$)|^r(?:[^a-z]|$)/.test(n)) return "right";
  return null;
}

/** Which delimiter and decimal mark read the most sample lines as 2 or 3 numbers. */
function dialect(sample) {
  let best = null;
  for (const delimiter of DELIMITERS) {
    for (const decimalComma of delimiter.name === "comma" ? [false] : [false, true]) {
      const counts = new Map();
      for (const { text } of sample) {
        const fields = delimiter.split(text);
        if ((fields.length === 2 || fields.length === 3) && numbers(fields, decimalComma)) counts.set(fields.length, (counts.get(fields.length) ?? 0) + 1);
      }
      const [columns, score] = [...counts.entries()].sort((a, b) => b[1] - a[1])[0] ?? [0, 0];
      if (!best || score > best.score) best = { delimiter, decimalComma, columns, score };
    }
  }
  return best;
}

/**
 * Reads a profile from CSV text. The first column is the distance (strictly increasing), the
 * second the left track's elevation and a third, if present, the right track's (a header naming
 * them "left" and "right" may give them in either order). Units come from the header ("distance_m",
 * "left_mm", "z [mm]"); without one, `options.distanceUnit` and `options.elevationUnit` ("m", the
 * default, or "mm"). Lines that are empty or start with "#", "%" or "//" are skipped.
 *
 * Returns { distance, left, right?, units: { distance, left, right? }, dialect: { delimiter,
 * decimalComma, header }, warnings }: the series as Float64Arrays in metres, the units the file
 * was read in, and what the reader assumed. Throws a ProfileCsvError naming the line and column.
 */
export function parseProfileCsv(text, options = {}) {
  if (typeof text !== "string") throw new ProfileCsvError(1, 0, "the file is not text");
  const warnings = [];
  const lines = text.replace(/^\uFEFF/, "").split(/\r\n|\n|\r/);
  const content = [];
  lines.forEach((raw, i) => {
    const t = raw.trim();
    if (t !== "" && !t.startsWith("#") && !t.startsWith("%") && !t.startsWith("//")) content.push({ text: raw, line: i + 1 });
  });
  if (content.length === 0) throw new ProfileCsvError(1, 0, "no data: a profile needs a distance and an elevation on each line");
  if (content.length === 1) {
    const only = content[0];
    const readable = DELIMITERS.some((d) => [false, true].some((comma) => numbers(d.split(only.text), comma)));
    throw new ProfileCsvError(only.line, 0, readable ? "one row of data: a profile needs at least two points" : "a header and no data: a profile needs at least two points");
  }
  const guess = dialect(content.slice(1, 201));
  const chosen = guess && guess.score > 0 ? guess : dialect(content.slice(0, 1));
  if (!chosen || chosen.score === 0) {
    // The first line at fault: the first one, unless it is a header (not numbers).
    const firstIsData = DELIMITERS.some((d) => numbers(d.split(content[0].text), false) || numbers(d.split(content[0].text), true));
    const { text: t, line } = firstIsData ? content[0] : content[1];
    const fields = DELIMITERS.find((d) => d.split(t).length > 1)?.split(t) ?? [t];
    if (fields.length < 2) throw new ProfileCsvError(line, 0, `one column ("${t.trim().slice(0, 40)}"): a profile needs a distance and one or two elevations, separated by commas, semicolons, tabs or spaces`);
    const bad = fields.findIndex((f) => number(f, false) === undefined && number(f, true) === undefined);
    if (fields.length > 3) throw new ProfileCsvError(line, 4, `${fields.length} columns: a profile has a distance and one or two elevations`);
    throw new ProfileCsvError(line, bad + 1, `"${clean(fields[bad]).slice(0, 40)}" is not a number`);
  }
  const { delimiter, decimalComma, columns } = chosen;
  if (decimalComma) warnings.push("decimal commas read as decimal points");

  // The header: a first line whose fields are not all numbers.
  let header = null;
  let first = 0;
  const firstFields = delimiter.split(content[0].text);
  if (!numbers(firstFields, decimalComma)) {
    header = firstFields.map(clean);
    first = 1;
    if (header.length !== columns) throw new ProfileCsvError(content[0].line, 0, `the header names ${header.length} columns and the data has ${columns} (line ${content[1]?.line ?? content[0].line})`);
  } else {
    warnings.push(`no header line: the columns are read as distance, left${columns === 3 ? ", right" : ""}`);
  }

  // Which column is which, and in which unit.
  const order = columns === 3 ? [1, 2] : [1];
  let tracks = columns === 3 ? ["left", "right"] : ["left"];
  const units = {};
  if (header) {
    const roles = header.map(roleOf);
    if (columns === 3 && roles[1] === "right" && roles[2] === "left") tracks = ["right", "left"];
    if (columns === 2 && roles[1] === "right") warnings.push(`one elevation column, "${header[1]}": it is returned as the left track (one track stands for both)`);
    units.distance = unitOf(header[0], content[0].line, 1);
    order.forEach((c, k) => { units[tracks[k]] = unitOf(header[c], content[0].line, c + 1); });
  }
  if (!units.distance) {
    units.distance = options.distanceUnit ?? "m";
    warnings.push(`no unit given for the distance: ${units.distance === "mm" ? "millimetres" : "metres"} assumed`);
  }
  const unstated = tracks.filter((t) => !units[t]);
  for (const t of unstated) units[t] = options.elevationUnit ?? "m";
  if (unstated.length) warnings.push(`no unit given for the elevations: ${(options.elevationUnit ?? "m") === "mm" ? "millimetres" : "metres"} assumed`);
  for (const [key, unit] of Object.entries(units)) if (!(unit in LENGTH_UNITS)) throw new ProfileCsvError(content[0].line, 0, `the ${key} unit "${unit}" asked for is not m or mm`);

  // The data.
  const rows = content.length - first;
  if (rows > MAX_ROWS) throw new ProfileCsvError(content[first + MAX_ROWS].line, 0, `more than ${MAX_ROWS} rows: the solver takes at most ${MAX_ROWS} points`);
  if (rows < 2) throw new ProfileCsvError(content[content.length - 1].line, 0, `${rows === 0 ? "no data after the header" : "one row of data"}: a profile needs at least two points`);
  const distance = new Float64Array(rows);
  const series = tracks.map(() => new Float64Array(rows));
  const scale = { distance: LENGTH_UNITS[units.distance] };
  const expectedFrom = content[first].line;
  for (let r = 0; r < rows; r++) {
    const { text: t, line } = content[first + r];
    const fields = delimiter.split(t);
    if (fields.length !== columns) {
      throw new ProfileCsvError(line, Math.min(fields.length, columns) + 1, `${fields.length} column${fields.length === 1 ? "" : "s"}, where line ${r === 0 ? content[first + 1].line : expectedFrom} has ${columns} (${delimiter.name}-separated)`);
    }
    for (let c = 0; c < columns; c++) {
      const v = number(fields[c], decimalComma);
      if (v === undefined) {
        const f = clean(fields[c]);
        throw new ProfileCsvError(line, c + 1, f === "" ? "an empty field, where a number belongs" : `"${f.slice(0, 40)}" is not a number`);
      }
      if (c === 0) {
        const d = v * scale.distance;
        if (r > 0 && !(d > distance[r - 1])) {
          throw new ProfileCsvError(line, 1, `distance ${clean(fields[0])} is not greater than the one before (line ${content[first + r - 1].line}): distances must increase`);
        }
        distance[r] = d;
      } else {
        const k = order.indexOf(c);
        series[k][r] = v * LENGTH_UNITS[units[tracks[k]]];
      }
    }
  }
  const result = { distance };
  tracks.forEach((t, k) => { result[t] = series[k]; });
  for (const t of tracks) {
    const largest = series[tracks.indexOf(t)].reduce((m, v) => Math.max(m, Math.abs(v)), 0);
    if (units[t] === "m" && largest > 10) warnings.push(`the ${t} elevations reach ${largest.toPrecision(3)} m: if they are millimetres, say so in the header (e.g. "${t}_mm")`);
  }
  result.units = units;
  result.dialect = { delimiter: delimiter.name, decimalComma, header };
  result.warnings = warnings;
  return result;
}
