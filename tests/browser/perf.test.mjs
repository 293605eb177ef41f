// Benchmark, not a pass/fail criterion: drag a parameter slider through 100 input events, one per
// animation frame, and report the 95th percentile of the page's own recompute+redraw measure
// ("fullcar-recompute", from performance marks in app.js).
import { test, before, after } from "node:test";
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

function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.ceil((p / 100) * sorted.length) - 1)];
}

for (const [label, scrollTo] of [["top of the page", null], ["frequency response in view", "#frf"], ["transient response in view", "#transient"], ["mode shapes in view", "#modes"], ["road speed view in view", "#road"]]) {
  test(`recompute+redraw per slider input (${label})`, async (t) => {
    const { page, context } = await openPage(browser);
    await page.goto(server.url);
    await waitForFrequencies(page);
    if (scrollTo) {
      await page.locator(scrollTo).scrollIntoViewIfNeeded();
      await page.waitForTimeout(1000);
    }
    const durations = await page.evaluate(async () => {
      const slider = document.querySelector('#parameters input[type="range"][data-parameter="k2"]');
      const frame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));
      performance.clearMeasures("fullcar-recompute");
      for (let i = 0; i < 100; i += 1) {
        slider.value = String(300 + (i % 50) * 4);
        slider.dispatchEvent(new Event("input", { bubbles: true }));
        await frame();
        await frame();
      }
      return performance.getEntriesByName("fullcar-recompute").map((entry) => entry.duration);
    });
    const timings = await page.evaluate(() => JSON.stringify(window.fullcarTimings));
    const p95 = percentile(durations, 95);
    const median = percentile(durations, 50);
    const message = `recompute+redraw (${label}): p95 ${p95.toFixed(2)} ms (target ≤ 16 ms: ${p95 <= 16 ? "met" : "NOT met"}), median ${median.toFixed(2)} ms over ${durations.length} frames; last frame's parts (ms): ${timings}`;
    console.log(message);
    t.diagnostic(message);
    await context.close();
  });
}

test("first view: bytes transferred and time until the frequencies show (reported)", async (t) => {
  const samples = [];
  for (let run = 0; run < 5; run += 1) {
    const { page, context } = await openPage(browser);
    await page.goto(server.url);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true");
    samples.push(await page.evaluate(() => {
      const navigation = performance.getEntriesByType("navigation")[0];
      const entries = [navigation, ...performance.getEntriesByType("resource").filter((e) => !/\.woff2$/.test(e.name))];
      const sum = (key) => entries.reduce((s, e) => s + e[key], 0);
      const first = performance.getEntriesByName("fullcar-drawn-frequencies")[0];
      // decodedBodySize: the bytes as the files hold them; encodedBodySize: as sent (gzip).
      return { kib: sum("decodedBodySize") / 1024, sentKib: sum("encodedBodySize") / 1024, ms: first ? first.startTime : NaN };
    }));
    await context.close();
  }
  const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
  const [kib, sentKib, ms] = ["kib", "sentKib", "ms"].map((key) => median(samples.map((s) => s[key])));
  const line = `first view: ${kib.toFixed(0)} KiB uncompressed without fonts (target ≤ 500), ${sentKib.toFixed(0)} KiB as sent (gzip), frequencies drawn ${ms.toFixed(0)} ms after navigation (target ≤ 300), median of ${samples.length}`;
  t.diagnostic(line);
  console.log(line);
});
