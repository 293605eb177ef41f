// Transient response: the paper's pulse and impulse cases (as the solver's presets interpret them),
// road bumps and random ISO 8608 roads, or signals composed per wheel. Integrated with RK4 (the
// paper's method) or the exact discretisation; plots of the coordinates, the road, the paper's
// comfort quantity z², body acceleration, suspension travel and tyre load, with ride measures
// (ISO 2631-1 weighted RMS and its comfort band) in a table.
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { fixed, sig, kmhPerMps } from "../lib/format.js";
import { solverRefusal, beyondRoadCars } from "../lib/messages.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import {
  SIGNAL_FIELDS, ROAD_CLASSES, roadClassName, SIGNAL_RULE, BUMP_RULE, ISO_RULE, defaultSignals, defaultBump, defaultIso,
  signalToList, signalFromList, bumpToList, bumpFromList, isoToList, isoFromList,
} from "../lib/signals.js";
import { ensureProfile, onProfileChange, currentProfile, stretch } from "../lib/profiles.js";
import { profileSource } from "./profile-source.js";

export const id = "transient";
/** It reports its own refusals at their fields, so the page's status line does not repeat them. */
export const reportsErrors = ["transient"];
export const title = "Transient response and ride comfort";
export const needs = ["transient"];
/** What this figure's own results are called in its error line. */
export const resultNames = { transient: "the transient response" };


function defaults(ui, model) {
  const presets = model.transientPresets;
  ui.caseId ??= presets[0]?.id ?? "custom";
  if (ui.caseId !== "custom" && !presets.some((p) => p.id === ui.caseId)) ui.caseId = presets[0]?.id ?? "custom";
  const preset = presets.find((p) => p.id === ui.caseId);
  ui.method ??= preset?.options.method ?? "exact";
  ui.duration ??= preset?.options.duration ?? 4;
  ui.timeStep ??= preset?.options.timeStep ?? 0.001;
  ui.tyreContact ??= "linear";
  ui.source ??= "wheels";
  ui.signals ??= defaultSignals(model.wheelNames);
  ui.bump ??= defaultBump();
  ui.iso ??= defaultIso();
  ui.drive ??= defaultDrive();
  ui.profile ??= currentProfile();
  ui.errors ??= {};
  return ui;
}

/** A profile driven in the composer: its speed (the profile is the page's, lib/profiles.js). */
const defaultDrive = () => ({ speedKmh: 72 });
const usesProfile = (ui) => ui.caseId === "custom" && ui.source === "profile";

/**
 * The options passed to transientResponse for the current settings; null while a profile the run
 * drives over is still loading. With the car's `params`, a long profile is cut to the stretch the
 * run drives (a million points need not cross into the solver for every run).
 */
export function transientOptions(view, model, params = null) {
  const ui = defaults(view, model);
  const common = { duration: ui.duration, timeStep: ui.timeStep, method: ui.method, tyreContact: ui.tyreContact };
  if (ui.caseId !== "custom") {
    const preset = model.transientPresets.find((p) => p.id === ui.caseId);
    return { ...structuredClone(preset.options), ...common };
  }
  if (ui.source === "bump") {
    const { speedKmh, ...bump } = ui.bump;
    return { ...common, wheels: {}, road: { kind: "bump", ...bump, speed: speedKmh / kmhPerMps } };
  }
  if (ui.source === "iso") {
    return { ...common, wheels: {}, road: { kind: "iso8608", roadClass: ui.iso.roadClass, speed: ui.iso.speedKmh / kmhPerMps, seed: ui.iso.seed } };
  }
  if (ui.source === "profile") {
    const { profile } = ui;
    if (!profile) return null;
    const speed = ui.drive.speedKmh / kmhPerMps;
    // The front wheels cover speed·duration, the rear ones a wheelbase behind; a profile too short
    // for the run goes whole, so that the solver's refusal names its real length.
    const needed = params ? speed * ui.duration + params.L1 + params.L2 + 1 : Infinity;
    const part = needed < profile.length ? stretch(profile, 0, needed) : profile;
    return { ...common, wheels: {}, road: { kind: "profile", distance: part.distance, left: part.left, ...(part.right ? { right: part.right } : {}), speed } };
  }
  const wheels = {};
  for (const wheel of model.wheelNames) {
    const { kind, ...rest } = ui.signals[wheel];
    if (kind === "none") continue;
    const signal = { kind };
    for (const [key, , , fallback] of SIGNAL_FIELDS[kind]) signal[key] = rest[key] ?? fallback;
    wheels[wheel] = signal;
  }
  return { ...common, wheels };
}

