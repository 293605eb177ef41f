// Frequency response: choose the driven wheels (amplitude and phase each), read the steady-state
// amplitude and phase of every coordinate against frequency, nondimensional as in eq. (24):
// x/ym, λ·L2/ym, B·γ/ym, with ym the first driven wheel's amplitude. The natural frequencies are
// marked; the paper's own method, RK4 integrated to steady state, is overlaid as a cross-check.
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { fixed, sig, symbol } from "../lib/format.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { seriesVariable } from "../lib/theme.js";
import { WHEELS, defaultHarmonics } from "../lib/signals.js";

const GROUP1 = ["x1", "x2", "x3", "lambda"];
const GROUP2 = ["gamma1", "gamma2", "gamma"];
const TILDE = { x1: "x̃₁", x2: "x̃₂", x3: "x̃₃", lambda: "λ̃", gamma1: "γ̃₁", gamma2: "γ̃₂", gamma: "γ̃" };
const PLAIN = { x1: "x₁", x2: "x₂", x3: "x₃", lambda: "λ", gamma1: "γ₁", gamma2: "γ₂", gamma: "γ" };
const PHYSICAL_UNIT = { x1: "m/m", x2: "m/m", x3: "m/m", lambda: "rad/m", gamma1: "rad/m", gamma2: "rad/m", gamma: "rad/m" };

const PATTERNS = [
  { id: "paper", label: "Front right only (paper)", wheels: { y1: 0 } },
  { id: "frontIn", label: "Both fronts in phase", wheels: { y1: 0, y2: 0 } },
  { id: "frontAnti", label: "Fronts opposite", wheels: { y1: 0, y2: 180 } },
  { id: "all", label: "All four in phase", wheels: { y1: 0, y2: 0, y3: 0, y4: 0 } },
  { id: "right", label: "Right side", wheels: { y1: 0, y3: 0 } },
];

const RK4_POINTS = 30;

