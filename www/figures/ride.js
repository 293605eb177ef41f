// Ride on a rough road, in the frequency domain: an ISO 8608 road driven at a speed V is a random
// input whose PSD G(f) = Gd(f/V)/V reaches every wheel (the rear ones a wheelbase later); each
// response's PSD is |H(f)|²·G(f), and its integral is the response's mean square. The panel shows
// the PSDs, the RMS table with the ISO 2631-1 comfort band and the wheel-lift probability, the
// same measures against speed, and a time-domain run on the same road class as a cross-check.
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { fixed, sig, percent, formatNumber, kmhPerMps } from "../lib/format.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { ROAD_CLASSES, SPEED_KMH, SPEED_RULE, roadClassName } from "../lib/signals.js";
import { solverRefusal } from "../lib/messages.js";

export const id = "ride";
export const title = "Ride on a rough road";
export const needs = ["modes", "ride", "rideSpeed", "rideCheck"];
/** What this figure's own results are called in its error line. */
export const resultNames = { ride: "the ride spectrum", rideSpeed: "the ride against speed", rideCheck: "the time-domain cross-check" };

/** Speeds of the sweep, km/h (10–150, as a road test would drive). */
const SWEEP_KMH = Array.from({ length: 29 }, (_, i) => 10 + 5 * i);
/** Duration and step of the time-domain cross-check. */
const CHECK_DURATION = 60;
const CHECK_STEP = 0.002;

const QUANTITIES = [
  ["acceleration", "Body acceleration (unweighted and Wk)"],
  ["travel", "Suspension travel at each corner"],
  ["tyre", "Dynamic tyre load at each wheel"],
  ["group1", "Bounce and pitch coordinates"],
  ["group2", "Roll coordinates"],
];

function defaults(view) {
  view.roadClass ??= "C";
  view.speedKmh ??= 72;
  view.tracks ??= "independent";
  view.quantity ??= "acceleration";
  view.errors ??= {};
  return view;
}

const roadOptions = (view) => ({ roadClass: view.roadClass, tracks: view.tracks });

/** What each of the model's track relations (modelInfo().roads.trackModels) is called on the buttons. */
const TRACK_LABELS = { independent: "Independent tracks", identical: "Same road both sides", coherent: "Coherent tracks" };

/** This figure's results: the spectrum at the chosen speed, the sweep, and the time-domain check. */
export const computations = {
  ride: ({ car, view }) => car.rideSpectrum({ ...roadOptions(defaults(view)), speedMps: view.speedKmh / kmhPerMps }),
  rideSpeed: ({ car, view }) => car.rideVsSpeed({ ...roadOptions(defaults(view)), speedsMps: SWEEP_KMH.map((v) => v / kmhPerMps) }),
  rideCheck: Object.assign(({ car, view, get }) => {
    const v = defaults(view);
    const speed = v.speedKmh / kmhPerMps;
    // A generated road whose tracks relate as the spectrum's do, and the same measures in the
    // frequency domain over the band of frequencies the generated road covers at this speed.
    const run = car.transientResponse({ duration: CHECK_DURATION, timeStep: CHECK_STEP, method: "exact", road: { kind: "iso8608", roadClass: v.roadClass, speed, seed: 1, tracks: v.tracks }, outputs: [] }); // the ride measures only
    const spectrum = car.rideSpectrum({ roadClass: v.roadClass, tracks: v.tracks, speedMps: speed, bandHz: get("ride").generatedRoadBandHz });
    return { ride: run.ride, spectrum, speed, roadClass: v.roadClass, tracks: v.tracks };
  }, { deferred: true }),
};

