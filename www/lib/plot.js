// A thin wrapper over uPlot for the page's line plots: theme-aware colours read from CSS variables,
// linear or logarithmic axes, vertical marker lines (natural or critical frequencies), overlay
// points (an independent cross-check), a live hover read-out in the legend, and resizing with the
// container. Changing axes or theme rebuilds the chart, which costs a few milliseconds.
import uPlot from "../vendor/uplot/uPlot.esm.js";
import { cssColor } from "./theme.js";
import { sig, superscript, fixed, formatNumber } from "./format.js";
import { el, enableStylesheet } from "./dom.js";

// uPlot's stylesheet is switched on with the first plot (the first view has none).
enableStylesheet("uplot");

/** The series itself if every value can be drawn, else a copy with null where one cannot. */
function drawable(array, log) {
  for (let i = 0; i < array.length; i += 1) {
    const v = array[i];
    if (!(log ? v > 0 && v < Infinity : Number.isFinite(v))) {
      return Array.from(array, (w) => ((log ? w > 0 && w < Infinity : Number.isFinite(w)) ? w : null));
    }
  }
  return array;
}

/** Charts sharing a syncKey also share x zoom: dragging across one zooms them all. */
const zoomGroups = new Map();
let propagating = false;
function propagateZoom(u, key, syncKey) {
  if (key !== "x" || propagating || !syncKey) return;
  propagating = true;
  try {
    for (const other of zoomGroups.get(syncKey) || []) {
      if (other === u || !other.scales.x) continue;
      const { min, max } = u.scales.x;
      if (other.scales.x.min !== min || other.scales.x.max !== max) other.setScale("x", { min, max });
    }
  } finally {
    propagating = false;
  }
}

const resolveColor = (color) => (typeof color === "string" && color.startsWith("--") ? cssColor(color) : color);

/** Tick labels for a log axis: label only the powers of ten, as 10ⁿ (1, 10 and 0.1 written plainly). */
function logTickLabels(u, splits) {
  return splits.map((value) => {
    // uPlot's log-axis filter hands over null for the ticks it leaves unlabelled.
    if (!(value > 0)) return "";
    const exponent = Math.log10(value);
    if (Math.abs(exponent - Math.round(exponent)) > 1e-9) return "";
    const e = Math.round(exponent);
    if (e >= -1 && e <= 2) return formatNumber(value, 3);
    return `10${superscript(e)}`;
  });
}

/** Steps of 1, 2 and 5 × 10ⁿ, as numbers that print exactly (2e-7, not 2.0000000000000002e-7). */
const ROUND_INCREMENTS = Array.from({ length: 33 }, (_, k) => k - 16).flatMap((e) => [1, 2, 5].map((m) => Number(`${m}e${e}`)));

/**
 * Round ticks for a logarithmic axis from `low` to `high`: the 1, 2 and 5 × 10ⁿ within it, or
 * every 1 to 9 × 10ⁿ when those are fewer than two (a range narrower than a factor 2.5).
 */
export function roundLogTicks(low, high) {
  if (!(low > 0 && high > low && Number.isFinite(high))) return [];
  const within = (mantissas) => {
    const ticks = [];
    for (let e = Math.floor(Math.log10(low)); e <= Math.ceil(Math.log10(high)); e += 1) {
      for (const m of mantissas) {
        const v = Number(`${m}e${e}`);
        if (v >= low * (1 - 1e-12) && v <= high * (1 + 1e-12)) ticks.push(v);
      }
    }
    return ticks;
  };
  const round = within([1, 2, 5]);
  return round.length >= 2 ? round : within([1, 2, 3, 4, 5, 6, 7, 8, 9]);
}

