// Beyond passive: four actuators at the corners, between each body corner and its axle end,
// under skyhook, groundhook, a hybrid of both, an LQ-optimal gain or semi-active dampers. The
// panel sets the controlled car beside the passive one: frequency responses of comfort, working
// space and road holding, a speed bump, the ride on a random road, the closed loop's poles, and
// on the quarter car the two frequencies no controller can move (Hedrick & Butsuen).
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { sig, fixed, kmhPerMps } from "../lib/format.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { ROAD_CLASSES, SPEED_KMH, SPEED_RULE } from "../lib/signals.js";
import { solverRefusal } from "../lib/messages.js";

export const id = "control";
export const title = "Active and semi-active suspension";
export const needs = ["modes", "controlFrf", "controlBump", "controlRide", "controlPoles", "controlQuarter"];
/** What this figure's own results are called in its error line. */
export const resultNames = { controlFrf: "the controlled frequency response", controlBump: "the controlled bump run", controlRide: "the controlled ride", controlPoles: "the closed loop's poles", controlQuarter: "the quarter car's response" };

/** 300 log-spaced frequencies, 0.3–30 Hz: the body's, the axles' and the tyres' resonances. */
const GRID = Array.from({ length: 300 }, (_, i) => 0.3 * 100 ** (i / 299));
/** The road input of the frequency responses: both front wheels, 1 cm, in phase. */
const AMPLITUDE = 0.01;
const FRONT = { y1: { amplitude: AMPLITUDE }, y2: { amplitude: AMPLITUDE } };

const KINDS = [
  ["skyhook", "Skyhook (active)"],
  ["groundhook", "Groundhook (active)"],
  ["hybrid", "Hybrid sky/ground (active)"],
  ["lqr", "LQR optimal (active)"],
  ["semiActive", "Semi-active dampers"],
];
/** The LQR weights the panel varies, on log sliders (the body's three accelerations weigh 1). */
const WEIGHTS = [
  ["travel", "Suspension travel weight", 2, 7],
  ["tyre", "Tyre deflection weight", 2, 8],
  ["force", "Force weight", -10, -4],
];

function defaults(view) {
  view.kind ??= "skyhook";
  view.gain ??= 2000;
  view.alpha ??= 0.5;
  view.travel ??= 1e4;
  view.tyre ??= 1e4;
  view.force ??= 1e-6;
  view.law ??= "skyhook";
  view.switching ??= "continuous";
  view.cMin ??= 300;
  view.cMax ??= 5000;
  view.roadClass ??= "C";
  view.speedKmh ??= 72;
  return view;
}

/** The solver's `control` option for the view's controller. */
export function controlOf(view) {
  const v = defaults(view);
  switch (v.kind) {
    case "hybrid": return { kind: "hybrid", gain: v.gain, alpha: v.alpha };
    case "lqr": return { kind: "lqr", weights: { heave: 1, pitch: 1, roll: 1, travel: v.travel, tyre: v.tyre, force: v.force } };
    case "semiActive": return { kind: "semiActive", law: v.law, switching: v.switching, gain: v.gain, cMin: v.cMin, cMax: v.cMax };
    default: return { kind: v.kind, gain: v.gain };
  }
}

const linear = (view) => defaults(view).kind !== "semiActive";
const bumpCase = (model) => model.transientPresets.find((p) => p.id === "speedBump")?.options;

