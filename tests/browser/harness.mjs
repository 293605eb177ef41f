// Shared set-up for the browser tests: Debian's Chromium driven by playwright-core, the page served
// by tools/serve.mjs on a free port, and a record of console errors and of every request, so a test
// can assert that nothing failed and nothing left the page's origin.
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { chromium } from "playwright-core";
import { startServer } from "../../tools/serve.mjs";

export const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
export const artifacts = path.join(root, "tests", "artifacts");
fs.mkdirSync(artifacts, { recursive: true });

const CHROMIUM = process.env.CHROMIUM || "/usr/bin/chromium";
const ARGS = ["--headless=new", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
  "--disable-background-networking", "--disable-component-update", "--disable-sync"];

function checkChromium() {
  if (!fs.existsSync(CHROMIUM)) throw new Error(`Chromium not found at ${CHROMIUM} (make setup-browser installs Debian's)`);
}

/**
 * Chromium (never downloads one: playwright-core uses the system binary). Under tests/browser/run.mjs
 * this connects to the run's shared browser, whose `close()` then only disconnects this file.
 */
export async function launch() {
  if (process.env.FULLCAR_BROWSER_WS) return chromium.connect(process.env.FULLCAR_BROWSER_WS);
  checkChromium();
  return chromium.launch({ executablePath: CHROMIUM, args: ARGS });
}

/** A Chromium browser server that test files connect to (tests/browser/run.mjs). */
export async function launchServer() {
  checkChromium();
  return chromium.launchServer({ executablePath: CHROMIUM, args: ARGS });
}

/** www/ served on a free port; under tests/browser/run.mjs the run's shared server (close() leaves it up). */
export async function serve() {
  if (process.env.FULLCAR_SERVER_URL) return { url: process.env.FULLCAR_SERVER_URL, close: async () => {} };
  return startServer({ root: path.join(root, "www"), port: 0 });
}

/**
 * Open a page that records problems: console errors, page errors, failed requests, HTTP errors
 * and requests to any origin but `allowedOrigin` (file:// and data: are always local).
 */
export async function openPage(browser, { viewport = { width: 1400, height: 900 }, colorScheme = "light", allowedOrigin = null, reducedMotion = "no-preference" } = {}) {
  const context = await browser.newContext({ viewport, colorScheme, reducedMotion });
  const page = await context.newPage();
  const record = { consoleErrors: [], pageErrors: [], foreignRequests: [], failedRequests: [], requests: [], dialogs: [] };
  page.on("console", (message) => {
    if (message.type() === "error") record.consoleErrors.push(message.text());
  });
  page.on("pageerror", (error) => record.pageErrors.push(error.message));
  page.on("dialog", async (dialog) => {
    record.dialogs.push(dialog.message());
    await dialog.dismiss();
  });
  page.on("request", (request) => {
    const url = request.url();
    record.requests.push(url);
    if (url.startsWith("data:") || url.startsWith("blob:")) return;
    if (allowedOrigin && new URL(url).origin !== allowedOrigin) record.foreignRequests.push(url);
  });
  page.on("requestfailed", (request) => record.failedRequests.push(`${request.url()} (${request.failure()?.errorText})`));
  page.on("response", (response) => {
    if (response.status() >= 400) record.failedRequests.push(`${response.url()} (HTTP ${response.status()})`);
  });
  return { page, context, record };
}

/** Wait until the page has computed and shown the frequency table. */
export async function waitForFrequencies(page) {
  await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 7, null, { timeout: 15000 });
}

/** The seven natural frequencies shown in the table, by group: { group1: [...], group2: [...] }. */
export async function shownFrequencies(page) {
  return page.$$eval("#frequencies tr[data-group]", (rows) => {
    const result = { group1: [], group2: [] };
    for (const row of rows) result[`group${row.dataset.group}`].push(Number(row.querySelector("td.ours").textContent));
    return result;
  });
}

/**
 * Whether the tests save screenshots: `FULLCAR_SCREENSHOTS=1` (`make screenshots`). They are for a
 * reader to look at, not assertions, and rasterising tall pages is a large share of the suite's time.
 */
