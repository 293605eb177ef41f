// Exercises as links: a seeded exercise gives two students two cars; an answer is checked as right or
// wrong (and ω for f is named as the 2π slip) without the answer being in the address or the page
// before the check; hidden panels are not on the page. The expected frequency is computed here, apart
// from the solver: the paper's printed group-1 matrices (eqs. 10–14) for the student's car, and the
// lowest root of det(K − ω²M) found by bisection.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage, screenshot } from "./harness.mjs";
import { READY_EXERCISES, exerciseLink, encodeExercise } from "../../www/lib/exercise.js";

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

/** Determinant of a small matrix by Gaussian elimination with partial pivoting. */
function det(a) {
  const m = a.map((row) => [...row]);
  let d = 1;
  for (let c = 0; c < m.length; c += 1) {
    let p = c;
    for (let r = c + 1; r < m.length; r += 1) if (Math.abs(m[r][c]) > Math.abs(m[p][c])) p = r;
    if (m[p][c] === 0) return 0;
    if (p !== c) { [m[p], m[c]] = [m[c], m[p]]; d = -d; }
    d *= m[c][c];
    for (let r = c + 1; r < m.length; r += 1) {
      const f = m[r][c] / m[c][c];
      for (let k = c; k < m.length; k += 1) m[r][k] -= f * m[c][k];
    }
  }
  return d;
}

/** The lowest natural frequency (Hz) of the paper's bounce–pitch group (eqs. 10–14) for parameters p. */
function lowestBouncePitchHz(p) {
  const K = [
    [2 * (p.k1 + p.k2), 0, -2 * p.k2, -2 * p.k2 * p.L1],
    [0, 2 * (p.k1 + p.k3), -2 * p.k3, 2 * p.k3 * p.L2],
    [-2 * p.k2, -2 * p.k3, 2 * (p.k2 + p.k3), 2 * (p.k2 * p.L1 - p.k3 * p.L2)],
    [-2 * p.k2 * p.L1, 2 * p.k3 * p.L2, 2 * (p.k2 * p.L1 - p.k3 * p.L2), 2 * (p.k2 * p.L1 ** 2 + p.k3 * p.L2 ** 2)],
  ];
  const M = [p.m1, p.m2, p.m3, p.I4];
  const f = (w2) => det(K.map((row, i) => row.map((v, j) => v - (i === j ? w2 * M[i] : 0))));
  // Scan ω² upward for the first sign change (well below the axle modes), then bisect.
  let lo = 0;
  let step = 1;
  while (Math.sign(f(lo + step)) === Math.sign(f(lo))) lo += step;
  let hi = lo + step;
  for (let k = 0; k < 100; k += 1) {
    const mid = (lo + hi) / 2;
    if (Math.sign(f(mid)) === Math.sign(f(lo))) lo = mid;
    else hi = mid;
  }
  return Math.sqrt((lo + hi) / 2) / (2 * Math.PI);
}

/** The student's car as the exercise panel lists it. */
async function studentCar(page) {
  return page.$$eval(".exercise-parameters tr[data-parameter]", (rows) => Object.fromEntries(rows.map((row) => [row.dataset.parameter, Number(row.querySelector(".value").textContent.replace(/[\s\u202f\u00a0]/g, ""))])));
}

async function openExercise(spec, student) {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  const url = exerciseLink(server.url, spec);
  await page.goto(url);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  if (student) {
    await page.fill(".exercise-student input", student);
    await page.click(".exercise-student button");
    await page.waitForSelector(".exercise-parameters");
  }
  return { page, context, record, url };
}

