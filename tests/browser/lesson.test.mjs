// What a student or an instructor found wrong or lost (issue 26's first list), checked in Chromium:
// the paper's column beside the mode of the same motion, the address that keeps the car through a
// section jump, ?preset= in the query, the frequencies' note with a seat, the printed handout's
// controls and instructions, and the matrix cells' accessible names.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, waitForFrequencies, AXE } from "./harness.mjs";
import { READY_EXERCISES, exerciseLink } from "../../www/lib/exercise.js";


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

/** The frequency table's rows: { id: { name, ours, paper, difference } }. */
function frequencyRows(page) {
  return page.$$eval("#frequencies tr[data-mode]", (rows) => Object.fromEntries(rows.map((row) => {
    const cells = row.querySelectorAll("td");
    return [row.dataset.mode, { name: cells[0].textContent.trim(), ours: Number(cells[1].textContent), paper: cells[2].textContent.trim(), difference: cells[3].textContent.trim() }];
  })));
}

const noteText = (page) => page.locator("#frequencies .frequencies > p.note").first().textContent();
const bannerText = (page) => page.evaluate(() => { const b = document.getElementById("banner"); return b && !b.hidden ? b.textContent : ""; });

test("with k2 = 60000 the paper's values stand beside the modes of the same motion, not of the same rank", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}#k2=60000`);
  await waitForFrequencies(page);
  const rows = await frequencyRows(page);
  // Paper, section 3 (DOMAIN.md): 11.290 Hz is front axle bounce, 11.446 Hz rear axle bounce.
  const rear = Object.values(rows).find((r) => /^1\.\d rear axle bounce$/.test(r.name));
  const front = Object.values(rows).find((r) => /^1\.\d front axle bounce$/.test(r.name));
  assert.ok(rear && front, JSON.stringify(rows));
  assert.match(rear.paper, /^11\.446\b/, `rear axle bounce beside ${rear.paper}`);
  assert.match(front.paper, /^11\.290\b/, `front axle bounce beside ${front.paper}`);
  // The differences are the change of each motion's frequency: rear −0.2 %, front +2.4 %.
  const percent = (text) => Number(text.replace("−", "-").replace(/[^0-9.+-]/g, ""));
  assert.ok(Math.abs(percent(rear.difference) - (100 * (rear.ours - 11.446)) / 11.446) < 0.01, rear.difference);
  assert.ok(Math.abs(percent(front.difference) - (100 * (front.ours - 11.29)) / 11.29) < 0.01, front.difference);
  assert.ok(percent(front.difference) > 2 && percent(rear.difference) < 0, `${front.difference}, ${rear.difference}`);
  // Each axle now rolls on its own: neither is the paper's pair of axles rolling in phase or in
  // opposition, so 18.873 and 18.904 Hz stand beside no mode, and the note says so.
  const rolls = Object.values(rows).filter((r) => /axle roll/.test(r.name));
  assert.equal(rolls.length, 2);
  for (const roll of rolls) assert.equal(roll.paper, "—", `${roll.name}: ${roll.paper}`);
  const note = await noteText(page);
  assert.match(note, /18\.873 Hz/, note);
  assert.match(note, /18\.904 Hz/, note);
  assert.match(note, /compared with none/, note);
  // The paper's car still compares every mode with its own row.
  await page.goto(`${server.url}#`);
  await page.reload();
  await waitForFrequencies(page);
  const paper = await frequencyRows(page);
  const printed = { "1.1": "1.795", "1.2": "3.869", "1.3": "11.290", "1.4": "11.446", "2.1": "2.129", "2.2": "18.873", "2.3": "18.904" };
  for (const [id, value] of Object.entries(printed)) assert.equal(paper[id].paper, value, id);
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("a section link keeps the car and the place in the address: a reload brings back both", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}#k2=60000`);
  await waitForFrequencies(page);
  await page.locator(".site-nav a[href='#transient']").click();
  await page.waitForFunction(() => /k2=60000/.test(location.hash) && /(^#|&)transient(&|$)/.test(location.hash), null, { timeout: 5000 });
  const address = await page.evaluate(() => location.href);
  assert.equal(await bannerText(page), "", "the place is not reported as a setting");
  // A copied address opened afresh: the car is the changed one and the transient panel is in view.
  const fresh = await openPage(browser);
  await fresh.page.goto(address);
  await waitForFrequencies(fresh.page);
  await fresh.page.waitForFunction(() => window.fullcarState.scheduler.params()?.k2 === 60000, null, { timeout: 5000 });
  await fresh.page.waitForFunction(() => { const top = document.getElementById("transient").getBoundingClientRect().top; return top > -50 && top < 200; }, null, { timeout: 10000 });
  assert.equal(await bannerText(fresh.page), "");
  await fresh.context.close();
  // The skip link (a place that is not a section) keeps the car too.
  await page.focus(".skip-link");
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => /(^#|&)main(&|$)/.test(location.hash) && /k2=60000/.test(location.hash), null, { timeout: 5000 });
  assert.deepEqual([...record.pageErrors, ...record.consoleErrors], []);
  await context.close();
});

test("?preset=seat in the query is the seat's car, and ?preset=bogus is reported", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}?preset=seat`);
  await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 8, null, { timeout: 15000 });
  assert.equal(await bannerText(page), "");
  await page.goto(`${server.url}?preset=bogus`);
  await waitForFrequencies(page);
  const banner = await bannerText(page);
  assert.match(banner, /bogus/, `the banner names the refused preset: “${banner}”`);
  // Both places: the hash's preset is used, and the query's is said to be left unread.
  await page.goto(`${server.url}?preset=seat#preset=${await page.evaluate(() => window.fullcarState.model.presets[0].id)}`);
  await waitForFrequencies(page);
  assert.match(await bannerText(page), /seat/, "the unread preset is reported");
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("with a seat, the frequencies' note says what the difference column shows", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}#preset=seat`);
  await page.waitForFunction(() => document.querySelectorAll("#frequencies td.ours").length === 8, null, { timeout: 15000 });
  const rows = Object.values(await frequencyRows(page));
  const note = await noteText(page);
  const differences = rows.filter((r) => r.difference !== "—");
  // The note may say the column shows how far the change moved each frequency only if it shows one.
  if (/difference column shows how far/.test(note)) assert.ok(differences.length > 0, note);
  else assert.match(note, /no frequency is compared/, note);
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("the transient handout prints each choice made beside its heading, and no hover or drag instructions", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${server.url}?panel=transient&print#k2=60000`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  await page.waitForFunction(() => document.querySelector("#transient .figure-host")?.dataset.car, null, { timeout: 20000 });
  await page.emulateMedia({ media: "print" });
  const facts = await page.evaluate(() => {
    const shown = (node) => node.getClientRects().length > 0 && getComputedStyle(node).visibility !== "hidden";
    const text = (node) => node.innerText.replace(/\s+/g, " ").trim();
    const choices = Object.fromEntries([...document.querySelectorAll("#transient .control > span:first-child")].filter(shown)
      .map((heading) => [text(heading), text(heading.parentElement).slice(text(heading).length).trim()]));
    const instructions = [...document.querySelectorAll("#transient *")].filter((n) => shown(n) && [...n.childNodes].some((c) => c.nodeType === 3 && /\b(hover|drag|double-click)/i.test(c.textContent))).map(text);
    return { choices, instructions };
  });
  assert.match(facts.choices.Integration ?? "", /exact|RK4/i, `Integration: “${facts.choices.Integration}”`);
  assert.match(facts.choices.Tyres ?? "", /linear|lift/i, `Tyres: “${facts.choices.Tyres}”`);
  assert.deepEqual(facts.instructions, [], "no instruction for a mouse on paper");
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("every matrix cell's accessible name contains its visible text (axe label-content-name-mismatch)", async () => {
  const context = await browser.newContext({ viewport: { width: 1400, height: 900 }, bypassCSP: true });
  const page = await context.newPage();
  await page.goto(`${server.url}?panel=matrices`);
  await page.waitForFunction(() => document.querySelector("#matrices .figure-host")?.dataset.car, null, { timeout: 20000 });
  await page.waitForFunction(() => document.querySelectorAll("#matrices td[role='gridcell'] .katex").length > 0, null, { timeout: 20000 });
  await page.waitForTimeout(300);
  await page.addScriptTag({ path: AXE });
  const failing = async () => page.evaluate(async () => {
    const result = await window.axe.run(document.getElementById("matrices"), { runOnly: { type: "rule", values: ["label-content-name-mismatch"] }, resultTypes: ["violations"] });
    return result.violations.flatMap((v) => v.nodes.map((n) => n.target.join(" ")));
  });
  // Every matrix, symbolic and numeric.
  const problems = [];
  for (const choice of await page.locator("#matrices fieldset.fig-segmented label").all()) {
    await choice.click();
    await page.waitForTimeout(150);
    problems.push(...(await failing()));
  }
  problems.push(...(await failing()));
  assert.deepEqual([...new Set(problems)], []);
  await context.close();
});

test("a right answer after the worked solution was shown says that it does not count, and why; a locked car is said to be locked", async () => {
  const { page, context, record } = await openPage(browser);
  const road = READY_EXERCISES.find((spec) => /10 m wave/.test(spec.title));
  await page.goto(exerciseLink(server.url, road));
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  await page.click("#exercise-q1 .exercise-solution-button");
  // The paper's 1.795 Hz body bounce on a 10 m wave: V = f·L = 64.6 km/h (eq. 21).
  await page.fill("#exercise-q1 input", (1.795 * 10 * 3.6).toFixed(1));
  await page.click("#exercise-q1 .exercise-check");
  const feedback = await page.locator("#exercise-q1 .exercise-feedback").textContent();
  assert.match(feedback, /^Right/, feedback);
  assert.match(feedback, /does not count toward your score, because the answer was shown/, feedback);
  assert.match(await page.locator(".exercise-score").textContent(), /0 of 2 right/);
  // This exercise locks the car: the sidebar says so in words.
  assert.equal(road.lock, true);
  assert.match(await page.locator("#parameters .lock-note").textContent(), /fixes the car/);
  assert.ok(await page.locator("#parameters .lock-note").isVisible());
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("an exercise's car table lists only the parameters of that car's model", async () => {
  const { page, context, record } = await openPage(browser);
  const road = READY_EXERCISES.find((spec) => /10 m wave/.test(spec.title));
  await page.goto(exerciseLink(server.url, road));
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  const listed = await page.$$eval(".exercise-parameters tr[data-parameter]", (rows) => rows.map((r) => r.dataset.parameter));
  // The paper's car: its 16 parameters (paper, section 2), no extension's.
  assert.deepEqual(listed, ["m1", "m2", "m3", "I1", "I2", "I3", "I4", "k1", "k2", "k3", "c1", "c2", "c3", "L1", "L2", "B"].filter((name) => listed.includes(name)));
  assert.equal(listed.length, 16, listed.join(" "));
  // A seated car lists the seat's five.
  const seated = { ...road, params: { ms: 80 } };
  await page.goto(exerciseLink(server.url, seated));
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  const withSeat = await page.$$eval(".exercise-parameters tr[data-parameter]", (rows) => rows.map((r) => r.dataset.parameter));
  for (const name of ["ms", "ks", "cs", "ls", "bs"]) assert.ok(withSeat.includes(name), `${name} in ${withSeat.join(" ")}`);
  assert.ok(!withSeat.includes("kr1") && !withSeat.includes("e"), withSeat.join(" "));
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});
