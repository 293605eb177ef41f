// The model's extensions set in a link: each changes the natural frequencies, the matrices' blocks
// or size, the derivation's text and the mode animation, against the paper's car opened the same
// way, with no console error. What each should change is the model's physics: an anti-roll bar
// stiffens only the roll modes and keeps the two groups; a body offset e couples them into one set.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { launch, serve, openPage, root } from "./harness.mjs";

/** The independent reference's natural frequencies of a case (tests/reference/fullcar_extended.py). */
function referenceFrequencies(name) {
  const line = fs.readFileSync(`${root}/tests/reference/fullcar_extended.txt`, "utf8").split("\n").find((l) => l.startsWith(`frequencies ${name} `));
  return line.split(" ").slice(2).map(Number);
}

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

/** Open one panel for a link, wait until it shows `ready`, and read it with `read`. */
async function panel(name, hash, ready, read) {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  try {
    await page.goto(`${server.url}?panel=${name}${hash}`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
    await page.waitForFunction(ready, null, { timeout: 20000 });
    const value = await page.evaluate(read);
    assert.deepEqual(record.consoleErrors, [], `${name}${hash}: no console error`);
    assert.deepEqual(record.pageErrors, [], `${name}${hash}: no page error`);
    return value;
  } finally {
    await context.close();
  }
}

const frequencies = (hash, count = 7) => panel("frequencies", hash, new Function(`return document.querySelectorAll("#frequencies td.ours").length >= ${count}`),
  () => [...document.querySelectorAll("#frequencies tr[data-group]")].map((row) => ({ group: Number(row.dataset.group), hz: Number(row.querySelector("td.ours").dataset.hz), label: row.querySelector(".mode-label").textContent })));
const matrices = (hash) => panel("matrices", hash, () => document.querySelectorAll("#matrices td[data-i]").length > 0 && document.querySelector("#matrices .fig-matrix-legend"),
  () => ({
    rows: Math.max(...[...document.querySelectorAll("#matrices td[data-i]")].map((c) => Number(c.dataset.i))) + 1,
    note: document.querySelector("#matrices .fig-note, #matrices .fig-warning")?.textContent ?? "",
    legend: document.querySelector("#matrices .fig-matrix-legend").textContent,
  }));
// The equations are typeset a slice per frame; each records its LaTeX as it is drawn. Wait for
// the potential energy, the last of the energies, to be on the page.
const derivation = (hash) => panel("derivation", hash,
  () => [...document.querySelectorAll("#derivation [data-latex]")].some((m) => m.dataset.latex.startsWith("V = ")),
  () => ({
    tex: [...document.querySelectorAll("#derivation [data-latex]")].map((m) => m.dataset.latex).join("\n"),
    text: document.querySelector("#derivation").textContent,
  }));
const modes = (hash, count = 7) => panel("modes", hash, new Function(`return document.querySelectorAll("#modes .fig-mode-button:not(.fig-forced-button)").length >= ${count}`),
  () => [...document.querySelectorAll("#modes .fig-mode-button:not(.fig-forced-button)")].map((b) => b.textContent));

let paper;
async function paperCar() {
  paper ??= { frequencies: await frequencies(""), matrices: await matrices(""), derivation: await derivation(""), modes: await modes("") };
  return paper;
}

test("#kr1=20000: the roll modes stiffen, bounce and pitch stay, the groups stay apart and the derivation gains the bar", async () => {
  const base = await paperCar();
  const bar = await frequencies("#kr1=20000");
  for (const group of [1, 2]) {
    const before = base.frequencies.filter((m) => m.group === group).map((m) => m.hz);
    const after = bar.filter((m) => m.group === group).map((m) => m.hz);
    assert.equal(after.length, before.length, `group ${group} keeps its modes`);
    if (group === 1) assert.deepEqual(after, before, "a bar between the rolls leaves bounce and pitch alone");
    else assert.ok(after.every((f, i) => f >= before[i]) && after.some((f, i) => f > before[i] * 1.01), `the roll modes stiffen: ${after} against ${before}`);
  }
  const m = await matrices("#kr1=20000");
  assert.equal(m.rows, 7);
  assert.match(m.note, /anti-roll bars/);
  assert.match(m.legend, /group 2: roll/);
  const d = await derivation("#kr1=20000");
  assert.ok(d.tex.includes("k_{r1}(\\gamma - \\gamma_1)"), "the potential energy has the bar's term");
  assert.ok(!base.derivation.tex.includes("k_{r1}"), "the paper's car has none");
  const labels = await modes("#kr1=20000");
  assert.equal(labels.length, 7);
  assert.notDeepEqual(labels, base.modes, "the mode buttons name the new roll frequencies");
});

test("#e=0.1: the groups couple into one block, the derivation says why and the modes mix bounce and roll", async () => {
  const base = await paperCar();
  const offset = await frequencies("#e=0.1");
  assert.equal(offset.length, 7);
  // Case (c) of the independent NumPy model, to 1e-9.
  const expected = referenceFrequencies("c");
  offset.map((m) => m.hz).sort((a, b) => a - b).forEach((f, i) => assert.ok(Math.abs(f - expected[i]) <= 1e-9 * expected[i], `${f} Hz against ${expected[i]} Hz`));
  assert.ok(offset.every((m) => m.group === 1), "one coupled set");
  assert.notDeepEqual(offset.map((m) => m.hz).sort(), base.frequencies.map((m) => m.hz).sort());
  const m = await matrices("#e=0.1");
  assert.equal(m.rows, 7);
  assert.match(m.note, /What breaks the symmetry: the body's mass centre G₃ lies e = 0\.1 m to the left/);
  assert.doesNotMatch(m.legend, /group 2/, "one block");
  assert.match(base.matrices.note, /Symmetry splits the equations/);
  const d = await derivation("#e=0.1");
  assert.ok(d.tex.includes("(B + e)\\gamma"), "the corners' roll arm is B + e");
  assert.match(d.text, /What breaks it here/);
  assert.match(d.text, /One coupled set instead of two groups/);
  const labels = await modes("#e=0.1");
  assert.equal(labels.length, 7);
  assert.ok(labels.every((l) => l.startsWith("1.")), `every mode is in the one set: ${labels}`);
  assert.notDeepEqual(labels, base.modes);
});

test("#ms=80&ks=40000&cs=800: an eighth coordinate, the seat, in the frequencies, an 8×8 matrix, the derivation and the modes", async () => {
  const hash = "#ms=80&ks=40000&cs=800";
  const seat = await frequencies(hash, 8);
  assert.equal(seat.length, 8);
  // The seat stands 0.35 m left of G3 by default (bs), so it couples the groups: case (b) of the
  // independent NumPy model, to 1e-9.
  const expected = referenceFrequencies("b");
  seat.map((m) => m.hz).sort((a, b) => a - b).forEach((f, i) => assert.ok(Math.abs(f - expected[i]) <= 1e-9 * expected[i], `${f} Hz against ${expected[i]} Hz`));
  const m = await matrices(hash);
  assert.equal(m.rows, 8, "M, C, K are 8×8");
  assert.match(m.note, /the seat stands bs = 0\.35 m to the left of G₃/);
  const d = await derivation(hash);
  assert.ok(d.tex.includes("m_s\\dot{x_s}^2"), "the kinetic energy has the seat");
  assert.ok(d.tex.includes("k_s(x_s - x_3 - l_s\\lambda - b_s\\gamma)^2"), "the potential energy has the seat's spring");
  const labels = await modes(hash, 8);
  assert.equal(labels.length, 8);
  assert.ok(labels.some((l) => /seat bounce/.test(l)), `a mode is the seat's bounce: ${labels}`);
});

test("?preset=seat: the ride panel assesses comfort at the seat", async () => {
  const rows = await panel("ride", "#preset=seat", () => document.querySelector("#ride table.ride-rms"),
    () => [...document.querySelectorAll("#ride table.ride-rms th")].map((th) => th.textContent));
  assert.ok(rows.some((r) => /seat acceleration a_w/.test(r)), `the seat's weighted RMS is shown: ${rows}`);
  assert.ok(rows.some((r) => /seat bounce/.test(r)), "and its coordinate");
});

test("the whole page with every extension at once and then back to the paper's car: every panel mounts, computes and follows, with no error", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  const warnings = [];
  page.on("console", (message) => { if (message.type() === "warning") warnings.push(message.text()); });
  try {
    await page.goto(`${server.url}#kr1=20000&kr2=10000&e=0.1&ms=80&ks=40000&cs=800`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
    // Scroll through the page so that every panel mounts and computes.
    const height = await page.evaluate(() => document.body.scrollHeight);
    for (let y = 0; y <= height; y += 700) {
      await page.evaluate((top) => window.scrollTo(0, top), y);
      await page.waitForTimeout(150);
    }
    await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 8, null, { timeout: 20000 });
    const structure = await page.evaluate(() => window.fullcarState.model.structure);
    assert.equal(structure.dofs.length, 8);
    assert.equal(structure.groups.length, 1, "one coupled set");
    await page.waitForTimeout(1500);
    const refusals = await page.$$eval(".figure-error, .fig-error", (nodes) => nodes.map((n) => n.textContent.trim()).filter(Boolean));
    assert.deepEqual(refusals, [], "no panel's computation was refused");
    // Back to the paper's car: seven coordinates, two groups, everywhere.
    await page.evaluate(() => { location.hash = ""; });
    // Every mounted panel recomputes for the new car first: a long wait on a loaded machine.
    await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 7, null, { timeout: 60000 });
    assert.equal(await page.evaluate(() => window.fullcarState.model.groups.length), 2);
    assert.deepEqual(await page.$$eval(".figure-unavailable", (nodes) => nodes.map((n) => n.textContent)), [], "every figure is available");
    assert.deepEqual(warnings.filter((w) => /failed/.test(w)), [], "no figure failed to mount or follow");
    assert.deepEqual(record.consoleErrors, [], "no console error");
    assert.deepEqual(record.pageErrors, [], "no page error");
  } finally {
    await context.close();
  }
});