test("a seeded exercise: two students get two cars, a right answer is right and a wrong one wrong, and the answer is nowhere before the check", async () => {
  const spec = READY_EXERCISES[0];
  const a = await openExercise(spec, "s1001");
  const b = await openExercise(spec, "s1002");
  const carA = await studentCar(a.page);
  const carB = await studentCar(b.page);
  // The parameters in play: the paper's sixteen (its section 3); an extension's only when the car
  // has it or the exercise sets it, and this exercise's car has none.
  assert.deepEqual(Object.keys(carA).sort(), ["B", "I1", "I2", "I3", "I4", "L1", "L2", "c1", "c2", "c3", "k1", "k2", "k3", "m1", "m2", "m3"], "the panel lists the parameters in play");
  assert.notDeepEqual(carA, carB, "two students, two cars");
  for (const name of Object.keys(spec.random)) assert.ok(carA[name] >= spec.random[name][0] && carA[name] <= spec.random[name][1], `${name} within its range`);
  await b.context.close();

  const { page, record, url } = a;
  const f = lowestBouncePitchHz(carA);
  // Before any check: not in the address (nor in its decoded exercise) nor anywhere in the page.
  const decoded = Buffer.from(new URL(url).searchParams.get("exercise"), "base64url").toString("utf8");
  const html = await page.evaluate(() => document.documentElement.outerHTML);
  for (const text of [f.toFixed(3), f.toFixed(4), (2 * Math.PI * f).toFixed(2)]) {
    assert.ok(!url.includes(text) && !decoded.includes(text), `the link does not hold ${text}`);
    assert.ok(!html.includes(text), `the page does not show ${text} before the check`);
  }
  assert.equal(await page.locator("#frequencies .frequencies, #modes canvas").count(), 0, "the hidden panels are not mounted");
  assert.equal(await page.locator("#frequencies").isVisible(), false);
  assert.ok(await page.locator("#matrices").isVisible(), "a panel the exercise names is shown");
  assert.equal(await page.locator("#parameters input[type='number'][data-parameter='k2']").isDisabled(), true, "the locked car cannot be edited");

  const q1 = page.locator("#exercise-q1");
  await q1.locator("input").fill((f * 1.1).toFixed(3));
  await q1.locator(".exercise-check").click();
  assert.equal(await q1.locator(".exercise-feedback").getAttribute("data-verdict"), "wrong");
  await q1.locator("input").fill((2 * Math.PI * f).toFixed(3));
  await q1.locator(".exercise-check").click();
  assert.equal(await q1.locator(".exercise-feedback").getAttribute("data-verdict"), "twopi");
  assert.match(await q1.locator(".exercise-feedback").textContent(), /2π/);
  await q1.locator("input").fill(f.toFixed(3));
  await q1.locator(".exercise-check").click();
  assert.equal(await q1.locator(".exercise-feedback").getAttribute("data-verdict"), "right");
  assert.match(await page.locator(".exercise-score").textContent(), /1 of 6 right/);
  // The second question: the lowest mode is the body's bounce.
  const q2 = page.locator("#exercise-q2");
  await q2.locator("select").selectOption("x3");
  await q2.locator(".exercise-check").click();
  assert.equal(await q2.locator(".exercise-feedback").getAttribute("data-verdict"), "right");
  // A worked solution on request, and a hint that opens the derivation at its step.
  const q3 = page.locator("#exercise-q3");
  await q3.locator(".exercise-solution-button").click();
  assert.match(await q3.locator(".exercise-solution").textContent(), /det\(K − ω²M\) = 0/);
  await q3.locator(".exercise-hint-button").click();
  await q3.locator(".exercise-hint .link-button").click();
  await page.waitForFunction(() => document.querySelector('#derivation [data-step="eigenproblem"]'), null, { timeout: 20000 });
  assert.ok(await page.locator("#derivation").isVisible(), "the hint opened the derivation");
  await page.waitForTimeout(500);
  await screenshot(page, "exercise-seeded");
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors, ...record.foreignRequests], []);
  await a.context.close();
});

test("after the exercise's number of wrong tries the worked solution appears; a damaged link shows the whole page and says why", async () => {
  const spec = { ...READY_EXERCISES[1], tries: 2 };
  const { page, context, record } = await openExercise(spec);
  const q1 = page.locator("#exercise-q1");
  for (const guess of ["10", "20"]) {
    await q1.locator("input").fill(guess);
    await q1.locator(".exercise-check").click();
  }
  assert.equal(await q1.locator(".exercise-solution").isVisible(), true);
  // V = f·L with the paper's 1.795 Hz and L = 10 m: 64.6 km/h (eq. 21).
  const shown = Number((await q1.locator(".exercise-result").textContent()).match(/[\d.]+/)[0]);
  assert.ok(Math.abs(shown - 1.795 * 10 * 3.6) / shown < 0.005, `the solution's speed ${shown} km/h`);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();

  const broken = await openPage(browser);
  await broken.page.goto(`${server.url}?exercise=${encodeExercise({ v: 1, questions: [] }).slice(0, -3)}zz`);
  await broken.page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  assert.match(await broken.page.locator("#banner").textContent(), /exercise/i);
  assert.ok(await broken.page.locator("#frequencies").isVisible(), "the whole page is shown");
  await broken.context.close();
});

test("the builder gives the link of the exercise it shows, and that link opens it for a student", async () => {
  const { page, context, record } = await openPage(browser, { allowedOrigin: new URL(server.url).origin });
  await page.goto(`${server.url}?panel=builder`);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  await page.selectOption(".builder-start select", "1");
  await page.locator(".builder-question").nth(1).locator("button", { hasText: "Remove" }).click();
  const link = await page.locator(".builder-link").inputValue();
  const snippet = await page.locator(".builder-snippet").inputValue();
  assert.ok(snippet.includes(`src="${link}"`) && snippet.includes("fullcar:height"), "the snippet frames the link and resizes it");
  const spec = JSON.parse(Buffer.from(new URL(link).searchParams.get("exercise"), "base64url").toString("utf8"));
  assert.equal(spec.title, READY_EXERCISES[1].title);
  assert.deepEqual(spec.questions.map((q) => q.kind), ["criticalSpeed"], "one question left");
  await page.goto(link);
  await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
  assert.equal(await page.locator(".exercise-question").count(), 1);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();
});

