// One name for one mode everywhere: the frequency table, the mode view's buttons and the matrix
// iteration panel show the same label ("1.2 body pitch") for the same mode id, as the solver gives it.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies } from "./harness.mjs";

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

test("the frequencies, modes and iteration panels show the same label for each mode", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(server.url);
  await waitForFrequencies(page);
  for (const id of ["modes", "iteration"]) await page.locator(`#${id}`).scrollIntoViewIfNeeded();
  await page.waitForFunction(() => document.querySelectorAll("#modes .fig-mode-button:not(.fig-forced-button) .fig-mode-name").length === 7
    && document.querySelectorAll("#iteration tbody tr").length === 7, null, { timeout: 20000 });
  const labels = await page.evaluate(() => {
    const text = (node) => node.textContent.replace(/\s+/g, " ").trim();
    const table = Object.fromEntries([...document.querySelectorAll("#frequencies tr[data-mode]")].map((row) => [row.dataset.mode, text(row.querySelector(".mode-label"))]));
    const buttons = Object.fromEntries([...document.querySelectorAll("#modes .fig-mode-button")].filter((b) => b.querySelector(".fig-mode-name"))
      .map((b) => [text(b.querySelector(".fig-mode-number")), `${text(b.querySelector(".fig-mode-number"))} ${text(b.querySelector(".fig-mode-name"))}`]));
    const iteration = Object.fromEntries([...document.querySelectorAll("#iteration tbody tr")].map((row) => {
      const label = text(row.cells[1]);
      return [label.split(" ")[0], label];
    }));
    return { table, buttons, iteration };
  });
  const ids = Object.keys(labels.table).sort();
  assert.deepEqual(ids, ["1.1", "1.2", "1.3", "1.4", "2.1", "2.2", "2.3"], "the table numbers the modes by group and rank");
  for (const id of ids) {
    assert.match(labels.table[id], new RegExp(`^${id.replace(".", "\\.")} \\S`), `the table names mode ${id}`);
    assert.equal(labels.buttons[id], labels.table[id], `the mode view labels mode ${id} as the table does`);
    assert.equal(labels.iteration[id], labels.table[id], `the iteration panel labels mode ${id} as the table does`);
  }
  // The paper's pitch mode is 1.2 (3.869 Hz in its table): the label says what moves.
  assert.match(labels.table["1.2"], /pitch/);
  assert.deepEqual(record.pageErrors, []);
  assert.deepEqual(record.consoleErrors, []);
  await context.close();
});
