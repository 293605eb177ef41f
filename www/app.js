// The page's controller. It loads the small first-view wasm module, learns the model from it
// (lib/model.js), mounts the figures (each in its own module, imported dynamically so one missing or
// failing figure cannot break the page) through the scheduler (lib/scheduler.js, which builds one
// Car per change and hands every figure its results), loads the solver module once the first
// frequencies are painted (or sooner, when a figure needs a response), and keeps the car and each
// figure's view in the link.
import init, * as fc from "./pkg/fullcar_first.js";
import { initTheme, setTheme, storedTheme, effectiveTheme } from "./lib/theme.js";
import { parseHash, buildHash, parseViewSetting, unknownKeyProblem, invalidViewProblem } from "./lib/hash.js";
import { el, clear, RESIZE_SNIPPET } from "./lib/dom.js";
import { createModel } from "./lib/model.js";
import { createScheduler } from "./lib/scheduler.js";
import { FIGURES } from "./figures/index.js";
// lib/exercise.js, lib/export.js and lib/scorm.js are imported when they are needed, not in the first view.
import { parameterRefused, solverRefusal } from "./lib/messages.js";
import { watchScrollRegions } from "./lib/scrolling.js";

/** The panels drawn before any other: the car's parameters and its natural frequencies. */
const FIRST_PANELS = ["parameters", "frequencies"];
/** A panel this close to the viewport (px) counts as shown. */
const NEAR_PX = 150;
/** Figures the page mounts besides those of FIGURES: the exercise panel, only for an exercise link. */
const LOADERS = { ...FIGURES, exercise: () => import("./figures/exercise.js") };

const state = {
  model: null,
  presetId: null,
  base: null,
  paramErrors: {},
  embed: false,
  panel: null,
  exercise: null, // the exercise of an ?exercise= link (lib/exercise.js), or null
  exerciseCar: null, // the car the exercise panel set (the student's own), kept for applyHash
  views: {}, // figure name → its view object (persisted through its viewKeys)
  linkPairs: new Map(), // link keys no loaded figure has claimed yet: key → raw value
  place: null, // the id of the place on the page the reader last jumped to (a section link), kept in the address
};

/** The query's keys that are the car's (the preset and the parameters): read as if they were in the hash. */
const carQueryKeys = () => new Set(["preset", ...state.model.parameters.map((p) => p.name)]);

/** The page's query without the car's keys, which the hash carries once the page has read them. */
function pageQuery() {
  const query = new URLSearchParams(location.search);
  if (state.model) for (const key of carQueryKeys()) query.delete(key);
  const text = query.toString().replace(/=(?=&|$)/g, ""); // "?panel=frf&print", as it was typed
  return text ? `?${text}` : "";
}

/** The whole address of this state: the page, its query, and the hash with the place first. */
function addressOf(text) {
  return `${location.pathname}${pageQuery()}${text ? `#${text}` : ""}`;
}

/** The hash that keeps the place the reader jumped to before the car and the view ("transient&k2=60000"). */
function addressHash() {
  const text = currentHash();
  if (!state.place) return text;
  return text ? `${encodeURIComponent(state.place)}&${text}` : encodeURIComponent(state.place);
}

let scheduler = null;
const visible = new Set();
const sections = new Map(); // figure name → its <section>
const figureModules = {}; // figure name → promise of its module
let pendingEdits = {};
let hashTimer = null;
let lastWrittenHash = null;

const viewOf = (name) => (state.views[name] ??= {});
const isShown = (name) => (state.embed ? name === state.panel : name === "parameters" || visible.has(name));

// ---------------------------------------------------------------- the car and its edits

/** What ctx.car() answers: the parameters in effect, the preset and the refused edits. */
function carInfo() {
  const params = scheduler.params();
  return {
    params,
    base: state.base,
    presetId: state.presetId,
    presets: state.model.presets,
    modified: Object.keys(params).some((name) => params[name] !== state.base[name]),
    errors: state.paramErrors,
    locked: lockedParameters(),
  };
}

/** The parameters an exercise locks (all of them for `lock: true`). */
function lockedParameters() {
  const lock = state.exercise?.lock;
  if (lock === true) return state.model.parameters.map((p) => p.name);
  return Array.isArray(lock) ? lock : [];
}