/** This figure's own result: the run for the chosen input. */
export const computations = {
  transient: ({ car, view, model, params }) => {
    const options = transientOptions(view, model, params);
    return options ? car.transientResponse(options) : undefined; // a profile still loading: the last run stays
  },
};

/**
 * The link keys this figure owns: the case, the method, the run's duration and step (left out when
 * they are the case's own), and a composed input ("Compose your own…"): its kind, then the bump,
 * the random road or each wheel's signal (one key per wheel, named after it).
 */
export function viewKeys(model) {
  const caseOf = (view) => model.transientPresets.find((p) => p.id === view.caseId);
  const composed = (view, source) => view.caseId === "custom" && (source === undefined || (view.source ?? "wheels") === source);
  return {
    case: { rule: { values: [...model.transientPresets.map((p) => p.id), "custom"] }, get: (view) => view.caseId, set: (view, v) => { view.caseId = v; }, fallback: model.transientPresets[0]?.id ?? null },
    method: { rule: { values: ["rk4", "exact"] }, get: (view) => view.method, set: (view, v) => { view.method = v; }, fallback: "exact" },
    contact: { rule: { values: ["linear", "unilateral"] }, get: (view) => view.tyreContact, set: (view, v) => { view.tyreContact = v; }, fallback: "linear" },
    T: { rule: { number: true, min: 0.01, max: 120 }, get: (view) => view.duration, set: (view, v) => { view.duration = v; }, fallback: (view) => caseOf(view)?.options.duration ?? 4 },
    dt: { rule: { number: true, min: 1e-5, max: 1 }, get: (view) => view.timeStep, set: (view, v) => { view.timeStep = v; }, fallback: (view) => caseOf(view)?.options.timeStep ?? 0.001 },
    input: { rule: { values: ["wheels", "bump", "iso", "profile"] }, get: (view) => (composed(view) ? view.source : undefined), set: (view, v) => { view.source = v; }, fallback: "wheels" },
    profile: { rule: { number: true, min: 1, max: 720 }, get: (view) => (composed(view, "profile") && view.drive ? view.drive.speedKmh : undefined), set: (view, v) => { view.drive = { speedKmh: v }; }, fallback: defaultDrive().speedKmh },
    bump: { rule: BUMP_RULE, get: (view) => (composed(view, "bump") && view.bump ? bumpToList(view.bump) : undefined), set: (view, v) => { view.bump = bumpFromList(v); }, fallback: bumpToList(defaultBump()) },
    iso: { rule: ISO_RULE, get: (view) => (composed(view, "iso") && view.iso ? isoToList(view.iso) : undefined), set: (view, v) => { view.iso = isoFromList(v); }, fallback: isoToList(defaultIso()) },
    ...Object.fromEntries(model.wheelNames.map((wheel) => [wheel, {
      rule: SIGNAL_RULE,
      get: (view) => (composed(view, "wheels") && view.signals ? signalToList(view.signals[wheel]) : undefined),
      set: (view, v) => {
        view.signals ??= defaultSignals(model.wheelNames);
        view.signals[wheel] = signalFromList(v);
      },
      fallback: signalToList(defaultSignals(model.wheelNames)[wheel]),
    }])),
  };
}

/** Copy a preset's input into the composer, so "custom" starts from what was shown. */
function loadComposerFrom(ui, options, model) {
  if (options.road?.kind === "bump") {
    ui.source = "bump";
    const { speed, kind, ...rest } = options.road;
    ui.bump = { ...ui.bump, ...rest, speedKmh: Number((speed * kmhPerMps).toPrecision(4)) };
  } else if (options.road?.kind === "iso8608") {
    ui.source = "iso";
    ui.iso = { roadClass: options.road.roadClass, speedKmh: Number((options.road.speed * kmhPerMps).toPrecision(4)), seed: options.road.seed };
  } else {
    ui.source = "wheels";
    for (const wheel of model.wheelNames) {
      const signal = options.wheels?.[wheel];
      const first = Array.isArray(signal) ? signal[0] : signal;
      ui.signals[wheel] = first ? { ...first } : { kind: "none" };
    }
  }
}

