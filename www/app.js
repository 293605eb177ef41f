// The page's controller. It loads the wasm solver, holds the single `state` object that every figure
// reads, mounts the figures (each in its own module, imported dynamically so one missing or failing
// figure cannot break the page), and recomputes results when the car changes.
//
// Recomputation is lazy and coalesced: input events only record what changed; one
// requestAnimationFrame callback validates the new parameters, recomputes the results that the
// visible figures need, and calls update(state) on those figures. Figures scrolled out of view stay
// stale until they come into view. A computation that takes longer than a frame is deferred until the
// input settles, and its figure keeps showing the last result meanwhile.
import init, * as fc from "./pkg/fullcar.js";
import { initTheme, setTheme, storedTheme, effectiveTheme } from "./lib/theme.js";
import { parseHash, buildHash } from "./lib/hash.js";
import { el, clear } from "./lib/dom.js";
import {
  WHEELS, SIGNAL_RULE, BUMP_RULE, ISO_RULE, defaultSignals, defaultBump, defaultIso, defaultHarmonics,
  signalToList, signalFromList, bumpToList, bumpFromList, isoToList, isoFromList,
} from "./lib/signals.js";

/**
 * Every panel of the page: the module that draws it and the results it reads. `text: true` marks
 * the panels that typeset equations: they need the second wasm module (symbolic matrices,
 * derivation, errata), which is loaded when the first of them mounts.
 */
const FIGURES = {
  parameters: { load: () => import("./figures/parameters.js"), needs: [] },
  derivation: { load: () => import("./figures/derivation.js"), needs: ["derivation", "matrices"], text: true },
  matrices: { load: () => import("./figures/matrices.js"), needs: ["matrices"], text: true },
  frequencies: { load: () => import("./figures/frequencies.js"), needs: ["modes", "damped"] },
  modes: { load: () => import("./figures/modes.js"), needs: ["modes", "damped", "matrices"] },
  iteration: { load: () => import("./figures/iteration.js"), needs: ["iteration", "modes"] },
  reduced: { load: () => import("./figures/reduced.js"), needs: ["reduced", "modes"] },
  frf: { load: () => import("./figures/frf.js"), needs: ["modes", "damped", "frf", "frfRk4"] },
  road: { load: () => import("./figures/road.js"), needs: ["road", "modes"] },
  transient: { load: () => import("./figures/transient.js"), needs: ["transient"] },
};

/** The results every figure can ask for; figure modules may add their own (`export const computations`). */
const COMPUTATIONS = {
  matrices: (s) => s.fc.systemMatrices(s.params),
  modes: (s) => s.fc.naturalModes(s.params),
  damped: (s) => s.fc.dampedModes(s.params),
  iteration: (s) => s.fc.matrixIteration(s.params, {}),
  // The derivation's symbols never change; its numbers are only worth recomputing while they
  // are shown ("Substitute numbers" sets state.ui.derivationNumbers).
  derivation: (s) => {
    if (!s.text) return undefined; // the text module is not loaded yet
    if (s.results.derivation && !s.ui.derivationNumbers) return s.results.derivation;
    return s.text.derivation(s.params);
  },
  reduced: (s) => (typeof s.fc.reducedModels === "function" ? s.fc.reducedModels(s.params) : null),
};

/** The panels drawn before any other: the car's parameters and its natural frequencies. */
const FIRST_PANELS = ["parameters", "frequencies"];

/** A computation slower than this (ms) waits until the input settles instead of running every frame. */
const FRAME_BUDGET_MS = 14;
const SETTLE_MS = 160;

const state = {
  fc,
  text: null, // the text module, once loaded
  info: null,
  defaults: null,
  presets: [],
  presetId: null,
  base: null,
  params: null,
  results: {},
  errors: {},
  paramErrors: {},
  pending: {},
  ui: {
    paused: false,
    theme: "auto",
    panel: null,
    embed: false,
    derivationNumbers: false,
    frf: {},
    road: {},
    transient: {},
  },
  version: 0,
  app: null,
};

