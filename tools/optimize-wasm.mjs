// Optimise a wasm file in place with binaryen's wasm-opt, when it is available: -O3 by default (for
// the solver: measured, -Oz saves under 1 % more and makes the transient 1.5 times slower), -Oz
// with `--size` (for the text module, which runs once per view, not per frame).
// wasm-opt is optional (as in ruffle's build_wasm.ts): if it is missing or fails, say so and leave
// the file as it is, exiting 0, so the build still succeeds with the unoptimised module.
import fs from "node:fs";
import path from "node:path";
import os from "node:os";
import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const file = process.argv[2];
const level = process.argv.includes("--size") ? "-Oz" : "-O3";
if (!file) {
  console.error("usage: node tools/optimize-wasm.mjs FILE.wasm [--size]");
  process.exit(2);
}
if (!fs.existsSync(file)) {
  console.error(`optimize-wasm: ${file} does not exist`);
  process.exit(2);
}

// Features rustc's wasm32-unknown-unknown output uses (rustc ≥ 1.82 enables these by default).
// wasm-opt validates against its own default feature set (MVP), so each must be enabled explicitly.
const features = [
  "--enable-bulk-memory",
  "--enable-bulk-memory-opt",
  "--enable-nontrapping-float-to-int",
  "--enable-sign-ext",
  "--enable-mutable-globals",
  "--enable-multivalue",
  "--enable-reference-types",
];

const kib = (bytes) => `${(bytes / 1024).toFixed(1)} KiB`;
const before = fs.statSync(file).size;
const binary = path.join(root, "node_modules", ".bin", process.platform === "win32" ? "wasm-opt.cmd" : "wasm-opt");
if (!fs.existsSync(binary)) {
  console.log(`optimize-wasm: wasm-opt not found at ${path.relative(root, binary)} (run npm ci); ` +
    `leaving ${file} unoptimised (${kib(before)})`);
  process.exit(0);
}

const temporary = path.join(os.tmpdir(), `optimize-wasm-${process.pid}.wasm`);
const result = spawnSync(binary, [file, level, ...features, "-o", temporary], { encoding: "utf8" });
if (result.status !== 0 || !fs.existsSync(temporary)) {
  const reason = (result.error?.message || result.stderr || `exit status ${result.status}`).trim().split("\n").slice(0, 5).join("\n  ");
  console.log(`optimize-wasm: wasm-opt failed, leaving ${file} unoptimised (${kib(before)}):\n  ${reason}`);
  fs.rmSync(temporary, { force: true });
  process.exit(0);
}
const after = fs.statSync(temporary).size;
if (after >= before) {
  console.log(`optimize-wasm: ${file} is already as small (${kib(before)}); unchanged`);
  fs.rmSync(temporary, { force: true });
  process.exit(0);
}
fs.copyFileSync(temporary, file);
fs.rmSync(temporary, { force: true });
console.log(`optimize-wasm: ${file} ${kib(before)} → ${kib(after)} (${((1 - after / before) * 100).toFixed(0)} % smaller, wasm-opt ${level})`);
