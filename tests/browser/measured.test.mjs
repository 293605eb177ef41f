// The measured-ride panel: the sample record's ISO 2631-1 measures equal the solver's own for the
// same samples, read and evaluated in Node (the file parsed here, the wasm module instantiated
// here); a malformed file is refused at its line and column, and a record the solver refuses at its
// field, each leaving the record shown; the phone path, driven by synthetic devicemotion events of a
// tilted phone with a known vertical sine, gives that sine's weighted and unweighted RMS within 1 %;
// the section exports as SVG; axe finds nothing serious on the panel alone at phone width.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { launch, serve, openPage, screenshot, root, downloadedBytes, seriousViolations } from "./harness.mjs";
import * as fc from "../../www/pkg/fullcar.js";
import { parseRecordCsv } from "../../www/lib/record-csv.js";

fc.initSync({ module: fs.readFileSync(path.join(root, "www", "pkg", "fullcar_bg.wasm")) });

/** The sample record as this test reads it, and the solver's evaluation of it in Node. */
const sample = parseRecordCsv(fs.readFileSync(path.join(root, "www", "data", "sample-ride.csv"), "utf8"));
const sampleValues = sample.columns[0].values;
const expected = fc.evaluateVibration(sampleValues, { sampleRateHz: sample.sampleRateHz, weighting: "Wk" });
const expectedEstimate = fc.estimateRide(fc.defaultParameters(), sampleValues, { sampleRateHz: sample.sampleRateHz, speedMps: 20 });

let browser;
let server;
let session; // one laptop page for the panel's tests, in order
before(async () => {
  browser = await launch();
  server = await serve();
  session = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await session.page.goto(`${server.url}?panel=measured`);
});
after(async () => {
  await session?.context.close();
  await browser?.close();
  await server?.close();
});

/** The exact values behind the measures table's "This record" cells, by measure. */
async function shownMeasures(page) {
  return page.$$eval("#measured table.measured-measures tbody tr", (rows) => Object.fromEntries(rows.map((row) => {
    const cell = row.querySelectorAll("td")[0];
    return [row.dataset.measure, { value: cell.dataset.value === undefined ? null : Number(cell.dataset.value), text: cell.textContent }];
  })));
}

/** Wait until the panel shows a record whose first measure differs from `previous` (or any, without one). */
async function waitForMeasures(page, previous = null) {
  await page.waitForFunction((old) => {
    const cell = document.querySelector('#measured table.measured-measures tr[data-measure="rms"] td');
    return cell && cell.dataset.value !== undefined && cell.dataset.value !== old;
  }, previous === null ? null : String(previous), { timeout: 20000 });
}

const close = (a, b, tolerance) => Math.abs(a / b - 1) <= tolerance;

test("the sample record's measures are the solver's for the same samples, with the comfort band and the estimates", async () => {
  const { page, record } = session;
  await waitForMeasures(page);
  await page.waitForSelector("#measured table.measured-estimates", { timeout: 20000 });
  const shown = await shownMeasures(page);
  for (const [key, want] of [["rms", expected.rms], ["vdv", expected.vdv], ["mtvv", expected.mtvv], ["crest", expected.crestFactor], ["peak", expected.peak]]) {
    assert.ok(close(shown[key].value, want, 1e-12), `${key}: shown ${shown[key].value}, solver in Node ${want}`);
    assert.ok(close(Number(shown[key].text.replace(/[^0-9.]+.*$/, "")), want, 5e-3), `${key} as text: ${shown[key].text}`);
  }
  assert.equal(shown.comfort.text, expected.comfort, "the comfort band");
  const estimate = await page.$$eval("#measured table.measured-estimates tbody tr", (rows) => Object.fromEntries(rows.map((row) => [row.dataset.estimate, row.querySelector("td").dataset.value])));
  assert.ok(close(Number(estimate.frequency), expectedEstimate.bounce.frequencyHz, 1e-12), `bounce ${estimate.frequency} Hz`);
  assert.ok(close(Number(estimate.road), expectedEstimate.road.gd0, 1e-12), `Gd(n0) ${estimate.road}`);
  assert.match(await page.locator("#measured table.measured-estimates").textContent(), new RegExp(`ISO 8608 road class${expectedEstimate.road.roadClass}`));
  assert.match(await page.locator("#measured .measured-about").textContent(), /made by the model.*generated road, plus noise/);
  // The model's a_w stands beside the record's: the solver's rideSpectrum for class C at 72 km/h.
  const modelCell = await page.locator('#measured tr[data-measure="rms"] td').nth(1).getAttribute("data-value");
  const model = fc.rideSpectrum(fc.defaultParameters(), { roadClass: "C", speedMps: 20 });
  assert.ok(close(Number(modelCell), model.rms.weightedBodyAcceleration, 1e-3), `the model's a_w ${modelCell}, rideSpectrum's ${model.rms.weightedBodyAcceleration}`);
  // The section's generic SVG export carries its plots and tables.
  const svg = await page.evaluate(async () => (await (await import("./lib/export.js")).figureSvg(document.getElementById("measured"))).text);
  for (const text of ["Running RMS against time", "one-third-octave band", "Weighted RMS acceleration", "Body bounce frequency"]) assert.ok(svg.includes(text), `the SVG holds “${text}”`);
  await page.waitForTimeout(300);
  await screenshot(page, "measured-laptop", { fullPage: true });
  // A link sets the view (speed, class, weighting), never the data: the sample is evaluated with Wd.
  await page.evaluate(() => { location.hash = "measkmh=90&measclass=D&measw=Wd"; });
  await waitForMeasures(page, shown.rms.value);
  const wd = fc.evaluateVibration(sampleValues, { sampleRateHz: sample.sampleRateHz, weighting: "Wd" });
  assert.ok(close((await shownMeasures(page)).rms.value, wd.rms, 1e-12), "the Wd evaluation of the same samples");
  assert.match(await page.locator("#measured table.measured-measures caption").textContent(), /Wd-weighted.*class D road at 90 km\/h/);
  await page.evaluate(() => { location.hash = "measkmh=72&measclass=C&measw=Wk"; });
  await waitForMeasures(page, wd.rms);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], "no console or page error");
  assert.deepEqual(record.foreignRequests, [], "no request leaves the origin");
});