/** The link keys this figure owns; the tracks' relations are the model's. */
export function viewKeys(model) {
  return {
    rideclass: { rule: { values: ROAD_CLASSES }, get: (view) => view.roadClass, set: (view, v) => { view.roadClass = v; }, fallback: "C" },
    ridekmh: { rule: SPEED_RULE, get: (view) => view.speedKmh, set: (view, v) => { view.speedKmh = v; }, fallback: 72 },
    ridetracks: { rule: { values: [...model.info.roads.trackModels] }, get: (view) => view.tracks, set: (view, v) => { view.tracks = v; }, fallback: "independent" },
    rideq: { rule: { values: QUANTITIES.map(([v]) => v) }, get: (view) => view.quantity, set: (view, v) => { view.quantity = v; }, fallback: "acceleration" },
  };
}

/** ∫ y dx by the trapezoid rule on the grid (for the cross-check's error estimate). */
function trapezoid(x, y) {
  let s = 0;
  for (let i = 1; i < x.length; i += 1) s += 0.5 * (x[i] - x[i - 1]) * (y[i] + y[i - 1]);
  return s;
}

/**
 * The expected relative scatter of an RMS measured over a record of T seconds of a Gaussian
 * process with one-sided PSD S(f): var(mean square) ≈ (1/T)·∫S² df, so
 * σ(RMS)/RMS ≈ ½·√(∫S² df / T) / ∫S df (Bendat & Piersol, Random Data, §8.2).
 */
function rmsScatter(frequency, psd, duration) {
  const mean = trapezoid(frequency, psd);
  const square = trapezoid(frequency, Array.from(psd, (s) => s * s));
  return mean > 0 ? 0.5 * Math.sqrt(square / duration) / mean : 0;
}

/** What the tracks' relation does to the roll input, in a sentence. */
function tracksSentence(tracks, preset) {
  const roll = "Long waves lift both sides together, short ones do not: the roll input falls as the coherence rises, from independent tracks (the most roll) to the same road both sides (none).";
  if (tracks === "coherent") return `Coherent tracks share their long waves and not their short ones, by Project Chrono's coherence model (class ${preset} preset) for this car's track width. ${roll}`;
  if (tracks === "identical") return `The same road under both sides lifts both wheels of an axle together: it excites no roll. ${roll}`;
  return `Independent tracks are unrelated: a wave under one side meets none under the other, which rolls the car most. ${roll}`;
}