/** Passive and controlled side by side: each computation returns { passive, controlled }. */
export const computations = {
  controlFrf: ({ car, view }) => ({
    passive: car.frequencyResponse({ frequenciesHz: GRID, wheels: FRONT }),
    controlled: linear(view) ? car.frequencyResponse({ frequenciesHz: GRID, wheels: FRONT, control: controlOf(view) }) : null,
  }),
  controlBump: ({ car, view, model }) => {
    const options = { ...bumpCase(model), outputs: ["time", "bodyAcceleration", "suspensionTravel", "actuatorForce"] };
    return { passive: car.transientResponse(options), controlled: car.transientResponse({ ...options, control: controlOf(view) }) };
  },
  controlRide: Object.assign(({ car, view }) => {
    const v = defaults(view);
    const speedMps = v.speedKmh / kmhPerMps;
    // A semi-active car has no spectrum, and its ride on a random road would take a long nonlinear
    // run: the table then compares the speed bump's runs (controlBump) instead.
    if (!linear(v)) return null;
    return { spectral: true, passive: car.rideSpectrum({ roadClass: v.roadClass, speedMps }), controlled: car.rideSpectrum({ roadClass: v.roadClass, speedMps, control: controlOf(v) }) };
  }, { deferred: true }),
  controlPoles: ({ car, view }) => (linear(view) ? { passive: car.dampedModes(), controlled: car.dampedModes({ control: controlOf(view) }) } : null),
  controlQuarter: ({ car, view }) => {
    const v = defaults(view);
    const at = (control) => car.quarterCarResponse({ frequenciesHz: GRID, control });
    return {
      passive: at({ kind: "passive" }),
      skyhook: at({ kind: "skyhook", gain: v.kind === "skyhook" || v.kind === "hybrid" ? v.gain : 2000 }),
      lqr: at(controlOf({ ...v, kind: "lqr" })),
    };
  },
};

/** The link keys this figure owns. */
export const viewKeys = {
  ctl: { rule: { values: KINDS.map(([k]) => k) }, get: (view) => view.kind, set: (view, v) => { view.kind = v; }, fallback: "skyhook" },
  ctlgain: { rule: { number: true, min: 0, max: 1e6 }, get: (view) => view.gain, set: (view, v) => { view.gain = v; }, fallback: 2000 },
  ctlalpha: { rule: { number: true, min: 0, max: 1 }, get: (view) => view.alpha, set: (view, v) => { view.alpha = v; }, fallback: 0.5 },
  ctltravel: { rule: { number: true, min: 0, max: 1e12 }, get: (view) => view.travel, set: (view, v) => { view.travel = v; }, fallback: 1e4 },
  ctltyre: { rule: { number: true, min: 0, max: 1e12 }, get: (view) => view.tyre, set: (view, v) => { view.tyre = v; }, fallback: 1e4 },
  ctlforce: { rule: { number: true, min: 1e-12, max: 1e12 }, get: (view) => view.force, set: (view, v) => { view.force = v; }, fallback: 1e-6 },
  ctllaw: { rule: { values: ["skyhook", "groundhook"] }, get: (view) => view.law, set: (view, v) => { view.law = v; }, fallback: "skyhook" },
  ctlswitch: { rule: { values: ["continuous", "onOff"] }, get: (view) => view.switching, set: (view, v) => { view.switching = v; }, fallback: "continuous" },
  ctlcmin: { rule: { number: true, min: 0, max: 1e6 }, get: (view) => view.cMin, set: (view, v) => { view.cMin = v; }, fallback: 300 },
  ctlcmax: { rule: { number: true, min: 0, max: 1e6 }, get: (view) => view.cMax, set: (view, v) => { view.cMax = v; }, fallback: 5000 },
  ctlclass: { rule: { values: ROAD_CLASSES }, get: (view) => view.roadClass, set: (view, v) => { view.roadClass = v; }, fallback: "C" },
  ctlkmh: { rule: SPEED_RULE, get: (view) => view.speedKmh, set: (view, v) => { view.speedKmh = v; }, fallback: 72 },
};
/** The results whose refusals this panel shows at its own fields. */
export const reportsErrors = ["controlFrf", "controlBump", "controlRide", "controlPoles", "controlQuarter"];

/** A labelled number input with an optional slider; `toSlider`/`fromSlider` map a log scale. */
function numberControl({ label, unit = "", min, max, step = "any", slider, onChange }) {
  const inputId = uid("ctl");
  const input = el("input", { type: "number", id: inputId, min, max, step, "aria-describedby": `${inputId}-error` });
  const error = el("span", { class: "field-error", id: `${inputId}-error`, role: "alert" });
  const range = slider ? el("input", { type: "range", min: slider.min, max: slider.max, step: slider.step ?? "any", "aria-label": `${label} (slider)` }) : null;
  const commit = (value) => {
    if (!(Number.isFinite(value) && value >= min && value <= max)) {
      error.textContent = `${label} must be a number from ${sig(min, 3)} to ${sig(max, 3)}${unit ? ` ${unit}` : ""}; the panel keeps the last value.`;
      input.setAttribute("aria-invalid", "true");
      return;
    }
    error.textContent = "";
    input.setAttribute("aria-invalid", "false");
    onChange(value);
  };
  input.addEventListener("change", () => commit(input.value.trim() === "" ? NaN : Number(input.value)));
  range?.addEventListener("input", () => commit(slider.from(Number(range.value))));
  const box = el("div", { class: "control" }, el("label", { for: inputId }, unit ? `${label} (${unit})` : label),
    el("div", { class: "toolbar" }, input, range ? el("span", { style: { width: "9rem", display: "inline-block" } }, range) : null), error);
  return {
    box,
    set(value) {
      if (document.activeElement !== input && input.getAttribute("aria-invalid") !== "true") input.value = String(value);
      if (range && document.activeElement !== range) range.value = String(slider.to(value));
    },
    error,
  };
}