/** Tick labels for a linear axis: few significant figures, real minus signs. */
function linearTickLabels(u, splits) {
  const step = splits.length > 1 ? Math.abs(splits[1] - splits[0]) : 1;
  const big = Math.max(...splits.map(Math.abs)) >= 1e5;
  const small = Math.max(...splits.map(Math.abs)) < 1e-3;
  // Enough decimals for every tick to be exact (0.25 stays 0.25), the same for all ticks.
  const places = (v) => {
    const text = String(Number(v.toPrecision(10)));
    return text.includes("e") ? 10 : text.includes(".") ? text.split(".")[1].length : 0;
  };
  const decimals = Math.min(8, Math.max(0, ...splits.map((v) => places(Math.abs(v) < step * 1e-6 ? 0 : v))));
  return splits.map((v) => {
    if (big || small) return Math.abs(v) < step * 1e-6 ? "0" : sig(v, 2);
    return fixed(Math.abs(v) < step * 1e-6 ? 0 : v, decimals);
  });
}

/** Size an axis to its longest tick label, so large or small numbers are never clipped. */
function axisSize(self, values, axisIndex, cycle) {
  const axis = self.axes[axisIndex];
  if (cycle > 1) return axis._size;
  let size = axis.ticks.size + axis.gap;
  const longest = (values ?? []).reduce((a, v) => (String(v).length > a.length ? String(v) : a), "");
  if (longest) {
    self.ctx.font = axis.font[0];
    size += self.ctx.measureText(longest).width / devicePixelRatio;
  }
  return Math.ceil(size) + 4;
}

/** Rows of marker labels: a label that would overlap the one before it drops to the next row. */
const MARKER_LABEL_ROWS = 3;

/**
 * Where marker labels go: for each label (its line's x and its text's width, in x order) the left
 * edge of its text and its row, or null where no row has room. Close markers (the axle modes 1.3
 * and 1.4 lie 0.16 Hz apart) stack in up to three rows rather than overlap; a label that would pass
 * the plot's right edge is written left of its line. The page's plots and their SVG export share it.
 */
export function placeMarkerLabels(labels, { left, right, pad = 3, gap = 4, rows = MARKER_LABEL_ROWS }) {
  const rowRight = new Array(rows).fill(-Infinity);
  return labels.map(({ x, width }) => {
    const tx = x + pad + width < right ? x + pad : x - pad - width;
    const row = rowRight.findIndex((edge) => tx > edge + gap);
    if (row < 0 || tx < left) return null;
    rowRight[row] = tx + width;
    return { x: tx, row };
  });
}

/** Vertical marker lines (e.g. the natural frequencies) with their labels (placeMarkerLabels). */
function drawMarkers(u, markers) {
  const { ctx } = u;
  const { left, top, width, height } = u.bbox;
  const ratio = devicePixelRatio || 1;
  const rowHeight = 14 * ratio;
  const shown = [...markers].sort((a, b) => a.x - b.x).filter((m) => Number.isFinite(m.x) && m.x >= u.scales.x.min && m.x <= u.scales.x.max);
  ctx.save();
  ctx.font = `${11 * ratio}px system-ui, sans-serif`;
  const labelled = shown.filter((m) => m.label);
  const places = placeMarkerLabels(labelled.map((m) => ({ x: Math.round(u.valToPos(m.x, "x", true)) + 0.5, width: ctx.measureText(m.label).width })),
    { left, right: left + width, pad: 3 * ratio, gap: 4 * ratio, rows: Math.max(1, Math.min(MARKER_LABEL_ROWS, Math.floor(height / rowHeight))) });
  const placeOf = new Map(labelled.map((m, i) => [m, places[i]]));
  for (const marker of shown) {
    const px = Math.round(u.valToPos(marker.x, "x", true)) + 0.5;
    const color = resolveColor(marker.color) || cssColor("--fg-muted");
    ctx.strokeStyle = color;
    ctx.lineWidth = 1.25 * ratio;
    ctx.setLineDash([4 * ratio, 3 * ratio]);
    ctx.globalAlpha = 0.85;
    ctx.beginPath();
    ctx.moveTo(px, top);
    ctx.lineTo(px, top + height);
    ctx.stroke();
    const place = placeOf.get(marker);
    if (!place) continue;
    ctx.setLineDash([]);
    const textWidth = ctx.measureText(marker.label).width;
    const ty = top + 2 * ratio + place.row * rowHeight;
    ctx.fillStyle = cssColor("--plot-bg", "#fff");
    ctx.globalAlpha = 0.8;
    ctx.fillRect(place.x - 1 * ratio, ty, textWidth + 2 * ratio, 13 * ratio);
    ctx.globalAlpha = 1;
    ctx.fillStyle = color;
    ctx.textBaseline = "top";
    ctx.textAlign = "left";
    ctx.fillText(marker.label, place.x, ty + 1 * ratio);
  }
  ctx.restore();
}

