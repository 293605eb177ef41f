// Design map: the ride/road-holding trade-off over two of the car's parameters. A carpet of the
// Wk-weighted RMS body acceleration (comfort) on a random road, with the contours where the
// wheel-lift probability and the RMS suspension travel reach the limits the reader sets, the
// current car and the best setting that meets both limits marked, and the Pareto front of
// comfort against road holding beside it. The spectra are exact, so the map has no random noise.
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { sig, fixed, formatNumber, kmhPerMps } from "../lib/format.js";
import { cssColor } from "../lib/theme.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { ROAD_CLASSES } from "../lib/signals.js";

export const id = "design";
export const title = "Design map: comfort against road holding";
export const needs = ["designCoarse", "designMap", "designLqr"];

/** Cells per axis: a coarse map within the frame, the fine one once the input settles, drawn as
 * it comes in, a band of rows at a time, so that no frame waits for the whole map. */
const COARSE = 3;
const FINE = 40;
const BAND_ROWS = 1;
/** The map spans the current value divided and multiplied by this factor, log-spaced. */
const SPAN = 4;

function defaults(view) {
  view.x ??= "k2";
  view.y ??= "c2";
  view.roadClass ??= "C";
  view.speedKmh ??= 72;
  view.maxLift ??= 1; // %
  view.maxTravel ??= 30; // mm
  return view;
}

/** Log-spaced values around the current one. */
function axisValues(centre, count) {
  const low = centre / SPAN;
  return Array.from({ length: count }, (_, i) => low * SPAN ** ((2 * i) / (count - 1)));
}

function mapOptions(view, params, count) {
  const v = defaults(view);
  return {
    roadClass: v.roadClass,
    speedMps: v.speedKmh / kmhPerMps,
    x: { name: v.x, values: axisValues(params[v.x], count) },
    y: { name: v.y, values: axisValues(params[v.y], count) },
  };
}

const MEASURES = ["weightedBodyAcceleration", "tyreLoadRatio", "suspensionTravel", "wheelLiftProbability"];

/** The fine map, yielded as it grows: each part the rows computed so far (`rows` of them). */
function* fineMap({ car, view, params }) {
  const options = mapOptions(view, params, FINE);
  const rows = options.y.values;
  const map = { x: options.x, y: options.y, rows: 0, ...Object.fromEntries(MEASURES.map((m) => [m, new Float64Array(rows.length * options.x.values.length)])) };
  for (let j = 0; j < rows.length; j += BAND_ROWS) {
    const band = car.rideMap({ ...options, y: { name: options.y.name, values: rows.slice(j, j + BAND_ROWS) } });
    for (const m of MEASURES) map[m].set(band[m], j * options.x.values.length);
    map.rows = Math.min(rows.length, j + BAND_ROWS);
    yield { ...map };
  }
}

/**
 * What active control buys: LQR designs over a sweep of their weights (travel, tyre deflection
 * and force, the body's accelerations weighing 1) on the same road, each point a whole ride; the
 * ones no other design beats in both comfort and road holding are the LQR front. Yielded a design
 * at a time, since each solves a Riccati equation.
 */
function* lqrFront({ car, view }) {
  const v = defaults(view);
  const road = { roadClass: v.roadClass, speedMps: v.speedKmh / kmhPerMps };
  const points = [];
  for (const travel of [1e3, 1e4, 1e5]) {
    for (const tyre of [1e3, 1e4, 1e5]) {
      for (const force of [1e-8, 1e-7, 1e-6, 1e-5]) {
        const r = car.rideSpectrum({ ...road, control: { kind: "lqr", weights: { travel, tyre, force } } });
        const ratio = Math.max(...Object.keys(r.rms.tyreLoad).map((w) => r.rms.tyreLoad[w] / r.staticLoad[w]));
        points.push({ weights: { travel, tyre, force }, aw: r.rms.weightedBodyAcceleration, tyreLoadRatio: ratio, force: Math.max(...Object.values(r.rms.actuatorForce)) });
        yield { points: [...points], done: false };
      }
    }
  }
  yield { points, done: true };
}

export const computations = {
  designCoarse: ({ car, view, params }) => car.rideMap(mapOptions(view, params, COARSE)),
  designMap: Object.assign(fineMap, { deferred: true }),
  designLqr: Object.assign(lqrFront, { deferred: true }),
};

/** The parameters a map can span: the springs and dampers, as the model lists them. */
const mapChoices = (model) => model.parameters.filter((p) => p.kind === "stiffness" || p.kind === "damping");

