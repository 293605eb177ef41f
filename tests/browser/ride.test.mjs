// The ride panels: the spectrum panel shows the solver's RMS and comfort band for the road in the
// link, its time-domain cross-check agrees with the spectrum, the road settings travel in the link,
// and the design map's best setting becomes the car when applied.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, screenshot } from "./harness.mjs";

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

test("the ride panel shows the spectral RMS of the road in the link and a time-domain run that agrees", async () => {
  const { page, record } = await openPage(browser);
  await page.goto(`${server.url}?panel=ride#rideclass=D&ridekmh=90`);
  const table = page.locator("#ride table.ride-rms");
  await table.waitFor();
  assert.match(await table.locator("caption").textContent(), /class D at 90 km\/h/);
  // The same number straight from the solver, in the page's own module.
  const expected = await page.evaluate(async () => {
    const fc = await import("./pkg/fullcar.js");
    return fc.rideSpectrum(fc.defaultParameters(), { roadClass: "D", speedMps: 25 }).rms.weightedBodyAcceleration;
  });
  const shown = Number((await table.locator("tbody tr").first().locator(".ride-value").textContent()).replace(/ m\/s²$/, ""));
  assert.ok(Math.abs(shown / expected - 1) < 5e-3, `a_w shown ${shown}, solver ${expected}`);
  // The cross-check runs once the input settles; each measure within five of its expected scatter.
  const check = page.locator("#ride table.ride-check");
  await check.waitFor({ timeout: 20000 });
  const rows = await check.locator("tbody tr").evaluateAll((trs) => trs.map((tr) => [...tr.querySelectorAll("td")].map((td) => td.textContent)));
  assert.ok(rows.length >= 6, `${rows.length} cross-check rows`);
  for (const [, , difference, scatter] of rows) {
    const d = Math.abs(Number(difference.replace("−", "-").replace(/[^0-9.+-]/g, "")));
    const s = Number(scatter.replace(/[^0-9.]/g, ""));
    assert.ok(d <= 5 * s + 1, `difference ${difference} against a scatter of ${scatter}`);
  }
  // A changed class goes into the link.
  await page.locator("#ride select").first().selectOption("B");
  await page.waitForFunction(() => location.hash.includes("rideclass=B"));
  await screenshot(page, "ride-panel", { fullPage: true });
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], "no console or page error");
});

test("the design map's best setting within the limits becomes the car", async () => {
  const { page, record } = await openPage(browser);
  await page.goto(`${server.url}?panel=design`);
  const apply = page.locator("#design button", { hasText: "Use the best setting" });
  await page.waitForFunction(() => /Best within the limits: k2 = /.test(document.querySelector("#design .design-best")?.textContent ?? ""), null, { timeout: 20000 });
  const best = await page.locator("#design .design-best").textContent();
  const [, k2, c2] = /k2 = ([0-9.e+]+), c2 = ([0-9.e+]+)/.exec(best.replace(/\u2009/g, ""));
  await apply.click();
  await page.waitForFunction(() => /k2=/.test(location.hash));
  const link = await page.evaluate(() => Object.fromEntries(new URLSearchParams(location.hash.slice(1))));
  assert.ok(Math.abs(Number(link.k2) / Number(k2) - 1) < 1e-3, `k2 ${link.k2} against ${k2}`);
  assert.ok(Math.abs(Number(link.c2) / Number(c2) - 1) < 1e-3, `c2 ${link.c2} against ${c2}`);
  await screenshot(page, "design-panel", { fullPage: true });
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], "no console or page error");
});

test("a section link (#ride) is a place on the page, not a setting the banner reports", async () => {
  const { page, record } = await openPage(browser);
  await page.goto(server.url);
  await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 7);
  await page.locator(".site-nav a[href='#ride']").click();
  await page.locator("#ride table.ride-rms").waitFor({ timeout: 20000 });
  await page.waitForTimeout(1500); // the figures' modules load, and the link's unclaimed keys are reported then
  assert.equal(await page.evaluate(() => location.hash), "#ride");
  const banner = await page.evaluate(() => { const b = document.getElementById("banner"); return b && !b.hidden ? b.textContent : ""; });
  assert.equal(banner, "", "no banner");
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
});
