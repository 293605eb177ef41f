// The derivation in layers (www/figures/derivation.js): each step shows its title, first sentence
// and result equations, and its working on request. Checked in Chromium: the closed panel is a
// fraction of the open one on a laptop and a phone, Open all and Close all, a working opened by
// click and by keyboard and typeset, print and the printed handout showing every working, Copy
// LaTeX of a closed step giving all of it, and a jump to a step (the list of steps, an exercise's
// hint) opening it. The expected LaTeX comes from the solver's derivation(), not from the figure.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, screenshot } from "./harness.mjs";
import { READY_EXERCISES, exerciseLink } from "../../www/lib/exercise.js";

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

const LAPTOP = { width: 1400, height: 900 };
const PHONE = { width: 390, height: 844 };

/** Every equation of the derivation typeset (each records its LaTeX when it is drawn). */
const allTypeset = () => {
  const boxes = [...document.querySelectorAll("#derivation .fig-steps .fig-equation-math")];
  return boxes.length > 0 && boxes.every((box) => box.dataset.latex);
};

/** The derivation alone (?panel=derivation, or `query`), its steps built and every equation typeset. */
async function openDerivation({ viewport = LAPTOP, query = "?panel=derivation" } = {}) {
  const opened = await openPage(browser, { viewport, allowedOrigin: new URL(server.url).origin });
  await opened.page.goto(`${server.url}${query}`);
  await opened.page.waitForFunction(allTypeset, null, { timeout: 120000 });
  await opened.page.waitForTimeout(300);
  return opened;
}

const panelHeight = (page) => page.evaluate(() => Math.round(document.querySelector("#derivation").getBoundingClientRect().height));
const openStates = (page) => page.$$eval("#derivation .fig-step-working", (workings) => workings.map((w) => w.open));
const step = (page, id) => page.locator(`#derivation .fig-step[data-step="${id}"]`);

/** Whether everything in a step's working (its paragraphs and equations) can be seen. */
const workingShown = (page, id) => step(page, id).evaluate((section) => {
  const inside = [...section.querySelectorAll(".fig-step-working > p, .fig-step-working .fig-equation-math")];
  return inside.length > 0 && inside.every((node) => node.checkVisibility());
});

function assertClean(record) {
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors, ...record.failedRequests, ...record.foreignRequests], []);
}

for (const [device, viewport] of [["laptop", LAPTOP], ["phone", PHONE]]) {
  test(`on a ${device}: closed by default, each step shows its result, and closed is under 40 % of all open`, { timeout: 300000 }, async (t) => {
    const { page, context, record } = await openDerivation({ viewport });
    const states = await openStates(page);
    assert.equal(states.length, 9, "every step of the paper's car has a working");
    assert.ok(states.every((open) => !open), "closed by default");
    // Each step shows its title, a summary and a result, whatever is closed.
    const shown = await page.$$eval("#derivation .fig-step", (sections) => sections.map((s) => ({
      id: s.dataset.step,
      title: s.querySelector("h3").checkVisibility(),
      summary: s.querySelector(".fig-step-summary")?.checkVisibility() && s.querySelector(".fig-step-summary").textContent.trim().length > 20,
      results: [...s.querySelectorAll(".fig-step-result .fig-eq-derived .fig-equation")].filter((e) => e.checkVisibility()).map((e) => e.querySelector(".fig-equation-label")?.textContent ?? ""),
    })));
    for (const s of shown) {
      assert.ok(s.title && s.summary, `${s.id}: its title and summary show`);
      assert.ok(s.results.length >= 1, `${s.id}: a result equation shows`);
    }
    // Where the paper numbers a step's equations, the result is its first number (with its letters):
    // eq. (1) for Lagrange's equations, (8) the matrix form, (9a)–(9b) the groups, (20a)–(20b) free vibration.
    const byId = Object.fromEntries(shown.map((s) => [s.id, s.results]));
    assert.deepEqual(byId.lagrange, ["(1)"]);
    assert.deepEqual(byId["matrix-form"], ["(8)"]);
    assert.deepEqual(byId.groups, ["(9a)", "(9b)"]);
    assert.deepEqual(byId.eigenproblem, ["(20a)", "(20b)"]);
    const closed = await panelHeight(page);
    await screenshot(page.locator("#derivation"), `derivation-layers-${device}-closed`);

    await page.locator("#derivation .fig-open-all").click();
    assert.ok((await openStates(page)).every(Boolean), "Open all steps opens every working");
    await page.waitForFunction(allTypeset, null, { timeout: 60000 });
    await page.waitForTimeout(1500); // the long sums broken to the width
    const open = await panelHeight(page);
    for (const id of ["coordinates", "lagrange", "actuators"]) assert.ok(await workingShown(page, id), `${id}: its working shows`);

    await page.locator("#derivation .fig-close-all").click();
    assert.ok((await openStates(page)).every((state) => !state), "Close all steps closes every working");
    await page.waitForTimeout(300);
    const closedAgain = await panelHeight(page);
    t.diagnostic(`${device} ${viewport.width}×${viewport.height}: derivation panel ${closed} px closed, ${open} px with every step open (${((100 * closed) / open).toFixed(0)} %)`);
    assert.ok(closed < 0.4 * open, `closed ${closed} px against ${open} px open`);
    assert.ok(Math.abs(closedAgain - closed) <= 2, `closed again ${closedAgain} px, at first ${closed} px`);
    assertClean(record);
    await context.close();
  });
}