const mounted = new Map(); // name → { figure, section, host, status }
const visible = new Set();
const staleResults = new Set(Object.keys(COMPUTATIONS));
const dirtyFigures = new Set();
const durations = {}; // computation name → last duration in ms
const redrawTimes = {}; // figure name → last update() duration in ms
const deferredTimers = {};
let pendingEdits = {};
let frameRequested = false;
let hashTimer = null;
let lastWrittenHash = null;

/** Ask for one recompute+redraw on the next animation frame (many calls coalesce into one). */
function schedule() {
  if (frameRequested) return;
  frameRequested = true;
  requestAnimationFrame(frame);
}

function markAllStale() {
  for (const name of Object.keys(COMPUTATIONS)) staleResults.add(name);
  for (const name of mounted.keys()) dirtyFigures.add(name);
  state.version += 1;
}

/** Which field a solver error names ("parameter m3 = -1 is invalid…", "unknown field params.foo"). */
function fieldOfError(message) {
  const match = /parameter (\w+)\b/.exec(message) || /params\.(\w+)/.exec(message) || /\b(m[123]|I[1-4]|k[123]|c[123]|L[12]|B)\b/.exec(message);
  return match ? match[1] : null;
}

/** Validate pending parameter edits; commit the valid ones, report the invalid ones at their fields. */
function applyPendingEdits() {
  const edits = pendingEdits;
  pendingEdits = {};
  if (!Object.keys(edits).length) return false;
  let candidate = { ...state.params, ...edits };
  const rejected = {};
  for (let attempt = 0; attempt <= Object.keys(edits).length; attempt += 1) {
    try {
      const matrices = fc.systemMatrices(candidate);
      for (const name of Object.keys(edits)) if (!(name in rejected)) delete state.paramErrors[name];
      const changed = Object.keys(candidate).some((name) => candidate[name] !== state.params[name]);
      Object.assign(state.paramErrors, rejected);
      if (!changed) {
        dirtyFigures.add("parameters");
        return false;
      }
      state.params = candidate;
      markAllStale();
      state.results.matrices = matrices;
      staleResults.delete("matrices");
      scheduleHashWrite();
      return true;
    } catch (error) {
      const message = String(error?.message || error);
      let field = fieldOfError(message);
      if (!field || !(field in edits) || field in rejected) field = Object.keys(edits).find((n) => !(n in rejected));
      if (!field) break;
      const unit = state.info.parameters.find((p) => p.name === field)?.unit ?? "";
      rejected[field] = `${message}. The figures keep ${field} = ${state.params[field]} ${unit}.`.replace(/\.\. /, ". ");
      candidate = { ...candidate, [field]: state.params[field] };
    }
  }
  Object.assign(state.paramErrors, rejected);
  dirtyFigures.add("parameters");
  return false;
}

/** Compute one result now, keeping the last good one if the solver refuses. */
function compute(name) {
  const fn = COMPUTATIONS[name];
  if (!fn) return;
  const start = performance.now();
  try {
    const value = fn(state);
    if (value !== undefined) state.results[name] = value;
    delete state.errors[name];
  } catch (error) {
    state.errors[name] = String(error?.message || error);
  }
  durations[name] = performance.now() - start;
  delete state.pending[name];
  staleResults.delete(name);
}

/** Run a slow computation once the input has been quiet for a moment, then redraw its figures. */
function computeDeferred(name) {
  state.pending[name] = true;
  clearTimeout(deferredTimers[name]);
  deferredTimers[name] = setTimeout(() => {
    if (!staleResults.has(name)) return;
    compute(name);
    for (const [figureName, entry] of mounted) {
      if (FIGURES[figureName]?.needs.includes(name) || entry.needs?.includes(name)) dirtyFigures.add(figureName);
    }
    schedule();
  }, SETTLE_MS);
}

function isShown(name) {
  if (state.ui.embed) return name === state.ui.panel;
  return visible.has(name) || name === "parameters";
}

/**
 * Bring one figure up to date: compute its stale results (a slow or always-deferred one waits for
 * the input to settle instead, as does an RK4 cross-check), then redraw it and time the redraw.
 */
