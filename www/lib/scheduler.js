// The one place that calls the solver. It holds ONE `Car` per change (built from the parameters,
// validated once, freed when the next one replaces it), runs the computations the mounted figures
// declare (`needs`, `computations`), and hands each figure its results through update(results, view).
//
// Recomputation is lazy and coalesced: a change only marks results stale; one requestAnimationFrame
// callback recomputes what the figures on screen need and redraws them. A computation slower than a
// frame (or marked `deferred`) waits until the input settles, and its figure keeps the last result.
// Figures off screen catch up a few milliseconds per frame once the input is quiet, so none stays
// stale for long even while an animation keeps every frame busy; app.js brings a figure scrolled
// into view up to date before it is painted (refreshNow).

/** The results every figure can ask for; figure modules add their own (`export const computations`). */
export const SHARED = {
  matrices: ({ car }) => car.systemMatrices(),
  modes: ({ car }) => car.naturalModes(),
  damped: ({ car }) => car.dampedModes(),
  iteration: ({ car }) => car.matrixIteration({}),
  reduced: ({ car }) => car.reducedModels(),
  symbolic: Object.assign(({ text }) => text.symbolicMatrices(), { text: true, constant: true }),
  // The derivation's symbols never change; its numbers are only worth recomputing while they are
  // shown (the derivation figure's view.numbers).
  derivation: Object.assign(({ text, params, view, previous }) => (previous && !view?.numbers ? previous : text.derivation(params)), { text: true, view: true }),
};

/** What each result is called in a figure's error line. */
const RESULT_NAMES = {
  matrices: "the matrices", modes: "the natural modes", damped: "the damped modes", iteration: "the matrix iteration",
  derivation: "the derivation", symbolic: "the symbolic matrices", reduced: "the simpler models", frf: "the frequency response",
  frfRk4: "the RK4 cross-check", road: "the road-speed response", transient: "the transient response",
};

/** A computation slower than this (ms) waits until the input settles instead of running every frame. */
const FRAME_BUDGET_MS = 14;
const SETTLE_MS = 160;
/** Off-screen catch-up: at most this long per frame, once the car has not changed for QUIET_MS. */
const CATCH_UP_MS = 4;
const QUIET_MS = 120;

/** The message of a thrown value, and the solver's structured fields when it has them. */
function describeError(error) {
  const message = String(error?.message ?? error);
  return { message, field: error?.field, value: error?.value, expected: error?.expected, kind: error?.kind, parameter: error?.parameter };
}

/**
 * Create the scheduler.
 * solver: the solver module (its `Car` class); model: lib/model.js's object; loadText(): starts
 * loading the text module (the scheduler is told through setText); isShown(name): whether a
 * figure is on screen; carInfo(): the snapshot ctx.car() returns; setParams(edits): the parameters
 * figure's edits (app.js validates and commits them); beforeFrame(): runs first in each frame.
 */
