// Frequency response: choose the driven wheels (amplitude and phase each), read the steady-state
// amplitude and phase of every coordinate against frequency, nondimensional as in eq. (24):
// x/ym, λ·L2/ym, B·γ/ym, with ym the first driven wheel's amplitude. The natural frequencies are
// marked; the paper's own method, RK4 integrated to steady state, is overlaid as a cross-check.
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { fixed, sig, symbol, inputValue } from "../lib/format.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { defaultHarmonics } from "../lib/signals.js";
import { solverRefusal, beyondRoadCars } from "../lib/messages.js";

export const id = "frf";
export const title = "Frequency response";
export const needs = ["modes", "frf", "frfRk4"];
/** It reports its own refusals (at their fields, and the RK4 cross-check's beside it), so the page's status line does not repeat them. */
export const reportsErrors = ["frf", "frfRk4"];
/** What this figure's own results are called in its error line. */
export const resultNames = { frf: "the frequency response", frfRk4: "the RK4 cross-check" };

/** The quick choices of driven wheels, each wheel with its phase (°), from the model's axles and sides. */
function patterns(model) {
  const at = (names, phase = () => 0) => Object.fromEntries(names.map((name, i) => [name, phase(name, i)]));
  const front = model.wheelsWhere({ axle: "front" });
  const frontRight = model.wheelsWhere({ axle: "front", side: "right" });
  return [
    { id: "paper", label: "Front right only (paper)", wheels: at(frontRight) },
    { id: "frontIn", label: "Both fronts in phase", wheels: at(front) },
    { id: "frontAnti", label: "Fronts opposite", wheels: at(front, (name) => (model.wheel(name).side === "right" ? 0 : 180)) },
    { id: "all", label: "All four in phase", wheels: at(model.wheelNames) },
    { id: "right", label: "Right side", wheels: at(model.wheelsWhere({ side: "right" })) },
  ];
}

const RK4_POINTS = 30;

function defaults(ui, model) {
  ui.drive ??= [model.wheelNames[0]];
  ui.wheels ??= defaultHarmonics(model.wheelNames);
  ui.xLog ??= false;
  ui.yLog ??= false;
  ui.showPhase ??= true;
  ui.rk4 ??= true;
  ui.fMax ??= 25;
  ui.quantity ??= "amplitude";
  ui.errors ??= {};
  return ui;
}

/** The frequency grid: even and logarithmic spacing merged, dense around each natural frequency. */
function frequencyGrid(fMax, modes) {
  const fMin = Math.min(0.1, fMax / 50);
  const points = [];
  const n = 360;
  for (let i = 0; i <= n; i += 1) points.push(fMin + ((fMax - fMin) * i) / n);
  for (let i = 0; i <= n; i += 1) points.push(fMin * (fMax / fMin) ** (i / n));
  for (const mode of modes || []) {
    const f = mode.frequencyHz;
    if (!(f > fMin && f < fMax)) continue;
    for (let k = -20; k <= 20; k += 1) points.push(f * (1 + k * 0.003));
  }
  const sorted = Float64Array.from(points.filter((f) => f >= fMin && f <= fMax)).sort();
  const unique = [];
  for (const f of sorted) if (!unique.length || f - unique[unique.length - 1] > 1e-9) unique.push(f);
  return unique;
}

function wheelOptions(ui, model) {
  const wheels = {};
  for (const wheel of model.wheelNames) if (ui.drive.includes(wheel)) wheels[wheel] = { amplitude: ui.wheels[wheel].amplitude, phaseDeg: ui.wheels[wheel].phaseDeg };
  return wheels;
}

