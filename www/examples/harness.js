// Standalone example page for one figure (Distill style: each figure has its own page). The page
// names its figure in <body data-figure="…"> (an inline script would be refused by the
// Content-Security-Policy of tools/serve.mjs). The harness loads the solver, learns the model
// (lib/model.js), mounts the figure through the same scheduler as the page (lib/scheduler.js, one
// Car per change), and offers sliders for the springs, dampers and geometry, the global pause, a
// theme switch and a remount button (destroy() then mount() again). The last frame's cost is shown.
import init, * as fc from "../pkg/fullcar.js";
import { createModel } from "../lib/model.js";
import { createScheduler } from "../lib/scheduler.js";
import { FIGURES } from "../figures/index.js";
import { el } from "../lib/dom.js";
import { inputValue, sig, fixed } from "../lib/format.js";

/** The parameter kinds that get a slider, and each slider's range around the preset's value. */
const SLIDER_RANGE = {
  stiffness: (base) => [base / 3, base * 3],
  damping: (base) => [0, Math.max(5 * base, 10)],
  length: (base) => [base * 0.4, base * 2],
};

/** The text module (symbolic matrices, derivation), loaded when the figure needs it. */
let textLoading = null;
function loadText(scheduler) {
  textLoading ??= import("../pkg/fullcar_text.js").then(async (module) => {
    await module.default();
    scheduler.setText(module);
  });
  return textLoading;
}

/** A slider for one parameter; the car is rebuilt (one Car) on each input. */
function slider(parameter, scheduler, base, status) {
  const [min, max] = SLIDER_RANGE[parameter.kind](base);
  const input = el("input", { type: "range", min, max, step: (max - min) / 500, value: base, "aria-label": `${parameter.name} (${parameter.unit})` });
  const output = el("output", {}, inputValue(base));
  input.addEventListener("input", () => {
    const value = Number(input.value);
    const error = scheduler.setCar({ ...scheduler.params(), [parameter.name]: value });
    status.textContent = error ? error.message : "";
    output.textContent = sig(value, 4);
  });
  return el("label", {}, `${parameter.name} `, input, " ", output);
}

/** The page's controls: sliders, pause, theme, remount, and the last frame's cost. */
function controls(model, scheduler, remount, status) {
  const params = scheduler.params();
  const sliders = model.parameters.filter((p) => SLIDER_RANGE[p.kind]).map((p) => slider(p, scheduler, params[p.name], status));
  const pause = el("input", { type: "checkbox", checked: scheduler.paused() });
  pause.addEventListener("change", () => scheduler.setPaused(pause.checked));
  const theme = el("select", { "aria-label": "Theme" }, ["auto", "light", "dark"].map((value) => el("option", { value }, `theme: ${value}`)));
  theme.value = document.documentElement.dataset.theme ?? "auto";
  theme.addEventListener("change", () => {
    if (theme.value === "auto") delete document.documentElement.dataset.theme;
    else document.documentElement.dataset.theme = theme.value;
    document.dispatchEvent(new CustomEvent("themechange"));
    scheduler.redraw();
  });
  const again = el("button", { type: "button", title: "destroy() the figure and mount it again" }, "Remount");
  again.addEventListener("click", remount);
  const timing = el("span", { class: "timing" });
  new PerformanceObserver((list) => {
    const last = list.getEntries().at(-1);
    timing.textContent = `last frame ${fixed(last.duration, 1)} ms`;
  }).observe({ entryTypes: ["measure"] });
  return [...sliders, el("label", {}, pause, " pause all animations"), theme, again, timing];
}

/** Mount the page's figure in #figure with a control bar in #controls. */
async function runExample(name) {
  const status = document.getElementById("status");
  const host = document.getElementById("figure");
  await init();
  const query = new URLSearchParams(location.search);
  if (query.has("theme")) document.documentElement.dataset.theme = query.get("theme");
  const model = createModel({ info: fc.modelInfo(), presets: fc.presets(), transientPresets: fc.transientPresets(), defaults: fc.defaultParameters() });
  let presetId = model.presets[0].id;
  const errors = {};
  const scheduler = createScheduler({
    solver: fc,
    model,
    panels: Object.keys(FIGURES),
    loadText: () => loadText(scheduler),
    carInfo: () => {
      const params = scheduler.params();
      const base = model.presets.find((p) => p.id === presetId).params;
      return { params, base, presetId, presets: model.presets, modified: Object.keys(params).some((k) => params[k] !== base[k]), errors };
    },
    setParams: (edits) => {
      const params = scheduler.params();
      const { car, params: next, rejected } = scheduler.tryCar({ ...params, ...edits }, Object.keys(edits), params);
      for (const key of Object.keys(edits)) errors[key] = rejected[key]?.message;
      if (car) scheduler.useCar(car, next);
      scheduler.redraw();
    },
  });
  scheduler.setCar(model.presets[0].params);
  scheduler.setPaused(query.has("paused"));
  const module = await FIGURES[name]();
  if (scheduler.needsText(module)) await loadText(scheduler);
  const view = {};
  const extra = {
    selectPreset(id) {
      presetId = id;
      scheduler.setCar(model.presets.find((p) => p.id === id).params);
    },
    setParamError(key, message) {
      errors[key] = message || undefined;
      scheduler.redraw();
    },
  };
  const mount = () => scheduler.add(name, module, host, { view, status, extra });
  mount();
  const remount = () => {
    scheduler.remove(name);
    host.replaceChildren();
    mount();
  };
  document.getElementById("controls").append(...controls(model, scheduler, remount, status));
  scheduler.flush();
  window.fullcarExample = { model, scheduler, module };
  document.documentElement.dataset.ready = "true";
}

const wanted = document.body?.dataset.figure;
if (Object.hasOwn(FIGURES, wanted)) {
  runExample(wanted).catch((error) => {
    document.getElementById("status").textContent = `Could not start: ${error?.message ?? error}`;
    throw error;
  });
}
