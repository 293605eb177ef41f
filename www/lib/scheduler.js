// The one place that calls the solver. It holds ONE `Car` per change (built from the parameters,
// validated once, freed when the next one replaces it), runs the computations the mounted figures
// declare (`needs`, `computations`), and hands each figure its results through update(results, view).
//
// Recomputation is lazy and coalesced: a change only marks results stale; one requestAnimationFrame
// callback recomputes what the figures on screen need and redraws them. A computation slower than a
// frame (or marked `deferred`) waits until the input settles (a slow one still runs every 250 ms
// meanwhile), and its figure keeps the last result.
// Figures off screen catch up a few milliseconds per frame once the input is quiet, so none stays
// stale for long even while an animation keeps every frame busy; and a stale figure that has just
// been scrolled into view is redrawn in the frame that first paints it (nearViewport).
//
// The page starts on the small first-view module, whose `Car` answers only FIRST_VIEW_RESULTS;
// every other result waits (and asks for the solver module, loadSolver) until setSolver() hands
// over the solver, whose `Car` answers everything.

import { solverRefusal } from "./messages.js";

/**
 * The results several figures ask for; figure modules add their own (`export const computations`,
 * named in their error lines by `export const resultNames`).
 * A computation marked `constant` is not rerun when the car changes; `text` ones need the text
 * module, `structural` ones change only with the car's structure, `deferred` ones wait until the
 * input settles.
 */
export const SHARED = {
  matrices: ({ car }) => car.systemMatrices(),
  modes: ({ car }) => car.naturalModes(),
  damped: ({ car }) => car.dampedModes(),
  // The symbols change only with the car's structure (a seat, a bar, an offset switched on or off).
  symbolic: Object.assign(({ text, params }) => text.symbolicMatrices(params), { text: true, constant: true, structural: true }),
};

/** The results the first-view module's `Car` answers (systemMatrices, naturalModes, dampedModes). */
export const FIRST_VIEW_RESULTS = new Set(["matrices", "modes", "damped"]);

/** What each shared result is called in a figure's error line (a figure names its own in `resultNames`). */
const SHARED_NAMES = { matrices: "the matrices", modes: "the natural modes", damped: "the damped modes", symbolic: "the symbolic matrices" };

/**
 * A computation slower than this (ms) waits until the input settles instead of running every frame;
 * while the input keeps changing it still runs every SLOW_EVERY_MS, so its figure is never far
 * behind and one slow run (a pause of the machine) does not hold it back for the whole drag.
 */
const FRAME_BUDGET_MS = 14;
const SETTLE_MS = 160;
const SLOW_EVERY_MS = 250;
/** Off-screen catch-up: at most this long per frame, once the car has not changed for QUIET_MS. */
const CATCH_UP_MS = 4;
/** A progressive computation (a generator) advances at most this long per frame. */
const PROGRESS_MS = 8;
const QUIET_MS = 120;

/** The message of a thrown value, and the solver's structured fields when it has them. */
function describeError(error) {
  const message = String(error?.message ?? error);
  return { message, field: error?.field, value: error?.value, expected: error?.expected, kind: error?.kind, parameter: error?.parameter, min: error?.min, max: error?.max, limit: error?.limit, unit: error?.unit };
}

/** The results object update() receives: every need's last good value, with errors and pending flags. */
function resultsFor(results, needs) {
  const out = { errors: {}, errorInfo: {}, pending: {} };
  for (const need of needs) {
    const slot = results[need];
    out[need] = slot?.value;
    if (slot?.error) {
      out.errors[need] = slot.error;
      out.errorInfo[need] = slot.info;
    }
    if (slot?.pending) out.pending[need] = true;
  }
  return out;
}

/** One line per refused result: what failed, why (the solver's message), and what is shown instead. */
function errorText(out, needs, names) {
  return needs.filter((need) => out.errors[need]).map((need) => {
    const kept = out[need] !== undefined ? "the last good result is shown" : "nothing to show yet";
    return out.errorInfo[need] ? `Could not compute ${names[need] || need} (${kept}). ${solverRefusal(out.errorInfo[need])}` : `Could not compute ${names[need] || need} (${kept}): ${out.errors[need]}`;
  }).join(" · ");
}