function refreshFigure(name, entry) {
  const needs = entry.needs || FIGURES[name]?.needs || [];
  for (const need of needs) {
    if (!staleResults.has(need)) continue;
    const slow = (durations[need] ?? 0) > FRAME_BUDGET_MS && state.results[need] !== undefined;
    if (slow || COMPUTATIONS[need]?.deferred) computeDeferred(need);
    else compute(need);
  }
  dirtyFigures.delete(name);
  const started = performance.now();
  try {
    entry.figure.update(state);
    entry.status.textContent = figureErrorText(needs);
    if (!entry.drawn) {
      entry.drawn = true;
      performance.mark(`fullcar-drawn-${name}`); // the first time this figure shows its results
    }
  } catch (error) {
    entry.status.textContent = `This figure could not redraw: ${error?.message || error}`;
    console.warn(`figure ${name}:`, error);
  }
  redrawTimes[name] = performance.now() - started;
}

function frame() {
  frameRequested = false;
  performance.mark("fullcar-frame-start");
  if (applyPendingEdits()) dirtyFigures.add("parameters");
  for (const [name, entry] of mounted) {
    if (!dirtyFigures.has(name) || !isShown(name)) continue;
    refreshFigure(name, entry);
  }
  performance.mark("fullcar-frame-end");
  performance.measure("fullcar-recompute", "fullcar-frame-start", "fullcar-frame-end");
  scheduleIdle();
}

/** Figures out of view catch up one at a time when the page is idle, so nothing stays stale for long. */
let idleRequested = false;
function scheduleIdle() {
  if (idleRequested || state.ui.embed) return;
  if (![...dirtyFigures].some((name) => mounted.has(name))) return;
  idleRequested = true;
  const run = (deadline) => {
    idleRequested = false;
    if (frameRequested) return; // the next frame reschedules
    for (const [name, entry] of mounted) {
      if (!dirtyFigures.has(name)) continue;
      if (deadline && deadline.timeRemaining() < 8) break;
      refreshFigure(name, entry);
      if (!deadline) break;
    }
    scheduleIdle();
  };
  if (typeof requestIdleCallback === "function") requestIdleCallback(run, { timeout: 1500 });
  else setTimeout(() => run(null), 200);
}

const RESULT_NAMES = {
  matrices: "the matrices", modes: "the natural modes", damped: "the damped modes", iteration: "the matrix iteration",
  derivation: "the derivation", reduced: "the simpler models", frf: "the frequency response",
  frfRk4: "the RK4 cross-check", road: "the road-speed response", transient: "the transient response",
};

/** One line per failed result: what failed, why (the solver's message), and what is shown instead. */
function figureErrorText(needs) {
  const lines = needs.filter((need) => state.errors[need]).map((need) => {
    const what = RESULT_NAMES[need] || need;
    const kept = state.results[need] ? "the last good result is shown" : "nothing to show yet";
    return `Could not compute ${what} (${kept}): ${state.errors[need]}`;
  });
  return lines.join(" · ");
}

// ---------------------------------------------------------------- the app interface for figures

const app = {
  /** Propose a new value for one parameter (validated and applied on the next frame). */
  setParameter(name, value) {
    pendingEdits[name] = value;
    schedule();
  },
  /** Report a value that could not even be read as a number; the last good value stays in effect. */
  setParameterError(name, message) {
    delete pendingEdits[name];
    if (message) state.paramErrors[name] = message;
    else delete state.paramErrors[name];
    dirtyFigures.add("parameters");
    schedule();
  },
  /** Switch to a preset car (all parameters replaced, errors cleared). */
  selectPreset(id) {
    const preset = state.presets.find((p) => p.id === id);
    if (!preset) return;
    state.presetId = id;
    state.base = { ...preset.params };
    state.params = { ...preset.params };
    state.paramErrors = {};
    pendingEdits = {};
    markAllStale();
    scheduleHashWrite();
    schedule();
  },
  /** Back to the current preset's values. */
  resetParameters() {
    app.selectPreset(state.presetId);
  },
  /** A figure's own settings changed: recompute the named results and redraw that figure. */
  invalidate(resultNames = [], figureName = null) {
    for (const result of resultNames) staleResults.add(result);
    if (figureName) dirtyFigures.add(figureName);
    for (const [name, entry] of mounted) {
      const needs = entry.needs || FIGURES[name]?.needs || [];
      if (resultNames.some((r) => needs.includes(r))) dirtyFigures.add(name);
    }
    scheduleHashWrite();
    schedule();
  },
  /** Register a result computed by a figure module, e.g. the frequency response. */
  registerComputation(name, fn, { deferred = false } = {}) {
    COMPUTATIONS[name] = fn;
    if (deferred) fn.deferred = true;
    staleResults.add(name);
  },
  /** Redraw a figure without recomputing anything (e.g. an animation setting changed). */
  redraw(figureName) {
    if (figureName) dirtyFigures.add(figureName);
    else for (const name of mounted.keys()) dirtyFigures.add(name);
    schedule();
  },
  /** The current URL fragment for this car and view (without "#"). */
  hash: () => currentHash(),
  /** Show messages in the page's banner (text only). */
  banner: (messages) => showBanner(messages),
};
state.app = app;