/**
 * The outline of each band at `steps + 1` points across the x scale, [[x, lower, upper], …] in
 * values (the x scale's own spacing, so a log axis samples evenly on the page). Shared with the
 * figure exports (lib/export.js).
 */
export function bandOutline(u, band, steps = 48) {
  const { min, max } = u.scales.x;
  const log = u.scales.x.distr === 3;
  const points = [];
  for (let i = 0; i <= steps; i += 1) {
    const f = i / steps;
    const x = log ? 10 ** (Math.log10(min) + f * (Math.log10(max) - Math.log10(min))) : min + f * (max - min);
    points.push([x, band.lower(x), band.upper(x)]);
  }
  return points;
}

/**
 * Where a band's label goes: the rightmost sampled point whose middle, placed by `toPixel(x, y)`
 * ({ x, y } in pixels), is `inside(y)` the plot; or null.
 */
export function bandLabelAt(points, log, toPixel, inside) {
  for (let i = points.length - 2; i >= 1; i -= 1) {
    const [x, lower, upper] = points[i];
    const at = toPixel(x, log ? Math.sqrt(lower * upper) : (lower + upper) / 2);
    if (inside(at.y)) return at;
  }
  return null;
}

/** Shaded bands between two curves (ISO 8608's road classes), drawn under the lines and labelled. */
function drawBands(u, bands) {
  if (!bands?.length || !u.scales.x || !Number.isFinite(u.scales.x.min)) return;
  const { ctx } = u;
  const { left, top, width, height } = u.bbox;
  const ratio = devicePixelRatio || 1;
  const log = u.scales.y.distr === 3;
  ctx.save();
  ctx.beginPath();
  ctx.rect(left, top, width, height);
  ctx.clip();
  ctx.font = `${11 * ratio}px system-ui, sans-serif`;
  ctx.textAlign = "right";
  ctx.textBaseline = "middle";
  bands.forEach((band) => {
    const points = bandOutline(u, band).filter(([, lower, upper]) => !log || (lower > 0 && upper > 0));
    if (points.length < 2) return;
    ctx.beginPath();
    points.forEach(([x, , upper], i) => ctx[i ? "lineTo" : "moveTo"](u.valToPos(x, "x", true), u.valToPos(upper, "y", true)));
    for (const [x, lower] of [...points].reverse()) ctx.lineTo(u.valToPos(x, "x", true), u.valToPos(lower, "y", true));
    ctx.closePath();
    ctx.fillStyle = resolveColor(band.color) || cssColor("--fg-muted");
    ctx.globalAlpha = band.alpha ?? 0.08;
    ctx.fill();
    ctx.globalAlpha = 0.9;
    const toPixel = (x, y) => ({ x: u.valToPos(x, "x", true), y: u.valToPos(y, "y", true) });
    const at = band.label ? bandLabelAt(points, log, toPixel, (y) => y > top + 8 * ratio && y < top + height - 6 * ratio) : null;
    if (at) {
      ctx.fillStyle = cssColor("--fg-muted");
      ctx.fillText(band.label, at.x, at.y);
    }
  });
  ctx.restore();
}

