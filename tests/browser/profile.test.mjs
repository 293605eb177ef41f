// Real roads on the page: the profile panel rates the ready profile as the solver does in Node (class
// and IRI of each track), refuses a malformed file at its line and keeps the profile, takes a good
// file, and drives the car over it; the transient panel drives a profile; the ride panel's coherent
// tracks roll the car less than independent ones and more than the same road both sides. The panel
// alone passes axe-core, and its phone and laptop layouts are saved under tests/artifacts/.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import path from "node:path";
import { launch, serve, openPage, screenshot, root, seriousViolations } from "./harness.mjs";
import * as fc from "../../www/pkg/fullcar.js";

fc.initSync({ module: fs.readFileSync(path.join(root, "www", "pkg", "fullcar_bg.wasm")) });
const ready = JSON.parse(fs.readFileSync(path.join(root, "www", "data", "road-class-c.json"), "utf8"));
const readyProfile = {
  distance: ready.left.map((_, i) => i * ready.spacing),
  left: ready.left.map((z) => z / 1000),
  right: ready.right.map((z) => z / 1000),
};

let browser;
let server;
before(async () => {
  browser = await launch();
  server = await serve();
});
after(async () => {
  await browser?.close();
  await server?.close();
});

/** The ratings table's columns: { track: { roadClass, iri } }. */
async function shownRatings(page) {
  return page.$$eval("#profile table.profile-ratings td.profile-class", (cells) => Object.fromEntries(cells.map((cell) => [cell.dataset.track, {
    roadClass: cell.textContent,
    iri: Number(cell.closest("table").querySelector(`td.profile-iri[data-track="${cell.dataset.track}"]`).textContent),
  }])));
}

/** A CSV file for setInputFiles. */
const csvFile = (name, text) => ({ name, mimeType: "text/csv", buffer: Buffer.from(text) });

test("the profile panel rates the ready profile as the solver does, refuses a bad file at its line, takes a good one and drives the car", { timeout: 120000 }, async () => {
  const { page, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}?panel=profile`);
  await page.locator("#profile table.profile-ratings").waitFor({ timeout: 30000 });
  assert.match(await page.locator("#profile .profile-description").textContent(), /ready profile.*made by this project's road generator, not measured/s);

  // The class and IRI of each track, as roadAnalysis gives them for the same data in Node.
  const expected = fc.roadAnalysis(readyProfile);
  const shown = await shownRatings(page);
  for (const track of ["left", "right"]) {
    assert.equal(shown[track].roadClass, expected[track].roadClass, `${track} class`);
    assert.ok(Math.abs(shown[track].iri / expected[track].iri - 1) < 1e-3, `${track} IRI shown ${shown[track].iri}, solver ${expected[track].iri}`);
  }
  assert.match(await page.locator("#profile").textContent(), /golden quarter car over the profile at 80 km\/h/);

  // The drive over it reports the ride measures.
  await page.locator("#profile table.profile-drive").waitFor({ timeout: 30000 });
  const aw = Number((await page.locator("#profile .profile-aw").textContent()).replace(/ m\/s²$/, ""));
  assert.ok(aw > 0.05 && aw < 20, `a_w ${aw}`);
  await screenshot(page, "profile-panel-laptop", { fullPage: true });

  // A malformed file is refused at its line; the ready profile and its ratings stay.
  const before = await page.locator("#profile .profile-ratings").textContent();
  await page.locator("#profile input[type=file]").setInputFiles(csvFile("broken.csv", "distance_m,left_mm,right_mm\n0,1.0,2.0\n0.1,1.2,2.1\n0.2,1.x,2.2\n0.3,1.3,2.0\n"));
  await page.waitForFunction(() => document.querySelector("#profile .profile-error")?.textContent.includes("line"), null, { timeout: 10000 });
  const refusal = await page.locator("#profile .profile-error").textContent();
  assert.match(refusal, /“broken\.csv” was not used: line 4, column 2: "1\.x" is not a number\. The profile in use stays: the ready profile\./);
  assert.match(await page.locator("#profile .profile-description").textContent(), /^The ready profile/);
  await page.waitForTimeout(300);
  assert.equal(await page.locator("#profile .profile-ratings").textContent(), before, "the ratings stay");

  // A good file becomes the profile: it is rated and driven, and the ready one is a click away.
  const lines = ["distance_m,left_mm,right_mm"];
  for (let i = 0; i <= 3000; i += 1) lines.push(`${(i * 0.1).toFixed(1)},${(20 * Math.sin(i / 40)).toFixed(3)},${(20 * Math.sin(i / 40 + 0.5)).toFixed(3)}`);
  await page.locator("#profile input[type=file]").setInputFiles(csvFile("my-road.csv", lines.join("\n")));
  await page.waitForFunction(() => /my-road\.csv/.test(document.querySelector("#profile .profile-description")?.textContent), null, { timeout: 20000 });
  await page.waitForFunction((text) => document.querySelector("#profile .profile-ratings")?.textContent !== text, before, { timeout: 20000 });
  assert.equal(await page.locator("#profile .profile-error").textContent(), "");
  assert.match(await page.locator("#profile .profile-description").textContent(), /3\s?001 points over 300 m, both tracks/);
  await page.locator("#profile button", { hasText: "Use the ready profile" }).click();
  await page.waitForFunction(() => /^The ready profile/.test(document.querySelector("#profile .profile-description")?.textContent));

  // The speed and the tracks travel in the link, the data do not.
  await page.locator("#profile button", { hasText: "Left track under both sides" }).click();
  await page.waitForFunction(() => location.hash.includes("proftracks=left"));
  assert.doesNotMatch(await page.evaluate(() => location.hash), /distance|left=/);

  assert.deepEqual([...record.consoleErrors, ...record.pageErrors, ...record.failedRequests], [], "no console error, page error or failed request");
  assert.deepEqual(record.foreignRequests, [], "no request leaves the origin");
});

test("the profile panel alone on a phone: no serious or critical axe violation", { timeout: 120000 }, async () => {
  const context = await browser.newContext({ viewport: { width: 390, height: 844 }, bypassCSP: true });
  const page = await context.newPage();
  await page.goto(`${server.url}?panel=profile`);
  await page.locator("#profile table.profile-drive").waitFor({ timeout: 30000 });
  await page.waitForFunction(() => document.querySelector('.figure-host[data-figure="profile"]')?.dataset.car);
  await page.waitForTimeout(500);
  await screenshot(page, "profile-panel-phone", { fullPage: true });
  const overflow = await page.evaluate(() => document.documentElement.scrollWidth - document.documentElement.clientWidth);
  assert.ok(overflow <= 1, `the page scrolls sideways by ${overflow} px`);
  const serious = await seriousViolations(page);
  assert.deepEqual(serious, [], serious.join("\n"));
  await context.close();
});

test("the transient panel drives the ready profile as a composed input and reports its ride measures", { timeout: 120000 }, async () => {
  const { page, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}?panel=transient#case=custom&input=profile&profile=54`);
  await page.waitForFunction(() => window.fullcarState?.results.transient?.road && window.fullcarState.views.transient?.profile, null, { timeout: 30000 });
  await page.waitForFunction(() => /\d m\/s²/.test(document.querySelector("#transient table.ride-table td")?.textContent ?? ""), null, { timeout: 30000 });
  const view = await page.evaluate(() => { const v = window.fullcarState.views.transient; return { duration: v.duration, timeStep: v.timeStep, method: v.method }; });
  const car = new fc.Car(fc.defaultParameters());
  const expected = car.transientResponse({ ...view, outputs: [], road: { kind: "profile", ...readyProfile, speed: 54 / 3.6 } }).ride.weightedRms;
  car.free();
  const shown = Number((await page.locator("#transient table.ride-table td").first().textContent()).replace(/ m\/s²$/, ""));
  assert.ok(Math.abs(shown / expected - 1) < 5e-3, `a_w shown ${shown}, solver ${expected}`);
  assert.match(await page.locator("#transient .profile-description").textContent(), /^The ready profile/);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors, ...record.failedRequests], []);
  assert.deepEqual(record.foreignRequests, []);
});

