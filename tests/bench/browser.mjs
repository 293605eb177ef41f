// Browser benchmark (make bench), not a pass/fail criterion: drag a parameter slider through 100
// input events, one per animation frame, and report the 95th percentile of the page's own
// recompute+redraw measure ("fullcar-recompute", from performance marks in lib/scheduler.js) and
// the calls across the wasm boundary per slider tick (every export and every Car method, counted
// by a wrapper around the solver's glue module); then the first view's bytes and time.
import { launch, serve, openPage, waitForFrequencies } from "../browser/harness.mjs";

const VIEWS = [["top of the page", null], ["frequency response in view", "#frf"], ["transient response in view", "#transient"], ["mode shapes in view", "#modes"], ["road speed view in view", "#road"]];
const TICKS = 100;

/** The solver's glue with every export and every class method counting its calls in globalThis.__wasmCalls. */
function counting(source) {
  const names = [];
  let out = source.replace(/export function (\w+)\(/g, (_, name) => {
    names.push(name);
    return `function __uncounted_${name}(`;
  });
  out += "\nconst __count = (key) => { const calls = (globalThis.__wasmCalls ??= {}); calls[key] = (calls[key] || 0) + 1; };\n";
  for (const name of names) out += `export function ${name}(...args) { __count(${JSON.stringify(name)}); return __uncounted_${name}(...args); }\n`;
  for (const [, name] of source.matchAll(/export class (\w+)/g)) {
    out += `for (const key of Object.getOwnPropertyNames(${name}.prototype)) {
  const method = ${name}.prototype[key];
  if (key === "constructor" || typeof method !== "function") continue;
  ${name}.prototype[key] = function (...args) { if (key !== "free" && key !== "__destroy_into_raw") __count("${name}." + key); return method.apply(this, args); };
}\n`;
    // A new car: count the constructor through the class's static side.
    out = out.replace(new RegExp(`export class ${name} \\{`), `export class ${name} {\n    static __counted = true;`);
    out = out.replace(new RegExp(`(export class ${name} \\{[\\s\\S]*?constructor\\(([^)]*)\\) \\{)`), `$1\n        __count("new ${name}");`);
  }
  return out;
}

function percentile(values, p) {
  const sorted = [...values].sort((a, b) => a - b);
  return sorted[Math.min(sorted.length - 1, Math.ceil((p / 100) * sorted.length) - 1)];
}

async function tickCost(browser, server, label, scrollTo) {
  const { page, context } = await openPage(browser);
  await page.route("**/pkg/fullcar.js", async (route) => {
    const response = await route.fetch();
    const body = counting(await response.text());
    await route.fulfill({ response, body, headers: { ...response.headers(), "content-encoding": "identity", "content-length": String(Buffer.byteLength(body)) } });
  });
  await page.goto(server.url);
  await waitForFrequencies(page);
  if (scrollTo) {
    await page.locator(scrollTo).scrollIntoViewIfNeeded();
    await page.waitForTimeout(1000);
  }
  await page.waitForTimeout(1000); // the off-screen figures catch up first
  const { durations, calls } = await page.evaluate(async (ticks) => {
    const slider = document.querySelector('#parameters input[type="range"][data-parameter="k2"]');
    const frame = () => new Promise((resolve) => requestAnimationFrame(() => resolve()));
    performance.clearMeasures("fullcar-recompute");
    globalThis.__wasmCalls = {};
    for (let i = 0; i < ticks; i += 1) {
      slider.value = String(300 + (i % 50) * 4);
      slider.dispatchEvent(new Event("input", { bubbles: true }));
      await frame();
      await frame();
    }
    return { durations: performance.getEntriesByName("fullcar-recompute").map((entry) => entry.duration), calls: globalThis.__wasmCalls };
  }, TICKS);
  const total = Object.values(calls).reduce((sum, n) => sum + n, 0);
  const byName = Object.entries(calls).sort((a, b) => b[1] - a[1]).map(([name, n]) => `${name} ${(n / TICKS).toFixed(2)}`).join(", ");
  const p95 = percentile(durations, 95);
  console.log(`recompute+redraw (${label}): p95 ${p95.toFixed(2)} ms (target ≤ 16 ms: ${p95 <= 16 ? "met" : "NOT met"}), median ${percentile(durations, 50).toFixed(2)} ms over ${durations.length} frames; wasm calls per tick ${(total / TICKS).toFixed(2)} (${byName})`);
  await context.close();
}

async function firstView(browser, server) {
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
  console.log(`first view: ${kib.toFixed(0)} KiB uncompressed without fonts (target ≤ 500), ${sentKib.toFixed(0)} KiB as sent (gzip), frequencies drawn ${ms.toFixed(0)} ms after navigation (target ≤ 300), median of ${samples.length}`);
}

const browser = await launch();
const server = await serve();
try {
  for (const [label, scrollTo] of VIEWS) await tickCost(browser, server, label, scrollTo);
  await firstView(browser, server);
} finally {
  await browser.close();
  await server.close();
}
