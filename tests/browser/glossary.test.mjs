// The glossary in Chromium: the terms each marked somewhere on the full page and at most
// once per panel; a term's popover shown on keyboard focus, on hover and on a tap on a phone, hidden
// by Escape, inside a 390 px viewport and never over its term; the Glossary section listing every
// term alphabetically and reached by the keyboard; the marks back after a parameter change
// re-renders a panel; "touch" for "hover" on a touch screen; an embedded panel with popovers but no
// list; the print (no popover, the list and the terms kept); no serious axe violation.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies, parameterInput, screenshot, mountEverything, seriousViolations, AXE_TAGS } from "./harness.mjs";

const PHONE = { width: 390, height: 844 };

// The terms the page must explain (issue 26, "A glossary"), by their ids in lib/glossary.js.
const REQUIRED = {
  wk: /^Wk$/, "iso-2631-1": /^ISO 2631(-1)?$/, "iso-8608": /^(ISO 8608|Gd\(n0\)|Gd\(n₀\))$/, psd: /^(PSDs?|power spectral densit(y|ies))$/i,
  vdv: /^(VDV|vibration dose values?)$/i, rk4: /^(RK4|Runge.Kutta)$/, "matrix-exponential": /^(matrix exponential|exact discretisation|exact method)$/i,
  "s-over-2pi": /^\|s\|\/2π$/, "modal-damping-ratio": /^modal (damping ratio|ζ)$/i, "mass-normalised": /^mass-normalised$/i,
  sweeping: /^sweeping$/i, ym: /^ym1?$/,
};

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

/** Mount every panel (the harness's sweep) and wait for the marks of the required terms. */
async function mountAndMark(page) {
  await mountEverything(page, { timeout: 90000 });
  await page.waitForFunction((ids) => ids.every((id) => document.querySelector(`.term[data-term="${id}"]`)), Object.keys(REQUIRED), { timeout: 30000 }).catch(() => {});
}

/** The popover as the reader sees it: shown or not, its box and text. */
function popoverState(page) {
  return page.evaluate(() => {
    const box = document.querySelector(".glossary-popover");
    if (!box || box.hidden || getComputedStyle(box).display === "none") return { shown: false };
    const r = box.getBoundingClientRect();
    return { shown: true, left: r.left, top: r.top, right: r.right, bottom: r.bottom, text: box.textContent, width: document.documentElement.clientWidth, height: innerHeight };
  });
}

/** The on-screen box of the term marked `id` in `panel` (waiting for it while a figure rewrites its sentence). */
async function termBox(page, panel, id) {
  const handle = await page.waitForFunction((selector) => {
    const term = document.querySelector(selector);
    const r = term?.getBoundingClientRect();
    return r && { left: r.left, top: r.top, right: r.right, bottom: r.bottom };
  }, `#${panel} .term[data-term="${id}"]`, { timeout: 10000 });
  return handle.jsonValue();
}

const overlaps = (a, b) => a.left < b.right && b.left < a.right && a.top < b.bottom && b.top < a.bottom;

/** The glossary's own text for a term, as lib/glossary.js holds it. */
async function definition(id) {
  const { GLOSSARY } = await import("../../www/lib/glossary.js");
  return GLOSSARY.find((entry) => entry.id === id);
}