/** The plots of a run: what each shows, its series (from the model) and how to read them from the result. */
function plotSpecs(model) {
  const corners = model.wheels.map((w) => w.corner);
  const cornerLabel = (prefix, i) => `${prefix}${i + 1} ${corners[i]}`;
  const coordinates = (unit) => model.dofs.filter((d) => d.unit === unit).map((d) => d.name);
  const coordinateSeries = (names) => names.map((k) => ({ key: k, label: model.dof(k).plain, color: model.colour(k) }));
  const cornerSeries = (prefix) => model.wheels.map((w, i) => ({ key: `${prefix}${i + 1}`, label: cornerLabel(prefix, i), color: model.cornerColour(i) }));
  const bounce = coordinates("m");
  const rotation = coordinates("rad");
  // The body's bounce (the model's coordinate of the body's bounce); its acceleration is written with two dots.
  const body = model.coordinateWhere({ role: "body", motion: "bounce" });
  const accelerationSymbol = `${body.plain[0]}\u0308${body.plain.slice(1)}`;
  return [
    { id: "bounce", title: "Bounce", sub: "axles and body (m)", yLabel: "m", series: coordinateSeries(bounce), data: (r) => bounce.map((k) => r.response[k]) },
    { id: "rotation", title: "Pitch and roll", sub: "(rad)", yLabel: "rad", series: coordinateSeries(rotation), data: (r) => rotation.map((k) => r.response[k]) },
    { id: "road", title: "Road input", sub: "under each wheel (m)", yLabel: "m", series: model.wheelNames.map((w, i) => ({ key: w, label: cornerLabel("y", i), color: model.colour(w) })), data: (r) => model.wheelNames.map((w) => r.road[w]) },
    { id: "z2", title: "Comfort quantity z²", sub: "sum of squared body-corner displacements, the paper's measure (m²)", yLabel: "m²", series: [{ key: "z2", label: "z²", color: "--c-body" }], data: (r) => [r.z2] },
    { id: "accel", title: "Body acceleration", sub: "vertical, at the centre of mass (m/s²)", yLabel: "m/s²", series: [{ key: "a", label: accelerationSymbol, color: "--c-body" }, { key: "aw", label: "Wk-weighted", color: "--c-pitch" }], data: (r) => [r.bodyAcceleration, r.weightedAcceleration ?? new Float64Array(r.time.length).fill(NaN)] },
    { id: "travel", title: "Suspension travel", sub: "body corner minus axle end (m)", yLabel: "m", series: cornerSeries("s"), data: (r) => model.wheels.map((w, i) => r.suspensionTravel[`s${i + 1}`]) },
    { id: "tyre", title: "Dynamic tyre load", sub: "k₁·(road − axle end); positive adds load (N)", yLabel: "N", series: cornerSeries("f"), data: (r) => model.wheels.map((w, i) => r.tyreLoad[`f${i + 1}`]) },
    { id: "energy", title: "Energy in the car", sub: "½q̇ᵀMq̇ + ½Σkδ² (J)", yLabel: "J", series: [{ key: "E", label: "energy", color: "--c-front" }], data: (r) => [r.energy] },
  ];
}

/** A run as a CSV file: every series of the result, with the options and the parameters in the header. */
function downloadCsv(r, model, options, params) {
  const columns = [{ name: "time_s", values: r.time }];
  for (const dof of model.dofs) columns.push({ name: `${dof.name}_${dof.unit}`, values: r.response[dof.name] });
  for (const w of model.wheelNames) columns.push({ name: `${w}_road_m`, values: r.road[w] });
  for (const z of Object.keys(r.corners || {})) columns.push({ name: `${z}_corner_m`, values: r.corners[z] });
  columns.push({ name: "z2_m2", values: r.z2 }, { name: "body_acceleration_mps2", values: r.bodyAcceleration });
  if (r.weightedAcceleration) columns.push({ name: "weighted_acceleration_mps2", values: r.weightedAcceleration });
  for (const s of Object.keys(r.suspensionTravel)) columns.push({ name: `${s}_travel_m`, values: r.suspensionTravel[s] });
  for (const f of Object.keys(r.tyreLoad)) columns.push({ name: `${f}_tyre_load_N`, values: r.tyreLoad[f] });
  columns.push({ name: "energy_J", values: r.energy });
  // A profile's series are summarised, not written out (they may hold a million points).
  const summary = JSON.stringify(options, (key, value) => (ArrayBuffer.isView(value) ? `${value.length} points` : value));
  download("fullcar-transient.csv", toCsv(columns, [`Full-car model, transient response: ${summary}`, parameterComment(params)]));
}