test("a step's working opens on a click and from the keyboard, is typeset, and a click in the step's text leaves it closed", { timeout: 240000 }, async () => {
  // Not waiting for the whole derivation: an opened step is typeset on its own, ahead of the rest.
  const { page, context, record } = await openPage(browser, { viewport: LAPTOP, allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}?panel=derivation`);
  await page.waitForSelector('#derivation .fig-step[data-step="lagrange"] .fig-step-working summary', { timeout: 60000 });

  const lagrange = step(page, "lagrange");
  await lagrange.locator(".fig-step-working > summary").click();
  assert.equal(await lagrange.locator(".fig-step-working").evaluate((d) => d.open), true, "a click opens it");
  await page.waitForFunction(() => [...document.querySelectorAll('#derivation [data-step="lagrange"] .fig-step-working .fig-equation-math')]
    .every((box) => box.dataset.latex && box.querySelector(".katex") && box.clientWidth > 0), null, { timeout: 20000 });
  assert.ok(await workingShown(page, "lagrange"), "its paragraphs and equations show");

  // The keyboard: the summary is in the Tab order; Enter opens the working and closes it again.
  const points = step(page, "points").locator(".fig-step-working > summary");
  await points.focus();
  await page.keyboard.press("Enter");
  assert.equal(await step(page, "points").locator(".fig-step-working").evaluate((d) => d.open), true, "Enter opens it");
  await page.keyboard.press("Space");
  assert.equal(await step(page, "points").locator(".fig-step-working").evaluate((d) => d.open), false, "Space closes it");

  // A Tab stop moved into a working (arrow keys) comes back to the step's first Copy button when the working closes.
  const energies = step(page, "energies");
  await energies.locator(".fig-step-working > summary").click();
  await energies.locator(".fig-copy-step").focus();
  for (let k = 0; k < 3; k += 1) await page.keyboard.press("ArrowDown");
  assert.equal(await page.evaluate(() => Boolean(document.activeElement.closest(".fig-step-working"))), true, "the arrows reach the working's Copy buttons");
  await energies.locator(".fig-step-working > summary").click();
  assert.equal(await energies.locator(".fig-copy-step").getAttribute("tabindex"), "0", "the step's Tab stop is back on a button that shows");

  // Clicking the text of a step focuses the step; that alone does not open its working.
  await step(page, "groups").locator(".fig-step-summary").click();
  assert.equal(await step(page, "groups").locator(".fig-step-working").evaluate((d) => d.open), false);
  // The list of steps jumps to a step and opens it.
  await page.locator("#derivation .fig-contents a", { hasText: "Matrix form" }).click();
  await page.waitForFunction(() => document.querySelector('#derivation [data-step="matrix-form"] .fig-step-working').open, null, { timeout: 5000 });
  assert.equal(await page.evaluate(() => document.activeElement.dataset.step), "matrix-form");
  assertClean(record);
  await context.close();
});

test("print shows every step's working, typeset, and hides the controls; the printed handout opens them all", { timeout: 240000 }, async () => {
  const { page, context, record } = await openPage(browser, { viewport: LAPTOP, allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}?panel=derivation`);
  await page.waitForSelector("#derivation .fig-step-working", { timeout: 60000 });
  const ids = await page.$$eval("#derivation .fig-step[data-step]", (sections) => sections.map((s) => s.dataset.step));
  await page.emulateMedia({ media: "print" });
  // Nothing prints blank: printing typesets whatever still waits.
  await page.waitForFunction(allTypeset, null, { timeout: 10000 });
  for (const id of ids) assert.ok(await workingShown(page, id), `${id}: its working prints`);
  const hidden = await page.$$eval("#derivation .fig-working > summary, #derivation .fig-layer-buttons", (nodes) => nodes.filter((n) => n.checkVisibility()).length);
  assert.equal(hidden, 0, "the summaries and Open/Close all are not printed");
  assert.ok(await page.locator("#derivation .fig-errata-list").evaluate((list) => list.checkVisibility()), "the errata print too");
  await page.emulateMedia({ media: "screen" });
  assert.equal(await workingShown(page, "lagrange"), false, "on screen the working is closed again");
  await context.close();

  // ?panel=derivation&print: the handout on screen shows the full text.
  const handout = await openDerivation({ query: "?panel=derivation&print" });
  assert.ok((await openStates(handout.page)).every(Boolean), "every working is open in the handout");
  assert.equal(await handout.page.locator("#derivation .fig-errata-working").evaluate((d) => d.open), true);
  for (const id of ids) assert.ok(await workingShown(handout.page, id), `${id}: the handout shows its working`);
  assertClean(record);
  assertClean(handout.record);
  await handout.context.close();
});

