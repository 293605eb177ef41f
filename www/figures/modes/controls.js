// The mode view's controls: its DOM (views, mode buttons, play/pause, speed, the phase scrubber,
// the forced response's frequency and driven wheel), and their events: clicks, keys and dragging
// on the 3-D view. Actions go to the callbacks the figure passes in; nothing here holds state.

import { el as h } from "../../lib/dom.js";
import { SPEEDS } from "./geometry.js";
import { clampElevation } from "./camera.js";
import { hz as hzText } from "./info.js";
import { sig } from "../../lib/format.js";

/** The forced response's frequency slider: 0.5–30 Hz on a log scale of 1000 steps. */
export const F_MIN = 0.5;
export const F_MAX = 30;
/** Slider position (0–1000) → frequency, Hz. */
export const sliderToHz = (v) => F_MIN * (F_MAX / F_MIN) ** (v / 1000);
/** Frequency, Hz → slider position (0–1000). */
export const hzToSlider = (f) => Math.round((1000 * Math.log(f / F_MIN)) / Math.log(F_MAX / F_MIN));

const SPEED_NAMES = ["1×", "1/2", "1/4", "1/10", "1/20", "1/50"];

/** The canvases and their captions. */
function buildViews(id) {
  const main = h("canvas", {
    class: "fig-canvas-main", tabindex: "0", role: "img",
    "aria-roledescription": "rotatable 3-D view", "aria-describedby": `${id}-hint`,
  });
  const hint = h("p", { class: "fig-note fig-view-hint", id: `${id}-hint` },
    "Zigzags are springs (k₁ tyres, k₂ front, k₃ rear), cylinders dampers (c₂, c₃; the small tyre damping c₁ is not drawn); the dashed outline is the body at rest. Drag to rotate, or focus the view and use the arrow keys (R resets, Space plays or pauses).");
  const resetView = h("button", { type: "button", class: "fig-reset", text: "Reset view" });
  const side = h("canvas", { class: "fig-canvas-small", role: "img", "aria-label": "Side view of the same motion, from the right side of the car" });
  const front = h("canvas", { class: "fig-canvas-small", role: "img", "aria-label": "Front view of the same motion, from ahead of the car" });
  const frontCaption = h("figcaption");
  const views = h("div", { class: "fig-views" },
    h("div", { class: "fig-view-main" }, main, h("div", { class: "fig-view-bar" }, hint, resetView)),
    h("div", { class: "fig-view-small-row" },
      h("figure", { class: "fig-view-small" }, side, h("figcaption", { text: "Side view, from the right: bounce and pitch (front to the right)" })),
      h("figure", { class: "fig-view-small" }, front, frontCaption)));
  return { main, side, front, frontCaption, resetView, views };
}

/** Play/pause, speed and the phase scrubber (ωt). */
function buildPlaybar(id) {
  const playButton = h("button", { type: "button", class: "fig-play" });
  const speedSelect = h("select", { "aria-label": "Animation speed" });
  speedSelect.append(new Option("speed: auto (≈1 Hz shown)", "auto"));
  SPEEDS.forEach((_, k) => speedSelect.append(new Option(`speed: ${SPEED_NAMES[k]}`, String(k))));
  const timeScale = h("span", { class: "fig-time-scale" });
  // The phase ωt of the oscillation as shown; dragging it pauses the animation at that instant.
  const phaseInput = h("input", { type: "range", min: "0", max: "359", step: "1", value: "0", id: `${id}-phase` });
  const phaseOut = h("output", { for: `${id}-phase`, class: "fig-phase-out" });
  const phaseControl = h("span", { class: "fig-phase" }, h("label", { for: `${id}-phase` }, "phase ωt"), phaseInput, phaseOut);
  const playbar = h("div", { class: "fig-toolbar fig-playbar" }, playButton, speedSelect, phaseControl, timeScale);
  return { playButton, speedSelect, timeScale, phaseInput, phaseOut, playbar };
}