/** Validate pending parameter edits (one Car); commit the valid ones, report the refused ones at their fields. */
function applyPendingEdits() {
  const edits = pendingEdits;
  pendingEdits = {};
  for (const name of lockedParameters()) delete edits[name]; // an exercise's locked values stay
  const names = Object.keys(edits);
  if (!names.length) return;
  const params = scheduler.params();
  const { car, params: next, rejected } = scheduler.tryCar({ ...params, ...edits }, names, params);
  for (const name of names) {
    if (!(name in rejected)) delete state.paramErrors[name];
    else {
      const parameter = state.model.parameters.find((p) => p.name === name) ?? { name, unit: "", description: name };
      state.paramErrors[name] = parameterRefused(parameter, rejected[name], params[name]);
    }
  }
  if (car && Object.keys(next).some((name) => next[name] !== params[name])) {
    scheduler.useCar(car, next);
    scheduleHashWrite();
  } else {
    car?.free();
  }
  scheduler.redraw("parameters");
}

/** The parameters figure's controls beside setParams (see the figure contract). */
const parameterControls = {
  selectPreset(id) {
    if (state.exercise?.lock === true) return;
    const preset = state.model.presets.find((p) => p.id === id);
    if (!preset) return;
    state.presetId = id;
    state.base = { ...preset.params };
    state.paramErrors = {};
    pendingEdits = {};
    scheduler.setCar(state.base);
    scheduleHashWrite();
  },
  setParamError(name, message) {
    delete pendingEdits[name];
    if (message) state.paramErrors[name] = message;
    else delete state.paramErrors[name];
    scheduler.redraw("parameters");
  },
};

function setParams(edits) {
  Object.assign(pendingEdits, edits);
  scheduler.schedule();
}

// ---------------------------------------------------------------- the link

/** A figure module's link keys ({ key: { rule, get, set, fallback } }). */
function viewKeysOf(module) {
  const keys = module.viewKeys;
  return (typeof keys === "function" ? keys(state.model) : keys) ?? {};
}

/** The link keys of the figures whose modules have loaded, by figure name. */
const loadedKeys = new Map();

/** Apply the link's pairs that a just-loaded figure owns to its view; report the ones its rules refuse. */
function claimLinkPairs(name, keys) {
  const problems = [];
  for (const [key, entry] of Object.entries(keys)) {
    if (!state.linkPairs.has(key)) continue;
    const raw = state.linkPairs.get(key);
    state.linkPairs.delete(key);
    const value = parseViewSetting(raw, entry.rule);
    if (value === undefined) problems.push(invalidViewProblem(key, raw));
    else entry.set(viewOf(name), value);
  }
  if (problems.length) showBanner(problems, { append: true });
}

function currentHash() {
  const view = {};
  const viewDefaults = {};
  for (const [name, keys] of loadedKeys) {
    for (const [key, entry] of Object.entries(keys)) {
      const value = entry.get(viewOf(name));
      if (value === undefined || value === null) continue;
      view[key] = value;
      viewDefaults[key] = typeof entry.fallback === "function" ? entry.fallback(viewOf(name)) : entry.fallback;
    }
  }
  for (const [key, raw] of state.linkPairs) view[key] = raw; // kept for a figure not loaded yet
  return buildHash({ preset: state.presetId, defaultPreset: state.model.presets[0]?.id, params: scheduler.params() ?? {}, base: state.base, view, viewDefaults }); // no car: one the solver refused
}

/** Put the state in the address now (replacing the entry, so that Back leaves the page as before). */
function writeAddress() {
  const text = addressHash();
  lastWrittenHash = text;
  const url = addressOf(text);
  if (url !== `${location.pathname}${location.search}${location.hash}`) history.replaceState(null, "", url);
}

function scheduleHashWrite() {
  clearTimeout(hashTimer);
  hashTimer = setTimeout(() => {
    writeAddress();
    updateEmbedLink();
  }, 250);
}

/**
 * Apply a link: preset first, then each parameter, each validated by the solver on its own; view keys
 * go to their figures. `query` holds the query's car keys (preset, parameters), read before the hash's,
 * so that the hash wins where both set one; a query preset the hash overrides is reported.
 */