/** The controller's settings: kind, gains, LQR weights, semi-active bounds, road. */
function controlsView(ctx, view) {
  const kindId = uid("ctlkind");
  const kind = el("select", { id: kindId }, KINDS.map(([value, label]) => el("option", { value }, label)));
  kind.addEventListener("change", () => ctx.setView({ kind: kind.value }));
  const identity = { to: (v) => v, from: (v) => v };
  const gain = numberControl({ label: "Gain", unit: "N·s/m", min: 0, max: 1e6, slider: { min: 0, max: 10000, step: 100, ...identity }, onChange: (v) => ctx.setView({ gain: v }) });
  const alpha = numberControl({ label: "Skyhook share α", min: 0, max: 1, slider: { min: 0, max: 1, step: 0.05, ...identity }, onChange: (v) => ctx.setView({ alpha: v }) });
  const weights = WEIGHTS.map(([key, label, lo, hi]) => ({
    key,
    ...numberControl({ label, min: key === "force" ? 1e-12 : 0, max: 1e12, slider: { min: lo, max: hi, step: 0.1, to: (v) => Math.log10(Math.max(v, 10 ** lo)), from: (x) => Number((10 ** x).toPrecision(2)) }, onChange: (v) => ctx.setView({ [key]: v }) }),
  }));
  const select = (label, options, key) => {
    const selectId = uid("ctl");
    const s = el("select", { id: selectId }, options.map(([value, text]) => el("option", { value }, text)));
    s.addEventListener("change", () => ctx.setView({ [key]: s.value }));
    return { box: el("div", { class: "control" }, el("label", { for: selectId }, label), s), s, key };
  };
  const law = select("Law", [["skyhook", "Skyhook"], ["groundhook", "Groundhook"]], "law");
  const switching = select("Switching", [["continuous", "Continuous (clipped)"], ["onOff", "On–off"]], "switching");
  const cMin = numberControl({ label: "Least damping cMin", unit: "N·s/m", min: 0, max: 1e6, onChange: (v) => ctx.setView({ cMin: v }) });
  const cMax = numberControl({ label: "Largest damping cMax", unit: "N·s/m", min: 0, max: 1e6, onChange: (v) => ctx.setView({ cMax: v }) });
  const roadClass = select("ISO 8608 road class", ROAD_CLASSES.map((c) => [c, c]), "roadClass");
  const speed = numberControl({ label: "Speed", unit: "km/h", min: SPEED_KMH.min, max: SPEED_KMH.max, slider: { min: 10, max: 150, step: 1, ...identity }, onChange: (v) => ctx.setView({ speedKmh: v }) });
  const box = el("div", { class: "controls" }, el("div", { class: "control" }, el("label", { for: kindId }, "Controller"), kind),
    gain.box, alpha.box, ...weights.map((w) => w.box), law.box, switching.box, cMin.box, cMax.box, roadClass.box, speed.box);
  return {
    box,
    update(v) {
      kind.value = v.kind;
      const show = (control, on) => { control.box.hidden = !on; };
      show(gain, v.kind !== "lqr" && !(v.kind === "semiActive" && v.switching === "onOff"));
      show(alpha, v.kind === "hybrid");
      for (const w of weights) show(w, v.kind === "lqr");
      for (const c of [law, switching, cMin, cMax]) show(c, v.kind === "semiActive");
      gain.set(v.gain);
      alpha.set(v.alpha);
      for (const w of weights) w.set(v[w.key]);
      law.s.value = v.law;
      switching.s.value = v.switching;
      cMin.set(v.cMin);
      cMax.set(v.cMax);
      roadClass.s.value = v.roadClass;
      speed.set(v.speedKmh);
    },
    /** A solver refusal at its field: control.gain → the gain's line, and so on. */
    refuse(info) {
      const fields = { "control.gain": gain, "control.alpha": alpha, "control.cMin": cMin, "control.cMax": cMax, "control.weights.travel": weights[0], "control.weights.tyre": weights[1], "control.weights.force": weights[2] };
      const target = fields[info?.field];
      for (const c of [gain, alpha, cMin, cMax, ...weights]) if (c !== target) c.error.textContent = c.error.textContent.startsWith("The solver") ? "" : c.error.textContent;
      if (target) target.error.textContent = `The solver says: ${solverRefusal(info)}`;
      return Boolean(target);
    },
  };
}

