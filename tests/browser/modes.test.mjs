// The mode view in the page: its buttons carry the solver's mode labels, the forced response is
// computed through the page's scheduler, and a link with an enormous car (B = 1e12 m, L1 = 1e7 m)
// animates as often as the paper's car: the per-frame work is bounded by the screen, not by the
// car's metres. The two cars' drawings are counted side by side over the same two seconds of
// requestAnimationFrame-driven drawing, so the comparison holds whatever the machine's load; it is
// a behaviour bound (a link must not freeze the page), not a benchmark.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, screenshot, parameterInput } from "./harness.mjs";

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

// Counts the drawings of each canvas: every view's drawing starts by clearing its whole canvas.
const COUNT_DRAWS = () => {
  const original = CanvasRenderingContext2D.prototype.clearRect;
  window.__draws = new Map();
  CanvasRenderingContext2D.prototype.clearRect = function clearRect(...args) {
    window.__draws.set(this.canvas, (window.__draws.get(this.canvas) ?? 0) + 1);
    return original.apply(this, args);
  };
};

async function openModes(hash, options = {}) {
  const opened = await openPage(browser, { allowedOrigin: new URL(server.url).origin, ...options });
  await opened.page.addInitScript(COUNT_DRAWS);
  await opened.page.goto(`${server.url}?panel=modes${hash}`);
  await opened.page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  await opened.page.locator("#modes .fig-mode-button").first().waitFor({ timeout: 20000 });
  return opened;
}

/** Drawings of the 3-D view over `ms` milliseconds, after the animation has started. */
async function drawsOver(page, ms) {
  const canvas = page.locator("#modes canvas.fig-canvas-main");
  await canvas.waitFor();
  await page.waitForTimeout(300);
  const count = () => canvas.evaluate((c) => window.__draws.get(c) ?? 0);
  const start = await count();
  await page.waitForTimeout(ms);
  return (await count()) - start;
}

function assertClean(record) {
  assert.deepEqual(record.consoleErrors, [], "no console error");
  assert.deepEqual(record.pageErrors, [], "no page error");
  assert.deepEqual(record.dialogs, [], "no dialog");
}

for (const [hash, what] of [["#B=1e12", "a track of 2·10¹² m"], ["#L1=1e7", "a wheelbase of 10⁷ m"]]) {
  test(`?panel=modes${hash} (${what}) animates as often as the paper's car`, async () => {
    // Both animate side by side over the same two seconds, so that both see the machine's load.
    const hostile = await openModes(hash);
    const paper = await openModes("");
    const [draws, paperDraws] = await Promise.all([drawsOver(hostile.page, 2000), drawsOver(paper.page, 2000)]);
    assert.ok(draws >= 10, `the 3-D view animates: ${draws} drawings in 2 s`);
    assert.ok(draws >= 0.7 * paperDraws, `${draws} drawings of the 3-D view in 2 s, against ${paperDraws} for the paper's car in the same 2 s`);
    await screenshot(hostile.page, `modes-${hash.slice(1).replace(/[^A-Za-z0-9]+/g, "-")}`);
    assertClean(hostile.record);
    assertClean(paper.record);
    await hostile.context.close();
    await paper.context.close();
  });
}

test("the mode buttons show the solver's labels, and the forced response comes from the scheduler", async () => {
  const { page, context, record } = await openModes("");
  const labels = await page.evaluate(async () => {
    const solver = await import("/pkg/fullcar.js");
    await solver.default();
    return solver.naturalModes(solver.defaultParameters()).map((m) => m.label);
  });
  assert.equal(labels.length, 7);
  const shown = await page.$$eval("#modes .fig-mode-button:not(.fig-forced-button)", (buttons) => buttons.map((b) =>
    `${b.querySelector(".fig-mode-number").textContent} ${b.querySelector(".fig-mode-name").textContent}`));
  assert.deepEqual(shown, labels, "one button per mode, labelled as the solver labels it");
  await page.locator("#modes .fig-mode-button").nth(1).click();
  assert.match(await page.locator("#modes .fig-info-title").textContent(), new RegExp(`^${labels[1].replace(/[.()]/g, "\\$&")}`));
  await page.locator("#modes .fig-forced-button").click();
  await page.waitForFunction(() => [...document.querySelectorAll("#modes .fig-shape-table tbody tr td:nth-child(3)")]
    .some((cell) => /mm|mrad/.test(cell.textContent)), null, { timeout: 10000 });
  assert.match(await page.locator("#modes .fig-info-title").textContent(), /Forced response at 1\.80 Hz/);
  await screenshot(page, "modes-forced");
  assertClean(record);
  await context.close();
});

test("the mode view on a phone: no horizontal overflow", async () => {
  const { page, context, record } = await openModes("", { viewport: { width: 390, height: 844 } });
  await page.waitForTimeout(500);
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 390, `no horizontal overflow (${width}px)`);
  await screenshot(page, "modes-phone", { fullPage: true });
  assertClean(record);
  await context.close();
});

test("the mode shown stays the same mode when a parameter change reorders the modes", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}#modes`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  const buttons = page.locator("#modes .fig-mode-button:not(.fig-forced-button)");
  await buttons.first().waitFor();
  const ids = () => buttons.evaluateAll((list) => list.map((b) => b.querySelector(".fig-mode-number").textContent));
  const before = await ids();
  const pitch = before.indexOf("1.2");
  assert.ok(pitch > 0, `the paper's car has mode 1.2 (${before})`);
  await buttons.nth(pitch).click();
  // A body ten times lighter in roll: its roll mode (2.1, at 2.13 Hz) rises past the pitch mode (3.87 Hz).
  await parameterInput(page, "I3").fill("50");
  await page.locator("#modes canvas.fig-canvas-main").scrollIntoViewIfNeeded();
  await page.waitForFunction((old) => [...document.querySelectorAll("#modes .fig-mode-button:not(.fig-forced-button) .fig-mode-number")].map((n) => n.textContent).join() !== old, before.join(), { timeout: 10000 });
  const after = await ids();
  assert.ok(after.indexOf("1.2") !== pitch, `the buttons were reordered (${before} → ${after})`);
  const pressed = await page.locator("#modes .fig-mode-button[aria-pressed=true] .fig-mode-number").textContent();
  assert.equal(pressed, "1.2", "the same mode stays chosen");
  assert.match(await page.locator("#modes .fig-info-title").textContent(), /^1\.2 /);
  assertClean(record);
  await context.close();
});