/** This figure's own results: the exact response on a dense grid, and the paper's RK4 at a few points (slow). */
export const computations = {
  frf({ car, view, model, get }) {
    const ui = defaults(view, model);
    if (!ui.drive.length) return null;
    return car.frequencyResponse({ frequenciesHz: frequencyGrid(ui.fMax, get("modes")), wheels: wheelOptions(ui, model) });
  },
  frfRk4: Object.assign(({ car, view, model, params }) => {
    const ui = defaults(view, model);
    if (!ui.rk4 || !ui.drive.length) return null;
    const fMin = Math.max(0.3, ui.fMax / 60);
    const frequenciesHz = Array.from({ length: RK4_POINTS }, (_, i) => (ui.xLog ? fMin * (ui.fMax / fMin) ** (i / (RK4_POINTS - 1)) : fMin + ((ui.fMax - fMin) * i) / (RK4_POINTS - 1)));
    return { ...car.frequencyResponseRk4({ frequenciesHz, wheels: wheelOptions(ui, model) }), key: rk4Key(params, ui, model) };
  }, { deferred: true }),
};

/** What an RK4 result was computed for: it is shown only while these stay the same. */
function rk4Key(params, ui, model) {
  return JSON.stringify([params, wheelOptions(ui, model), ui.fMax, ui.xLog]);
}

/** The link keys this figure owns: the driven wheels, each wheel's amplitude (mm) and phase (°), the range and the axes. */
export function viewKeys(model) {
  const wheels = model.wheelNames;
  const harmonics = (view) => (view.wheels ??= defaultHarmonics(wheels));
  const choice = (key, values, fallback) => ({ rule: { values }, get: (view) => view[key], set: (view, v) => { view[key] = v; }, fallback });
  const scale = (key, fallback) => ({ rule: { values: ["lin", "log"] }, get: (view) => (view[key] === undefined ? undefined : view[key] ? "log" : "lin"), set: (view, v) => { view[key] = v === "log"; }, fallback });
  return {
    drive: { rule: { list: wheels }, get: (view) => view.drive, set: (view, v) => { view.drive = v; }, fallback: [wheels[0]] },
    // Each wheel's sine: an anti-phase pair excites roll; without its phases a link would show bounce.
    amp: {
      rule: { tuple: wheels.map(() => ({ number: true, min: 0, max: 10000 })) },
      get: (view) => view.wheels && wheels.map((w) => Number((view.wheels[w].amplitude * 1000).toPrecision(12))),
      set: (view, v) => { wheels.forEach((w, i) => { harmonics(view)[w].amplitude = v[i] / 1000; }); },
      fallback: wheels.map(() => 10),
    },
    phase: {
      rule: { tuple: wheels.map(() => ({ number: true, min: -1e6, max: 1e6 })) },
      get: (view) => view.wheels && wheels.map((w) => view.wheels[w].phaseDeg),
      set: (view, v) => { wheels.forEach((w, i) => { harmonics(view)[w].phaseDeg = v[i]; }); },
      fallback: wheels.map(() => 0),
    },
    fmax: { rule: { number: true, min: model.ranges.plotFrequencyHz.min, max: model.ranges.plotFrequencyHz.max }, get: (view) => view.fMax, set: (view, v) => { view.fMax = v; }, fallback: 25 },
    frfq: choice("quantity", ["amplitude", "magnitude"], "amplitude"),
    frfx: scale("xLog", "lin"),
    frfy: scale("yLog", "lin"),
  };
}

/**
 * The driven-wheel table: a check box, an amplitude (mm) and a phase (°) per wheel. `invalidate()`
 * recomputes, `redraw()` only shows a refused value's message. Returns { node, sync }.
 */