/** One plot card with its heading. */
function card(heading, sub) {
  return el("div", { class: "plot-card" }, el("h3", {}, heading, sub ? el("span", { class: "sub" }, sub) : null));
}

const PASSIVE = "--fg-muted";
const CONTROLLED = "--c-body";

/** The frequency responses, passive against controlled: comfort, working space, road holding, force. */
function responsePlots(grid) {
  const logAxes = { xLog: true, yLog: true, xLabel: "frequency (Hz)", xFormat: (v) => `${sig(v, 3)} Hz`, height: 200 };
  const specs = [
    ["acceleration", "Body acceleration per metre of road", "ẍ₃ and its Wk-weighted value, (m/s²)/m", "(m/s²)/m", [["passive", PASSIVE], ["controlled", CONTROLLED], ["passive Wk", PASSIVE, [4, 4]], ["controlled Wk", CONTROLLED, [4, 4]]]],
    ["travel", "Suspension travel per metre of road", "front right corner, m/m", "m/m", [["passive", PASSIVE], ["controlled", CONTROLLED]]],
    ["tyre", "Dynamic tyre load per metre of road", "front right tyre, N/m", "N/m", [["passive", PASSIVE], ["controlled", CONTROLLED]]],
    ["force", "Actuator force per metre of road", "front right actuator, N/m", "N/m", [["controlled", CONTROLLED]]],
  ];
  return specs.map(([key, heading, sub, yLabel, series]) => {
    const host = card(heading, sub);
    grid.append(host);
    return { key, host, plot: createPlot(host, { ...logAxes, yLabel, series: series.map(([label, color, dash]) => ({ key: label, label, color, dash })), ariaLabel: `${heading} against frequency` }) };
  });
}

/** The four response series of a frequency response, per metre of road. */
function perMetre(frf) {
  const scale = (series) => Array.from(series, (v) => v / AMPLITUDE);
  return {
    acceleration: scale(frf.bodyAcceleration),
    weighted: scale(frf.weightedBodyAcceleration),
    travel: scale(frf.suspensionTravel.y1),
    tyre: scale(frf.tyreLoad.y1),
    force: frf.actuatorForce ? scale(frf.actuatorForce.magnitude.F1) : null,
  };
}

