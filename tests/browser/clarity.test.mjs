// What confuses a student, checked in Chromium: a half-typed value is never applied; one message per
// refused value, at its field, in words; the damped/undamped explanation with the modal damping
// ratio φᵀCφ/2ω (recomputed here from the solver's C and mode shapes); the simpler models paired
// with the full-car mode of the same motion; every plot readable from the keyboard.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies, parameterInput } from "./harness.mjs";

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

test("typing 1e-12 into m3 never applies a prefix of it, and the refusal is said once, at the field", async () => {
  const { page, context } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  const before = await page.evaluate(() => window.fullcarState.scheduler.params().m3);
  // Every m3 the page applies while the keys go in, sampled every frame.
  await page.evaluate(() => {
    window.appliedM3 = [];
    const sample = () => {
      window.appliedM3.push(window.fullcarState.scheduler.params().m3);
      window.sampling = requestAnimationFrame(sample);
    };
    sample();
  });
  const m3 = parameterInput(page, "m3");
  await m3.click();
  await m3.fill("");
  await m3.pressSequentially("1e-12", { delay: 60 });
  // The emptied field's own note may show first while the keys go in: wait for the typed value's.
  await page.locator('#parameters .param-row[data-parameter="m3"] .field-error', { hasText: "1e-12" }).waitFor();
  const applied = await page.evaluate(() => { cancelAnimationFrame(window.sampling); return [...new Set(window.appliedM3)]; });
  for (const prefix of [1, 0.1, 1e-1]) assert.ok(!applied.includes(prefix), `m3 = ${prefix} (a prefix of 1e-12) was applied: ${applied}`);
  assert.deepEqual(applied, [before], "the car keeps its m3 while the refused value is typed");
  const message = await page.locator('#parameters .param-row[data-parameter="m3"] .field-error').textContent();
  assert.match(message, /m3 = 1e-12 kg is refused/, message);
  assert.match(message, /it must be between 1×10⁻⁹ and 1×10¹² kg\./, message);
  assert.ok(!/≤|≥/.test(message), `no symbols: ${message}`);
  assert.match(message, new RegExp(`still show m3 = ${before} kg`), message);
  // Said once: no other element on the page repeats it.
  const copies = await page.evaluate((text) => [...document.querySelectorAll("body *")].filter((n) => [...n.childNodes].some((c) => c.nodeType === 3 && c.textContent.includes("1e-12"))).length, "1e-12");
  assert.equal(copies, 1, "one message for one refused value");
  // Enter applies what is typed at once.
  await m3.fill("1200");
  await m3.press("Enter");
  await page.waitForFunction(() => window.fullcarState.scheduler.params().m3 === 1200);
  await context.close();
});

test("an RK4 time step beyond the stability limit is refused once, at the time-step field, in words", async () => {
  const { page, context } = await openPage(browser);
  await page.goto(`${server.url}#method=rk4&dt=0.05`);
  await waitForFrequencies(page);
  await page.locator("#transient").scrollIntoViewIfNeeded();
  await page.waitForFunction(() => [...document.querySelectorAll("#transient .field-error")].some((e) => /too long for RK4/.test(e.textContent)), null, { timeout: 20000 });
  const texts = await page.evaluate(() => [...document.querySelectorAll("#transient *")].filter((n) => [...n.childNodes].some((c) => c.nodeType === 3 && /stability limit|too long|refused/.test(c.textContent))).map((n) => n.textContent));
  assert.equal(texts.length, 1, `one message: ${texts.join(" | ")}`);
  assert.match(texts[0], /^Time step 0\.05 s is too long for RK4 on this car \(it must be below [\d.]+ s\): use a shorter step or the exact method\./);
  await context.close();
});

