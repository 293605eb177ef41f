// The SCORM 1.2 package driven by a real SCORM 1.2 runtime, scorm-again (npm), instead of a stub:
// its Scorm12API checks every value against SCORM 1.2's data model (types, vocabularies, ranges,
// read-only elements, the order of the calls) and answers "false" with an error code for anything
// invalid. An exercise is launched, answered and closed; relaunched with what the LMS stored, its
// status and score come back and are not lowered; nothing the page writes is refused.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import http from "node:http";
import { spawnSync } from "node:child_process";
import { root, launch, openPage } from "./harness.mjs";

const zip = path.join(root, "dist", "fullcar-scorm.zip");
const RUNTIME = path.join(root, "node_modules", "scorm-again", "dist", "scorm12.min.js");
let browser;
let server;
let folder;
let origin;

/** Newest modification time of any file under a folder. */
function newest(dir) {
  let latest = 0;
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const full = path.join(dir, entry.name);
    latest = Math.max(latest, entry.isDirectory() ? newest(full) : fs.statSync(full).mtimeMs);
  }
  return latest;
}

// The LMS side: scorm-again's SCORM 1.2 API as window.API, with what an earlier session stored
// (its CMI as JSON) loaded first; every call is recorded with its answer and the runtime's error code.
const LMS_PAGE = (src, stored) => `<!doctype html><html><head><meta charset="utf-8"><title>LMS</title></head><body>
<script src="/scorm12.js"></script>
<script>
  window.calls = [];
  const api = new Scorm12API({ autocommit: false, logLevel: 5 });
  const stored = ${stored};
  if (stored) api.loadFromJSON(stored);
  window.API = {};
  for (const name of ["LMSInitialize", "LMSFinish", "LMSGetValue", "LMSSetValue", "LMSCommit", "LMSGetLastError", "LMSGetErrorString", "LMSGetDiagnostic"]) {
    window.API[name] = (...args) => {
      const answer = api[name](...args);
      if (!name.startsWith("LMSGetLast") && !name.startsWith("LMSGetError") && name !== "LMSGetDiagnostic") calls.push([name, ...args, String(answer), String(api.LMSGetLastError())]);
      return answer;
    };
  }
  window.storedCmi = () => JSON.parse(JSON.stringify(api.cmi));
</script>
<iframe id="sco" src="${src}" width="1200" height="900"></iframe></body></html>`;

before(async () => {
  const stale = !fs.existsSync(zip) || fs.statSync(zip).mtimeMs < newest(path.join(root, "www"));
  if (stale) {
    for (const tool of ["dist.mjs", "scorm.mjs"]) {
      const build = spawnSync(process.execPath, [path.join(root, "tools", tool)], { cwd: root, encoding: "utf8" });
      assert.equal(build.status, 0, `tools/${tool} failed:\n${build.stdout}\n${build.stderr}`);
    }
  }
  folder = fs.mkdtempSync(path.join(os.tmpdir(), "fullcar-scorm-"));
  // An independent reader of the archive: Python's zipfile checks every CRC and extracts.
  const unzip = spawnSync("python3", ["-c", "import sys, zipfile; z = zipfile.ZipFile(sys.argv[1]); assert z.testzip() is None; print(' '.join(z.namelist())); z.extractall(sys.argv[2])", zip, path.join(folder, "package")], { encoding: "utf8" });
  assert.equal(unzip.status, 0, unzip.stderr);
  assert.deepEqual(unzip.stdout.trim().split(" ").sort(), ["fullcar.html", "imsmanifest.xml"]);
  server = http.createServer((request, response) => {
    const url = new URL(request.url, "http://x");
    if (url.pathname === "/scorm12.js") {
      // The runtime, from npm: served by this test only, never part of the page or the package.
      response.writeHead(200, { "Content-Type": "text/javascript; charset=utf-8" });
      response.end(fs.readFileSync(RUNTIME));
      return;
    }
    if (url.pathname === "/lms.html") {
      response.writeHead(200, { "Content-Type": "text/html; charset=utf-8" });
      response.end(LMS_PAGE(url.searchParams.get("src"), url.searchParams.get("stored") ?? "null"));
      return;
    }
    const file = path.join(folder, path.normalize(url.pathname));
    if (!file.startsWith(folder) || !fs.existsSync(file)) {
      response.writeHead(404);
      response.end();
      return;
    }
    response.writeHead(200, { "Content-Type": file.endsWith(".xml") ? "application/xml" : "text/html; charset=utf-8" });
    response.end(fs.readFileSync(file));
  });
  await new Promise((resolve) => server.listen(0, "127.0.0.1", resolve));
  origin = `http://127.0.0.1:${server.address().port}`;
  browser = await launch();
});
after(async () => {
  await browser?.close();
  await new Promise((resolve) => server?.close(resolve));
  if (folder) fs.rmSync(folder, { recursive: true, force: true });
});

