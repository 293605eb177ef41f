// Runs the browser tests against one Chromium and one static server shared by every test file:
// the browser is started once as a playwright browser server and each file connects to it (its
// contexts stay isolated), and www/ is served once. `node --test tests/browser/<file>` alone still
// works: the harness then starts a browser and a server of its own.
//
// One file at a time by default; BROWSER_TEST_CONCURRENCY=2 runs two, since much of a browser test
// is waiting on the page (its frames, its timers, the server), which the other file's work fills.
// Measured on 2 cores, the same hour: 850 s one file at a time, 607 s two at a time. On this machine
// at half its speed, two at a time pushed the heaviest pages past their waits' limits (the whole
// page recomputing every panel beside the full-page audits), so the default stays at one.
//
// usage: node tests/browser/run.mjs [test files…]   (default: every tests/browser/*.test.mjs)
import { spawn } from "node:child_process";
import fs from "node:fs";
import path from "node:path";
import { launchServer, serve, root } from "./harness.mjs";

const here = path.join(root, "tests", "browser");
// The longest files first (measured: the full page's two mounts 4–5 minutes of one line, the hostile
// links and the per-panel audits 1–2 each), so that the two lines end near each other.
const LONGEST = ["full-page.test.mjs", "hostile-links.test.mjs", "a11y.test.mjs", "catchup.test.mjs", "glossary.test.mjs"];
const weight = (f) => (LONGEST.includes(f) ? LONGEST.indexOf(f) : LONGEST.length);
const files = process.argv.slice(2).length
  ? process.argv.slice(2)
  : fs.readdirSync(here).filter((f) => f.endsWith(".test.mjs")).sort((a, b) => weight(a) - weight(b) || a.localeCompare(b)).map((f) => path.join("tests", "browser", f));

const browserServer = await launchServer();
const server = await serve();
const started = Date.now();
const child = spawn(process.execPath, ["--test", `--test-concurrency=${process.env.BROWSER_TEST_CONCURRENCY || 1}`, ...files], {
  cwd: root,
  stdio: "inherit",
  env: { ...process.env, FULLCAR_BROWSER_WS: browserServer.wsEndpoint(), FULLCAR_SERVER_URL: server.url },
});
const code = await new Promise((resolve) => child.on("exit", (status, signal) => resolve(signal ? 1 : status)));
await server.close();
await browserServer.close();
console.log(`browser tests: ${files.length} files in ${((Date.now() - started) / 1000).toFixed(1)} s, one shared browser and server`);
process.exit(code);
