// trackCoherence: the coherence model's curve, against Chrono's formula written out here,
// γ(Ω) = (1 + (Ω·b^a/Ω_p)^w)^−p with Ω = 2πn, for every preset modelInfo() lists, and its
// refusals at the fields the caller wrote.
import { test } from "node:test";
import assert from "node:assert/strict";
import fs from "node:fs";
import * as fc from "../../www/pkg/fullcar.js";

fc.initSync({ module: fs.readFileSync(new URL("../../www/pkg/fullcar_bg.wasm", import.meta.url)) });

test("the coherence model's curve is Chrono's formula for each preset, and γ² its square", () => {
  const wavenumber = [0, 0.01, 0.1, 0.3, 1, 3];
  const { coherencePresets, defaultCoherence } = fc.modelInfo().roads;
  for (const b of [1.5, 1.2]) {
    for (const preset of coherencePresets) {
      const r = fc.trackCoherence({ wavenumber, trackWidth: b, coherence: { preset: preset.class } });
      wavenumber.forEach((n, i) => {
        const expected = (1 + ((2 * Math.PI * n * b ** preset.a) / preset.omegaP) ** preset.w) ** -preset.p;
        assert.ok(Math.abs(r.coherence[i] - expected) < 1e-14, `${preset.class}, b ${b}, n ${n}: ${r.coherence[i]} against ${expected}`);
        assert.ok(Math.abs(r.squared[i] - expected ** 2) < 1e-14);
      });
    }
  }
  // Without `coherence`, the default preset; the README's class C numbers for b = 1.5 m.
  const plain = fc.trackCoherence({ wavenumber: [0.1, 1], trackWidth: 1.5 });
  const named = fc.trackCoherence({ wavenumber: [0.1, 1], trackWidth: 1.5, coherence: { preset: defaultCoherence } });
  assert.deepEqual(plain.coherence, named.coherence);
  assert.equal(plain.coherence[0].toFixed(2), "0.88");
  assert.equal(plain.coherence[1].toFixed(3), "0.045");
});

test("a wavenumber, track width or preset out of range is refused at its field", () => {
  const field = (options) => {
    try {
      fc.trackCoherence(options);
    } catch (error) {
      return error.field;
    }
    return null;
  };
  assert.equal(field({ wavenumber: [0.1, -1], trackWidth: 1.5 }), "wavenumber[1]");
  assert.equal(field({ wavenumber: [0.1, NaN], trackWidth: 1.5 }), "wavenumber[1]");
  assert.equal(field({ wavenumber: [0.1], trackWidth: 0 }), "trackWidth");
  assert.equal(field({ wavenumber: [0.1] }), "trackWidth");
  assert.equal(field({ trackWidth: 1.5 }), "wavenumber");
  assert.equal(field({ wavenumber: [0.1], trackWidth: 1.5, coherence: { preset: "F" } }), "coherence.preset");
  assert.equal(field({ wavenumber: [0.1], trackWidth: 1.5, tracks: "coherent" }), "tracks");
});
