// The served page in Chromium: it loads cleanly, shows the paper's frequencies, recomputes on a
// change, reports bad input at its field, round-trips its state through the URL hash, refuses a
// hostile hash without injecting anything, and shows one panel alone for embedding.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies, shownFrequencies, screenshot, SCREENSHOTS, parameterInput } from "./harness.mjs";

// The paper's printed natural frequencies (section 3), Hz: the expected values come from the paper,
// not from the code under test.
const PAPER = { group1: [1.795, 3.869, 11.29, 11.446], group2: [2.129, 18.873, 18.904] };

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

function assertClean(record, origin) {
  assert.deepEqual(record.pageErrors, [], "no uncaught exceptions");
  assert.deepEqual(record.consoleErrors, [], "no console errors");
  assert.deepEqual(record.failedRequests, [], "no failed requests");
  assert.deepEqual(record.foreignRequests, [], `no request leaves ${origin}`);
}

test("the page loads cleanly and shows the seven frequencies of the paper within 0.2 %", async () => {
  const origin = new URL(server.url).origin;
  const { page, context, record } = await openPage(browser, { allowedOrigin: origin });
  await page.goto(server.url, { waitUntil: "networkidle" });
  await waitForFrequencies(page);
  const shown = await shownFrequencies(page);
  for (const group of ["group1", "group2"]) {
    assert.equal(shown[group].length, PAPER[group].length, `${group} has ${PAPER[group].length} frequencies`);
    shown[group].forEach((f, i) => {
      const difference = Math.abs(f - PAPER[group][i]) / PAPER[group][i];
      assert.ok(difference < 0.002, `${group}[${i}] = ${f} Hz vs the paper's ${PAPER[group][i]} Hz (${(difference * 100).toFixed(3)} %)`);
    });
  }
  // Every section's figure mounted (none shows "unavailable").
  const unavailable = await page.$$eval(".figure-unavailable", (nodes) => nodes.map((n) => n.textContent));
  assert.deepEqual(unavailable, [], "every figure is available");
  await screenshot(page, "page-top");
  // Scroll through the whole page so every lazy figure draws, then check again for errors.
  for (const id of ["derivation", "matrices", "modes", "iteration", "reduced", "frf", "road", "transient"]) {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await page.waitForTimeout(250);
  }
  await page.waitForTimeout(800);
  await screenshot(page, "page-full", { fullPage: true });
  for (const id of SCREENSHOTS ? ["frequencies", "reduced", "frf", "road", "transient"] : []) {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await page.waitForTimeout(300);
    await screenshot(page.locator(`#${id}`), `panel-${id}`);
  }
  assertClean(record, origin);
  await context.close();
});

test("changing k2 changes the frequencies; invalid input is reported at the field and the last good numbers stay", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(server.url);
  await waitForFrequencies(page);
  const before = await shownFrequencies(page);
  const k2 = parameterInput(page, "k2");
  await k2.fill("60000");
  await page.waitForFunction((first) => Number(document.querySelector("#frequencies td.ours").textContent) !== first, before.group1[0]);
  const changed = await shownFrequencies(page);
  assert.notDeepEqual(changed, before, "the frequencies follow k2");
  assert.ok(changed.group1[0] > before.group1[0], "a stiffer front spring raises the bounce frequency");
  await page.waitForFunction(() => location.hash.includes("k2=60000"));

  // A value the solver refuses: a message naming the field, and the numbers of k2 = 60000 stay.
  await k2.fill("-5");
  const error = page.locator('#parameters .param-row[data-parameter="k2"] .field-error');
  await page.waitForFunction(() => document.querySelector('#parameters .param-row[data-parameter="k2"] .field-error').textContent.length > 0);
  const message = await error.textContent();
  assert.match(message, /k2/, "the message names the field");
  assert.equal(await k2.getAttribute("aria-invalid"), "true");
  await page.waitForTimeout(100);
  assert.deepEqual(await shownFrequencies(page), changed, "the last good results stay");
  await screenshot(page.locator('#parameters .param-row[data-parameter="k2"]'), "invalid-field");

  // An empty field is reported too, and fixing it clears the message.
  await k2.fill("");
  await page.waitForFunction(() => /k2/.test(document.querySelector('#parameters .param-row[data-parameter="k2"] .field-error').textContent));
  await k2.fill("50000");
  await page.waitForFunction(() => document.querySelector('#parameters .param-row[data-parameter="k2"] .field-error').textContent === "");
  await page.waitForFunction((first) => Number(document.querySelector("#frequencies td.ours").textContent) === first, before.group1[0]);
  assert.deepEqual(await shownFrequencies(page), before, "back to the paper's car");
  assertClean(record, new URL(server.url).origin);
  await context.close();
});

