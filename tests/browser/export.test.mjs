// Exports: a plot panel's SVG and PNG download, the SVG parses and carries its title, axis labels,
// tick labels and legend as text, the PNG is twice the SVG's size; the matrices copied as NumPy
// evaluate in Python (NumPy from tests/reference/.venv) to the page's matrices; the "Reproduce in
// Python" script, run by SciPy, finds the frequencies the page shows. Python's parts need
// tests/reference/.venv with NumPy/SciPy (make setup-python, which make test-browser runs): without
// it they are skipped on a developer's machine and fail when CI is set, so CI never passes untested.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { spawnSync } from "node:child_process";
import { root, launch, serve, openPage, waitForFrequencies, downloadedBytes } from "./harness.mjs";

const PYTHON = path.join(root, "tests", "reference", ".venv", "bin", "python");
const hasScipy = fs.existsSync(PYTHON) && spawnSync(PYTHON, ["-c", "import numpy, scipy"]).status === 0;
/** The Python tests' skip reason: none when NumPy/SciPy are there, or when CI is set (they then fail). */
const pythonSkip = hasScipy || process.env.CI ? false : "tests/reference/.venv has no NumPy/SciPy (make setup-python)";
/** Fail with the remedy when CI runs without the venv. */
function needPython() {
  assert.ok(hasScipy, "CI is set but tests/reference/.venv has no NumPy/SciPy: run make setup-python");
}

let browser;
let server;
let session;
before(async () => {
  browser = await launch();
  server = await serve();
  session = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await session.context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(server.url).origin });
  await session.page.goto(`${server.url}#k2=60000`);
  await waitForFrequencies(session.page);
});
after(async () => {
  await session?.context.close();
  await browser?.close();
  await server?.close();
});

/** Click an export item of a panel and return the downloaded file's bytes. */
async function exported(panel, kind) {
  const { page } = session;
  await page.locator(`#${panel}`).scrollIntoViewIfNeeded();
  await page.locator(`#${panel} .export-menu summary`).click();
  const [download] = await Promise.all([page.waitForEvent("download"), page.locator(`#${panel} [data-export="${kind}"]`).click()]);
  await page.locator(`#${panel} .export-menu summary`).click();
  return { name: download.suggestedFilename(), bytes: await downloadedBytes(download) };
}

test("close marker labels stack in rows instead of overlapping or vanishing, on the page and in the SVG", async () => {
  const { page } = session;
  // Three labels 2 px apart need three rows; a fourth as close has none and is left out; a label at
  // the right edge is written left of its line (widths 20 px, pad 3, gap 4, plot 0–200 px).
  const places = await page.evaluate(async () => {
    const { placeMarkerLabels } = await import("./lib/plot.js");
    return placeMarkerLabels([{ x: 10, width: 20 }, { x: 12, width: 20 }, { x: 14, width: 20 }, { x: 16, width: 20 }, { x: 60, width: 20 }, { x: 190, width: 20 }], { left: 0, right: 200 });
  });
  assert.deepEqual(places, [{ x: 13, row: 0 }, { x: 15, row: 1 }, { x: 17, row: 2 }, null, { x: 63, row: 0 }, { x: 167, row: 0 }]);
  // The FRF's natural frequencies with k2 = 60000: the axle pair at 11.42 and 11.56 Hz lies closer than
  // a label's width, and every label is in the SVG, none over another.
  await page.locator("#frf").scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelectorAll("#frf .plot canvas").length > 0, null, { timeout: 20000 });
  const markerLabels = await page.evaluate(async () => {
    const { plotOf } = await import("./lib/plot.js");
    const entry = plotOf(document.querySelector("#frf .plot"));
    return entry.config.markers.filter((m) => m.label && m.x >= entry.chart.scales.x.min && m.x <= entry.chart.scales.x.max).map((m) => m.label);
  });
  assert.ok(markerLabels.includes("11.42 Hz") && markerLabels.includes("11.56 Hz"), `the axle pair marked (${markerLabels})`);
  const svg = await exported("frf", "svg");
  const boxes = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    const groups = [...doc.querySelectorAll("g")];
    return [...doc.querySelectorAll("text")].filter((t) => / Hz$/.test(t.textContent)).map((t) => ({ plot: groups.indexOf(t.parentNode), label: t.textContent, x: Number(t.getAttribute("x")), y: Number(t.getAttribute("y")), width: 5.6 * t.textContent.length }));
  }, svg.bytes.toString("utf8"));
  for (const label of markerLabels) assert.ok(boxes.some((b) => b.label === label), `${label} is labelled in the SVG`);
  for (const a of boxes) for (const b of boxes) {
    if (a === b || a.plot !== b.plot || a.y !== b.y) continue;
    assert.ok(a.x + a.width <= b.x || b.x + b.width <= a.x, `${a.label} and ${b.label} do not overlap`);
  }
});