/** The forced response's frequency slider (ticks at the natural frequencies) and driven wheel. */
function buildForcedControls(id, choices) {
  const frequencyInput = h("input", { type: "range", min: "0", max: "1000", step: "1", id: `${id}-f`, list: `${id}-ticks` });
  const ticks = h("datalist", { id: `${id}-ticks` });
  const frequencyOut = h("output", { for: `${id}-f`, class: "fig-f-out" });
  const wheelSelect = h("select", { id: `${id}-wheel` });
  for (const choice of choices) wheelSelect.append(new Option(choice.label, choice.key));
  const forcedControls = h("div", { class: "fig-forced-controls", hidden: true },
    h("div", { class: "fig-forced-row" }, h("label", { for: `${id}-f` }, `Excitation frequency (${F_MIN}–${F_MAX} Hz, log scale)`), frequencyOut),
    frequencyInput, ticks,
    h("div", { class: "fig-forced-row" }, h("label", { for: `${id}-wheel` }, "Driven wheel"), wheelSelect),
    h("p", { class: "fig-note", text: "Road amplitude 1 cm at each driven wheel. Slider ticks mark the natural frequencies. Steady state only: the transient has died away." }));
  return { frequencyInput, ticks, frequencyOut, wheelSelect, forcedControls };
}

const COUNT_WORDS = ["no", "one", "two", "three", "four", "five", "six", "seven", "eight"];

/** The whole figure's DOM; `choices` are the driven-wheel choices ({ key, label }), `count` the car's coordinates. */
export function buildDom(id, choices, count = 7) {
  const figure = h("figure", { class: "fig-figure fig-modes", "aria-labelledby": `${id}-title` });
  const title = h("figcaption", { class: "fig-title", id: `${id}-title` },
    `Natural modes and forced response — the car moving in each of its ${COUNT_WORDS[count] ?? count} modes (eq. 20)`);
  const views = buildViews(id);
  const modeButtons = h("div", { class: "fig-mode-buttons", role: "group", "aria-label": "Mode to animate" });
  // Buttons are named by their visible text (with a hidden tail), so speech input finds them by what they show.
  const forcedButton = h("button", { type: "button", class: "fig-mode-button fig-forced-button", "aria-pressed": "false", title: "Forced response to a sinusoidal road" },
    h("span", { class: "fig-mode-number", text: "forced" }), h("span", { class: "fig-mode-name", text: "response" }),
    h("span", { class: "fig-sr-only", text: " to a sinusoidal road" }));
  const playbar = buildPlaybar(id);
  const forced = buildForcedControls(id, choices);
  // Not live: it is rewritten on every parameter change; a choice of mode is announced instead.
  const infoPanel = h("div", { class: "fig-mode-info" });
  const scaleNote = h("p", { class: "fig-note fig-scale-note" });
  const shapeCaption = h("p", { class: "fig-note fig-shape-caption", id: `${id}-shape-caption` });
  const shapeHead = h("thead");
  const shapeBody = h("tbody");
  const shapeTable = h("table", { class: "fig-data-table fig-shape-table", "aria-describedby": `${id}-shape-caption` }, shapeHead, shapeBody);
  const sidePanel = h("div", { class: "fig-modes-side" },
    modeButtons, playbar.playbar, forced.forcedControls, infoPanel, scaleNote, shapeCaption, h("div", { class: "fig-scroll" }, shapeTable));
  figure.append(title, h("div", { class: "fig-modes-layout" }, views.views, sidePanel));
  return { figure, ...views, modeButtons, forcedButton, ...playbar, ...forced, infoPanel, scaleNote, shapeCaption, shapeHead, shapeBody };
}

/**
 * The mode buttons: one per mode, labelled with the solver's id and name ("1.2" and "body pitch")
 * and its frequency, then the forced-response button. `onSelect(k)` gets the mode's index.
 */
export function showModeButtons(dom, modes, selected, onSelect) {
  // `selected` is the index of the mode shown, or "forced".
  const { modeButtons, forcedButton } = dom;
  if (modeButtons.childElementCount !== modes.length + 1) {
    modeButtons.replaceChildren();
    modes.forEach((_, k) => {
      const button = h("button", { type: "button", class: "fig-mode-button", "aria-pressed": "false" },
        h("span", { class: "fig-mode-number" }), h("span", { class: "fig-mode-name" }), h("span", { class: "fig-mode-f" }), h("span", { class: "fig-sr-only" }));
      button.addEventListener("click", () => onSelect(k));
      modeButtons.append(button);
    });
    modeButtons.append(forcedButton);
  }
  modes.forEach((mode, k) => {
    const button = modeButtons.children[k];
    button.className = `fig-mode-button fig-group${mode.group}`;
    button.children[0].textContent = mode.id;
    button.children[1].textContent = mode.name;
    // A frequency past 10⁴ Hz (a car of absurd size) is written short, without its unit, to fit.
    button.children[2].textContent = mode.frequencyHz < 1e4 ? `${hzText(mode.frequencyHz)} Hz` : sig(mode.frequencyHz, 2);
    button.setAttribute("aria-pressed", String(selected === k));
    button.children[3].textContent = `, group ${mode.group}`;
  });
  forcedButton.setAttribute("aria-pressed", String(selected === "forced"));
}

