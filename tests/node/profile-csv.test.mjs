// The road-profile CSV reader (www/lib/profile-csv.js): five dialects read as meant, and malformed
// files refused at the line (and column) at fault, with a message that names them.
import { test } from "node:test";
import assert from "node:assert/strict";
import { parseProfileCsv, ProfileCsvError } from "../../www/lib/profile-csv.js";

const close = (actual, expected, label) => {
  assert.equal(actual.length, expected.length, `${label}: length`);
  expected.forEach((v, i) => assert.ok(Math.abs(actual[i] - v) < 1e-15, `${label}[${i}]: ${actual[i]} vs ${v}`));
};

test("five dialects are read as meant", () => {
  // 1. Comma-separated with a header naming the units.
  let r = parseProfileCsv("distance_m,left_mm,right_mm\n0,1.5,-2.0\n0.25,1.7,-1.8\n0.5,2.0,-1.5\n");
  close(r.distance, [0, 0.25, 0.5], "comma distance");
  close(r.left, [0.0015, 0.0017, 0.002], "comma left");
  close(r.right, [-0.002, -0.0018, -0.0015], "comma right");
  assert.deepEqual(r.units, { distance: "m", left: "mm", right: "mm" });
  assert.deepEqual(r.dialect, { delimiter: "comma", decimalComma: false, header: ["distance_m", "left_mm", "right_mm"] });
  assert.deepEqual(r.warnings, []);

  // 2. Semicolons and decimal commas, units in brackets, Windows line ends, right before left.
  r = parseProfileCsv("Distanz [m];Rechts [mm];Links [mm]\r\n0,00;1,0;2,0\r\n0,05;1,1;2,1\r\n");
  close(r.distance, [0, 0.05], "semicolon distance");
  close(r.left, [0.002, 0.0021], "semicolon left (third column, named Links)");
  close(r.right, [0.001, 0.0011], "semicolon right");
  assert.equal(r.dialect.decimalComma, true);
  assert.ok(r.warnings.some((w) => /decimal comma/.test(w)));

  // 3. Tabs, no header, one elevation column in metres, a byte-order mark, comments, a blank line.
  r = parseProfileCsv("\uFEFF# exported by a profiler\n0.0\t0.001\n0.1\t0.002\n\n// a comment\n0.2\t0.0015\n");
  close(r.distance, [0, 0.1, 0.2], "tab distance");
  close(r.left, [0.001, 0.002, 0.0015], "tab left");
  assert.equal(r.right, undefined);
  assert.equal(r.dialect.header, null);
  assert.ok(r.warnings.some((w) => /no header/.test(w)) && r.warnings.some((w) => /metres assumed/.test(w)));

  // 4. Runs of spaces, units in parentheses, exponents, signs and a leading point.
  r = parseProfileCsv("  x(m)   z_left(mm)   z_right(mm)\n  0      1e0          -1E0\n  0.5    +2.5         .5\n");
  close(r.distance, [0, 0.5], "whitespace distance");
  close(r.left, [0.001, 0.0025], "whitespace left");
  close(r.right, [-0.001, 0.0005], "whitespace right");
  assert.equal(r.dialect.delimiter, "whitespace");

  // 5. Quoted fields, semicolons, decimal commas, no header, millimetres by the caller's word.
  r = parseProfileCsv('"0";"0,5";"0,7"\n"100";"0,6";"0,8"\n"200";"0,4";"0,9"\n', { distanceUnit: "mm", elevationUnit: "mm" });
  close(r.distance, [0, 0.1, 0.2], "quoted distance");
  close(r.left, [0.0005, 0.0006, 0.0004], "quoted left");
  close(r.right, [0.0007, 0.0008, 0.0009], "quoted right");
  assert.deepEqual(r.units, { distance: "mm", left: "mm", right: "mm" });
  assert.ok(r.distance instanceof Float64Array && r.left instanceof Float64Array);
});

test("malformed files are refused at their line", () => {
  const cases = [
    ["a word among the numbers", "distance_m,left_m\n0,0.001\n0.1,abc\n", 3, 2],
    ["a row with too few columns", "0,1,2\n1,1,2\n2,1\n", 3, 3],
    ["a row with too many columns", "0,1\n1,1\n2,1,5\n", 3, 3],
    ["a distance going back", "0;1\n2;1\n1;1\n", 3, 1],
    ["a distance repeated, after a comment", "# c\n0\t1\n1\t1\n1\t2\n", 4, 1],
    ["an empty field", "0,1,2\n1,,2\n2,1,2\n", 2, 2],
    ["a header and nothing else", "distance_m,left_mm\n", 1, 0],
    ["a unit the reader does not know", "distance_ft,left_mm\n0,1\n1,2\n", 1, 1],
    ["one row of data", "distance,left\n0,1\n", 2, 0],
    ["not a number, spelled as one", "0 1\n1 NaN\n2 3\n", 2, 2],
    ["a header naming more columns than the data has", "distance,left,right\n0,1\n1,2\n", 1, 0],
    ["a header repeated inside the data", "x,z\n0,1\n1,2\nx,z\n2,3\n", 4, 1],
    ["one column", "0\n1\n2\n", 1, 0],
    ["one column under a header", "distance\n0\n1\n", 2, 0],
    ["an empty file", "", 1, 0],
  ];
  assert.ok(cases.length >= 10);
  for (const [what, text, line, column] of cases) {
    let error;
    try {
      parseProfileCsv(text);
    } catch (e) {
      error = e;
    }
    assert.ok(error instanceof ProfileCsvError, `${what}: refused (got ${error})`);
    assert.equal(error.line, line, `${what}: line (${error.message})`);
    assert.equal(error.column, column, `${what}: column (${error.message})`);
    assert.ok(error.message.startsWith(`line ${line}${column ? `, column ${column}` : ""}:`), `${what}: the message names where (${error.message})`);
  }
});

test("a caller's unknown unit and millimetres read as metres are said", () => {
  assert.throws(() => parseProfileCsv("0,1\n1,2\n", { elevationUnit: "ft" }), /not m or mm/);
  const r = parseProfileCsv("distance_m,left\n0,12\n1,25\n");
  assert.ok(r.warnings.some((w) => /reach 25.0 m/.test(w) && /left_mm/.test(w)), r.warnings.join("; "));
});
