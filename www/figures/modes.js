// Figure: the seven natural modes (eq. 20) and the steady-state forced response, animated on a
// drawn car. A 3-D view (own perspective projection on a 2-D canvas, drag or arrow keys to
// rotate) plus an orthographic side view and front view. Displacements are linearised, as in
// the model: a body point at (x forward, y left) moves x3 + x·λ + y·γ, so the front corners move
// x3 + L1·λ ∓ B·γ and the rear corners x3 − L2·λ ∓ B·γ (− on the right, where y1 and y3 are);
// the axle ends move x1 ∓ B·γ1 and x2 ∓ B·γ2.

import { renderMath, formatNumber, announce } from "../lib/math.js";
import { el as h } from "../lib/dom.js";

const CORNER_DRAWN = 0.15; // m: the largest corner displacement as drawn
const FORCED_ROAD = 0.01; // m: road amplitude at each driven wheel for the forced response
const F_MIN = 0.5;
const F_MAX = 30;
const SPEEDS = [1, 1 / 2, 1 / 4, 1 / 10, 1 / 20, 1 / 50];
const SPEED_NAMES = ["1×", "1/2", "1/4", "1/10", "1/20", "1/50"];
// Drawing heights (m); the model has no heights, these only place the parts on the screen.
const Z_AXLE = 0.33;
const Z_BODY = 0.95;
const BODY_THICKNESS = 0.2;
const WHEEL_RADIUS = 0.31;

const COORDINATE_NAMES = {
  x1: "front axle hop",
  x2: "rear axle hop",
  x3: "body bounce",
  lambda: "body pitch",
  gamma1: "front axle roll",
  gamma2: "rear axle roll",
  gamma: "body roll",
};

const WHEEL_CHOICES = [
  { value: "y1", label: "y₁ front right (the paper's case)", wheels: { y1: 0 } },
  { value: "y2", label: "y₂ front left", wheels: { y2: 0 } },
  { value: "y3", label: "y₃ rear right", wheels: { y3: 0 } },
  { value: "y4", label: "y₄ rear left", wheels: { y4: 0 } },
  { value: "all", label: "all four in phase (pure bounce input)", wheels: { y1: 0, y2: 0, y3: 0, y4: 0 } },
  { value: "roll", label: "right up, left down (pure roll input)", wheels: { y1: 0, y2: 180, y3: 0, y4: 180 } },
];

let mountCount = 0;


const sliderToHz = (v) => F_MIN * (F_MAX / F_MIN) ** (v / 1000);
const hzToSlider = (f) => Math.round((1000 * Math.log(f / F_MIN)) / Math.log(F_MAX / F_MIN));

function fractionText(speed) {
  return speed === 1 ? "real time" : `1/${Math.round(1 / speed)} speed`;
}

// ---------- projection ----------

function sub(a, b) { return [a[0] - b[0], a[1] - b[1], a[2] - b[2]]; }
function dot(a, b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
function cross(a, b) { return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]; }
function normalize(a) { const n = Math.hypot(...a); return [a[0] / n, a[1] / n, a[2] / n]; }

/** A camera: perspective from yaw/elevation around a target, or orthographic along an axis. */
function makeCamera({ width, height, target, extent, yaw, elevation, forward, up, perspective }) {
  let f;
  if (forward) f = normalize(forward);
  else f = normalize([-Math.cos(elevation) * Math.cos(yaw), -Math.cos(elevation) * Math.sin(yaw), -Math.sin(elevation)]);
  const r = normalize(cross(f, up ?? [0, 0, 1]));
  const u = cross(r, f);
  const distance = 16;
  const eye = [target[0] - f[0] * distance, target[1] - f[1] * distance, target[2] - f[2] * distance];
  const pixelsPerMetre = Math.min(width / extent[0], height / extent[1]);
  const cx = width / 2;
  const cy = height / 2;
  return {
    project(p) {
      const d = sub(p, eye);
      const xc = dot(d, r);
      const yc = dot(d, u);
      const zc = dot(d, f);
      const k = perspective ? distance / zc : 1;
      return [cx + pixelsPerMetre * k * xc, cy - pixelsPerMetre * k * yc, zc, pixelsPerMetre * k];
    },
    pixelsPerMetre,
  };
}