test("a plot's SVG parses with its title, axes and legend as text, and its PNG is twice its size", async () => {
  const { page } = session;
  await page.locator("#frf").scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelectorAll("#frf .plot canvas").length > 0, null, { timeout: 20000 });
  const labels = await page.evaluate(async () => {
    const { plotOf } = await import("./lib/plot.js");
    const entry = plotOf(document.querySelector("#frf .plot"));
    return { x: entry.config.xLabel, y: entry.config.yLabel, legend: entry.config.series.map((s) => s.label), ticks: entry.chart.axes[0]._values.filter(Boolean) };
  });
  const svg = await exported("frf", "svg");
  assert.equal(svg.name, "fullcar-frf.svg");
  const parsed = await page.evaluate((text) => {
    const doc = new DOMParser().parseFromString(text, "image/svg+xml");
    if (doc.querySelector("parsererror")) return { error: doc.querySelector("parsererror").textContent };
    const texts = [...doc.querySelectorAll("text")].map((t) => t.textContent);
    return { texts, width: Number(doc.documentElement.getAttribute("width")), height: Number(doc.documentElement.getAttribute("height")), paths: doc.querySelectorAll("path").length };
  }, svg.bytes.toString("utf8"));
  assert.equal(parsed.error, undefined, "the SVG parses");
  assert.ok(parsed.texts.includes("Frequency response"), "the panel's title");
  if (labels.x) assert.ok(parsed.texts.includes(labels.x), `the x axis label ${labels.x}`);
  assert.ok(parsed.texts.includes(labels.y), `the y axis label ${labels.y}`);
  for (const tick of labels.ticks) assert.ok(parsed.texts.includes(tick), `the tick label ${tick}`);
  for (const label of labels.legend) assert.ok(parsed.texts.includes(label), `the legend's ${label}`);
  assert.ok(parsed.texts.some((t) => /k2 = 60000/.test(t)), "the car it shows");
  assert.ok(parsed.paths >= labels.legend.length, "one line per series");
  const png = await exported("frf", "png");
  fs.writeFileSync(path.join(root, "tests", "artifacts", "export-frf.png"), png.bytes);
  assert.deepEqual([...png.bytes.subarray(0, 8)], [0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a], "a PNG file");
  assert.equal(png.bytes.readUInt32BE(16), parsed.width * 2, "twice the SVG's width");
  assert.equal(png.bytes.readUInt32BE(20), parsed.height * 2, "twice its height");
});

test("the matrices copied as NumPy evaluate in Python to the page's matrices", { skip: pythonSkip }, async () => {
  needPython();
  const { page } = session;
  await page.locator("#matrices").scrollIntoViewIfNeeded();
  await page.locator("#matrices .export-menu summary").click();
  await page.locator('#matrices [data-export="numpy"]').click();
  await page.waitForFunction(() => /copied/.test(document.querySelector("#matrices .export-status").textContent));
  const text = await page.evaluate(() => navigator.clipboard.readText());
  const matrices = await page.evaluate(() => window.fullcarState.results.matrices);
  const run = spawnSync(PYTHON, ["-c", `${text}\nimport json\nprint(json.dumps({k: globals()[k].tolist() for k in ["M", "C", "K", "Ky", "Cy"]}))`], { encoding: "utf8" });
  assert.equal(run.status, 0, run.stderr);
  const fromPython = JSON.parse(run.stdout);
  const plus0 = (rows) => rows.map((row) => row.map((v) => v + 0)); // −0 prints as 0
  for (const key of ["M", "C", "K", "Ky", "Cy"]) assert.deepEqual(fromPython[key], plus0(matrices[key]), `${key} pasted into NumPy is the page's ${key}`);
  await page.locator("#matrices .export-menu summary").click();
});

test("the Python script rebuilds the car and SciPy finds the frequencies the page shows", { skip: pythonSkip }, async () => {
  needPython();
  const script = await exported("frequencies", "python");
  assert.equal(script.name, "fullcar_frequencies.py");
  const file = path.join(fs.mkdtempSync(path.join(os.tmpdir(), "fullcar-py-")), script.name);
  fs.writeFileSync(file, script.bytes);
  const run = spawnSync(PYTHON, [file], { encoding: "utf8" });
  assert.equal(run.status, 0, run.stderr);
  const frequencies = run.stdout.split("\n").map(Number).filter((v) => v > 0);
  const page = (await session.page.evaluate(() => window.fullcarState.results.modes.map((m) => m.frequencyHz))).sort((a, b) => a - b);
  assert.equal(frequencies.length, page.length);
  frequencies.forEach((f, i) => assert.ok(Math.abs(f - page[i]) <= 1e-7 * page[i], `SciPy ${f} Hz, the page ${page[i]} Hz`));
  const shown = await session.page.$$eval("#frequencies td.ours", (cells) => cells.map((c) => Number(c.textContent)).sort((a, b) => a - b));
  frequencies.forEach((f, i) => assert.ok(Math.abs(f - shown[i]) <= 0.0005 + 1e-9, `the table's ${shown[i]} Hz`));
  assert.deepEqual([...session.record.consoleErrors, ...session.record.pageErrors, ...session.record.foreignRequests], []);
  fs.rmSync(path.dirname(file), { recursive: true, force: true });
});