/** The wheels' lift-offs and touch-downs of a run whose tyres could lift, as a list. */
function contactList(r, model) {
  if (r.tyreContact !== "unilateral") return [];
  const events = r.contactEvents ?? [];
  const heading = el("p", { class: "caption contact-events" }, events.length
    ? "Tyres that can lift: every wheel's lift-off and touch-down (the total tyre force, static plus dynamic, never falls below zero)."
    : "Tyres that can lift: no wheel left the road, so the motion is the linear model's.");
  const list = el("ul", { class: "contact-events" }, events.map((e) => el("li", {},
    `${fixed(e.time, 4)} s: ${model.wheel(e.wheel)?.corner ?? e.wheel} wheel (${e.wheel}) ${e.kind === "liftOff" ? "lifts off" : "touches down"}`)));
  return [heading, list];
}

/** The ride measures of a run (ISO 2631-1) and each corner's travel and tyre load, as tables. */
function rideTables(r, corners) {
  const ride = r.ride || {};
  const at = (value, i) => (value == null ? undefined : Array.isArray(value) ? value[i] : value[i] ?? value[String(i)]);
  const summary = el("table", { class: "data ride-table", style: { "max-width": "40rem" } },
    el("caption", { class: "caption", style: { "text-align": "left" } }, "Ride measures over the whole run (ISO 2631-1, vertical, seated)"),
    el("tbody", {},
      // ISO 2631-1 assesses a seated rider at the seat: with one, the comfort band is the seat's.
      ride.seat ? el("tr", {}, el("th", { scope: "row" }, "At the seat: weighted RMS acceleration a", el("sub", {}, "w"), " (Wk)"), el("td", {}, ride.seat.weightedRms == null ? "—" : `${sig(ride.seat.weightedRms, 3)} m/s²`), el("td", { class: "band" }, el("span", { class: "comfort-band" }, ride.comfort || "—"))) : null,
      ride.seat ? el("tr", {}, el("th", { scope: "row" }, "At the seat: unweighted RMS and peak"), el("td", {}, `${sig(ride.seat.unweightedRms, 3)} m/s², peak ${sig(ride.seat.peakAcceleration, 3)} m/s²`), el("td")) : null,
      el("tr", {}, el("th", { scope: "row" }, ride.seat ? "At the body's G₃: weighted RMS acceleration a" : "Weighted RMS acceleration a", el("sub", {}, "w"), " (Wk)"), el("td", {}, ride.weightedRms == null ? "—" : `${sig(ride.weightedRms, 3)} m/s²`), el("td", { class: "band" }, ride.seat ? null : el("span", { class: "comfort-band" }, ride.comfort || "—"))),
      ride.vibrationDoseValue != null ? el("tr", {}, el("th", { scope: "row" }, "Vibration dose value"), el("td", {}, `${sig(ride.vibrationDoseValue, 3)} m/s¹·⁷⁵`), el("td")) : null,
      el("tr", {}, el("th", { scope: "row" }, "Unweighted RMS acceleration"), el("td", {}, `${sig(ride.unweightedRms, 3)} m/s²`), el("td")),
      el("tr", {}, el("th", { scope: "row" }, "Peak acceleration"), el("td", {}, `${sig(ride.peakAcceleration, 3)} m/s²`), el("td")),
    ));
  const cornerTable = el("table", { class: "data", style: { "max-width": "46rem" } },
    el("thead", {}, el("tr", {},
      el("th", { scope: "col" }, "Corner"),
      el("th", { scope: "col" }, "Suspension travel RMS (mm)"),
      el("th", { scope: "col" }, "Travel peak (mm)"),
      el("th", { scope: "col" }, "Dynamic tyre load RMS (N)"),
      el("th", { scope: "col" }, "Peak ÷ static load"))),
    el("tbody", {}, corners.map((corner, i) => {
      const ratio = at(ride.tyreLoadRatioPeak, i);
      return el("tr", {},
        el("th", { scope: "row" }, `${i + 1} · ${corner}`),
        el("td", {}, fixed(at(ride.suspensionTravelRms, i) * 1000, 2)),
        el("td", {}, fixed(at(ride.suspensionTravelPeak, i) * 1000, 2)),
        el("td", {}, sig(at(ride.tyreLoadRms, i), 3)),
        el("td", { class: ratio >= 1 ? "far" : "" }, `${fixed(ratio, 2)}${ratio >= 1 ? " — wheel lifts" : ""}`));
    })));
  const staticLoads = r.staticTyreLoad ? el("p", { class: "caption" }, `Static tyre loads: ${Array.from(r.staticTyreLoad, (v) => `${sig(v, 4)} N`).join(", ")} (${corners.join(", ")}).`) : null;
  return [el("div", { class: "table-wrap" }, summary), el("div", { class: "table-wrap" }, cornerTable), staticLoads].filter(Boolean);
}