/** The panel's controls: the road class, the speed (a field and a slider), the tracks and the spectrum shown; sync() shows the view. */
function rideControls(model, view, ctx) {
  const classId = uid("rideclass");
  const classSelect = el("select", { id: classId }, ROAD_CLASSES.map((c) => el("option", { value: c }, roadClassName(c))));
  classSelect.addEventListener("change", () => ctx.setView({ roadClass: classSelect.value }));

  const speedId = uid("ridespeed");
  const speed = el("input", { type: "number", id: speedId, min: SPEED_KMH.min, max: SPEED_KMH.max, step: "any", "aria-describedby": `${speedId}-error` });
  const speedSlider = el("input", { type: "range", min: 10, max: 150, step: 1, "aria-label": "Speed (slider, 10 to 150 km/h)" });
  const speedError = el("span", { class: "field-error", id: `${speedId}-error`, role: "alert" });
  const setSpeed = (value, fromText) => {
    if (!(value >= SPEED_KMH.min && value <= SPEED_KMH.max)) {
      view.errors.speed = `Speed must be a number from ${SPEED_KMH.min} to ${SPEED_KMH.max} km/h; the panel keeps ${view.speedKmh} km/h.`;
      ctx.requestUpdate();
      return;
    }
    delete view.errors.speed;
    if (!fromText) speed.value = String(value);
    ctx.setView({ speedKmh: value });
  };
  speed.addEventListener("change", () => setSpeed(speed.value.trim() === "" ? NaN : Number(speed.value), true));
  speed.addEventListener("keydown", (event) => { if (event.key === "Enter") setSpeed(Number(speed.value), true); });
  speedSlider.addEventListener("input", () => setSpeed(Number(speedSlider.value), false));

  const { trackModels, defaultCoherence } = model.info.roads;
  const trackButtons = trackModels.map((value) => {
    const label = value === "coherent" ? `${TRACK_LABELS[value]} (class ${defaultCoherence} preset)` : TRACK_LABELS[value] ?? value;
    const button = el("button", { type: "button", "aria-pressed": "false" }, label);
    button.addEventListener("click", () => ctx.setView({ tracks: value }));
    return [value, button];
  });
  const tracksNote = el("p", { class: "note ride-tracks-note" });
  const quantityId = uid("rideq");
  const quantitySelect = el("select", { id: quantityId }, QUANTITIES.map(([value, label]) => el("option", { value }, label)));
  quantitySelect.addEventListener("change", () => ctx.setView({ quantity: quantitySelect.value }));
  const node = el("div", { class: "controls" },
    el("div", { class: "control" }, el("label", { for: classId }, "ISO 8608 road class"), classSelect),
    el("div", { class: "control" }, el("label", { for: speedId }, "Speed (km/h)"), el("div", { class: "toolbar" }, speed, el("span", { style: { width: "10rem", display: "inline-block" } }, speedSlider)), speedError),
    el("div", { class: "control" }, el("span", {}, "Left and right"), el("div", { class: "segmented", role: "group", "aria-label": "Left and right tracks" }, trackButtons.map(([, b]) => b))),
    el("div", { class: "control" }, el("label", { for: quantityId }, "Response spectrum"), quantitySelect),
  );
  const sync = () => {
    classSelect.value = view.roadClass;
    quantitySelect.value = view.quantity;
    if (document.activeElement !== speed && !view.errors.speed) speed.value = String(view.speedKmh);
    if (document.activeElement !== speedSlider) speedSlider.value = String(Math.min(150, Math.max(10, view.speedKmh)));
    speedError.textContent = view.errors.speed || "";
    speed.setAttribute("aria-invalid", String(Boolean(view.errors.speed)));
    for (const [value, button] of trackButtons) button.setAttribute("aria-pressed", String(view.tracks === value));
    tracksNote.textContent = tracksSentence(view.tracks, defaultCoherence);
  };
  return { node, tracksNote, sync };
}

/** The response series of the chosen kind: [{ key, label, colour, values }], with the y label. */
function responseSeries(result, view, model) {
  const psd = result.psd;
  const wheels = model.wheels;
  switch (view.quantity) {
    case "travel":
      return { yLabel: "travel PSD (m²/Hz)", series: wheels.map((w) => ({ key: w.name, label: `s at ${w.short}`, color: model.colour(w.name), values: psd.suspensionTravel[w.name] })) };
    case "tyre":
      return { yLabel: "tyre load PSD (N²/Hz)", series: wheels.map((w) => ({ key: w.name, label: `F at ${w.short}`, color: model.colour(w.name), values: psd.tyreLoad[w.name] })) };
    case "group1":
    case "group2": {
      const group = model.group(view.quantity === "group1" ? 1 : 2);
      return { yLabel: "PSD (m²/Hz or rad²/Hz)", series: (group?.dofs ?? []).map((name) => ({ key: name, label: model.dof(name).plain, color: model.colour(name), values: psd[name] })) };
    }
    default:
      return { yLabel: "acceleration PSD ((m/s²)²/Hz)", series: [
        { key: "a", label: "ẍ₃", color: "--c-body", values: psd.bodyAcceleration },
        { key: "aw", label: "Wk-weighted", color: "--c-pitch", values: psd.weightedBodyAcceleration },
      ] };
  }
}