/** Overlay points: an independent computation drawn as open circles over the lines. */
function drawOverlays(u, config) {
  const { ctx } = u;
  const ratio = devicePixelRatio || 1;
  ctx.setLineDash([]);
  ctx.globalAlpha = 1;
  for (const overlay of config.overlays || []) {
    ctx.strokeStyle = resolveColor(overlay.color);
    ctx.fillStyle = cssColor("--plot-bg", "#fff");
    ctx.lineWidth = 1.5 * ratio;
    for (let i = 0; i < overlay.x.length; i += 1) {
      const xv = overlay.x[i];
      const yv = overlay.y[i];
      if (!Number.isFinite(xv) || !Number.isFinite(yv) || (config.xLog && xv <= 0) || (config.yLog && yv <= 0)) continue;
      ctx.beginPath();
      ctx.arc(u.valToPos(xv, "x", true), u.valToPos(yv, "y", true), 3.2 * ratio, 0, 2 * Math.PI);
      ctx.fill();
      ctx.stroke();
    }
  }
}

/** The y scale: logarithmic, a fixed range, or padded around the data (from zero with yZero). */
function yScale(config) {
  if (config.yLog) return { distr: 3, log: 10 };
  if (config.yRange) return { range: config.yRange };
  return {
    range: (u, min, max) => {
      if (min === null || max === null || !Number.isFinite(min) || !Number.isFinite(max)) return [0, 1];
      const lo = config.yZero ? Math.min(0, min) : min;
      const hi = config.yZero ? Math.max(0, max) : max;
      if (hi - lo < 1e-300) return [lo - 1, hi + 1];
      return uPlot.rangeNum(lo, hi, 0.08, true);
    },
  };
}

/** uPlot's options for a plot's config: scales, axes in the theme's colours, series, cursor sync, hooks. */
function chartOptions(config, width, drawDecorations, drawUnder) {
  const fg = cssColor("--fg-muted", "#555");
  const grid = cssColor("--grid", "#ddd");
  const axisCommon = {
    stroke: fg,
    grid: { stroke: grid, width: 1 },
    ticks: { stroke: grid, width: 1, size: 4 },
    font: "12px system-ui, sans-serif",
    labelFont: "12px system-ui, sans-serif",
  };
  const shown = (format) => (u, v) => (v === null || v === undefined ? "—" : (format || ((n) => sig(n, 4)))(v));
  return {
    width,
    height: config.height,
    pxAlign: false,
    scales: { x: config.xLog ? { time: false, distr: 3, log: 10 } : config.xRange ? { time: false, range: config.xRange } : { time: false }, y: yScale(config) },
    axes: [
      { ...axisCommon, label: config.xLabel, values: config.xLog ? logTickLabels : linearTickLabels, size: 40, labelSize: 20, ...(config.roundTicks && !config.xLog ? { incrs: ROUND_INCREMENTS } : {}) },
      { ...axisCommon, label: config.yLabel, values: config.yLog ? logTickLabels : linearTickLabels, size: axisSize, labelSize: 20, ...(config.roundTicks && !config.yLog ? { incrs: ROUND_INCREMENTS } : {}), ...(config.ySplits ? { splits: () => config.ySplits } : {}) },
    ],
    series: [
      { label: config.xName || config.xLabel || "x", value: shown(config.xFormat) },
      ...config.series.map((s) => ({
        label: s.label,
        stroke: resolveColor(s.color),
        width: s.width ?? 1.75,
        dash: s.dash,
        spanGaps: true,
        points: { show: false },
        value: shown(s.format),
      })),
    ],
    cursor: {
      sync: config.syncKey ? { key: config.syncKey } : undefined,
      points: { size: 7 },
      focus: { prox: 24 },
    },
    focus: { alpha: 0.35 },
    legend: { live: true },
    hooks: {
      drawAxes: [drawUnder],
      draw: [drawDecorations],
      setScale: [(u, key) => propagateZoom(u, key, config.syncKey)],
    },
  };
}

