// A path a student can follow, checked in Chromium: the "Start here" list in the navigation's order,
// each panel of the path with its "Try this" and a link to the next, a navigation that stays at hand
// and marks where the reader is (a bar on a laptop, a menu on a phone), "Try it" buttons that change
// the car and undo it, parameter groups that fold (the extensions until used, everything on a phone)
// and sliders whose one pixel is about 1 % of the value.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies, parameterInput, screenshot, mountEverything } from "./harness.mjs";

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

const LAPTOP = { width: 1400, height: 900 };
const PHONE = { width: 390, height: 844 };

function assertClean(record) {
  assert.deepEqual(record.pageErrors, [], "no page errors");
  assert.deepEqual(record.consoleErrors, [], "no console errors");
  assert.deepEqual(record.failedRequests, [], "no failed requests");
}

/** Open the page (reduced motion: jumps are instant) and wait until it is ready. */
async function open(url, viewport = LAPTOP) {
  const opened = await openPage(browser, { viewport, reducedMotion: "reduce", allowedOrigin: new URL(server.url).origin });
  await opened.page.goto(url);
  await opened.page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 60000 });
  await opened.page.waitForFunction(() => document.querySelectorAll(".lesson-next").length > 0, null, { timeout: 20000 });
  return opened;
}

test("the Start here list follows the navigation; every panel of the path has a Try this and ends with a link to the next", async () => {
  const { page, context, record } = await open(server.url);
  const facts = await page.evaluate(() => {
    const nav = [...document.querySelectorAll(".site-nav li")].map((li) => ({ id: li.querySelector("a").getAttribute("href").slice(1), aside: li.classList.contains("aside") }));
    const path = [...document.querySelectorAll(".lesson-path > li > a:first-child")].map((a) => a.getAttribute("href").slice(1));
    const sections = Object.fromEntries(nav.map(({ id }) => {
      const section = document.getElementById(id);
      const next = section.querySelector(":scope > .lesson-next a");
      const tryThis = section.querySelector(".panel-header .try-this");
      return [id, {
        next: next ? next.getAttribute("href").slice(1) : null,
        last: section.lastElementChild === section.querySelector(":scope > .lesson-next"),
        tryThis: tryThis ? tryThis.querySelector("p").textContent : null,
        expectation: tryThis?.querySelector("details p")?.textContent ?? null,
      }];
    }));
    const order = [...document.querySelectorAll("main section[id]")].map((s) => s.id);
    return { nav, path, sections, order };
  });
  const mainPath = facts.nav.filter((entry) => !entry.aside).map((entry) => entry.id);
  assert.deepEqual(["intro", ...facts.path], mainPath, "Start here lists the navigation's path (its side trips apart)");
  // The page reads in the lesson's order: the sections stand in the navigation's order.
  assert.deepEqual(facts.order.filter((id) => facts.nav.some((entry) => entry.id === id)), facts.nav.map((entry) => entry.id), "the sections stand in the navigation's order");
  for (const [index, { id, aside }] of facts.nav.entries()) {
    const next = facts.nav.slice(index + 1).find((entry) => !entry.aside)?.id ?? null;
    assert.equal(facts.sections[id].next, next, `${id} leads to ${next}`);
    if (next) assert.ok(facts.sections[id].last, `${id}'s link to the next section is its last element`);
    if (id === "intro" || id === "builder" || id === "glossary") continue;
    assert.match(facts.sections[id].tryThis ?? "", /^Try this: \S/, `${id} has a Try this (${aside ? "side trip" : "path"})`);
    assert.ok((facts.sections[id].expectation ?? "").length > 40, `${id}'s Try this says what to expect`);
  }
  assertClean(record);
  await context.close();
});

