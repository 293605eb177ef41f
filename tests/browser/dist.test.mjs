// The single-file build: dist/fullcar.html opened from file:// works with no request at all
// (beyond the file itself), computes the paper's frequencies and responds to a change; a copy
// with one byte changed in a wasm block or in its script refuses to run and says why.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { spawnSync } from "node:child_process";
import { pathToFileURL } from "node:url";
import { root, launch, openPage, waitForFrequencies, shownFrequencies, screenshot, parameterInput } from "./harness.mjs";

const single = path.join(root, "dist", "fullcar.html");

/** Newest modification time of any file under a folder. */
function newest(folder) {
  let latest = 0;
  for (const entry of fs.readdirSync(folder, { withFileTypes: true })) {
    const full = path.join(folder, entry.name);
    latest = Math.max(latest, entry.isDirectory() ? newest(full) : fs.statSync(full).mtimeMs);
  }
  return latest;
}

let browser;
before(async () => {
  const stale = !fs.existsSync(single) || fs.statSync(single).mtimeMs < newest(path.join(root, "www"));
  if (stale) {
    const build = spawnSync(process.execPath, [path.join(root, "tools", "dist.mjs")], { cwd: root, encoding: "utf8" });
    assert.equal(build.status, 0, `tools/dist.mjs failed:\n${build.stdout}\n${build.stderr}`);
  }
  browser = await launch();
});
after(async () => {
  await browser?.close();
});

test("dist/fullcar.html works from file:// and makes no request", async () => {
  const url = pathToFileURL(single).href;
  const { page, context, record } = await openPage(browser);
  await page.goto(url);
  await waitForFrequencies(page);
  const shown = await shownFrequencies(page);
  assert.ok(Math.abs(shown.group1[0] - 1.795) / 1.795 < 0.002, `fundamental ${shown.group1[0]} Hz`);
  assert.ok(Math.abs(shown.group2[0] - 2.129) / 2.129 < 0.002, `first roll frequency ${shown.group2[0]} Hz`);
  const unavailable = await page.$$eval(".figure-unavailable", (nodes) => nodes.map((n) => n.textContent));
  assert.deepEqual(unavailable, [], "every figure was bundled");
  assert.equal(await page.locator("#single-file-guard").count(), 0, "the start-up message is gone once the script runs");

  await parameterInput(page, "k2").fill("60000");
  await page.waitForFunction((first) => Number(document.querySelector("#frequencies td.ours").textContent) !== first, shown.group1[0]);
  for (const id of ["modes", "frf", "transient"]) {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await page.waitForTimeout(500);
  }
  await screenshot(page, "dist-file");

  const requests = record.requests.filter((r) => r !== url && !r.startsWith("data:") && !r.startsWith("blob:"));
  assert.deepEqual(requests, [], "no request besides the file itself");
  assert.deepEqual(record.pageErrors, []);
  assert.deepEqual(record.consoleErrors, []);
  assert.deepEqual(record.failedRequests, []);
  await context.close();
});

test("dist/site is a copy of www for static hosting", () => {
  for (const file of ["index.html", "app.js", "style.css", "favicon.svg", "pkg/fullcar_first.js", "pkg/fullcar_first_bg.wasm", "pkg/fullcar.js", "pkg/fullcar_bg.wasm", "pkg/fullcar_text.js", "pkg/fullcar_text_bg.wasm", "vendor/uplot/uPlot.esm.js", "vendor/katex/katex.mjs"]) {
    assert.ok(fs.existsSync(path.join(root, "dist", "site", file)), `dist/site/${file}`);
  }
});

/** A copy of the single file with one byte changed at `index`, written to a temporary folder. */
function tampered(name, html, index) {
  const bytes = Buffer.from(html, "latin1");
  const before = bytes[index];
  // Another character of the same class, so the copy stays well-formed (base64 stays base64).
  bytes[index] = before === 0x41 ? 0x42 : before === 0x6e ? 0x6d : 0x41;
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), "fullcar-tampered-"));
  const file = path.join(folder, name);
  fs.writeFileSync(file, bytes);
  return { url: pathToFileURL(file).href, remove: () => fs.rmSync(folder, { recursive: true, force: true }) };
}

