// The road profile the page rates and drives, one for the whole page: the ready profile
// (data/road-class-c.json, made by this project's road generator) until a file is chosen in this
// browser session, then that file's. A file is read here (lib/profile-csv.js, in a worker when the
// browser allows one, so that a million lines do not hold up the page) and kept in memory only:
// its data never leave the browser. No DOM; the figures listen with onProfileChange().

import { parseProfileCsv } from "./profile-csv.js";

/** The units the ready profile's file may state, in metres. */
const UNITS = { m: 1, mm: 1e-3 };

let current = null;
let version = 0;
let readyLoading = null;
const listeners = new Set();

/** The profile in use, or null before the ready one has loaded: see `describe` for its fields. */
export function currentProfile() {
  return current;
}

/** Call `callback(profile)` whenever the profile in use changes; returns the function that stops it. */
export function onProfileChange(callback) {
  listeners.add(callback);
  return () => listeners.delete(callback);
}

/**
 * Make `profile` the one in use: `{ origin: "ready" | "file", name, distance, left, right, warnings,
 * about }`, series in metres (`right` null for a single track). It gets an `id` (new for every
 * profile) and its length and point count.
 */
export function useProfile(profile) {
  const n = profile.distance.length;
  current = Object.freeze({
    ...profile,
    right: profile.right ?? null,
    warnings: profile.warnings ?? [],
    id: ++version,
    points: n,
    length: profile.distance[n - 1] - profile.distance[0],
  });
  for (const callback of listeners) callback(current);
  return current;
}

/** The ready profile as the page uses it: distances from its spacing, elevations in metres. */
function fromReadyFile(data) {
  const scale = UNITS[data.unit];
  if (!scale || !Array.isArray(data.left) || !(data.spacing > 0)) throw new Error("the ready profile's file is not in the expected form");
  const n = data.left.length;
  const distance = Float64Array.from({ length: n }, (_, i) => i * data.spacing);
  const track = (values) => (Array.isArray(values) ? Float64Array.from(values, (z) => z * scale) : null);
  return { origin: "ready", name: "the ready profile", distance, left: track(data.left), right: track(data.right), roadClass: data.roadClass, spacing: data.spacing, warnings: [] };
}

/**
 * The ready profile (loaded once). A JSON module, so that the single-file build carries it inline;
 * where a browser has no JSON modules it is fetched.
 */
export function readyProfile() {
  readyLoading ??= import("../data/road-class-c.json", { with: { type: "json" } })
    .then((module) => module.default)
    .catch(() => fetch(new URL("../data/road-class-c.json", import.meta.url)).then((response) => {
      if (!response.ok) throw new Error(`the ready profile could not be loaded (HTTP ${response.status})`);
      return response.json();
    }))
    .then(fromReadyFile);
  readyLoading.catch(() => { readyLoading = null; }); // a later call tries again
  return readyLoading;
}

/** The profile in use, loading the ready one first when there is none yet. */
export async function ensureProfile() {
  if (current) return current;
  const ready = await readyProfile();
  return current ?? useProfile(ready);
}

/** Go back to the ready profile. */
export async function useReadyProfile() {
  return useProfile(await readyProfile());
}

/** The worker's refusal of a file as the reader threw it: its message, line and column. */
function refusal(data) {
  const error = new Error(data.message);
  if (data.line) Object.assign(error, { name: "ProfileCsvError", line: data.line, column: data.column ?? 0 });
  return error;
}

/** Read the CSV text in a worker; resolves to the reader's result, or null when no worker can run. */
function readInWorker(file) {
  let worker;
  try {
    worker = new Worker(new URL("./profile-worker.js", import.meta.url), { type: "module" });
  } catch {
    return Promise.resolve(null); // no workers here (a page opened from a file, a strict policy)
  }
  return new Promise((resolve, reject) => {
    let started = false;
    worker.addEventListener("message", ({ data }) => {
      if (data.started) {
        started = true;
        return;
      }
      worker.terminate();
      if (data.ok) resolve(data.profile);
      else reject(refusal(data));
    });
    // A worker that could not start (its script missing or refused) falls back to this thread.
    worker.addEventListener("error", (event) => {
      event.preventDefault();
      worker.terminate();
      if (started) reject(new Error(`the file could not be read: ${event.message || "the reader stopped"}`));
      else resolve(null);
    });
    worker.postMessage({ file });
  });
}

/**
 * Read a CSV file into a profile (not yet in use: `useProfile` it). Rejects with the reader's
 * ProfileCsvError (its `line` and `column`) for a file it cannot read.
 */
export async function readProfileFile(file) {
  const parsed = (await readInWorker(file)) ?? parseProfileCsv(await file.text());
  return { origin: "file", name: file.name, distance: parsed.distance, left: parsed.left, right: parsed.right ?? null, warnings: parsed.warnings, units: parsed.units };
}

/**
 * The profile's points between `from` and `to` (m from its start), as the solver takes them: the
 * stretch a run drives, with one point either side so that it covers the whole stretch.
 */
export function stretch(profile, from, to) {
  const { distance } = profile;
  const origin = distance[0];
  const index = (d) => {
    let lo = 0;
    let hi = distance.length - 1;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (distance[mid] - origin < d) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  const first = Math.max(0, index(from) - 1);
  const last = Math.min(distance.length, index(to) + 2);
  const part = (series) => (series ? series.subarray(first, last) : null);
  return { distance: part(distance), left: part(profile.left), right: part(profile.right) };
}

/**
 * At most 2 × `buckets` points per track for a plot: each bucket's lowest and highest point of each
 * track, in the order they come, drawn at the bucket's first and middle distance (less than a pixel
 * apart), so that the line keeps each track's envelope however many points the profile has.
 */
export function decimate(profile, buckets = 1500) {
  const { distance, left, right } = profile;
  const n = distance.length;
  if (n <= 2 * buckets) return { distance, left, right };
  const size = n / buckets;
  const out = { distance: new Float64Array(2 * buckets), left: new Float64Array(2 * buckets), right: right ? new Float64Array(2 * buckets) : null };
  const extremes = (series, start, end, target, b) => {
    let low = start;
    let high = start;
    for (let i = start + 1; i < end; i += 1) {
      if (series[i] < series[low]) low = i;
      if (series[i] > series[high]) high = i;
    }
    target[2 * b] = series[Math.min(low, high)];
    target[2 * b + 1] = series[Math.max(low, high)];
  };
  for (let b = 0; b < buckets; b += 1) {
    const start = Math.floor(b * size);
    const end = Math.max(start + 2, Math.min(n, Math.floor((b + 1) * size)));
    out.distance[2 * b] = distance[start];
    out.distance[2 * b + 1] = distance[(start + end) >> 1];
    extremes(left, start, end, out.left, b);
    if (right) extremes(right, start, end, out.right, b);
  }
  return out;
}