test("the hash round-trips: #k2=60000 sets the input and the frequencies", async () => {
  const first = await openPage(browser);
  await first.page.goto(server.url);
  await waitForFrequencies(first.page);
  const defaults = await shownFrequencies(first.page);
  await first.context.close();
  // A fresh page opened on the link, as a reader following it would.
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}#k2=60000&m3=1100`);
  await waitForFrequencies(page);
  assert.equal(await parameterInput(page, "k2").inputValue(), "60000");
  assert.equal(await parameterInput(page, "m3").inputValue(), "1100");
  const shown = await shownFrequencies(page);
  assert.notDeepEqual(shown, defaults, "the frequencies differ from the default car");
  // The page writes back only what differs from the preset, in the paper's names.
  await page.waitForTimeout(400);
  const hash = await page.evaluate(() => location.hash);
  assert.match(hash, /k2=60000/);
  assert.match(hash, /m3=1100/);
  assert.doesNotMatch(hash, /k1=/, "unchanged values stay out of the link");
  assert.equal(await page.locator("#banner").isHidden(), true, "a good hash raises no banner");
  // Editing the address bar's hash applies it without a reload.
  await page.evaluate(() => { location.hash = "#k2=70000"; });
  await page.waitForFunction(() => document.querySelector('#parameters input[type="number"][data-parameter="k2"]').value === "70000");
  assert.equal(await parameterInput(page, "m3").inputValue(), "1000", "values left out of the link return to the preset");
  assertClean(record, new URL(server.url).origin);
  await context.close();
});