/** Put `chart`'s cursor on data point `index` (within the data) and say every series' value there in `readout`. */
function readValuesAt(chart, data, config, index, readout) {
  const xv = data[0][index];
  const first = data.slice(1).map((ys) => ys[index]).find((v) => Number.isFinite(v));
  if (Number.isFinite(xv) && chart.scales.x && (!config.xLog || xv > 0)) {
    chart.setCursor({ left: chart.valToPos(xv, "x"), top: Number.isFinite(first) && (!config.yLog || first > 0) ? chart.valToPos(first, "y") : 0 });
  }
  const fmt = (format, v) => (Number.isFinite(v) ? (format || ((n) => sig(n, 4)))(v) : "—");
  const values = config.series.map((s, k) => `${s.label} ${fmt(s.format, data[k + 1]?.[index])}`);
  readout.textContent = `${config.xName || config.xLabel || "x"} ${fmt(config.xFormat, xv)}: ${values.join("; ")}`;
}

/**
 * The data point a key moves the keyboard's cursor to, among `n` points from `cursorIndex` (−1:
 * not placed yet, so any move starts at the first point), or null for a key that does not move it.
 * The arrows step 1 % of the points (Shift: 10 %), the page keys 10 %, Home and End go to the ends.
 */
function keyMove(event, n, cursorIndex) {
  const step = Math.max(1, Math.round(n / (event.shiftKey ? 10 : 100)));
  const start = cursorIndex < 0 ? 0 : cursorIndex;
  const moves = { ArrowRight: start + step, ArrowUp: start + step, ArrowLeft: start - step, ArrowDown: start - step, PageUp: start + Math.round(n / 10), PageDown: start - Math.round(n / 10), Home: 0, End: n - 1 };
  if (!(event.key in moves)) return null;
  return cursorIndex < 0 && !["Home", "End"].includes(event.key) ? 0 : moves[event.key];
}

/** Each plot's chart and options by its element, for the figure exports (lib/export.js). */
const plots = new WeakMap();

/** The { chart, config } of the plot drawn in `element` (a `.plot`), or undefined. */
export function plotOf(element) {
  return plots.get(element);
}
let plotCount = 0;

/**
 * Create a plot in `host`.
 * options: { xLabel, yLabel, height, xLog, yLog, xRange, yRange, series: [{ key, label, color, width, dash, format }],
 *            xFormat, markers: [{ x, label, color }], overlays: [{ x, y, color, label }],
 *            bands: [{ lower(x), upper(x), label, color, alpha }] (shaded under the lines),
 *            syncKey, ariaLabel, yZero, roundTicks (linear axes step by 1, 2 or 5 × 10ⁿ only) }
 * Returns { update(partial), element, destroy() }.
 */
