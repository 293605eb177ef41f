// The TypeScript declarations of the three wasm modules (www/pkg/*.d.ts, from `make build`):
// tests/types/example.ts, a caller of every export, type-checks with `tsc --noEmit`; no export's
// signature is `any`; and tests/types/wrong.ts, calls with a wrong key or a wrong type, fails on
// exactly the lines it marks, so the types refuse what the modules refuse.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";

const root = fileURLToPath(new URL("../../", import.meta.url));
const tsc = root + "node_modules/typescript/bin/tsc";
const modules = ["fullcar_first", "fullcar", "fullcar_text"];

/** `tsc --noEmit -p PROJECT` from the repository's root: its exit status and its output. */
function typecheck(project) {
  const run = spawnSync(process.execPath, [tsc, "--noEmit", "--pretty", "false", "-p", project], { cwd: root, encoding: "utf8" });
  return { status: run.status, output: `${run.stdout}${run.stderr}` };
}

/** The exported functions and the `Car` class's members declared in a module's .d.ts. */
function declaredExports(module) {
  const file = `${root}www/pkg/${module}.d.ts`;
  assert.ok(fs.existsSync(file), `${file} is missing: run \`make build\` first`);
  const source = fs.readFileSync(file, "utf8");
  const functions = [...source.matchAll(/^export function (\w+)\((.*)\): (.*);$/gm)].map(([, name, params, result]) => ({ name, signature: `${params}): ${result}` }));
  const car = source.match(/^export class Car \{\n([\s\S]*?)^\}/m);
  const methods = car ? [...car[1].matchAll(/^ {4}(\w+)\((.*)\)(?:: (.*))?;$/gm)].map(([, name, params, result = ""]) => ({ name: `Car.${name}`, signature: `${params}): ${result}` })) : [];
  return [...functions, ...methods].filter(({ name }) => !["initSync", "Car.free"].includes(name));
}

test("the example caller type-checks against the three modules' declarations", () => {
  const { status, output } = typecheck("tests/types");
  assert.equal(status, 0, `tsc --noEmit -p tests/types failed:\n${output}`);
});

test("every export of the three modules is typed, none as any, and the example calls each", () => {
  const example = fs.readFileSync(root + "tests/types/example.ts", "utf8");
  let count = 0;
  for (const module of modules) {
    const exports = declaredExports(module);
    assert.ok(exports.length >= 3, `${module}.d.ts declares ${exports.length} exports`);
    for (const { name, signature } of exports) {
      count += 1;
      assert.doesNotMatch(signature, /\bany\b/, `${module}: ${name}(${signature} names any`);
      const call = name === "Car.constructor" ? /new (first|solver)\.Car\(/ : new RegExp(`\\.${name.replace("Car.", "")}\\(`);
      assert.match(example, call, `tests/types/example.ts never calls ${module}'s ${name}`);
    }
  }
  assert.ok(count >= 59, `${count} exports typed across the three modules`);
});

test("a wrong option key, a missing field or a wrong type fails type-checking on the line that has it", () => {
  const wrong = fs.readFileSync(root + "tests/types/wrong.ts", "utf8").split("\n");
  const marked = wrong.flatMap((line, i) => (line.includes("// refused:") ? [i + 1] : []));
  assert.ok(marked.length >= 8, `wrong.ts marks ${marked.length} lines`);
  const { status, output } = typecheck("tests/types/tsconfig.wrong.json");
  assert.notEqual(status, 0, "wrong.ts type-checked: the declarations accept anything");
  const failing = [...new Set([...output.matchAll(/wrong\.ts\((\d+),\d+\): error/g)].map((m) => Number(m[1])))].sort((a, b) => a - b);
  assert.deepEqual(failing, marked, `the lines tsc refused are not the marked ones:\n${output}`);
});