/** The manifest's items: [{ identifier, parameters, title }], and its resource's href. */
function readManifest() {
  const text = fs.readFileSync(path.join(folder, "package", "imsmanifest.xml"), "utf8");
  assert.match(text, /<schemaversion>1\.2<\/schemaversion>/);
  assert.match(text, /adlcp:scormtype="sco" href="fullcar.html"/);
  const unescape = (s) => s.replace(/&quot;/g, '"').replace(/&lt;/g, "<").replace(/&gt;/g, ">").replace(/&amp;/g, "&");
  const items = [...text.matchAll(/<item identifier="([^"]+)"[^>]*?(?: parameters="([^"]*)")?>\s*<title>([^<]*)<\/title>/g)].map((m) => ({ identifier: m[1], parameters: unescape(m[2] ?? ""), title: unescape(m[3]) }));
  return items;
}

/** Launch the road-speed exercise in the LMS page, with the CMI an earlier session stored. */
async function launchExercise(page, stored = null) {
  const road = readManifest().find((item) => /10 m wave/.test(item.title));
  assert.ok(road?.parameters.startsWith("?exercise="));
  await page.goto(`${origin}/lms.html?stored=${encodeURIComponent(JSON.stringify(stored))}&src=${encodeURIComponent(`/package/fullcar.html${road.parameters}`)}`);
  const frame = await (await page.waitForSelector("#sco")).contentFrame();
  await frame.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  return frame;
}

/** Every call the runtime refused: [call, …arguments, answer, error code]. */
const refused = (calls) => calls.filter((c) => c.at(-1) !== "0" || (c[0] !== "LMSGetValue" && c.at(-2) !== "true"));