/** The link keys this figure owns (the axes' choices come from the model). */
export const viewKeys = (model) => ({
  mapx: { rule: { values: mapChoices(model).map((p) => p.name) }, get: (view) => view.x, set: (view, v) => { view.x = v; }, fallback: "k2" },
  mapy: { rule: { values: mapChoices(model).map((p) => p.name) }, get: (view) => view.y, set: (view, v) => { view.y = v; }, fallback: "c2" },
  mapclass: { rule: { values: ROAD_CLASSES }, get: (view) => view.roadClass, set: (view, v) => { view.roadClass = v; }, fallback: "C" },
  mapkmh: { rule: { number: true, min: 1, max: 700 }, get: (view) => view.speedKmh, set: (view, v) => { view.speedKmh = v; }, fallback: 72 },
});

/** The cells that meet both limits, and the one of them with the least a_w. */
function bestCell(map, maxLift, maxTravel) {
  let best = -1;
  for (let k = 0; k < map.weightedBodyAcceleration.length; k += 1) {
    if (!(map.wheelLiftProbability[k] <= maxLift && map.suspensionTravel[k] <= maxTravel)) continue;
    if (best < 0 || map.weightedBodyAcceleration[k] < map.weightedBodyAcceleration[best]) best = k;
  }
  return best;
}

/** The cells no other cell beats in both a_w and tyre-load ratio, sorted by tyre-load ratio. */
function paretoFront(map) {
  const order = Array.from(map.tyreLoadRatio.keys()).sort((a, b) => map.tyreLoadRatio[a] - map.tyreLoadRatio[b] || map.weightedBodyAcceleration[a] - map.weightedBodyAcceleration[b]);
  const front = [];
  let bestComfort = Infinity;
  for (const k of order) {
    if (map.weightedBodyAcceleration[k] < bestComfort) {
      front.push(k);
      bestComfort = map.weightedBodyAcceleration[k];
    }
  }
  return front;
}

/** The LQR designs no other design beats in both a_w and tyre-load ratio, by tyre-load ratio. */
function lqrParetoFront(points) {
  const sorted = [...points].sort((a, b) => a.tyreLoadRatio - b.tyreLoadRatio || a.aw - b.aw);
  const front = [];
  for (const p of sorted) if (!front.length || p.aw < front[front.length - 1].aw) front.push(p);
  return front;
}

/** Segments where a field on the grid crosses `level` (marching squares, linear along edges). */
function contour(field, nx, ny, level) {
  const segments = [];
  const at = (i, j) => field[j * nx + i];
  for (let j = 0; j + 1 < ny; j += 1) {
    for (let i = 0; i + 1 < nx; i += 1) {
      const corners = [[i, j], [i + 1, j], [i + 1, j + 1], [i, j + 1]];
      const points = [];
      for (let e = 0; e < 4; e += 1) {
        const [a, b] = [corners[e], corners[(e + 1) % 4]];
        const [va, vb] = [at(...a), at(...b)];
        if ((va < level) !== (vb < level) && Number.isFinite(va) && Number.isFinite(vb)) {
          const t = (level - va) / (vb - va);
          points.push([a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])]);
        }
      }
      if (points.length >= 2) segments.push([points[0], points[1]]);
      if (points.length === 4) segments.push([points[2], points[3]]);
    }
  }
  return segments;
}

/** A colour ramp from light to dark for the carpet (low a_w light). */
const RAMP = [[253, 231, 37], [94, 201, 98], [33, 145, 140], [59, 82, 139], [68, 1, 84]];
function rampColour(t) {
  const x = Math.min(1, Math.max(0, t)) * (RAMP.length - 1);
  const i = Math.min(RAMP.length - 2, Math.floor(x));
  const f = x - i;
  const c = RAMP[i].map((v, k) => Math.round(v + f * (RAMP[i + 1][k] - v)));
  return `rgb(${c[0]}, ${c[1]}, ${c[2]})`;
}