function defaults(ui) {
  ui.drive ??= ["y1"];
  ui.wheels ??= defaultHarmonics();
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

function wheelOptions(ui) {
  const wheels = {};
  for (const wheel of WHEELS) if (ui.drive.includes(wheel)) wheels[wheel] = { amplitude: ui.wheels[wheel].amplitude, phaseDeg: ui.wheels[wheel].phaseDeg };
  return wheels;
}

/** Results this figure adds to state.results. */
export const computations = {
  frf(state) {
    if (typeof state.fc.frequencyResponse !== "function") return null;
    const ui = defaults(state.ui.frf);
    if (!ui.drive.length) return null;
    const frequenciesHz = frequencyGrid(ui.fMax, state.results.modes ?? state.fc.naturalModes(state.params));
    return state.fc.frequencyResponse(state.params, { frequenciesHz, wheels: wheelOptions(ui) });
  },
  frfRk4: Object.assign((state) => {
    const ui = defaults(state.ui.frf);
    if (!ui.rk4 || !ui.drive.length || typeof state.fc.frequencyResponseRk4 !== "function") return null;
    const fMin = Math.max(0.3, ui.fMax / 60);
    const frequenciesHz = Array.from({ length: RK4_POINTS }, (_, i) => (ui.xLog ? fMin * (ui.fMax / fMin) ** (i / (RK4_POINTS - 1)) : fMin + ((ui.fMax - fMin) * i) / (RK4_POINTS - 1)));
    return { ...state.fc.frequencyResponseRk4(state.params, { frequenciesHz, wheels: wheelOptions(ui) }), key: rk4Key(state) };
  }, { deferred: true }),
};

function rk4Key(state) {
  const ui = state.ui.frf;
  return JSON.stringify([state.params, wheelOptions(ui), ui.fMax, ui.xLog]);
}

/** Mount the figure. */
export function mount(container, state) {
  const ui = defaults(state.ui.frf);
  const root = el("div", { class: "frf" });
  const invalidate = () => state.app.invalidate(["frf", "frfRk4"], "frf");

  // Driven wheels.
  const wheelRows = {};
  const wheelBody = el("tbody");
  for (const wheel of WHEELS) {
    const info = state.info.inputs.find((i) => i.name === wheel);
    const checkId = uid(`drive-${wheel}`);
    const check = el("input", { type: "checkbox", id: checkId });
    const amplitude = el("input", { type: "number", step: "any", min: 0, "aria-label": `${wheel} amplitude in millimetres`, inputmode: "decimal" });
    const phase = el("input", { type: "number", step: "any", "aria-label": `${wheel} phase in degrees`, inputmode: "decimal" });
    const error = el("span", { class: "field-error", role: "alert" });
    check.addEventListener("change", () => {
      ui.drive = WHEELS.filter((w) => wheelRows[w].check.checked);
      invalidate();
    });
    amplitude.addEventListener("input", () => {
      const value = Number(amplitude.value);
      if (amplitude.value.trim() === "" || !Number.isFinite(value) || value < 0) {
        ui.errors[`${wheel}.amplitude`] = `${wheel} amplitude must be a number ≥ 0 (mm); the plot keeps ${fixed(ui.wheels[wheel].amplitude * 1000, 2)} mm.`;
      } else {
        delete ui.errors[`${wheel}.amplitude`];
        ui.wheels[wheel].amplitude = value / 1000;
        invalidate();
      }
      state.app.redraw("frf");
    });
    phase.addEventListener("input", () => {
      const value = Number(phase.value);
      if (phase.value.trim() === "" || !Number.isFinite(value)) {
        ui.errors[`${wheel}.phase`] = `${wheel} phase must be a number of degrees; the plot keeps ${fixed(ui.wheels[wheel].phaseDeg, 1)}°.`;
      } else {
        delete ui.errors[`${wheel}.phase`];
        ui.wheels[wheel].phaseDeg = value;
        invalidate();
      }
      state.app.redraw("frf");
    });
    wheelRows[wheel] = { check, amplitude, phase, error };
    wheelBody.append(el("tr", {},
      el("td", {}, check),
      el("th", { scope: "row" }, el("label", { for: checkId }, symbol(info?.latex || wheel), " ", info?.corner || "")),
      el("td", {}, amplitude),
      el("td", {}, phase),
      el("td", {}, error),
    ));
  }
  const wheelTable = el("table", { class: "wheel-table" },
    el("caption", { class: "visually-hidden" }, "Driven wheels, amplitude and phase"),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, el("span", { class: "visually-hidden" }, "Driven")), el("th", { scope: "col" }, "Wheel"), el("th", { scope: "col" }, "Amplitude (mm)"), el("th", { scope: "col" }, "Phase (°)"), el("th"))),
    wheelBody);

  const patternButtons = PATTERNS.map((pattern) => {
    const button = el("button", { type: "button", "aria-pressed": "false" }, pattern.label);
    button.pattern = pattern;
    button.addEventListener("click", () => {
      ui.drive = Object.keys(pattern.wheels);
      for (const [wheel, phaseDeg] of Object.entries(pattern.wheels)) ui.wheels[wheel].phaseDeg = phaseDeg;
      ui.errors = {};
      invalidate();
    });
    return button;
  });

  // Display options.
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
  const fMaxInput = el("input", { type: "number", min: 1, max: 200, step: "any", value: ui.fMax, "aria-describedby": "frf-fmax-error" });
  const fMaxError = el("span", { class: "field-error", id: "frf-fmax-error", role: "alert" });
  fMaxInput.addEventListener("input", () => {
    const value = Number(fMaxInput.value);
    if (!(value >= 1 && value <= 200)) ui.errors.fMax = "Highest frequency must be between 1 and 200 Hz; the plot keeps " + ui.fMax + " Hz.";
    else {
      delete ui.errors.fMax;
      ui.fMax = value;
      invalidate();
    }
    state.app.redraw("frf");
  });
  const check = (label, key, results) => {
    const id = uid("frf-check");
    const input = el("input", { type: "checkbox", id, checked: ui[key] });
    input.addEventListener("change", () => { ui[key] = input.checked; state.app.invalidate(results, "frf"); });
    return { node: el("label", { class: "inline-check", for: id }, input, label), input };
  };
  const phaseCheck = check("Phase plots", "showPhase", []);
  const rk4Check = check(`RK4 cross-check (${RK4_POINTS} points, the paper's method)`, "rk4", ["frfRk4"]);
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  const rk4Status = el("span", { class: "note", "aria-live": "polite" });

  root.append(
    el("div", { class: "controls" },
      el("div", { class: "control" }, el("span", {}, "Driven wheels"), wheelTable),
      el("div", { class: "control" }, el("span", {}, "Quick choices"), el("div", { class: "toolbar" }, patternButtons)),
    ),
    el("div", { class: "controls" },
      xAxis.node, yAxis.node, quantity.node,
      el("label", { class: "control" }, el("span", {}, "Up to (Hz)"), fMaxInput, fMaxError),
      el("div", { class: "control" }, el("span", {}, "Show"), el("div", { class: "toolbar" }, phaseCheck.node, rk4Check.node)),
    ),
  );

  const message = el("p", { class: "figure-error", role: "alert" });
  const grid = el("div", { class: "plot-grid" });
  const cards = {};
  const makeCard = (key, title, sub) => {
    const heading = el("h3", {}, title, el("span", { class: "sub" }, sub));
    const quiet = el("p", { class: "card-note" });
    const card = el("div", { class: "plot-card" }, heading, quiet);
    grid.append(card);
    return { card, heading, quiet, plot: null };
  };
  cards.amp1 = makeCard("amp1", el("span", { class: "group-chip g1" }, "Group 1"), "bounce and pitch — amplitude");
  cards.amp2 = makeCard("amp2", el("span", { class: "group-chip g2" }, "Group 2"), "roll — amplitude");
  cards.ph1 = makeCard("ph1", el("span", { class: "group-chip g1" }, "Group 1"), "phase relative to the reference wheel (°)");
  cards.ph2 = makeCard("ph2", el("span", { class: "group-chip g2" }, "Group 2"), "phase relative to the reference wheel (°)");
  const notes = el("div", { class: "note" });
  const peaks = el("div", { class: "table-wrap" });
  root.append(message, grid, el("div", { class: "toolbar" }, csvButton, rk4Status), notes, peaks);
  container.append(root);

  const seriesFor = (keys, nondimensional) => keys.map((key) => ({
    key,
    label: nondimensional ? TILDE[key] : `${PLAIN[key]} (${PHYSICAL_UNIT[key]})`,
    color: seriesVariable[key],
  }));

  function ensurePlot(card, options) {
    if (!card.plot) card.plot = createPlot(card.card, { syncKey: "frf", height: 240, xName: "f (Hz)", xFormat: (v) => `${fixed(v, 3)} Hz`, ...options });
    return card.plot;
  }

  csvButton.addEventListener("click", () => {
    const result = state.results.frf;
    if (!result) return;
    const columns = [{ name: "frequency_Hz", values: result.frequencyHz }];
    for (const key of [...GROUP1, ...GROUP2]) {
      columns.push({ name: `${key}_amplitude_nondim`, values: result.amplitude[key] });
      columns.push({ name: `${key}_phase_deg`, values: result.phaseDeg[key] });
      columns.push({ name: `${key}_magnitude_per_m`, values: result.magnitude[key] });
    }
    const wheels = Object.entries(wheelOptions(ui)).map(([w, o]) => `${w}: ${o.amplitude} m at ${o.phaseDeg} deg`).join("; ");
    download("fullcar-frequency-response.csv", toCsv(columns, [
      "Full-car model, steady-state frequency response (nondimensional per eq. 24: x/ym, lambda*L2/ym, B*gamma/ym)",
      `driven wheels: ${wheels}; reference ${result.referenceWheel}, ym = ${result.referenceAmplitude} m`,
      parameterComment(state.params),
    ]));
  });

  function update(current) {
    const result = current.results.frf;
    for (const wheel of WHEELS) {
      const row = wheelRows[wheel];
      row.check.checked = ui.drive.includes(wheel);
      if (document.activeElement !== row.amplitude && !ui.errors[`${wheel}.amplitude`]) row.amplitude.value = String(Number((ui.wheels[wheel].amplitude * 1000).toPrecision(6)));
      if (document.activeElement !== row.phase && !ui.errors[`${wheel}.phase`]) row.phase.value = String(ui.wheels[wheel].phaseDeg);
      const errorText = [ui.errors[`${wheel}.amplitude`], ui.errors[`${wheel}.phase`]].filter(Boolean).join(" ");
      row.error.textContent = errorText;
      row.amplitude.setAttribute("aria-invalid", String(Boolean(ui.errors[`${wheel}.amplitude`])));
      row.phase.setAttribute("aria-invalid", String(Boolean(ui.errors[`${wheel}.phase`])));
    }
    if (document.activeElement !== fMaxInput && !ui.errors.fMax) fMaxInput.value = String(ui.fMax);
    fMaxError.textContent = ui.errors.fMax || "";
    fMaxInput.setAttribute("aria-invalid", String(Boolean(ui.errors.fMax)));
    for (const control of [xAxis, yAxis, quantity]) control.sync();
    for (const button of patternButtons) {
      const wheels = button.pattern.wheels;
      const same = ui.drive.length === Object.keys(wheels).length &&
        Object.entries(wheels).every(([w, phase]) => ui.drive.includes(w) && ui.wheels[w].phaseDeg === phase) &&
        new Set(Object.keys(wheels).map((w) => ui.wheels[w].amplitude)).size === 1;
      button.setAttribute("aria-pressed", String(same));
    }

    if (typeof current.fc.frequencyResponse !== "function") {
      message.textContent = "The frequency response needs a newer solver build (frequencyResponse is not in this wasm module yet).";
      return;
    }
    if (!ui.drive.length) {
      message.textContent = "Choose at least one driven wheel.";
      return;
    }
    message.textContent = current.errors.frf ? `The solver refused these settings: ${current.errors.frf}. The plot shows the last good response.` : "";
    if (!result) return;

    const nondimensional = ui.quantity === "amplitude";
    const source = nondimensional ? result.amplitude : result.magnitude;
    const modes = current.results.modes || [];
    const markersFor = (group) => modes.filter((m) => m.group === group).map((m) => ({ x: m.frequencyHz, label: `${fixed(m.frequencyHz, 2)} Hz`, color: `--group${group}` }));
    const rk4 = current.results.frfRk4;
    const rk4Fresh = rk4 && rk4.key === rk4Key(current);
    const overlaysFor = (keys) => (nondimensional && ui.rk4 && rk4Fresh ? keys.map((key) => ({ x: rk4.frequencyHz, y: rk4.amplitude[key], color: seriesVariable[key] })) : []);
    const yLabel = nondimensional ? "amplitude ÷ ym" : "amplitude per metre of input";

    ensurePlot(cards.amp1, { xLabel: "frequency (Hz)", yLabel }).update({
      xLog: ui.xLog, yLog: ui.yLog, xLabel: "frequency (Hz)", yLabel, yZero: true,
      series: seriesFor(GROUP1, nondimensional), markers: markersFor(1), overlays: overlaysFor(GROUP1),
      ariaLabel: "Group 1 amplitudes against frequency",
      data: [result.frequencyHz, ...GROUP1.map((k) => source[k])],
    });
    ensurePlot(cards.amp2, { xLabel: "frequency (Hz)", yLabel }).update({
      xLog: ui.xLog, yLog: ui.yLog, xLabel: "frequency (Hz)", yLabel, yZero: true,
      series: seriesFor(GROUP2, nondimensional), markers: markersFor(2), overlays: overlaysFor(GROUP2),
      ariaLabel: "Group 2 amplitudes against frequency",
      data: [result.frequencyHz, ...GROUP2.map((k) => source[k])],
    });
    for (const [key, keys, group] of [["ph1", GROUP1, 1], ["ph2", GROUP2, 2]]) {
      const card = cards[key];
      card.card.hidden = !ui.showPhase;
      if (!ui.showPhase) continue;
      ensurePlot(card, { xLabel: "frequency (Hz)", yLabel: "phase (°)", height: 170 }).update({
        xLog: ui.xLog, yLog: false, yRange: () => [-180, 180], ySplits: [-180, -90, 0, 90, 180], height: 170,
        series: keys.map((k) => ({ key: k, label: PLAIN[k], color: seriesVariable[k], format: (v) => `${fixed(v, 1)}°` })),
        markers: markersFor(group),
        ariaLabel: `Group ${group} phase against frequency`,
        data: [result.frequencyHz, ...keys.map((k) => result.phaseDeg[k])],
      });
    }

    if (!ui.rk4) rk4Status.textContent = "";
    else if (current.errors.frfRk4 && !current.pending.frfRk4) rk4Status.textContent = "The RK4 cross-check cannot run for this car (see the message above).";
    else if (current.pending.frfRk4 || !rk4Fresh) rk4Status.textContent = "Integrating the RK4 cross-check…";
    else if (rk4) {
      let worst = 0;
      for (const k of [...GROUP1, ...GROUP2]) {
        const peak = maxOf(result.amplitude[k]);
        if (!(peak > 1e-9)) continue;
        for (let i = 0; i < rk4.frequencyHz.length; i += 1) {
          const exact = interpolate(result.frequencyHz, result.amplitude[k], rk4.frequencyHz[i]);
          worst = Math.max(worst, Math.abs(rk4.amplitude[k][i] - exact) / peak);
        }
      }
      rk4Status.textContent = `○ RK4 to steady state (the paper's method) at ${rk4.frequencyHz.length} frequencies: largest deviation from the exact solution ${fixed(worst * 100, 2)} % of each curve's peak.`;
    }

    // Notes: unbounded resonances and groups that the chosen inputs cannot excite.
    const lines = [];
    if (result.unbounded?.length) lines.push(`Without damping the response is unbounded at ${Array.from(result.unbounded, (f) => `${fixed(f, 3)} Hz`).join(", ")}.`);
    const max = (keys) => Math.max(...keys.map((k) => maxOf(source[k])));
    const quiet2 = max(GROUP2) < 1e-9 * Math.max(1, max(GROUP1));
    const quiet1 = max(GROUP1) < 1e-9 * Math.max(1, max(GROUP2));
    cards.amp2.quiet.textContent = quiet2 ? "Not excited: inputs equal on left and right drive only group 1 (their difference drives group 2)." : "";
    cards.amp1.quiet.textContent = quiet1 ? "Not excited: opposite inputs on left and right drive only group 2 (their sum drives group 1)." : "";
    lines.push(`Reference amplitude ym = ${sig(result.referenceAmplitude * 1000, 3)} mm at ${result.referenceWheel}. Hover a plot to read values; drag across one to zoom, double-click to zoom out.`);
    notes.textContent = lines.join(" ");

    // Peak table: where each coordinate peaks, the paper's section-4 observations in numbers.
    const rows = [...GROUP1, ...GROUP2].map((k) => {
      const values = source[k];
      let best = 0;
      for (let i = 1; i < values.length; i += 1) if (values[i] > values[best]) best = i;
      return el("tr", {}, el("th", { scope: "row" }, nondimensional ? TILDE[k] : PLAIN[k]), el("td", {}, sig(values[best], 4)), el("td", {}, `${fixed(result.frequencyHz[best], 3)} Hz`));
    });
    peaks.replaceChildren(el("table", { class: "data", style: { "max-width": "28rem" } },
      el("caption", { class: "caption", style: { "text-align": "left" } }, "Largest amplitude of each coordinate in the range shown"),
      el("thead", {}, el("tr", {}, el("th", { scope: "col" }, "Coordinate"), el("th", { scope: "col" }, "Peak"), el("th", { scope: "col" }, "at"))),
      el("tbody", {}, rows)));
  }

  return {
    update,
    destroy() {
      for (const card of Object.values(cards)) card.plot?.destroy();
      root.remove();
    },
  };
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
