// The parameters panel: every parameter of the car as a labelled number input with its unit and an
// optional slider, grouped by kind, with the assumed damping values marked and their source given.
// Typing updates the figures live; a value the solver refuses is reported at its field and the
// figures keep the last good car.
import { el, uid } from "../lib/dom.js";
import { symbol, inputValue, sig, formatNumber } from "../lib/format.js";
import { notANumber } from "../lib/messages.js";

export const id = "parameters";
export const title = "The car's parameters";
export const needs = [];

/**
 * The panel's groups: the paper's sixteen parameters by kind first, then each extension of the model
 * (modelInfo marks them `optional`, with the parameter that switches them on in `inPlayWith`),
 * collapsed until the car uses it. An optional parameter no extension group names still gets a group.
 */
const GROUPS = [
  { title: "Masses", has: (p) => !p.optional && p.kind === "mass" },
  { title: "Inertias", has: (p) => !p.optional && p.kind === "inertia" },
  { title: "Stiffness", has: (p) => !p.optional && p.kind === "stiffness" },
  { title: "Damping", has: (p) => !p.optional && p.kind === "damping" },
  { title: "Geometry", has: (p) => !p.optional && (p.kind === "length" || p.kind === "offset") },
  { title: "Anti-roll bars", extension: true, has: (p) => p.optional && p.kind === "torsionalStiffness" },
  { title: "Mass centre off the centre line", extension: true, has: (p) => p.optional && p.inPlayWith === "e" },
  { title: "Driver's seat", extension: true, has: (p) => p.optional && p.inPlayWith === "ms" },
];
const OTHER_EXTENSIONS = { title: "Other extensions", extension: true };
/** Below this width the sidebar stands above the results (style.css): its groups start closed there. */
const NARROW = "(max-width: 980px)";

const SLIDER_STEPS = 1000;
/**
 * A typed value is applied after this pause in typing (ms), or at once on Enter or on leaving the
 * field: never while it is being typed, so that "1e-12" is never applied as "1e-1" on its way.
 */
export const TYPING_PAUSE_MS = 900;

/** The most one pixel of a slider may move its value: 1 %. */
const PIXEL_STEP = 0.01;

/**
 * A slider's range around `value`, as wide as a slider of `widthPx` pixels allows at PIXEL_STEP per
 * pixel (a factor 1.01^(width/2) either way, log; at most two), and re-centred on the value each time
 * the slider is let go, so a few strokes reach any value. A damper slides linearly (down to zero at
 * most: undamped); a part that zero switches off (a bar, an offset) slides linearly over the road
 * cars' range. Without a width (a folded group) the range is provisional: re-made at first touch.
 */
export function sliderRange(kind, value, physical = [0, 1], widthPx = 0) {
  const provisional = !(widthPx > 0);
  const factor = provisional ? 2 : Math.min(2, (1 + PIXEL_STEP) ** (widthPx / 2));
  if (kind === "torsionalStiffness" || kind === "offset") return { log: false, min: Math.min(physical[0], value), max: Math.max(physical[1], value), provisional: false };
  if (!(value > 0)) return { log: false, min: 0, max: Math.max(physical[1], 1), provisional: false };
  if (kind === "damping") return { log: false, min: Math.max(0, value * (2 - factor)), max: value * factor, provisional };
  return { log: true, min: value / factor, max: value * factor, provisional };
}

function toSlider(value, range) {
  const t = range.log
    ? (Math.log(value) - Math.log(range.min)) / (Math.log(range.max) - Math.log(range.min))
    : (value - range.min) / (range.max - range.min);
  return Math.round(Math.min(1, Math.max(0, Number.isFinite(t) ? t : 0)) * SLIDER_STEPS);
}

function fromSlider(position, range) {
  const t = position / SLIDER_STEPS;
  const raw = range.log ? Math.exp(Math.log(range.min) + t * (Math.log(range.max) - Math.log(range.min))) : range.min + t * (range.max - range.min);
  // Round to 3 significant figures so slider values read cleanly in the input and the link.
  return raw === 0 ? 0 : Number(raw.toPrecision(3));
}