function applyHash(hash, query = new URLSearchParams()) {
  const parameters = state.model.parameters.map((p) => p.name);
  const carKeys = carQueryKeys();
  const fromQuery = [...query].filter(([key]) => carKeys.has(key));
  const queryText = fromQuery.map(([key, value]) => `${encodeURIComponent(key)}=${encodeURIComponent(value)}`).join("&");
  const hashText = String(hash || "").replace(/^#/, "");
  const parsed = parseHash([queryText, hashText].filter(Boolean).join("&"), { parameters, presets: state.model.presets.map((p) => p.id), view: {}, keepUnknown: true });
  const problems = [...parsed.problems];
  const queryPreset = fromQuery.findLast(([key]) => key === "preset")?.[1];
  const hashPreset = parseHash(hashText, { parameters, presets: state.model.presets.map((p) => p.id), view: {}, keepUnknown: true }).preset;
  if (queryPreset !== undefined && hashPreset && queryPreset !== hashPreset) {
    problems.push(`The address names two presets: “${queryPreset.length > 40 ? `${queryPreset.slice(0, 37)}…` : queryPreset}” before the # and “${hashPreset}” after it; the one after the # is used.`);
  }
  // The place: the first bare key that names an element of the page ("#transient&k2=60000").
  state.place = parsed.unknown.find(([key, value]) => value === "" && /^[\w-]+$/.test(key) && document.getElementById(key))?.[0] ?? null;
  const preset = state.model.presets.find((p) => p.id === parsed.preset) ?? state.model.presets[0];
  state.presetId = preset.id;
  state.base = { ...preset.params };
  let params = { ...preset.params };
  for (const [name, value] of Object.entries(parsed.params)) {
    const trial = { ...params, [name]: value };
    try {
      params = fc.validateParameters(trial);
    } catch (error) {
      const parameter = state.model.parameters.find((p) => p.name === name);
      problems.push(parameter && error?.field ? parameterRefused(parameter, error, params[name], { fromLink: true }) : `${name} = ${value} from the link was not applied: ${error?.message || error}`);
    }
  }
  // A bare panel id ("#ride", from the section links) is a place on the page, not a setting.
  state.linkPairs = new Map(parsed.unknown.filter(([key, value]) => !(value === "" && (sections.has(key) || key === state.place))));
  for (const [name, keys] of loadedKeys) claimLinkPairs(name, keys);
  state.paramErrors = {};
  pendingEdits = {};
  if (state.exercise) {
    // An exercise's car is the exercise's: the link's parameters do not change it.
    if (Object.keys(parsed.params).length) problems.push("This is an exercise: its car comes from the exercise, so the link's parameters were not applied.");
    state.presetId = (state.model.presets.find((p) => p.id === state.exercise.preset) ?? state.model.presets[0]).id;
    // The car the exercise panel set (a student's own, drawn from the id), else the exercise's fixed car.
    state.base = { ...(state.exerciseCar ?? { ...exercisePreset(), ...state.exercise.params }) };
    params = { ...state.base };
  }
  scheduler.setCar(params);
  scheduler.redraw();
  showBanner(problems);
}

/** Once every figure's module has loaded, the link's keys that none of them owns are reported. */
async function reportUnclaimedLinkKeys() {
  await Promise.allSettled(Object.keys(FIGURES).map(loadFigure));
  if (!state.linkPairs.size) return;
  const owned = new Set([...loadedKeys.values()].flatMap((keys) => Object.keys(keys)));
  const parameters = state.model.parameters.map((p) => p.name);
  const problems = [...state.linkPairs.keys()].filter((key) => !owned.has(key)).map((key) => unknownKeyProblem(key, parameters));
  for (const key of state.linkPairs.keys()) if (!owned.has(key)) state.linkPairs.delete(key);
  if (problems.length) showBanner(problems, { append: true });
}

// ---------------------------------------------------------------- banner, header controls

let bannerLines = [];
function showBanner(messages, { append = false } = {}) {
  const banner = document.getElementById("banner");
  if (!banner) return;
  bannerLines = append && !banner.hidden ? [...bannerLines, ...messages] : [...(messages || [])];
  clear(banner);
  if (!bannerLines.length) {
    banner.hidden = true;
    return;
  }
  const close = el("button", { type: "button", class: "banner-close", "aria-label": "Dismiss this message", onclick: () => { banner.hidden = true; } }, "✕");
  banner.append(close, el("strong", {}, "Some of the link could not be used."), el("ul", {}, bannerLines.map((m) => el("li", {}, m))));
  banner.hidden = false;
}

function setupPause() {
  const pause = document.getElementById("pause-toggle");
  const reduceMotion = typeof matchMedia === "function" && matchMedia("(prefers-reduced-motion: reduce)").matches;
  const applyPause = (paused) => {
    scheduler.setPaused(paused);
    if (!pause) return;
    pause.setAttribute("aria-pressed", String(paused));
    pause.querySelector(".icon").textContent = paused ? "▶" : "❚❚";
    pause.querySelector(".label").textContent = paused ? "Resume animations" : "Pause animations";
  };
  applyPause(reduceMotion);
  pause?.addEventListener("click", () => applyPause(!scheduler.paused()));
}

function setupTheme() {
  const theme = document.getElementById("theme-toggle");
  const showTheme = () => {
    const chosen = storedTheme();
    if (theme) theme.querySelector(".label").textContent = `Theme: ${chosen === "auto" ? `auto (${effectiveTheme()})` : chosen}`;
  };
  showTheme();
  theme?.addEventListener("click", () => {
    const order = ["auto", "light", "dark"];
    setTheme(order[(order.indexOf(storedTheme()) + 1) % order.length]);
    showTheme();
    scheduler?.redraw();
  });
  document.addEventListener("themechange", showTheme);
}

/** A button that copies `text()` and says so for a moment. */
function copyOnClick(button, label, text, done) {
  button.addEventListener("click", async () => {
    try {
      await navigator.clipboard.writeText(text());
      label.textContent = done;
    } catch {
      label.textContent = "Copy failed";
    }
    setTimeout(() => { label.textContent = button.dataset.label; }, 1800);
  });
}

function pageAddress() {
  return location.origin === "null" ? location.href.split(/[?#]/)[0] : location.origin + location.pathname;
}

function setupCopyLink() {
  const copy = document.getElementById("copy-link");
  if (!copy) return;
  copy.dataset.label = "Copy link";
  copyOnClick(copy, copy.querySelector(".label"), () => {
    const text = addressHash();
    return `${pageAddress()}${pageQuery()}${text ? `#${text}` : ""}`;
  }, "Link copied");
}


/** A small "Embed" button in each panel's header that copies an iframe snippet for that panel. */
function addEmbedButtons() {
  for (const [name, section] of sections) {
    const header = section.querySelector(".panel-header");
    if (!header) continue;
    const button = el("button", { type: "button", class: "embed-button", title: "Copy an <iframe> that shows only this panel, with this car", dataset: { label: "Embed" } }, "Embed");
    copyOnClick(button, button, () => {
      const hash = currentHash();
      // The frame starts as tall as the panel is here (its figure, not only its controls); the
      // posted height then fits it to the embedding page's width.
      const height = Math.max(320, Math.ceil(section.getBoundingClientRect().height));
      return `<iframe src="${pageAddress()}?panel=${name}${hash ? `#${hash}` : ""}" title="${section.querySelector("h2")?.textContent ?? name}" width="100%" height="${height}" style="border:0" loading="lazy"></iframe>\n${RESIZE_SNIPPET}`;
    }, "Snippet copied");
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

/**
 * A figure's module, imported once; its link keys are claimed as soon as it has loaded. Beyond the
 * first panels, a figure is ready once the solver module is too: it computes responses, and its
 * link keys may name the solver's transient cases.
 */
function loadFigure(name) {
  if (!figureModules[name]) {
    const loaded = FIRST_PANELS.includes(name) ? LOADERS[name]() : Promise.all([LOADERS[name](), loadSolver()]).then(([module]) => module);
    figureModules[name] = loaded.then((module) => {
      if (state.model && !loadedKeys.has(name)) {
        const keys = viewKeysOf(module);
        loadedKeys.set(name, keys);
        claimLinkPairs(name, keys);
      }
      return module;
    });
    figureModules[name].catch(() => {}); // reported where it is awaited, in mountFigure
  }
  return figureModules[name];
}

function unavailable(host, name, error) {
  clear(host);
  host.append(el("p", { class: "figure-unavailable" }, `This figure is unavailable (${name}: ${error?.message || error || "could not be loaded"}).`));
}

async function mountFigure(name) {
  const section = sections.get(name);
  const host = section.querySelector(".figure-host");
  const status = el("p", { class: "figure-error", role: "status" });
  host.append(el("p", { class: "figure-loading" }, "Loading figure…"));
  host.after(status);
  try {
    const module = await loadFigure(name);
    if (scheduler.needsText(module)) await loadText();
    clear(host);
    const extra = name === "parameters" ? parameterControls : name === "exercise" ? exerciseControls : {};
    scheduler.add(name, module, host, { view: viewOf(name), status, extra });
  } catch (error) {
    unavailable(host, name, error);
    console.warn(`figure ${name} failed to mount:`, error);
  }
}

/** Whether a section is on screen or within NEAR_PX of it (asks for its geometry). */
function nearViewport(section) {
  const rect = section.getBoundingClientRect();
  return rect.bottom > -NEAR_PX && rect.top < innerHeight + NEAR_PX && rect.height > 0;
}

/**
 * Which panels are shown. The observer reports after the frame that moved them; the scheduler asks
 * nearViewport() of a stale panel the observer has not reported, so it is drawn before it is painted.
 */
let visibilityObserver = null;
function observeVisibility() {
  const observer = visibilityObserver = new IntersectionObserver((entries) => {
    for (const entry of entries) {
      const name = entry.target.dataset.panel;
      if (entry.isIntersecting) visible.add(name);
      else visible.delete(name);
    }
    scheduler.schedule();
  }, { rootMargin: `${NEAR_PX}px 0px ${NEAR_PX}px 0px` });
  for (const section of sections.values()) observer.observe(section);
}

/** The rest mount when they come near the viewport, and otherwise one by one when the page is idle. */
function mountTheRest(pending) {
  const mountNow = (section) => (pending.delete(section) ? mountFigure(section.dataset.panel) : Promise.resolve());
  if (state.embed) return Promise.all([...pending].map(mountNow));
  const lazy = new IntersectionObserver((entries) => {
    for (const entry of entries) {
      if (!entry.isIntersecting) continue;
      lazy.unobserve(entry.target);
      mountNow(entry.target);
    }
  });
  for (const section of pending) lazy.observe(section);
  const idle = (callback) => (window.requestIdleCallback ? requestIdleCallback(callback, { timeout: 3000 }) : setTimeout(callback, 300));
  const mountNextWhenIdle = () => {
    const next = pending.values().next().value;
    if (next) mountNow(next).then(() => idle(mountNextWhenIdle));
    else reportUnclaimedLinkKeys();
  };
  setTimeout(() => idle(mountNextWhenIdle), 1000);
  return Promise.resolve();
}

// ---------------------------------------------------------------- exercises

/** The parameters of the exercise's preset (the paper's car unless it names another). */
function exercisePreset(exercise = state.exercise) {
  const preset = state.model.presets.find((p) => p.id === exercise?.preset) ?? state.model.presets[0];
  return { ...preset.params };
}

/** What the exercise panel gets beside the figure contract's ctx. */
const exerciseControls = {
  get exercise() {
    return state.exercise;
  },
  exercisePreset,
  /** Answers are computed on request with a Car of their own (lib/scheduler.js solveWith). */
  solveWith: (params, fn) => scheduler.solveWith(params, fn),
  loadText: () => loadText(),
  /** The student's car becomes the base: the figures show it and Reset returns to it. */
  setExerciseCar(params) {
    state.exerciseCar = { ...params };
    state.base = { ...params };
    state.paramErrors = {};
    pendingEdits = {};
    const error = scheduler.setCar(params);
    // In the page's words from the refusal's fields (messages.js), not the solver's raw message.
    if (error) showBanner([`The exercise's car was refused by the solver. ${error?.field ? solverRefusal(error) : String(error?.message ?? error)}`]);
  },
  revealPanel,
};

/**
 * `?exercise=` shows the exercise and only the panels it names; the others are hidden and never
 * mounted, so what they would show (a frequency, a matrix) is not on the page. A damaged or
 * unreadable link shows the whole page; the returned message says why.
 */
async function readExerciseQuery(query) {
  if (!query.has("exercise")) return;
  const { decodeExercise, exerciseCarProblem } = await import("./lib/exercise.js");
  const matrices = state.model.matrixColumns();
  const decoded = decodeExercise(query.get("exercise"), {
    parameters: state.model.parameters.map((p) => p.name), panels: Object.keys(FIGURES), dofs: state.model.dofNames, matrices,
    wheels: state.model.wheelNames, roads: state.model.roads,
  });
  const carProblem = decoded.error ? null : exerciseCarProblem(decoded.spec, exercisePreset(decoded.spec), (params) => fc.validateParameters(params));
  if (decoded.error || carProblem) {
    document.body.classList.remove("exercise-mode");
    return `${decoded.error ?? carProblem} Showing the whole page.`;
  }
  state.exercise = decoded.spec;
  const main = document.getElementById("main");
  const section = el("section", { id: "exercise", class: "panel exercise-shown", dataset: { panel: "exercise" }, "aria-labelledby": "exercise-heading" },
    el("header", { class: "panel-header" }, el("h2", { id: "exercise-heading" }, "Exercise"),
      el("p", { class: "lede" }, "Answer each question and check it: the page computes the answer for your car when you check, and says what went wrong.")),
    el("div", { class: "figure-host", dataset: { figure: "exercise" } }));
  main.prepend(section);
  for (const [name, panel] of sections) {
    if (state.exercise.panels.includes(name)) panel.classList.add("exercise-shown");
    else sections.delete(name);
  }
  sections.set("exercise", section);
  if (!state.exercise.panels.includes("parameters")) document.body.classList.add("exercise-no-sidebar");
  document.title = `${state.exercise.title} — full-car exercise`;
  postHeightToParent("exercise");
}

/** A hint opens a panel the exercise hides (and, in the derivation, scrolls to its step). */
async function revealPanel(name, step) {
  let section = sections.get(name);
  if (!section) {
    section = document.querySelector(`section.panel[data-panel="${name}"]`);
    if (!section || !LOADERS[name]) return;
    section.classList.add("exercise-shown");
    if (name === "parameters") document.body.classList.remove("exercise-no-sidebar");
    sections.set(name, section);
    visibilityObserver?.observe(section);
    visible.add(name);
    await mountFigure(name);
  }
  const deadline = performance.now() + 8000;
  const target = () => (step ? section.querySelector(`[data-step="${step}"]`) : null) ?? section;
  while (step && !section.querySelector(`[data-step="${step}"]`) && performance.now() < deadline) await new Promise((resolve) => setTimeout(resolve, 50));
  const where = target();
  where.scrollIntoView({ block: "start" });
  setTimeout(() => where.scrollIntoView({ block: "start" }), 400); // again, once the equations above it are typeset
  if (where.tabIndex >= 0 || where.hasAttribute("tabindex")) where.focus({ preventScroll: true });
}

// ---------------------------------------------------------------- start

/**
 * Instantiate a wasm module through its wasm-bindgen glue. The single-file build carries each
 * module as base64 text in a <script> element (a .wasm cannot be fetched from file://); the
 * served page lets the glue fetch it.
 */
async function instantiate(initModule, embeddedId) {
  const embedded = document.getElementById(embeddedId);
  if (!embedded) return initModule();
  const binary = atob(embedded.textContent.trim());
  const bytes = new Uint8Array(binary.length);
  for (let i = 0; i < binary.length; i += 1) bytes[i] = binary.charCodeAt(i);
  return initModule({ module_or_path: bytes });
}

/** The text module, loaded once, when the first figure that needs it mounts. */
let textLoading = null;
function loadText() {
  textLoading ??= import("./pkg/fullcar_text.js").then(async (module) => {
    await instantiate(module.default, "fullcar-text-wasm");
    scheduler.setText(module);
    return module;
  });
  return textLoading;
}

/**
 * The solver module (every response), loaded once: after the first view is painted, or when a
 * figure asks for a result the first-view module does not compute, whichever comes first.
 */
let solverLoading = null;
function loadSolver() {
  solverLoading ??= import("./pkg/fullcar.js").then(async (module) => {
    await instantiate(module.default, "fullcar-wasm");
    state.model.transientPresets.push(...module.transientPresets());
    scheduler.setSolver(module);
    performance.mark("fullcar-solver-loaded");
    return module;
  }).catch((error) => {
    showBanner([`The solver (WebAssembly) could not be loaded, so only the frequencies and matrices can be shown: ${error?.message || error}`], { append: true });
  });
  return solverLoading;
}

/** `?panel=name` shows that panel alone (for an iframe); anything else is reported. */
function readPanelQuery(query) {
  const panel = query.get("panel");
  if (panel === null) return;
  if (!Object.hasOwn(FIGURES, panel)) {
    showBanner([`“${panel.length > 40 ? `${panel.slice(0, 37)}…` : panel}” is not a panel; choose one of ${Object.keys(FIGURES).join(", ")}. Showing the whole page.`], { append: true });
    return;
  }
  state.panel = panel;
  state.embed = true;
  document.body.classList.add("embed");
  sections.get(panel)?.classList.add("embedded-panel");
  document.querySelector(".embed-link")?.removeAttribute("hidden");
  postHeightToParent(panel);
  if (query.has("print")) startHandout(panel);
}

/**
 * `?panel=name&print`: a handout of that panel, laid out for one or two printed pages: its title,
 * the car's parameters as a table (the values in effect, from the link), the live link, and a
 * Print button that the print itself leaves out (style.css, @media print).
 */
function startHandout(panel) {
  document.body.classList.add("handout");
  const section = sections.get(panel);
  const params = scheduler.params();
  const info = carInfo();
  const preset = state.model.presets.find((p) => p.id === state.presetId);
  const rows = state.model.parameters.map((p) => el("tr", { class: params[p.name] !== info.base[p.name] ? "changed" : "" },
    el("th", { scope: "row" }, p.name), el("td", {}, String(params[p.name])), el("td", {}, p.unit), el("td", {}, p.description)));
  const print = el("button", { type: "button", class: "handout-print" }, "Print this handout");
  print.addEventListener("click", () => window.print());
  const text = currentHash();
  const header = el("section", { class: "handout-header", "aria-label": "Handout" },
    el("p", { class: "handout-car" }, `${preset?.name ?? "The car"}${info.modified ? ", changed where marked" : ""}. Live version: ${pageAddress()}?panel=${panel}${text ? `#${text}` : ""}`),
    el("table", { class: "data handout-parameters" }, el("caption", {}, "The car's parameters (SI units)"), el("tbody", {}, rows)),
    print);
  section?.after(header);
}

/**
 * In a frame, tell the embedding page how tall the panel is whenever that changes, so that its
 * iframe can fit it (the README's snippet listens). Only a height leaves the page.
 */
function postHeightToParent(panel) {
  if (window.parent === window) return;
  let last = 0;
  const post = () => {
    const style = getComputedStyle(document.body);
    const height = Math.ceil(document.body.getBoundingClientRect().height + parseFloat(style.marginTop) + parseFloat(style.marginBottom));
    if (height === last) return;
    last = height;
    window.parent.postMessage({ type: "fullcar:height", panel, height }, "*");
  };
  new ResizeObserver(post).observe(document.body);
}

/** The solver's answers the page is built on, and the scheduler that calls it. */
function learnModel() {
  // The transient cases come with the solver module (loadSolver), before any figure that reads them loads.
  state.model = createModel({ info: fc.modelInfo(), presets: fc.presets(), transientPresets: [], defaults: fc.defaultParameters() });
  scheduler = createScheduler({
    solver: fc, loadSolver, model: state.model, loadText, isShown, carInfo, setParams, beforeFrame: applyPendingEdits, panels: Object.keys(FIGURES),
    nearViewport: (name) => !state.embed && nearViewport(sections.get(name)),
  });
  scheduler.onViewChange(scheduleHashWrite);
  window.fullcarState = { // for the browser tests and for curious readers in the console
    model: state.model,
    views: state.views,
    ui: new Proxy(state.views, { get: (views, key) => (key === "paused" ? scheduler.paused() : views[key]) }),
    results: new Proxy({}, { get: (_, name) => scheduler.result(name) }),
    carVersion: () => scheduler.carVersion(),
    scheduler,
  };
}

async function start() {
  watchScrollRegions(document.body); // tables and equations that come to scroll sideways say so and take the focus
  initTheme();
  setupTheme();
  setupCopyLink();
  for (const section of document.querySelectorAll("section.panel[data-panel]")) if (FIGURES[section.dataset.panel]) sections.set(section.dataset.panel, section);
  const query = new URLSearchParams(location.search);
  if (query.has("exercise")) document.body.classList.add("exercise-mode"); // hides the panels before the solver loads
  for (const name of query.has("panel") ? [query.get("panel")] : FIRST_PANELS) if (Object.hasOwn(FIGURES, name)) FIGURES[name]().catch(() => {}); // fetch while the solver compiles
  try {
    await instantiate(init, "fullcar-first-wasm");
  } catch (error) {
    showBanner([`The solver (WebAssembly) could not be loaded: ${error?.message || error}`]);
    return;
  }
  performance.mark("fullcar-first-loaded");
  learnModel();
  setupPause();
  // The lesson's navigation, "Try it" buttons and "Next" links (not on an exercise page: its car is the exercise's).
  if (!query.has("exercise")) {
    import("./lib/lesson.js").then(({ setupLesson }) => setupLesson({ applyEdits: setParams, params: () => scheduler.params(), embed: query.has("panel") }))
      .catch((error) => console.warn("lesson:", error));
  }
  const exerciseProblem = await readExerciseQuery(query);
  applyHash(location.hash, query);
  if (exerciseProblem) showBanner([exerciseProblem], { append: true });
  if (!state.exercise) readPanelQuery(query);
  addEventListener("hashchange", () => {
    const text = location.hash.replace(/^#/, "");
    if (text === lastWrittenHash) return;
    // A jump to a place on the page ("Skip to the content", a panel link) is not a setting: the car stays,
    // and the address keeps the place beside the car and the view at once, so that a reload or a copied
    // address brings back both.
    if (/^[\w-]+$/.test(text) && document.getElementById(text)) {
      state.place = text;
      writeAddress();
      return;
    }
    applyHash(location.hash, new URLSearchParams(location.search));
  });
  addEventListener("pagehide", (event) => {
    if (!event.persisted) for (const name of sections.keys()) scheduler.remove(name);
  });
  const wanted = [...sections.values()].filter((s) => !state.embed || s.dataset.panel === state.panel);
  observeVisibility();
  if (!state.embed && !state.exercise) {
    addEmbedButtons();
    import("./lib/export.js").then(({ setupExports }) => setupExports({ sections, figureModule: loadFigure, scheduler, model: state.model, loadText, carInfo, pageAddress }));
  }
  const first = wanted.filter((section) => FIRST_PANELS.includes(section.dataset.panel) || section.dataset.panel === "exercise");
  await Promise.all(first.map((section) => mountFigure(section.dataset.panel)));
  performance.mark("fullcar-first-mounted");
  // The first panels are taken as visible here (the observer reports only after the next frame),
  // unless the address names a panel further down; the observer corrects this when it reports.
  if (!state.place) for (const section of first) visible.add(section.dataset.panel);
  // The browser scrolls to a bare "#transient" itself; "#transient&k2=60000" names no element, so the page does.
  const toPlace = keepPlaceInView(state.place && location.hash.slice(1) !== state.place ? document.getElementById(state.place) : null);
  scheduler.flush();
  // The solver module follows once this frame is painted, before the idle mounting of the rest.
  requestAnimationFrame(() => setTimeout(loadSolver, 0));
  await mountTheRest(new Set(wanted.filter((section) => !first.includes(section))));
  updateEmbedLink();
  // The glossary (lib/glossary.js), once the panels have mounted.
  if (!state.exercise) import("./lib/glossary.js").then(({ setupGlossary }) => setupGlossary({ root: document.body, embed: state.embed })).catch((error) => console.warn("glossary:", error));
  scheduler.schedule();
  // Inside an LMS, the page itself as a lesson: seen is completed (an exercise reports its own score).
  // An LMS frames the lesson or opens it in a window of its own (findScormApi searches both); a page
  // neither framed nor opened has none, so it does not load the module.
  if (!state.exercise && (window.parent !== window || window.opener)) import("./lib/scorm.js").then(({ reportVisit }) => reportVisit());
  toPlace();
  setTimeout(toPlace, 400); // again, once the panels above it have drawn
  document.documentElement.dataset.ready = "true";
  window.fullcarTimings = scheduler.timings;
}

/**
 * Scroll to the place the address names, and back to it whenever the page's height changes while the
 * panels above it mount and draw (for 10 s at most), until the reader scrolls, types or touches.
 * The returned function scrolls again.
 */
function keepPlaceInView(target) {
  if (!target) return () => {};
  let moved = false;
  const stop = () => { moved = true; watcher.disconnect(); };
  for (const type of ["wheel", "touchstart", "keydown", "pointerdown"]) addEventListener(type, stop, { once: true, passive: true });
  const go = () => { if (!moved) target.scrollIntoView({ block: "start", behavior: "instant" }); }; // not smooth: it follows the layout
  const watcher = new ResizeObserver(go);
  watcher.observe(document.body);
  setTimeout(stop, 10000);
  go();
  return go;
}

start();