/**
 * A factory of labelled number fields that check their range, keep a refused value's message under
 * the solver's field path (ui.errors) and register in `fieldInputs` (so a solver error finds its field).
 */
function numberFields(ui, fieldInputs, invalidate, redraw) {
  return (path, label, unit, get, set, { min = -Infinity, max = Infinity, integer = false } = {}) => {
    const id = uid("tr");
    const input = el("input", { type: "number", id, step: "any", inputmode: "decimal", "aria-describedby": `${id}-error` });
    const error = el("span", { class: "field-error", id: `${id}-error`, role: "alert" });
    input.value = String(get());
    input.addEventListener("input", () => {
      const value = input.value.trim() === "" ? NaN : Number(input.value);
      if (!Number.isFinite(value) || value < min || value > max || (integer && !Number.isInteger(value))) {
        const [low, high] = [Number.isFinite(min), Number.isFinite(max)];
        const range = low && high ? ` from ${min} to ${max}` : low ? ` of at least ${min}` : high ? ` of at most ${max}` : "";
        ui.errors[path] = `${label} must be ${integer ? "a whole number" : "a number"}${range}${unit ? ` ${unit}` : ""}; the plots keep ${get()}${unit ? ` ${unit}` : ""}.`;
      } else {
        delete ui.errors[path];
        set(value);
        invalidate();
      }
      redraw();
    });
    fieldInputs.set(path, { input, error, get, label, unit });
    return { input, error, node: el("label", { class: "control", for: id }, el("span", {}, `${label}${unit ? ` (${unit})` : ""}`), input, error) };
  };
}

/** One card per wheel: its signal's kind and that kind's fields. `rebuild()` after a change of kind. */
function wheelSignals(model, ui, numberField, rebuild) {
  const grid = el("div", { class: "signal-grid" });
  for (const wheel of model.wheels) {
    const signal = ui.signals[wheel.name];
    const kindId = uid(`kind-${wheel.name}`);
    const kinds = [["none", "none"], ...model.info.signals.map((k) => [k.kind, k.name])];
    const kind = el("select", { id: kindId }, kinds.map(([value, label]) => el("option", { value, selected: signal.kind === value }, label)));
    kind.addEventListener("change", () => {
      const next = { kind: kind.value };
      for (const [key, , , fallback] of SIGNAL_FIELDS[kind.value] || []) next[key] = signal[key] ?? fallback;
      ui.signals[wheel.name] = next;
      rebuild();
    });
    const fields = el("div", { class: "fields" });
    for (const [key, label, unit, fallback] of SIGNAL_FIELDS[signal.kind] || []) {
      signal[key] ??= fallback;
      const field = numberField(`wheels.${wheel.name}.${key}`, `${wheel.name} ${label}`, unit, () => ui.signals[wheel.name][key], (v) => { ui.signals[wheel.name][key] = v; });
      fields.append(el("label", { for: field.input.id }, `${label}${unit ? ` (${unit})` : ""}`), field.input, field.error);
      field.error.style.gridColumn = "1 / -1";
    }
    grid.append(el("div", { class: "signal-card" },
      el("h4", {}, el("span", { class: "swatch", style: { background: `var(${model.colour(wheel.name)})` } }), el("label", { for: kindId }, `${wheel.name} · ${wheel.corner}`)),
      el("div", { class: "fields" }, el("span", {}, "signal"), kind), fields));
  }
  return grid;
}

/** A menu of choices kept in step with `get()` by update() (through `menus`). */
function menu(label, options, get, set, menus, invalidate) {
  const select = el("select", { "aria-label": label }, options.map(([v, l]) => el("option", { value: v, selected: get() === v }, l)));
  select.addEventListener("change", () => { set(select.value); invalidate(); });
  menus.push([select, get]);
  return el("label", { class: "control" }, el("span", {}, label), select);
}