// ---------------------------------------------------------------- URL hash

/** View settings that travel in the link beside the parameters: key → { get, set, rule, fallback }. */
const VIEW_KEYS = {
  drive: {
    rule: { list: ["y1", "y2", "y3", "y4"] },
    get: () => state.ui.frf.drive,
    set: (v) => { state.ui.frf.drive = v; },
    fallback: ["y1"],
  },
  // Each wheel's sine: amplitudes in mm and phases in degrees, y1 to y4 (an anti-phase pair
  // excites roll; without its phases a link would show bounce).
  amp: {
    rule: { tuple: WHEELS.map(() => ({ number: true, min: 0, max: 10000 })) },
    get: () => state.ui.frf.wheels && WHEELS.map((w) => Number((state.ui.frf.wheels[w].amplitude * 1000).toPrecision(12))),
    set: (v) => {
      state.ui.frf.wheels ??= defaultHarmonics();
      WHEELS.forEach((w, i) => { state.ui.frf.wheels[w].amplitude = v[i] / 1000; });
    },
    fallback: WHEELS.map(() => 10),
  },
  phase: {
    rule: { tuple: WHEELS.map(() => ({ number: true, min: -1e6, max: 1e6 })) },
    get: () => state.ui.frf.wheels && WHEELS.map((w) => state.ui.frf.wheels[w].phaseDeg),
    set: (v) => {
      state.ui.frf.wheels ??= defaultHarmonics();
      WHEELS.forEach((w, i) => { state.ui.frf.wheels[w].phaseDeg = v[i]; });
    },
    fallback: WHEELS.map(() => 0),
  },
  fmax: {
    rule: { number: true, min: 1, max: 200 },
    get: () => state.ui.frf.fMax,
    set: (v) => { state.ui.frf.fMax = v; },
    fallback: 25,
  },
  frfq: {
    rule: { values: ["amplitude", "magnitude"] },
    get: () => state.ui.frf.quantity,
    set: (v) => { state.ui.frf.quantity = v; },
    fallback: "amplitude",
  },
  frfx: {
    rule: { values: ["lin", "log"] },
    get: () => (state.ui.frf.xLog ? "log" : "lin"),
    set: (v) => { state.ui.frf.xLog = v === "log"; },
    fallback: "lin",
  },
  frfy: {
    rule: { values: ["lin", "log"] },
    get: () => (state.ui.frf.yLog ? "log" : "lin"),
    set: (v) => { state.ui.frf.yLog = v === "log"; },
    fallback: "lin",
  },
  wavelength: {
    rule: { number: true, min: 0.01, max: 1000 },
    get: () => state.ui.road.wavelength,
    set: (v) => { state.ui.road.wavelength = v; },
    fallback: 10,
  },
  tracks: {
    rule: { values: ["inPhase", "antiPhase", "rightOnly"] },
    get: () => state.ui.road.tracks,
    set: (v) => { state.ui.road.tracks = v; },
    fallback: "inPhase",
  },
  case: {
    rule: { values: [] }, // filled with the transient preset ids once they are known
    get: () => state.ui.transient.caseId,
    set: (v) => { state.ui.transient.caseId = v; },
    fallback: null,
  },
  method: {
    rule: { values: ["rk4", "exact"] },
    get: () => state.ui.transient.method,
    set: (v) => { state.ui.transient.method = v; },
    fallback: "exact",
  },
  // The transient's duration and step (left out when they are the case's own), and a composed
  // input ("Compose your own…"): its kind, then the bump, the random road or each wheel's signal.
  T: {
    rule: { number: true, min: 0.01, max: 120 },
    get: () => state.ui.transient.duration,
    set: (v) => { state.ui.transient.duration = v; },
    fallback: () => transientCase()?.options.duration ?? 4,
  },
  dt: {
    rule: { number: true, min: 1e-5, max: 1 },
    get: () => state.ui.transient.timeStep,
    set: (v) => { state.ui.transient.timeStep = v; },
    fallback: () => transientCase()?.options.timeStep ?? 0.001,
  },
  input: {
    rule: { values: ["wheels", "bump", "iso"] },
    get: () => (composed() ? state.ui.transient.source : undefined),
    set: (v) => { state.ui.transient.source = v; },
    fallback: "wheels",
  },
  bump: {
    rule: BUMP_RULE,
    get: () => (composed("bump") && state.ui.transient.bump ? bumpToList(state.ui.transient.bump) : undefined),
    set: (v) => { state.ui.transient.bump = bumpFromList(v); },
    fallback: bumpToList(defaultBump()),
  },
  iso: {
    rule: ISO_RULE,
    get: () => (composed("iso") && state.ui.transient.iso ? isoToList(state.ui.transient.iso) : undefined),
    set: (v) => { state.ui.transient.iso = isoFromList(v); },
    fallback: isoToList(defaultIso()),
  },
  ...Object.fromEntries(WHEELS.map((wheel) => [wheel, {
    rule: SIGNAL_RULE,
    get: () => (composed("wheels") && state.ui.transient.signals ? signalToList(state.ui.transient.signals[wheel]) : undefined),
    set: (v) => {
      state.ui.transient.signals ??= defaultSignals();
      state.ui.transient.signals[wheel] = signalFromList(v);
    },
    fallback: signalToList(defaultSignals()[wheel]),
  }])),
};