test("Copy LaTeX of a closed step copies every equation of the step; an equation's copies its own", { timeout: 240000 }, async () => {
  const { page, context, record } = await openDerivation();
  await context.grantPermissions(["clipboard-read", "clipboard-write"], { origin: new URL(server.url).origin });
  const lagrange = step(page, "lagrange");
  assert.equal(await lagrange.locator(".fig-step-working").evaluate((d) => d.open), false, "the step is closed");
  await lagrange.locator(".fig-copy-step").click();
  await page.waitForFunction(() => document.querySelector('#derivation [data-step="lagrange"] .fig-copy-step').textContent === "Copied", null, { timeout: 5000 });
  const copied = await page.evaluate(() => navigator.clipboard.readText());
  // The solver's own step: each of its equations, eqs. (1)–(7) with their numbers as tags.
  const expected = await page.evaluate(() => window.fullcarState.results.derivation.steps.find((s) => s.id === "lagrange"));
  assert.equal(expected.equations.length, 15);
  for (const equation of expected.equations) assert.ok(copied.includes(equation.latex), `the copy holds ${equation.id}`);
  for (let n = 1; n <= 7; n += 1) assert.ok(copied.includes(`\\tag{${n}}`), `eq. (${n}) is tagged`);
  assert.equal(copied.split("\\[").length - 1, expected.equations.length, "one display per equation");
  assert.ok(copied.startsWith(`% Step 5: ${expected.title}`), copied.slice(0, 80));

  // The result equation's own button copies eq. (1) alone.
  await lagrange.locator(".fig-step-result .fig-eq-derived .fig-copy").click();
  await page.waitForTimeout(200);
  assert.equal(await page.evaluate(() => navigator.clipboard.readText()), expected.equations.find((e) => e.label === "(1)").latex);
  assertClean(record);
  await context.close();
});

test("an exercise's hint that opens the derivation at its step opens that step's working", { timeout: 240000 }, async () => {
  const { page, context, record } = await openPage(browser, { viewport: LAPTOP, allowedOrigin: new URL(server.url).origin });
  await page.goto(exerciseLink(server.url, READY_EXERCISES[0]));
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  await page.fill(".exercise-student input", "s1001");
  await page.click(".exercise-student button");
  await page.waitForSelector(".exercise-parameters");
  const q1 = page.locator("#exercise-q1");
  await q1.locator(".exercise-hint-button").click();
  await q1.locator(".exercise-hint .link-button").click();
  // A frequency's hint is the eigenproblem's step (www/lib/exercise.js).
  await page.waitForFunction(() => document.querySelector('#derivation [data-step="eigenproblem"] .fig-step-working')?.open, null, { timeout: 30000 });
  await page.waitForFunction(() => [...document.querySelectorAll('#derivation [data-step="eigenproblem"] .fig-equation-math')].every((box) => box.dataset.latex), null, { timeout: 20000 });
  assert.ok(await workingShown(page, "eigenproblem"), "its working shows");
  const others = await page.$$eval('#derivation .fig-step:not([data-step="eigenproblem"]) .fig-step-working', (workings) => workings.filter((w) => w.open).length);
  assert.equal(others, 0, "only that step opened");
  assertClean(record);
  await context.close();
});
