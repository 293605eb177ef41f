// Browser benchmark (make bench), not a pass/fail criterion: with every panel mounted, drag a
// parameter slider through 100 input events, one per animation frame, and report the 95th
// percentile of the page's own recompute+redraw measure ("fullcar-recompute", from performance
// marks in lib/scheduler.js) and the calls across the wasm boundary per slider tick (every export
// and every Car method, counted by a wrapper around the solver's glue module); then the first
// view's bytes and the time until the frequencies are drawn, on localhost and under Chrome
// DevTools Protocol emulation of a phone on Fast 3G (1.6 Mbps down, 150 ms round trip, 4× CPU
// slowdown). With BENCH_JSON=file it also writes the figures there, for tests/bench/summary.mjs.
import fs from "node:fs";
import { launch, serve, openPage, waitForFrequencies } from "../browser/harness.mjs";

const VIEWS = [["top of the page", null], ["frequency response in view", "#frf"], ["transient response in view", "#transient"], ["mode shapes in view", "#modes"], ["road speed view in view", "#road"]];
const TICKS = 100;
/** Fast 3G as the issue measures it (Chrome's preset without its latency factor): bytes per second and ms. */
const FAST_3G = { offline: false, latency: 150, downloadThroughput: (1.6e6 / 8), uploadThroughput: (750e3 / 8) };
const CPU_SLOWDOWN = 4;
const report = { ticks: [], firstView: {} };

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

/** Scroll every panel into view in turn, so that all mount, and wait until none is still loading. */
async function mountEveryPanel(page) {
  for (const id of await page.$$eval("section.panel[data-panel][id]", (sections) => sections.map((s) => s.id))) {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await page.waitForTimeout(100);
  }
  await page.waitForFunction(() => {
    const hosts = [...document.querySelectorAll("section.panel[data-panel] .figure-host")];
    return hosts.length > 0 && hosts.every((host) => host.childElementCount > 0 && !host.querySelector(".figure-loading"));
  }, null, { timeout: 60000 });
  await page.evaluate(() => scrollTo(0, 0));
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
  await mountEveryPanel(page);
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
  console.log(`recompute+redraw, every panel mounted (${label}): p95 ${p95.toFixed(2)} ms, median ${percentile(durations, 50).toFixed(2)} ms over ${durations.length} frames; wasm calls per tick ${(total / TICKS).toFixed(2)} (${byName})`);
  report.ticks.push({ label, p95, median: percentile(durations, 50), frames: durations.length, callsPerTick: total / TICKS });
  await context.close();
}

/**
 * Load the page `runs` times in fresh contexts and report the medians: bytes (decoded and as sent,
 * fonts left out), the wasm bytes as sent by the time the frequencies are drawn, and the time from
 * navigation until they are drawn. `emulate` applies CDP network and CPU emulation first.
 */
async function firstView(browser, server, { label, runs, emulate = null }) {
  const samples = [];
  for (let run = 0; run < runs; run += 1) {
    const { page, context } = await openPage(browser, { viewport: emulate ? { width: 412, height: 915 } : undefined });
    if (emulate) {
      const cdp = await context.newCDPSession(page);
      await cdp.send("Network.enable");
      await cdp.send("Network.setCacheDisabled", { cacheDisabled: true });
      await cdp.send("Network.emulateNetworkConditions", emulate.network);
      await cdp.send("Emulation.setCPUThrottlingRate", { rate: emulate.cpu });
    }
    await page.goto(server.url);
    await page.waitForFunction(() => performance.getEntriesByName("fullcar-drawn-frequencies").length > 0, null, { timeout: 60000 });
    samples.push(await page.evaluate(() => {
      const navigation = performance.getEntriesByType("navigation")[0];
      const first = performance.getEntriesByName("fullcar-drawn-frequencies")[0];
      const resources = performance.getEntriesByType("resource").filter((e) => !/\.woff2$/.test(e.name) && e.responseEnd <= first.startTime);
      const entries = [navigation, ...resources];
      const sum = (list, key) => list.reduce((s, e) => s + e[key], 0);
      const wasm = resources.filter((e) => /\.wasm$/.test(e.name));
      // decodedBodySize: the bytes as the files hold them; encodedBodySize: as sent (gzip).
      return { kib: sum(entries, "decodedBodySize") / 1024, sentKib: sum(entries, "encodedBodySize") / 1024, wasmSentKib: sum(wasm, "encodedBodySize") / 1024, ms: first.startTime };
    }));
    await context.close();
  }
  const median = (values) => [...values].sort((a, b) => a - b)[Math.floor(values.length / 2)];
  const result = Object.fromEntries(["kib", "sentKib", "wasmSentKib", "ms"].map((key) => [key, median(samples.map((s) => s[key]))]));
  result.runs = samples.map((s) => s.ms);
  console.log(`first view (${label}): frequencies drawn ${result.ms.toFixed(0)} ms after navigation (runs ${result.runs.map((ms) => ms.toFixed(0)).join(", ")}); loaded by then ${result.kib.toFixed(0)} KiB uncompressed without fonts, ${result.sentKib.toFixed(0)} KiB as sent, of which wasm ${result.wasmSentKib.toFixed(0)} KiB`);
  return result;
}

const browser = await launch();
const server = await serve();
try {
  for (const [label, scrollTo] of VIEWS) await tickCost(browser, server, label, scrollTo);
  report.firstView.localhost = await firstView(browser, server, { label: "localhost", runs: 5 });
  report.firstView.fast3g = await firstView(browser, server, { label: `Fast 3G + ${CPU_SLOWDOWN}× CPU`, runs: 3, emulate: { network: FAST_3G, cpu: CPU_SLOWDOWN } });
  if (process.env.BENCH_JSON) fs.writeFileSync(process.env.BENCH_JSON, JSON.stringify(report, null, 1));
} finally {
  await browser.close();
  await server.close();
}