/** The transient case shown, if it is one of the presets. */
function transientCase() {
  return (state.transientPresets || []).find((p) => p.id === state.ui.transient.caseId);
}

/** Whether the transient shows a composed input (of the given source, if one is named). */
function composed(source) {
  const ui = state.ui.transient;
  return ui.caseId === "custom" && (source === undefined || (ui.source ?? "wheels") === source);
}

function hashSchema() {
  const view = {};
  for (const [key, entry] of Object.entries(VIEW_KEYS)) view[key] = entry.rule;
  return { parameters: state.info.parameters.map((p) => p.name), presets: state.presets.map((p) => p.id), view };
}

function currentHash() {
  const view = {};
  const viewDefaults = {};
  for (const [key, entry] of Object.entries(VIEW_KEYS)) {
    const value = entry.get();
    if (value === undefined || value === null) continue;
    view[key] = value;
    viewDefaults[key] = typeof entry.fallback === "function" ? entry.fallback() : entry.fallback;
  }
  return buildHash({
    preset: state.presetId,
    defaultPreset: state.presets[0]?.id,
    params: state.params,
    base: state.base,
    view,
    viewDefaults,
  });
}

function scheduleHashWrite() {
  clearTimeout(hashTimer);
  hashTimer = setTimeout(() => {
    const text = currentHash();
    lastWrittenHash = text;
    const url = `${location.pathname}${location.search}${text ? `#${text}` : ""}`;
    if (`#${text}` !== location.hash && !(text === "" && location.hash === "")) history.replaceState(null, "", url);
    updateEmbedLink();
  }, 250);
}

/** Apply a hash: preset first, then each parameter, each validated by the solver on its own. */
function applyHash(hash) {
  const parsed = parseHash(hash, hashSchema());
  const problems = [...parsed.problems];
  const preset = state.presets.find((p) => p.id === (parsed.preset ?? state.presets[0]?.id)) ?? state.presets[0];
  state.presetId = preset.id;
  state.base = { ...preset.params };
  let params = { ...preset.params };
  for (const [name, value] of Object.entries(parsed.params)) {
    const trial = { ...params, [name]: value };
    try {
      fc.systemMatrices(trial);
      params = trial;
    } catch (error) {
      problems.push(`${name} = ${value} from the link was not applied: ${error?.message || error}`);
    }
  }
  for (const [key, value] of Object.entries(parsed.view)) VIEW_KEYS[key].set(value);
  state.params = params;
  state.paramErrors = {};
  pendingEdits = {};
  markAllStale();
  showBanner(problems);
}