export const SCREENSHOTS = process.env.FULLCAR_SCREENSHOTS === "1";

/** Save a screenshot of a page or a locator under tests/artifacts/ when SCREENSHOTS is on; its path, or null. */
export async function screenshot(target, name, options = {}) {
  if (!SCREENSHOTS) return null;
  const file = path.join(artifacts, `${name}.png`);
  await target.screenshot({ path: file, ...options });
  return file;
}

/** axe-core (the standard accessibility engine, from npm), injected into a page by the audits. */
export const AXE = path.join(root, "node_modules", "axe-core", "axe.min.js");

/** The audits' WCAG 2.x A/AA tags; experimental rules included: label-content-name-mismatch (WCAG 2.5.3) is one of them. */
export const AXE_TAGS = ["wcag2a", "wcag2aa", "wcag21a", "wcag21aa", "wcag22aa", "best-practice", "experimental"];

/**
 * axe's serious and critical violations on `page`, as "rule (impact): target — summary" lines.
 * `rules` runs only those rules, `tags` replaces AXE_TAGS, `context` is axe's context (`{ include,
 * exclude }`; the whole document by default). axe is injected if the page does not have it yet; the
 * page's context must bypass the page's CSP, which would refuse the injected script.
 */
export async function seriousViolations(page, { rules = null, tags = AXE_TAGS, context = null } = {}) {
  if (!(await page.evaluate(() => Boolean(window.axe)))) await page.addScriptTag({ path: AXE });
  const result = await page.evaluate(async ({ rules, tags, context }) => window.axe.run(context ?? document, {
    runOnly: rules ? { type: "rule", values: rules } : { type: "tag", values: tags },
    resultTypes: ["violations"],
  }), { rules, tags, context });
  return result.violations
    .filter((v) => v.impact === "serious" || v.impact === "critical")
    .flatMap((v) => v.nodes.map((n) => `${v.id} (${v.impact}): ${n.target.join(" ")} — ${n.failureSummary?.split("\n")[1]?.trim() ?? ""}`));
}

/** The input element of a parameter in the parameters panel. */
export function parameterInput(page, name) {
  return page.locator(`#parameters input[type="number"][data-parameter="${name}"]`);
}

/**
 * Scroll every panel into view until each has mounted and drawn (its host carries the car it
 * shows); with `typeset`, wait until the derivation's equations are typeset, and with
 * `openDerivation`, open every step of the derivation so that its working is on the page too.
 * Resolves to the panels' names in the page's order.
 */
export async function mountEverything(page, { typeset = false, openDerivation = false, timeout = 60000 } = {}) {
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout });
  const names = await page.$$eval("section.panel[data-panel]", (s) => s.map((x) => x.dataset.panel));
  for (const name of names) {
    // In view until its figures have mounted (a section without figures moves on at once).
    await page.locator(`section[data-panel="${name}"]`).scrollIntoViewIfNeeded();
    await page.waitForFunction((n) => [...document.querySelectorAll(`section[data-panel="${n}"] .figure-host[data-figure]`)].every((h) => h.dataset.car), name, { timeout });
  }
  await page.waitForFunction(() => [...document.querySelectorAll(".figure-host[data-figure]")].every((h) => h.dataset.car), null, { timeout });
  if (typeset || openDerivation) {
    // The derivation typesets its equations a few milliseconds per frame: wait until all are done.
    await page.waitForFunction(() => [...document.querySelectorAll("#derivation .fig-equation-math")].every((m) => m.dataset.latex), null, { timeout });
  }
  if (openDerivation) await page.locator("#derivation .fig-open-all").click();
  await page.waitForTimeout(800);
  return names;
}

/**
 * A download's bytes. Saved to a temporary file first: a browser the test connected to (the shared
 * one of tests/browser/run.mjs) keeps its downloads on its side, so `download.path()` is not there.
 */
export async function downloadedBytes(download) {
  const folder = fs.mkdtempSync(path.join(os.tmpdir(), "fullcar-download-"));
  const file = path.join(folder, "download");
  try {
    await download.saveAs(file);
    return fs.readFileSync(file);
  } finally {
    fs.rmSync(folder, { recursive: true, force: true });
  }
}
