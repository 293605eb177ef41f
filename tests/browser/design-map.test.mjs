// The design map, checked in Chromium: the page says when its best setting lies on the map's edge
// (and not otherwise), with the map's cells read from its own CSV and the best and the edges found
// here from them; *Use the best setting* clicked twice leaves the car where the first click put it;
// the tick labels of the map and of the trade-off plot are round numbers; the trade-off plot's
// axes hold every point it draws; no console error.
import fs from "node:fs";
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, screenshot, downloadedBytes } from "./harness.mjs";

const TIMEOUT = 180000;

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

/**
 * Records the text each canvas draws (fillText) since it was last cleared, with the alignment it
 * was drawn with: the tick labels of the carpet (a plain canvas) and of uPlot's canvas.
 */
function recordCanvasText() {
  const texts = new WeakMap();
  window.canvasTexts = (canvas) => texts.get(canvas) ?? [];
  const { fillText, clearRect } = CanvasRenderingContext2D.prototype;
  CanvasRenderingContext2D.prototype.fillText = function (text, x, y, ...rest) {
    if (!texts.has(this.canvas)) texts.set(this.canvas, []);
    texts.get(this.canvas).push({ text: String(text), align: this.textAlign });
    return fillText.call(this, text, x, y, ...rest);
  };
  CanvasRenderingContext2D.prototype.clearRect = function (x, y, w, h) {
    if (x <= 0 && y <= 0 && w >= this.canvas.width && h >= this.canvas.height) texts.set(this.canvas, []);
    return clearRect.call(this, x, y, w, h);
  };
  const width = Object.getOwnPropertyDescriptor(HTMLCanvasElement.prototype, "width");
  Object.defineProperty(HTMLCanvasElement.prototype, "width", {
    ...width,
    set(value) {
      texts.set(this, []); // setting the width clears the canvas
      width.set.call(this, value);
    },
  });
}