export function mount(container, ctx) {
  const { model } = ctx;
  const view = defaults(ctx.view);
  const root = el("div", { class: "design" });
  let shown = null; // { map, nx, ny, options, best, front }

  const choices = mapChoices(model);
  const paramSelect = (key, label) => {
    const selectId = uid(`map${key}`);
    const select = el("select", { id: selectId }, choices.map((p) => el("option", { value: p.name }, `${p.name} — ${p.description}`)));
    select.addEventListener("change", () => {
      const other = key === "x" ? "y" : "x";
      const patch = { [key]: select.value };
      if (view[other] === select.value) patch[other] = view[key];
      ctx.setView(patch);
    });
    return { select, control: el("div", { class: "control" }, el("label", { for: selectId }, label), select) };
  };
  const xChoice = paramSelect("x", "Across (x)");
  const yChoice = paramSelect("y", "Up (y)");
  const classId = uid("mapclass");
  const classSelect = el("select", { id: classId }, ROAD_CLASSES.map((c) => el("option", { value: c }, c)));
  classSelect.addEventListener("change", () => ctx.setView({ roadClass: classSelect.value }));
  const number = (label, key, min, max, unit) => {
    const inputId = uid(`map${key}`);
    const input = el("input", { type: "number", id: inputId, min, max, step: "any" });
    input.addEventListener("change", () => {
      const value = Number(input.value);
      if (value >= min && value <= max) ctx.setView({ [key]: value });
      else input.value = String(view[key]);
    });
    return { input, control: el("div", { class: "control" }, el("label", { for: inputId }, `${label} (${unit})`), input) };
  };
  const speed = number("Speed", "speedKmh", 1, 700, "km/h");
  const maxLift = number("Wheel lift at most", "maxLift", 0.001, 50, "% of the time");
  const maxTravel = number("RMS suspension travel at most", "maxTravel", 0.1, 500, "mm");
  for (const { input } of [maxLift, maxTravel]) input.addEventListener("change", () => ctx.requestUpdate());
  root.append(el("div", { class: "controls" }, xChoice.control, yChoice.control,
    el("div", { class: "control" }, el("label", { for: classId }, "ISO 8608 road class"), classSelect),
    speed.control, maxLift.control, maxTravel.control));

  const message = el("p", { class: "figure-error", role: "alert" });
  const canvas = el("canvas", { class: "design-carpet", role: "img", tabindex: "0", "aria-describedby": uid("carpet") });
  const legend = el("p", { class: "note" });
  const best = el("div", { class: "design-best", "aria-live": "polite" });
  const applyButton = el("button", { type: "button" }, "Use the best setting");
  const lqrNote = el("p", { class: "note" });
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  const paretoCard = el("div", { class: "plot-card" }, el("h3", {}, "Trade-off", el("span", { class: "sub" }, "comfort a_w against road holding: every setting (grey), this car (red) and the Pareto front")));
  const grid = el("div", { class: "plot-grid" }, el("div", { class: "plot-card" }, el("h3", {}, "Comfort map", el("span", { class: "sub" }, "Wk-weighted RMS body acceleration")), canvas, legend), paretoCard);
  root.append(message, grid, best, el("div", { class: "toolbar" }, applyButton, csvButton),
    el("p", { class: "note" }, "Softer springs and dampers isolate the body but let the wheels bounce: the tyre load varies more and the wheel lifts more often. ",
      "The Pareto front lists the settings for which no other setting on the map is better in both comfort and road holding; the engineer's choice lies on it."), lqrNote);
  container.append(root);
  const pareto = createPlot(paretoCard, { height: 300, xLabel: "largest RMS tyre load ÷ static load (%)", yLabel: "a_w (m/s²)", series: [{ key: "front", label: "Pareto front", color: "--c-w1" }], ariaLabel: "Comfort against road holding" });

  applyButton.addEventListener("click", () => {
    if (!shown || shown.best < 0) return;
    const { options, best: k, nx } = shown;
    ctx.setParams({ [options.x.name]: Number(options.x.values[k % nx].toPrecision(4)), [options.y.name]: Number(options.y.values[Math.floor(k / nx)].toPrecision(4)) });
  });
  csvButton.addEventListener("click", () => {
    if (!shown) return;
    const { map, options, nx } = shown;
    const cells = map.weightedBodyAcceleration.length;
    const xs = Array.from({ length: cells }, (_, k) => options.x.values[k % nx]);
    const ys = Array.from({ length: cells }, (_, k) => options.y.values[Math.floor(k / nx)]);
    download("fullcar-design-map.csv", toCsv([
      { name: options.x.name, values: xs }, { name: options.y.name, values: ys },
      { name: "weighted_rms_m_s2", values: map.weightedBodyAcceleration }, { name: "tyre_load_ratio", values: map.tyreLoadRatio },
      { name: "suspension_travel_m", values: map.suspensionTravel }, { name: "wheel_lift_probability", values: map.wheelLiftProbability },
    ], [`Design map on an ISO 8608 class ${options.roadClass} road at ${view.speedKmh} km/h`, parameterComment(ctx.params())]));
  });

  function drawCarpet(growing) {
    const { map, nx, ny, options, best: k } = shown;
    const width = Math.max(240, canvas.parentElement.clientWidth - 24);
    const height = Math.round(width * 0.75);
    const ratio = window.devicePixelRatio || 1;
    canvas.width = width * ratio;
    canvas.height = height * ratio;
    canvas.style.width = `${width}px`;
    canvas.style.height = `${height}px`;
    const g = canvas.getContext("2d");
    g.setTransform(ratio, 0, 0, ratio, 0, 0);
    const pad = { left: 56, bottom: 40, top: 8, right: 32 };
    const w = width - pad.left - pad.right;
    const h = height - pad.top - pad.bottom;
    const values = map.weightedBodyAcceleration.filter(Number.isFinite);
    const low = Math.min(...values);
    const high = Math.max(...values);
    const cx = (i) => pad.left + ((i + 0.5) / nx) * w;
    const cy = (j) => pad.top + h - ((j + 0.5) / ny) * h;
    const cells = (m, columns, rows, count) => {
      for (let j = 0; j < count; j += 1) {
        for (let i = 0; i < columns; i += 1) {
          g.fillStyle = rampColour((Math.log(m.weightedBodyAcceleration[j * columns + i]) - Math.log(low)) / (Math.log(high / low) || 1));
          g.fillRect(pad.left + (i / columns) * w, pad.top + h - ((j + 1) / rows) * h, w / columns + 0.5, h / rows + 0.5);
        }
      }
    };
    cells(map, nx, ny, ny);
    if (growing) cells(growing, growing.x.values.length, growing.y.values.length, growing.rows);
    const line = (field, level, colour, dash) => {
      g.strokeStyle = colour;
      g.lineWidth = 2;
      g.setLineDash(dash);
      g.beginPath();
      for (const [[i0, j0], [i1, j1]] of contour(field, nx, ny, level)) {
        g.moveTo(cx(i0), cy(j0));
        g.lineTo(cx(i1), cy(j1));
      }
      g.stroke();
      g.setLineDash([]);
    };
    line(map.wheelLiftProbability, view.maxLift / 100, cssColor("--c-w1"), []);
    line(map.suspensionTravel, view.maxTravel / 1000, cssColor("--c-front"), [6, 4]);
    const fg = cssColor("--fg");
    g.fillStyle = fg;
    g.strokeStyle = fg;
    g.font = "12px system-ui, sans-serif";
    g.textAlign = "center";
    for (const i of [0, Math.floor((nx - 1) / 2), nx - 1]) g.fillText(sig(options.x.values[i], 3), cx(i), height - 22);
    g.fillText(`${options.x.name} (${model.parameters.find((p) => p.name === options.x.name)?.unit ?? ""})`, pad.left + w / 2, height - 6);
    g.textAlign = "right";
    for (const j of [0, Math.floor((ny - 1) / 2), ny - 1]) g.fillText(sig(options.y.values[j], 3), pad.left - 6, cy(j) + 4);
    g.save();
    g.translate(12, pad.top + h / 2);
    g.rotate(-Math.PI / 2);
    g.textAlign = "center";
    g.fillText(`${options.y.name} (${model.parameters.find((p) => p.name === options.y.name)?.unit ?? ""})`, 0, 0);
    g.restore();
    // The current car sits at the centre of the map (the axes span it ÷ and × SPAN).
    g.lineWidth = 2;
    g.beginPath();
    g.arc(pad.left + w / 2, pad.top + h / 2, 7, 0, 2 * Math.PI);
    g.stroke();
    if (k >= 0) {
      g.beginPath();
      const [bx, by] = [cx(k % nx), cy(Math.floor(k / nx))];
      for (let s = 0; s < 10; s += 1) {
        const r = s % 2 ? 4 : 10;
        const a = -Math.PI / 2 + (s * Math.PI) / 5;
        g.lineTo(bx + r * Math.cos(a), by + r * Math.sin(a));
      }
      g.closePath();
      g.fillStyle = "#ffffff";
      g.fill();
      g.stroke();
    }
    const progress = growing ? `Refining: ${growing.rows} of ${growing.y.values.length} rows of the ${growing.x.values.length} × ${growing.y.values.length} map. ` : "";
    legend.textContent = `${progress}Light is comfortable: a_w from ${sig(low, 3)} to ${sig(high, 3)} m/s². Solid line: wheel lift ${view.maxLift} % of the time; dashed: RMS suspension travel ${view.maxTravel} mm. Circle: this car; star: the most comfortable setting within both limits.`;
    canvas.setAttribute("aria-label", `Map of a_w over ${options.x.name} and ${options.y.name}, ${nx} by ${ny} settings`);
  }

  function drawPareto(lqr) {
    const { map, front, nx, ny } = shown;
    const active = lqr ? lqrParetoFront(lqr.points) : [];
    const centre = Math.floor(ny / 2) * nx + Math.floor(nx / 2);
    const percentOf = (k) => map.tyreLoadRatio[k] * 100;
    const all = Array.from(map.tyreLoadRatio.keys()).filter((k) => k % 5 === 0); // a sample, so the front stays visible
    const comfort = [...map.weightedBodyAcceleration.filter(Number.isFinite), ...active.map((p) => p.aw)];
    const holding = [...Array.from(map.tyreLoadRatio).filter(Number.isFinite).map((r) => r * 100), ...active.map((p) => p.tyreLoadRatio * 100)];
    const [lo, hi] = [Math.min(...holding), Math.max(...holding)];
    pareto.update({
      data: [front.map(percentOf), front.map((k) => map.weightedBodyAcceleration[k])],
      xRange: [lo - 0.03 * (hi - lo), hi + 0.03 * (hi - lo)],
      yRange: [Math.min(...comfort) * 0.95, Math.max(...comfort) * 1.02],
      overlays: [
        { x: all.map(percentOf), y: all.map((k) => map.weightedBodyAcceleration[k]), color: "--fg-muted", label: "every setting on the map" },
        { x: [percentOf(centre)], y: [map.weightedBodyAcceleration[centre]], color: "--c-body", label: "this car" },
        ...(active.length ? [{ x: active.map((p) => p.tyreLoadRatio * 100), y: active.map((p) => p.aw), color: "--c-front", label: "LQR front (active, over its weights)" }] : []),
      ],
    });
    lqrNote.textContent = lqr?.done
      ? `Active control: the ${active.length} LQR designs of ${lqr.points.length} (travel, tyre and force weights swept, the body's accelerations weighing 1) that no other design beats in both measures; the most comfortable reaches a_w = ${sig(active.reduce((m, p) => Math.min(m, p.aw), Infinity), 3)} m/s² where the passive map's best is ${sig(Math.min(...map.weightedBodyAcceleration.filter(Number.isFinite)), 3)} m/s². The gains feed back the car's absolute motion, so they are what an ideal actuator with every state measured could buy.`
      : "The LQR front follows once the input settles.";
  }

  function describeBest() {
    const { map, options, best: k, nx } = shown;
    if (k < 0) {
      best.replaceChildren(el("p", { class: "note warning" }, "No setting on the map meets both limits: relax a limit or choose another pair of parameters."));
      applyButton.disabled = true;
      return;
    }
    applyButton.disabled = false;
    const x = options.x.values[k % nx];
    const y = options.y.values[Math.floor(k / nx)];
    best.replaceChildren(el("p", {}, `Best within the limits: ${options.x.name} = ${sig(x, 4)}, ${options.y.name} = ${sig(y, 4)}, giving a_w = ${sig(map.weightedBodyAcceleration[k], 3)} m/s², `,
      `RMS tyre load ${fixed(map.tyreLoadRatio[k] * 100, 1)} % of static, wheel lift ${formatNumber(map.wheelLiftProbability[k] * 100, 2)} % of the time, RMS travel ${sig(map.suspensionTravel[k] * 1000, 3)} mm.`));
  }

  function update(results) {
    xChoice.select.value = view.x;
    yChoice.select.value = view.y;
    classSelect.value = view.roadClass;
    for (const [{ input }, key] of [[speed, "speedKmh"], [maxLift, "maxLift"], [maxTravel, "maxTravel"]]) if (document.activeElement !== input) input.value = String(view[key]);
    const fine = results.designMap;
    const complete = fine && fine.rows === fine.y.values.length && !results.pending?.designMap;
    const map = complete ? fine : results.designCoarse;
    const refused = results.errors.designCoarse || results.errors.designMap;
    message.textContent = refused ? `The solver refused these settings: ${refused}. The map shows the last good result.` : "";
    if (!map) return;
    const nx = map.x.values.length;
    const ny = map.y.values.length;
    shown = { map, nx, ny, options: { x: map.x, y: map.y, roadClass: view.roadClass }, best: bestCell(map, view.maxLift / 100, view.maxTravel / 1000), front: paretoFront(map) };
    // While the fine map comes in, its rows are drawn over the coarse one.
    const growing = !complete && fine && fine.x.name === map.x.name && fine.y.name === map.y.name ? fine : null;
    drawCarpet(growing);
    drawPareto(results.designLqr);
    describeBest();
  }

  return {
    update,
    destroy() {
      pareto.destroy();
      root.remove();
    },
  };
}