test("every required term is marked on the full page, at most once per panel, and the Glossary lists every term alphabetically", { timeout: 240000 }, async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  await mountAndMark(page);
  const marks = await page.$$eval("section.panel[data-panel] .term", (terms) => terms.map((t) => ({ panel: t.closest("section.panel").dataset.panel, id: t.dataset.term, text: t.textContent, inside: Boolean(t.closest(".katex, svg, button, a, input, select, option, code")) })));
  for (const [id, form] of Object.entries(REQUIRED)) {
    const found = marks.filter((m) => m.id === id);
    assert.ok(found.length > 0, `${id} is marked somewhere (marks: ${marks.map((m) => m.id).join(" ")})`);
    for (const m of found) assert.match(m.text, form, `${id} in ${m.panel} marks “${m.text}”`);
  }
  const perPanel = new Map();
  for (const m of marks) {
    const key = `${m.panel} ${m.id}`;
    perPanel.set(key, (perPanel.get(key) ?? 0) + 1);
    assert.equal(m.inside, false, `${m.id} in ${m.panel} sits inside a control, a link, math or code`);
  }
  for (const [key, count] of perPanel) assert.equal(count, 1, `${key} is marked ${count} times`);
  // Each mark is the first appearance in its panel: no earlier text node of the panel (outside
  // controls, math and drawings) holds the same words.
  const early = await page.evaluate(() => {
    const problems = [];
    for (const mark of document.querySelectorAll("section.panel[data-panel] .term")) {
      const panel = mark.closest("section.panel");
      const words = mark.textContent;
      if (words.length < 4) continue; // short symbols (Wk, ym) may stand inside longer words
      const walker = document.createTreeWalker(panel, NodeFilter.SHOW_TEXT);
      for (let node = walker.nextNode(); node; node = walker.nextNode()) {
        if (mark.contains(node)) break;
        if (node.parentElement.closest("details:not([open]), button, a, input, select, option, textarea, summary, .katex, svg, code, h1, h2, [hidden], [aria-live], [role], .uplot, .term, .visually-hidden, .fig-sr-only")) continue;
        if (new RegExp(`(^|[^\\p{L}])${words.replace(/[|()\\/.*+?[\]{}^$]/g, "\\$&")}([^\\p{L}]|$)`, "u").test(node.data)) {
          problems.push(`${panel.dataset.panel}: “${words}” appears before its mark in “${node.data.slice(0, 60)}”`);
          break;
        }
      }
    }
    return problems;
  });
  assert.deepEqual(early, []);

  // The Glossary: a section before the footer, a <dl> of every term in alphabetical order, each with an id and a definition.
  const { GLOSSARY } = await import("../../www/lib/glossary.js");
  const list = await page.evaluate(() => {
    const section = document.getElementById("glossary");
    const footer = document.querySelector("main#main footer.site-footer");
    return {
      beforeFooter: Boolean(section && footer && section.nextElementSibling === footer),
      heading: section?.querySelector("h2")?.textContent,
      entries: [...(section?.querySelectorAll("dl > div") ?? [])].map((d) => ({ id: d.id, term: d.querySelector("dt")?.textContent ?? "", text: d.querySelector("dd")?.textContent ?? "" })),
    };
  });
  assert.ok(list.beforeFooter, "the Glossary section stands just before the footer");
  assert.equal(list.heading, "Glossary");
  assert.equal(list.entries.length, GLOSSARY.length);
  for (const entry of GLOSSARY) {
    const shown = list.entries.find((e) => e.id === `glossary-${entry.id}`);
    assert.ok(shown, `${entry.id} has an entry`);
    assert.ok(shown.text.replace(/\s/g, "").includes(entry.text.replace(/_/g, "").replace(/\s/g, "")), `${entry.id}'s definition is listed`);
    assert.ok(entry.text.length > 40 && entry.text.split(/(?<=[.!?])\s+(?=[A-Z])/).length <= 3, `${entry.id}: one to three sentences`);
  }
  const keys = list.entries.map((e) => e.term.toLowerCase().replace(/[^\p{L}\p{N} ]/gu, ""));
  for (let k = 1; k < keys.length; k += 1) assert.ok(keys[k - 1] <= keys[k], `“${list.entries[k - 1].term}” before “${list.entries[k].term}”`);
  for (const id of Object.keys(REQUIRED)) assert.ok(list.entries.some((e) => e.id === `glossary-${id}`), `${id} is in the list`);
  // Each entry names the panels where its term is marked.
  const where = await page.$eval("#glossary-sweeping .glossary-where", (p) => [...p.querySelectorAll("a")].map((a) => a.getAttribute("href")));
  assert.ok(where.includes("#iteration"), `sweeping is found in the iteration panel: ${where}`);
  await page.locator("#glossary").scrollIntoViewIfNeeded();
  await screenshot(page, "glossary-list");
  assert.deepEqual([...record.pageErrors, ...record.consoleErrors], []);
  await context.close();
});