/** The scrubber and its read-out at phase `phase` (rad); the scrubber is left alone while focused. */
export function showPhase(dom, phase) {
  const degrees = Math.round((phase * 180) / Math.PI) % 360;
  if (document.activeElement !== dom.phaseInput) dom.phaseInput.value = String(degrees);
  const text = `${degrees}°`;
  if (dom.phaseOut.textContent !== text) {
    dom.phaseOut.textContent = text;
    dom.phaseInput.setAttribute("aria-valuetext", `${degrees} degrees`);
  }
}

/** The play button for `playing`, marked when the page's global pause holds every animation. */
export function showPlaying(dom, playing, globallyPaused) {
  dom.playButton.textContent = playing ? "❚❚ Pause" : "▶ Play";
  dom.playButton.setAttribute("aria-label", playing ? "Pause the animation" : "Play the animation");
  dom.playButton.title = globallyPaused ? "All animations are paused on this page" : "";
  dom.playButton.classList.toggle("fig-global-paused", globallyPaused);
}

/** The frequency slider and read-out at `hz`, and the ticks at the modes' frequencies. */
export function showFrequency(dom, hz, modes) {
  if (document.activeElement !== dom.frequencyInput) dom.frequencyInput.value = String(hzToSlider(hz));
  dom.frequencyOut.textContent = `${hzText(hz)} Hz`;
  dom.frequencyInput.setAttribute("aria-valuetext", `${hzText(hz)} hertz`);
  const inRange = modes.filter((m) => m.frequencyHz >= F_MIN && m.frequencyHz <= F_MAX);
  dom.ticks.replaceChildren(...inRange.map((m) => h("option", { value: String(hzToSlider(m.frequencyHz)), label: `${hzText(m.frequencyHz)} Hz` })));
}

/** Drag and arrow keys on the 3-D view rotate it (`rotate(dYaw, dElevation)`); R resets; Space plays. */
function attachOrbit(canvas, actions) {
  let drag = null;
  canvas.addEventListener("pointerdown", (event) => {
    drag = { x: event.clientX, y: event.clientY };
    canvas.setPointerCapture?.(event.pointerId);
    canvas.classList.add("fig-dragging");
  });
  canvas.addEventListener("pointermove", (event) => {
    if (!drag) return;
    actions.rotate(-(event.clientX - drag.x) * 0.01, (event.clientY - drag.y) * 0.01);
    drag = { x: event.clientX, y: event.clientY };
  });
  const endDrag = () => {
    drag = null;
    canvas.classList.remove("fig-dragging");
  };
  canvas.addEventListener("pointerup", endDrag);
  canvas.addEventListener("pointercancel", endDrag);
  canvas.addEventListener("keydown", (event) => {
    const step = event.shiftKey ? 0.3 : 0.08;
    const keys = {
      ArrowLeft: () => actions.rotate(step, 0), ArrowRight: () => actions.rotate(-step, 0),
      ArrowUp: () => actions.rotate(0, step), ArrowDown: () => actions.rotate(0, -step),
      r: actions.resetView, R: actions.resetView, Home: actions.resetView, " ": actions.togglePlay,
    };
    if (!Object.hasOwn(keys, event.key)) return;
    event.preventDefault();
    keys[event.key]();
  });
}

/** The orientation after a rotation by (dYaw, dElevation), the elevation kept in range. */
export function rotated({ yaw, elevation }, dYaw, dElevation) {
  return { yaw: yaw + dYaw, elevation: clampElevation(elevation + dElevation) };
}

/**
 * Wires the controls to `actions` = { selectForced, togglePlay, setPhase(rad), setSpeed(choice),
 * setFrequency(hz), setDriven(key), rotate(dYaw, dElevation), resetView }.
 */
export function wireControls(dom, actions) {
  dom.forcedButton.addEventListener("click", actions.selectForced);
  dom.playButton.addEventListener("click", actions.togglePlay);
  dom.phaseInput.addEventListener("input", () => actions.setPhase((Number(dom.phaseInput.value) * Math.PI) / 180));
  dom.speedSelect.addEventListener("change", () => actions.setSpeed(dom.speedSelect.value));
  dom.frequencyInput.addEventListener("input", () => actions.setFrequency(sliderToHz(Number(dom.frequencyInput.value))));
  dom.wheelSelect.addEventListener("change", () => actions.setDriven(dom.wheelSelect.value));
  dom.resetView.addEventListener("click", actions.resetView);
  attachOrbit(dom.main, actions);
}
