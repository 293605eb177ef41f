// The phone path (www/lib/motion.js): a known vertical sine recorded by a tilted phone, with
// gravity, a horizontal sway and uneven sample times, comes back as its own RMS after gravity is
// removed, whichever sign the platform gives the including-gravity vector.
import { test } from "node:test";
import assert from "node:assert/strict";
import { verticalAcceleration, fromDeviceMotionEvent, resample, lowPass, GRAVITY } from "../../www/lib/motion.js";

/** The rotation from the world (x east, y north, z up) to the device, by yaw, pitch and roll. */
function rotation(yaw, pitch, roll) {
  const [cy, sy, cp, sp, cr, sr] = [Math.cos(yaw), Math.sin(yaw), Math.cos(pitch), Math.sin(pitch), Math.cos(roll), Math.sin(roll)];
  const z = [[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]];
  const x = [[1, 0, 0], [0, cp, -sp], [0, sp, cp]];
  const y = [[cr, 0, sr], [0, 1, 0], [-sr, 0, cr]];
  const mul = (a, b) => a.map((row) => b[0].map((_, j) => row.reduce((s, v, k) => s + v * b[k][j], 0)));
  return mul(y, mul(x, z));
}

function recording(sign) {
  // 60 s at a nominal 60 Hz with ±3 ms jitter (seeded), a 1.5 Hz vertical sine of 1 m/s², a
  // 0.7 Hz sway of 0.5 m/s² along the world's x.
  const R = rotation(0.9, 0.6, -0.35);
  let seed = 12345;
  const random = () => ((seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648);
  const samples = [];
  let t = 0;
  while (t < 60) {
    const world = [0.5 * Math.sin(2 * Math.PI * 0.7 * t), 0, GRAVITY + Math.sin(2 * Math.PI * 1.5 * t)];
    const device = R.map((row) => sign * row.reduce((s, v, k) => s + v * world[k], 0));
    samples.push(fromDeviceMotionEvent({ accelerationIncludingGravity: { x: device[0], y: device[1], z: device[2] }, interval: 16.7, timeStamp: 1000 + 1000 * t }));
    t += (16.7 + 6 * (random() - 0.5)) / 1000;
  }
  return samples;
}

for (const [convention, sign] of [["+g upward at rest (Chrome)", 1], ["−g upward at rest (older Safari)", -1]]) {
  test(`a tilted phone's vertical sine keeps its RMS after gravity is removed, ${convention}`, () => {
    const r = verticalAcceleration(recording(sign), { sampleRateHz: 100 });
    assert.equal(r.sampleRateHz, 100);
    assert.ok(Math.abs(r.gravity - GRAVITY) < 0.01, `gravity ${r.gravity}`);
    // The middle 50 s, away from the low-pass's ends.
    const middle = r.vertical.subarray(500, r.vertical.length - 500);
    const rms = Math.sqrt(middle.reduce((s, v) => s + v * v, 0) / middle.length);
    assert.ok(Math.abs(rms / Math.SQRT1_2 - 1) < 0.01, `RMS ${rms} against ${Math.SQRT1_2}`);
    // It is the sine itself, upward positive, not just its size.
    let dot = 0;
    for (let k = 500; k < r.vertical.length - 500; k += 1) dot += r.vertical[k] * Math.sin(2 * Math.PI * 1.5 * r.time[k]);
    assert.ok(dot / (r.vertical.length - 1000) > 0.49, `in phase: ${dot / (r.vertical.length - 1000)}`);
  });
}

test("resampling and the zero-phase low-pass do what they say", () => {
  // A ramp resamples to a ramp; a constant passes the low-pass unchanged.
  const times = Float64Array.from([0, 0.013, 0.02, 0.031, 0.04]);
  const out = resample(times, times.map((t) => 3 * t), 100);
  assert.deepEqual([...out].map((v) => Math.round(v * 1e9) / 1e9), [0, 0.03, 0.06, 0.09, 0.12]);
  const constant = lowPass(new Float64Array(500).fill(9.8), 100, 0.1);
  assert.ok(constant.every((v) => Math.abs(v - 9.8) < 1e-12));
});