function wheelControls(model, ui, invalidate, redraw) {
  const rows = {};
  const body = el("tbody");
  const numberInput = (label) => el("input", { type: "number", step: "any", "aria-label": label, inputmode: "decimal" });
  /** Read a number field; refused text leaves a message under `key` and the value in effect. */
  const onNumber = (input, key, accept, message, apply) => input.addEventListener("input", () => {
    const value = Number(input.value);
    if (input.value.trim() === "" || !Number.isFinite(value) || !accept(value)) ui.errors[key] = message();
    else {
      delete ui.errors[key];
      apply(value);
      invalidate();
    }
    redraw();
  });
  for (const wheel of model.wheelNames) {
    const info = model.wheel(wheel);
    const checkId = uid(`drive-${wheel}`);
    const check = el("input", { type: "checkbox", id: checkId });
    const amplitude = numberInput(`${wheel} amplitude in millimetres`);
    amplitude.min = 0;
    const phase = numberInput(`${wheel} phase in degrees`);
    const error = el("span", { class: "field-error", role: "alert" });
    check.addEventListener("change", () => {
      ui.drive = model.wheelNames.filter((w) => rows[w].check.checked);
      invalidate();
    });
    onNumber(amplitude, `${wheel}.amplitude`, (v) => v >= 0, () => `${wheel} amplitude must be a number of at least 0 mm; the plot keeps ${fixed(ui.wheels[wheel].amplitude * 1000, 2)} mm.`, (v) => { ui.wheels[wheel].amplitude = v / 1000; });
    onNumber(phase, `${wheel}.phase`, () => true, () => `${wheel} phase must be a number of degrees; the plot keeps ${fixed(ui.wheels[wheel].phaseDeg, 1)}°.`, (v) => { ui.wheels[wheel].phaseDeg = v; });
    rows[wheel] = { check, amplitude, phase, error };
    body.append(el("tr", {},
      el("td", {}, check),
      el("th", { scope: "row" }, el("label", { for: checkId }, symbol(info.latex), " ", info.corner)),
      el("td", {}, amplitude),
      el("td", {}, phase),
      el("td", {}, error),
    ));
  }
  const node = el("table", { class: "wheel-table" },
    el("caption", { class: "visually-hidden" }, "Driven wheels, amplitude and phase"),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, el("span", { class: "visually-hidden" }, "Driven")), el("th", { scope: "col" }, "Wheel"), el("th", { scope: "col" }, "Amplitude (mm)"), el("th", { scope: "col" }, "Phase (°)"), el("th"))),
    body);
  const sync = () => {
    for (const wheel of model.wheelNames) {
      const row = rows[wheel];
      const [ampError, phaseError] = [ui.errors[`${wheel}.amplitude`], ui.errors[`${wheel}.phase`]];
      row.check.checked = ui.drive.includes(wheel);
      if (document.activeElement !== row.amplitude && !ampError) row.amplitude.value = inputValue(ui.wheels[wheel].amplitude * 1000);
      if (document.activeElement !== row.phase && !phaseError) row.phase.value = String(ui.wheels[wheel].phaseDeg);
      row.error.textContent = [ampError, phaseError].filter(Boolean).join(" ");
      row.amplitude.setAttribute("aria-invalid", String(Boolean(ampError)));
      row.phase.setAttribute("aria-invalid", String(Boolean(phaseError)));
    }
  };
  /** Where a solver refusal of `wheels.<wheel>.<key>` is shown: that wheel's row and input. */
  const fieldOf = (path) => {
    const [, wheel, key] = /^wheels\.([^.]+)\.(amplitude|phaseDeg)$/.exec(path ?? "") ?? [];
    const row = rows[wheel];
    if (!row) return null;
    return key === "amplitude" ? { input: row.amplitude, error: row.error, label: `${wheel} amplitude`, unit: "m" } : { input: row.phase, error: row.error, label: `${wheel} phase`, unit: "°" };
  };
  return { node, sync, fieldOf };
}

/** The quick choices of driven wheels (see patterns), each pressed while it is what is driven. */
function patternControls(model, ui, invalidate) {
  const buttons = patterns(model).map((pattern) => {
    const button = el("button", { type: "button", "aria-pressed": "false" }, pattern.label);
    button.addEventListener("click", () => {
      ui.drive = Object.keys(pattern.wheels);
      for (const [wheel, phaseDeg] of Object.entries(pattern.wheels)) ui.wheels[wheel].phaseDeg = phaseDeg;
      ui.errors = {};
      invalidate();
    });
    return [pattern, button];
  });
  const sync = () => {
    for (const [{ wheels }, button] of buttons) {
      const same = ui.drive.length === Object.keys(wheels).length &&
        Object.entries(wheels).every(([w, phase]) => ui.drive.includes(w) && ui.wheels[w].phaseDeg === phase) &&
        new Set(Object.keys(wheels).map((w) => ui.wheels[w].amplitude)).size === 1;
      button.setAttribute("aria-pressed", String(same));
    }
  };
  return { node: el("div", { class: "toolbar" }, buttons.map(([, b]) => b)), sync };
}

