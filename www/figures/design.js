// Design map: the ride/road-holding trade-off over two of the car's parameters. A carpet of the
// Wk-weighted RMS body acceleration (comfort) on a random road, with the contours where the
// wheel-lift probability and the RMS suspension travel reach the limits the reader sets, the
// current car and the best setting that meets both limits marked, and the Pareto front of
// comfort against road holding beside it. The spectra are exact, so the map has no random noise.
import { el, uid } from "../lib/dom.js";
import { createPlot, roundLogTicks } from "../lib/plot.js";
import { sig, fixed, formatNumber, kmhPerMps } from "../lib/format.js";
import { cssColor } from "../lib/theme.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { ROAD_CLASSES, SPEED_KMH, SPEED_RULE } from "../lib/signals.js";
import { solverRefusal } from "../lib/messages.js";

export const id = "design";
export const title = "Design map: comfort against road holding";
export const needs = ["designCoarse", "designMap", "designLqr"];
/** What this figure's own results are called in its error line. */
export const resultNames = { designCoarse: "the design map", designMap: "the design map", designLqr: "the LQR front" };
/** The refusals this figure says itself, once, above the map. */
export const reportsErrors = ["designCoarse", "designMap"];

/** Cells per axis: a coarse map within the frame, the fine one once the input settles, drawn as
 * it comes in, a band of rows at a time, so that no frame waits for the whole map. */
const COARSE = 3;
const FINE = 40;
const BAND_ROWS = 1;
/** The map spans its centre divided and multiplied by this factor, log-spaced. */
const SPAN = 4;
/** The limits the reader may set (the inputs' and the link's range). */
const LIFT_RANGE = [0.001, 50]; // % of the time
const TRAVEL_RANGE = [0.1, 500]; // mm

function defaults(view) {
  view.x ??= "k2";
  view.y ??= "c2";
  view.roadClass ??= "C";
  view.speedKmh ??= 72;
  view.maxLift ??= 1; // %
  view.maxTravel ??= 30; // mm
  return view;
}

/** Log-spaced values around the centre. */
function axisValues(centre, count) {
  const low = centre / SPAN;
  return Array.from({ length: count }, (_, i) => low * SPAN ** ((2 * i) / (count - 1)));
}

/**
 * The map's centre [x, y]: the one the reader fixed (view.centre, set by *Use the best setting*
 * and the re-centring buttons), else the car's own values. A fixed centre does not move when the
 * car does, so that the map, and so its best setting, stay the same once the car has taken it.
 */
function mapCentre(view, params) {
  const v = defaults(view);
  return v.centre ?? [params[v.x], params[v.y]];
}

function mapOptions(view, params, count) {
  const v = defaults(view);
  const [cx, cy] = mapCentre(v, params);
  return {
    roadClass: v.roadClass,
    speedMps: v.speedKmh / kmhPerMps,
    x: { name: v.x, values: axisValues(cx, count) },
    y: { name: v.y, values: axisValues(cy, count) },
  };
}

/** The ride of the car itself (a map of one cell at its own values), for the trade-off plot. */
function carCell(car, view, params) {
  const v = defaults(view);
  return car.rideMap({ roadClass: v.roadClass, speedMps: v.speedKmh / kmhPerMps, x: { name: v.x, values: [params[v.x]] }, y: { name: v.y, values: [params[v.y]] } });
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
  designCoarse: ({ car, view, params }) => Object.assign(car.rideMap(mapOptions(view, params, COARSE)), { car: carCell(car, view, params) }),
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
  mapkmh: { rule: SPEED_RULE, get: (view) => view.speedKmh, set: (view, v) => { view.speedKmh = v; }, fallback: 72 },
  maplift: { rule: { number: true, min: LIFT_RANGE[0], max: LIFT_RANGE[1] }, get: (view) => view.maxLift, set: (view, v) => { view.maxLift = v; }, fallback: 1 },
  maptravel: { rule: { number: true, min: TRAVEL_RANGE[0], max: TRAVEL_RANGE[1] }, get: (view) => view.maxTravel, set: (view, v) => { view.maxTravel = v; }, fallback: 30 },
  // The fixed centre, when there is one (absent: the map is centred on the car).
  mapcentre: {
    rule: { tuple: [{ number: true, min: Number.MIN_VALUE }, { number: true, min: Number.MIN_VALUE }] },
    get: (view) => view.centre,
    set: (view, v) => { view.centre = v; },
    fallback: undefined,
  },
});

