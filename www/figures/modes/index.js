// Figure: the seven natural modes (eq. 20) and the steady-state forced response, animated on a
// drawn car: a 3-D view (own perspective projection on a 2-D canvas, drag or arrow keys to
// rotate) plus an orthographic side view and front view, the mode's frequencies, damping and
// shape beside it. The figure contract: id, needs, computations, viewKeys, mount(el, ctx).
//
// Layout of this folder: geometry.js (pure: where the parts are for a coordinate vector, the
// drawing scale), camera.js (pure: projections fitted to the car, the ground grid), render.js
// (the canvases), controls.js (the DOM and its events), info.js (the text and the table).

import { announce } from "../../lib/math.js";
import { fixed } from "../../lib/format.js";
import {
  coordinateRoles, wheelLayout, drivenChoices, wheelsOption, roadInputs, modeMotion, forcedMotion, restMotion,
  drawScale, sceneAt, speedFor,
} from "./geometry.js";
import { DEFAULT_YAW, DEFAULT_ELEVATION } from "./camera.js";
import { drawView, readColours } from "./render.js";
import { buildDom, wireControls, showModeButtons, showPhase, showPlaying, showFrequency, rotated } from "./controls.js";
import { hz, timeScaleText, modeInfo, forcedInfo, scaleText, shapeTable, showModeShape, showForcedShape } from "./info.js";

/** The panel name used by ?panel= and the page. */
export const id = "modes";
/** Short title. */
export const title = "Natural modes and forced response";
/** The results it reads: the solver's modes (with ids, labels, damped partners) and its own forced shape. */
export const needs = ["modes", "forced"];
/** No link keys of its own: the mode shown and the forced response's settings stay on the page. */
export const viewKeys = {};

const DEFAULT_FORCED_HZ = 1.8;
/** The selection that shows the forced response rather than a mode. */
const FORCED = "forced";

/**
 * The forced response at the chosen frequency and driven wheels (view.forced, view.forcedHz,
 * view.wheels as the solver's wheels option), or null while a mode is shown.
 */
function forced({ car, view }) {
  if (!view?.forced || !view.wheels) return null;
  return car.forcedShape({ frequencyHz: view.forcedHz ?? DEFAULT_FORCED_HZ, wheels: view.wheels });
}

/** The figure's own computations, run by the page's scheduler. */
export const computations = { forced };

/** The car's coordinates, wheels and driven-wheel choices, all from the model. */
function modelFacts(model) {
  const dofs = model.dofs;
  const inputs = model.wheels;
  const wheels = wheelLayout(inputs).map((w, k) => {
    const { plain, corner, short } = inputs[k];
    return { ...w, symbol: plain, corner, label: `${plain} ${short}` };
  });
  const choices = drivenChoices(wheels).map((choice) => ({ ...choice, label: choiceLabel(choice) }));
  const rightFront = wheels.find((w) => w.front && w.right);
  const leftFront = wheels.find((w) => w.front && !w.right);
  return {
    dofs, wheels, choices, groups: model.groups ?? [],
    roles: coordinateRoles(dofs),
    sideLabels: { right: `right (${rightFront?.symbol ?? ""})`, left: `left (${leftFront?.symbol ?? ""})` },
    frontCaption: `Front view, from ahead: roll (the car's right, ${rightFront?.symbol ?? ""}, on the left)`,
  };
}

/** The driven-wheel menu's text for a choice. */
function choiceLabel(choice) {
  if (choice.kind === "bounce") return "all four in phase (pure bounce input)";
  if (choice.kind === "roll") return "right up, left down (pure roll input)";
  return `${choice.wheel.symbol} ${choice.wheel.corner}${choice.wheel.index === 0 ? " (the paper's case)" : ""}`;
}

let mountCount = 0;

/** Mounts the figure into `el`; `ctx` is the page's figure context (contract §6). */
export function mount(el, ctx) {
  const s = createState(el, ctx);
  wireControls(s.dom, actions(s));
  const detach = attachObservers(s);
  showPhase(s.dom, s.phase);
  showFrequency(s.dom, s.forcedHz, []);
  showPlaying(s.dom, s.playing, Boolean(ctx.paused?.()));
  return {
    update(results, view) {
      s.results = results ?? {};
      if (view) s.view = view;
      refresh(s);
    },
    destroy() {
      stopAnimation(s);
      detach();
      s.dom.figure.remove();
    },
  };
}