/** The RMS measures at the chosen speed, as a table. */
function rmsTable(result, view, model) {
  const { rms } = result;
  // Two columns, the remark under the value, so that a phone shows the table whole.
  const row = (label, value, extra = "") => el("tr", {}, el("th", { scope: "row" }, label), el("td", {}, el("span", { class: "ride-value" }, value), extra ? el("span", { class: "ride-remark" }, extra) : null));
  // With a seat ISO 2631-1 assesses the rider there, and the comfort band is the seat's.
  const seated = rms.weightedSeatAcceleration !== undefined;
  const rows = [
    ...(seated ? [
      row("Wk-weighted seat acceleration a_w", `${sig(rms.weightedSeatAcceleration, 3)} m/s²`, `ISO 2631-1: ${result.comfort}`),
      row("Seat acceleration ẍₛ (unweighted)", `${sig(rms.seatAcceleration, 3)} m/s²`),
    ] : []),
    row("Wk-weighted body acceleration a_w", `${sig(rms.weightedBodyAcceleration, 3)} m/s²`, seated ? "at the body's G₃" : `ISO 2631-1: ${result.comfort}`),
    row("Body acceleration ẍ₃ (unweighted)", `${sig(rms.bodyAcceleration, 3)} m/s²`),
    ...model.dofs.map((dof) => row(`${dof.description} ${dof.plain}`, `${sig(rms[dof.name] * 1000, 3)} ${dof.unit === "rad" ? "mrad" : "mm"}`)),
    ...model.wheels.map((w) => row(`Suspension travel, ${w.corner}`, `${sig(rms.suspensionTravel[w.name] * 1000, 3)} mm`)),
    ...model.wheels.map((w) => {
      const ratio = rms.tyreLoad[w.name] / result.staticLoad[w.name];
      return row(`Dynamic tyre load, ${w.corner}`, `${sig(rms.tyreLoad[w.name], 3)} N (${fixed(ratio * 100, 1)} % of ${sig(result.staticLoad[w.name], 4)} N static)`,
        `the wheel lifts ${formatNumber(result.wheelLiftProbability[w.name] * 100, 2)} % of the time`);
    }),
  ];
  return el("table", { class: "data wrap ride-rms" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, `RMS over ${sig(result.band[0], 3)}–${sig(result.band[1], 3)} Hz, class ${view.roadClass} at ${fixed(view.speedKmh, 0)} km/h`),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, "Measure"), el("th", { scope: "col" }, "RMS"))),
    el("tbody", {}, rows));
}

/** The time-domain cross-check beside the spectrum's values (or a note while it waits). */
function drawCheck({ checkNote, checkHost }, check, model) {
  if (!check) {
    checkNote.textContent = "The time-domain run follows once the input settles.";
    checkHost.replaceChildren();
    return;
  }
  const { ride, spectrum } = check;
  const scatter = (psd) => rmsScatter(spectrum.frequencyHz, psd, CHECK_DURATION);
  const lines = [];
  if (ride.weightedRms !== null) lines.push(["Wk-weighted body acceleration", ride.weightedRms, spectrum.rms.weightedBodyAcceleration, scatter(spectrum.psd.weightedBodyAcceleration), "m/s²", 1]);
  lines.push(["Body acceleration", ride.unweightedRms, spectrum.rms.bodyAcceleration, scatter(spectrum.psd.bodyAcceleration), "m/s²", 1]);
  model.wheels.forEach((w, i) => {
    lines.push([`Suspension travel, ${w.short}`, ride.suspensionTravelRms[i], spectrum.rms.suspensionTravel[w.name], scatter(spectrum.psd.suspensionTravel[w.name]), "mm", 1000]);
  });
  checkHost.replaceChildren(el("table", { class: "data wrap ride-check" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, `A ${CHECK_DURATION} s run of the transient solver on a class ${check.roadClass} road at ${fixed(check.speed * kmhPerMps, 0)} km/h (exact method, ${CHECK_STEP * 1000} ms step), beside the spectrum of the same tracks (${TRACK_LABELS[check.tracks]?.toLowerCase() ?? check.tracks}) over the band the generated road covers (${sig(spectrum.band[0], 3)}–${sig(spectrum.band[1], 3)} Hz)`),
    el("thead", {}, el("tr", {}, ...["Measure", "Time domain", "Spectral", "Difference", "Expected scatter (1σ)"].map((h) => el("th", { scope: "col" }, h)))),
    el("tbody", {}, lines.map(([label, time, spectral, sigma, unit, scale]) => el("tr", {},
      el("th", { scope: "row" }, label),
      el("td", {}, `${sig(time * scale, 3)} ${unit}`),
      el("td", {}, `${sig(spectral * scale, 3)} ${unit}`),
      el("td", {}, percent(((time - spectral) / spectral) * 100, 1)),
      el("td", {}, `±${fixed(sigma * 100, 1)} %`))))));
  checkNote.textContent = "Both describe the same car on the same kind of road: the spectrum gives the exact mean square of the stationary random response, "
    + "while the time-domain run measures one finite record of one random road, so its RMS scatters around the spectral value. "
    + "The scatter shrinks as 1/√T; narrow resonant peaks (slow decay, long memory) make it larger, which is why displacements scatter more than accelerations.";
}