test("a hostile hash is reported in a banner, not applied, and injects nothing", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}#m3=<img src=x onerror=alert(1)>&k2=60000&<b>bold</b>=1`);
  await waitForFrequencies(page);
  const banner = page.locator("#banner");
  await banner.waitFor({ state: "visible" });
  const text = await banner.textContent();
  assert.match(text, /m3/, "the banner names the field");
  assert.match(text, /not a number/);
  assert.equal(await page.locator("img[src='x'], #banner img, #banner b, body b:text('bold')").count(), 0, "no element was injected");
  assert.deepEqual(record.dialogs, [], "no script ran");
  assert.equal(await parameterInput(page, "m3").inputValue(), "1000", "m3 keeps the preset's value");
  assert.equal(await parameterInput(page, "k2").inputValue(), "60000", "the good part of the link is applied");
  // An out-of-range number is refused by the solver and reported the same way.
  await page.goto(`${server.url}#m3=-1`);
  await page.reload();
  await waitForFrequencies(page);
  await banner.waitFor({ state: "visible" });
  assert.match(await banner.textContent(), /m3/);
  assert.equal(await parameterInput(page, "m3").inputValue(), "1000");
  await screenshot(page, "hostile-hash");
  assert.equal(record.requests.some((url) => /\/x$/.test(url)), false, "the injected image was never requested");
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("the Content-Security-Policy admits the page's own scripts and wasm, and refuses an inline script", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  const response = await page.goto(server.url);
  await waitForFrequencies(page);
  const header = response.headers()["content-security-policy"] || "";
  assert.match(header, /script-src 'self' 'wasm-unsafe-eval'/, "the server sends the policy");
  const meta = await page.getAttribute('meta[http-equiv="Content-Security-Policy"]', "content");
  assert.match(meta, /script-src 'self' 'wasm-unsafe-eval'/, "the page carries it for static hosts too");
  const blocked = await page.evaluate(() => new Promise((resolve) => {
    document.addEventListener("securitypolicyviolation", (e) => resolve(e.violatedDirective), { once: true });
    const s = document.createElement("script");
    s.textContent = "window.__injected = true";
    document.head.append(s);
    setTimeout(() => resolve(null), 2000);
  }));
  assert.match(String(blocked), /^script-src/, "the inline script was refused by the policy");
  assert.equal(await page.evaluate(() => window.__injected), undefined, "and did not run");
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("?panel=modes shows that panel alone, sized for an iframe", async () => {
  const { page, context, record } = await openPage(browser, { viewport: { width: 720, height: 560 }, allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}?panel=modes#k2=60000`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true");
  await page.waitForTimeout(600);
  const shown = await page.$$eval("section.panel", (sections) => sections.filter((s) => s.offsetParent !== null).map((s) => s.dataset.panel));
  assert.deepEqual(shown, ["modes"], "only the modes panel is visible");
  assert.equal(await page.locator(".site-header").isVisible(), false, "no page header in an embed");
  const width = await page.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(width <= 720, `no horizontal overflow (${width}px)`);
  await screenshot(page, "embed-modes");
  for (const panel of ["frequencies", "frf", "parameters"]) {
    await page.goto(`${server.url}?panel=${panel}`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true");
    await page.waitForTimeout(500);
    const visible = await page.$$eval("section.panel", (sections) => sections.filter((s) => s.offsetParent !== null).map((s) => s.dataset.panel));
    assert.deepEqual(visible, [panel]);
    await screenshot(page, `embed-${panel}`);
  }
  assertClean(record, new URL(server.url).origin);
  await context.close();
});

test("dark theme, phone width and the theme toggle render without errors", async () => {
  const origin = new URL(server.url).origin;
  const dark = await openPage(browser, { colorScheme: "dark", allowedOrigin: origin });
  await dark.page.goto(server.url);
  await waitForFrequencies(dark.page);
  await dark.page.locator("#frf").scrollIntoViewIfNeeded();
  await dark.page.waitForTimeout(800);
  await screenshot(dark.page, "dark-frf");
  const background = await dark.page.evaluate(() => getComputedStyle(document.body).backgroundColor);
  assert.notEqual(background, "rgb(245, 245, 240)", "the dark theme applies");
  await dark.page.click("#theme-toggle"); // auto → light
  await dark.page.waitForTimeout(300);
  assert.equal(await dark.page.evaluate(() => document.documentElement.dataset.theme), "light");
  assertClean(dark.record, origin);
  await dark.context.close();

  const phone = await openPage(browser, { viewport: { width: 390, height: 844 }, allowedOrigin: origin });
  await phone.page.goto(server.url);
  await waitForFrequencies(phone.page);
  await screenshot(phone.page, "phone-top");
  const overflow = await phone.page.evaluate(() => document.documentElement.scrollWidth - window.innerWidth);
  assert.ok(overflow <= 1, `no horizontal scrolling on a phone (${overflow}px too wide)`);
  await phone.page.locator("#frf").scrollIntoViewIfNeeded();
  await phone.page.waitForTimeout(600);
  await screenshot(phone.page, "phone-frf");
  assertClean(phone.record, origin);
  await phone.context.close();
});

test("the pause control exposes state.ui.paused and is keyboard-operable", async () => {
  const { page, context } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  const pause = page.locator("#pause-toggle");
  await pause.focus();
  await page.keyboard.press("Enter");
  assert.equal(await pause.getAttribute("aria-pressed"), "true");
  assert.equal(await page.evaluate(() => window.fullcarState.ui.paused), true);
  await page.keyboard.press("Space");
  assert.equal(await page.evaluate(() => window.fullcarState.ui.paused), false);
  // Every parameter input has an accessible label.
  const unlabelled = await page.$$eval("#parameters input", (inputs) => inputs.filter((i) => !(i.labels?.length || i.getAttribute("aria-label"))).map((i) => i.outerHTML));
  assert.deepEqual(unlabelled, []);
  await context.close();
});

test("the mode view's phase scrubber pauses the animation and redraws the car at the chosen instant", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}#modes`);
  await waitForFrequencies(page);
  const scrubber = page.locator("#modes .fig-phase input[type=range]");
  await scrubber.waitFor();
  const canvas = page.locator("#modes canvas").first();
  const picture = () => canvas.evaluate((c) => c.toDataURL());
  // Mode 1 at ωt = 0° and 180°: opposite extremes of the shape, so the drawings differ; 0° again
  // gives the first drawing back.
  await page.locator("#modes .fig-mode-button").first().click();
  const setPhase = async (degrees) => {
    await scrubber.evaluate((input, value) => {
      input.value = String(value);
      input.dispatchEvent(new Event("input", { bubbles: true }));
    }, degrees);
    await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => requestAnimationFrame(resolve))));
  };
  await setPhase(0);
  const atZero = await picture();
  assert.match(await page.locator("#modes .fig-play").textContent(), /Play/, "scrubbing pauses the animation");
  await setPhase(180);
  assert.equal(await page.locator("#modes .fig-phase-out").textContent(), "180°");
  assert.notEqual(await picture(), atZero, "the car moved");
  await setPhase(0);
  assert.equal(await picture(), atZero, "the same instant draws the same picture");
  assertClean(record, new URL(server.url).origin);
  await context.close();
});

