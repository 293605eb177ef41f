// The SCORM 1.2 package (make dist → dist/fullcar-scorm.zip): Python's zipfile reads it and finds
// imsmanifest.xml around fullcar.html; an LMS page holding a stub of SCORM 1.2's API (window.API)
// launches an exercise item as the manifest says, and the stub receives LMSInitialize, the score
// (cmi.core.score.raw) and the status as the student answers, LMSCommit, and LMSFinish on leaving.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import os from "node:os";
import path from "node:path";
import http from "node:http";
import { spawnSync } from "node:child_process";
import { root, launch, openPage } from "./harness.mjs";

const zip = path.join(root, "dist", "fullcar-scorm.zip");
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

// The LMS side: SCORM 1.2's API object, recording every call (ADL SCORM 1.2 RTE, section 3.3).
const LMS_PAGE = (src, stored = {}) => `<!doctype html><html><head><meta charset="utf-8"><title>LMS</title></head><body>
<script>
  window.calls = [];
  const data = ${JSON.stringify(stored)};
  window.API = {
    LMSInitialize: (a) => { calls.push(["LMSInitialize", a]); return "true"; },
    LMSFinish: (a) => { calls.push(["LMSFinish", a]); return "true"; },
    LMSGetValue: (k) => { calls.push(["LMSGetValue", k]); return data[k] ?? ""; },
    LMSSetValue: (k, v) => { calls.push(["LMSSetValue", k, v]); data[k] = v; return "true"; },
    LMSCommit: (a) => { calls.push(["LMSCommit", a]); return "true"; },
    LMSGetLastError: () => "0", LMSGetErrorString: () => "", LMSGetDiagnostic: () => "",
  };
</script>
${stored.window ? "" : `<iframe id="sco" src="${src}" width="1200" height="900"></iframe>`}</body></html>`;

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
    if (url.pathname === "/lms.html") {
      response.writeHead(200, { "Content-Type": "text/html; charset=utf-8" });
      response.end(LMS_PAGE(url.searchParams.get("src"), JSON.parse(url.searchParams.get("stored") ?? "{}")));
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

test("inside an LMS an exercise reports its score and status through the SCORM 1.2 API, and finishes on leaving", async () => {
  const items = readManifest();
  assert.equal(items.length, 4, "the page and three exercises");
  const road = items.find((item) => /10 m wave/.test(item.title));
  assert.ok(road?.parameters.startsWith("?exercise="), "the exercise item launches the file with its exercise");
  const { page, context, record } = await openPage(browser);
  await page.goto(`${origin}/lms.html?src=${encodeURIComponent(`/package/fullcar.html${road.parameters}`)}`);
  const frame = await (await page.waitForSelector("#sco")).contentFrame();
  await frame.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  const calls = () => page.evaluate(() => window.calls);
  assert.deepEqual((await calls())[0], ["LMSInitialize", ""]);
  // The paper's 1.795 Hz body bounce on a 10 m wave: V = f·L = 64.6 km/h (eq. 21).
  await frame.fill("#exercise-q1 input", (1.795 * 10 * 3.6).toFixed(1));
  await frame.click("#exercise-q1 .exercise-check");
  await page.waitForFunction(() => window.calls.some((c) => c[1] === "cmi.core.score.raw" && c[2] === "50"));
  let seen = await calls();
  assert.ok(seen.some((c) => c[1] === "cmi.core.lesson_status" && c[2] === "incomplete"), "half done is incomplete");
  assert.ok(seen.some((c) => c[0] === "LMSCommit"), "each report is committed");
  // The paper's 3.870 Hz body pitch: 139.3 km/h.
  await frame.fill("#exercise-q2 input", (3.870 * 10 * 3.6).toFixed(1));
  await frame.click("#exercise-q2 .exercise-check");
  await page.waitForFunction(() => window.calls.some((c) => c[1] === "cmi.core.score.raw" && c[2] === "100"));
  seen = await calls();
  assert.ok(seen.some((c) => c[1] === "cmi.core.lesson_status" && c[2] === "passed"), "all right is passed");
  assert.ok(seen.some((c) => c[1] === "cmi.core.score.max" && c[2] === "100"));
  assert.ok(!seen.some((c) => c[0] === "LMSFinish"), "not finished while the student is still there");
  await page.evaluate(() => { document.getElementById("sco").src = "about:blank"; });
  await page.waitForFunction(() => window.calls.some((c) => c[0] === "LMSFinish"));
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("the whole page as a SCO completes on being visited; outside an LMS the same file reports nothing and works", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${origin}/lms.html?src=${encodeURIComponent("/package/fullcar.html")}`);
  const frame = await (await page.waitForSelector("#sco")).contentFrame();
  await frame.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  await page.waitForFunction(() => window.calls.some((c) => c[1] === "cmi.core.lesson_status" && c[2] === "completed"));
  await context.close();
  const alone = await openPage(browser);
  await alone.page.goto(`${origin}/package/fullcar.html`);
  await alone.page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  assert.equal(await alone.page.evaluate(() => typeof window.API), "undefined");
  assert.equal(await alone.page.locator("#frequencies td.ours").count(), 7);
  assert.deepEqual([...record.pageErrors, ...alone.record.pageErrors], []);
  await alone.context.close();
});

test("a relaunched exercise never lowers the LMS's stored result, and reports nothing before the student acts", async () => {
  const road = readManifest().find((item) => /10 m wave/.test(item.title));
  const stored = { "cmi.core.lesson_status": "passed", "cmi.core.score.raw": "100" };
  const { page, context, record } = await openPage(browser);
  await page.goto(`${origin}/lms.html?stored=${encodeURIComponent(JSON.stringify(stored))}&src=${encodeURIComponent(`/package/fullcar.html${road.parameters}`)}`);
  const frame = await (await page.waitForSelector("#sco")).contentFrame();
  await frame.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  const sets = () => page.evaluate(() => window.calls.filter((c) => c[0] === "LMSSetValue" && /^cmi\.core\.(score|lesson_status)/.test(c[1])));
  assert.deepEqual(await page.evaluate(() => window.calls.filter((c) => c[0] === "LMSSetValue")), [], "opening the exercise reports nothing");
  assert.ok((await page.evaluate(() => window.calls)).some((c) => c[0] === "LMSGetValue" && c[1] === "cmi.core.lesson_status"), "the stored status is read");
  // One right answer of two: 50 and incomplete, both below what is stored.
  await frame.fill("#exercise-q1 input", (1.795 * 10 * 3.6).toFixed(1));
  await frame.click("#exercise-q1 .exercise-check");
  await page.waitForFunction(() => window.calls.filter((c) => c[0] === "LMSCommit").length >= 1);
  assert.deepEqual(await sets(), [], "a lower score or status is not sent");
  assert.deepEqual(await page.evaluate(() => [window.API.LMSGetValue("cmi.core.lesson_status"), window.API.LMSGetValue("cmi.core.score.raw")]), ["passed", "100"]);
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});

test("the whole page opened in a window by an LMS (not framed) finds its API through the opener", async () => {
  const { page, context, record } = await openPage(browser);
  await page.goto(`${origin}/lms.html?stored=${encodeURIComponent(JSON.stringify({ window: true }))}&src=`);
  const [popup] = await Promise.all([page.waitForEvent("popup"), page.evaluate(() => { window.open("/package/fullcar.html"); })]);
  await popup.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 30000 });
  await page.waitForFunction(() => window.calls.some((c) => c[1] === "cmi.core.lesson_status" && c[2] === "completed"), null, { timeout: 10000 });
  assert.deepEqual(record.pageErrors, []);
  await context.close();
});
