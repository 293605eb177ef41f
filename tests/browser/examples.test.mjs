// The standalone example pages (www/examples/<id>.html, one per figure, all run by
// www/examples/harness.js through the page's own scheduler): each mounts its figure with no console
// error and no failed request, redraws after a parameter change, and survives destroy() + mount().
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, screenshot } from "./harness.mjs";
import { FIGURES as PAGE_FIGURES } from "../../www/figures/index.js";

// The page's own list of figures: every one has its example page.
const FIGURES = Object.keys(PAGE_FIGURES);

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

for (const id of FIGURES) {
  test(`examples/${id}.html mounts its figure with no console error`, async () => {
    const origin = new URL(server.url).origin;
    const { page, context, record } = await openPage(browser, { allowedOrigin: origin });
    await page.goto(`${server.url}examples/${id}.html`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
    // The figure module is the one named by the page, and it drew the car the scheduler holds.
    assert.equal(await page.evaluate(() => window.fullcarExample.module.id), id, "the module's id is the page's figure");
    await page.waitForFunction(() => document.querySelector("#figure").dataset.car === String(window.fullcarExample.scheduler.carVersion()));
    const content = await page.locator("#figure").evaluate((host) => host.textContent.trim().length);
    assert.ok(content > 20, `the figure shows something (${content} characters)`);
    assert.equal(await page.locator("#status").textContent(), "", "the harness reports no error");
    // A parameter change through a slider rebuilds the car and the figure draws it.
    const before = await page.evaluate(() => window.fullcarExample.scheduler.carVersion());
    await page.locator('#controls input[type="range"]').first().evaluate((input) => {
      input.value = String(Number(input.value) * 1.2);
      input.dispatchEvent(new Event("input", { bubbles: true }));
    });
    await page.waitForFunction((v) => Number(document.querySelector("#figure").dataset.car) > v, before);
    // destroy() then mount() again: one figure, still drawn.
    const children = await page.locator("#figure > *").count();
    await page.getByRole("button", { name: "Remount" }).click();
    await page.waitForFunction(() => document.querySelector("#figure").textContent.trim().length > 20);
    assert.equal(await page.locator("#figure > *").count(), children, "the remounted figure replaces the old one");
    await page.waitForTimeout(300);
    await screenshot(page, `example-${id}`);
    assert.deepEqual(record.pageErrors, [], "no uncaught exceptions");
    assert.deepEqual(record.consoleErrors, [], "no console errors");
    assert.deepEqual(record.failedRequests, [], "no failed requests");
    assert.deepEqual(record.foreignRequests, [], `no request leaves ${origin}`);
    await context.close();
  });
}
