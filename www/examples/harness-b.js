// Standalone example harness for one figure (Distill style: each figure has its own page).
// It loads the wasm module, builds the shared `state`, mounts the figure and offers a few
// parameter sliders, a theme switch and the global pause, so a figure can be tried in isolation.
// The last update time is shown, to keep an eye on the one-frame budget.

import init, * as fc from "../pkg/fullcar.js";
import initText, * as text from "../pkg/fullcar_text.js";

const SLIDERS = [
  { name: "k2", min: 10000, max: 150000, step: 1000 },
  { name: "k3", min: 10000, max: 150000, step: 1000 },
  { name: "c2", min: 0, max: 8000, step: 100 },
  { name: "c3", min: 0, max: 8000, step: 100 },
  { name: "L1", min: 0.5, max: 3, step: 0.05 },
  { name: "B", min: 0.4, max: 1.2, step: 0.01 },
];

function computeResults(params, symbolic) {
  return {
    matrices: fc.systemMatrices(params),
    symbolic,
    modes: fc.naturalModes(params),
    damped: fc.dampedModes(params),
    iteration: fc.matrixIteration(params, {}),
    derivation: text.derivation(params),
  };
}

/** Mounts `figureModule` in #figure with a small control bar in #controls. */
export async function runExample(figureModule) {
  const status = document.getElementById("status");
  try {
    await Promise.all([init(), initText()]);
    const query = new URLSearchParams(location.search);
    if (query.has("theme")) document.documentElement.dataset.theme = query.get("theme");
    const params = fc.defaultParameters();
    const symbolic = text.symbolicMatrices();
    const state = {
      fc,
      text,
      info: fc.modelInfo(),
      params,
      results: computeResults(params, symbolic),
      ui: { paused: query.has("paused") },
    };
    const figure = figureModule.mount(document.getElementById("figure"), state);
    window.__figure = figure;
    window.__state = state;

    const controls = document.getElementById("controls");
    const timing = document.createElement("span");
    timing.className = "timing";
    const recompute = () => {
      const start = performance.now();
      try {
        state.results = computeResults(state.params, symbolic);
        figure.update(state);
        status.textContent = "";
      } catch (error) {
        status.textContent = String(error.message ?? error);
      }
      timing.textContent = `last update ${(performance.now() - start).toFixed(1)} ms`;
    };
    window.__recompute = recompute;
    for (const slider of SLIDERS) {
      const label = document.createElement("label");
      const input = document.createElement("input");
      input.type = "range";
      Object.assign(input, { min: slider.min, max: slider.max, step: slider.step, value: params[slider.name] });
      const output = document.createElement("output");
      output.textContent = params[slider.name];
      input.addEventListener("input", () => {
        state.params = { ...state.params, [slider.name]: Number(input.value) };
        output.textContent = input.value;
        recompute();
      });
      label.append(`${slider.name} `, input, " ", output);
      controls.append(label);
    }
    const pause = document.createElement("label");
    const pauseBox = document.createElement("input");
    pauseBox.type = "checkbox";
    pauseBox.checked = state.ui.paused;
    pauseBox.addEventListener("change", () => {
      state.ui = { ...state.ui, paused: pauseBox.checked };
      figure.update(state);
    });
    pause.append(pauseBox, " pause all animations");
    const theme = document.createElement("select");
    theme.setAttribute("aria-label", "Theme");
    for (const value of ["auto", "light", "dark"]) theme.append(new Option(`theme: ${value}`, value));
    theme.value = document.documentElement.dataset.theme ?? "auto";
    theme.addEventListener("change", () => {
      if (theme.value === "auto") delete document.documentElement.dataset.theme;
      else document.documentElement.dataset.theme = theme.value;
    });
    controls.append(pause, theme, timing);
  } catch (error) {
    status.textContent = `Could not start: ${error.message ?? error}`;
    throw error;
  }
}

// Each example page names its figure in <body data-figure="…">; inline scripts would be
// refused by the Content-Security-Policy of tools/serve.mjs (script-src 'self').
const FIGURE_NAMES = ["matrices", "modes", "iteration", "derivation"];
const wanted = document.body?.dataset.figure;
if (FIGURE_NAMES.includes(wanted)) {
  const figure = await import(`../figures/${wanted}.js`);
  await runExample(figure);
}
