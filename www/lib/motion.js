// A phone's recording as a vertical acceleration (no DOM): from DeviceMotionEvent-like samples
// (accelerationIncludingGravity x, y, z in m/s² in the device's frame, with their times), the
// samples are resampled to a uniform rate, the gravity direction is estimated as a slow low-pass
// of the including-gravity vector, and the acceleration is projected on it with gravity removed.
// The projection does not depend on the platform's sign convention (Chrome reads +g upward at
// rest, older Safari −g): both the vector and its low-pass change sign together.

/** Standard gravity, m/s². */
export const GRAVITY = 9.80665;

/** The default rate records are resampled to, Hz. */
export const DEFAULT_RATE_HZ = 100;

/**
 * The default corner of the gravity low-pass, Hz: well below a car body's bounce (1–2 Hz), whose
 * acceleration the zero-phase low-pass then passes into the gravity estimate by 1/(1 + (f/fc)²),
 * below 1 % from 1 Hz on.
 */
export const DEFAULT_GRAVITY_CUTOFF_HZ = 0.1;

/** One DeviceMotionEvent (or an object like it) as { x, y, z, interval, timeStamp }: reads only its properties. */
export function fromDeviceMotionEvent(event) {
  const a = event.accelerationIncludingGravity ?? {};
  return { x: a.x, y: a.y, z: a.z, interval: event.interval, timeStamp: event.timeStamp };
}

/**
 * The sample times in seconds from t = 0: from `timeStamp` (ms) where every sample has one and
 * they increase, else from `interval` (ms by the specification; a value below 1 is read as
 * seconds, as older Safari gave it), else at `fallbackRateHz`.
 */
export function sampleTimes(samples, fallbackRateHz = DEFAULT_RATE_HZ) {
  const n = samples.length;
  const times = new Float64Array(n);
  const stamped = n > 1 && samples.every((s, k) => Number.isFinite(s.timeStamp) && (k === 0 || s.timeStamp > samples[k - 1].timeStamp));
  if (stamped) {
    for (let k = 0; k < n; k += 1) times[k] = (samples[k].timeStamp - samples[0].timeStamp) / 1000;
    return times;
  }
  for (let k = 1; k < n; k += 1) {
    const interval = samples[k].interval;
    const step = Number.isFinite(interval) && interval > 0 ? (interval < 1 ? interval : interval / 1000) : 1 / fallbackRateHz;
    times[k] = times[k - 1] + step;
  }
  return times;
}

/** Linear interpolation of values at increasing `times` (s) onto a uniform grid at `rateHz` from t = times[0]. */
export function resample(times, values, rateHz) {
  const n = times.length;
  if (n === 0) return new Float64Array(0);
  const count = Math.floor((times[n - 1] - times[0]) * rateHz + 1e-9) + 1;
  const out = new Float64Array(count);
  let j = 0;
  for (let k = 0; k < count; k += 1) {
    const t = times[0] + k / rateHz;
    while (j < n - 2 && times[j + 1] < t) j += 1;
    if (n === 1) {
      out[k] = values[0];
      continue;
    }
    const span = times[j + 1] - times[j];
    const w = span > 0 ? Math.min(1, Math.max(0, (t - times[j]) / span)) : 0;
    out[k] = values[j] + w * (values[j + 1] - values[j]);
  }
  return out;
}

/**
 * A zero-phase low-pass: a first-order smoother run forward and then backward (gain
 * 1/(1 + (f/fc)²), no delay), each pass started from the mean of the first (last) second so that
 * a signal that starts away from zero does not ring.
 */
export function lowPass(values, rateHz, cutoffHz) {
  const n = values.length;
  const out = new Float64Array(n);
  if (n === 0) return out;
  const alpha = 1 - Math.exp((-2 * Math.PI * cutoffHz) / rateHz);
  const head = Math.max(1, Math.min(n, Math.round(rateHz)));
  let y = 0;
  for (let k = 0; k < head; k += 1) y += values[k] / head;
  for (let k = 0; k < n; k += 1) {
    y += alpha * (values[k] - y);
    out[k] = y;
  }
  y = 0;
  for (let k = n - head; k < n; k += 1) y += out[k] / head;
  for (let k = n - 1; k >= 0; k -= 1) {
    y += alpha * (out[k] - y);
    out[k] = y;
  }
  return out;
}

/**
 * The vertical acceleration of uniform x, y, z samples (m/s², including gravity, any frame that
 * moves slowly against gravity): with g(t) the low-pass of the vector and ĝ = g/|g|, the vertical
 * is (a − g)·ĝ, positive upward whatever the platform's sign. Returns { vertical, gravity } with
 * gravity the mean |g|, m/s².
 */
export function verticalFromAxes(x, y, z, rateHz, { gravityCutoffHz = DEFAULT_GRAVITY_CUTOFF_HZ } = {}) {
  const [gx, gy, gz] = [x, y, z].map((axis) => lowPass(axis, rateHz, gravityCutoffHz));
  const n = x.length;
  const vertical = new Float64Array(n);
  let gravity = 0;
  for (let k = 0; k < n; k += 1) {
    const norm = Math.hypot(gx[k], gy[k], gz[k]);
    gravity += norm / n;
    vertical[k] = norm > 0 ? ((x[k] - gx[k]) * gx[k] + (y[k] - gy[k]) * gy[k] + (z[k] - gz[k]) * gz[k]) / norm : 0;
  }
  return { vertical, gravity };
}

/**
 * A recording of DeviceMotionEvent-like samples [{ x, y, z, interval?, timeStamp? }] as a vertical
 * acceleration at a uniform rate: { sampleRateHz, time (Float64Array, s), vertical (Float64Array,
 * m/s², gravity removed), gravity (mean |g|, m/s²), dropped (samples without finite x, y, z) }.
 * A sample missing an axis (a device that gave null) is left out before resampling.
 */
export function verticalAcceleration(samples, { sampleRateHz = DEFAULT_RATE_HZ, gravityCutoffHz = DEFAULT_GRAVITY_CUTOFF_HZ } = {}) {
  const all = sampleTimes(samples, sampleRateHz);
  const kept = [];
  for (let k = 0; k < samples.length; k += 1) {
    const s = samples[k];
    if (Number.isFinite(s.x) && Number.isFinite(s.y) && Number.isFinite(s.z) && (kept.length === 0 || all[k] > all[kept[kept.length - 1]])) kept.push(k);
  }
  const times = Float64Array.from(kept, (k) => all[k]);
  const axis = (name) => resample(times, Float64Array.from(kept, (k) => samples[k][name]), sampleRateHz);
  const [x, y, z] = ["x", "y", "z"].map(axis);
  const { vertical, gravity } = verticalFromAxes(x, y, z, sampleRateHz, { gravityCutoffHz });
  const time = Float64Array.from(vertical, (_, k) => k / sampleRateHz);
  return { sampleRateHz, time, vertical, gravity, dropped: samples.length - kept.length };
}