export function createPlot(host, options) {
  let config = { height: 260, width: 2, series: [], markers: [], overlays: [], ...options };
  let data = null;
  let chart = null;
  // The keyboard's way into the data: the plot takes the focus, the arrow keys move the cursor
  // along the curves and a read-out under the plot says the values there (see readAt).
  const readoutId = `plot-readout-${++plotCount}`;
  const wrapper = el("div", { class: "plot", role: "img", tabindex: "0", "aria-label": `${config.ariaLabel || config.yLabel || "plot"}; arrow keys read the values`, "aria-describedby": readoutId });
  const canvasHost = el("div", { class: "plot-canvas" });
  const readout = el("p", { class: "plot-readout", id: readoutId, "aria-live": "polite" });
  wrapper.append(canvasHost);
  host.append(wrapper, readout);
  plots.set(wrapper, { get chart() { return chart; }, get config() { return config; } });
  let cursorIndex = -1;

  /** Put the cursor on data point `index` and say every series' value there. */
  function readAt(index) {
    if (!chart || !data || !data[0]?.length) return;
    cursorIndex = Math.max(0, Math.min(data[0].length - 1, index));
    readValuesAt(chart, data, config, cursorIndex, readout);
  }
  wrapper.addEventListener("keydown", (event) => {
    if (!data?.[0]?.length) return;
    const index = keyMove(event, data[0].length, cursorIndex);
    if (index === null) return;
    event.preventDefault();
    readAt(index);
  });
  wrapper.addEventListener("focus", () => {
    if (!readout.textContent) readout.textContent = "Left and right arrow keys move along the curves (Shift: faster; Home, End: the ends) and read the values here.";
  });

  // uPlot draws a gap at null. A series with nothing to hide is handed over as it is (a
  // Float64Array from the solver); only one with a value that cannot be drawn (non-finite, or not
  // positive on a log axis) is copied with nulls in those places.
  function prepared() {
    if (!data) return null;
    const [x, ...ys] = data;
    return [config.xLog ? drawable(x, true) : x, ...ys.map((y) => drawable(y, config.yLog))];
  }

  const drawDecorations = (u) => {
    u.ctx.save();
    u.ctx.beginPath();
    u.ctx.rect(u.bbox.left, u.bbox.top, u.bbox.width, u.bbox.height);
    u.ctx.clip();
    drawMarkers(u, config.markers || []);
    drawOverlays(u, config);
    u.ctx.restore();
  };

  function build() {
    if (chart) zoomGroups.get(config.syncKey)?.delete(chart);
    chart?.destroy();
    chart = null;
    const values = prepared();
    if (!values) return;
    const opts = chartOptions(config, Math.max(200, canvasHost.clientWidth || wrapper.clientWidth || 600), drawDecorations, (u) => drawBands(u, config.bands));
    if (chart) zoomGroups.get(config.syncKey)?.delete(chart);
    chart = new uPlot(opts, values, canvasHost);
    if (config.syncKey) {
      if (!zoomGroups.has(config.syncKey)) zoomGroups.set(config.syncKey, new Set());
      zoomGroups.get(config.syncKey).add(chart);
    }
  }

  const resizeObserver = new ResizeObserver(() => {
    if (!chart) return;
    const width = Math.max(200, canvasHost.clientWidth);
    if (Math.abs(width - chart.width) > 1) chart.setSize({ width, height: config.height });
  });
  resizeObserver.observe(canvasHost);
  const onTheme = () => build();
  document.addEventListener("themechange", onTheme);

  return {
    element: wrapper,
    /** Replace data and/or options. Axis, series or height changes rebuild; data alone redraws. */
    update(partial = {}) {
      const { data: newData, ...rest } = partial;
      // A fixed range that moves (the trade-off plot following its points) rebuilds too.
      const structural = ["xLog", "yLog", "series", "height", "xLabel", "yLabel", "yZero", "xRange", "yRange"].some(
        (key) => key in rest && JSON.stringify(rest[key]) !== JSON.stringify(config[key]),
      );
      config = { ...config, ...rest };
      if (rest.ariaLabel) wrapper.setAttribute("aria-label", rest.ariaLabel);
      if (newData) data = newData;
      if (!chart || structural || (newData && chart.series.length !== newData.length)) {
        build();
      } else if (newData) {
        chart.setData(prepared(), true);
      } else {
        chart.redraw(false);
      }
      // The read-out follows new data at the same point, for a reader who is on it.
      if (newData && cursorIndex >= 0 && document.activeElement === wrapper) readAt(cursorIndex);
    },
    /** The uPlot instance (for tests and diagnostics). */
    get chart() {
      return chart;
    },
    destroy() {
      resizeObserver.disconnect();
      document.removeEventListener("themechange", onTheme);
      if (chart) zoomGroups.get(config.syncKey)?.delete(chart);
      chart?.destroy();
      wrapper.remove();
      readout.remove();
    },
  };
}