async function openDesign(hash = "") {
  const opened = await openPage(browser);
  await opened.page.addInitScript(recordCanvasText);
  await opened.page.goto(`${server.url}?panel=design${hash ? `#${hash}` : ""}`);
  await ready(opened.page);
  return opened;
}

/** Wait until the fine map is in and its best described. */
async function ready(page) {
  await page.waitForFunction(() => document.querySelector("#design .design")?.dataset.state === "ready" && /Best within the limits|No setting/.test(document.querySelector("#design .design-best")?.textContent ?? ""), null, { timeout: TIMEOUT });
}

const linkOf = (page) => page.evaluate(() => Object.fromEntries(new URLSearchParams(location.hash.slice(1))));
const bestText = (page) => page.locator("#design .design-best").textContent();
const shownNote = (page, selector) => page.evaluate((s) => { const n = document.querySelector(s); return n && !n.hidden ? n.textContent : ""; }, selector);

/** The map's cells from its CSV download: [{ x, y, aw, lift, travel }] with the names of x and y. */
async function mapCells(page) {
  const [download] = await Promise.all([page.waitForEvent("download"), page.locator("#design button", { hasText: "CSV" }).click()]);
  const lines = (await downloadedBytes(download)).toString("utf8").split("\n").filter((line) => line && !line.startsWith("#"));
  const header = lines[0].split(",");
  const rows = lines.slice(1).map((line) => Object.fromEntries(line.split(",").map((v, i) => [header[i], Number(v)])));
  const [xName, yName] = header;
  return { xName, yName, cells: rows.map((r) => ({ x: r[xName], y: r[yName], aw: r.weighted_rms_m_s2, lift: r.wheel_lift_probability, travel: r.suspension_travel_m })) };
}

/** The most comfortable cell within both limits and the map's edges it lies on, found here. */
function bestOnEdges({ cells }, maxLiftPercent, maxTravelMm) {
  const within = cells.filter((c) => c.lift <= maxLiftPercent / 100 && c.travel <= maxTravelMm / 1000);
  const best = within.reduce((b, c) => (c.aw < b.aw ? c : b));
  const xs = cells.map((c) => c.x);
  const ys = cells.map((c) => c.y);
  const edges = [];
  if (best.x === Math.min(...xs)) edges.push("smallest x");
  if (best.x === Math.max(...xs)) edges.push("largest x");
  if (best.y === Math.min(...ys)) edges.push("smallest y");
  if (best.y === Math.max(...ys)) edges.push("largest y");
  return { best, edges };
}

/** The best setting the page names: { x, y } from "Best within the limits: k2 = …, c2 = …". */
function namedBest(text, xName, yName) {
  const match = new RegExp(`${xName} = ([0-9.e+]+), ${yName} = ([0-9.e+]+)`).exec(text.replace(/\u2009/g, ""));
  assert.ok(match, `the best is named: ${text}`);
  return { x: Number(match[1]), y: Number(match[2]) };
}

const close = (a, b, tolerance = 1e-3) => Math.abs(a / b - 1) < tolerance;

test("the best setting on the map's edge is said next to the button, with a way to re-centre; inside the map, nothing", { timeout: TIMEOUT * 3 }, async () => {
  // The paper's car on the default limits: the softest spring and damper on the map are the best
  // within them (a corner). With RMS travel at most 10 mm the limit holds the best inside the map.
  for (const [hash, maxTravel, onEdge] of [["", 30, true], ["maptravel=10", 10, false]]) {
    const { page, context, record } = await openDesign(hash);
    const map = await mapCells(page);
    assert.equal(map.cells.length, 40 * 40, "the fine map's cells");
    const { best, edges } = bestOnEdges(map, 1, maxTravel);
    assert.equal(edges.length > 0, onEdge, `${hash || "default"}: the best (${best.x}, ${best.y}) lies on ${edges.join(", ") || "no edge"}`);
    const named = namedBest(await bestText(page), map.xName, map.yName);
    assert.ok(close(named.x, best.x) && close(named.y, best.y), `the page's best ${JSON.stringify(named)} is the map's ${JSON.stringify(best)}`);
    const note = await shownNote(page, "#design .design-edge");
    const recentre = page.locator("#design button", { hasText: "Re-centre the map on the best setting" });
    if (onEdge) {
      assert.match(note, /The best lies on the map's edge/, note);
      for (const edge of edges) {
        const [size, axis] = edge.split(" ");
        assert.match(note, new RegExp(`the ${size} ${axis === "x" ? map.xName : map.yName} the map shows`), `${edge}: ${note}`);
      }
      assert.match(note, /may lie beyond/, note);
      assert.ok(await recentre.isVisible(), "the re-centring button is offered");
      // Re-centring is deliberate: the map moves to the best setting, the car stays.
      const carBefore = await linkOf(page);
      await recentre.click();
      await page.waitForFunction(() => /mapcentre=/.test(location.hash), null, { timeout: TIMEOUT });
      await ready(page);
      const link = await linkOf(page);
      const [cx, cy] = link.mapcentre.split(",").map(Number);
      assert.ok(close(cx, best.x) && close(cy, best.y), `the map is centred on the best: ${link.mapcentre}`);
      assert.equal(link.k2, carBefore.k2, "the car's k2 stays");
      assert.equal(link.c2, carBefore.c2, "the car's c2 stays");
      const moved = await mapCells(page);
      const xs = moved.cells.map((c) => c.x);
      assert.ok(Math.min(...xs) < best.x && Math.max(...xs) > best.x, "the old best lies inside the re-centred map");
    } else {
      assert.equal(note, "", "no edge note when the best lies inside the map");
      assert.equal(await recentre.isVisible(), false, "no re-centring offered");
    }
    await screenshot(page, `design-map-${onEdge ? "edge" : "inside"}`, { fullPage: false });
    assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], "no console or page error");
    await context.close();
  }
});

test("Use the best setting twice leaves the car where the first click put it, and the trade-off plot holds every point", { timeout: TIMEOUT * 3 }, async () => {
  // The default car's best lies on the map's corner: the case where a map that follows the car
  // walks it away on every click.
  const { page, context, record } = await openDesign();
  const apply = page.locator("#design button", { hasText: "Use the best setting" });
  const first = namedBest(await bestText(page), "k2", "c2");
  await apply.click();
  await page.waitForFunction(() => /k2=/.test(location.hash), null, { timeout: TIMEOUT });
  await ready(page);
  const afterFirst = await linkOf(page);
  assert.ok(close(Number(afterFirst.k2), first.x) && close(Number(afterFirst.c2), first.y), `the car took the best: ${JSON.stringify(afterFirst)} against ${JSON.stringify(first)}`);
  const second = namedBest(await bestText(page), "k2", "c2");
  assert.deepEqual(second, first, "the map, held where it was, finds the same best");
  assert.match(await shownNote(page, "#design .design-held"), /held centred on k2 = 50\u2009000 N\/m and c2 = 2\u2009000 N·s\/m/, "the page says the map is held (the paper's car's k2 and c2)");
  await apply.click();
  await page.waitForTimeout(1500);
  await ready(page);
  const afterSecond = await linkOf(page);
  assert.equal(afterSecond.k2, afterFirst.k2, "k2 after the second click");
  assert.equal(afterSecond.c2, afterFirst.c2, "c2 after the second click");
  assert.match(await bestText(page), /This car has that setting/);

  // The trade-off plot's axes hold every point and the front (its scales read from uPlot).
  await page.waitForFunction(() => /LQR designs/.test(document.querySelector("#design .design")?.textContent ?? ""), null, { timeout: TIMEOUT });
  const outside = await page.evaluate(async () => {
    const { plotOf } = await import("./lib/plot.js");
    const { chart, config } = plotOf(document.querySelector("#design .plot"));
    const { x, y } = chart.scales;
    const points = [...config.overlays.flatMap((o) => o.x.map((v, i) => [o.label, v, o.y[i]])), ...Array.from(chart.data[0], (v, i) => ["front line", v, chart.data[1][i]])];
    return { count: points.length, outside: points.filter(([, px, py]) => !(px >= x.min && px <= x.max && py >= y.min && py <= y.max)) };
  });
  assert.ok(outside.count > 100, `points drawn: ${outside.count}`);
  assert.deepEqual(outside.outside, [], "every point lies within the axes");
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], "no console or page error");
  await context.close();
});