/** Mounts the modes figure into `container`. */
export function mount(container, state) {
  const id = `fb-modes-${++mountCount}`;
  const reducedMotion = window.matchMedia?.("(prefers-reduced-motion: reduce)").matches ?? false;
  const hasForced = () => typeof state.fc?.forcedShape === "function" || typeof state.fc?.frequencyResponse === "function";

  let selection = { kind: "mode", group: 1, order: 1 }; // or { kind: "forced" }
  let forcedHz = 1.8;
  let forcedWheels = "y1";
  let forced = null; // { amplitude: [7], phaseRad: [7], road: {y1: {amplitude, phaseRad}} }
  let forcedError = "";
  let speedChoice = "auto";
  let playing = !reducedMotion;
  let visible = true;
  let phase = 0; // radians of the oscillation as shown
  let lastTime = 0;
  let frame = 0;
  let yaw = -0.72;
  let elevation = 0.42;
  let colours = {};
  let modes = [];
  let damped = [];

  // ---------- DOM ----------
  const figure = h("figure", { class: "fb-figure fb-modes", "aria-labelledby": `${id}-title` });
  const title = h("figcaption", { class: "fb-title", id: `${id}-title` },
    "Natural modes and forced response — the car moving in each of its seven modes (eq. 20)");

  const main = h("canvas", {
    class: "fb-canvas-main", tabindex: "0", role: "img",
    "aria-roledescription": "rotatable 3-D view",
    "aria-describedby": `${id}-hint`,
  });
  const hint = h("p", { class: "fb-note fb-view-hint", id: `${id}-hint` },
    "Zigzags are springs (k₁ tyres, k₂ front, k₃ rear), cylinders dampers (c₂, c₃; the small tyre damping c₁ is not drawn); the dashed outline is the body at rest. Drag to rotate, or focus the view and use the arrow keys (R resets, Space plays or pauses).");
  const resetView = h("button", { type: "button", class: "fb-reset", text: "Reset view" });
  const side = h("canvas", { class: "fb-canvas-small", role: "img" });
  const front = h("canvas", { class: "fb-canvas-small", role: "img" });
  const views = h("div", { class: "fb-views" },
    h("div", { class: "fb-view-main" }, main, h("div", { class: "fb-view-bar" }, hint, resetView)),
    h("div", { class: "fb-view-small-row" },
      h("figure", { class: "fb-view-small" }, side, h("figcaption", { text: "Side view, from the right: bounce and pitch (front to the right)" })),
      h("figure", { class: "fb-view-small" }, front, h("figcaption", { text: "Front view, from ahead: roll (the car's right, y₁, on the left)" }))));

  const modeButtons = h("div", { class: "fb-mode-buttons", role: "group", "aria-label": "Mode to animate" });
  const forcedButton = h("button", { type: "button", class: "fb-mode-button fb-forced-button", "aria-pressed": "false" },
    h("span", { class: "fb-mode-number", text: "forced" }), h("span", { class: "fb-mode-f", text: "response" }));

  const playButton = h("button", { type: "button", class: "fb-play" });
  const speedSelect = h("select", { "aria-label": "Animation speed" });
  speedSelect.append(new Option("speed: auto (≈1 Hz shown)", "auto"));
  SPEEDS.forEach((speed, k) => speedSelect.append(new Option(`speed: ${SPEED_NAMES[k]}`, String(k))));
  const timeScale = h("span", { class: "fb-time-scale" });
  // The phase ωt of the oscillation as shown; dragging it pauses the animation at that instant.
  const phaseInput = h("input", { type: "range", min: "0", max: "359", step: "1", value: "0", id: `${id}-phase` });
  const phaseOut = h("output", { for: `${id}-phase`, class: "fb-phase-out" });
  const phaseControl = h("span", { class: "fb-phase" }, h("label", { for: `${id}-phase` }, "phase ωt"), phaseInput, phaseOut);
  const playbar = h("div", { class: "fb-toolbar fb-playbar" }, playButton, speedSelect, phaseControl, timeScale);

  const frequencyInput = h("input", { type: "range", min: "0", max: "1000", step: "1", id: `${id}-f`, list: `${id}-ticks` });
  const ticks = h("datalist", { id: `${id}-ticks` });
  const frequencyOut = h("output", { for: `${id}-f`, class: "fb-f-out" });
  const wheelSelect = h("select", { id: `${id}-wheel` });
  for (const choice of WHEEL_CHOICES) wheelSelect.append(new Option(choice.label, choice.value));
  const forcedControls = h("div", { class: "fb-forced-controls", hidden: true },
    h("div", { class: "fb-forced-row" }, h("label", { for: `${id}-f` }, "Excitation frequency (0.5–30 Hz, log scale)"), frequencyOut),
    frequencyInput, ticks,
    h("div", { class: "fb-forced-row" }, h("label", { for: `${id}-wheel` }, "Driven wheel"), wheelSelect),
    h("p", { class: "fb-note", text: "Road amplitude 1 cm at each driven wheel. Slider ticks mark the natural frequencies. Steady state only: the transient has died away." }));
  const forcedUnavailable = h("p", { class: "fb-note", text: "The forced response is not available in this build of the solver.", hidden: true });

  // Not live: it is rewritten on every parameter change; a choice of mode is announced instead.
  const infoPanel = h("div", { class: "fb-mode-info" });
  const scaleNote = h("p", { class: "fb-note fb-scale-note" });
  const shapeCaption = h("p", { class: "fb-note fb-shape-caption", id: `${id}-shape-caption` });
  const shapeTable = h("table", { class: "fb-data-table fb-shape-table", "aria-describedby": `${id}-shape-caption` });
  const shapeHead = h("thead");
  const shapeBody = h("tbody");
  shapeTable.append(shapeHead, shapeBody);

  const side_panel = h("div", { class: "fb-modes-side" },
    modeButtons, playbar, forcedControls, forcedUnavailable, infoPanel, scaleNote, shapeCaption, h("div", { class: "fb-scroll" }, shapeTable));
  figure.append(title, h("div", { class: "fb-modes-layout" }, views, side_panel));
  container.append(figure);

  // Row elements of the shape table, built once: symbol, name, and value cells.
  const shapeRows = [];
  function buildShapeRows() {
    shapeBody.replaceChildren();
    shapeRows.length = 0;
    const dofs = state.results.matrices.dofs;
    dofs.forEach((name, i) => {
      const latex = state.results.matrices.dofsLatex?.[i] ?? name;
      const cells = [h("td"), h("td"), h("td")];
      const bar = h("span", { class: "fb-bar" });
      const barCell = h("td", { class: "fb-left" }, bar);
      const row = h("tr", {}, h("th", { scope: "row", class: "fb-left" }, renderMath(latex)),
        h("td", { class: "fb-left fb-dof-name", text: state.info?.dofs?.[i]?.description ?? name }), ...cells, barCell);
      shapeBody.append(row);
      shapeRows.push({ row, cells, bar, barCell });
    });
  }
  buildShapeRows();

  // ---------- data ----------
  function groupOrder(list, frequencyKey) {
    const counters = {};
    return list.map((item) => {
      counters[item.group] = (counters[item.group] ?? 0) + 1;
      return { ...item, order: counters[item.group], frequency: item[frequencyKey] };
    });
  }

  function massDiagonal() {
    return state.results.matrices.M.map((row, i) => row[i]);
  }

  function modeName(mode) {
    const mass = massDiagonal();
    const dofs = state.results.matrices.dofs;
    const energy = mode.shape.map((v, i) => mass[i] * v * v);
    const total = energy.reduce((a, b) => a + b, 0) || 1;
    const ranked = energy.map((e, i) => ({ i, share: e / total })).sort((a, b) => b.share - a.share);
    const first = ranked[0];
    const second = ranked[1];
    if (second && second.share > 0.3) {
      const together = Math.sign(mode.shape[first.i]) === Math.sign(mode.shape[second.i]);
      const a = COORDINATE_NAMES[dofs[first.i]] ?? dofs[first.i];
      const b = COORDINATE_NAMES[dofs[second.i]] ?? dofs[second.i];
      const common = a.endsWith(" roll") && b.endsWith(" roll") ? `${a.replace(" roll", "")} and ${b}` : `${a} with ${b}`;
      return `${common}, ${together ? "in phase" : "in opposition"}`;
    }
    return COORDINATE_NAMES[dofs[first.i]] ?? dofs[first.i];
  }

  function refreshData() {
    modes = groupOrder(state.results.modes, "frequencyHz");
    damped = groupOrder([...state.results.damped].sort((a, b) => a.naturalFrequencyHz - b.naturalFrequencyHz), "naturalFrequencyHz");
  }

  function selectedMode() {
    if (selection.kind !== "mode") return null;
    return modes.find((m) => m.group === selection.group && m.order === selection.order) ?? modes[0];
  }

  function matchingDamped(mode) {
    return damped.find((d) => d.group === mode.group && d.order === mode.order);
  }

  function computeForced() {
    forced = null;
    forcedError = "";
    if (selection.kind !== "forced") return;
    const choice = WHEEL_CHOICES.find((c) => c.value === forcedWheels);
    const wheels = {};
    for (const [name, phaseDeg] of Object.entries(choice.wheels)) wheels[name] = { amplitude: FORCED_ROAD, phaseDeg };
    const dofs = state.results.matrices.dofs;
    try {
      let amplitude;
      let phaseDeg;
      if (typeof state.fc.forcedShape === "function") {
        const response = state.fc.forcedShape(state.params, { frequencyHz: forcedHz, wheels });
        if (response.unbounded) {
          throw new Error("this is an undamped resonance: with no damping in the mode, the steady-state amplitude is unbounded. Add damping or move the frequency.");
        }
        amplitude = Array.from(response.amplitude);
        phaseDeg = Array.from(response.phaseDeg);
      } else {
        const response = state.fc.frequencyResponse(state.params, { frequenciesHz: [forcedHz], wheels });
        amplitude = dofs.map((name, i) => pickFirst(response.magnitude, i, name));
        phaseDeg = dofs.map((name, i) => pickFirst(response.phaseDeg, i, name));
      }
      if (amplitude.some((v) => !Number.isFinite(v))) throw new Error("the solver returned no amplitude for some coordinates");
      const road = {};
      for (const name of ["y1", "y2", "y3", "y4"]) {
        road[name] = wheels[name] ? { amplitude: FORCED_ROAD, phaseRad: (wheels[name].phaseDeg * Math.PI) / 180 } : { amplitude: 0, phaseRad: 0 };
      }
      forced = { amplitude, phaseRad: phaseDeg.map((p) => ((Number.isFinite(p) ? p : 0) * Math.PI) / 180), road };
    } catch (error) {
      forcedError = String(error?.message ?? error);
    }
  }

  // One value of a frequency-response series for coordinate i at the single frequency asked for.
  function pickFirst(series, i, name) {
    if (series == null) return NaN;
    if (Array.isArray(series) || ArrayBuffer.isView(series)) {
      const item = series[i];
      if (typeof item === "number") return item;
      if (item && item.length != null) return item[0];
      return NaN;
    }
    const item = series[name];
    return typeof item === "number" ? item : item?.[0] ?? NaN;
  }

  // ---------- motion ----------
  // Complex amplitudes (re, im) of the seven coordinates and the four road inputs, unscaled.
  function motionAmplitudes() {
    const mode = selectedMode();
    if (mode) return { q: mode.shape.map((v) => [v, 0]), road: [[0, 0], [0, 0], [0, 0], [0, 0]], frequency: mode.frequencyHz };
    if (forced) {
      return {
        q: forced.amplitude.map((a, i) => [a * Math.cos(forced.phaseRad[i]), a * Math.sin(forced.phaseRad[i])]),
        road: ["y1", "y2", "y3", "y4"].map((n) => [forced.road[n].amplitude * Math.cos(forced.road[n].phaseRad), forced.road[n].amplitude * Math.sin(forced.road[n].phaseRad)]),
        frequency: forcedHz,
      };
    }
    return { q: new Array(7).fill([0, 0]), road: [[0, 0], [0, 0], [0, 0], [0, 0]], frequency: 1 };
  }

  function geometry() {
    const { L1, L2, B } = state.params;
    return { L1, L2, B };
  }

  // Vertical displacement (complex) of body point (x, y), front axle end y, rear axle end y.
  function bodyAt(q, x, y) { return [q[2][0] + x * q[3][0] + y * q[6][0], q[2][1] + x * q[3][1] + y * q[6][1]]; }
  function frontAxleAt(q, y) { return [q[0][0] + y * q[4][0], q[0][1] + y * q[4][1]]; }
  function rearAxleAt(q, y) { return [q[1][0] + y * q[5][0], q[1][1] + y * q[5][1]]; }

  function cornerAmplitudes(amplitudes) {
    const { L1, L2, B } = geometry();
    const { q, road } = amplitudes;
    const list = [];
    for (const y of [-B, B]) {
      list.push(bodyAt(q, L1, y), bodyAt(q, -L2, y), frontAxleAt(q, y), rearAxleAt(q, y));
    }
    return { corners: list.map(([re, im]) => Math.hypot(re, im)), road: road.map(([re, im]) => Math.hypot(re, im)) };
  }

  let drawScale = 1;
  function refreshScale() {
    const amplitudes = motionAmplitudes();
    const { corners, road } = cornerAmplitudes(amplitudes);
    const largest = Math.max(...corners, ...road);
    drawScale = largest > 0 ? CORNER_DRAWN / largest : 1;
  }

  function speedNow() {
    const f = motionAmplitudes().frequency;
    if (speedChoice !== "auto") return SPEEDS[Number(speedChoice)];
    return SPEEDS.find((s) => f * s <= 1.05) ?? SPEEDS[SPEEDS.length - 1];
  }

  // ---------- drawing ----------
  function readColours() {
    const style = getComputedStyle(figure);
    const get = (name, fallback) => style.getPropertyValue(name).trim() || fallback;
    colours = {
      fg: get("--fb-fg", "#1d2125"),
      bg: get("--fb-bg", "#ffffff"),
      muted: get("--fb-muted", "#5b636b"),
      faint: get("--fb-faint", "#9aa1a8"),
      border: get("--fb-border", "#d5d9dd"),
      panel: get("--fb-panel", "#f5f6f7"),
      g1: get("--fb-g1", "#1f77b4"),
      g2: get("--fb-g2", "#d95f02"),
      accent: get("--fb-accent", "#6a3d9a"),
    };
  }

  function sizeCanvas(canvas) {
    const ratio = window.devicePixelRatio || 1;
    const width = Math.max(50, Math.round(canvas.clientWidth * ratio));
    const height = Math.max(50, Math.round(canvas.clientHeight * ratio));
    if (canvas.width !== width || canvas.height !== height) {
      canvas.width = width;
      canvas.height = height;
    }
    return ratio;
  }

  // Scene in world coordinates (m): X forward, Y left, Z up; returns drawable parts.
  function scene(t) {
    const { L1, L2, B } = geometry();
    const amplitudes = motionAmplitudes();
    const c = Math.cos(t);
    const s = Math.sin(t);
    // Real part of A·e^{iωt}: re·cos − im·sin, then the drawing scale.
    const real = ([re, im]) => drawScale * (re * c - im * s);
    const q = amplitudes.q;
    const bodyDz = (x, y) => real(bodyAt(q, x, y));
    const front = L1 + 0.75;
    const rear = -L2 - 0.75;
    const halfWidth = B + 0.1;
    const wheelY = { y1: [L1, -B], y2: [L1, B], y3: [-L2, -B], y4: [-L2, B] };
    const road = {};
    ["y1", "y2", "y3", "y4"].forEach((name, k) => { road[name] = real(amplitudes.road[k]); });
    const axleDz = (name, y) => (name === "y1" || name === "y2" ? real(frontAxleAt(q, y)) : real(rearAxleAt(q, y)));
    return { L1, L2, B, front, rear, halfWidth, wheelY, road, bodyDz, axleDz };
  }

  function drawView(canvas, options) {
    const ratio = sizeCanvas(canvas);
    const ctx = canvas.getContext("2d");
    const width = canvas.width;
    const height = canvas.height;
    ctx.setTransform(1, 0, 0, 1, 0, 0);
    ctx.clearRect(0, 0, width, height);
    const sc = scene(phase);
    const centre = [(sc.front + sc.rear) / 2, 0, 0.62];
    const length = sc.front - sc.rear;
    const camera = options.kind === "main"
      ? makeCamera({ width, height, target: [centre[0], 0, 0.45], extent: [length + 1.2, 3.1], yaw, elevation, perspective: true })
      : options.kind === "side"
        ? makeCamera({ width, height, target: centre, extent: [length + 0.5, 1.75], forward: [0, 1, 0] })
        : makeCamera({ width, height, target: [0, 0, 0.62], extent: [2 * sc.halfWidth + 1.1, 1.75], forward: [-1, 0, 0] });
    const P = (p) => camera.project(p);
    const px = camera.pixelsPerMetre;
    const line = (a, b, colour, lineWidth, dash) => {
      const A = P(a);
      const Bp = P(b);
      ctx.beginPath();
      ctx.setLineDash(dash ?? []);
      ctx.moveTo(A[0], A[1]);
      ctx.lineTo(Bp[0], Bp[1]);
      ctx.strokeStyle = colour;
      ctx.lineWidth = lineWidth;
      ctx.stroke();
      ctx.setLineDash([]);
    };
    const polygon = (points, fill, stroke, alpha = 1, lineWidth = 1) => {
      const projected = points.map(P);
      ctx.beginPath();
      projected.forEach(([x, y], k) => (k ? ctx.lineTo(x, y) : ctx.moveTo(x, y)));
      ctx.closePath();
      if (fill) {
        ctx.globalAlpha = alpha;
        ctx.fillStyle = fill;
        ctx.fill();
        ctx.globalAlpha = 1;
      }
      if (stroke) {
        ctx.strokeStyle = stroke;
        ctx.lineWidth = lineWidth;
        ctx.stroke();
      }
      return projected;
    };
    // Both ends on screen, the segment between them and its unit normal there.
    const segment = (a, b) => {
      const A = P(a);
      const Bp = P(b);
      const dx = Bp[0] - A[0];
      const dy = Bp[1] - A[1];
      const length2d = Math.hypot(dx, dy) || 1;
      return { A, Bp, dx, dy, nx: -dy / length2d, ny: dx / length2d };
    };
    const spring = (a, b, colour, coils = 6) => {
      const { A, Bp, dx, dy, nx, ny } = segment(a, b);
      const amplitude = 0.045 * (A[3] + Bp[3]) / 2;
      ctx.beginPath();
      ctx.moveTo(A[0], A[1]);
      const lead = 0.12;
      ctx.lineTo(A[0] + dx * lead, A[1] + dy * lead);
      const n = coils * 2;
      for (let k = 1; k <= n; k += 1) {
        const f = lead + ((1 - 2 * lead) * (k - 0.5)) / n;
        const sign = k % 2 ? 1 : -1;
        ctx.lineTo(A[0] + dx * f + nx * amplitude * sign, A[1] + dy * f + ny * amplitude * sign);
      }
      ctx.lineTo(A[0] + dx * (1 - lead), A[1] + dy * (1 - lead));
      ctx.lineTo(Bp[0], Bp[1]);
      ctx.strokeStyle = colour;
      ctx.lineWidth = Math.max(1, 0.012 * A[3]);
      ctx.stroke();
    };
    const damper = (a, b, colour) => {
      const { A, Bp, dx, dy, nx, ny } = segment(a, b);
      const w = 0.035 * (A[3] + Bp[3]) / 2;
      const at = (f, side) => [A[0] + dx * f + nx * w * side, A[1] + dy * f + ny * w * side];
      ctx.strokeStyle = colour;
      ctx.lineWidth = Math.max(1, 0.012 * A[3]);
      ctx.beginPath();
      // cylinder fixed to the lower end, open towards the upper end
      ctx.moveTo(A[0], A[1]);
      ctx.lineTo(...at(0.3, 0));
      ctx.moveTo(...at(0.3, -1));
      ctx.lineTo(...at(0.3, 1));
      ctx.moveTo(...at(0.3, -1));
      ctx.lineTo(...at(0.68, -1));
      ctx.moveTo(...at(0.3, 1));
      ctx.lineTo(...at(0.68, 1));
      // piston and rod fixed to the upper end
      ctx.moveTo(...at(0.5, -0.75));
      ctx.lineTo(...at(0.5, 0.75));
      ctx.moveTo(...at(0.5, 0));
      ctx.lineTo(Bp[0], Bp[1]);
      ctx.stroke();
    };
    const text = (p, label, colour, align = "center", size = 12) => {
      const T = P(p);
      ctx.font = `${Math.round(size * ratio)}px system-ui, sans-serif`;
      ctx.fillStyle = colour;
      ctx.textAlign = align;
      ctx.textBaseline = "middle";
      ctx.fillText(label, T[0], T[1]);
    };

    const groupColour = selection.kind === "mode" ? (selectedMode()?.group === 2 ? colours.g2 : colours.g1) : colours.accent;
    const { L1, L2, B, front, rear, halfWidth, wheelY, road, bodyDz, axleDz } = sc;

    // ground: a faint grid (main) or a line (orthographic views)
    if (options.kind === "main") {
      for (let x = Math.ceil(rear - 0.6); x <= front + 0.6; x += 0.5) line([x, -B - 0.9, 0], [x, B + 0.9, 0], colours.border, 1);
      for (let y = -B - 0.9; y <= B + 0.91; y += 0.45) line([rear - 0.6, y, 0], [front + 0.6, y, 0], colours.border, 1);
    } else if (options.kind === "side") {
      line([rear - 1, 0, 0], [front + 1, 0, 0], colours.faint, 1);
    } else {
      line([0, -halfWidth - 1, 0], [0, halfWidth + 1, 0], colours.faint, 1);
    }

    // Parts that sit at one wheel, ordered far to near so nearer ones cover farther ones.
    const wheelOrder = Object.entries(wheelY).map(([name, [x, y]]) => ({ name, x, y, depth: P([x, y, Z_AXLE])[2] }))
      .sort((a, b) => b.depth - a.depth);
    const driven = (name) => selection.kind === "forced" && (WHEEL_CHOICES.find((c) => c.value === forcedWheels)?.wheels[name] != null);

    for (const { name, x, y } of wheelOrder) {
      const zRoad = road[name];
      const patch = [[x - 0.28, y - 0.16, zRoad], [x + 0.28, y - 0.16, zRoad], [x + 0.28, y + 0.16, zRoad], [x - 0.28, y + 0.16, zRoad]];
      polygon(patch, driven(name) ? colours.accent : colours.faint, colours.muted, driven(name) ? 0.7 : 0.35);
      if (Math.abs(zRoad) > 1e-6) line([x, y, 0], [x, y, zRoad], colours.muted, 1, [3, 3]);
      if (options.kind === "main") text([x + 0.5 * Math.sign(x), y * 1.55, zRoad], `${name} ${name === "y1" ? "FR" : name === "y2" ? "FL" : name === "y3" ? "RR" : "RL"}`, colours.muted, "center", 11);
    }

    // axles (beams between their two ends) and wheels; the near axle is drawn after the far one
    const axles = [{ x: L1, names: ["y1", "y2"] }, { x: -L2, names: ["y3", "y4"] }]
      .map((axle) => ({ ...axle, depth: P([axle.x, 0, Z_AXLE])[2] })).sort((a, b) => b.depth - a.depth);
    for (const axle of axles) {
      const [right, left] = axle.names;
      const zRight = Z_AXLE + axleDz(right, -B);
      const zLeft = Z_AXLE + axleDz(left, B);
      const ends = [{ name: right, y: -B, z: zRight }, { name: left, y: B, z: zLeft }]
        .map((end) => ({ ...end, depth: P([axle.x, end.y, end.z])[2] })).sort((a, b) => b.depth - a.depth);
      const drawWheel = (end) => {
        const ring = [];
        for (let k = 0; k < 24; k += 1) {
          const a = (k / 24) * 2 * Math.PI;
          ring.push([axle.x + WHEEL_RADIUS * Math.cos(a), end.y + 0.11 * Math.sign(end.y), end.z + WHEEL_RADIUS * Math.sin(a)]);
        }
        polygon(ring, colours.fg, colours.muted, options.kind === "main" ? 0.12 : 0.08, 1);
        // tyre stiffness k1 between the road patch and the axle end
        spring([axle.x, end.y, road[end.name]], [axle.x, end.y, end.z], colours.fg, 4);
      };
      drawWheel(ends[0]);
      line([axle.x, -B, zRight], [axle.x, B, zLeft], colours.muted, Math.max(2, 0.07 * px));
      drawWheel(ends[1]);
    }

    // suspension: spring k2/k3 and damper c2/c3 side by side at each corner, far ones first
    for (const { name, x, y } of wheelOrder) {
      const zAxleEnd = Z_AXLE + axleDz(name, y);
      const zCorner = Z_BODY + bodyDz(x, y);
      const springOffset = options.kind === "front" ? [0, -0.09 * Math.sign(y), 0] : [-0.1, 0, 0];
      const damperOffset = options.kind === "front" ? [0, 0.09 * Math.sign(y), 0] : [0.1, 0, 0];
      const add = (p, o) => [p[0] + o[0], p[1] + o[1], p[2] + o[2]];
      spring(add([x, y, zAxleEnd], springOffset), add([x, y, zCorner], springOffset), colours.fg, 6);
      damper(add([x, y, zAxleEnd], damperOffset), add([x, y, zCorner], damperOffset), colours.muted);
    }

    // body: a box, only faces that face the camera, and the equilibrium outline
    const corner = (x, y, top) => [x, y, Z_BODY + bodyDz(x, y) + (top ? BODY_THICKNESS : 0)];
    const v = [
      corner(rear, -halfWidth, false), corner(front, -halfWidth, false), corner(front, halfWidth, false), corner(rear, halfWidth, false),
      corner(rear, -halfWidth, true), corner(front, -halfWidth, true), corner(front, halfWidth, true), corner(rear, halfWidth, true),
    ];
    const faces = [
      { idx: [4, 5, 6, 7], shade: 0.25 }, // top
      { idx: [0, 1, 5, 4], shade: 0.3 }, // right side (−Y)
      { idx: [3, 7, 6, 2], shade: 0.3 }, // left side
      { idx: [1, 2, 6, 5], shade: 0.36 }, // front
      { idx: [0, 4, 7, 3], shade: 0.36 }, // rear
      { idx: [0, 3, 2, 1], shade: 0.2 }, // bottom
    ];
    for (const face of faces) {
      const projected = face.idx.map((k) => P(v[k]));
      let area = 0;
      for (let k = 0; k < projected.length; k += 1) {
        const [x0, y0] = projected[k];
        const [x1, y1] = projected[(k + 1) % projected.length];
        area += x0 * y1 - x1 * y0;
      }
      if (area <= 0) continue; // faces away (screen y points down, so front faces wind positively)
      polygon(face.idx.map((k) => v[k]), groupColour, colours.fg, face.shade, 1);
    }
    if (options.kind !== "main") {
      const ghost = options.kind === "side"
        ? [[rear, -halfWidth - 0.5, Z_BODY], [front, -halfWidth - 0.5, Z_BODY], [front, -halfWidth - 0.5, Z_BODY + BODY_THICKNESS], [rear, -halfWidth - 0.5, Z_BODY + BODY_THICKNESS]]
        : [[front + 0.5, -halfWidth, Z_BODY], [front + 0.5, halfWidth, Z_BODY], [front + 0.5, halfWidth, Z_BODY + BODY_THICKNESS], [front + 0.5, -halfWidth, Z_BODY + BODY_THICKNESS]];
      ctx.setLineDash([4 * ratio, 4 * ratio]);
      polygon(ghost, null, colours.faint, 1, 1);
      ctx.setLineDash([]);
    } else {
      const top = [[rear, -halfWidth, Z_BODY + BODY_THICKNESS], [front, -halfWidth, Z_BODY + BODY_THICKNESS], [front, halfWidth, Z_BODY + BODY_THICKNESS], [rear, halfWidth, Z_BODY + BODY_THICKNESS]];
      ctx.setLineDash([4 * ratio, 4 * ratio]);
      polygon(top, null, colours.faint, 1, 1);
      ctx.setLineDash([]);
    }
    // G3, the body's centre of mass, on the top face
    const g = corner(0, 0, true);
    const G = P(g);
    ctx.beginPath();
    ctx.arc(G[0], G[1], 4 * ratio, 0, 2 * Math.PI);
    ctx.fillStyle = colours.fg;
    ctx.fill();
    text([0, 0, g[2] + 0.16], "G₃", colours.fg, "center", 12);
    if (options.kind === "side") {
      text([front + 0.1, 0, 1.55], "front →", colours.muted, "right", 11);
      text([L1, 0, -0.12], "front axle", colours.muted, "center", 10);
      text([-L2, 0, -0.12], "rear axle", colours.muted, "center", 10);
    } else if (options.kind === "front") {
      text([0, -B, -0.12], "right (y₁)", colours.muted, "center", 10);
      text([0, B, -0.12], "left (y₂)", colours.muted, "center", 10);
    } else {
      text([front + 0.35, 0, Z_BODY + 0.1], "front", colours.muted, "center", 11);
    }
  }

  function draw() {
    drawView(main, { kind: "main" });
    drawView(side, { kind: "side" });
    drawView(front, { kind: "front" });
  }

  let drawPending = 0;
  function requestDraw() {
    if (frame || drawPending) return; // the animation loop draws anyway
    drawPending = requestAnimationFrame(() => {
      drawPending = 0;
      draw();
    });
  }

  // ---------- animation ----------
  function running() {
    return playing && visible && !state.ui?.paused && !document.hidden;
  }

  function tick(now) {
    const dt = Math.min(0.1, (now - lastTime) / 1000);
    lastTime = now;
    const f = motionAmplitudes().frequency;
    phase = (phase + 2 * Math.PI * f * speedNow() * dt) % (2 * Math.PI);
    showPhase();
    draw();
    frame = running() ? requestAnimationFrame(tick) : 0;
  }

  function showPhase() {
    const degrees = Math.round((phase * 180) / Math.PI) % 360;
    if (document.activeElement !== phaseInput) phaseInput.value = String(degrees);
    const text = `${degrees}°`;
    if (phaseOut.textContent !== text) {
      phaseOut.textContent = text;
      phaseInput.setAttribute("aria-valuetext", `${degrees} degrees`);
    }
  }

  function syncAnimation() {
    if (running()) {
      if (!frame) {
        lastTime = performance.now();
        frame = requestAnimationFrame(tick);
      }
    } else if (frame) {
      cancelAnimationFrame(frame);
      frame = 0;
      requestDraw();
    }
    const globallyPaused = Boolean(state.ui?.paused);
    playButton.textContent = playing ? "❚❚ Pause" : "▶ Play";
    playButton.setAttribute("aria-label", playing ? "Pause the animation" : "Play the animation");
    playButton.title = globallyPaused ? "All animations are paused on this page" : "";
    playButton.classList.toggle("fb-global-paused", globallyPaused);
  }

  // ---------- panels ----------
  function refreshButtons() {
    if (modeButtons.childElementCount !== modes.length + 1) {
      modeButtons.replaceChildren();
      modes.forEach((mode, k) => {
        const button = h("button", { type: "button", class: "fb-mode-button", "aria-pressed": "false" },
          h("span", { class: "fb-mode-number" }), h("span", { class: "fb-mode-f" }));
        button.addEventListener("click", () => {
          const current = modes[k];
          selection = { kind: "mode", group: current.group, order: current.order };
          phase = 0;
          showPhase();
          refreshAll();
          const d = matchingDamped(current);
          announce(`Mode ${k + 1}: ${modeName(current)}, group ${current.group}, ${current.frequencyHz.toFixed(2)} hertz`
            + (d ? `, damping ratio ${d.dampingRatio.toFixed(2)}` : ""));
        });
        modeButtons.append(button);
      });
      modeButtons.append(forcedButton);
    }
    modes.forEach((mode, k) => {
      const button = modeButtons.children[k];
      button.className = `fb-mode-button fb-group${mode.group}`;
      button.children[0].textContent = `mode ${k + 1}`;
      button.children[1].textContent = `${mode.frequencyHz.toFixed(2)} Hz`;
      const pressed = selection.kind === "mode" && selection.group === mode.group && selection.order === mode.order;
      button.setAttribute("aria-pressed", String(pressed));
      button.setAttribute("aria-label", `Mode ${k + 1}: ${mode.frequencyHz.toFixed(2)} hertz, group ${mode.group}, ${modeName(mode)}`);
    });
    forcedButton.hidden = !hasForced();
    forcedButton.setAttribute("aria-pressed", String(selection.kind === "forced"));
    forcedButton.setAttribute("aria-label", "Forced response to a sinusoidal road");
  }

  function infoRow(label, value) {
    return h("div", { class: "fb-info-row" }, h("span", { class: "fb-info-label", text: label }), h("span", { class: "fb-info-value" }, value));
  }

  function refreshInfo() {
    const dofs = state.results.matrices.dofs;
    const mode = selectedMode();
    const speed = speedNow();
    const f = motionAmplitudes().frequency;
    timeScale.textContent = `${speed === 1 ? "Real time" : fractionText(speed)}: ${f.toFixed(2)} Hz shown at ${(f * speed).toFixed(2)} Hz`
      + (f * speed > 6 ? " — too fast to follow, choose a slower speed" : "");
    forcedControls.hidden = selection.kind !== "forced";
    forcedUnavailable.hidden = hasForced();
    if (mode) {
      const index = modes.indexOf(mode);
      const d = matchingDamped(mode);
      const chip = h("span", { class: `fb-chip fb-group${mode.group}`, text: `group ${mode.group}: ${mode.group === 1 ? "bounce and pitch" : "roll"}` });
      const rows = [
        h("div", { class: "fb-info-title" }, `Mode ${index + 1} — ${modeName(mode)} `, chip),
        infoRow("natural frequency (undamped)", `${mode.frequencyHz.toFixed(3)} Hz  (ω = ${mode.omega.toFixed(2)} rad/s)`),
      ];
      if (d) {
        rows.push(infoRow("with damping", d.oscillatory
          ? `${d.dampedFrequencyHz.toFixed(3)} Hz damped, damping ratio ζ = ${d.dampingRatio.toFixed(3)}`
          : `not oscillatory (overdamped), ζ = ${d.dampingRatio.toFixed(3)}`));
        rows.push(h("p", { class: "fb-note", text: `Damped mode ${d.order} of group ${d.group} by frequency (from the eigenvalues s = ${d.real.toFixed(2)} ± ${d.imag.toFixed(2)}i of the state matrix). Damping is assumed: the paper gives none.` }));
      }
      const paper = state.info?.paperFrequencies?.[`group${mode.group}`]?.[mode.order - 1];
      if (Number.isFinite(paper)) rows.push(infoRow("paper (section 3)", `${paper} Hz, difference ${(100 * (mode.frequencyHz - paper) / paper).toFixed(2)} %`));
      infoPanel.replaceChildren(...rows);
      scaleNote.textContent = `Mode shapes have no absolute size; drawn so that the largest corner moves ${CORNER_DRAWN * 100} cm. Heights of the parts are for drawing only.`;
      main.setAttribute("aria-label", `3-D view of the car moving in mode ${index + 1}, ${mode.frequencyHz.toFixed(2)} hertz, ${modeName(mode)}`);
    } else {
      const choice = WHEEL_CHOICES.find((c) => c.value === forcedWheels);
      const rows = [h("div", { class: "fb-info-title", text: `Forced response at ${forcedHz.toFixed(2)} Hz — road input at ${choice.label.replace(/ \(.*\)$/, "")}` })];
      if (forcedError) rows.push(h("p", { class: "fb-warning", text: `No steady state to show: ${forcedError}` }));
      const near = modes.reduce((best, m) => (Math.abs(Math.log(m.frequencyHz / forcedHz)) < Math.abs(Math.log(best.frequencyHz / forcedHz)) ? m : best), modes[0]);
      if (near && Math.abs(near.frequencyHz - forcedHz) / near.frequencyHz < 0.06) {
        rows.push(h("p", { class: "fb-note", text: `Close to mode ${modes.indexOf(near) + 1} (${near.frequencyHz.toFixed(2)} Hz, ${modeName(near)}): resonance.` }));
      }
      infoPanel.replaceChildren(...rows);
      scaleNote.textContent = `Drawn ×${drawScale.toFixed(drawScale < 10 ? 1 : 0)}: the road moves ${FORCED_ROAD * 100} cm, drawn as ${(FORCED_ROAD * drawScale * 100).toFixed(0)} cm, so that the largest corner or road motion is ${CORNER_DRAWN * 100} cm on screen.`;
      main.setAttribute("aria-label", `3-D view of the car's steady forced motion at ${forcedHz.toFixed(2)} hertz`);
    }
    side.setAttribute("aria-label", "Side view of the same motion, from the right side of the car");
    front.setAttribute("aria-label", "Front view of the same motion, from ahead of the car");

    // shape table
    const mass = massDiagonal();
    if (mode) {
      shapeCaption.textContent = "Mode shape φ (mass-normalised, φᵀMφ = 1), the same shape scaled to its largest component, and each coordinate's share of the kinetic energy.";
      setHead(["", "coordinate", "φ", "φ ÷ max", "energy"]);
      const largest = Math.max(...mode.shape.map(Math.abs)) || 1;
      const energy = mode.shape.map((v, i) => mass[i] * v * v);
      const total = energy.reduce((a, b) => a + b, 0) || 1;
      shapeRows.forEach((r, i) => {
        const v = mode.shape[i];
        r.cells[0].textContent = formatNumber(v, 4);
        r.cells[1].textContent = (v / largest).toFixed(3).replace("-", "−");
        const share = energy[i] / total;
        r.cells[2].textContent = `${(100 * share).toFixed(1)} %`;
        r.bar.style.width = `${Math.max(0, share * 3).toFixed(2)}rem`;
        r.bar.className = `fb-bar fb-bar-g${state.info?.dofs?.[i]?.group ?? (i < 4 ? 1 : 2)}`;
        r.barCell.hidden = false;
        r.row.classList.toggle("fb-inactive", Math.abs(v) < 1e-9 * largest);
      });
    } else {
      shapeCaption.textContent = "Steady-state amplitude and phase of each coordinate (phase relative to the road at the driven wheel), and the paper's nondimensional response, eq. (24): x/y₀, λ·L₂/y₀, B·γ/y₀ with y₀ = 1 cm.";
      setHead(["", "coordinate", "amplitude", "phase", "eq. (24)"]);
      shapeRows.forEach((r, i) => {
        const rotational = (state.info?.dofs?.[i]?.motion ?? (i < 3 ? "bounce" : "roll")) !== "bounce";
        const a = forced ? forced.amplitude[i] : NaN;
        const p = forced ? (forced.phaseRad[i] * 180) / Math.PI : NaN;
        r.cells[0].textContent = Number.isFinite(a) ? (rotational ? `${formatNumber(a * 1000, 3)} mrad` : `${formatNumber(a * 1000, 3)} mm`) : "—";
        r.cells[1].textContent = Number.isFinite(p) ? `${p.toFixed(0).replace("-", "−")}°` : "—";
        const name = dofs[i];
        const factor = name === "lambda" ? state.params.L2 : rotational ? state.params.B : 1;
        r.cells[2].textContent = Number.isFinite(a) ? formatNumber((a * factor) / FORCED_ROAD, 3) : "—";
        r.barCell.hidden = true;
        r.row.classList.remove("fb-inactive");
      });
    }
  }

  let headKey = "";
  function setHead(labels) {
    const key = labels.join("|");
    if (key === headKey) return;
    headKey = key;
    const row = h("tr");
    labels.forEach((label, k) => row.append(h("th", { scope: "col", class: k < 2 || k === 5 ? "fb-left" : "", text: label })));
    if (labels.length === 5) row.append(h("th", { scope: "col", class: "fb-left", text: "" }));
    shapeHead.replaceChildren(row);
  }

  function refreshTicks() {
    ticks.replaceChildren(...modes.filter((m) => m.frequencyHz >= F_MIN && m.frequencyHz <= F_MAX)
      .map((m) => h("option", { value: String(hzToSlider(m.frequencyHz)), label: `${m.frequencyHz.toFixed(2)} Hz` })));
  }

  function refreshAll() {
    refreshData();
    computeForced();
    refreshScale();
    refreshButtons();
    refreshInfo();
    refreshTicks();
    syncAnimation();
    requestDraw();
  }

  // ---------- events ----------
  forcedButton.addEventListener("click", () => {
    selection = { kind: "forced" };
    refreshAll();
    announce(`Forced response at ${forcedHz.toFixed(2)} hertz; choose the frequency and the driven wheel below`);
  });
  playButton.addEventListener("click", () => {
    playing = !playing;
    syncAnimation();
  });
  phaseInput.addEventListener("input", () => {
    playing = false;
    phase = (Number(phaseInput.value) * Math.PI) / 180;
    showPhase();
    syncAnimation();
    requestDraw();
  });
  speedSelect.addEventListener("change", () => {
    speedChoice = speedSelect.value;
    refreshInfo();
  });
  frequencyInput.value = String(hzToSlider(forcedHz));
  frequencyOut.textContent = `${forcedHz.toFixed(2)} Hz`;
  frequencyInput.addEventListener("input", () => {
    forcedHz = sliderToHz(Number(frequencyInput.value));
    frequencyOut.textContent = `${forcedHz.toFixed(2)} Hz`;
    frequencyInput.setAttribute("aria-valuetext", `${forcedHz.toFixed(2)} hertz`);
    refreshAll();
  });
  wheelSelect.addEventListener("change", () => {
    forcedWheels = wheelSelect.value;
    refreshAll();
  });
  resetView.addEventListener("click", () => {
    yaw = -0.72;
    elevation = 0.42;
    requestDraw();
  });

  let drag = null;
  main.addEventListener("pointerdown", (event) => {
    drag = { x: event.clientX, y: event.clientY, yaw, elevation };
    main.setPointerCapture(event.pointerId);
    main.classList.add("fb-dragging");
  });
  main.addEventListener("pointermove", (event) => {
    if (!drag) return;
    yaw = drag.yaw - (event.clientX - drag.x) * 0.01;
    elevation = Math.min(1.45, Math.max(0.03, drag.elevation + (event.clientY - drag.y) * 0.01));
    requestDraw();
  });
  const endDrag = () => {
    drag = null;
    main.classList.remove("fb-dragging");
  };
  main.addEventListener("pointerup", endDrag);
  main.addEventListener("pointercancel", endDrag);
  main.addEventListener("keydown", (event) => {
    const step = event.shiftKey ? 0.3 : 0.08;
    switch (event.key) {
      case "ArrowLeft": yaw += step; break;
      case "ArrowRight": yaw -= step; break;
      case "ArrowUp": elevation = Math.min(1.45, elevation + step); break;
      case "ArrowDown": elevation = Math.max(0.03, elevation - step); break;
      case "r": case "R": case "Home": yaw = -0.72; elevation = 0.42; break;
      case " ": playing = !playing; syncAnimation(); break;
      default: return;
    }
    event.preventDefault();
    requestDraw();
  });

  const visibility = new IntersectionObserver((entries) => {
    visible = entries.some((entry) => entry.isIntersecting);
    syncAnimation();
  });
  visibility.observe(views);
  const onVisibility = () => syncAnimation();
  document.addEventListener("visibilitychange", onVisibility);
  const resize = new ResizeObserver(() => requestDraw());
  resize.observe(views);
  const darkQuery = window.matchMedia?.("(prefers-color-scheme: dark)");
  const onTheme = () => {
    readColours();
    requestDraw();
  };
  darkQuery?.addEventListener?.("change", onTheme);
  // The page's global pause and theme toggle announce themselves on document as well.
  const onPause = () => syncAnimation(); // the page sets state.ui.paused before it says so
  document.addEventListener("fullcar:pause", onPause);
  document.addEventListener("themechange", onTheme);
  const themeObserver = new MutationObserver(onTheme);
  themeObserver.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme", "class"] });

  readColours();
  if (reducedMotion) phase = 0;
  showPhase();
  refreshAll();

  return {
    update(next) {
      state = next;
      if (shapeRows.length !== state.results.matrices.dofs.length) buildShapeRows();
      refreshAll();
    },
    destroy() {
      if (frame) cancelAnimationFrame(frame);
      if (drawPending) cancelAnimationFrame(drawPending);
      frame = 0;
      visibility.disconnect();
      resize.disconnect();
      themeObserver.disconnect();
      darkQuery?.removeEventListener?.("change", onTheme);
      document.removeEventListener("visibilitychange", onVisibility);
      document.removeEventListener("fullcar:pause", onPause);
      document.removeEventListener("themechange", onTheme);
      figure.remove();
    },
  };
}