/**
 * One parameter's row: its symbol, slider, number field, unit, description, error and warning, with
 * the field applied as typed (TYPING_PAUSE_MS) and the slider re-centred when let go; its entry is
 * kept in `rows` for update().
 */
function parameterRow(parameter, ctx, rows) {
  const id = uid(`param-${parameter.name}`);
  const descriptionId = `${id}-description`;
  const errorId = `${id}-error`;
  const input = el("input", {
    type: "number", id, name: parameter.name, step: "any", inputmode: "decimal",
    "aria-describedby": `${descriptionId} ${errorId} ${errorId}-physical`, autocomplete: "off", spellcheck: "false",
    dataset: { parameter: parameter.name },
  });
  const slider = el("input", {
    type: "range", min: 0, max: SLIDER_STEPS, step: 1,
    "aria-label": `${parameter.name}, ${parameter.description} (slider)`,
    dataset: { parameter: parameter.name },
  });
  const label = el("label", { class: "symbol", for: id, title: parameter.description }, symbol(parameter.latex),
    el("span", { class: "visually-hidden" }, ` (${parameter.name}), ${parameter.unit}`));
  const error = el("p", { class: "field-error", id: errorId, role: "alert", "aria-live": "polite" });
  const warning = el("p", { class: "field-warning", id: `${errorId}-physical`, "aria-live": "polite" });
  const description = el("p", { class: "description", id: descriptionId }, parameter.description,
    parameter.assumed ? el("span", { class: "assumed-tag", title: "The paper gives no value; this one is assumed (see below)" }, "assumed") : null);
  const row = el("div", { class: "param-row", dataset: { parameter: parameter.name } }, label, slider, input, el("span", { class: "unit" }, parameter.unit), description, error, warning);

  // Apply what is typed on a pause, on Enter or on leaving the field (see TYPING_PAUSE_MS).
  let pause = 0;
  let applied = null; // the text last applied, so a pause and a blur do not apply it twice
  const apply = () => {
    clearTimeout(pause);
    pause = 0;
    const text = input.value.trim();
    if (text === applied && !input.validity.badInput) return;
    applied = text;
    const value = text === "" || input.validity.badInput ? NaN : Number(text);
    if (!Number.isFinite(value)) {
      ctx.setParamError(parameter.name, notANumber(parameter, input.validity.badInput ? input.value || "?" : text, ctx.params()[parameter.name]));
      return;
    }
    ctx.setParams({ [parameter.name]: value });
  };
  input.addEventListener("input", () => {
    input.dataset.userText = "1";
    applied = null;
    clearTimeout(pause);
    pause = setTimeout(apply, TYPING_PAUSE_MS);
  });
  input.addEventListener("keydown", (event) => {
    if (event.key === "Enter") apply();
  });
  input.addEventListener("blur", () => {
    // A refused value's text stays in the field (update() keeps it) so the reader can correct it.
    if (pause || input.dataset.userText === "1") apply();
  });
  slider.addEventListener("input", () => {
    const value = fromSlider(Number(slider.value), rows.get(parameter.name).range);
    input.value = inputValue(value);
    input.dataset.userText = "";
    ctx.setParams({ [parameter.name]: value });
  });
  // Let go: the range re-centres on the value reached (see sliderRange).
  const recentre = (value) => {
    const entry = rows.get(parameter.name);
    entry.range = sliderRange(parameter.kind, value, parameter.physicalRange, slider.getBoundingClientRect().width);
    slider.value = String(toSlider(value, entry.range));
  };
  slider.addEventListener("change", () => recentre(fromSlider(Number(slider.value), rows.get(parameter.name).range)));
  // A range made while its group was folded is re-made, for the slider's width, at first touch.
  const firstTouch = () => { if (rows.get(parameter.name).range?.provisional) recentre(ctx.params()[parameter.name]); };
  slider.addEventListener("pointerdown", firstTouch);
  slider.addEventListener("focus", firstTouch);
  rows.set(parameter.name, { row, input, slider, error, warning, parameter, range: null });
  return row;
}