/** A bump or pothole driven over: its length, height, speed, sides and shape. */
function bumpControls(ui, numberField, menus, invalidate) {
  return el("div", { class: "controls" },
    numberField("road.length", "Length", "m", () => ui.bump.length, (v) => { ui.bump.length = v; }, { min: 0.01 }).node,
    numberField("road.height", "Height (negative: a hole)", "m", () => ui.bump.height, (v) => { ui.bump.height = v; }).node,
    numberField("road.speed", "Speed", "km/h", () => ui.bump.speedKmh, (v) => { ui.bump.speedKmh = v; }, { min: 0.1 }).node,
    menu("Sides", [["both", "both sides"], ["right", "right side"], ["left", "left side"]], () => ui.bump.sides, (v) => { ui.bump.sides = v; }, menus, invalidate),
    menu("Shape", [["halfSine", "half-sine hump"], ["pulse", "sharp-edged block"]], () => ui.bump.shape, (v) => { ui.bump.shape = v; }, menus, invalidate));
}

/** A random road (ISO 8608): its class, speed and seed. */
function isoControls(ui, numberField, menus, invalidate) {
  const classes = ROAD_CLASSES.map((c) => [c, `class ${roadClassName(c)}`]);
  return el("div", { class: "controls" },
    menu("Road class", classes, () => ui.iso.roadClass, (v) => { ui.iso.roadClass = v; }, menus, invalidate),
    numberField("road.speed", "Speed", "km/h", () => ui.iso.speedKmh, (v) => { ui.iso.speedKmh = v; }, { min: 0.1 }).node,
    numberField("road.seed", "Random seed", "", () => ui.iso.seed, (v) => { ui.iso.seed = v; }, { min: 0, integer: true }).node);
}

/** A road profile driven over (the page's profile: the ready one or a file): where it comes from and the speed. */
function profileControls(ui, numberField, source) {
  return el("div", {}, source.node,
    el("div", { class: "controls" }, numberField("road.speed", "Speed", "km/h", () => ui.drive.speedKmh, (v) => { ui.drive.speedKmh = v; }, { min: 1, max: 720 }).node));
}

/** A segmented choice's buttons, [value, button] each; onPick(value) when one is pressed (update() marks the pressed one). */
function choiceButtons(choices, onPick) {
  return choices.map(([value, label]) => {
    const button = el("button", { type: "button", "aria-pressed": "false" }, label);
    button.addEventListener("click", () => onPick(value));
    return [value, button];
  });
}

/** The composer's controls for the input chosen: the input's buttons, then a signal per wheel, a bump, a random road or a road profile. */
function composerControls(ui, model, { numberField, menus, source, invalidate, rebuild }) {
  const sourceButtons = [["wheels", "Signals per wheel"], ["bump", "Road bump"], ["iso", "Random road (ISO 8608)"], ["profile", "Road profile"]].map(([value, label]) => {
    const button = el("button", { type: "button", "aria-pressed": String(ui.source === value) }, label);
    button.addEventListener("click", () => { ui.source = value; ui.errors = {}; rebuild(); invalidate(); });
    return button;
  });
  const inputs = el("div", { class: "controls" }, el("div", { class: "control" }, el("span", {}, "Input"), el("div", { class: "segmented", role: "group", "aria-label": "Input" }, sourceButtons)));
  const again = () => {
    rebuild();
    invalidate();
  };
  if (ui.source === "wheels") return [inputs, wheelSignals(model, ui, numberField, again)];
  if (ui.source === "bump") return [inputs, bumpControls(ui, numberField, menus, invalidate)];
  if (ui.source === "profile") return [inputs, profileControls(ui, numberField, source)];
  return [inputs, isoControls(ui, numberField, menus, invalidate)];
}

/** A solver refusal shown once: at the field it names, else above the plots (beyondAll(): the parameters beyond road cars). */
function showRefusal(results, fieldInputs, message, beyondAll) {
  // A solver error names its field (err.field: "wheels.y1.height", "timeStep"): show it there too.
  // One message per refusal: at its field when the solver names one, else above the plots.
  const solverError = results.errors.transient;
  const info = results.errorInfo.transient;
  const path = solverError ? info?.field : null;
  const target = path && fieldInputs.get(path.replace(/\[\d+\]/g, ""));
  const beyond = solverError ? beyondAll() : [];
  const kept = results.transient ? "The plots show the last good run." : "No run is shown until then.";
  message.textContent = solverError && !target ? `${solverRefusal(info, { beyond })} ${kept}` : "";
  if (target) {
    target.error.textContent = `${solverRefusal(info, { label: target.label, unit: target.unit, beyond })} ${kept}`;
    target.input.setAttribute("aria-invalid", "true");
  }
}

