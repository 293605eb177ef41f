// Two hundred generated hostile links (seeded, so a failure can be replayed): the page opens each
// with no dialog, no console or page error, no markup taken from the link, and a computed page:
// the frequency table shows seven finite frequencies, whatever the link held.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage } from "./harness.mjs";
import { encodeExercise, VERSION } from "../../www/lib/exercise.js";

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

/** A small seeded generator (mulberry32), so that every run tries the same links. */
function generator(seed) {
  let a = seed >>> 0;
  return () => {
    a = (a + 0x6d2b79f5) >>> 0;
    let t = a;
    t = Math.imul(t ^ (t >>> 15), t | 1);
    t ^= t + Math.imul(t ^ (t >>> 7), t | 61);
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const KEYS = ["m1", "m3", "I4", "k1", "k2", "c2", "L1", "L2", "B", "preset", "drive", "amp", "phase", "fmax", "frfq", "frfx", "wavelength", "tracks",
  "case", "method", "T", "dt", "input", "bump", "iso", "y1", "y4", "rideclass", "ridekmh", "mapx", "mapy", "mapkmh", "k_2", "__proto__", "constructor", "", "x".repeat(300)];
const VALUES = ["1e12", "-1", "0", "NaN", "Infinity", "-Infinity", "1e-300", "1e308", "5e-324", "", "abc", "<img src=x onerror=alert(1)>", "<script>alert(1)</script>",
  "javascript:alert(1)", "%00", "%E0%A4%A", "%", "😀", "1,2,3", ",,,,", "pulse,0.1,-1,0", "impulse,1e9,1e-9,1e9", "harmonic,1,1e9,0,0", "Z,1e9,-1", "1e12,1e12,1e12,1e12",
  "y1,y2,y9", "toString", "0x10", " 7 ", "1".repeat(400), "true", "null", "undefined"];

function hostileHash(random) {
  const pick = (list) => list[Math.floor(random() * list.length)];
  const pairs = [];
  const count = 1 + Math.floor(random() * 6);
  for (let i = 0; i < count; i += 1) {
    const key = pick(KEYS);
    const value = random() < 0.2 ? String(random() * 10 ** (Math.floor(random() * 30) - 10)) : pick(VALUES);
    pairs.push(random() < 0.5 ? `${encodeURIComponent(key)}=${encodeURIComponent(value)}` : `${key}=${value}`);
  }
  if (random() < 0.1) pairs.push("&&&==");
  return pairs.join("&");
}

test("200 hostile links open a computed page with no dialog, error or injected markup", async () => {
  const random = generator(20261215);
  const origin = new URL(server.url).origin;
  const { page, record } = await openPage(browser, { allowedOrigin: origin });
  await page.addInitScript(() => { window.__injected = 0; window.alert = () => { window.__injected += 1; }; });
  for (let i = 0; i < 200; i += 1) {
    const hash = hostileHash(random);
    const panel = random() < 0.3 ? `?panel=${["modes", "frf", "transient", "ride", "design", "road"][i % 6]}` : "";
    await page.goto(`${server.url}${panel}#${hash}`);
    if (panel) {
      // An embedded panel: it has drawn something and the page says nothing broke.
      await page.waitForFunction(() => document.querySelector(".embedded-panel .figure-host")?.dataset.car, null, { timeout: 15000 });
    } else {
      await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 7, null, { timeout: 15000 });
      const frequencies = await page.$$eval("#frequencies td.ours", (cells) => cells.map((c) => Number(c.dataset.hz)));
      assert.ok(frequencies.every((f) => Number.isFinite(f) && f > 0), `link ${i} (#${hash}): frequencies ${frequencies}`);
    }
    assert.equal(await page.evaluate(() => window.__injected + document.querySelectorAll("script:not([src]), img[src='x']").length), 0, `link ${i} (#${hash}): markup from the link ran`);
    assert.deepEqual(record.dialogs, [], `link ${i} (#${hash}): a dialog`);
    assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], `link ${i} (#${hash}): an error`);
  }
});

test("an exercise link whose car the solver refuses opens the whole page and says why", async () => {
  const question = { kind: "frequency", mode: "1.1", unit: "Hz" };
  const cases = [
    [{ params: { m3: 1e308 } }, /m3/],
    [{ params: { k1: -1 } }, /k1/],
    [{ seed: "s", random: { m3: [-1e308, 1e308] } }, /m3/],
    [{ seed: "s", random: { m3: [-5, 1000] } }, /m3/],
    [{ questions: [{ ...question, car: { m1: -1 } }] }, /question 1/],
  ];
  const { page, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  for (const [fields, reason] of cases) {
    const spec = { v: VERSION, title: "t", questions: [question], ...fields };
    await page.goto(`${server.url}?exercise=${encodeExercise(spec)}`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
    const banner = await page.locator("#banner").textContent();
    assert.match(banner, /exercise/i, `${JSON.stringify(fields)}: the banner names the exercise`);
    assert.match(banner, reason, `${JSON.stringify(fields)}: and what is refused`);
    await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 7, null, { timeout: 15000 });
    const frequencies = await page.$$eval("#frequencies td.ours", (cells) => cells.map((c) => Number(c.dataset.hz)));
    assert.ok(frequencies.every((f) => Number.isFinite(f) && f > 0), `${JSON.stringify(fields)}: the whole page computes`);
    assert.deepEqual([...record.consoleErrors, ...record.pageErrors], [], `${JSON.stringify(fields)}: an error`);
  }
});