/** The axes, the quantity, the highest frequency (within `band`, the model's plot range) and what to show. `show(recompute)` redraws. */
function displayControls(ui, invalidate, show, band) {
  const segmented = (label, options, get, set) => {
    const buttons = options.map(([value, text]) => {
      const button = el("button", { type: "button", "aria-pressed": "false" }, text);
      button.addEventListener("click", () => { set(value); invalidate(); });
      return [value, button];
    });
    return {
      node: el("div", { class: "control" }, el("span", {}, label), el("div", { class: "segmented", role: "group", "aria-label": label }, buttons.map(([, b]) => b))),
      sync: () => buttons.forEach(([value, button]) => button.setAttribute("aria-pressed", String(get() === value))),
    };
  };
  const xAxis = segmented("Frequency axis", [[false, "Linear"], [true, "Log"]], () => ui.xLog, (v) => { ui.xLog = v; });
  const yAxis = segmented("Amplitude axis", [[false, "Linear"], [true, "Log"]], () => ui.yLog, (v) => { ui.yLog = v; });
  const quantity = segmented("Quantity", [["amplitude", "Nondimensional (eq. 24)"], ["magnitude", "Per metre of input"]], () => ui.quantity, (v) => { ui.quantity = v; });
  const errorId = uid("frf-fmax-error");
  const fMaxInput = el("input", { type: "number", min: band.min, max: band.max, step: "any", value: ui.fMax, "aria-describedby": errorId });
  const fMaxError = el("span", { class: "field-error", id: errorId, role: "alert" });
  fMaxInput.addEventListener("input", () => {
    const value = Number(fMaxInput.value);
    if (!(value >= band.min && value <= band.max)) ui.errors.fMax = `Highest frequency must be between ${band.min} and ${band.max} Hz; the plot keeps ${ui.fMax} Hz.`;
    else {
      delete ui.errors.fMax;
      ui.fMax = value;
      invalidate();
    }
    show(false);
  });
  const check = (label, key, recompute) => {
    const id = uid("frf-check");
    const input = el("input", { type: "checkbox", id, checked: ui[key] });
    input.addEventListener("change", () => {
      ui[key] = input.checked;
      show(recompute);
    });
    return el("label", { class: "inline-check", for: id }, input, label);
  };
  const node = el("div", { class: "controls" },
    xAxis.node, yAxis.node, quantity.node,
    el("label", { class: "control" }, el("span", {}, "Up to (Hz)"), fMaxInput, fMaxError),
    el("div", { class: "control" }, el("span", {}, "Show"), el("div", { class: "toolbar" },
      check("Phase plots", "showPhase", false), check(`RK4 cross-check (${RK4_POINTS} points, the paper's method)`, "rk4", true))),
  );
  const sync = () => {
    if (document.activeElement !== fMaxInput && !ui.errors.fMax) fMaxInput.value = String(ui.fMax);
    fMaxError.textContent = ui.errors.fMax || "";
    fMaxInput.setAttribute("aria-invalid", String(Boolean(ui.errors.fMax)));
    for (const control of [xAxis, yAxis, quantity]) control.sync();
  };
  /** The frequencies come from the highest frequency: a refusal of one is shown at that field. */
  const fieldOf = (path) => (/^frequenciesHz(\[\d+\])?$/.test(path ?? "") ? { input: fMaxInput, error: fMaxError, label: "Highest frequency" } : null);
  return { node, sync, fieldOf };
}