test("keyboard: Tab reaches a term and shows its definition, Escape hides it, and the popover's link leads into the Glossary", { timeout: 180000 }, async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 60000 });
  await page.locator("#frequencies").scrollIntoViewIfNeeded();
  await page.waitForSelector('#frequencies .term[data-term="s-over-2pi"]', { timeout: 30000 });
  // Tab from the last control before the term until the term has the focus.
  await page.$eval('#frequencies .term[data-term="s-over-2pi"]', (term) => {
    const tabbable = [...document.querySelectorAll("a[href], button, input, select, [tabindex='0']")].filter((n) => n.getClientRects().length && (n.compareDocumentPosition(term) & Node.DOCUMENT_POSITION_FOLLOWING));
    tabbable.at(-1).focus();
  });
  let focused = null;
  for (let k = 0; k < 40 && focused !== "s-over-2pi"; k += 1) {
    await page.keyboard.press("Tab");
    focused = await page.evaluate(() => document.activeElement?.dataset?.term ?? null);
  }
  assert.equal(focused, "s-over-2pi", "Tab reaches the term");
  const entry = await definition("s-over-2pi");
  let shown = await popoverState(page);
  assert.ok(shown.shown, "focus shows the popover");
  assert.ok(shown.text.replace(/\s/g, "").includes(entry.text.replace(/_/g, "").replace(/\s/g, "")), shown.text);
  // Screen readers get the definition as the term's description.
  const description = await page.evaluate(() => { const t = document.activeElement; return document.getElementById(t.getAttribute("aria-describedby"))?.textContent; });
  assert.equal(description, entry.text);
  assert.ok(!overlaps(shown, await termBox(page, "frequencies", "s-over-2pi")), "the popover leaves the term in view");
  await page.keyboard.press("Escape");
  assert.equal((await popoverState(page)).shown, false, "Escape hides it");
  assert.equal(await page.evaluate(() => document.activeElement?.dataset?.term), "s-over-2pi", "the focus stays on the term");
  // Enter keeps it open; Tab goes into it, to its link; Enter on the link moves to the term's entry in the list.
  await page.keyboard.press("Enter");
  shown = await popoverState(page);
  assert.ok(shown.shown, "Enter shows it");
  assert.equal(await page.$eval('#frequencies .term[data-term="s-over-2pi"]', (t) => t.getAttribute("aria-expanded")), "true");
  await page.keyboard.press("Tab");
  assert.equal(await page.evaluate(() => document.activeElement?.className), "glossary-popover-link");
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => document.activeElement?.id === "glossary-s-over-2pi", null, { timeout: 5000 });
  await page.waitForFunction(() => { const r = document.getElementById("glossary-s-over-2pi").getBoundingClientRect(); return r.top >= 0 && r.bottom <= innerHeight; }, null, { timeout: 5000 });
  assert.equal((await popoverState(page)).shown, false, "the popover closes on the way");
  await page.keyboard.press("Tab");
  assert.ok(await page.evaluate(() => Boolean(document.activeElement?.closest("#glossary"))), "Tab goes on inside the Glossary");
  // And the Glossary is in the Tab order after the last panel.
  await page.$eval("#glossary", (section) => {
    const tabbable = [...document.querySelectorAll("a[href], button, input, select, textarea, summary, [tabindex='0']")].filter((n) => n.getClientRects().length && (n.compareDocumentPosition(section) & Node.DOCUMENT_POSITION_FOLLOWING) && !section.contains(n));
    tabbable.at(-1).focus();
  });
  await page.keyboard.press("Tab");
  assert.ok(await page.evaluate(() => Boolean(document.activeElement?.closest("#glossary"))), `Tab from the last panel enters the Glossary (${await page.evaluate(() => document.activeElement?.outerHTML.slice(0, 80))})`);
  assert.deepEqual([...record.pageErrors, ...record.consoleErrors], []);
  await context.close();
});

test("hover shows a term's definition beside it, and leaving hides it", { timeout: 180000 }, async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 60000 });
  await page.locator("#iteration").scrollIntoViewIfNeeded();
  const term = page.locator('#iteration .term[data-term="sweeping"]');
  await term.waitFor({ timeout: 30000 });
  await term.hover();
  await page.waitForFunction(() => !document.querySelector(".glossary-popover").hidden, null, { timeout: 3000 });
  const shown = await popoverState(page);
  assert.match(shown.text, /Sweeping/);
  assert.match(shown.text, /mass-orthogonally/);
  assert.ok(!overlaps(shown, await termBox(page, "iteration", "sweeping")), "the popover does not cover the term");
  await page.waitForTimeout(300);
  await screenshot(page, "glossary-hover");
  // The pointer may move onto the popover without losing it, and away to hide it.
  await page.mouse.move((shown.left + shown.right) / 2, (shown.top + shown.bottom) / 2, { steps: 4 });
  await page.waitForTimeout(500);
  assert.ok((await popoverState(page)).shown, "the popover stays while the pointer is over it");
  await page.mouse.move(5, 5, { steps: 4 });
  await page.waitForFunction(() => document.querySelector(".glossary-popover").hidden, null, { timeout: 3000 });
  assert.deepEqual([...record.pageErrors, ...record.consoleErrors], []);
  await context.close();
});