// ---------------------------------------------------------------- banner, header controls

function showBanner(messages) {
  const banner = document.getElementById("banner");
  if (!banner) return;
  clear(banner);
  if (!messages || !messages.length) {
    banner.hidden = true;
    return;
  }
  const close = el("button", { type: "button", class: "banner-close", "aria-label": "Dismiss this message", onclick: () => { banner.hidden = true; } }, "✕");
  banner.append(close, el("strong", {}, "Some of the link could not be used."), el("ul", {}, messages.map((m) => el("li", {}, m))));
  banner.hidden = false;
}

function setupHeader() {
  const pause = document.getElementById("pause-toggle");
  const reduceMotion = typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
  const applyPause = (paused) => {
    state.ui.paused = paused;
    if (!pause) return;
    pause.setAttribute("aria-pressed", String(paused));
    pause.querySelector(".icon").textContent = paused ? "▶" : "❚❚";
    pause.querySelector(".label").textContent = paused ? "Resume animations" : "Pause animations";
  };
  applyPause(reduceMotion);
  pause?.addEventListener("click", () => {
    applyPause(!state.ui.paused);
    document.dispatchEvent(new CustomEvent("fullcar:pause", { detail: { paused: state.ui.paused } }));
    app.redraw();
  });

  const theme = document.getElementById("theme-toggle");
  const showTheme = () => {
    state.ui.theme = storedTheme();
    if (theme) theme.querySelector(".label").textContent = `Theme: ${state.ui.theme === "auto" ? `auto (${effectiveTheme()})` : state.ui.theme}`;
  };
  showTheme();
  theme?.addEventListener("click", () => {
    const order = ["auto", "light", "dark"];
    setTheme(order[(order.indexOf(storedTheme()) + 1) % order.length]);
    showTheme();
    app.redraw();
  });
  document.addEventListener("themechange", showTheme);

  const copy = document.getElementById("copy-link");
  copy?.addEventListener("click", async () => {
    const text = currentHash();
    const url = `${location.origin === "null" ? location.href.split("#")[0] : location.origin + location.pathname + location.search}${text ? `#${text}` : ""}`;
    const label = copy.querySelector(".label");
    try {
      await navigator.clipboard.writeText(url);
      label.textContent = "Link copied";
    } catch {
      label.textContent = "Copy from the address bar";
    }
    setTimeout(() => { label.textContent = "Copy link"; }, 1800);
  });
}