/** Where value v sits across a map axis of log-spaced cell centres: 0 at the first cell's outer edge, 1 at the last's. */
function axisFraction(values, v) {
  const n = values.length;
  if (n < 2) return 0.5;
  const step = Math.log(values[n - 1] / values[0]) / (n - 1);
  return (Math.log(v / values[0]) / step + 0.5) / n;
}

/** The values at an axis's outer edges (fractions 0 and 1). */
function axisExtent(values) {
  const n = values.length;
  const half = n < 2 ? Math.sqrt(SPAN) : Math.sqrt(values[n - 1] / values[0]) ** (1 / (n - 1));
  return [values[0] / half, values[n - 1] * half];
}

/** The map's edges a cell lies on: for each axis, "low", "high" or null. */
function edgesOf(k, nx, ny) {
  const [i, j] = [k % nx, Math.floor(k / nx)];
  return { x: i === 0 ? "low" : i === nx - 1 ? "high" : null, y: j === 0 ? "low" : j === ny - 1 ? "high" : null };
}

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

/** Show or hide a node (hidden, and out of the layout whatever the stylesheet gives its kind). */
function showIf(node, visible) {
  node.hidden = !visible;
  node.style.display = visible ? "" : "none";
}

/** A setting as the page applies it: four significant figures, as the parameter fields show it. */
const applied = (value) => Number(value.toPrecision(4));

