// No figure shown is ever stale. After a parameter change while the mode view animates (every frame
// busy), the figures off screen catch up on their own, without being scrolled to, and a figure scrolled to
// right after a change shows the new car in the first frame it is painted.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies, parameterInput } from "./harness.mjs";
import { FIGURES } from "../../www/figures/index.js";

// Every panel that shows results: the page's figures but the car's own inputs and the builder.
const PANELS = Object.keys(FIGURES).filter((id) => id !== "parameters" && id !== "builder");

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

/** Open the page, mount every panel (scrolling past each), and leave the animated mode view on screen. */
async function openWithEveryPanel() {
  const opened = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  const { page } = opened;
  await page.goto(server.url);
  await waitForFrequencies(page);
  for (const id of PANELS) {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await page.locator(`#${id} .figure-host[data-car]`).waitFor({ timeout: 20000 });
  }
  await page.locator("#modes").scrollIntoViewIfNeeded();
  await page.waitForTimeout(500);
  assert.match(await page.locator("#modes .fig-play").textContent(), /Pause/, "the mode view is animating");
  return opened;
}

/** Which car each panel shows, read from its host. */
const shownCars = (page) => page.evaluate((panels) => Object.fromEntries(panels.map((id) => [id, Number(document.querySelector(`#${id} .figure-host`).dataset.car)])), PANELS);

test("off-screen figures catch up while the mode view animates", async () => {
  const { page, context, record } = await openWithEveryPanel();
  const firstHz = await page.locator("#frequencies td.ours").first().textContent();
  const before = await page.evaluate(() => window.fullcarState.carVersion());
  await parameterInput(page, "k2").fill("65000");
  await page.waitForFunction((v) => window.fullcarState.carVersion() > v, before);
  const car = await page.evaluate(() => window.fullcarState.carVersion());
  // The animation runs and the test scrolls nothing: every panel draws the new car on its own (how soon
  // depends on the machine's load; the wait ends when they all have, or after 30 s).
  await page.waitForFunction(([panels, version]) => panels.every((id) => Number(document.querySelector(`#${id} .figure-host`).dataset.car) === version), [PANELS, car], { timeout: 30000 }).catch(() => {});
  const shown = await shownCars(page);
  for (const id of PANELS) assert.equal(shown[id], car, `${id} shows the new car without being scrolled to`);
  assert.notEqual(await page.locator("#frequencies td.ours").first().textContent(), firstHz, "the frequency table (off screen) shows the stiffer spring");
  assert.match(await page.locator("#modes .fig-play").textContent(), /Pause/, "the animation kept running");
  assert.deepEqual(record.pageErrors, []);
  assert.deepEqual(record.consoleErrors, []);
  await context.close();
});

test("a panel scrolled to right after a change shows the new car in its first painted frame", async () => {
  const { page, context, record } = await openWithEveryPanel();
  for (const [k, id] of PANELS.filter((p) => p !== "modes").entries()) {
    await page.locator("#modes").scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
    // Change the car and jump to the panel in the same task; the first animation frame after the
    // jump runs before that frame is painted: the panel must already show the new car there.
    const result = await page.evaluate(async ([panel, value]) => {
      const input = document.querySelector('#parameters input[type="number"][data-parameter="k2"]');
      input.value = String(value);
      input.dispatchEvent(new Event("input", { bubbles: true }));
      await new Promise((resolve) => requestAnimationFrame(resolve)); // the change is applied in this frame
      const car = window.fullcarState.carVersion();
      document.getElementById(panel).scrollIntoView({ block: "start", behavior: "instant" }); // a jump, as a link or the find bar makes
      const shown = await new Promise((resolve) => requestAnimationFrame(() => resolve(Number(document.querySelector(`#${panel} .figure-host`).dataset.car))));
      return { car, shown };
    }, [id, 52000 + 1000 * k]);
    assert.equal(result.shown, result.car, `${id} shows the new car in the first frame after it is scrolled to`);
  }
  assert.deepEqual(record.pageErrors, []);
  assert.deepEqual(record.consoleErrors, []);
  await context.close();
});
