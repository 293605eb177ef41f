// Reading a recorded acceleration from CSV text (no DOM): a time column and one to three
// acceleration columns, or a single acceleration column with a stated sample rate. The dialect is
// detected: the delimiter (comma, semicolon, tab or whitespace), a decimal comma, a header and its
// units (m/s² or g, and s or ms for time). A file that cannot be read is refused with a
// RecordCsvError naming its line and column (both from 1), so that the page can say where.

/** Standard gravity, m/s² (ISO 80000-3), for records in g. */
export const GRAVITY = 9.80665;

/** Most acceleration columns beside the time. */
export const MAX_ACCELERATION_COLUMNS = 3;

/** Time steps that differ from their mean by more than this share are resampled to a uniform grid. */
export const UNIFORM_TOLERANCE = 0.01;

/** A refusal: the message says why, `line` and `column` (1-based, `column` null for a whole line) say where. */
export class RecordCsvError extends Error {
  constructor(message, line, column = null) {
    super(column === null ? `line ${line}: ${message}` : `line ${line}, column ${column}: ${message}`);
    this.name = "RecordCsvError";
    this.line = line;
    this.column = column;
  }
}

const NUMBER = /^[+-]?(?:\d+(?:[.,]\d*)?|[.,]\d+)(?:[eE][+-]?\d+)?$/;
const NON_FINITE = /^[+-]?(?:nan|inf(?:inity)?)$/i;
const TIME_NAME = /^(?:t|time|zeit|temps|tiempo|tempo|timestamp|seconds?|sec)(?:$|[\s_([-])/i;
const COMMENT = /^\s*(?:#|%|\/\/)/;

// Units named in a header, by the text in brackets or after the name: [m/s²], (g), _ms, " in g".
const ACCELERATION_UNITS = [
  { unit: "m/s²", scale: 1, pattern: /^(?:m\/s²|m\/s\^?2|m\/s\*\*2|m\s*s\^?-2|m\s*s⁻²|m·s⁻²|ms\^?-2|ms⁻²|m_s2|m_s\^2|mps2|m\/sec\^?2)$/i },
  { unit: "g", scale: GRAVITY, pattern: /^g(?:0|n)?$/i },
  { unit: "mg", scale: GRAVITY / 1000, pattern: /^mg$/ },
];
const TIME_UNITS = [
  { unit: "s", scale: 1, pattern: /^(?:s|sec|secs|seconds?)$/i },
  { unit: "ms", scale: 1e-3, pattern: /^(?:ms|msec|milliseconds?)$/i },
  { unit: "µs", scale: 1e-6, pattern: /^(?:us|µs|μs|microseconds?)$/i },
];

/** The unit a header cell states: in brackets, after " in ", or as the last underscore part. */
function statedUnit(name) {
  // A bracket that states a rate, "(100 Hz)", is not a unit.
  const bracket = name.replace(/[[(]\s*\d+(?:[.,]\d+)?\s*k?hz\s*[\])]/i, "").trim().match(/[[(]\s*([^\])]*?)\s*[\])]\s*$/);
  if (bracket) return bracket[1];
  const inWord = name.match(/\s+in\s+(\S+)\s*$/i);
  if (inWord) return inWord[1];
  const tail = name.match(/_(m_s2|m_s\^2|mps2|ms2|g|mg|s|ms|us)$/i);
  if (tail) return tail[1] === "ms2" ? "m_s2" : tail[1];
  return null;
}

/** Splits one line by the delimiter, honouring RFC 4180 double quotes; whitespace splits on runs. */
function split(line, delimiter) {
  // Whitespace: a bracket after a blank belongs to the name before it, "acceleration (m/s²)".
  if (delimiter === " ") return line.trim().split(/\s+(?![([])/);
  const fields = [];
  let field = "";
  let quoted = false;
  for (let i = 0; i < line.length; i += 1) {
    const c = line[i];
    if (quoted) {
      if (c === '"' && line[i + 1] === '"') {
        field += '"';
        i += 1;
      } else if (c === '"') quoted = false;
      else field += c;
    } else if (c === '"' && field.trim() === "") {
      quoted = true;
      field = "";
    } else if (c === delimiter) {
      fields.push(field.trim());
      field = "";
    } else field += c;
  }
  fields.push(field.trim());
  return fields;
}

/** The delimiter of the first lines: tab, semicolon, comma, else whitespace (where commas are then decimal commas). */
function detectDelimiter(lines) {
  if (lines.some((l) => l.includes("\t"))) return "\t";
  if (lines.some((l) => l.includes(";"))) return ";";
  if (lines.some((l) => l.includes(","))) {
    // "0,01 0,123" is whitespace with decimal commas: splitting it on commas leaves a field with
    // blanks between digits.
    const glued = lines.some((l) => split(l, ",").some((f) => /\d\s+[\d+-]/.test(f)));
    return glued ? " " : ",";
  }
  return " ";
}

/** A number of the file's dialect, or a reason why the text is not one. */
function readNumber(text, decimalComma) {
  if (NON_FINITE.test(text)) return { reason: `"${text}" is not a finite number` };
  if (/^[+-]?[\d.,]*\d[\d.,]*(?:[eE][+-]?\d+)?$/.test(text) && text.includes(",") && text.includes(".")) {
    return { reason: `"${text}" mixes a decimal point and a comma (thousands separators are not read)` };
  }
  if (!NUMBER.test(text)) return { reason: text === "" ? "the cell is empty" : `"${text.slice(0, 24)}" is not a number` };
  if (text.includes(",") && !decimalComma) return { reason: `"${text}" has a decimal comma in a comma-separated file` };
  const value = Number(text.replace(",", "."));
  return Number.isFinite(value) ? { value } : { reason: `"${text}" is not a finite number` };
}

/** A sample rate stated in a comment or a header: "sample rate: 100 Hz", "fs = 100", "(100 Hz)". */
function statedRate(text) {
  const m = text.match(/(?:sampl(?:e|ing)\s*(?:rate|frequency)|\bfs\b|\brate\b)\s*[:=]?\s*(\d+(?:[.,]\d+)?)\s*(k?hz)?/i) ?? text.match(/(\d+(?:[.,]\d+)?)\s*(k?hz)\b/i);
  if (!m) return null;
  const value = Number(m[1].replace(",", ".")) * (m[2] && m[2].toLowerCase() === "khz" ? 1000 : 1);
  return value > 0 && Number.isFinite(value) ? value : null;
}

/**
 * Reads a record. `options.sampleRateHz` states the rate of a file without a time column (a rate
 * stated in the file's comments or header is read too). Returns { time (Float64Array, s, or null
 * for a single column), sampleRateHz, columns: [{ name, unit, values (Float64Array, m/s²) }],
 * delimiter, decimalComma, header (names or null), unitStated, rows, resampled, warnings }.
 * Non-uniform times (a step off the mean by more than 1 %) are resampled by linear interpolation
 * onto the mean rate, and `resampled` says so. Throws RecordCsvError.
 */
export function parseRecordCsv(text, options = {}) {
  if (typeof text !== "string") throw new RecordCsvError("the file is not text", 1);
  const { rows, comments } = readLines(text);
  const warnings = [];
  // The delimiter from the first rows of numbers (a header's words may hold anything).
  const numeric = rows.slice(0, 21).filter((r) => !/[^\d\s.,;eE+-]/.test(r.text));
  const delimiter = detectDelimiter((numeric.length > 0 ? numeric : rows.slice(0, 20)).map((r) => r.text));
  for (const row of rows) row.fields = split(row.text, delimiter);
  // The header: a first row with a cell that is not a number.
  const first = rows[0];
  const headerRow = first.fields.some((f) => !NUMBER.test(f) && !NON_FINITE.test(f) && /[^\d\s.,+-]/.test(f)) ? first : null;
  const dataRows = headerRow ? rows.slice(1) : rows;
  const width = first.fields.length;
  const header = headerRow ? headerRow.fields : null;
  if (dataRows.length === 0) throw new RecordCsvError("the file has a header but no rows of data", headerRow.line + 1);
  if (dataRows.length < 2) throw new RecordCsvError("the file holds one row of data; a record needs at least two", dataRows[0].line);
  // A decimal comma: any number with a comma, where the comma does not separate fields.
  const decimalComma = delimiter !== "," && dataRows.some((r) => r.fields.some((f) => /\d,\d/.test(f)));
  const stated = options.sampleRateHz ?? statedRate(comments.join(" ")) ?? (header ? statedRate(header.join(" ")) : null);
  const hasTime = header ? TIME_NAME.test(header[0].replace(/^["']/, "")) : width >= 2;
  const accelerationCount = width - (hasTime ? 1 : 0);
  const lineOfShape = headerRow ?? first;
  if (accelerationCount < 1) throw new RecordCsvError("there is a time column but no acceleration column", lineOfShape.line, 2);
  if (accelerationCount > MAX_ACCELERATION_COLUMNS) {
    throw new RecordCsvError(`${width} columns: a record has a time column and at most ${MAX_ACCELERATION_COLUMNS} acceleration columns`, lineOfShape.line, (hasTime ? 1 : 0) + MAX_ACCELERATION_COLUMNS + 1);
  }
  if (!hasTime && !(stated > 0)) {
    throw new RecordCsvError("a record without a time column needs its sample rate: state it in a comment (# sample rate: 100 Hz) or in the options", lineOfShape.line, 1);
  }
  const { timeScale, columns, unitStated } = columnsOf(header, headerRow, width, hasTime, dataRows.length);
  if (header && !unitStated) warnings.push("the header names no unit for the acceleration: read as m/s²");
  const time = readRows(dataRows, { width, header, decimalComma, hasTime, timeScale, columns });
  const { sampleRateHz, resampled, times } = hasTime ? uniformTimes(time, columns, stated, warnings) : { sampleRateHz: stated, resampled: false, times: time };
  return {
    time: times,
    sampleRateHz,
    columns: columns.map(({ name, unit, values }) => ({ name, unit, values })),
    delimiter,
    decimalComma,
    header,
    unitStated,
    rows: dataRows.length,
    resampled,
    warnings,
  };
}

/**
 * The file's lines of data, `rows` ({ line (from 1), text }), and its comment lines, `comments`; blank lines are skipped.
 * Throws RecordCsvError for binary data or a file with no rows.
 */
function readLines(text) {
  const raw = text.replace(/^\uFEFF/, "").split(/\r\n|\n|\r/);
  const rows = []; // { line, fields }
  const comments = [];
  for (let i = 0; i < raw.length; i += 1) {
    const line = raw[i];
    // eslint-disable-next-line no-control-regex
    const control = line.search(/[\u0000-\u0008\u000b\u000c\u000e-\u001f]/);
    if (control >= 0) throw new RecordCsvError("the file holds binary data, not text", i + 1);
    if (line.trim() === "") continue;
    if (COMMENT.test(line)) {
      comments.push(line);
      continue;
    }
    rows.push({ line: i + 1, text: line });
  }
  if (rows.length === 0) throw new RecordCsvError("the file holds no data, only blank or comment lines", Math.max(1, raw.length));
  return { rows, comments };
}

/**
 * The columns' names and units from the header (`header` its cells, `headerRow` its row, both null
 * without one): the time's scale to s, the acceleration columns ({ name, unit, scale to m/s²,
 * column, values ready for `rowCount` samples }) and whether any states its unit.
 */
function columnsOf(header, headerRow, width, hasTime, rowCount) {
  let timeScale = 1;
  const columns = [];
  let unitStated = false;
  for (let c = 0; c < width; c += 1) {
    const name = header ? header[c] : hasTime && c === 0 ? "time" : `acceleration${hasTime ? c : c + 1}`;
    const unitText = header ? statedUnit(name) : null;
    if (hasTime && c === 0) {
      if (unitText !== null) {
        const unit = TIME_UNITS.find((u) => u.pattern.test(unitText));
        if (!unit) throw new RecordCsvError(`the time's unit "${unitText}" is not s or ms`, headerRow.line, 1);
        timeScale = unit.scale;
      }
      continue;
    }
    let scale = 1;
    let unit = "m/s²";
    if (unitText !== null) {
      const known = ACCELERATION_UNITS.find((u) => u.pattern.test(unitText));
      if (!known) throw new RecordCsvError(`the unit "${unitText}" is not m/s² or g`, headerRow.line, c + 1);
      ({ scale, unit } = known);
      unitStated = true;
    }
    columns.push({ name, unit, scale, column: c, values: new Float64Array(rowCount) });
  }
  return { timeScale, columns, unitStated };
}

/**
 * Reads the rows of data into `columns`' values (in m/s²) and returns the times (in s, increasing),
 * or null without a time column. Throws RecordCsvError at the first cell that is not a number.
 */
function readRows(dataRows, { width, header, decimalComma, hasTime, timeScale, columns }) {
  const time = hasTime ? new Float64Array(dataRows.length) : null;
  dataRows.forEach((row, r) => {
    if (row.fields.length !== width) {
      throw new RecordCsvError(`${row.fields.length} field${row.fields.length === 1 ? "" : "s"} where the ${header ? "header has" : "first row has"} ${width}`, row.line, Math.min(row.fields.length, width) + 1);
    }
    row.fields.forEach((cell, c) => {
      const n = readNumber(cell, decimalComma);
      if (n.reason) throw new RecordCsvError(n.reason, row.line, c + 1);
      if (hasTime && c === 0) {
        time[r] = n.value * timeScale;
        if (r > 0 && !(time[r] > time[r - 1])) throw new RecordCsvError(`the time ${cell} does not increase from the row before`, row.line, 1);
      }
    });
    for (const column of columns) column.values[r] = readNumber(row.fields[column.column], decimalComma).value * column.scale;
  });
  return time;
}

/**
 * The sample rate of a time column, its mean step's. Times that are not uniform (a step off the
 * mean by more than UNIFORM_TOLERANCE) are resampled onto that rate, `columns`' values with them;
 * `warnings` says so, and says when a `stated` rate differs. Returns { sampleRateHz, resampled, times }.
 */
function uniformTimes(time, columns, stated, warnings) {
  let resampled = false;
  let times = time;
  const n = time.length;
  const mean = (time[n - 1] - time[0]) / (n - 1);
  let worst = 0;
  for (let k = 1; k < n; k += 1) worst = Math.max(worst, Math.abs(time[k] - time[k - 1] - mean));
  const sampleRateHz = 1 / mean;
  if (worst > UNIFORM_TOLERANCE * mean) {
    resampled = true;
    const count = Math.floor((time[n - 1] - time[0]) / mean + 1e-9) + 1;
    times = new Float64Array(count);
    for (let k = 0; k < count; k += 1) times[k] = time[0] + k * mean;
    for (const column of columns) column.values = interpolate(time, column.values, times);
    warnings.push(`the time steps vary by up to ${(100 * worst / mean).toFixed(1)} % of their mean: resampled by linear interpolation to ${sampleRateHz.toPrecision(6)} Hz`);
  }
  if (stated && Math.abs(stated * mean - 1) > UNIFORM_TOLERANCE) warnings.push(`the stated sample rate ${stated} Hz differs from the time column's ${sampleRateHz.toPrecision(6)} Hz; the time column's is used`);
  return { sampleRateHz, resampled, times };
}

/** Linear interpolation of (x, y) at the points `at` (x increasing; held at the ends). */
function interpolate(x, y, at) {
  const out = new Float64Array(at.length);
  let j = 0;
  for (let k = 0; k < at.length; k += 1) {
    const t = at[k];
    while (j < x.length - 2 && x[j + 1] < t) j += 1;
    const span = x[j + 1] - x[j];
    const w = span > 0 ? Math.min(1, Math.max(0, (t - x[j]) / span)) : 0;
    out[k] = y[j] + w * (y[j + 1] - y[j]);
  }
  return out;
}
