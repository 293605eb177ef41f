// Accessibility in Chromium with axe-core (the standard accessibility engine, from npm): each panel
// alone (?panel=) and an exercise on a phone (hint and worked solution open) must show no serious or
// critical violation of WCAG 2.x A/AA. The full page's audits (light, dark, phone) run on the one
// mount per device of full-page.test.mjs.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, seriousViolations } from "./harness.mjs";
import { FIGURES } from "../../www/figures/index.js";
import { READY_EXERCISES, exerciseLink } from "../../www/lib/exercise.js";

const FIGURE_NAMES = Object.keys(FIGURES);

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

/** Open `url` with axe injected (the page's CSP would refuse it: the context bypasses CSP). */
async function open(url, colorScheme, viewport = { width: 1400, height: 900 }) {
  const context = await browser.newContext({ viewport, colorScheme, bypassCSP: true });
  const page = await context.newPage();
  await page.goto(url);
  return { page, context };
}

const PHONE = { width: 390, height: 844 };

test("each panel alone (?panel=): no serious or critical axe violation", { timeout: 400000 }, async () => {
  // One context for the sweep, so the modules come from its cache after the first panel.
  const context = await browser.newContext({ viewport: { width: 1400, height: 900 }, colorScheme: "light", bypassCSP: true });
  const page = await context.newPage();
  const problems = [];
  for (const name of FIGURE_NAMES) {
    await page.goto(`${server.url}?panel=${name}`);
    await page.waitForFunction((n) => document.querySelector(`.figure-host[data-figure="${n}"]`)?.dataset.car, name, { timeout: 30000 });
    await page.waitForTimeout(800);
    problems.push(...(await seriousViolations(page)).map((line) => `${name}: ${line}`));
  }
  await context.close();
  assert.deepEqual(problems, [], problems.join("\n"));
});

test("an exercise on a phone with a hint and a worked solution open: no serious or critical axe violation", { timeout: 120000 }, async () => {
  const { page, context } = await open(exerciseLink(server.url, READY_EXERCISES[0]), "light", PHONE);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  await page.fill(".exercise-student input", "s1001");
  await page.click(".exercise-student button");
  await page.waitForSelector(".exercise-parameters");
  await page.click("#exercise-q1 .exercise-hint-button");
  await page.click("#exercise-q1 .exercise-solution-button");
  await page.waitForSelector("#exercise-q1 .exercise-solution:not([hidden])");
  await page.waitForTimeout(600);
  const violations = await seriousViolations(page);
  assert.deepEqual(violations, [], violations.join("\n"));
  await context.close();
});
