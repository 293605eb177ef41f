// Road-speed view: a sinusoidal road of wavelength L driven at speed V excites the car at f = V/L
// (eq. 21); the rear wheels meet the same crest a wheelbase later. The amplitude of each coordinate
// is plotted against speed in km/h, with the speeds at which the excitation meets a natural
// frequency (critical speeds) marked.
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { fixed, sig, kmhPerMps } from "../lib/format.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { SPEED_KMH } from "../lib/signals.js";

export const id = "road";
export const title = "Driving over a wavy road";
export const needs = ["road", "modes"];
/** What this figure's own results are called in its error line. */
export const resultNames = { road: "the road-speed response" };

const TRACKS = [
  ["inPhase", "Both tracks in phase", "Left and right wheels meet the same crests: only bounce and pitch (group 1) are excited."],
  ["antiPhase", "Tracks in anti-phase", "Left crests meet right troughs: only roll (group 2) is excited."],
  ["rightOnly", "Right track only", "Only the right wheels see the waves: both groups respond, each to half the input."],
];

function defaults(ui) {
  ui.wavelength ??= 10;
  ui.tracks ??= "inPhase";
  ui.maxKmh ??= 200;
  ui.amplitude ??= 0.01;
  ui.errors ??= {};
  return ui;
}

function speedGrid(maxKmh, criticalMps) {
  const maxMps = maxKmh / kmhPerMps;
  const points = [];
  const n = 500;
  for (let i = 0; i <= n; i += 1) points.push((maxMps * (i + 0.2)) / (n + 0.2));
  for (const v of criticalMps) {
    if (!(v > 0 && v < maxMps)) continue;
    for (let k = -15; k <= 15; k += 1) points.push(v * (1 + k * 0.004));
  }
  const sorted = Float64Array.from(points.filter((v) => v > 0 && v <= maxMps)).sort();
  return Array.from(sorted).filter((v, i, a) => i === 0 || v - a[i - 1] > 1e-9);
}

/** This figure's own result: the response over a grid of speeds, dense near the critical ones. */
export const computations = {
  road({ car, view, get }) {
    const ui = defaults(view);
    const critical = get("modes").map((m) => m.frequencyHz * ui.wavelength);
    return car.roadSpeedResponse({ wavelength: ui.wavelength, speedsMps: speedGrid(ui.maxKmh, critical), amplitude: ui.amplitude, tracks: ui.tracks });
  },
};

/** The link keys this figure owns. */
export const viewKeys = {
  wavelength: { rule: { number: true, min: 0.01, max: 1000 }, get: (view) => view.wavelength, set: (view, v) => { view.wavelength = v; }, fallback: 10 },
  tracks: { rule: { values: TRACKS.map(([value]) => value) }, get: (view) => view.tracks, set: (view, v) => { view.tracks = v; }, fallback: "inPhase" },
};