/** The response as a CSV file: each coordinate's nondimensional amplitude, phase and magnitude. */
function downloadCsv(result, driven, model, params) {
  const columns = [{ name: "frequency_Hz", values: result.frequencyHz }];
  for (const key of model.dofNames) {
    columns.push({ name: `${key}_amplitude_nondim`, values: result.amplitude[key] });
    columns.push({ name: `${key}_phase_deg`, values: result.phaseDeg[key] });
    columns.push({ name: `${key}_magnitude_per_m`, values: result.magnitude[key] });
  }
  const wheels = Object.entries(driven).map(([w, o]) => `${w}: ${o.amplitude} m at ${o.phaseDeg} deg`).join("; ");
  download("fullcar-frequency-response.csv", toCsv(columns, [
    "Full-car model, steady-state frequency response (nondimensional per eq. 24: x/ym, lambda*L2/ym, B*gamma/ym)",
    `driven wheels: ${wheels}; reference ${result.referenceWheel}, ym = ${result.referenceAmplitude} m`,
    parameterComment(params),
  ]));
}

/** The amplitude series of `keys`: nondimensional (eq. 24) or per metre of input. */
function seriesFor(model, keys, nondimensional) {
  return keys.map((key) => ({
    key,
    label: nondimensional ? model.dof(key).nondimensional : `${model.dof(key).plain} (${model.dof(key).unit}/m)`,
    color: model.colour(key),
  }));
}

/** A card's plot, made the first time it is drawn. */
function ensurePlot(card, options) {
  if (!card.plot) card.plot = createPlot(card.card, { syncKey: "frf", height: 240, xName: "f (Hz)", xFormat: (v) => `${fixed(v, 3)} Hz`, ...options });
  return card.plot;
}

/** The amplitude plots of each group, and (when shown) their phase plots. */
function drawPlots(results, result, { ui, model, params, amplitudeCards, phaseCards }) {
  const nondimensional = ui.quantity === "amplitude";
  const source = nondimensional ? result.amplitude : result.magnitude;
  const modes = results.modes || [];
  const markersFor = (group) => modes.filter((m) => m.group === group).map((m) => ({ x: m.frequencyHz, label: `${fixed(m.frequencyHz, 2)} Hz`, color: `--group${group}` }));
  const rk4 = results.frfRk4;
  const rk4Fresh = rk4 && rk4.key === rk4Key(params, ui, model);
  const overlaysFor = (keys) => (nondimensional && ui.rk4 && rk4Fresh ? keys.map((key) => ({ x: rk4.frequencyHz, y: rk4.amplitude[key], color: model.colour(key) })) : []);
  const yLabel = nondimensional ? "amplitude ÷ ym" : "amplitude per metre of input";
  for (const card of amplitudeCards) {
    const { group, dofs } = { group: card.group.group, dofs: card.group.dofs };
    ensurePlot(card, { xLabel: "frequency (Hz)", yLabel }).update({
      xLog: ui.xLog, yLog: ui.yLog, xLabel: "frequency (Hz)", yLabel, yZero: true,
      series: seriesFor(model, dofs, nondimensional), markers: markersFor(group), overlays: overlaysFor(dofs),
      ariaLabel: `Group ${group} amplitudes against frequency`,
      data: [result.frequencyHz, ...dofs.map((k) => source[k])],
    });
  }
  for (const card of phaseCards) {
    const { group, dofs } = { group: card.group.group, dofs: card.group.dofs };
    card.card.hidden = !ui.showPhase;
    if (!ui.showPhase) continue;
    ensurePlot(card, { xLabel: "frequency (Hz)", yLabel: "phase (°)", height: 170 }).update({
      xLog: ui.xLog, yLog: false, yRange: () => [-180, 180], ySplits: [-180, -90, 0, 90, 180], height: 170,
      series: dofs.map((k) => ({ key: k, label: model.dof(k).plain, color: model.colour(k), format: (v) => `${fixed(v, 1)}°` })),
      markers: markersFor(group),
      ariaLabel: `Group ${group} phase against frequency`,
      data: [result.frequencyHz, ...dofs.map((k) => result.phaseDeg[k])],
    });
  }
  // Groups that the chosen inputs cannot excite.
  const peaks = amplitudeCards.map((card) => Math.max(...card.group.dofs.map((k) => maxOf(source[k]))));
  amplitudeCards.forEach((card, i) => {
    const others = Math.max(1, ...peaks.filter((_, j) => j !== i));
    const other = amplitudeCards.find((c) => c !== card)?.group.group;
    const [inputs, part] = i === 0 ? ["opposite inputs on left and right", "sum"] : ["inputs equal on left and right", "difference"];
    card.quiet.textContent = peaks[i] < 1e-9 * others ? `Not excited: ${inputs} drive only group ${other} (their ${part} drives group ${card.group.group}).` : "";
  });
}

