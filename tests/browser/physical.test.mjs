// A value the solver accepts but no road car has (k2 = 5e6 N/m, beyond modelInfo's physical range)
// is applied and said beside the field, not refused; back inside the range the remark goes.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies, parameterInput } from "./harness.mjs";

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

test("a parameter beyond road cars is applied and named as such at its field", async () => {
  const { page, record } = await openPage(browser);
  await page.goto(`${server.url}#k2=5000000`);
  await waitForFrequencies(page);
  const range = await page.evaluate(async () => (await import("./pkg/fullcar_first.js")).modelInfo().parameters.find((p) => p.name === "k2").physicalRange);
  const warning = page.locator('#parameters .param-row[data-parameter="k2"] .field-warning');
  const text = await warning.textContent();
  assert.match(text, /Beyond road cars/);
  assert.ok(text.includes("300") && range[1] === 300000, `the range shown is modelInfo's: ${text}`);
  assert.equal(await page.locator('#parameters .param-row[data-parameter="k2"] .field-error').textContent(), "", "not an error");
  // The car in effect has the stiff spring: the body's bounce mode is far above the paper's 1.8 Hz.
  const first = Number(await page.locator("#frequencies tr[data-mode='1.1'] td.ours").textContent());
  assert.ok(first > 3, `mode 1.1 at ${first} Hz`);
  await parameterInput(page, "k2").fill("60000");
  await page.waitForFunction(() => document.querySelector('#parameters .param-row[data-parameter="k2"] .field-warning').textContent === "");
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
});