/** A small "Embed" button in each panel's header that copies an iframe snippet for that panel. */
function addEmbedButtons() {
  for (const section of document.querySelectorAll("section.panel[data-panel]")) {
    const name = section.dataset.panel;
    const header = section.querySelector(".panel-header");
    if (!header || !FIGURES[name]) continue;
    const button = el("button", { type: "button", class: "embed-button", title: `Copy an <iframe> that shows only this panel, with this car` }, "Embed");
    button.addEventListener("click", async () => {
      const hash = currentHash();
      const base = location.origin === "null" ? location.href.split(/[?#]/)[0] : location.origin + location.pathname;
      const snippet = `<iframe src="${base}?panel=${name}${hash ? `#${hash}` : ""}" title="${section.querySelector("h2")?.textContent ?? name}" width="100%" height="640" style="border:0" loading="lazy"></iframe>`;
      try {
        await navigator.clipboard.writeText(snippet);
        button.textContent = "Snippet copied";
      } catch {
        button.textContent = "Copy failed";
      }
      setTimeout(() => { button.textContent = "Embed"; }, 1800);
    });
    header.prepend(button);
  }
}

function updateEmbedLink() {
  const link = document.querySelector(".embed-link a");
  if (!link) return;
  const text = currentHash();
  link.setAttribute("href", `${location.pathname}${text ? `#${text}` : ""}`);
}

// ---------------------------------------------------------------- figures

/** A figure's module, imported once (the first panels' imports start while the solver compiles). */
const figureModules = {};
function loadFigure(name) {
  if (!figureModules[name]) {
    figureModules[name] = FIGURES[name].load();
    figureModules[name].catch(() => {}); // reported where it is awaited, in mountFigure
  }
  return figureModules[name];
}

async function mountFigure(name, section) {
  const host = section.querySelector(".figure-host");
  const status = el("p", { class: "figure-error", role: "status" });
  const loading = el("p", { class: "figure-loading" }, "Loading figure…");
  host.append(loading);
  host.after(status);
  let module;
  try {
    [module] = await Promise.all([loadFigure(name), FIGURES[name].text ? loadText() : null]);
  } catch (error) {
    loading.remove();
    host.append(el("p", { class: "figure-unavailable" }, `This figure is unavailable (${name}: ${error?.message || "could not be loaded"}).`));
    return;
  }
  for (const [result, fn] of Object.entries(module.computations || {})) {
    app.registerComputation(result, fn, { deferred: Boolean(fn.deferred) });
  }
  // A figure may read its results as it mounts: compute the missing ones first.
  for (const need of module.needs || FIGURES[name].needs) {
    if (state.results[need] === undefined && !COMPUTATIONS[need]?.deferred) compute(need);
  }
  loading.remove();
  try {
    const figure = module.mount(host, state);
    if (!figure || typeof figure.update !== "function") throw new Error("mount() returned no update()");
    mounted.set(name, { figure, section, host, status, needs: module.needs || FIGURES[name].needs });
    dirtyFigures.add(name);
  } catch (error) {
    clear(host);
    host.append(el("p", { class: "figure-unavailable" }, `This figure is unavailable (${name}: ${error?.message || error}).`));
    console.warn(`figure ${name} failed to mount:`, error);
  }
}

function observeVisibility() {
  const observer = new IntersectionObserver((entries) => {
    let becameVisible = false;
    for (const entry of entries) {
      const name = entry.target.dataset.panel;
      if (entry.isIntersecting) {
        if (!visible.has(name)) becameVisible = true;
        visible.add(name);
      } else {
        visible.delete(name);
      }
    }
    if (becameVisible) schedule();
  }, { rootMargin: "150px 0px 150px 0px" });
  for (const section of document.querySelectorAll("section.panel[data-panel]")) observer.observe(section);
}

// ---------------------------------------------------------------- start

/**
 * Instantiate a wasm module through its wasm-bindgen glue. The single-file build carries each
 * module as base64 text in a <script> element (a .wasm cannot be fetched from file://); the
 * served page lets the glue fetch it.
 */
async function instantiate(initModule, embeddedId) {
  const embedded = document.getElementById(embeddedId);
  if (embedded) {
    const binary = atob(embedded.textContent.trim());
    const bytes = new Uint8Array(binary.length);
    for (let i = 0; i < binary.length; i += 1) bytes[i] = binary.charCodeAt(i);
    await initModule({ module_or_path: bytes });
  } else {
    await initModule();
  }
}

/** The text module, loaded once, when the first panel that typesets equations mounts. */
let textLoading = null;
function loadText() {
  textLoading ??= import("./pkg/fullcar_text.js").then(async (module) => {
    await instantiate(module.default, "fullcar-text-wasm");
    state.text = module;
    state.results.symbolic = module.symbolicMatrices();
    staleResults.add("derivation");
    for (const [name, entry] of Object.entries(FIGURES)) if (entry.text && mounted.has(name)) dirtyFigures.add(name);
    schedule();
    return module;
  });
  return textLoading;
}

async function start() {
  initTheme();
  setupHeader();
  const query = new URLSearchParams(location.search);
  for (const name of query.has("panel") ? [query.get("panel")] : FIRST_PANELS) if (Object.hasOwn(FIGURES, name)) loadFigure(name);
  try {
    await instantiate(init, "fullcar-wasm");
  } catch (error) {
    showBanner([`The solver (WebAssembly) could not be loaded: ${error?.message || error}`]);
    return;
  }
  performance.mark("fullcar-solver-loaded");
  window.fullcarState = state; // for the browser tests and for curious readers in the console
  state.info = fc.modelInfo();
  state.defaults = fc.defaultParameters();
  let presets = [];
  if (typeof fc.presets === "function") {
    try {
      presets = fc.presets();
    } catch (error) {
      console.warn("presets():", error);
    }
  }
  if (!presets.length) {
    presets = [{ id: "paper", name: "The paper's car", description: "The car of Bala Raju and Venkatachalam, with assumed damping.", source: "the paper, section 3", params: state.defaults }];
  }
  state.presets = presets;
  if (typeof fc.transientPresets === "function") {
    try {
      state.transientPresets = fc.transientPresets();
      VIEW_KEYS.case.rule.values = [...state.transientPresets.map((p) => p.id), "custom"];
      VIEW_KEYS.case.fallback = state.transientPresets[0]?.id ?? null;
    } catch (error) {
      console.warn("transientPresets():", error);
    }
  }

  const panel = query.get("panel");
  if (panel !== null) {
    if (Object.hasOwn(FIGURES, panel)) {
      state.ui.panel = panel;
      state.ui.embed = true;
      document.body.classList.add("embed");
      const section = document.querySelector(`section.panel[data-panel="${panel}"]`);
      section?.classList.add("embedded-panel");
      document.querySelector(".embed-link")?.removeAttribute("hidden");
    }
  }

  applyHash(location.hash);
  if (panel !== null && !state.ui.embed) {
    showBanner([`“${panel.length > 40 ? `${panel.slice(0, 37)}…` : panel}” is not a panel; choose one of ${Object.keys(FIGURES).join(", ")}. Showing the whole page.`]);
  }
  addEventListener("hashchange", () => {
    if (location.hash.replace(/^#/, "") === lastWrittenHash) return;
    applyHash(location.hash);
    schedule();
  });

  const sections = [...document.querySelectorAll("section.panel[data-panel]")].filter((s) => FIGURES[s.dataset.panel]);
  const wanted = state.ui.embed ? sections.filter((s) => s.dataset.panel === state.ui.panel) : sections;
  // Figures may read the core results as they mount, so compute those first (a few ms in all).
  // The parameters and the frequencies go up first, so the page shows its numbers at once; the
  // other figures (KaTeX, plots, the 3-D view) load behind them.
  for (const name of ["matrices", "modes", "damped"]) compute(name);
  observeVisibility();
  if (!state.ui.embed) addEmbedButtons();
  const first = wanted.filter((section) => FIRST_PANELS.includes(section.dataset.panel));
  await Promise.all(first.map((section) => mountFigure(section.dataset.panel, section)));
  performance.mark("fullcar-first-mounted");
  // Draw them now rather than on the next animation frame. The visibility observer reports only
  // after that frame, so they are taken as visible here: they open the page, unless its address
  // names a panel further down (asking for their geometry would force a layout just before the
  // frame changes it again). The observer corrects this when it reports.
  const fragment = location.hash.slice(1); // panel ids are plain words; anything else is state
  const scrolledAway = /^[\w-]+$/.test(fragment) && document.getElementById(fragment);
  if (!scrolledAway) for (const section of first) visible.add(section.dataset.panel);
  frame();
  // The rest mount when they come near the viewport, and otherwise one by one when the page is
  // idle: the first view does not wait for (or download) KaTeX, uPlot and the 3-D view.
  const pending = new Set(wanted.filter((section) => !first.includes(section)));
  const mountNow = (section) => {
    if (!pending.delete(section)) return Promise.resolve();
    return mountFigure(section.dataset.panel, section).then(schedule);
  };
  if (state.ui.embed) await Promise.all([...pending].map(mountNow));
  if (pending.size) {
    const lazy = new IntersectionObserver((entries) => {
      for (const entry of entries) {
        if (entry.isIntersecting) {
          lazy.unobserve(entry.target);
          mountNow(entry.target);
        }
      }
    });
    for (const section of pending) lazy.observe(section);
    const idle = (callback) => (window.requestIdleCallback ? requestIdleCallback(callback, { timeout: 3000 }) : setTimeout(callback, 300));
    const mountNextWhenIdle = () => {
      const next = pending.values().next().value;
      if (next) mountNow(next).then(() => idle(mountNextWhenIdle));
    };
    setTimeout(() => idle(mountNextWhenIdle), 1000);
  }
  updateEmbedLink();
  schedule();
  document.documentElement.dataset.ready = "true";
  window.fullcarTimings = { compute: durations, redraw: redrawTimes };
}

start();