/** The figure's controls: the wavelength (a field and a log slider), the tracks and the top speed; sync() shows the view. */
function roadControls(ui, ctx, invalidate) {
  const wavelengthId = uid("wavelength");
  const wavelength = el("input", { type: "number", id: wavelengthId, min: 0.1, max: 1000, step: "any", "aria-describedby": `${wavelengthId}-error` });
  const wavelengthSlider = el("input", { type: "range", min: 0, max: 1000, step: 1, "aria-label": "Wavelength (slider, logarithmic from 0.5 to 100 m)" });
  const wavelengthError = el("span", { class: "field-error", id: `${wavelengthId}-error`, role: "alert" });
  const toSlider = (L) => Math.round(((Math.log(L) - Math.log(0.5)) / (Math.log(100) - Math.log(0.5))) * 1000);
  const fromSlider = (s) => Number((0.5 * (100 / 0.5) ** (s / 1000)).toPrecision(3));
  const setWavelength = (value, fromText) => {
    if (!(value >= 0.1 && value <= 1000)) {
      ui.errors.wavelength = `Wavelength L must be a number from 0.1 to 1000 m; the plot keeps L = ${ui.wavelength} m.`;
    } else {
      delete ui.errors.wavelength;
      ui.wavelength = value;
      if (!fromText) wavelength.value = String(value);
      invalidate();
    }
    ctx.requestUpdate();
  };
  wavelength.addEventListener("input", () => setWavelength(wavelength.value.trim() === "" ? NaN : Number(wavelength.value), true));
  wavelengthSlider.addEventListener("input", () => setWavelength(fromSlider(Number(wavelengthSlider.value)), false));

  const maxId = uid("maxkmh");
  const maxSpeed = el("input", { type: "number", id: maxId, min: 10, max: SPEED_KMH.max, step: "any", value: ui.maxKmh, "aria-describedby": `${maxId}-error` });
  const maxError = el("span", { class: "field-error", id: `${maxId}-error`, role: "alert" });
  maxSpeed.addEventListener("input", () => {
    const value = Number(maxSpeed.value);
    if (!(value >= 10 && value <= SPEED_KMH.max)) ui.errors.maxKmh = `Top speed must be from 10 to ${SPEED_KMH.max} km/h; the plot keeps ${ui.maxKmh} km/h.`;
    else {
      delete ui.errors.maxKmh;
      ui.maxKmh = value;
      invalidate();
    }
    ctx.requestUpdate();
  });

  const trackButtons = TRACKS.map(([value, label]) => {
    const button = el("button", { type: "button", "aria-pressed": "false" }, label);
    button.addEventListener("click", () => { ui.tracks = value; invalidate(); });
    return [value, button];
  });
  const node = el("div", { class: "controls" },
    el("div", { class: "control" }, el("label", { for: wavelengthId }, "Wavelength L (m)"), el("div", { class: "toolbar" }, wavelength, el("span", { style: { width: "10rem", display: "inline-block" } }, wavelengthSlider)), wavelengthError),
    el("div", { class: "control" }, el("span", {}, "Tracks"), el("div", { class: "segmented", role: "group", "aria-label": "Tracks" }, trackButtons.map(([, b]) => b))),
    el("div", { class: "control" }, el("label", { for: maxId }, "Top speed (km/h)"), maxSpeed, maxError),
   );
  const sync = () => {
    if (document.activeElement !== wavelength && !ui.errors.wavelength) wavelength.value = String(ui.wavelength);
    if (document.activeElement !== wavelengthSlider) wavelengthSlider.value = String(toSlider(ui.wavelength));
    wavelengthError.textContent = ui.errors.wavelength || "";
    wavelength.setAttribute("aria-invalid", String(Boolean(ui.errors.wavelength)));
    maxError.textContent = ui.errors.maxKmh || "";
    maxSpeed.setAttribute("aria-invalid", String(Boolean(ui.errors.maxKmh)));
    for (const [value, button] of trackButtons) button.setAttribute("aria-pressed", String(ui.tracks === value));
  };
  return { node, sync };
}

/** The critical speeds V = f·L (eq. 21) of every mode, those beyond the top speed greyed. */
function criticalSpeedTable(result, ui) {
  const body = el("tbody");
  for (const c of result.criticalSpeeds) {
    const speed = c.speedMps * kmhPerMps;
    body.append(el("tr", { class: speed > ui.maxKmh ? "muted" : "" },
      el("td", { class: "mode-label" }, el("span", { class: `group-chip g${c.group}` }, c.id), ` ${c.label.slice(c.id.length + 1)}`),
      el("td", {}, `${fixed(c.frequencyHz, 3)} Hz`),
      el("td", {}, `${sig(speed, 3)} km/h`),
      el("td", {}, `${sig(c.speedMps, 3)} m/s`)));
  }
  return el("table", { class: "data", style: { "max-width": "34rem" } },
    el("caption", { class: "caption", style: { "text-align": "left" } }, `Critical speeds V = f·L for L = ${ui.wavelength} m (eq. 21)`),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, "Mode"), el("th", { scope: "col" }, "Natural frequency"), el("th", { scope: "col" }, "Critical speed"), el("th", { scope: "col" }, "(SI)"))),
    body);
}

