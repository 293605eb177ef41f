// The record reader (www/lib/record-csv.js): five good files in different dialects read to the
// numbers they hold, the shipped sample record, and ten malformed files each refused at its line.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { parseRecordCsv, RecordCsvError, GRAVITY } from "../../www/lib/record-csv.js";

const close = (a, b, tolerance = 1e-12) => Math.abs(a - b) <= tolerance * Math.max(1, Math.abs(b));

test("a comma-separated file with a header and SI units", () => {
  const r = parseRecordCsv("# from a logger\ntime_s,acc_z_m_s2\n0.00,0.10\n0.01,-0.20\n0.02,0.30\n0.03,0.05\n");
  assert.equal(r.delimiter, ",");
  assert.equal(r.decimalComma, false);
  assert.deepEqual(r.header, ["time_s", "acc_z_m_s2"]);
  assert.equal(r.columns.length, 1);
  assert.equal(r.columns[0].unit, "m/s²");
  assert.deepEqual([...r.columns[0].values], [0.1, -0.2, 0.3, 0.05]);
  assert.ok(close(r.sampleRateHz, 100, 1e-9));
  assert.equal(r.resampled, false);
  assert.deepEqual(r.warnings, []);
});

test("a semicolon file with decimal commas and accelerations in g", () => {
  const r = parseRecordCsv("Zeit [s];a_z [g]\n0,000;0,010\n0,005;-0,020\n0,010;1,5e-2\n");
  assert.equal(r.delimiter, ";");
  assert.equal(r.decimalComma, true);
  assert.equal(r.columns[0].unit, "g");
  const expected = [0.01, -0.02, 0.015].map((g) => g * GRAVITY);
  r.columns[0].values.forEach((v, k) => assert.ok(close(v, expected[k]), `${v} vs ${expected[k]}`));
  assert.ok(close(r.sampleRateHz, 200, 1e-9));
  assert.deepEqual([...r.time], [0, 0.005, 0.01]);
});

test("a tab-separated file with CRLF lines, time in ms and three axes", () => {
  const r = parseRecordCsv("t (ms)\tax (m/s²)\tay (m/s^2)\taz (m/s2)\r\n0\t0.1\t0.2\t9.8\r\n10\t0.2\t0.1\t9.7\r\n20\t0.3\t0.0\t9.9\r\n");
  assert.equal(r.delimiter, "\t");
  assert.deepEqual(r.columns.map((c) => c.name), ["ax (m/s²)", "ay (m/s^2)", "az (m/s2)"]);
  assert.deepEqual([...r.time], [0, 0.01, 0.02]);
  assert.deepEqual([...r.columns[2].values], [9.8, 9.7, 9.9]);
  assert.ok(close(r.sampleRateHz, 100, 1e-9));
});

test("a whitespace-separated file without a header, with comments and decimal commas", () => {
  const r = parseRecordCsv("% exported 2024-05-01\n0,00   0,125\n0,02  -0,250\n\n0,04   0,500\n0,06   1,000\n");
  assert.equal(r.delimiter, " ");
  assert.equal(r.decimalComma, true);
  assert.equal(r.header, null);
  assert.deepEqual([...r.columns[0].values], [0.125, -0.25, 0.5, 1]);
  assert.ok(close(r.sampleRateHz, 50, 1e-9));
  // No header: no unit stated, read as m/s² without a warning to make (nothing was named).
  assert.equal(r.unitStated, false);
});

test("a single column with its sample rate stated in a comment", () => {
  const r = parseRecordCsv("# sample rate: 200 Hz\nacceleration (m/s^2)\n0.5\n-0.5\n0.25\n");
  assert.equal(r.time, null);
  assert.equal(r.sampleRateHz, 200);
  assert.deepEqual([...r.columns[0].values], [0.5, -0.5, 0.25]);
  // Or in the options, for a file that does not say it.
  assert.equal(parseRecordCsv("0.5\n-0.5\n", { sampleRateHz: 64 }).sampleRateHz, 64);
});

test("uneven time steps are resampled to the mean rate, and said so", () => {
  const r = parseRecordCsv("time,acc\n0,0\n0.012,1.2\n0.018,1.8\n0.03,3\n0.04,4\n");
  assert.equal(r.resampled, true);
  assert.equal(r.warnings.length, 2); // no unit named, and the resampling
  assert.ok(close(r.sampleRateHz, 100, 1e-9));
  // A ramp stays a ramp under linear interpolation.
  r.columns[0].values.forEach((v, k) => assert.ok(close(v, 100 * r.time[k], 1e-9)));
});

test("the shipped sample record reads as 60 s at 100 Hz", () => {
  const text = fs.readFileSync(new URL("../../www/data/sample-ride.csv", import.meta.url), "utf8");
  const r = parseRecordCsv(text);
  assert.equal(r.rows, 6000);
  assert.ok(close(r.sampleRateHz, 100, 1e-9));
  assert.equal(r.columns.length, 1);
  assert.equal(r.columns[0].unit, "m/s²");
  assert.equal(r.resampled, false);
});

const MALFORMED = [
  ["an empty file", "", 1, null],
  ["a header without data", "# a comment\ntime,acc\n", 3, null],
  ["one row of data", "time,acc\n0,1\n", 2, null],
  ["a word among the numbers", "time,acc\n0.00,0.1\n0.01,0.2\n0.02,abc\n", 4, 2],
  ["a row with a field too many", "time,acc\n0.00,0.1\n0.01,0.2\n0.02,0.3\n0.03,0.4,0.5\n", 5, 3],
  ["a time that goes back", "time,acc\n0.00,0.1\n0.01,0.2\n0.02,0.3\n0.04,0.4\n0.03,0.5\n", 6, 1],
  ["a single column with no stated rate", "acceleration\n0.1\n0.2\n", 1, 1],
  ["five columns", "t,a1,a2,a3,a4\n0,1,2,3,4\n1,1,2,3,4\n", 1, 5],
  ["a unit that is not an acceleration's", "time [s],acc [ft/s^2]\n0,1\n1,2\n", 1, 2],
  ["a thousands separator", "t;a\n0;1\n1;1.234,5\n", 3, 2],
];

for (const [name, text, line, column] of MALFORMED) {
  test(`refused at its line: ${name}`, () => {
    assert.throws(() => parseRecordCsv(text), (e) => {
      assert.ok(e instanceof RecordCsvError, String(e));
      assert.equal(e.line, line, e.message);
      assert.equal(e.column, column, e.message);
      assert.match(e.message, new RegExp(`^line ${line}`));
      return true;
    });
  });
}

test("a non-finite number and binary data are refused where they are too", () => {
  assert.throws(() => parseRecordCsv("time,acc\n0,1\n1,NaN\n"), (e) => e.line === 3 && e.column === 2 && /finite/.test(e.message));
  assert.throws(() => parseRecordCsv("time,acc\n0,1\n1,\u0000\u0001\n"), (e) => e.line === 3 && /binary/.test(e.message));
});