test("a car the exact method cannot follow (B = 1e6) is said once, at the time-step field, as what is wrong with the car", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}#B=1e6`);
  await waitForFrequencies(page);
  await page.locator("#transient").scrollIntoViewIfNeeded();
  await page.waitForFunction(() => [...document.querySelectorAll("#transient .field-error")].some((e) => /exact method/.test(e.textContent)), null, { timeout: 30000 });
  const texts = await page.evaluate(() => [...document.querySelectorAll("#transient *")].filter((n) => [...n.childNodes].some((c) => c.nodeType === 3 && /exact method cannot|refused|too many orders/.test(c.textContent))).map((n) => n.textContent));
  assert.equal(texts.length, 1, `one message: ${texts.join(" | ")}`);
  const [message] = texts;
  assert.match(message, /^The exact method cannot compute this car accurately with a time step of 0\.001 s: /, message);
  // The parameter beyond road cars, with the range modelInfo() gives for it.
  const [low, high] = await page.evaluate(() => window.fullcarState.model.parameters.find((p) => p.name === "B").physicalRange);
  assert.ok(message.includes(`B = 1×10⁶ m, where road cars have ${low} to ${high} m`), message);
  for (const words of ["matrix exponential", "it must be a car whose", "≤"]) assert.ok(!message.includes(words), `no “${words}”: ${message}`);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();
});

test("a wheel amplitude the frequency response refuses is said once, at that wheel's row, in words", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  await page.locator("#frf").scrollIntoViewIfNeeded();
  await page.waitForSelector("#frf .plot canvas");
  // 20 000 mm passes the panel's own check (a number ≥ 0) but not the solver's largest amplitude.
  await page.locator('#frf input[aria-label="y1 amplitude in millimetres"]').fill("20000");
  await page.waitForFunction(() => [...document.querySelectorAll("#frf .wheel-table .field-error")].some((e) => /refused/.test(e.textContent)), null, { timeout: 20000 });
  const texts = await page.evaluate(() => [...document.querySelectorAll("#frf *")].filter((n) => [...n.childNodes].some((c) => c.nodeType === 3 && /refused/.test(c.textContent))).map((n) => n.textContent));
  assert.equal(texts.length, 1, `one message: ${texts.join(" | ")}`);
  assert.match(texts[0], /^y1 amplitude = 20 m is refused: it must be /, texts[0]);
  assert.match(texts[0], /The plot shows the last good response\.$/, texts[0]);
  assert.equal(await page.locator("#frf .figure-error").first().textContent(), "", "not above the plots as well");
  assert.equal(await page.locator('#frf input[aria-label="y1 amplitude in millimetres"]').getAttribute("aria-invalid"), "true");
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();
});

test("a value the link brings and the solver refuses is said in the banner as a sentence with the solver's range", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}#m3=-1`);
  await waitForFrequencies(page);
  const banner = await page.locator("#banner").textContent();
  // The solver refuses it with its range as numbers on the Error (min, max), which the sentence words.
  const refusal = await page.evaluate(async () => {
    const fc = await import("./pkg/fullcar.js");
    await fc.default();
    try { fc.validateParameters({ ...fc.defaultParameters(), m3: -1 }); } catch (error) { return { min: error.min, max: error.max, unit: error.unit }; }
    return null;
  });
  assert.ok(refusal && refusal.min > 0 && refusal.max > refusal.min, "the solver refuses m3 = -1 with a range");
  assert.match(banner, /m3 = -1 kg from the link was not applied \(body mass[^)]*\): it must be between \S+ and \S+ kg\. The figures still show m3 = 1000 kg\./, banner);
  for (const words of ["≤", "is invalid", "expected"]) assert.ok(!banner.includes(words), `no “${words}”: ${banner}`);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();
});