/**
 * One row as the car has it: its slider's range (made anew for a new car, whose sliders' widths
 * come as `width`, or when the value leaves it), the refusal or the warning, and the value shown.
 */
function showRow(entry, value, current, { name, locked, width }) {
  // A new car, or a value beyond the slider's reach (typed, from a link): the range follows it.
  const outside = entry.range && (value < entry.range.min || value > entry.range.max);
  if (width !== undefined || !entry.range || (outside && document.activeElement !== entry.slider)) {
    entry.range = sliderRange(entry.parameter.kind, value, entry.parameter.physicalRange, width ?? entry.slider.getBoundingClientRect().width);
  }
  const message = current.errors[name] || "";
  entry.error.textContent = message;
  entry.input.setAttribute("aria-invalid", message ? "true" : "false");
  // Accepted but beyond every road car: said beside the field, the figures follow it anyway.
  const [low, high] = entry.parameter.physicalRange;
  entry.warning.textContent = !message && (value < low || value > high)
    ? `Beyond road cars (${formatNumber(low, 3)} to ${formatNumber(high, 3)} ${entry.parameter.unit}): the model still computes, but no car is built like this.`
    : "";
  entry.row.classList.toggle("changed", value !== current.base[name]);
  entry.input.disabled = entry.slider.disabled = locked.has(name);
  // Keep what the reader is typing; otherwise show the value in effect.
  const editing = document.activeElement === entry.input || (message && entry.input.dataset.userText === "1");
  if (!editing && Number(entry.input.value) !== value) entry.input.value = inputValue(value);
  if (!editing && entry.input.value === "") entry.input.value = inputValue(value);
  if (document.activeElement !== entry.slider) entry.slider.value = String(toSlider(value, entry.range));
  entry.slider.setAttribute("aria-valuetext", `${sig(value, 4)} ${entry.parameter.unit}`);
}

/** Each group says what in it differs from the preset; an extension opens when the car uses it (unless the reader opened or closed it). */
function showGroups(groups, current) {
  for (const group of groups) {
    const changed = group.parameters.filter((p) => current.params[p.name] !== current.base[p.name]).length;
    const switches = group.parameters.filter((p) => p.inPlayWith === p.name);
    const inPlay = switches.some((p) => current.params[p.name] !== 0);
    const said = [group.extension && switches.length ? (inPlay ? "on" : "off") : "", changed ? `${changed} changed` : ""].filter(Boolean).join(", ");
    const words = said ? `· ${said}` : "";
    if (group.state.textContent !== words) group.state.textContent = words;
    if (group.extension && !group.touched && group.details.open !== inPlay) group.details.open = inPlay;
  }
}

/** What an exercise's lock fixes, in words. */
function lockWords(lockedNames, all) {
  return all
    ? "This exercise fixes the car: its values are shown here, but they cannot be changed."
    : lockedNames.length
      ? `This exercise fixes ${lockedNames.join(", ")}: ${lockedNames.length > 1 ? "those values cannot" : "that value cannot"} be changed here; the others can.`
      : "";
}