/**
 * The scheduler.
 * solver: the module whose `Car` it builds; loadSolver(): given when that is the first-view module,
 * starts loading the solver module (the scheduler is told through setSolver); model: lib/model.js's object; loadText(): starts
 * loading the text module (the scheduler is told through setText); isShown(name): whether a
 * figure is on screen, as last reported (cheap); nearViewport(name): the same asked of the layout
 * now (asked only of stale figures, before anything is drawn); carInfo(): the snapshot ctx.car()
 * returns; setParams(edits): the parameters figure's edits (app.js validates and commits them);
 * beforeFrame(): runs first in each frame; panels: the names of the page's panels, in page order
 * (ctx.panels, for the exercise builder).
 */
export class Scheduler {
  #hooks;
  #computations = { ...SHARED };
  #resultNames = { ...SHARED_NAMES }; // result name → what a figure's error line calls it
  #results = {}; // name → { value, error, info, pending }
  #stale = new Set(Object.keys(SHARED));
  #deferredTimers = {};
  #lastRun = {}; // computation name → when it last ran (performance.now())
  #figures = new Map(); // name → { module, instance, view, needs, own, host, status, dirty, drawn }
  #pauseListeners = new Set();
  #car = null;
  #params = null;
  #structureKey = null;
  #carVersion = 0;
  #text = null;
  #full = true; // whether the car answers every result, not only FIRST_VIEW_RESULTS
  #paused = false;
  #frameRequested = false;
  #lastChange = -Infinity;
  #onViewChange = () => {};
  #progressing = new Map(); // name → the iterator of a progressive computation still running
  /** Computation name → last duration, figure name → last update() duration (ms). */
  timings = { compute: {}, redraw: {} };

  constructor({ solver, loadSolver = null, model, loadText = () => {}, isShown = () => true, nearViewport = () => false, carInfo = () => ({}), setParams = () => {}, beforeFrame = () => {}, panels = [] }) {
    this.#hooks = { solver, loadSolver, model, loadText, isShown, nearViewport, carInfo, setParams, beforeFrame, panels };
    this.#full = !loadSolver;
    this.frame = this.frame.bind(this);
  }