/** Mount the figure. */
export function mount(container, ctx) {
  const { model } = ctx;
  const ui = defaults(ctx.view, model);
  const root = el("div", { class: "frf" });
  const invalidate = () => ctx.setView({});
  let last = null; // the last response drawn (for the CSV)

  const wheels = wheelControls(model, ui, invalidate, () => ctx.requestUpdate());
  const choices = patternControls(model, ui, invalidate);
  const display = displayControls(ui, invalidate, (recompute) => (recompute ? ctx.setView({}) : ctx.requestUpdate()), model.ranges.plotFrequencyHz);
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  const rk4Status = el("span", { class: "note", "aria-live": "polite" });
  root.append(
    el("div", { class: "controls" },
      el("div", { class: "control" }, el("span", {}, "Driven wheels"), wheels.node),
      el("div", { class: "control" }, el("span", {}, "Quick choices"), choices.node),
    ),
    display.node,
  );

  const message = el("p", { class: "figure-error", role: "alert" });
  const grid = el("div", { class: "plot-grid" });
  const makeCard = (group, sub) => {
    const heading = el("h3", {}, el("span", { class: `group-chip g${group.group}` }, `Group ${group.group}`), el("span", { class: "sub" }, sub));
    const quiet = el("p", { class: "card-note" });
    const card = el("div", { class: "plot-card" }, heading, quiet);
    grid.append(card);
    return { card, heading, quiet, plot: null };
  };
  // Per group: an amplitude card, then (after all of them) a phase card.
  const amplitudeCards = model.groups.map((group) => ({ group, ...makeCard(group, `${group.name} — amplitude`) }));
  const phaseCards = model.groups.map((group) => ({ group, ...makeCard(group, "phase relative to the reference wheel (°)") }));
  const notes = el("div", { class: "note" });
  const peaks = el("div", { class: "table-wrap" });
  root.append(message, grid, el("div", { class: "toolbar" }, csvButton, rk4Status), notes, peaks);
  container.append(root);

  csvButton.addEventListener("click", () => {
    if (last) downloadCsv(last, wheelOptions(ui, model), model, ctx.params());
  });

  function update(results) {
    const result = results.frf;
    wheels.sync();
    choices.sync();
    display.sync();
    if (!ui.drive.length) {
      message.textContent = "Choose at least one driven wheel.";
      return;
    }
    // A solver refusal is shown at the field it names (a wheel's amplitude or phase, the frequency
    // range), as the transient panel does; one about the car as a whole above the plots.
    const refusal = results.errors.frf ? results.errorInfo.frf : null;
    const target = refusal && (wheels.fieldOf(refusal.field) ?? display.fieldOf(refusal.field));
    const kept = "The plot shows the last good response.";
    message.textContent = refusal && !target ? `${solverRefusal(refusal, { beyond: beyondRoadCars(model.parameters, ctx.params()) })} ${kept}` : "";
    if (target) {
      target.error.textContent = `${solverRefusal(refusal, { label: target.label, unit: target.unit })} ${kept}`;
      target.input.setAttribute("aria-invalid", "true");
    }
    if (!result) return;
    last = result;
    drawPlots(results, result, { ui, model, params: ctx.params(), amplitudeCards, phaseCards });
    rk4Status.textContent = rk4Summary(results, result, ui, model, ctx.params());
    notes.textContent = responseNotes(result);
    peaks.replaceChildren(peakTable(result, ui, model));
  }

  return {
    update,
    destroy() {
      for (const card of [...amplitudeCards, ...phaseCards]) card.plot?.destroy();
      root.remove();
    },
  };
}