/**
 * The page's road profile in the view: a new one is taken as it comes (and recomputes the run when
 * the input is the profile); want() asks once for the ready one, when the input needs it.
 */
function watchProfile(ui, ctx, source) {
  const stop = onProfileChange((profile) => {
    if (usesProfile(ui)) ctx.setView({ profile }, { link: false });
    else ui.profile = profile; // for when the profile input is chosen
  });
  let asked = false; // the ready profile is asked for once (a failure is said, not retried on every redraw)
  const want = () => {
    if (!usesProfile(ui) || ui.profile || asked) return;
    asked = true;
    ensureProfile().then((profile) => { if (ui.profile !== profile) ctx.setView({ profile }, { link: false }); })
      .catch((failure) => source.fail(`The ready profile could not be loaded: ${failure?.message ?? failure}. Choose a file instead.`));
  };
  return { stop, want };
}

/** Each number field as the view has it: its value (unless being typed), its error. */
function showFields(fieldInputs, ui) {
  for (const [path, { input, error, get }] of fieldInputs) {
    if (document.activeElement !== input && !ui.errors[path]) input.value = String(get());
    error.textContent = ui.errors[path] || "";
    input.setAttribute("aria-invalid", String(Boolean(ui.errors[path])));
  }
}

/** One card and plot per plotted quantity (plotSpecs), in `grid`, their time axes kept together. */
function transientPlots(model, grid) {
return plotSpecs(model).map((spec) => {
  const card = el("div", { class: "plot-card" }, el("h3", {}, spec.title, el("span", { class: "sub" }, spec.sub)));
  grid.append(card);
  return { spec, card, plot: createPlot(card, { syncKey: "transient", height: 200, xLabel: "time (s)", yLabel: spec.yLabel, xName: "t (s)", xFormat: (v) => `${fixed(v, 3)} s`, series: spec.series }) };
});
}

/** The run's steps and method, and RK4's stability limit, in words. */
function runStats(r, ui) {
  const s = r.stats || {};
  return `${s.steps ?? r.time.length - 1} steps of ${sig(ui.timeStep * 1000, 3)} ms, ${s.method === "rk4" ? "RK4" : "exact discretisation"}${Number.isFinite(s.stabilityLimit) ? `; RK4 is stable below a step of ${sig(s.stabilityLimit * 1000, 3)} ms (highest mode ${fixed(s.highestFrequencyHz, 2)} Hz)` : ""}.`;
}