test("on a phone: the instructions say touch, a tap shows the definition inside the 390 px viewport, a tap elsewhere hides it", { timeout: 240000 }, async () => {
  const context = await browser.newContext({ viewport: PHONE, hasTouch: true, isMobile: true, deviceScaleFactor: 2 });
  const page = await context.newPage();
  const errors = [];
  page.on("console", (m) => { if (m.type() === "error") errors.push(m.text()); });
  page.on("pageerror", (e) => errors.push(e.message));
  await page.goto(server.url);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 60000 });
  assert.ok(await page.evaluate(() => matchMedia("(hover: none)").matches), "the context is a touch-primary device");
  // The instructions the figures write for a mouse, as they read on a touch screen.
  for (const [panel, selector, touch] of [["frf", ".note", /Touch a plot to read values/], ["transient", ".interaction-hint", /Touch a plot to read values/], ["matrices", ".interaction-hint", /Tap or focus an entry/]]) {
    await page.locator(`#${panel}`).scrollIntoViewIfNeeded();
    await page.waitForFunction(([p, s, source]) => [...document.querySelectorAll(`#${p} ${s}`)].some((n) => new RegExp(source).test(n.textContent)), [panel, selector, touch.source], { timeout: 60000 });
    const text = await page.$eval(`#${panel}`, (section) => section.textContent);
    assert.doesNotMatch(text, /\bHover\b|\bhover\b|double-click/, `${panel} says nothing of hovering`);
  }
  // Tap terms across the page, near either edge of the screen: each popover fits the viewport and leaves its term uncovered.
  const cases = [["frf", "ym"], ["transient", "rk4"], ["frequencies", "s-over-2pi"], ["iteration", "sweeping"], ["measured", "vdv"], ["modes", "mass-normalised"]];
  for (const [panel, id] of cases) {
    await page.locator(`#${panel}`).scrollIntoViewIfNeeded();
    const term = page.locator(`#${panel} .term[data-term="${id}"]`);
    await term.waitFor({ timeout: 60000 });
    await term.scrollIntoViewIfNeeded();
    await term.tap();
    await page.waitForFunction(() => !document.querySelector(".glossary-popover").hidden, null, { timeout: 3000 });
    const shown = await popoverState(page);
    const entry = await definition(id);
    assert.ok(shown.text.replace(/\s/g, "").includes(entry.text.replace(/_/g, "").replace(/\s/g, "")), `${id}: ${shown.text}`);
    assert.ok(shown.left >= 0 && shown.right <= PHONE.width && shown.top >= 0 && shown.bottom <= PHONE.height, `${id}'s popover inside the viewport: ${JSON.stringify(shown)}`);
    assert.ok(!overlaps(shown, await termBox(page, panel, id)), `${id}'s popover leaves the term uncovered`);
    if (id === "ym") await screenshot(page, "glossary-phone-tap");
    // A tap on plain text elsewhere closes it.
    await page.touchscreen.tap(4, shown.top > PHONE.height / 2 ? 120 : PHONE.height - 60);
    await page.waitForFunction(() => document.querySelector(".glossary-popover").hidden, null, { timeout: 3000 });
  }
  assert.deepEqual(errors, []);
  await context.close();
});

test("the marks are back after a parameter change re-renders a panel", { timeout: 180000 }, async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(server.url);
  await waitForFrequencies(page);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 60000 });
  for (const panel of ["transient", "ride"]) {
    await page.locator(`#${panel}`).scrollIntoViewIfNeeded();
    await page.waitForFunction((p) => document.querySelector(`#${p} .figure-host`)?.dataset.car && document.querySelector(`#${p} .term`), panel, { timeout: 60000 });
  }
  await page.waitForTimeout(1000);
  const before = await page.evaluate(() => {
    const out = {};
    for (const panel of ["transient", "ride"]) {
      out[panel] = [...document.querySelectorAll(`#${panel} .term`)].map((t) => t.dataset.term).sort();
      for (const t of document.querySelectorAll(`#${panel} .term`)) t.dataset.before = "yes";
    }
    return out;
  });
  assert.ok(before.transient.includes("rk4") && before.ride.includes("a-w"), JSON.stringify(before));
  const firstHz = await page.locator("#frequencies td.ours").first().textContent();
  await parameterInput(page, "m3").fill("1200");
  await parameterInput(page, "m3").press("Enter");
  await page.waitForFunction((old) => document.querySelector("#frequencies td.ours")?.textContent !== old, firstHz, { timeout: 30000 });
  for (const panel of ["transient", "ride"]) await page.locator(`#${panel}`).scrollIntoViewIfNeeded();
  // Some marked text was rebuilt (a mark gone with it), and every term is marked again.
  await page.waitForFunction((expected) => Object.entries(expected).every(([panel, ids]) => {
    const now = [...document.querySelectorAll(`#${panel} .term`)];
    return ids.every((id) => now.some((t) => t.dataset.term === id)) && now.some((t) => !t.dataset.before);
  }), before, { timeout: 30000 });
  const after = await page.evaluate(() => Object.fromEntries(["transient", "ride"].map((panel) => [panel, [...document.querySelectorAll(`#${panel} .term`)].map((t) => t.dataset.term)])));
  for (const panel of Object.keys(before)) {
    for (const id of before[panel]) assert.ok(after[panel].includes(id), `${panel}: ${id} marked again`);
    assert.equal(new Set(after[panel]).size, after[panel].length, `${panel}: each term once`);
  }
  assert.deepEqual([...record.pageErrors, ...record.consoleErrors], []);
  await context.close();
});