test("scorm-again accepts every value the exercise writes, and a relaunch gets the stored status and score back", async () => {
  const { page, context, record } = await openPage(browser);
  let frame = await launchExercise(page);
  // The paper's 1.795 Hz body bounce on a 10 m wave: V = f·L = 64.6 km/h (eq. 21); its 3.870 Hz body pitch: 139.3 km/h.
  await frame.fill("#exercise-q1 input", (1.795 * 10 * 3.6).toFixed(1));
  await frame.click("#exercise-q1 .exercise-check");
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSSetValue" && c[1] === "cmi.core.score.raw" && c[2] === "50"));
  await frame.fill("#exercise-q2 input", (3.870 * 10 * 3.6).toFixed(1));
  await frame.click("#exercise-q2 .exercise-check");
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSSetValue" && c[1] === "cmi.core.score.raw" && c[2] === "100"));
  await page.evaluate(() => { document.getElementById("sco").src = "about:blank"; });
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSFinish"));
  const first = await page.evaluate(() => window.calls);
  assert.deepEqual(refused(first), [], "the runtime refused nothing");
  assert.deepEqual(first[0].slice(0, 2), ["LMSInitialize", ""]);
  // On leaving: how long the session lasted (CMITimespan) and a normal exit, the attempt being passed.
  const setOf = (calls, key) => calls.filter((c) => c[0] === "LMSSetValue" && c[1] === key).map((c) => c[2]);
  assert.match(setOf(first, "cmi.core.session_time").at(-1) ?? "", /^\d{2,4}:\d{2}:\d{2}(\.\d{1,2})?$/);
  assert.deepEqual(setOf(first, "cmi.core.exit"), [""]);
  assert.ok(first.findIndex((c) => c[1] === "cmi.core.exit") < first.findIndex((c) => c[0] === "LMSFinish"), "set before LMSFinish");
  // Each question checked is an interaction the gradebook can show: its id, the answer typed and the result.
  const interactions = (calls) => calls.filter((c) => c[0] === "LMSSetValue" && c[1].startsWith("cmi.interactions.")).map((c) => [c[1], c[2]]);
  const written = Object.fromEntries(interactions(first));
  assert.equal(written["cmi.interactions.0.id"], "q1");
  assert.equal(written["cmi.interactions.0.result"], "correct");
  assert.equal(written["cmi.interactions.0.student_response"], (1.795 * 10 * 3.6).toFixed(1));
  assert.equal(written["cmi.interactions.1.id"], "q2");
  assert.equal(written["cmi.interactions.1.result"], "correct");
  const cmi = await page.evaluate(() => window.storedCmi());
  assert.equal(cmi.core.lesson_status, "passed");
  assert.equal(String(cmi.core.score.raw), "100");
  // Relaunched with what the LMS stored: the page reads it, writes nothing lower, and is refused nothing.
  frame = await launchExercise(page, cmi);
  const read = await page.evaluate(() => window.calls.filter((c) => c[0] === "LMSGetValue").map((c) => [c[1], c[2]]));
  assert.ok(read.some(([key, value]) => key === "cmi.core.lesson_status" && value === "passed"), JSON.stringify(read));
  assert.ok(read.some(([key, value]) => key === "cmi.core.score.raw" && value === "100"), JSON.stringify(read));
  await frame.fill("#exercise-q1 input", "1");
  await frame.click("#exercise-q1 .exercise-check");
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSCommit"));
  await page.evaluate(() => { document.getElementById("sco").src = "about:blank"; });
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSFinish"));
  const second = await page.evaluate(() => window.calls);
  assert.deepEqual(refused(second), [], "the runtime refused nothing on relaunch");
  // The wrong answer is the next record of the journal, after those the LMS holds.
  assert.ok(interactions(second).some(([key, value]) => /^cmi\.interactions\.\d+\.result$/.test(key) && value === "wrong"), JSON.stringify(interactions(second)));
  assert.deepEqual(await page.evaluate(() => [window.storedCmi().core.lesson_status, String(window.storedCmi().core.score.raw)]), ["passed", "100"], "the stored result is not lowered");
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("scorm-again accepts what the whole page writes when visited as a SCO", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${origin}/lms.html?stored=null&src=${encodeURIComponent("/package/fullcar.html")}`);
  const frame = await (await page.waitForSelector("#sco")).contentFrame();
  await frame.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSSetValue" && c[1] === "cmi.core.lesson_status" && c[2] === "completed"));
  await page.evaluate(() => { document.getElementById("sco").src = "about:blank"; });
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSFinish"));
  assert.deepEqual(refused(await page.evaluate(() => window.calls)), []);
  assert.equal(await page.evaluate(() => window.storedCmi().core.lesson_status), "completed");
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("an exercise left half done ends its session as suspended, so that the LMS keeps the attempt", async () => {
  const { page, context, record } = await openPage(browser);
  const frame = await launchExercise(page);
  await frame.fill("#exercise-q1 input", (1.795 * 10 * 3.6).toFixed(1));
  await frame.click("#exercise-q1 .exercise-check");
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSSetValue" && c[1] === "cmi.core.lesson_status" && c[2] === "incomplete"));
  await page.evaluate(() => { document.getElementById("sco").src = "about:blank"; });
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSFinish"));
  const calls = await page.evaluate(() => window.calls);
  assert.deepEqual(refused(calls), []);
  assert.deepEqual(calls.filter((c) => c[1] === "cmi.core.exit").map((c) => c[2]), ["suspend"]);
  assert.equal(await page.evaluate(() => window.storedCmi().core.exit), "suspend");
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("with the learner's id from the LMS the car is drawn from it, and a relaunch in another browser resumes the attempt from cmi.suspend_data", async () => {
  const seeded = readManifest().find((item) => /Natural frequencies and mode identification/.test(item.title));
  assert.ok(seeded?.parameters.startsWith("?exercise="));
  const open = async (stored) => {
    const session = await openPage(browser); // a fresh browser context each time: no session storage carries over
    await session.page.goto(`${origin}/lms.html?stored=${encodeURIComponent(JSON.stringify(stored))}&src=${encodeURIComponent(`/package/fullcar.html${seeded.parameters}`)}`);
    const frame = await (await session.page.waitForSelector("#sco")).contentFrame();
    await frame.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
    return { ...session, frame };
  };
  const first = await open({ core: { student_id: "s1001", student_name: "Doe, Jane" } });
  assert.equal(await first.frame.locator(".exercise-student input").count(), 0, "no id to type");
  assert.match(await first.frame.locator(".exercise-lms-student").textContent(), /s1001/);
  assert.match(await first.frame.locator(".exercise-parameters caption").textContent(), /s1001/);
  const car = await first.frame.$$eval(".exercise-parameters tr[data-parameter] .value", (cells) => cells.map((c) => c.textContent));
  // A wrong answer: one try, kept by the LMS.
  await first.frame.fill("#exercise-q1 input", "1");
  await first.frame.click("#exercise-q1 .exercise-check");
  await first.frame.locator("#exercise-q1 .exercise-tries").filter({ hasText: "1 try" }).waitFor();
  await first.page.evaluate(() => { document.getElementById("sco").src = "about:blank"; });
  await first.page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSFinish"));
  assert.deepEqual(refused(await first.page.evaluate(() => window.calls)), []);
  const cmi = await first.page.evaluate(() => window.storedCmi());
  assert.ok(cmi.suspend_data.length > 0, "the attempt is in cmi.suspend_data");
  assert.deepEqual([...first.record.pageErrors], []);
  await first.context.close();
  const again = await open(cmi);
  assert.equal(await again.frame.locator("#exercise-q1 .exercise-tries").textContent(), "1 try", "the attempt resumes");
  assert.deepEqual(await again.frame.$$eval(".exercise-parameters tr[data-parameter] .value", (cells) => cells.map((c) => c.textContent)), car, "the same car");
  assert.deepEqual(again.record.pageErrors, []);
  await again.context.close();
});