test("a malformed file is refused at its line and column, a record the solver refuses at its field, and the sample stays", async () => {
  const { page } = session;
  const before = (await shownMeasures(page)).rms.value;
  const input = page.locator('#measured input[type="file"]');
  await input.setInputFiles({ name: "broken.csv", mimeType: "text/csv", buffer: Buffer.from("time_s,acceleration_m_s2\n0.00,0.1\n0.01,0.2\n0.02,abc\n0.03,0.4\n") });
  await page.waitForFunction(() => /broken\.csv/.test(document.querySelector("#measured .measured-drop .field-error")?.textContent ?? ""));
  const refusal = await page.locator("#measured .measured-drop .field-error").textContent();
  assert.match(refusal, /“broken\.csv” could not be read: line 4, column 2: "abc" is not a number\. The panel keeps the sample record\./);
  // Too short for the solver (0.5 s): read, then refused at the samples' line; the sample stays.
  const rows = Array.from({ length: 50 }, (_, k) => `${(k / 100).toFixed(2)},${Math.sin(k / 5).toFixed(4)}`);
  await input.setInputFiles({ name: "short.csv", mimeType: "text/csv", buffer: Buffer.from(`time_s,acceleration_m_s2\n${rows.join("\n")}\n`) });
  await page.waitForFunction(() => /short\.csv/.test(document.querySelector("#measured .measured-lines")?.textContent ?? ""));
  assert.match(await page.locator("#measured .measured-lines").textContent(), /Samples: 6000, 60 s\. The solver refused “short\.csv”: it has 50 samples \(0\.5 s\), and it needs a record of at least 1 s/);
  // A rate the solver does not take (10 Hz): refused at the rate's line.
  const slow = Array.from({ length: 40 }, (_, k) => `${(k / 10).toFixed(1)},${Math.sin(k).toFixed(4)}`);
  await input.setInputFiles({ name: "slow.csv", mimeType: "text/csv", buffer: Buffer.from(`time_s,acceleration_m_s2\n${slow.join("\n")}\n`) });
  await page.waitForFunction(() => /slow\.csv/.test(document.querySelector("#measured .measured-lines")?.textContent ?? ""));
  assert.match(await page.locator("#measured .measured-lines").textContent(), /Sample rate: 100 Hz\. The solver refused “slow\.csv”: its sample rate is 10 Hz, and it needs a sampling rate from 50 to 10000 Hz/);
  await page.waitForTimeout(200);
  assert.equal((await shownMeasures(page)).rms.value, before, "the sample's a_w is still shown");
  assert.match(await page.locator("#measured .measured-record").textContent(), /Showing the sample record/);
  assert.deepEqual([...session.record.consoleErrors, ...session.record.pageErrors], []);
});