test("a link carries a composed transient input, and editing it writes the link", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}#case=custom&input=bump&bump=1.2,0.05,30,right,pulse&T=3`);
  await waitForFrequencies(page);
  await page.locator("#transient").scrollIntoViewIfNeeded();
  const run = () => page.evaluate(() => {
    const r = window.fullcarState.results.transient;
    if (!r) return null;
    const peak = (a) => a.reduce((m, v) => Math.max(m, Math.abs(v)), 0);
    return { end: r.time[r.time.length - 1], y1: peak(r.road.y1), y2: peak(r.road.y2), y3: peak(r.road.y3) };
  });
  await page.waitForFunction(() => window.fullcarState.results.transient);
  // A 5 cm block under the right wheels only, for the 3 s the link asks for.
  assert.deepEqual(await run(), { end: 3, y1: 0.05, y2: 0, y3: 0.05 });
  const height = page.getByLabel("Height (negative: a hole) (m)");
  assert.equal(await height.inputValue(), "0.05");
  assert.equal(await page.locator("#banner").isHidden(), true, "a good link raises no banner");
  await height.fill("0.06");
  await page.waitForFunction(() => location.hash.includes("bump=1.2,0.06,30,right,pulse"));
  await page.waitForFunction(() => Math.abs(Math.max(...window.fullcarState.results.transient.road.y1) - 0.06) < 1e-12);
  assertClean(record, new URL(server.url).origin);
  await context.close();
});

test("a link carries the frequency response's wheel phases: front wheels in opposition excite roll", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  const peakRoll = () => page.evaluate(() => {
    const r = window.fullcarState.results.frf;
    return r ? Math.max(...Array.from(r.amplitude.gamma1).filter(Number.isFinite)) : null;
  });
  // In phase, the two front wheels lift the axle without rolling it (the car is symmetric).
  await page.goto(`${server.url}#drive=y1,y2&frfq=magnitude`);
  await waitForFrequencies(page);
  await page.locator("#frf").scrollIntoViewIfNeeded();
  await page.waitForFunction(() => window.fullcarState.results.frf);
  assert.ok((await peakRoll()) < 1e-9, "no front-axle roll in phase");
  // The same link with the left wheel at 180° rolls the front axle; the table shows the phase.
  await page.evaluate(() => { location.hash = "#drive=y1,y2&frfq=magnitude&phase=0,180,0,0&fmax=30"; });
  await page.waitForFunction(() => window.fullcarState.results.frf && Math.max(...Array.from(window.fullcarState.results.frf.amplitude.gamma1)) > 1e-3);
  assert.equal(await page.getByLabel("y2 phase in degrees").inputValue(), "180");
  assert.equal(await page.evaluate(() => window.fullcarState.ui.frf.fMax), 30);
  assert.equal(await page.locator("#banner").isHidden(), true);
  assertClean(record, new URL(server.url).origin);
  await context.close();
});

test("every view setting a link can carry comes back in the link the page writes", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  const view = [
    "drive=y1,y2", "amp=12,10,10,10", "phase=0,180,0,0", "fmax=30", "frfq=magnitude", "frfx=log", "frfy=log",
    "wavelength=5", "tracks=antiPhase", "case=custom", "method=rk4", "T=3", "dt=0.0005", "input=iso", "iso=E,90,7",
  ];
  await page.goto(`${server.url}#k2=60000&${view.join("&")}`);
  await waitForFrequencies(page);
  assert.equal(await page.locator("#banner").isHidden(), true, "the link is accepted whole");
  // Mount the figures that own these settings, then change the car so the page writes its link.
  for (const id of ["frf", "road", "transient"]) {
    await page.locator(`#${id}`).scrollIntoViewIfNeeded();
    await page.locator(`#${id} .figure-host > *:not(.figure-loading)`).first().waitFor();
  }
  await parameterInput(page, "k2").fill("61000");
  await page.waitForFunction(() => location.hash.includes("k2=61000"));
  const written = new Set((await page.evaluate(() => location.hash)).slice(1).split("&").map(decodeURIComponent));
  for (const pair of view) assert.ok(written.has(pair), `the page's link lost ${pair}: #${[...written].join("&")}`);
  assertClean(record, new URL(server.url).origin);
  await context.close();
});