/** The ride table: passive and controlled on the same random road. */
function rideTable(ride, view) {
  const row = (label, unit, scale, passive, controlled) => el("tr", {}, el("th", { scope: "row" }, label),
    el("td", {}, passive === null ? "—" : `${sig(passive * scale, 3)} ${unit}`), el("td", {}, controlled === null ? "—" : `${sig(controlled * scale, 3)} ${unit}`),
    el("td", {}, passive > 0 && controlled !== null ? `${fixed(((controlled - passive) / passive) * 100, 1)} %` : "—"));
  const most = (values) => Math.max(...values);
  let lines;
  if (ride.spectral) {
    const measures = (r) => ({
      aw: r.rms.weightedSeatAcceleration ?? r.rms.weightedBodyAcceleration,
      travel: most(Object.values(r.rms.suspensionTravel)),
      tyre: most(Object.keys(r.rms.tyreLoad).map((w) => r.rms.tyreLoad[w] / r.staticLoad[w])),
      force: r.rms.actuatorForce ? most(Object.values(r.rms.actuatorForce)) : null,
      power: r.meanActuatorPower,
    });
    const [p, c] = [measures(ride.passive), measures(ride.controlled)];
    lines = [["Wk-weighted RMS acceleration a_w", "m/s²", 1, p.aw, c.aw], ["Largest RMS suspension travel", "mm", 1000, p.travel, c.travel],
      ["Largest RMS tyre load ÷ static load", "%", 100, p.tyre, c.tyre], ["Largest RMS actuator force", "N", 1, null, c.force], ["Mean actuator power", "W", 1, null, c.power]];
  } else {
    const measures = (r) => ({ aw: r.seat?.weightedRms ?? r.weightedRms, travel: most(r.suspensionTravelRms), force: r.actuator ? most(r.actuator.forceRms) : null, power: r.actuator?.meanPower ?? null });
    const [p, c] = [measures(ride.passive), measures(ride.controlled)];
    lines = [["Wk-weighted RMS acceleration a_w", "m/s²", 1, p.aw, c.aw], ["Largest RMS suspension travel", "mm", 1000, p.travel, c.travel],
      ["Largest RMS damper force", "N", 1, null, c.force], ["Mean damper power (dissipated: negative)", "W", 1, null, c.power]];
  }
  const caption = ride.spectral
    ? `Ride on an ISO 8608 class ${view.roadClass} road at ${fixed(view.speedKmh, 0)} km/h, exact, from the spectra`
    : "Over the speed bump above: a semi-active car is nonlinear, so it has no spectrum, and its ride on a random road would take a long nonlinear run (RMS values over the bump's run)";
  return el("table", { class: "data wrap" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, caption),
    el("thead", {}, el("tr", {}, ...["Measure", "Passive", "Controlled", "Change"].map((h) => el("th", { scope: "col" }, h)))),
    el("tbody", {}, lines.map((line) => row(...line))));
}

/**
 * The passive car's damped modes and the closed loop's poles, each list by group and |s|. They are
 * not paired: a controller can make a root real (overdamped) or move one past another, so the
 * rank that pairs the passive car's roots with its modes says nothing about the closed loop's.
 */
function polesTable(poles, modes) {
  const label = (id) => modes?.find((m) => m.id === id)?.label ?? id;
  const describe = (m) => (m.oscillatory ? `${sig(m.naturalFrequencyHz, 4)} Hz, ζ = ${fixed(m.dampingRatio, 3)}` : `real, ${sig(m.naturalFrequencyHz, 4)} Hz`);
  const groups = [...new Set([...poles.passive, ...poles.controlled].map((m) => m.group))].sort();
  const rows = [];
  for (const group of groups) {
    const passive = poles.passive.filter((m) => m.group === group);
    const controlled = poles.controlled.filter((m) => m.group === group);
    for (let i = 0; i < Math.max(passive.length, controlled.length); i += 1) {
      const p = passive[i];
      rows.push(el("tr", {}, el("th", { scope: "row" }, p ? (p.mode ? label(p.mode) : `group ${group}, real root`) : `group ${group}`),
        el("td", {}, p ? describe(p) : "—"), el("td", {}, controlled[i] ? describe(controlled[i]) : "—")));
    }
  }
  return el("table", { class: "data wrap" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, "Roots of each group by |s|: |s|/2π and ζ = −Re(s)/|s| of the passive car's damped modes and of the closed loop (a controller can make a root real or move one past another, so a row's two roots need not be one mode)"),
    el("thead", {}, el("tr", {}, ...["Passive mode", "Passive", "Closed loop"].map((h) => el("th", { scope: "col" }, h)))),
    el("tbody", {}, rows));
}