/** The figure's state: the DOM, the model's facts, what is shown and the animation. */
function createState(el, ctx) {
  const facts = modelFacts(ctx.model);
  const dom = buildDom(`fig-modes-${++mountCount}`, facts.choices, facts.dofs.length);
  dom.frontCaption.textContent = facts.frontCaption;
  el.append(dom.figure);
  const reducedMotion = window.matchMedia?.("(prefers-reduced-motion: reduce)").matches ?? false;
  const view = ctx.view ?? {};
  return {
    ctx, dom, facts,
    table: shapeTable(dom.shapeHead, dom.shapeBody, facts.dofs),
    results: {}, view,
    selected: null, // the id of the mode shown (null: the first), or FORCED
    forcedHz: view.forcedHz ?? DEFAULT_FORCED_HZ,
    drivenKey: view.driven ?? facts.choices[0].key,
    speedChoice: "auto",
    playing: !reducedMotion,
    visible: true,
    phase: 0,
    lastTime: 0,
    frame: 0,
    drawPending: 0,
    orbit: { yaw: DEFAULT_YAW, elevation: DEFAULT_ELEVATION },
    colours: readColours(dom.figure),
    motion: restMotion(facts.dofs.length, facts.wheels.length),
    scale: 1,
  };
}

/** The modes from the results (the solver's list, in its order). */
function modesOf(s) {
  return Array.isArray(s.results.modes) ? s.results.modes : [];
}

/** The mode shown, or null when the forced response is. */
function selectedMode(s) {
  if (s.selected === FORCED) return null;
  const modes = modesOf(s);
  return modes.find((m) => m.id === s.selected) ?? modes[0] ?? null;
}

/** The forced response's result and error for the frequency asked, if any. */
function forcedResult(s) {
  const error = s.results.errors?.forced;
  const result = s.results.forced;
  if (error) return { result: null, error };
  if (result?.unbounded) {
    return { result: null, error: "this is an undamped resonance: with no damping in the mode, the steady-state amplitude is unbounded. Add damping or move the frequency." };
  }
  return { result: result ?? null, error: "" };
}

/** The motion shown and its drawing scale. */
function refreshMotion(s) {
  const { facts } = s;
  const mode = selectedMode(s);
  const { result } = forcedResult(s);
  if (mode) s.motion = modeMotion(mode, facts.wheels.length);
  else if (result) s.motion = forcedMotion(result, roadInputs(facts.wheels, s.view.wheels));
  else s.motion = restMotion(facts.dofs.length, facts.wheels.length);
  if (!mode && !result) s.motion.frequencyHz = s.forcedHz;
  s.scale = drawScale(s.motion, facts.roles, facts.wheels, s.ctx.params());
}

/** Everything but the drawing, after new results, a new choice or a new speed. */
function refresh(s) {
  refreshMotion(s);
  const modes = modesOf(s);
  showModeButtons(s.dom, modes, s.selected === FORCED ? FORCED : modes.indexOf(selectedMode(s)), (k) => selectMode(s, modesOf(s)[k]));
  showFrequency(s.dom, s.forcedHz, modes);
  refreshInfo(s);
  syncAnimation(s);
  requestDraw(s);
}

/** The info panel, the notes, the time scale and the table. */
function refreshInfo(s) {
  const { dom, facts } = s;
  const mode = selectedMode(s);
  const speed = speedFor(s.motion.frequencyHz, s.speedChoice);
  dom.timeScale.textContent = timeScaleText(s.motion.frequencyHz, speed);
  dom.forcedControls.hidden = s.selected !== FORCED;
  dom.scaleNote.textContent = scaleText(!mode, s.scale);
  if (mode) {
    const groupName = facts.groups.find((g) => g.group === mode.group)?.name ?? "";
    dom.infoPanel.replaceChildren(...modeInfo(mode, groupName));
    dom.main.setAttribute("aria-label", `3-D view of the car moving in mode ${mode.label}, ${hz(mode.frequencyHz)} hertz`);
    showModeShape(s.table, dom.shapeCaption, mode);
  } else {
    const { result, error } = forcedResult(s);
    const choice = facts.choices.find((c) => c.key === s.drivenKey) ?? facts.choices[0];
    dom.infoPanel.replaceChildren(...forcedInfo(s.forcedHz, choice.label.replace(/ \(.*\)$/, ""), error, modesOf(s)));
    dom.main.setAttribute("aria-label", `3-D view of the car's steady forced motion at ${hz(s.forcedHz)} hertz`);
    showForcedShape(s.table, dom.shapeCaption, result);
  }
}

/** Shows a mode, from its first instant, and says so. */
function selectMode(s, mode) {
  if (!mode) return;
  s.selected = mode.id;
  s.phase = 0;
  showPhase(s.dom, s.phase);
  if (s.view.forced) s.ctx.setView({ forced: false });
  refresh(s);
  announce(`Mode ${mode.label}, group ${mode.group}, ${hz(mode.frequencyHz)} hertz`
    + (mode.damped ? `, damping ratio ${fixed(mode.damped.dampingRatio, 2)}` : ""));
}

/** Asks the scheduler for the forced response at the current frequency and driven wheels. */
function requestForced(s) {
  const { facts } = s;
  const choice = facts.choices.find((c) => c.key === s.drivenKey) ?? facts.choices[0];
  s.ctx.setView({ forced: true, forcedHz: s.forcedHz, driven: choice.key, wheels: wheelsOption(choice, facts.wheels) });
}