test("jumping within an exercise page (the skip link, a panel link) keeps the student's car", async () => {
  const { page, context, record } = await openExercise(READY_EXERCISES[0], "s1001");
  const car = await studentCar(page);
  // The sidebar's values of the parameters the exercise's car table lists (those in play).
  const shown = () => page.$$eval("#parameters input[type='number'][data-parameter]", (inputs, names) => Object.fromEntries(inputs.filter((i) => names.includes(i.dataset.parameter)).map((i) => [i.dataset.parameter, Number(i.value)])), Object.keys(car));
  await page.waitForFunction((m3) => Number(document.querySelector("#parameters input[type='number'][data-parameter='m3']")?.value) === m3, car.m3, { timeout: 10000 });
  assert.deepEqual(await shown(), car, "the figures show the student's car");
  const version = await page.$eval("#matrices .figure-host", (host) => host.dataset.car);
  await page.evaluate(() => { window.jumps = 0; addEventListener("hashchange", () => { window.jumps += 1; }); });
  await page.focus(".skip-link");
  await page.keyboard.press("Enter");
  await page.waitForFunction(() => window.jumps === 1, null, { timeout: 5000 });
  await page.evaluate(() => { location.hash = "#matrices"; });
  await page.waitForFunction(() => window.jumps === 2, null, { timeout: 5000 });
  // Let a hash change be handled (it is synchronous to the event; a frame is ample).
  await page.evaluate(() => new Promise((resolve) => requestAnimationFrame(() => setTimeout(resolve, 300))));
  assert.deepEqual(await shown(), car, "the figures still show the student's car");
  assert.equal(await page.$eval("#matrices .figure-host", (host) => host.dataset.car), version, "the car was not replaced");
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();
});

test("a shown solution stays counted: typing the same student id again or reloading continues the attempt", async () => {
  const { page, context, record } = await openExercise(READY_EXERCISES[0], "s1003");
  const f = lowestBouncePitchHz(await studentCar(page));
  const q1 = page.locator("#exercise-q1");
  await q1.locator(".exercise-solution-button").click();
  await q1.locator(".exercise-solution").waitFor();
  for (const again of ["resubmit", "reload"]) {
    if (again === "reload") await page.reload();
    else await page.click(".exercise-student button");
    await page.waitForSelector("#exercise-q1 .exercise-solution:not([hidden])", { timeout: 20000 });
    await q1.locator("input").fill(f.toFixed(3));
    await q1.locator(".exercise-check").click();
    assert.equal(await q1.locator(".exercise-feedback").getAttribute("data-verdict"), "right", `${again}: the answer is right`);
    assert.match(await page.locator(".exercise-score").textContent(), /0 of 6 right/, `${again}: but its solution was shown first`);
  }
  // Another student starts afresh.
  await page.fill(".exercise-student input", "s1004");
  await page.click(".exercise-student button");
  await page.waitForFunction(() => document.querySelector("#exercise-q1 .exercise-solution").hidden);
  assert.match(await page.locator(".exercise-score").textContent(), /0 of 6 right/);
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();
});

test("a hint that opens a hidden panel showing the answer costs the question, and says so", async () => {
  const { page, context, record } = await openExercise(READY_EXERCISES[1]);
  const q1 = page.locator("#exercise-q1");
  await q1.locator(".exercise-hint-button").click();
  assert.match(await q1.locator(".exercise-hint").textContent(), /shows the answer/);
  await q1.locator(".exercise-hint .link-button").click();
  await page.waitForFunction(() => document.querySelector("#road .figure-host")?.dataset.car, null, { timeout: 20000 });
  // V = f·L with the paper's 1.795 Hz and L = 10 m (eq. 21), in km/h.
  for (const [index, hz] of [[1, 1.795], [2, 3.870]]) {
    const q = page.locator(`#exercise-q${index}`);
    await q.locator("input").fill((hz * 10 * 3.6).toFixed(1));
    await q.locator(".exercise-check").click();
    assert.equal(await q.locator(".exercise-feedback").getAttribute("data-verdict"), "right");
  }
  assert.match(await page.locator(".exercise-score").textContent(), /0 of 2 right/, "both answers were on the opened panel");
  assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  await context.close();
});