test("the frequency panel explains damped against undamped and shows φᵀCφ/2ω beside the eigenvalue's ζ", async () => {
  const { page, context } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  const text = await page.locator("#frequencies .damped-explanation").textContent();
  for (const words of ["|s|", "not proportional", "does not diagonalise", "φTCφ/2ω"]) assert.ok(text.includes(words), `the explanation says “${words}”`);
  // The modal damping ratio recomputed here from C and the mass-normalised shapes, with the page's
  // own solver module once the page has initialised it (the frequencies are drawn before it arrives).
  await page.waitForFunction(() => performance.getEntriesByName("fullcar-solver-loaded").length > 0, null, { timeout: 15000 });
  const expected = await page.evaluate(async () => {
    const fc = await import("./pkg/fullcar.js");
    const params = window.fullcarState.scheduler.params();
    const { C } = fc.systemMatrices(params);
    return Object.fromEntries(fc.naturalModes(params).map((m) => {
      const phi = m.shape;
      let quadratic = 0;
      for (let i = 0; i < phi.length; i += 1) for (let j = 0; j < phi.length; j += 1) quadratic += phi[i] * C[i][j] * phi[j];
      return [m.id, quadratic / (2 * m.omega)];
    }));
  });
  const shown = await page.$$eval("#frequencies tr[data-damped-mode]", (rows) => rows.map((r) => [r.dataset.dampedMode, Number(r.querySelector(".zeta-modal").textContent), r.querySelector(".zeta-eigen").textContent]));
  assert.equal(shown.length, 7);
  for (const [id, modal, eigen] of shown) {
    assert.ok(Math.abs(modal - expected[id]) < 6e-4, `mode ${id}: shown ${modal}, φᵀCφ/2ω = ${expected[id]}`);
    assert.ok(Number.isFinite(Number(eigen)), `mode ${id} shows the eigenvalue's ζ`);
  }
  await context.close();
});

test("the simpler models are paired with the full-car mode of the same motion, not the nearest frequency", async () => {
  const { page, context } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  await page.locator("#reduced").scrollIntoViewIfNeeded();
  await page.waitForSelector("#reduced tr[data-model]");
  const pairs = await page.$$eval("#reduced tr[data-model]", (rows) => rows.reduce((out, r) => ({ ...out, [r.dataset.model]: [...(out[r.dataset.model] ?? []), r.dataset.pairs] }), {}));
  const names = await page.evaluate(() => Object.fromEntries([...document.querySelectorAll("#frequencies tr[data-mode]")].map((r) => [r.dataset.mode, r.querySelector(".mode-label").textContent.trim()])));
  const motion = (id) => names[id].replace(/^\d\.\d\s*/, "");
  // A quarter car's slow mode is the body's bounce, its fast one its axle's hop (paper, Fig. 1);
  // the bounce–pitch half car has exactly the full car's group-1 equations.
  assert.deepEqual(pairs.quarterFront.map(motion), ["body bounce", "front axle bounce"]);
  assert.deepEqual(pairs.quarterRear.map(motion), ["body bounce", "rear axle bounce"]);
  assert.deepEqual(pairs.halfPitch.map(motion), ["body bounce", "body pitch", "front axle bounce", "rear axle bounce"]);
  assert.deepEqual(pairs.halfRoll.slice(0, 2).map(motion).sort(), ["body bounce", "body roll"]);
  await context.close();
});

test("every line plot takes the focus and reads its values out as the arrow keys move", async () => {
  const { page, context } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  await page.locator("#frf").scrollIntoViewIfNeeded();
  await page.waitForSelector("#frf .plot canvas");
  const plot = page.locator("#frf .plot").first();
  await plot.focus();
  await page.keyboard.press("Home");
  const first = await page.locator("#frf .plot-readout").first().textContent();
  await page.keyboard.press("ArrowRight");
  const next = await page.locator("#frf .plot-readout").first().textContent();
  assert.match(first, /\d/, first);
  assert.notEqual(next, first, "the read-out moves with the arrow key");
  const unreachable = await page.$$eval(".plot", (plots) => plots.filter((p) => p.tabIndex !== 0 || !p.getAttribute("aria-describedby")).length);
  assert.equal(unreachable, 0, "every plot is in the tab order with its read-out");
  await context.close();
});