test("a drive recorded from devicemotion events of a tilted phone gives the vertical sine's a_w and RMS within 1 %", async (t) => {
  const { page } = session;
  const [rate, seconds, amplitude, frequency] = [100, 20, 1, 1.5];
  assert.equal(await page.evaluate(() => window.isSecureContext), true, "the test page is a secure context");
  const before = (await shownMeasures(page)).rms.value;
  await page.getByRole("button", { name: "Record a drive" }).click();
  await page.evaluate(({ rate, seconds, amplitude, frequency }) => {
    // Tilted 35° from flat, turned 20°: gravity and the vertical sine along u, read as (g + a)·u.
    const [theta, phi] = [(35 * Math.PI) / 180, (20 * Math.PI) / 180];
    const u = [Math.sin(theta) * Math.cos(phi), Math.sin(theta) * Math.sin(phi), Math.cos(theta)];
    const start = performance.now();
    // What a browser without the sensor sends: one event whose readings are null, which is no reading.
    window.dispatchEvent(new DeviceMotionEvent("devicemotion", {}));
    for (let k = 0; k < rate * seconds; k += 1) {
      const up = 9.80665 + amplitude * Math.sin((2 * Math.PI * frequency * k) / rate);
      const event = new DeviceMotionEvent("devicemotion", { accelerationIncludingGravity: { x: up * u[0], y: up * u[1], z: up * u[2] }, interval: 1000 / rate });
      // A synthetic event carries the time it was made: give it the time a sensor would have read it.
      Object.defineProperty(event, "timeStamp", { value: start + (k * 1000) / rate });
      window.dispatchEvent(event);
    }
  }, { rate, seconds, amplitude, frequency });
  // The meter ticks on its own clock: wait for a tick after every reading went in ("0 readings" may
  // show first), and for exactly those: the null event is not counted.
  await page.waitForFunction((count) => (document.querySelector("#measured .measured-elapsed")?.textContent ?? "").includes(`${count} readings`), rate * seconds, { timeout: 10000 }).catch(async (e) => {
    throw new Error(`${e.message}: the panel counts ${await page.locator("#measured .measured-elapsed").textContent()} for ${rate * seconds} readings sent`);
  });
  const level = Number((await page.locator("#measured .measured-level").textContent()).replace(/[^0-9.]+.*$/, ""));
  assert.ok(level > 0.3 && level < 1, `the level meter reads ${level} m/s²`);
  await page.getByRole("button", { name: "Stop" }).click();
  await waitForMeasures(page, before);
  assert.match(await page.locator("#measured .measured-record").textContent(), /the phone's recording/);
  // The sine itself, evaluated by the solver in Node at the same rate and length.
  const sine = Float64Array.from({ length: rate * seconds }, (_, k) => amplitude * Math.sin((2 * Math.PI * frequency * k) / rate));
  const want = fc.evaluateVibration(sine, { sampleRateHz: rate, weighting: "Wk" }).rms;
  const weighted = (await shownMeasures(page)).rms.value;
  assert.ok(close(weighted, want, 0.01), `a_w ${weighted} m/s², the sine's ${want}`);
  // Unweighted, the RMS of a sine over whole periods: amplitude/√2.
  await page.locator("#measured select").nth(1).selectOption("none");
  await waitForMeasures(page, weighted);
  const unweighted = (await shownMeasures(page)).rms.value;
  assert.ok(close(unweighted, amplitude / Math.SQRT2, 0.01), `RMS ${unweighted} m/s², the sine's ${amplitude / Math.SQRT2}`);
  t.diagnostic(`recorded a_w ${weighted} (the sine's ${want}), RMS ${unweighted} (the sine's ${amplitude / Math.SQRT2}) m/s²`);
  await page.waitForFunction(() => /measw=none/.test(location.hash)); // the weighting is in the link
  // Save as CSV gives a file the record reader reads back: the same samples.
  const [download] = await Promise.all([page.waitForEvent("download"), page.getByRole("button", { name: "Save as CSV" }).click()]);
  const saved = parseRecordCsv((await downloadedBytes(download)).toString("utf8"));
  assert.equal(saved.columns[0].values.length, rate * seconds);
  assert.ok(Math.abs(saved.sampleRateHz - rate) < 1e-9, `saved at ${saved.sampleRateHz} Hz`);
  assert.deepEqual([...session.record.consoleErrors, ...session.record.pageErrors], []);
  assert.deepEqual(session.record.foreignRequests, [], "no request leaves the origin");
});

test("the panel alone at phone width: no serious or critical axe violation", async () => {
  // The page's CSP would refuse axe's script: this context bypasses it, as tests/browser/a11y.test.mjs does.
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, bypassCSP: true });
  const page = await context.newPage();
  await page.goto(`${server.url}?panel=measured`);
  await waitForMeasures(page);
  await page.waitForSelector("#measured table.measured-estimates", { timeout: 20000 });
  await page.waitForTimeout(500);
  const serious = await seriousViolations(page);
  assert.deepEqual(serious, [], serious.join("\n"));
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `nothing wider than the phone (${width} px)`);
  await screenshot(page, "measured-phone", { fullPage: true });
  await context.close();
});