/** The spectra at the chosen speed as CSV. */
function spectrumCsv(last, view, model, params) {
  const { psd } = last;
  const columns = [
    { name: "frequency_Hz", values: last.frequencyHz },
    { name: "road_psd_m2_per_Hz", values: last.roadPsd },
    { name: "body_acceleration_psd", values: psd.bodyAcceleration },
    { name: "weighted_body_acceleration_psd", values: psd.weightedBodyAcceleration },
    ...model.dofs.map((dof) => ({ name: `${dof.name}_psd`, values: psd[dof.name] })),
    ...model.wheels.map((w) => ({ name: `travel_${w.name}_psd`, values: psd.suspensionTravel[w.name] })),
    ...model.wheels.map((w) => ({ name: `tyre_load_${w.name}_psd`, values: psd.tyreLoad[w.name] })),
  ];
  return toCsv(columns, [`Full-car model on an ISO 8608 class ${view.roadClass} road at ${view.speedKmh} km/h, ${view.tracks} tracks; a_w = ${last.rms.weightedBodyAcceleration} m/s²`, parameterComment(params)]);
}

/** Mount the panel. */
export function mount(container, ctx) {
  const { model } = ctx;
  const view = defaults(ctx.view);
  const root = el("div", { class: "ride" });
  let last = null;

  const controls = rideControls(model, view, ctx);
  const { tracksNote } = controls;
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  root.append(controls.node);
  const message = el("p", { class: "figure-error", role: "alert" });
  const explain = el("p", { class: "note" },
    "The road is random, so the car's response is too, but its spectrum is not: each response's power spectral density is |H(f)|² times the road's, ",
    "and the area under it is the response's mean square. The rear wheels meet the front wheels' road a wheelbase later, which the transfer carries as a phase e^(−iωτ), τ = (L₁ + L₂)/V.");
  const grid = el("div", { class: "plot-grid" });
  const roadCard = el("div", { class: "plot-card" }, el("h3", {}, "Road input", el("span", { class: "sub" }, "temporal PSD of one track, G(f) = G_d(f/V)/V")));
  const responseCard = el("div", { class: "plot-card" }, el("h3", {}, "Response", el("span", { class: "sub" }, "one-sided PSD per Hz, natural frequencies marked")));
  grid.append(roadCard, responseCard);
  const tableHost = el("div", { class: "table-wrap" });
  const sweepGrid = el("div", { class: "plot-grid three" });
  const sweepCards = [
    ["weighted", "Comfort: Wk-weighted RMS body acceleration (m/s²)"],
    ["tyre", "Road holding: largest RMS tyre load ÷ static load (%)"],
    ["travel", "Working space: largest RMS suspension travel (mm)"],
  ].map(([key, heading]) => {
    const card = el("div", { class: "plot-card" }, el("h3", {}, el("span", { class: "sub" }, heading)));
    sweepGrid.append(card);
    return { key, card };
  });
  const checkHost = el("div", { class: "table-wrap" });
  const checkNote = el("p", { class: "note" });
  root.append(explain, tracksNote, message, grid, el("div", { class: "toolbar" }, csvButton), tableHost,
    el("h3", {}, "The same measures against speed"), sweepGrid,
    el("h3", {}, "Cross-check in the time domain"), checkNote, checkHost);
  container.append(root);

  const logAxes = { xLog: true, yLog: true, xLabel: "frequency (Hz)", xFormat: (v) => `${sig(v, 3)} Hz` };
  const roadPlot = createPlot(roadCard, { ...logAxes, height: 220, yLabel: "G(f) (m²/Hz)", series: [{ key: "road", label: "road", color: "--fg-muted" }], ariaLabel: "Road PSD against frequency" });
  let responsePlot = null;
  let responseKind = null;
  const sweepPlots = sweepCards.map(({ key, card }) => ({ key, plot: createPlot(card, { height: 180, xLabel: "speed (km/h)", xFormat: (v) => `${fixed(v, 0)} km/h`, yZero: true, series: [{ key, label: key, color: key === "weighted" ? "--c-body" : key === "tyre" ? "--c-w1" : "--c-front" }], ariaLabel: `${key} against speed` }) }));

  function drawSpectra(result, modes) {
    const markers = (modes ?? []).filter((m) => m.frequencyHz >= result.frequencyHz[0] && m.frequencyHz <= result.frequencyHz[result.frequencyHz.length - 1])
      .map((m) => ({ x: m.frequencyHz, label: m.id, color: `--group${m.group}` }));
    roadPlot.update({ data: [result.frequencyHz, result.roadPsd], markers });
    const { yLabel, series } = responseSeries(result, view, model);
    const kind = `${view.quantity}:${series.length}`;
    if (kind !== responseKind) {
      responsePlot?.destroy();
      responsePlot = createPlot(responseCard, { ...logAxes, height: 220, yLabel, series: series.map(({ key, label, color }) => ({ key, label, color })), ariaLabel: `${yLabel} against frequency` });
      responseKind = kind;
    }
    responsePlot.update({ data: [result.frequencyHz, ...series.map((s) => s.values)], markers });
  }

  function drawSweep(sweep) {
    const kmh = Array.from(sweep.speedMps, (v) => v * kmhPerMps);
    const values = {
      weighted: sweep.rms.weightedBodyAcceleration,
      tyre: Array.from(sweep.tyreLoadRatio, (r) => r * 100),
      travel: Array.from(sweep.suspensionTravelMax, (s) => s * 1000),
    };
    const marker = [{ x: view.speedKmh, label: `${fixed(view.speedKmh, 0)} km/h`, color: "--fg-muted" }];
    for (const { key, plot } of sweepPlots) plot.update({ data: [kmh, values[key]], markers: marker });
  }

  csvButton.addEventListener("click", () => {
    if (last) download("fullcar-ride-spectrum.csv", spectrumCsv(last, view, model, ctx.params()));
  });

  function update(results) {
    controls.sync();
    const refused = results.errors.ride ? results.errorInfo.ride : results.errors.rideSpeed ? results.errorInfo.rideSpeed : null;
    message.textContent = refused ? `${solverRefusal(refused)} The panel shows the last good result.` : "";
    if (results.ride) {
      last = results.ride;
      drawSpectra(results.ride, results.modes);
      tableHost.replaceChildren(rmsTable(results.ride, view, model));
    }
    if (results.rideSpeed) drawSweep(results.rideSpeed);
    drawCheck({ checkNote, checkHost }, results.pending?.rideCheck ? null : results.rideCheck, model);
  }

  return {
    update,
    destroy() {
      roadPlot.destroy();
      responsePlot?.destroy();
      for (const { plot } of sweepPlots) plot.destroy();
      root.remove();
    },
  };
}
