// The single-file build: dist/fullcar.html opened from file:// works with no request at all
// (beyond the file itself), computes the paper's frequencies and responds to a change.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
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
  for (const file of ["index.html", "app.js", "style.css", "favicon.svg", "pkg/fullcar.js", "pkg/fullcar_bg.wasm", "pkg/fullcar_text.js", "pkg/fullcar_text_bg.wasm", "vendor/uplot/uPlot.esm.js", "vendor/katex/katex.mjs"]) {
    assert.ok(fs.existsSync(path.join(root, "dist", "site", file)), `dist/site/${file}`);
  }
});