test("the ride panel's coherent tracks roll the car between independent tracks and the same road both sides", { timeout: 120000 }, async () => {
  const { page, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}?panel=ride#ridetracks=coherent`);
  const roll = fc.modelInfo().dofs.find((d) => d.name === "gamma");
  const readRoll = async () => {
    const row = page.locator("#ride table.ride-rms tbody tr", { hasText: `${roll.description} ${roll.plain}` });
    return Number((await row.locator(".ride-value").textContent()).replace(/ mrad$/, ""));
  };
  await page.locator("#ride table.ride-rms").waitFor({ timeout: 30000 });
  const button = (label) => page.locator("#ride .segmented button", { hasText: label });
  assert.equal(await button("Coherent tracks").getAttribute("aria-pressed"), "true");
  assert.match(await page.locator("#ride .ride-tracks-note").textContent(), /roll input falls as the coherence rises/);
  const coherent = await readRoll();
  const waitForCaption = (previous) => page.waitForFunction((text) => document.querySelector("#ride table.ride-rms")?.textContent !== text, previous);
  let table = await page.locator("#ride table.ride-rms").textContent();
  await button("Independent tracks").click();
  await waitForCaption(table);
  const independent = await readRoll();
  table = await page.locator("#ride table.ride-rms").textContent();
  await button("Same road both sides").click();
  await waitForCaption(table);
  const identical = await readRoll();
  assert.ok(identical < coherent && coherent < independent, `roll RMS: identical ${identical}, coherent ${coherent}, independent ${independent} mrad`);
  // The page's number is the solver's.
  const solver = fc.rideSpectrum(fc.defaultParameters(), { roadClass: "C", speedMps: 20, tracks: "coherent" }).rms.gamma * 1000;
  assert.ok(Math.abs(coherent / solver - 1) < 5e-3, `coherent roll ${coherent}, solver ${solver} mrad`);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors, ...record.failedRequests], []);
  assert.deepEqual(record.foreignRequests, []);
});