/** Mount the figure. */
export function mount(container, ctx) {
  const { model } = ctx;
  const ui = defaults(ctx.view, model);
  const presets = model.transientPresets;
  const root = el("div", { class: "transient" });
  const invalidate = () => ctx.setView({});
  const corners = model.wheels.map((w) => w.corner);
  let last = null; // the last run drawn (for the CSV)
  const fieldInputs = new Map(); // solver field path → input, for placing solver errors at their field

  // Case menu.
  const caseId = uid("case");
  const caseSelect = el("select", { id: caseId },
    presets.map((p) => el("option", { value: p.id }, p.name)),
    el("option", { value: "custom" }, "Compose your own…"));
  caseSelect.addEventListener("change", () => {
    const previous = presets.find((p) => p.id === ui.caseId);
    ui.caseId = caseSelect.value;
    ui.errors = {};
    const preset = presets.find((p) => p.id === ui.caseId);
    if (preset) {
      ui.method = preset.options.method ?? ui.method;
      ui.duration = preset.options.duration ?? ui.duration;
      ui.timeStep = preset.options.timeStep ?? ui.timeStep;
    } else if (previous) {
      loadComposerFrom(ui, previous.options, model);
    }
    rebuildComposer();
    invalidate();
  });
  const explanation = el("p", { class: "note" });

  // Common settings: method, duration, time step.
  const methodButtons = choiceButtons([["exact", "Exact (matrix exponential, linear input hold)"], ["rk4", "RK4 (the paper's method)"]], (value) => { ui.method = value; invalidate(); });
  const contactButtons = choiceButtons([["linear", "Linear (pulls as well as pushes)"], ["unilateral", "Can lift (pushes only)"]], (value) => { ui.tyreContact = value; invalidate(); });
  const numberField = numberFields(ui, fieldInputs, invalidate, () => ctx.requestUpdate());
  const duration = numberField("duration", "Duration", "s", () => ui.duration, (v) => { ui.duration = v; }, { min: 0.01, max: 120 });
  const timeStep = numberField("timeStep", "Time step", "s", () => ui.timeStep, (v) => { ui.timeStep = v; }, { min: 1e-5, max: 1 });

  const composer = el("div", { class: "composer" });
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  root.append(
    el("div", { class: "controls" },
      el("div", { class: "control" }, el("label", { for: caseId }, "Case"), caseSelect),
      el("div", { class: "control" }, el("span", {}, "Integration"), el("div", { class: "segmented", role: "group", "aria-label": "Integration method" }, methodButtons.map(([, b]) => b))),
      el("div", { class: "control" }, el("span", {}, "Tyres"), el("div", { class: "segmented", role: "group", "aria-label": "Tyre contact" }, contactButtons.map(([, b]) => b))),
      duration.node, timeStep.node,
    ),
    explanation,
    composer,
  );

  // What the composer's controls depend on; a link can change it behind the figure's back.
  const composerShape = () => [ui.caseId, ui.source, ...model.wheelNames.map((w) => ui.signals[w].kind)].join(" ");
  let builtShape = null;
  const menus = []; // [select, () => the value it shows], kept in step in update()

  function rebuildComposer() {
    builtShape = composerShape();
    menus.length = 0;
    composer.replaceChildren();
    for (const key of [...fieldInputs.keys()]) if (key !== "duration" && key !== "timeStep") fieldInputs.delete(key);
    if (ui.caseId !== "custom") return;
    composer.append(...composerControls(ui, model, { numberField, menus, source, invalidate, rebuild: rebuildComposer }));
  }
  // The page's road profile: the composer shows it, the run drives it; the ready one loads when first asked for.
  const source = profileSource();
  const { stop: stopProfile, want: wantProfile } = watchProfile(ui, ctx, source);
  rebuildComposer();

  // Plots.
  const message = el("p", { class: "figure-error", role: "alert" });
  const warnings = el("ul", { class: "warnings" });
  const stats = el("p", { class: "note" });
  const grid = el("div", { class: "plot-grid" });
  root.append(message, warnings, el("p", { class: "caption interaction-hint" }, "Hover to read values at one instant on every plot; drag across a plot to zoom all of them in time, double-click to zoom out."), grid, el("div", { class: "toolbar" }, csvButton, stats));
  const rideHost = el("div", { class: "ride" });
  root.append(rideHost);
  container.append(root);

  const plots = transientPlots(model, grid);

  csvButton.addEventListener("click", () => {
    if (last) downloadCsv(last, model, transientOptions(ctx.view, model), ctx.params());
  });

  function update(results) {
    const preset = presets.find((p) => p.id === ui.caseId);
    if (caseSelect.value !== ui.caseId) caseSelect.value = ui.caseId;
    if (builtShape !== composerShape()) rebuildComposer();
    for (const [menu, value] of menus) if (menu.value !== value()) menu.value = value();
    explanation.textContent = preset ? preset.explanation : "Compose the input: a signal under each wheel, a bump the car drives over, a random road, or a road profile (the ready one or your own file).";
    wantProfile();
    if (usesProfile(ui)) source.update(ui.profile);
    for (const [value, button] of methodButtons) button.setAttribute("aria-pressed", String(ui.method === value));
    for (const [value, button] of contactButtons) button.setAttribute("aria-pressed", String(ui.tyreContact === value));
    showFields(fieldInputs, ui);
    showRefusal(results, fieldInputs, message, () => beyondRoadCars(model.parameters, ctx.params()));
    const r = results.transient;
    if (!r) return;
    last = r;
    for (const { spec, plot } of plots) plot.update({ data: [r.time, ...spec.data(r)], ariaLabel: `${spec.title} against time` });
    warnings.replaceChildren(...(r.warnings || []).map((w) => el("li", {}, `⚠ ${w}`)));
    stats.textContent = runStats(r, ui);
    rideHost.replaceChildren(...rideTables(r, corners), ...contactList(r, model));
  }

  return {
    update,
    destroy() {
      stopProfile();
      for (const { plot } of plots) plot.destroy();
      root.remove();
    },
  };
}