test("an embedded panel has its marks and popovers but no Glossary list; the print hides the popover and keeps the terms and the list", { timeout: 180000 }, async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}?panel=frf`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 60000 });
  const term = page.locator('#frf .term[data-term="ym"]');
  await term.waitFor({ timeout: 60000 });
  assert.equal(await page.locator("#glossary .glossary-list").count(), 0, "no list in an embed");
  assert.equal(await page.locator("#glossary").isVisible(), false, "the Glossary section is not shown in an embed");
  // The focus scrolls the term into view; its popover shows once the term is there. The figure may
  // rewrite the term's sentence meanwhile (its mark is back in the next idle time): focus the mark
  // that is there until its popover shows.
  await page.waitForFunction(() => {
    const mark = document.querySelector('#frf .term[data-term="ym"]');
    if (mark && document.activeElement !== mark) mark.focus();
    return Boolean(mark) && !document.querySelector(".glossary-popover").hidden;
  }, null, { timeout: 20000, polling: 250 });
  const shown = await popoverState(page);
  assert.ok(shown.shown && /road amplitude/.test(shown.text), JSON.stringify(shown));
  assert.equal(await page.locator(".glossary-popover a").count(), 0, "no link to a list that is not there");
  await page.keyboard.press("Escape");
  // A handout prints the panel's words, terms included, and no popover.
  await page.goto(`${server.url}?panel=frf&print`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 60000 });
  await page.locator('#frf .term[data-term="ym"]').waitFor({ timeout: 60000 });
  await page.locator('#frf .term[data-term="ym"]').focus();
  await page.emulateMedia({ media: "print" });
  // (The figure may be rewriting the term's sentence just now: its mark is back in the next idle time.)
  const printed = await (await page.waitForFunction(() => {
    const term = document.querySelector('#frf .term[data-term="ym"]');
    return term && { term: getComputedStyle(term).display, popover: getComputedStyle(document.querySelector(".glossary-popover")).display };
  }, null, { timeout: 10000 })).jsonValue();
  assert.equal(printed.term, "inline", "a term prints as its word, in the line");
  assert.equal(printed.popover, "none", "no popover on paper");
  await page.emulateMedia({ media: "screen" });
  // The full page prints the list.
  await page.goto(server.url);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true" && document.getElementById("glossary"), null, { timeout: 60000 });
  await page.emulateMedia({ media: "print" });
  assert.notEqual(await page.$eval("#glossary", (s) => getComputedStyle(s).display), "none", "the list is printed");
  assert.deepEqual([...record.pageErrors, ...record.consoleErrors], []);
  await context.close();
});

test("axe finds no serious or critical violation in the Glossary, the marks and an open popover (light and dark)", { timeout: 180000 }, async () => {
  for (const colorScheme of ["light", "dark"]) {
    const context = await browser.newContext({ viewport: { width: 1400, height: 900 }, colorScheme, bypassCSP: true });
    const page = await context.newPage();
    await page.goto(server.url);
    await waitForFrequencies(page);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true" && document.getElementById("glossary"), null, { timeout: 60000 });
    await page.locator("#frequencies").scrollIntoViewIfNeeded();
    const term = page.locator('#frequencies .term[data-term="s-over-2pi"]');
    await term.waitFor({ timeout: 30000 });
    await term.click();
    assert.ok((await popoverState(page)).shown);
    // The popover's colours follow the theme: it is drawn on the panels' background.
    const colours = await page.evaluate(() => [getComputedStyle(document.querySelector(".glossary-popover")).backgroundColor, getComputedStyle(document.querySelector("section.panel")).backgroundColor]);
    assert.equal(colours[0], colours[1], `${colorScheme}: the popover on the panels' colour`);
    const violations = await seriousViolations(page, { context: { include: [["#glossary"], ["#glossary-popover"], [".term"]] }, tags: AXE_TAGS.filter((tag) => tag !== "experimental") });
    assert.deepEqual(violations, [], violations.join("\n"));
    if (colorScheme === "dark") await screenshot(page, "glossary-popover-dark");
    await context.close();
  }
});
