// The link's parser and writer (www/lib/hash.js) with the composer's rules (www/lib/signals.js):
// what a link can carry, what it refuses, and that writing then parsing gives the state back.
import { test } from "node:test";
import assert from "node:assert/strict";
import { parseHash, buildHash } from "../../www/lib/hash.js";
import fs from "node:fs";
import { initSync, modelInfo } from "../../www/pkg/fullcar_first.js";
import { createModel } from "../../www/lib/model.js";
import { SIGNAL_RULE, BUMP_RULE, ISO_RULE, signalToList, signalFromList, bumpToList, bumpFromList, defaultSignals, defaultBump } from "../../www/lib/signals.js";

// The rules hold the solver's vocabulary (signal kinds, bump sides and shapes, road classes) once
// the model is built from modelInfo(), as the page builds it; the wheels are the model's.
initSync({ module: fs.readFileSync(new URL("../../www/pkg/fullcar_first_bg.wasm", import.meta.url)) });
const WHEELS = createModel({ info: modelInfo() }).wheelNames;
const schema = { parameters: ["k2", "m3"], presets: ["paper"], view: { bump: BUMP_RULE, iso: ISO_RULE, y1: SIGNAL_RULE, y2: SIGNAL_RULE, T: { number: true, min: 0.01, max: 120 } } };

test("a composed input is read from its list form", () => {
  const parsed = parseHash("#bump=1.2,-0.05,30,right,pulse&iso=E,90,7&y1=harmonic,0.01,2.5,90,0&y2=none&T=3", schema);
  assert.deepEqual(parsed.problems, []);
  assert.deepEqual(bumpFromList(parsed.view.bump), { length: 1.2, height: -0.05, speedKmh: 30, sides: "right", shape: "pulse" });
  assert.deepEqual(parsed.view.iso, ["E", 90, 7]);
  assert.deepEqual(signalFromList(parsed.view.y1), { kind: "harmonic", amplitude: 0.01, frequencyHz: 2.5, phaseDeg: 90, delay: 0 });
  assert.deepEqual(signalFromList(parsed.view.y2), { kind: "none" });
  assert.equal(parsed.view.T, 3);
});

test("malformed lists are refused and named, never applied", () => {
  for (const [text, key] of [
    ["bump=1.2,0.05,30,right", "bump"], // too few items
    ["bump=1.2,0.05,30,upside,pulse", "bump"], // unknown side
    ["bump=1.2,x,30,right,pulse", "bump"], // not a number
    ["bump=1.2,,30,right,pulse", "bump"], // empty is not zero
    ["iso=Z,90,1", "iso"],
    ["iso=C,90,-1", "iso"], // a seed is not negative
    ["iso=C,90,1.5", "iso"], // nor a fraction
    ["iso=C,0,1", "iso"], // the composer's speeds start at 0.1 km/h
    ["bump=0,0.05,30,right,pulse", "bump"], // nor a bump of no length
    ["y1=pulse,0.1,0.05", "y1"], // a pulse has three fields
    ["y1=teleport,1", "y1"],
    ["y1=none,1", "y1"],
    ["T=0", "T"],
  ]) {
    const parsed = parseHash(`#${text}`, schema);
    assert.equal(parsed.view[key], undefined, text);
    assert.equal(parsed.problems.length, 1, text);
    assert.match(parsed.problems[0], new RegExp(`view setting ${key} = `), text);
  }
});

test("what the page writes it reads back, and defaults stay out of the link", () => {
  const signals = defaultSignals(WHEELS);
  signals.y2 = { kind: "impulse", velocity: 250, width: 0.002, delay: 1.5 };
  const bump = { ...defaultBump(), height: 0.12 };
  const view = { bump: bumpToList(bump), y1: signalToList(signals.y1), y2: signalToList(signals.y2), T: 4 };
  const viewDefaults = { bump: bumpToList(defaultBump()), y1: signalToList(defaultSignals(WHEELS).y1), y2: signalToList(defaultSignals(WHEELS).y2), T: 4 };
  const text = buildHash({ preset: "paper", defaultPreset: "paper", params: { k2: 60000, m3: 1000 }, base: { k2: 50000, m3: 1000 }, view, viewDefaults });
  assert.equal(text, "k2=60000&bump=0.9,0.12,20,both,halfSine&y2=impulse,250,0.002,1.5");
  const parsed = parseHash(`#${text}`, schema);
  assert.deepEqual(parsed.problems, []);
  assert.deepEqual(bumpFromList(parsed.view.bump), bump);
  assert.deepEqual(signalFromList(parsed.view.y2), signals.y2);
});