/** The map's controls: the two parameters, the road, the speed and the two limits; sync() shows the view's values. */
function mapControls(model, view, ctx) {
  const choices = mapChoices(model);
  const paramSelect = (key, label) => {
    const selectId = uid(`map${key}`);
    const select = el("select", { id: selectId }, choices.map((p) => el("option", { value: p.name }, `${p.name} — ${p.description}`)));
    select.addEventListener("change", () => {
      const other = key === "x" ? "y" : "x";
      // A fixed centre belongs to the pair it was fixed for: a new pair is centred on the car.
      const patch = { [key]: select.value, centre: undefined };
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
  const speed = number("Speed", "speedKmh", SPEED_KMH.min, SPEED_KMH.max, "km/h");
  const maxLift = number("Wheel lift at most", "maxLift", ...LIFT_RANGE, "% of the time");
  const maxTravel = number("RMS suspension travel at most", "maxTravel", ...TRAVEL_RANGE, "mm");
  const node = el("div", { class: "controls" }, xChoice.control, yChoice.control,
    el("div", { class: "control" }, el("label", { for: classId }, "ISO 8608 road class"), classSelect),
    speed.control, maxLift.control, maxTravel.control);
  const sync = () => {
    xChoice.select.value = view.x;
    yChoice.select.value = view.y;
    classSelect.value = view.roadClass;
    for (const [{ input }, key] of [[speed, "speedKmh"], [maxLift, "maxLift"], [maxTravel, "maxTravel"]]) if (document.activeElement !== input) input.value = String(view[key]);
  };
  return { node, sync };
}

/** The best cell's values [x, y] on the map shown. */
const bestValues = (shown) => [shown.options.x.values[shown.best % shown.nx], shown.options.y.values[Math.floor(shown.best / shown.nx)]];

/** Where this car sits on the map, as fractions across and up (outside 0…1: off the map). */
function carPlace(shown, params) {
  const { options } = shown;
  return { fx: axisFraction(options.x.values, params[options.x.name]), fy: axisFraction(options.y.values, params[options.y.name]) };
}

/** The map shown as CSV: each setting's two parameters and four measures. */
function mapCsv({ map, options, nx }, view, params) {
  const cells = map.weightedBodyAcceleration.length;
  const xs = Array.from({ length: cells }, (_, k) => options.x.values[k % nx]);
  const ys = Array.from({ length: cells }, (_, k) => options.y.values[Math.floor(k / nx)]);
  return toCsv([
    { name: options.x.name, values: xs }, { name: options.y.name, values: ys },
    { name: "weighted_rms_m_s2", values: map.weightedBodyAcceleration }, { name: "tyre_load_ratio", values: map.tyreLoadRatio },
    { name: "suspension_travel_m", values: map.suspensionTravel }, { name: "wheel_lift_probability", values: map.wheelLiftProbability },
  ], [`Design map on an ISO 8608 class ${options.roadClass} road at ${view.speedKmh} km/h`, parameterComment(params)]);
}

/**
 * The carpet: each setting's a_w as a colour (the fine map's rows over the coarse one while it
 * grows), the contours of the two limits, the log axes, this car and the best setting.
 */
function drawCarpet({ canvas, legend }, shown, { view, params, unitOf }, growing) {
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
  drawAxes(g, options, { pad, w, h, height }, unitOf);
  const { fx, fy } = carPlace(shown, params);
  const clamp = (f) => Math.min(1, Math.max(0, f));
  drawMarks(g, { fx, fy }, k >= 0 ? [cx(k % nx), cy(Math.floor(k / nx))] : null, { pad, w, h });
  const progress = growing ? `Refining: ${growing.rows} of ${growing.y.values.length} rows of the ${growing.x.values.length} × ${growing.y.values.length} map. ` : "";
  const [x0, x1] = [options.x.values[0], options.x.values[nx - 1]];
  const [y0, y1] = [options.y.values[0], options.y.values[ny - 1]];
  legend.textContent = `${progress}The map spans ${options.x.name} from ${formatNumber(x0, 4)} to ${formatNumber(x1, 4)} ${unitOf(options.x.name)} and ${options.y.name} from ${formatNumber(y0, 4)} to ${formatNumber(y1, 4)} ${unitOf(options.y.name)}, on log scales. Light is comfortable: a_w from ${sig(low, 3)} to ${sig(high, 3)} m/s². Solid line: wheel lift ${view.maxLift} % of the time; dashed: RMS suspension travel ${view.maxTravel} mm. Circle: this car${clamp(fx) !== fx || clamp(fy) !== fy ? " (off the map: the circle sits at the edge it lies beyond)" : ""}; star: the most comfortable setting within both limits.`;
  canvas.setAttribute("aria-label", `Map of a_w over ${options.x.name} and ${options.y.name}, ${nx} by ${ny} settings`);
}

/** The carpet's log axes: round ticks, each axis's parameter and unit. */
function drawAxes(g, options, { pad, w, h, height }, unitOf) {
  const fg = cssColor("--fg");
  g.fillStyle = fg;
  g.strokeStyle = fg;
  g.font = "12px system-ui, sans-serif";
  g.lineWidth = 1;
  // Round ticks (1, 2 and 5 × 10ⁿ) at their places on the log axes, a label skipped where it
  // would run into the one before.
  g.textAlign = "center";
  let right = -Infinity;
  for (const v of roundLogTicks(...axisExtent(options.x.values))) {
    const px = pad.left + axisFraction(options.x.values, v) * w;
    const label = formatNumber(v, 3);
    g.beginPath();
    g.moveTo(px, pad.top + h);
    g.lineTo(px, pad.top + h + 4);
    g.stroke();
    const half = g.measureText(label).width / 2;
    if (px - half < right + 6) continue;
    g.fillText(label, px, height - 22);
    right = px + half;
  }
  g.fillText(`${options.x.name} (${unitOf(options.x.name)})`, pad.left + w / 2, height - 6);
  g.textAlign = "right";
  let top = Infinity;
  for (const v of roundLogTicks(...axisExtent(options.y.values))) {
    const py = pad.top + h - axisFraction(options.y.values, v) * h;
    g.beginPath();
    g.moveTo(pad.left - 4, py);
    g.lineTo(pad.left, py);
    g.stroke();
    if (py + 6 > top - 4) continue;
    g.fillText(formatNumber(v, 3), pad.left - 6, py + 4);
    top = py - 6;
  }
  g.save();
  g.translate(12, pad.top + h / 2);
  g.rotate(-Math.PI / 2);
  g.textAlign = "center";
  g.fillText(`${options.y.name} (${unitOf(options.y.name)})`, 0, 0);
  g.restore();
}

/** This car's circle at (fx, fy) of the map (at the edge, with an arrow, when off it) and the best setting's star at `star`. */
function drawMarks(g, { fx, fy }, star, { pad, w, h }) {
  // This car: a circle where it sits, or at the edge it lies beyond, with an arrow outwards.
  const clamp = (f) => Math.min(1, Math.max(0, f));
  const [px, py] = [pad.left + clamp(fx) * w, pad.top + h - clamp(fy) * h];
  g.lineWidth = 2;
  g.beginPath();
  g.arc(px, py, 7, 0, 2 * Math.PI);
  g.stroke();
  if (clamp(fx) !== fx || clamp(fy) !== fy) {
    const angle = Math.atan2(-(fy - clamp(fy)), fx - clamp(fx));
    g.beginPath();
    g.moveTo(px + 9 * Math.cos(angle), py + 9 * Math.sin(angle));
    g.lineTo(px + 17 * Math.cos(angle), py + 17 * Math.sin(angle));
    g.stroke();
  }
  if (star) {
    g.beginPath();
    const [bx, by] = star;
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
}

/** The trade-off plot: every setting, the map's Pareto front, the LQR front and this car, and the LQR note. */
function drawPareto({ pareto, lqrNote }, shown, lqr, car) {
  const { map, front } = shown;
  const active = lqr ? lqrParetoFront(lqr.points) : [];
  const percentOf = (k) => map.tyreLoadRatio[k] * 100;
  const all = Array.from(map.tyreLoadRatio.keys()).filter((k) => k % 5 === 0); // a sample, so the front stays visible
  const own = car ? { x: car.tyreLoadRatio[0] * 100, y: car.weightedBodyAcceleration[0] } : null;
  const mine = own && Number.isFinite(own.x) && Number.isFinite(own.y) ? [own] : [];
  // The axes span every point drawn: the map's, this car's (on the map or not) and the LQR front's.
  const comfort = [...map.weightedBodyAcceleration.filter(Number.isFinite), ...active.map((p) => p.aw), ...mine.map((p) => p.y)];
  const holding = [...Array.from(map.tyreLoadRatio).filter(Number.isFinite).map((r) => r * 100), ...active.map((p) => p.tyreLoadRatio * 100), ...mine.map((p) => p.x)];
  const [lo, hi] = [Math.min(...holding), Math.max(...holding)];
  pareto.update({
    data: [front.map(percentOf), front.map((k) => map.weightedBodyAcceleration[k])],
    xRange: [lo - 0.03 * (hi - lo), hi + 0.03 * (hi - lo)],
    yRange: [Math.min(...comfort) * 0.95, Math.max(...comfort) * 1.02],
    overlays: [
      { x: all.map(percentOf), y: all.map((k) => map.weightedBodyAcceleration[k]), color: "--fg-muted", label: "every setting on the map" },
      // The front's own points over the grey ones, so that the front is never hidden under them.
      { x: front.map(percentOf), y: front.map((k) => map.weightedBodyAcceleration[k]), color: "--c-w1", label: "Pareto front" },
      ...(active.length ? [{ x: active.map((p) => p.tyreLoadRatio * 100), y: active.map((p) => p.aw), color: "--c-front", label: "LQR front (active, over its weights)" }] : []),
      { x: mine.map((p) => p.x), y: mine.map((p) => p.y), color: "--c-body", label: "this car" },
    ],
  });
  lqrNote.textContent = lqr?.done
    ? `Active control: the ${active.length} LQR designs of ${lqr.points.length} (travel, tyre and force weights swept, the body's accelerations weighing 1) that no other design beats in both measures; the most comfortable reaches a_w = ${sig(active.reduce((m, p) => Math.min(m, p.aw), Infinity), 3)} m/s² where the passive map's best is ${sig(Math.min(...map.weightedBodyAcceleration.filter(Number.isFinite)), 3)} m/s². The gains feed back the car's absolute motion, so they are what an ideal actuator with every state measured could buy.`
    : "The LQR front follows once the input settles.";
}

/** The edges the best lies on, in words: "the smallest k2 the map shows (k2 = 12 500 N/m)". */
function edgeWords(shown, amount, edges, x, y) {
  const { options } = shown;
  const side = (edge, name, value) => `${edge === "low" ? "the smallest" : "the largest"} ${name} the map shows (${amount(name, value)})`;
  return [edges.x && side(edges.x, options.x.name, x), edges.y && side(edges.y, options.y.name, y)].filter(Boolean);
}

/** The best setting in words, the notes on a held map and on the map's edge, and which buttons apply. */
function describeBest(parts, shown, { view, params, amount }) {
  const { best, applyButton, recentreButton, followButton, edgeNote, heldNote } = parts;
  const { map, options, best: k, nx, ny, ready } = shown;
  const held = Boolean(view.centre);
  const { fx, fy } = carPlace(shown, params);
  const offMap = !(fx >= 0 && fx <= 1 && fy >= 0 && fy <= 1);
  showIf(followButton, held);
  showIf(heldNote, held);
  heldNote.textContent = held
    ? `The map is held centred on ${amount(options.x.name, view.centre[0])} and ${amount(options.y.name, view.centre[1])}: it no longer follows the car, so that its best setting stays the best once the car takes it.${offMap ? ` This car (${amount(options.x.name, params[options.x.name])}, ${amount(options.y.name, params[options.y.name])}) lies off the map.` : ""} Centre the map on this car to follow the car again.`
    : "";
  if (!ready) {
    best.replaceChildren(el("p", {}, "Finding the best setting: the map is being refined."));
    applyButton.disabled = true;
    showIf(recentreButton, false);
    showIf(edgeNote, false);
    return;
  }
  if (k < 0) {
    best.replaceChildren(el("p", { class: "note warning" }, "No setting on the map meets both limits: relax a limit or choose another pair of parameters."));
    applyButton.disabled = true;
    showIf(recentreButton, false);
    showIf(edgeNote, false);
    return;
  }
  applyButton.disabled = false;
  const [x, y] = bestValues(shown);
  const taken = params[options.x.name] === applied(x) && params[options.y.name] === applied(y);
  best.replaceChildren(el("p", {}, `Best within the limits: ${options.x.name} = ${sig(applied(x), 4)}, ${options.y.name} = ${sig(applied(y), 4)}, giving a_w = ${sig(map.weightedBodyAcceleration[k], 3)} m/s², `,
    `RMS tyre load ${fixed(map.tyreLoadRatio[k] * 100, 1)} % of static, wheel lift ${formatNumber(map.wheelLiftProbability[k] * 100, 2)} % of the time, RMS travel ${sig(map.suspensionTravel[k] * 1000, 3)} mm.${taken ? " This car has that setting." : ""}`));
  // On the map's edge the best is only the best of what the map shows: a better setting within
  // the limits may lie beyond it, which a map centred on the best would show.
  const edges = edgeWords(shown, amount, edgesOf(k, nx, ny), x, y);
  showIf(edgeNote, edges.length > 0);
  showIf(recentreButton, edges.length > 0);
  edgeNote.textContent = edges.length
    ? `The best lies on the map's edge: it is ${edges.join(", and ")}. A better setting within the limits may lie beyond ${edges.length > 1 ? "those edges" : "that edge"}: re-centre the map on the best setting to search further.`
    : "";
}

export function mount(container, ctx) {
  const { model } = ctx;
  const view = defaults(ctx.view);
  const root = el("div", { class: "design" });
  let shown = null; // { map, nx, ny, options, best, front, centre, ready, carCell }
  const unitOf = (name) => model.parameters.find((p) => p.name === name)?.unit ?? "";
  const amount = (name, value) => `${name} = ${formatNumber(value, 4)} ${unitOf(name)}`.trim();
  const controls = mapControls(model, view, ctx);
  root.append(controls.node);

  const message = el("p", { class: "figure-error", role: "alert" });
  const legendId = uid("carpet-legend");
  const canvas = el("canvas", { class: "design-carpet", role: "img", tabindex: "0", "aria-describedby": legendId });
  const legend = el("p", { class: "note", id: legendId });
  const best = el("div", { class: "design-best", "aria-live": "polite" });
  const applyButton = el("button", { type: "button" }, "Use the best setting");
  const recentreButton = el("button", { type: "button", hidden: true }, "Re-centre the map on the best setting");
  const followButton = el("button", { type: "button", hidden: true }, "Centre the map on this car");
  // What the map's range means for its best setting: on its edge, or held while the car moves.
  const edgeNote = el("p", { class: "design-edge note warning", hidden: true });
  const heldNote = el("p", { class: "design-held note", hidden: true });
  for (const node of [recentreButton, followButton, edgeNote, heldNote]) showIf(node, false);
  const lqrNote = el("p", { class: "note" });
  const csvButton = el("button", { type: "button" }, "⬇ CSV");
  const paretoCard = el("div", { class: "plot-card" }, el("h3", {}, "Trade-off", el("span", { class: "sub" }, "comfort a_w against road holding: every setting (grey), this car (red) and the Pareto front")));
  const grid = el("div", { class: "plot-grid" }, el("div", { class: "plot-card" }, el("h3", {}, "Comfort map", el("span", { class: "sub" }, "Wk-weighted RMS body acceleration")), canvas, legend), paretoCard);
  root.append(message, grid, best,
    el("div", { class: "design-actions", "aria-live": "polite" }, el("div", { class: "toolbar" }, applyButton, recentreButton, followButton, csvButton), edgeNote, heldNote),
    el("p", { class: "note" }, "Softer springs and dampers isolate the body but let the wheels bounce: the tyre load varies more and the wheel lifts more often. ",
      "The Pareto front lists the settings for which no other setting on the map is better in both comfort and road holding; the engineer's choice lies on it."), lqrNote);
  container.append(root);
  const pareto = createPlot(paretoCard, { height: 300, xLabel: "largest RMS tyre load ÷ static load (%)", yLabel: "a_w (m/s²)", series: [{ key: "front", label: "Pareto front", color: "--c-w1" }], ariaLabel: "Comfort against road holding", roundTicks: true });
  const parts = { best, applyButton, recentreButton, followButton, edgeNote, heldNote };

  applyButton.addEventListener("click", () => {
    if (!shown?.ready || shown.best < 0) return;
    const { options } = shown;
    const [x, y] = bestValues(shown);
    // The map is held where it is, so that the car taking its best setting leaves the map, and so
    // the best, unchanged: a second click finds the same setting.
    ctx.setView({ centre: shown.centre });
    ctx.setParams({ [options.x.name]: applied(x), [options.y.name]: applied(y) });
  });
  recentreButton.addEventListener("click", () => {
    if (!shown?.ready || shown.best < 0) return;
    ctx.setView({ centre: bestValues(shown).map(applied) });
  });
  followButton.addEventListener("click", () => ctx.setView({ centre: undefined }));
  csvButton.addEventListener("click", () => {
    if (shown) download("fullcar-design-map.csv", mapCsv(shown, view, ctx.params()));
  });

  function update(results) {
    controls.sync();
    const fine = results.designMap;
    const complete = fine && fine.rows === fine.y.values.length && !results.pending?.designMap;
    const map = complete ? fine : results.designCoarse;
    const refusedBy = results.errors.designCoarse ? "designCoarse" : results.errors.designMap ? "designMap" : null;
    message.textContent = refusedBy ? `${solverRefusal(results.errorInfo[refusedBy])} The map shows the last good result.` : "";
    if (!map) return;
    const nx = map.x.values.length;
    const ny = map.y.values.length;
    // The centre of the map shown (exact: the first value is the centre ÷ SPAN, a power of two).
    const centre = [map.x.values[0] * SPAN, map.y.values[0] * SPAN];
    // The best is offered once the map is fine (or the fine map was refused and the coarse one is all there is).
    const ready = Boolean(complete || (results.errors.designMap && !results.pending?.designMap));
    shown = { map, nx, ny, centre, ready, options: { x: map.x, y: map.y, roadClass: view.roadClass }, best: bestCell(map, view.maxLift / 100, view.maxTravel / 1000), front: paretoFront(map) };
    root.dataset.state = ready ? "ready" : "refining";
    // While the fine map comes in, its rows are drawn over the coarse one.
    const growing = !complete && fine && fine.x.name === map.x.name && fine.y.name === map.y.name && fine.x.values[0] === map.x.values[0] && fine.y.values[0] === map.y.values[0] ? fine : null;
    const params = ctx.params();
    drawCarpet({ canvas, legend }, shown, { view, params, unitOf }, growing);
    drawPareto({ pareto, lqrNote }, shown, results.designLqr, results.designCoarse?.car);
    describeBest(parts, shown, { view, params, amount });
  }

  return {
    update,
    destroy() {
      pareto.destroy();
      root.remove();
    },
  };
}
