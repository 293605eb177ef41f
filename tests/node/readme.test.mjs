// The README documents the JS API: every call it names must exist in the built module, and the
// module must export nothing the README leaves out. Its Node example must also run as written.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { fileURLToPath } from "node:url";
import * as solver from "../../www/pkg/fullcar.js";
import * as text from "../../www/pkg/fullcar_text.js";
import * as first from "../../www/pkg/fullcar_first.js";

const root = fileURLToPath(new URL("../../", import.meta.url));
const readme = fs.readFileSync(root + "README.md", "utf8");
solver.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_bg.wasm") });
text.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_text_bg.wasm") });
first.initSync({ module: fs.readFileSync(root + "www/pkg/fullcar_first_bg.wasm") });

test("every documented call exists and every export is documented", () => {
  const api = readme.slice(readme.indexOf("## JavaScript API"), readme.indexOf("## How it is built"));
  const documented = new Set([...api.matchAll(/`([a-zA-Z]\w*)\(/g)].map((m) => m[1]));
  const exportsOf = (module) => Object.keys(module).filter((k) => typeof module[k] === "function" && !["default", "initSync", "start"].includes(k));
  const [solverExports, textExports] = [exportsOf(solver), exportsOf(text)];
  assert.deepEqual(solverExports.filter((name) => textExports.includes(name)), [], "the two modules export disjoint sets");
  assert.ok(documented.size >= 17, `found ${documented.size} documented calls`);
  for (const name of documented) {
    assert.ok(solverExports.includes(name) || textExports.includes(name), `README documents ${name}(), which neither module exports`);
  }
  for (const name of [...solverExports, ...textExports]) assert.ok(documented.has(name), `a module exports ${name}(), which the README does not document`);
  // The README says which module each call is in: the text module's calls are listed under its heading.
  const textSection = api.slice(api.indexOf("### The text module"));
  assert.ok(textSection.length < api.length, "the README has a section for the text module");
  for (const name of textExports) assert.ok(textSection.includes(`\`${name}(`), `README lists ${name}() under the text module`);
});

test("the first-view module is the subset of the numeric module the README lists", () => {
  const api = readme.slice(readme.indexOf("## JavaScript API"), readme.indexOf("## How it is built"));
  const intro = api.slice(api.indexOf("the first-view module"), api.indexOf("text module `www/pkg/fullcar_text.js`"));
  const listed = new Set([...intro.matchAll(/`([a-zA-Z]\w*)`/g)].map((m) => m[1]));
  const exportsOf = (module) => Object.keys(module).filter((k) => typeof module[k] === "function" && !["default", "initSync", "start"].includes(k));
  const firstExports = exportsOf(first);
  assert.deepEqual(firstExports.filter((name) => !Object.keys(solver).includes(name)), [], "every first-view export is a numeric-module export");
  assert.deepEqual(firstExports.filter((name) => !listed.has(name)), [], "the README lists every first-view export");
  const methods = Object.getOwnPropertyNames(first.Car.prototype).filter((k) => !["constructor", "free", "__destroy_into_raw"].includes(k) && !k.startsWith("__"));
  assert.deepEqual(methods.filter((name) => !listed.has(name)), [], "the README lists every first-view Car method");
  assert.ok(!("frequencyResponse" in first.Car.prototype), "the responses are only in the numeric module");
});

test("the README's example runs: stiffer front springs raise the fundamental", () => {
  // The example's car has stiffer front springs (k2 = 60000 N/m), which raise the fundamental.
  const car = { ...solver.defaultParameters(), k2: 60000 };
  const modes = solver.naturalModes(car);
  assert.equal(modes.length, 7);
  assert.ok(modes[0].frequencyHz > 1.795, "stiffer front springs raise the fundamental");
  assert.deepEqual([...new Set(modes.map((m) => m.group))].sort(), [1, 2]);
});

test("the README's text-module example shows what the module returns", () => {
  const shown = /symbolicMatrices\(\)\.symbolic\.K\.latex\[3\]\[3\];\s*\/\/ "([^"]+)"/.exec(readme);
  assert.ok(shown, "the README has the example");
  assert.equal(text.symbolicMatrices().symbolic.K.latex[3][3], shown[1]);
  // eq. (12), an entry of the paper's printed K: 2(k2 L1² + k3 L2²).
  assert.equal(shown[1], "2(k_2L_1^{2} + k_3L_2^{2})");
  // "from the coordinates to eq. (20), then the actuators": the first step sets up the coordinates,
  // the paper's last ends in eq. (20), and one step beyond the paper adds the actuators' Bu F.
  const steps = text.derivation(solver.defaultParameters()).steps;
  assert.match(steps[0].title, /coordinates/i);
  assert.ok(steps.at(-2).equations.some((e) => /^\(20/.test(e.label)), "the paper's last step holds eq. (20)");
  assert.ok(steps.at(-1).equations.some((e) => /B_u F/.test(e.latex)), "the step beyond the paper adds Bu F");
});