/** The response against speed as CSV. */
function roadCsv(result, ui, model, params) {
  const columns = [
    { name: "speed_kmh", values: Array.from(result.speedMps, (v) => v * kmhPerMps) },
    { name: "speed_mps", values: result.speedMps },
    { name: "frequency_Hz", values: result.frequencyHz },
    ...model.dofNames.map((k) => ({ name: `${k}_amplitude_nondim`, values: result.amplitude[k] })),
  ];
  return toCsv(columns, [`Full-car model on a sinusoidal road: wavelength ${ui.wavelength} m, tracks ${ui.tracks}`, parameterComment(params)]);
}

/** Mount the figure. */
export function mount(container, ctx) {
  const { model } = ctx;
  const ui = defaults(ctx.view);
  const root = el("div", { class: "road" });
  const invalidate = () => ctx.setView({});
  let last = null; // the last results drawn (for the CSV)

  const controls = roadControls(ui, ctx, invalidate);
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  root.append(controls.node);
  const trackNote = el("p", { class: "note" });
  const message = el("p", { class: "figure-error", role: "alert" });
  const grid = el("div", { class: "plot-grid" });
  const tableHost = el("div", { class: "table-wrap" });
  root.append(trackNote, message, grid, el("div", { class: "toolbar" }, csvButton), tableHost);
  container.append(root);

  // One plot per group of coordinates (the groups never exchange energy).
  const common = { syncKey: "road", height: 240, xLabel: "speed (km/h)", yLabel: "amplitude ÷ road amplitude", xName: "V (km/h)", xFormat: (v) => `${fixed(v, 1)} km/h`, yZero: true };
  const cards = model.groups.map((group) => {
    const quiet = el("p", { class: "card-note" });
    const card = el("div", { class: "plot-card" }, el("h3", {}, el("span", { class: `group-chip g${group.group}` }, `Group ${group.group}`), el("span", { class: "sub" }, `${group.name} against speed`)), quiet);
    grid.append(card);
    const series = group.dofs.map((k) => ({ key: k, label: model.dof(k).nondimensional, color: model.colour(k) }));
    return { group, quiet, plot: createPlot(card, { ...common, series }) };
  });

  csvButton.addEventListener("click", () => {
    if (last) download("fullcar-road-speed.csv", roadCsv(last, ui, model, ctx.params()));
  });

  function update(results) {
    controls.sync();
    message.textContent = results.errors.road ? `The solver refused these settings: ${results.errors.road}. The plot shows the last good response.` : "";
    const result = results.road;
    if (!result) return;
    last = result;
    const kmh = Array.from(result.speedMps, (v) => v * kmhPerMps);
    const inRange = result.criticalSpeeds.filter((c) => c.speedMps * kmhPerMps <= ui.maxKmh);
    const markers = (group) => inRange.filter((c) => c.group === group).map((c) => ({ x: c.speedMps * kmhPerMps, label: `${fixed(c.speedMps * kmhPerMps, 0)} km/h`, color: `--group${group}` }));
    const peak = (keys) => Math.max(0, ...keys.map((k) => Math.max(...result.amplitude[k])));
    const peaks = cards.map(({ group }) => peak(group.dofs));
    cards.forEach(({ group, plot, quiet }, i) => {
      plot.update({ data: [kmh, ...group.dofs.map((k) => result.amplitude[k])], markers: markers(group.group), ariaLabel: `Group ${group.group} amplitudes against speed` });
      const others = Math.max(1, ...peaks.filter((_, j) => j !== i));
      quiet.textContent = peaks[i] < 1e-9 * others ? `Not excited: ${i === 0 ? "opposite inputs on the two tracks cancel in" : "equal inputs on the two tracks cannot drive"} ${group.name}.` : "";
    });
    const lag = Number.isFinite(result.rearLagDeg) ? ` The rear wheels meet each crest (L₁ + L₂)/V later, a phase lag of ${fixed(result.rearLagDeg, 0)}° at this wavelength — the same at every speed, so some modes are excited more than others.` : "";
    trackNote.textContent = `${TRACKS.find(([v]) => v === ui.tracks)?.[2] ?? ""}${lag}`;

    tableHost.replaceChildren(criticalSpeedTable(result, ui));
  }

  return {
    update,
    destroy() {
      for (const { plot } of cards) plot.destroy();
      root.remove();
    },
  };
}