/** Mount the panel. */
export function mount(container, ctx) {
  const { model } = ctx;
  const root = el("div", { class: "parameters" });
  const rows = new Map();

  // Preset menu and reset.
  const presetId = uid("preset");
  const presetSelect = el("select", { id: presetId, "aria-describedby": `${presetId}-description` },
    model.presets.map((preset) => el("option", { value: preset.id }, preset.name)));
  presetSelect.addEventListener("change", () => ctx.selectPreset(presetSelect.value));
  const reset = el("button", { type: "button", title: "Set every parameter back to the preset's value" }, "Reset");
  reset.addEventListener("click", () => {
    for (const row of rows.values()) row.input.dataset.userText = "";
    ctx.selectPreset(ctx.car().presetId);
  });
  const presetDescription = el("p", { class: "preset-description", id: `${presetId}-description` });
  const lockNote = el("p", { class: "note lock-note", role: "status", hidden: true });
  root.append(
    el("div", { class: "preset-row" }, el("label", { for: presetId }, "Preset car", presetSelect), reset),
    presetDescription,
    lockNote,
  );

  const slidersId = uid("sliders");
  const slidersToggle = el("input", { type: "checkbox", id: slidersId, checked: true });
  slidersToggle.addEventListener("change", () => root.classList.toggle("hide-sliders", !slidersToggle.checked));
  root.append(el("div", { class: "sliders-toggle" }, slidersToggle, el("label", { for: slidersId }, "Show sliders")));

  const narrow = typeof matchMedia === "function" && matchMedia(NARROW).matches;
  const claimed = new Set();
  const groups = []; // { details, state, parameters, extension, touched }
  const groupList = GROUPS.map((group) => ({ ...group, parameters: model.parameters.filter((p) => group.has(p)) }));
  for (const group of groupList) for (const p of group.parameters) claimed.add(p.name);
  groupList.push({ ...OTHER_EXTENSIONS, parameters: model.parameters.filter((p) => !claimed.has(p.name)) });
  for (const group of groupList) {
    const { parameters } = group;
    if (!parameters.length) continue;
    const state = el("span", { class: "group-state" });
    const details = el("details", { class: "param-group-details", open: !narrow && !group.extension },
      el("summary", {}, el("span", { class: "group-title" }, group.title), state));
    const fieldset = el("fieldset", { class: "param-group" }, el("legend", { class: "visually-hidden" }, group.title));
    details.append(fieldset);
    const entry = { details, state, parameters, extension: Boolean(group.extension), touched: false };
    // Once the reader opens or closes a group, the page leaves it so.
    details.querySelector("summary").addEventListener("click", () => { entry.touched = true; });
    groups.push(entry);
    for (const parameter of parameters) {
      fieldset.append(parameterRow(parameter, ctx, rows));
    }
    if (!group.extension && parameters.some((p) => p.kind === "damping") && model.dampingSource) {
      fieldset.append(el("p", { class: "damping-source" }, el("strong", {}, "Assumed damping. "), model.dampingSource));
    }
    root.append(details);
  }
  container.append(root);

  let lastBase = null;
  function update() {
    const current = ctx.car();
    const preset = current.presets.find((p) => p.id === current.presetId);
    if (presetSelect.value !== current.presetId) presetSelect.value = current.presetId;
    const { modified } = current;
    presetDescription.textContent = preset
      ? `${preset.description || ""}${preset.source ? ` Source: ${preset.source.replace(/\.+$/, "")}.` : ""}${modified ? " (Modified: the dot marks changed values.)" : ""}`
      : "";
    reset.disabled = !modified && !Object.keys(current.errors).length;
    // An exercise may lock the car (or some of its values): those fields are shown but not editable.
    const locked = new Set(current.locked ?? []);
    presetSelect.disabled = locked.size === rows.size;
    if (locked.size === rows.size) reset.disabled = true;
    // Said in words, not only by greyed fields.
    const lockedNames = [...rows.keys()].filter((name) => locked.has(name));
    lockNote.hidden = lockedNames.length === 0;
    lockNote.textContent = lockWords(lockedNames, locked.size === rows.size);
    const baseChanged = lastBase !== current.base;
    lastBase = current.base;
    // The sliders' widths, read at once before anything is written (a new car re-makes every range).
    const widths = baseChanged ? new Map([...rows].map(([name, entry]) => [name, entry.slider.getBoundingClientRect().width])) : null;
    for (const [name, entry] of rows) {
      showRow(entry, current.params[name], current, { name, locked, width: widths?.get(name) });
    }
    showGroups(groups, current);
  }

  return {
    update,
    destroy() {
      root.remove();
    },
  };
}