test("on a laptop the navigation stays at the top from every section and marks the one being read", { timeout: 240000 }, async () => {
  const { page, context, record } = await open(server.url);
  await mountEverything(page);
  const ids = await page.$$eval(".site-nav li a", (links) => links.map((a) => a.getAttribute("href").slice(1)));
  for (const id of ids) {
    await page.locator(`.site-nav a[href="#${id}"]`).click();
    await page.waitForFunction((name) => document.querySelector(".site-nav a[aria-current]")?.getAttribute("href") === `#${name}`, id, { timeout: 10000 });
    const where = await page.evaluate((name) => {
      const nav = document.querySelector(".site-nav").getBoundingClientRect();
      return { navTop: nav.top, navBottom: nav.bottom, sectionTop: document.getElementById(name).getBoundingClientRect().top, current: document.querySelectorAll(".site-nav a[aria-current]").length };
    }, id);
    // At the page's top the bar sits under the title; from the first section on, at the top.
    if (id === "intro") assert.ok(where.navTop >= 0 && where.navBottom < 200, `the navigation is in view at ${id}`);
    else assert.equal(where.navTop, 0, `the navigation is at the top at ${id}`);
    assert.equal(where.current, 1, "one link is current");
    assert.ok(where.sectionTop >= where.navBottom - 1, `${id} starts below the navigation (${where.sectionTop} ≥ ${where.navBottom})`);
  }
  // The address keeps the place (and the car) after a jump.
  assert.match(await page.evaluate(() => location.hash), /^#glossary/);
  assertClean(record);
  await context.close();
});

test("on a phone the navigation is a menu that names the section being read", async () => {
  const { page, context, record } = await open(server.url, PHONE);
  const toggle = page.locator(".site-nav .nav-toggle");
  assert.ok(await toggle.isVisible(), "a menu button");
  assert.equal(await page.locator("#nav-list").isVisible(), false, "the list is folded");
  assert.equal(await toggle.getAttribute("aria-expanded"), "false");
  await toggle.click();
  assert.equal(await toggle.getAttribute("aria-expanded"), "true");
  assert.ok(await page.locator("#nav-list").isVisible(), "the list opens");
  const box = await page.locator("#nav-list").boundingBox();
  assert.ok(box.x >= 0 && box.x + box.width <= PHONE.width, "the menu fits the phone");
  await page.locator('#nav-list a[href="#frequencies"]').click();
  assert.equal(await page.locator("#nav-list").isVisible(), false, "a chosen section closes the menu");
  await page.waitForFunction(() => /Frequencies/.test(document.querySelector(".nav-current").textContent), null, { timeout: 10000 });
  const navTop = await page.evaluate(() => document.querySelector(".site-nav").getBoundingClientRect().top);
  assert.equal(navTop, 0, "the menu button stays at the top");
  // Escape closes it from the keyboard and gives the focus back to the button.
  await toggle.focus();
  await page.keyboard.press("Enter");
  assert.ok(await page.locator("#nav-list").isVisible());
  await page.keyboard.press("Escape");
  assert.equal(await page.locator("#nav-list").isVisible(), false);
  assert.equal(await page.evaluate(() => document.activeElement.classList.contains("nav-toggle")), true);
  await screenshot(page, "path-phone-menu");
  assertClean(record);
  await context.close();
});

test("a Try it button changes the car as its prompt says, and undoes it", async () => {
  const { page, context, record } = await open(`${server.url}#frequencies`);
  await waitForFrequencies(page);
  const button = page.locator('#frequencies .try-apply[data-try="k2=60000"]');
  const rank13 = () => page.$eval('#frequencies tr[data-mode="1.3"] td', (cell) => cell.textContent.trim());
  // Paper, section 3 (DOMAIN.md): mode 1.3 is the front axle's bounce for the paper's car.
  assert.match(await rank13(), /front axle bounce/);
  await button.click();
  await page.waitForFunction(() => document.querySelector('#parameters input[type="number"][data-parameter="k2"]').value === "60000", null, { timeout: 10000 });
  // Stiffer front springs lift the front axle's bounce past the rear's: 1.3 is now the rear axle (issue's k2 = 60000 case).
  await page.waitForFunction(() => /rear axle bounce/.test(document.querySelector('#frequencies tr[data-mode="1.3"] td').textContent), null, { timeout: 10000 });
  assert.equal(await button.textContent(), "Undo");
  await page.waitForFunction(() => /k2=60000/.test(location.hash), null, { timeout: 5000 });
  await button.click();
  await page.waitForFunction(() => document.querySelector('#parameters input[type="number"][data-parameter="k2"]').value === "50000", null, { timeout: 10000 });
  assert.match(await rank13(), /front axle bounce/);
  assert.equal(await button.textContent(), "Try it");
  assertClean(record);
  await context.close();
});

test("the parameters fold: the extensions until the car uses them, every group on a phone", async () => {
  const { page, context, record } = await open(server.url);
  const groups = () => page.$$eval(".param-group-details", (list) => list.map((d) => ({ title: d.querySelector(".group-title").textContent, open: d.open, state: d.querySelector(".group-state").textContent, count: d.querySelectorAll(".param-row").length })));
  const laptop = await groups();
  const paper = laptop.filter((g) => !/bars|centre line|seat|extensions/i.test(g.title));
  assert.equal(paper.reduce((n, g) => n + g.count, 0), 16, "the paper's sixteen parameters in the first groups");
  assert.ok(paper.every((g) => g.open), "the paper's groups are open on a laptop");
  assert.ok(laptop.filter((g) => !paper.includes(g)).every((g) => !g.open && /off/.test(g.state)), "each extension is folded and says it is off");
  // A seat in the link: its group opens and says so; the others stay folded.
  await page.goto(`${server.url}#ms=80`);
  await page.waitForFunction(() => [...document.querySelectorAll(".param-group-details")].some((d) => /seat/.test(d.textContent) && d.open), null, { timeout: 10000 });
  const seat = (await groups()).find((g) => /seat/.test(g.title));
  assert.match(seat.state, /on/);
  assert.match(seat.state, /1 changed/);
  assert.ok((await groups()).filter((g) => /bars/.test(g.title)).every((g) => !g.open));
  await context.close();
  assertClean(record);

  const phone = await open(server.url, PHONE);
  const folded = await phone.page.$$eval(".param-group-details", (list) => list.every((d) => !d.open));
  assert.ok(folded, "every group folded on a phone");
  const sidebar = await phone.page.$eval(".sidebar", (s) => s.getBoundingClientRect().height);
  assert.ok(sidebar < 700, `the car's panel is under one phone screen (${Math.round(sidebar)} px)`);
  // A group opens at a tap on its heading.
  await phone.page.locator(".param-group-details summary", { hasText: "Stiffness" }).click();
  assert.ok(await parameterInput(phone.page, "k2").isVisible());
  assertClean(phone.record);
  await phone.context.close();
});

test("a slider's pixel moves the value by at most 1 %, and the slider re-centres when it is let go", async () => {
  const { page, context, record } = await open(server.url);
  await waitForFrequencies(page);
  const slider = page.locator('#parameters input[type="range"][data-parameter="k2"]');
  const k2 = () => page.$eval('#parameters input[type="number"][data-parameter="k2"]', (input) => Number(input.value));
  const width = (await slider.boundingBox()).width;
  assert.equal(Number(await slider.inputValue()), 500, "the preset's value in the middle");
  const slide = (position) => slider.evaluate((s, p) => {
    s.dispatchEvent(new PointerEvent("pointerdown", { bubbles: true }));
    s.value = String(p);
    s.dispatchEvent(new Event("input", { bubbles: true }));
    s.dispatchEvent(new Event("change", { bubbles: true }));
  }, position);
  // From the middle to the right end: half the slider's width in pixels.
  await slide(1000);
  await page.waitForFunction(() => Number(document.querySelector('#parameters input[type="number"][data-parameter="k2"]').value) > 50000, null, { timeout: 10000 });
  const first = await k2();
  const perPixel = (first / 50000) ** (2 / width) - 1;
  assert.ok(perPixel <= 0.0101, `one pixel moves k2 by ${(100 * perPixel).toFixed(2)} % (${Math.round(width)} px)`);
  assert.equal(Number(await slider.inputValue()), 500, `re-centred on ${first} N/m`);
  await slide(1000);
  await page.waitForFunction((was) => Number(document.querySelector('#parameters input[type="number"][data-parameter="k2"]').value) > was * 1.05, first, { timeout: 10000 });
  // A value typed beyond the slider's reach moves its range with it.
  await parameterInput(page, "k2").fill("10000");
  await parameterInput(page, "k2").press("Enter");
  await page.waitForFunction(() => document.querySelector('#parameters input[type="range"][data-parameter="k2"]').value === "500", null, { timeout: 10000 });
  assertClean(record);
  await context.close();
});