  /** Ask for one recompute+redraw on the next animation frame (many calls coalesce into one). */
  schedule() {
    if (this.#frameRequested) return;
    this.#frameRequested = true;
    requestAnimationFrame(this.frame);
  }

  /** Recompute and redraw the figures on screen now, without waiting for the next frame. */
  flush() {
    this.frame();
  }

  #markStale(names) {
    for (const name of names) {
      this.#stale.add(name);
      this.#progressing.delete(name); // it was working on the old car or view
    }
    for (const entry of this.#figures.values()) if (names.some((n) => entry.needs.includes(n))) entry.dirty = true;
  }

  /** Replace the car (already validated, built from `values`); every result that depends on it becomes stale. */
  useCar(next, values = next.params()) {
    this.#car?.free();
    this.#car = next;
    this.#params = values;
    this.#carVersion += 1;
    this.#lastChange = performance.now();
    this.#markStale(Object.keys(this.#computations).filter((name) => !this.#computations[name].constant));
    this.#followStructure(next, values);
    for (const entry of this.#figures.values()) entry.dirty = true;
    this.schedule();
  }

  /**
   * When the car's structure changes (a coordinate or a coupling appears or goes), the model
   * follows it, the results built on the old one are dropped, and every figure that shows results
   * is mounted anew, so that it lays itself out for the new coordinates and groups.
   */
  #followStructure(car, values) {
    const model = this.#hooks.model;
    const key = model.structureKey?.(values);
    if (key === undefined || key === this.#structureKey || typeof car.structure !== "function") return;
    const first = this.#structureKey === null;
    this.#structureKey = key;
    model.follow(car.structure());
    const structural = Object.keys(this.#computations).filter((name) => this.#computations[name].structural);
    for (const name of structural) delete this.#results[name];
    this.#markStale(structural);
    if (first) return;
    for (const [name, entry] of this.#figures) {
      if (!entry.needs.length) continue; // the parameters figure shows no result: it keeps its focus
      try {
        entry.instance.destroy?.();
        entry.instance = entry.module.mount(entry.host, this.#contextFor(name, entry.module, entry.view, entry.extra));
      } catch (error) {
        // One figure that cannot lay itself out for the new car must not stop the others.
        console.warn(`figure ${name} failed to follow the car's new structure:`, error);
      }
    }
  }

  /**
   * Build the car for `candidate`, refusing the edited parameters the solver names one at a time
   * (err.parameter) until the rest is a valid car, each refused one set back to `fallback`'s value.
   * Returns { car, params (what it was built from), rejected: { name: Error } }.
   */
  tryCar(candidate, edited, fallback) {
    const rejected = {};
    let trial = { ...candidate };
    for (let attempt = 0; attempt <= edited.length; attempt += 1) {
      try {
        return { car: new this.#hooks.solver.Car(trial), params: trial, rejected };
      } catch (error) {
        let name = error?.parameter;
        if (!edited.includes(name) || name in rejected) name = edited.find((n) => !(n in rejected));
        if (!name) break;
        rejected[name] = error;
        trial = { ...trial, [name]: fallback[name] };
      }
    }
    return { car: null, params: null, rejected };
  }

  /** Validate and use a whole parameter set; returns null or the solver's Error. */
  setCar(candidate) {
    try {
      this.useCar(new this.#hooks.solver.Car(candidate), { ...candidate });
      return null;
    } catch (error) {
      return error;
    }
  }

  /** The parameters of the car in use. */
  params() {
    return this.#params;
  }

  /** How many cars have been used: a new number for every change. */
  carVersion() {
    return this.#carVersion;
  }

  /** Ask the solver for one result now, keeping the last good one if it refuses. */
  #compute(name, view) {
    const fn = this.#computations[name];
    if (!fn) return;
    if (fn.text && !this.#text) {
      this.#hooks.loadText();
      return; // computed once the text module is there (setText marks it stale again)
    }
    if (!this.#full && !FIRST_VIEW_RESULTS.has(name)) {
      this.#hooks.loadSolver();
      return; // computed once the solver module is there (setSolver redraws what waited)
    }
    const slot = (this.#results[name] ??= {});
    const start = performance.now();
    let progressive = false;
    try {
      // `solver` is the module itself, for its functions that need no car (evaluateVibration,
      // roadAnalysis); `previous` lets such a computation keep its last value for a new car.
      let value = fn({ car: this.#car, solver: this.#hooks.solver, text: this.#text, params: this.#params, view, model: this.#hooks.model, previous: slot.value, get: (other) => this.#get(other, view) });
      // A generator yields its result in parts (a design map, a band of rows at a time): the
      // first part now, the rest a few milliseconds per frame (#progress), so input is never held up.
      if (typeof value?.next === "function" && typeof value[Symbol.iterator] === "function") {
        const step = value.next();
        if (!step.done) this.#progressing.set(name, value);
        progressive = !step.done;
        value = step.value;
      }
      if (value !== undefined) slot.value = value;
      slot.error = null;
      slot.info = null;
    } catch (error) {
      slot.info = describeError(error);
      slot.error = slot.info.message;
    }
    this.timings.compute[name] = performance.now() - start;
    this.#lastRun[name] = start;
    slot.pending = progressive;
    this.#stale.delete(name);
    if (progressive) this.schedule();
  }

  /** Advance the progressive computations, PROGRESS_MS per frame, redrawing the figures that read them. */
  #progress() {
    const start = performance.now();
    for (const [name, iterator] of this.#progressing) {
      const slot = this.#results[name];
      try {
        let step;
        do {
          step = iterator.next();
          if (step.value !== undefined) slot.value = step.value; // the last part, not the `done` after it
        } while (!step.done && performance.now() - start < PROGRESS_MS);
        if (step.done) {
          this.#progressing.delete(name);
          slot.pending = false;
        }
      } catch (error) {
        this.#progressing.delete(name);
        slot.info = describeError(error);
        slot.error = slot.info.message;
        slot.pending = false;
      }
      for (const entry of this.#figures.values()) if (entry.needs.includes(name)) entry.dirty = true;
      if (performance.now() - start >= PROGRESS_MS) break;
    }
  }

  /** A result another computation reads (computed first if stale, with the reader's view: a figure's own results share it). */
  #get(name, view) {
    if (this.#stale.has(name)) this.#compute(name, view);
    return this.#results[name]?.value;
  }

  /** Run a slow computation once the input has been quiet for a moment, then redraw its figures. */
  #computeDeferred(name, view) {
    (this.#results[name] ??= {}).pending = true;
    clearTimeout(this.#deferredTimers[name]);
    this.#deferredTimers[name] = setTimeout(() => {
      // Another figure may have computed it meanwhile; the figures that waited redraw either way.
      if (this.#stale.has(name)) this.#compute(name, view);
      else this.#results[name].pending = false;
      for (const entry of this.#figures.values()) if (entry.needs.includes(name)) entry.dirty = true;
      this.schedule();
    }, SETTLE_MS);
  }

  /**
   * Bring one figure up to date: compute its stale results, then redraw it. A result marked
   * `deferred` (a cross-check) always waits for the input to settle, and the figure shows it as
   * pending; a slow one waits too while the figure is being redrawn for a changing car, but not
   * when `now` (a figure just scrolled into view, or catching up off screen), which must not be
   * painted with the old car's results.
   */
  #refresh(name, now = false) {
    const entry = this.#figures.get(name);
    if (!entry) return;
    const current = this.#computeNeeds(entry, now);
    entry.dirty = false;
    const out = resultsFor(this.#results, entry.needs);
    const started = performance.now();
    try {
      entry.instance.update(out, entry.view);
      if (entry.status) entry.status.textContent = errorText(out, entry.needs.filter((need) => !entry.module.reportsErrors?.includes(need)), this.#resultNames);
    } catch (error) {
      if (entry.status) entry.status.textContent = `This figure could not redraw: ${error?.message || error}`;
      console.warn(`figure ${name}:`, error);
    }
    this.timings.redraw[name] = performance.now() - started;
    if (current) entry.host.dataset.car = String(this.#carVersion); // which car the figure shows (deferred cross-checks may be pending)
    if (!entry.drawn) {
      entry.drawn = true;
      performance.mark(`fullcar-drawn-${name}`); // the first time this figure shows its results
    }
  }

  /** Compute a figure's stale needs (see #refresh); false if one of them still shows the old car. */
  #computeNeeds(entry, now) {
    let current = true;
    for (const need of entry.needs) {
      if (!this.#stale.has(need)) continue;
      const slow = !now && (this.timings.compute[need] ?? 0) > FRAME_BUDGET_MS && this.#results[need]?.value !== undefined
        && performance.now() - (this.#lastRun[need] ?? -Infinity) < SLOW_EVERY_MS;
      if (this.#computations[need]?.deferred) this.#computeDeferred(need, entry.view);
      else if (slow) {
        this.#computeDeferred(need, entry.view);
        current = false;
      } else {
        this.#compute(need, entry.view);
      }
    }
    return current;
  }

  /** Off-screen figures catch up, a few milliseconds per frame, once the car has stopped changing. */
  #catchUp(frameStart) {
    if (performance.now() - this.#lastChange < QUIET_MS) return;
    for (const [name, entry] of this.#figures) {
      if (!entry.dirty || this.#hooks.isShown(name)) continue;
      this.#refresh(name, true);
      if (performance.now() - frameStart > CATCH_UP_MS) break;
    }
  }

  /** One animation frame: apply edits, redraw the stale figures on screen, then catch up off screen. */
  frame() {
    this.#frameRequested = false;
    const start = performance.now();
    const version = this.#carVersion;
    const { isShown, nearViewport } = this.#hooks;
    // Visibility reports arrive a frame late: a stale figure scrolled into view since the last
    // report is found by its geometry, read before this frame changes the layout.
    const arrived = new Set([...this.#figures].filter(([name, entry]) => entry.dirty && !isShown(name) && nearViewport(name)).map(([name]) => name));
    this.#hooks.beforeFrame();
    let redrawn = 0;
    for (const [name, entry] of this.#figures) {
      if (!entry.dirty || !(isShown(name) || arrived.has(name))) continue;
      this.#refresh(name, arrived.has(name));
      redrawn += 1;
    }
    // The page's own measure of a change's cost (the benchmark reads it): frames that only catch up are left out.
    if (redrawn || version !== this.#carVersion) performance.measure("fullcar-recompute", { start, end: performance.now() });
    this.#catchUp(performance.now());
    this.#progress();
    if (this.#progressing.size || [...this.#figures.values()].some((entry) => entry.dirty)) this.schedule();
  }

  /** The ctx a figure's mount() receives (see the figure contract in README.md). */
  #contextFor(name, module, view, extra) {
    const own = Object.keys(module.computations || {});
    const needs = module.needs || [];
    return {
      model: this.#hooks.model,
      view,
      // `{ link: false }`: a patch the link does not carry (data the figure reads, such as a road
      // profile that has loaded), which recomputes the figure's results but leaves the link alone.
      setView: (patch, { link = true } = {}) => {
        Object.assign(view, patch);
        this.#markStale([...own, ...needs.filter((n) => this.#computations[n]?.view)]);
        this.redraw(name);
        if (link) this.#onViewChange(name);
      },
      params: () => this.#params,
      setParams: this.#hooks.setParams,
      car: this.#hooks.carInfo,
      paused: () => this.#paused,
      onPauseChange: (callback) => {
        this.#pauseListeners.add(callback);
        return () => this.#pauseListeners.delete(callback);
      },
      requestUpdate: () => this.redraw(name),
      panels: this.#hooks.panels,
      ...extra,
    };
  }

  /**
   * Mount a figure module into `host`; `view` is its view object (persisted by app.js through
   * viewKeys), `status` an element for its error line, `extra` more ctx members (the parameters
   * figure's preset controls).
   */
  add(name, module, host, { view = {}, status = null, extra = {} } = {}) {
    for (const [result, fn] of Object.entries(module.computations || {})) {
      this.#computations[result] = fn;
      this.#stale.add(result);
    }
    Object.assign(this.#resultNames, module.resultNames);
    const needs = [...(module.needs || [])];
    // A figure may read its results as it mounts: compute the quick ones first.
    for (const need of needs) if (this.#stale.has(need) && !this.#computations[need]?.deferred) this.#compute(need, view);
    const instance = module.mount(host, this.#contextFor(name, module, view, extra));
    if (!instance || typeof instance.update !== "function") throw new Error("mount() returned no update()");
    this.#figures.set(name, { module, instance, view, needs, host, status, extra, dirty: true });
    this.schedule();
    return instance;
  }

  /** Unmount a figure: its destroy() runs and it is no longer updated. */
  remove(name) {
    const entry = this.#figures.get(name);
    if (!entry) return;
    this.#figures.delete(name);
    entry.instance.destroy?.();
  }

  /** The text module has loaded: compute its results and redraw the figures that need them. */
  setText(module) {
    this.#text = module;
    this.#markStale(Object.keys(this.#computations).filter((name) => this.#computations[name].text));
    this.schedule();
  }

  /**
   * The solver module has loaded: from now on every car is one of its `Car`s (the one in use is
   * rebuilt from the same parameters, so the results already shown stay valid), and the results
   * that waited for it are computed and their figures redrawn.
   */
  setSolver(module) {
    if (this.#full) return;
    if (this.#params) {
      const next = new module.Car(this.#params); // the parameters were valid for the first-view module's Car
      this.#car?.free();
      this.#car = next;
    }
    this.#hooks.solver = module;
    this.#full = true;
    this.#markStale([...this.#stale].filter((name) => !FIRST_VIEW_RESULTS.has(name)));
    this.schedule();
  }

  /** Whether the car answers every result (the solver module is in use), not only the first view's. */
  full() {
    return this.#full;
  }

  /** Pause or resume every animation (the figures hear it through ctx.onPauseChange). */
  setPaused(value) {
    this.#paused = value;
    for (const callback of this.#pauseListeners) callback(value);
    this.redraw();
  }

  /** Whether animations are paused. */
  paused() {
    return this.#paused;
  }

  /** Whether a figure's needs include a result from the text module. */
  needsText(module) {
    return (module.needs || []).some((need) => (module.computations?.[need] ?? this.#computations[need])?.text);
  }

  /** Redraw one figure (or all) without recomputing anything. */
  redraw(name) {
    for (const [figureName, entry] of this.#figures) if (!name || figureName === name) entry.dirty = true;
    this.schedule();
  }

  /** The names of the mounted figures that are not up to date. */
  dirty() {
    return [...this.#figures].filter(([, entry]) => entry.dirty).map(([name]) => name);
  }

  /** Called with a figure's name whenever it changes its view (the page then rewrites the link). */
  onViewChange(callback) {
    this.#onViewChange = callback;
  }

  /**
   * Build a Car from `params` for one question, call fn(car) and free the car: for answers computed
   * on request (an exercise's check), apart from the car the figures show.
   */
  solveWith(params, fn) {
    const car = new this.#hooks.solver.Car(params);
    try {
      return fn(car);
    } finally {
      car.free();
    }
  }

  /** The last good value of a result (for the console and the browser tests). */
  result(name) {
    return this.#results[name]?.value;
  }
}

/** Create the scheduler (see Scheduler). */
export function createScheduler(options) {
  return new Scheduler(options);
}