/** How far the paper's RK4, integrated to steady state, lies from the exact response. */
function rk4Summary(results, result, ui, model, params) {
  const rk4 = results.frfRk4;
  const rk4Fresh = rk4 && rk4.key === rk4Key(params, ui, model);
  if (!ui.rk4) return "";
  if (results.errors.frfRk4 && !results.pending.frfRk4) {
    // The cross-check reads the same options: a refusal of the same field is the one already shown.
    const info = results.errorInfo.frfRk4;
    const same = results.errors.frf && info?.field === results.errorInfo.frf?.field;
    return same ? "The RK4 cross-check cannot run with these settings either." : `The RK4 cross-check cannot run: ${solverRefusal(info, { beyond: beyondRoadCars(model.parameters, params) })}`;
  }
  if (results.pending.frfRk4 || !rk4Fresh) return "Integrating the RK4 cross-check…";
  let worst = 0;
  for (const k of model.dofNames) {
    const peak = maxOf(result.amplitude[k]);
    if (!(peak > 1e-9)) continue;
    for (let i = 0; i < rk4.frequencyHz.length; i += 1) {
      const exact = interpolate(result.frequencyHz, result.amplitude[k], rk4.frequencyHz[i]);
      worst = Math.max(worst, Math.abs(rk4.amplitude[k][i] - exact) / peak);
    }
  }
  return `○ RK4 to steady state (the paper's method) at ${rk4.frequencyHz.length} frequencies: largest deviation from the exact solution ${fixed(worst * 100, 2)} % of each curve's peak.`;
}

/** Unbounded resonances and the reference amplitude. */
function responseNotes(result) {
  const lines = [];
  if (result.unbounded?.length) lines.push(`Without damping the response is unbounded at ${Array.from(result.unbounded, (f) => `${fixed(f, 3)} Hz`).join(", ")}.`);
  lines.push(`Reference amplitude ym = ${sig(result.referenceAmplitude * 1000, 3)} mm at ${result.referenceWheel}. Hover a plot to read values; drag across one to zoom, double-click to zoom out.`);
  return lines.join(" ");
}

/** Peak table: where each coordinate peaks, the paper's section-4 observations in numbers. */
function peakTable(result, ui, model) {
  const nondimensional = ui.quantity === "amplitude";
  const source = nondimensional ? result.amplitude : result.magnitude;
  const rows = model.dofNames.map((k) => {
    const values = source[k];
    let best = 0;
    for (let i = 1; i < values.length; i += 1) if (values[i] > values[best]) best = i;
    return el("tr", {}, el("th", { scope: "row" }, nondimensional ? model.dof(k).nondimensional : model.dof(k).plain), el("td", {}, sig(values[best], 4)), el("td", {}, `${fixed(result.frequencyHz[best], 3)} Hz`));
  });
  return el("table", { class: "data", style: { "max-width": "28rem" } },
    el("caption", { class: "caption", style: { "text-align": "left" } }, "Largest amplitude of each coordinate in the range shown"),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, "Coordinate"), el("th", { scope: "col" }, "Peak"), el("th", { scope: "col" }, "at"))),
    el("tbody", {}, rows));
}


/** The largest value of an array (without spreading a long array into arguments). */
function maxOf(values) {
  let best = -Infinity;
  for (const v of values) if (v > best) best = v;
  return best;
}

/** Linear interpolation of y(x) at x0 on an ascending grid. */
function interpolate(xs, ys, x0) {
  let lo = 0;
  let hi = xs.length - 1;
  if (x0 <= xs[0]) return ys[0];
  if (x0 >= xs[hi]) return ys[hi];
  while (hi - lo > 1) {
    const mid = (lo + hi) >> 1;
    if (xs[mid] <= x0) lo = mid;
    else hi = mid;
  }
  const t = (x0 - xs[lo]) / (xs[hi] - xs[lo]);
  return ys[lo] + t * (ys[hi] - ys[lo]);
}