/** Mount the panel. */
export function mount(container, ctx) {
  const { model } = ctx;
  const view = defaults(ctx.view);
  const root = el("div", { class: "control-panel" });
  const controls = controlsView(ctx, view);
  const message = el("p", { class: "figure-error", role: "alert" });
  const explain = el("p", { class: "note" },
    "Each corner gets a force actuator beside its spring and damper, pushing the body corner up and the axle end down: M q̈ + C q̇ + K q = Ky y + Cy ẏ + Bu F. ",
    "Skyhook pushes against the body's absolute velocity (a damper to the sky), groundhook against the wheel's, LQR feeds back every coordinate with the gain that minimises a weighted sum of accelerations, travel, tyre deflection and force. ",
    "A semi-active damper can only change how hard it damps: it dissipates, never pushes.");
  const frfGrid = el("div", { class: "plot-grid" });
  const frfNote = el("p", { class: "note" });
  const plots = responsePlots(frfGrid);
  const bumpGrid = el("div", { class: "plot-grid" });
  const bumpCards = [card("Speed bump: body acceleration", "ẍ₃, m/s²"), card("Speed bump: actuator force", "front right, N")];
  bumpGrid.append(...bumpCards);
  const bumpPlots = [
    createPlot(bumpCards[0], { height: 200, xLabel: "time (s)", xFormat: (v) => `${fixed(v, 3)} s`, yLabel: "m/s²", series: [{ key: "p", label: "passive", color: PASSIVE }, { key: "c", label: "controlled", color: CONTROLLED }], ariaLabel: "Body acceleration over a speed bump" }),
    createPlot(bumpCards[1], { height: 200, xLabel: "time (s)", xFormat: (v) => `${fixed(v, 3)} s`, yLabel: "N", series: [{ key: "f", label: "F₁", color: CONTROLLED }], ariaLabel: "Actuator force over a speed bump" }),
  ];
  const rideHost = el("div", { class: "table-wrap" });
  const polesHost = el("div", { class: "table-wrap" });
  const quarterGrid = el("div", { class: "plot-grid" });
  const quarterCards = [card("Quarter car: body acceleration", "(m/s²)/m, the invariant point marked"), card("Quarter car: suspension travel", "m/m, the invariant point marked")];
  quarterGrid.append(...quarterCards);
  const quarterSeries = [{ key: "p", label: "passive", color: PASSIVE }, { key: "s", label: "skyhook", color: "--c-front" }, { key: "l", label: "LQR", color: CONTROLLED }];
  const quarterPlots = quarterCards.map((host, i) => createPlot(host, { xLog: true, yLog: true, height: 200, xLabel: "frequency (Hz)", xFormat: (v) => `${sig(v, 3)} Hz`, yLabel: i === 0 ? "(m/s²)/m" : "m/m", series: quarterSeries, ariaLabel: `Quarter car ${i === 0 ? "body acceleration" : "suspension travel"} against frequency` }));
  const quarterNote = el("p", { class: "note" });
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  root.append(controls.box, explain, message,
    el("h3", {}, "Frequency response, passive and controlled"), frfNote, frfGrid, el("div", { class: "toolbar" }, csvButton),
    el("h3", {}, "Over a speed bump"), bumpGrid,
    el("h3", {}, "Ride measures, passive and controlled"), rideHost,
    el("h3", {}, "The closed loop's poles"), polesHost,
    el("h3", {}, "What no controller can change"), quarterNote, quarterGrid);
  container.append(root);
  let lastFrf = null;

  function drawFrf(frf, modes) {
    const markers = (modes ?? []).filter((m) => m.frequencyHz <= GRID[GRID.length - 1]).map((m) => ({ x: m.frequencyHz, label: m.id, color: `--group${m.group}` }));
    const p = perMetre(frf.passive);
    const c = frf.controlled ? perMetre(frf.controlled) : null;
    const none = GRID.map(() => NaN);
    const data = {
      acceleration: [GRID, p.acceleration, c?.acceleration ?? none, p.weighted, c?.weighted ?? none],
      travel: [GRID, p.travel, c?.travel ?? none],
      tyre: [GRID, p.tyre, c?.tyre ?? none],
      force: [GRID, c?.force ?? none],
    };
    for (const { key, plot } of plots) plot.update({ data: data[key], markers });
    frfNote.textContent = c
      ? "Both front wheels driven 1 cm in phase; the natural frequencies of the passive car are marked."
      : "A semi-active damper makes the car nonlinear: it has no frequency response, so only the passive car is drawn. The bump and the rough road below show what it does.";
  }

  function drawBump(bump) {
    bumpPlots[0].update({ data: [bump.passive.time, bump.passive.bodyAcceleration, bump.controlled.bodyAcceleration] });
    bumpPlots[1].update({ data: [bump.controlled.time, bump.controlled.actuatorForce?.F1 ?? bump.controlled.time.map(() => NaN)] });
  }

  function drawQuarter(q) {
    const p = q.passive.invariantPoints;
    const acc = [GRID, q.passive.bodyAcceleration, q.skyhook.bodyAcceleration, q.lqr.bodyAcceleration];
    const travel = [GRID, q.passive.suspensionTravel, q.skyhook.suspensionTravel, q.lqr.suspensionTravel];
    quarterPlots[0].update({ data: acc, markers: [{ x: p.bodyAccelerationHz, label: `√(kt/mu): ${sig(p.bodyAcceleration, 4)}`, color: "--fg-muted" }] });
    quarterPlots[1].update({ data: travel, markers: [{ x: p.suspensionTravelHz, label: `√(kt/(ms+mu)): ${sig(p.suspensionTravel, 4)}`, color: "--fg-muted" }] });
    const car = q.passive.car;
    quarterNote.textContent = `On the front quarter car (ms = ${sig(car.ms, 4)} kg, mu = ${sig(car.mu, 3)} kg, kt = ${sig(car.kt, 3)} N/m, its tyre undamped) any force between the masses drops out of their sum, ms ẍs + mu ẍu = kt(y − xu). `
      + `So at ${sig(p.bodyAccelerationHz, 4)} Hz, where the wheel's own inertia cancels its tyre, the body's acceleration is kt/ms = ${sig(p.bodyAcceleration, 4)} (m/s²)/m, and at ${sig(p.suspensionTravelHz, 4)} Hz the travel is (ms + mu)/ms = ${sig(p.suspensionTravel, 4)} m/m, whatever the controller: every curve passes through both points.`;
  }

  csvButton.addEventListener("click", () => {
    if (!lastFrf) return;
    const p = perMetre(lastFrf.passive);
    const c = lastFrf.controlled ? perMetre(lastFrf.controlled) : null;
    const columns = [{ name: "frequency_Hz", values: GRID }, { name: "passive_body_acceleration_per_m", values: p.acceleration }, { name: "passive_travel_y1_per_m", values: p.travel }, { name: "passive_tyre_load_y1_N_per_m", values: p.tyre },
      ...(c ? [{ name: "controlled_body_acceleration_per_m", values: c.acceleration }, { name: "controlled_travel_y1_per_m", values: c.travel }, { name: "controlled_tyre_load_y1_N_per_m", values: c.tyre }, { name: "actuator_force_F1_N_per_m", values: c.force }] : [])];
    download("fullcar-control-frf.csv", toCsv(columns, [`Front wheels driven in phase; controller ${JSON.stringify(controlOf(view))}`, parameterComment(ctx.params())]));
  });

  function update(results) {
    controls.update(view);
    const errors = reportsErrors.map((name) => [results.errors?.[name], results.errorInfo?.[name]]).filter(([e]) => e);
    const atField = errors.some(([, info]) => controls.refuse(info));
    message.textContent = errors.length && !atField ? `${solverRefusal(errors[0][1])} The panel shows the last good result.` : "";
    if (!errors.length) controls.refuse(null);
    if (results.controlFrf) {
      lastFrf = results.controlFrf;
      drawFrf(results.controlFrf, results.modes);
    }
    if (results.controlBump) drawBump(results.controlBump);
    if (!linear(view) && results.controlBump) rideHost.replaceChildren(rideTable({ spectral: false, passive: results.controlBump.passive.ride, controlled: results.controlBump.controlled.ride }, view));
    else if (linear(view) && results.controlRide && !results.pending?.controlRide) rideHost.replaceChildren(rideTable(results.controlRide, view));
    else if (linear(view)) rideHost.replaceChildren(el("p", { class: "note" }, "The ride follows once the input settles."));
    polesHost.replaceChildren(results.controlPoles ? polesTable(results.controlPoles, results.modes) : el("p", { class: "note" }, "A semi-active car is nonlinear: it has no poles."));
    if (results.controlQuarter) drawQuarter(results.controlQuarter);
  }

  return {
    update,
    destroy() {
      for (const { plot } of plots) plot.destroy();
      for (const plot of [...bumpPlots, ...quarterPlots]) plot.destroy();
      root.remove();
    },
  };
}