export function createScheduler({ solver, model, loadText = () => {}, isShown = () => true, carInfo = () => ({}), setParams = () => {}, beforeFrame = () => {} }) {
  const computations = { ...SHARED };
  const results = {}; // name → { value, error, info, pending }
  const stale = new Set(Object.keys(computations));
  const durations = {}; // computation name → last duration in ms
  const redrawTimes = {}; // figure name → last update() duration in ms
  const deferredTimers = {};
  const figures = new Map(); // name → { module, instance, view, needs, own, host, status, dirty, drawnCar }
  const pauseListeners = new Set();
  let car = null;
  let params = null;
  let carVersion = 0;
  let text = null;
  let paused = false;
  let frameRequested = false;
  let lastChange = -Infinity;

  function schedule() {
    if (frameRequested) return;
    frameRequested = true;
    requestAnimationFrame(frame);
  }

  function markStale(names) {
    for (const name of names) stale.add(name);
    for (const entry of figures.values()) if (names.some((n) => entry.needs.includes(n))) entry.dirty = true;
  }

  /** Replace the car (already validated); every result that depends on it becomes stale. */
  function useCar(next) {
    car?.free();
    car = next;
    params = next.params();
    carVersion += 1;
    lastChange = performance.now();
    markStale(Object.keys(computations).filter((name) => !computations[name].constant));
    for (const entry of figures.values()) entry.dirty = true;
    schedule();
  }

  /**
   * Build the car for `candidate`, refusing the edited parameters the solver names one at a time
   * (err.parameter) until the rest is a valid car. Returns { car, rejected: { name: Error } }.
   */
  function tryCar(candidate, edited, fallback) {
    const rejected = {};
    let trial = { ...candidate };
    for (let attempt = 0; attempt <= edited.length; attempt += 1) {
      try {
        return { car: new solver.Car(trial), rejected };
      } catch (error) {
        let name = error?.parameter;
        if (!edited.includes(name) || name in rejected) name = edited.find((n) => !(n in rejected));
        if (!name) break;
        rejected[name] = error;
        trial = { ...trial, [name]: fallback[name] };
      }
    }
    return { car: null, rejected };
  }

  /** Ask the solver for one result now, keeping the last good one if it refuses. */
  function compute(name, view) {
    const fn = computations[name];
    if (!fn) return;
    if (fn.text && !text) {
      loadText();
      return; // computed once the text module is there (setText marks it stale again)
    }
    const slot = (results[name] ??= {});
    const start = performance.now();
    try {
      const value = fn({ car, text, params, view, model, previous: slot.value, get });
      if (value !== undefined) slot.value = value;
      slot.error = null;
      slot.info = null;
    } catch (error) {
      slot.info = describeError(error);
      slot.error = slot.info.message;
    }
    durations[name] = performance.now() - start;
    slot.pending = false;
    slot.car = carVersion;
    stale.delete(name);
  }

  /** A result another computation reads (computed first if stale). */
  function get(name) {
    if (stale.has(name)) compute(name);
    return results[name]?.value;
  }

  /** Run a slow computation once the input has been quiet for a moment, then redraw its figures. */
  function computeDeferred(name, view) {
    (results[name] ??= {}).pending = true;
    clearTimeout(deferredTimers[name]);
    deferredTimers[name] = setTimeout(() => {
      if (!stale.has(name)) return;
      compute(name, view);
      for (const entry of figures.values()) if (entry.needs.includes(name)) entry.dirty = true;
      schedule();
    }, SETTLE_MS);
  }

  /** The results object update() receives: every need's last good value, with errors and pending flags. */
  function resultsFor(needs) {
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

  function errorText(out, needs) {
    return needs.filter((need) => out.errors[need]).map((need) => {
      const kept = out[need] !== undefined ? "the last good result is shown" : "nothing to show yet";
      return `Could not compute ${RESULT_NAMES[need] || need} (${kept}): ${out.errors[need]}`;
    }).join(" · ");
  }

  /** Bring one figure up to date: compute its stale results (slow ones wait), then redraw it. */
  function refresh(name) {
    const entry = figures.get(name);
    if (!entry) return;
    let current = true;
    for (const need of entry.needs) {
      if (!stale.has(need)) continue;
      const slow = (durations[need] ?? 0) > FRAME_BUDGET_MS && results[need]?.value !== undefined;
      if (slow || computations[need]?.deferred) {
        computeDeferred(need, entry.view);
        current = false;
      } else {
        compute(need, entry.view);
      }
    }
    entry.dirty = false;
    const out = resultsFor(entry.needs);
    const started = performance.now();
    try {
      entry.instance.update(out, entry.view);
      if (entry.status) entry.status.textContent = errorText(out, entry.needs);
    } catch (error) {
      if (entry.status) entry.status.textContent = `This figure could not redraw: ${error?.message || error}`;
      console.warn(`figure ${name}:`, error);
    }
    redrawTimes[name] = performance.now() - started;
    if (current) {
      entry.drawnCar = carVersion;
      entry.host.dataset.car = String(carVersion); // which car the figure shows (for tests and curious readers)
    }
    if (!entry.drawn) {
      entry.drawn = true;
      performance.mark(`fullcar-drawn-${name}`); // the first time this figure shows its results
    }
  }

  /** Off-screen figures catch up, a few milliseconds per frame, once the car has stopped changing. */
  function catchUp(frameStart) {
    if (performance.now() - lastChange < QUIET_MS) return;
    for (const [name, entry] of figures) {
      if (!entry.dirty || isShown(name)) continue;
      refresh(name);
      if (performance.now() - frameStart > CATCH_UP_MS) break;
    }
  }

  function frame() {
    frameRequested = false;
    performance.mark("fullcar-frame-start");
    beforeFrame();
    for (const [name, entry] of figures) if (entry.dirty && isShown(name)) refresh(name);
    performance.mark("fullcar-frame-end");
    performance.measure("fullcar-recompute", "fullcar-frame-start", "fullcar-frame-end");
    catchUp(performance.now());
    if ([...figures.values()].some((entry) => entry.dirty)) schedule();
  }

  /**
   * Mount a figure module into `host`; `view` is its view object (persisted by app.js through
   * viewKeys), `status` an element for its error line, `extra` more ctx members (the parameters
   * figure's preset controls).
   */
  function add(name, module, host, { view = {}, status = null, extra = {} } = {}) {
    for (const [result, fn] of Object.entries(module.computations || {})) {
      computations[result] = fn;
      stale.add(result);
    }
    const needs = [...(module.needs || [])];
    const own = Object.keys(module.computations || {});
    const ctx = {
      model,
      view,
      setView(patch) {
        Object.assign(view, patch);
        const entry = figures.get(name);
        markStale([...own, ...needs.filter((n) => computations[n]?.view)]);
        if (entry) entry.dirty = true;
        schedule();
        onViewChange(name);
      },
      params: () => params,
      setParams,
      car: carInfo,
      paused: () => paused,
      onPauseChange(callback) {
        pauseListeners.add(callback);
        return () => pauseListeners.delete(callback);
      },
      requestUpdate() {
        const entry = figures.get(name);
        if (entry) entry.dirty = true;
        schedule();
      },
      ...extra,
    };
    // A figure may read its results as it mounts: compute the quick ones first.
    for (const need of needs) if (stale.has(need) && !computations[need]?.deferred) compute(need, view);
    const instance = module.mount(host, ctx);
    if (!instance || typeof instance.update !== "function") throw new Error("mount() returned no update()");
    figures.set(name, { module, instance, view, needs, own, host, status, dirty: true, drawnCar: 0 });
    schedule();
    return instance;
  }

  /** Unmount a figure: its destroy() runs and it is no longer updated. */
  function remove(name) {
    const entry = figures.get(name);
    if (!entry) return;
    figures.delete(name);
    entry.instance.destroy?.();
  }

  let onViewChange = () => {};

  return {
    schedule,
    /** Recompute and redraw the figures on screen now, without waiting for the next frame. */
    flush: frame,
    add,
    remove,
    tryCar,
    useCar,
    /** Validate and use a whole parameter set; returns null or the solver's Error. */
    setCar(candidate) {
      try {
        useCar(new solver.Car(candidate));
        return null;
      } catch (error) {
        return error;
      }
    },
    params: () => params,
    carVersion: () => carVersion,
    /** The text module has loaded: compute its results and redraw the figures that need them. */
    setText(module) {
      text = module;
      markStale(Object.keys(computations).filter((name) => computations[name].text));
      schedule();
    },
    setPaused(value) {
      paused = value;
      for (const callback of pauseListeners) callback(paused);
      for (const entry of figures.values()) entry.dirty = true;
      schedule();
    },
    paused: () => paused,
    /** Whether a figure's needs include a result from the text module. */
    needsText: (module) => (module.needs || []).some((need) => (module.computations?.[need] ?? computations[need])?.text),
    /** Redraw one figure (or all) without recomputing anything. */
    redraw(name) {
      for (const [figureName, entry] of figures) if (!name || figureName === name) entry.dirty = true;
      schedule();
    },
    /** The names of the mounted figures that are not up to date. */
    dirty: () => [...figures].filter(([, entry]) => entry.dirty).map(([name]) => name),
    /** Bring a figure up to date now (e.g. just scrolled into view, before it is painted). */
    refreshNow(name) {
      if (figures.get(name)?.dirty) refresh(name);
    },
    has: (name) => figures.has(name),
    view: (name) => figures.get(name)?.view,
    onViewChange(callback) {
      onViewChange = callback;
    },
    timings: { compute: durations, redraw: redrawTimes },
    /** The last good value of a result (for the console and the browser tests). */
    result: (name) => results[name]?.value,
  };
}