/** The middle character of a wasm block's base64 text. */
function wasmByte(html, id) {
  const open = `<script type="application/wasm;base64" id="${id}">`;
  const start = html.indexOf(open) + open.length;
  const end = html.indexOf("</script>", start);
  assert.ok(start >= open.length && end > start, `the single file has a block ${id}`);
  return Math.floor((start + end) / 2);
}

/** Whether the page started: the solver's state exists and the frequency table is filled. */
const started = (page) => page.evaluate(() => Boolean(window.fullcarState) || document.querySelectorAll("#frequencies td.ours").length > 0);

for (const [id, name, withoutSubtle] of [["fullcar-first-wasm", "the first-view module", false], ["fullcar-wasm", "the solver module", false], ["fullcar-text-wasm", "the text module", false], ["fullcar-wasm", "the solver module", true]]) {
  test(`a copy with one byte of ${id} changed refuses to run and names it${withoutSubtle ? " (no crypto.subtle: the script's own SHA-256)" : ""}`, async () => {
    const html = fs.readFileSync(single, "latin1");
    const copy = tampered("fullcar.html", html, wasmByte(html, id));
    const { page, context, record } = await openPage(browser);
    if (withoutSubtle) await page.addInitScript(() => Object.defineProperty(globalThis.crypto, "subtle", { value: undefined }));
    await page.goto(copy.url);
    const guard = page.locator("#single-file-guard");
    await page.waitForFunction(() => document.getElementById("single-file-guard")?.dataset.refused === "wasm");
    assert.ok(await guard.isVisible(), "the refusal is shown");
    const message = await guard.textContent();
    for (const part of ["changed", "refused", "nothing was run", name, id, "SHA-256"]) assert.ok(message.includes(part), `the message says "${part}": ${message}`);
    assert.equal(await started(page), false, "nothing was instantiated");
    assert.equal(await page.locator(`#${id}`).count(), 0, "the refused block is gone");
    assert.deepEqual(record.dialogs, []);
    assert.deepEqual(record.pageErrors, []);
    await screenshot(page, `dist-tampered-${id}${withoutSubtle ? "-js-sha256" : ""}`);
    await context.close();
    copy.remove();
  });
}

test("without crypto.subtle (a copy served over plain http) the script's own SHA-256 admits the unchanged file", async () => {
  const { page, context, record } = await openPage(browser);
  await page.addInitScript(() => Object.defineProperty(globalThis.crypto, "subtle", { value: undefined }));
  await page.goto(pathToFileURL(single).href);
  await waitForFrequencies(page);
  const shown = await shownFrequencies(page);
  assert.ok(Math.abs(shown.group1[0] - 1.795) / 1.795 < 0.002, `fundamental ${shown.group1[0]} Hz`);
  assert.equal(await page.evaluate(() => globalThis.crypto.subtle), undefined, "the page ran without crypto.subtle");
  assert.deepEqual(record.pageErrors, []);
  assert.deepEqual(record.dialogs, []);
  await context.close();
});

test("a copy with one byte of its script changed is refused by the CSP and says why", async () => {
  const html = fs.readFileSync(single, "latin1");
  const scriptStart = html.indexOf("<script type=\"module\">");
  const index = html.indexOf("nothing was run", scriptStart) + "nothing was ru".length;
  assert.ok(scriptStart > 0 && index > scriptStart, "the script holds the refusal text");
  const copy = tampered("fullcar.html", html, index);
  const { page, context, record } = await openPage(browser);
  await page.goto(copy.url);
  const guard = page.locator("#single-file-guard");
  await guard.waitFor({ state: "visible" });
  const message = await guard.textContent();
  for (const part of ["did not start", "did not run", "changed", "Content-Security-Policy", "Nothing was computed"]) assert.ok(message.includes(part), `the message says "${part}": ${message}`);
  assert.equal(await started(page), false, "nothing ran");
  assert.ok(record.consoleErrors.some((text) => /Content Security Policy/i.test(text)), `the browser refused the script by its CSP: ${record.consoleErrors.join(" | ")}`);
  assert.deepEqual(record.dialogs, []);
  await screenshot(page, "dist-tampered-script");
  await context.close();
  copy.remove();
});