/** The callbacks of the controls. */
function actions(s) {
  return {
    selectForced() {
      s.selected = FORCED;
      requestForced(s);
      refresh(s);
      announce(`Forced response at ${hz(s.forcedHz)} hertz; choose the frequency and the driven wheel below`);
    },
    togglePlay() {
      s.playing = !s.playing;
      syncAnimation(s);
    },
    setPhase(rad) {
      s.playing = false;
      s.phase = rad;
      showPhase(s.dom, s.phase);
      syncAnimation(s);
      requestDraw(s);
    },
    setSpeed(choice) {
      s.speedChoice = choice;
      refreshInfo(s);
    },
    setFrequency(hz) {
      s.forcedHz = hz;
      showFrequency(s.dom, hz, modesOf(s));
      requestForced(s);
    },
    setDriven(key) {
      s.drivenKey = key;
      requestForced(s);
    },
    rotate(dYaw, dElevation) {
      s.orbit = rotated(s.orbit, dYaw, dElevation);
      requestDraw(s);
    },
    resetView() {
      s.orbit = { yaw: DEFAULT_YAW, elevation: DEFAULT_ELEVATION };
      requestDraw(s);
    },
  };
}

// ---------- drawing and animation ----------

/** What the three views draw at the current phase. */
function frameOf(s) {
  const { facts } = s;
  const mode = selectedMode(s);
  const drivenIndices = new Set(s.selected === FORCED
    ? (facts.choices.find((c) => c.key === s.drivenKey)?.wheels ?? []).map((w) => w.index) : []);
  const bodyColour = mode ? (mode.group === 2 ? s.colours.g2 : s.colours.g1) : s.colours.accent;
  return {
    scene: sceneAt(s.motion, s.scale, s.phase, facts.roles, facts.wheels, s.ctx.params()),
    colours: s.colours, bodyColour, labels: facts.sideLabels,
    driven: (index) => drivenIndices.has(index),
    yaw: s.orbit.yaw, elevation: s.orbit.elevation,
  };
}

function draw(s) {
  const frame = frameOf(s);
  drawView(s.dom.main, "main", frame);
  drawView(s.dom.side, "side", frame);
  drawView(s.dom.front, "front", frame);
}

/** One drawing at the next frame, unless the animation draws anyway. */
function requestDraw(s) {
  if (s.frame || s.drawPending) return;
  s.drawPending = requestAnimationFrame(() => {
    s.drawPending = 0;
    draw(s);
  });
}

function running(s) {
  return s.playing && s.visible && !s.ctx.paused?.() && !document.hidden;
}

function tick(s, now) {
  const dt = Math.min(0.1, (now - s.lastTime) / 1000);
  s.lastTime = now;
  const f = s.motion.frequencyHz;
  s.phase = (s.phase + 2 * Math.PI * f * speedFor(f, s.speedChoice) * dt) % (2 * Math.PI);
  showPhase(s.dom, s.phase);
  draw(s);
  s.frame = running(s) ? requestAnimationFrame((t) => tick(s, t)) : 0;
}

/** Starts or stops the animation loop to match play/pause, visibility and the global pause. */
function syncAnimation(s) {
  if (running(s)) {
    if (!s.frame) {
      s.lastTime = performance.now();
      s.frame = requestAnimationFrame((t) => tick(s, t));
    }
  } else if (s.frame) {
    cancelAnimationFrame(s.frame);
    s.frame = 0;
    requestDraw(s);
  }
  showPlaying(s.dom, s.playing, Boolean(s.ctx.paused?.()));
}

function stopAnimation(s) {
  if (s.frame) cancelAnimationFrame(s.frame);
  if (s.drawPending) cancelAnimationFrame(s.drawPending);
  s.frame = 0;
  s.drawPending = 0;
  s.playing = false;
}

/** Visibility, size, theme and the page's global pause; returns the function that detaches them. */
function attachObservers(s) {
  const visibility = new IntersectionObserver((entries) => {
    s.visible = entries.some((entry) => entry.isIntersecting);
    syncAnimation(s);
  });
  visibility.observe(s.dom.views);
  const onVisibility = () => syncAnimation(s);
  document.addEventListener("visibilitychange", onVisibility);
  const resize = new ResizeObserver(() => requestDraw(s));
  resize.observe(s.dom.views);
  const onTheme = () => {
    s.colours = readColours(s.dom.figure);
    requestDraw(s);
  };
  const darkQuery = window.matchMedia?.("(prefers-color-scheme: dark)");
  darkQuery?.addEventListener?.("change", onTheme);
  document.addEventListener("themechange", onTheme);
  const themeObserver = new MutationObserver(onTheme);
  themeObserver.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme", "class"] });
  const unsubscribe = s.ctx.onPauseChange?.(() => syncAnimation(s));
  return () => {
    visibility.disconnect();
    resize.disconnect();
    themeObserver.disconnect();
    darkQuery?.removeEventListener?.("change", onTheme);
    document.removeEventListener("visibilitychange", onVisibility);
    document.removeEventListener("themechange", onTheme);
    if (typeof unsubscribe === "function") unsubscribe();
  };
}