/** A tick label's number: "20 000" → 20000, "5×10⁻⁴" → 5e-4, "−0.5" → -0.5; NaN for other text. */
function tickValue(text) {
  const SUP = { "⁻": "-", "⁰": "0", "¹": "1", "²": "2", "³": "3", "⁴": "4", "⁵": "5", "⁶": "6", "⁷": "7", "⁸": "8", "⁹": "9" };
  const plain = text.replace(/[\u2009\s]/g, "").replace(/−/g, "-");
  const power = /^(-?[\d.]+)×10([⁻⁰-⁹]+)$/.exec(plain);
  if (power) return Number(power[1]) * 10 ** Number([...power[2]].map((c) => SUP[c]).join(""));
  return /^-?[\d.]+$/.test(plain) ? Number(plain) : NaN;
}

/** The mantissa of a positive number (1 ≤ m < 10), rounded off its last binary digits. */
const mantissa = (v) => Number((v / 10 ** Math.floor(Math.log10(v) + 1e-12)).toPrecision(6));

test("the map's and the trade-off plot's tick labels are round numbers", { timeout: TIMEOUT * 2 }, async () => {
  const { page, context, record } = await openDesign();
  await page.waitForFunction(() => /LQR designs/.test(document.querySelector("#design .design")?.textContent ?? ""), null, { timeout: TIMEOUT });
  await page.waitForTimeout(500);
  const drawn = await page.evaluate(() => ({
    carpet: window.canvasTexts(document.querySelector("#design canvas.design-carpet")),
    plot: [...document.querySelectorAll("#design .plot canvas")].flatMap((c) => window.canvasTexts(c)),
  }));
  // The carpet's log axes: x labels centred under the map, y labels right-aligned beside it, each
  // 1, 2 or 5 × 10ⁿ in the parameter's own unit (not 48254 or 1930).
  for (const align of ["center", "right"]) {
    const labels = drawn.carpet.filter((t) => t.align === align && Number.isFinite(tickValue(t.text))).map((t) => t.text);
    assert.ok(labels.length >= 2, `${align} carpet labels: ${labels}`);
    for (const label of labels) assert.ok([1, 2, 5].includes(mantissa(tickValue(label))), `carpet tick ${label} is 1, 2 or 5 × 10ⁿ`);
  }
  const carpetTicks = drawn.carpet.map((t) => t.text);
  assert.ok(carpetTicks.includes("20\u2009000") && carpetTicks.includes("200\u2009000"), `k2 ticks in N/m with grouped thousands: ${carpetTicks}`);
  assert.ok(!carpetTicks.some((t) => /48254|1930/.test(t)), "no grid value as a tick");
  // The trade-off plot's linear axes: evenly stepped by 1, 2 or 5 × 10ⁿ, each label a multiple of the step.
  for (const align of ["center", "right"]) {
    const values = drawn.plot.filter((t) => t.align === align).map((t) => tickValue(t.text)).filter(Number.isFinite).sort((a, b) => a - b);
    assert.ok(values.length >= 3, `${align} plot ticks: ${values}`);
    const step = values[1] - values[0];
    assert.ok([1, 2, 5].includes(mantissa(step)), `the step ${step} is 1, 2 or 5 × 10ⁿ`);
    for (const [i, v] of values.entries()) {
      assert.ok(Math.abs(v - values[0] - i * step) < step * 1e-6, `tick ${v} is on the step`);
      assert.ok(Math.abs(v / step - Math.round(v / step)) < 1e-6, `tick ${v} is a multiple of ${step}`);
    }
  }
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], "no console or page error");
  await context.close();
});
