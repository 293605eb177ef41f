// Figure: the paper's matrix iteration with sweeping (section 3) converging, checked against the
// eigen-solver. Iterating X ← D X with the dynamical matrix D = K⁻¹M converges to the lowest
// remaining mode; sweeping removes the converged ones. The error shrinks each step by about
// (f_n / f_{n+1})², so the close pairs (11.29/11.45 and 18.87/18.90 Hz) need many iterations.

import { renderMath } from "../lib/math.js";
import { fixed, relative, formatNumber, superscript } from "../lib/format.js";
import { el } from "../lib/dom.js";

export const id = "iteration";
export const title = "Matrix iteration with sweeping";
export const needs = ["iteration", "modes"];
/** This figure's result: the paper's iteration, run step by step by the solver. */
export const computations = { iteration: ({ car }) => car.matrixIteration({}) };
export const resultNames = { iteration: "the matrix iteration" };

let mountCount = 0;

function niceTicks(min, max, count = 5) {
  const span = max - min || Math.abs(max) || 1;
  const raw = span / count;
  const power = 10 ** Math.floor(Math.log10(raw));
  const step = [1, 2, 2.5, 5, 10].map((m) => m * power).find((s) => s >= raw) ?? 10 * power;
  const ticks = [];
  for (let t = Math.ceil(min / step) * step; t <= max + step * 1e-9; t += step) ticks.push(Number(t.toPrecision(12)));
  return ticks;
}

/** The figure's elements: title, explanation, the table (rows added later), the plot and its captions. */
function buildFigure(id) {
  const figure = el("figure", { class: "fig-figure fig-iteration", "aria-labelledby": `${id}-title` });
  const title = el("figcaption", { class: "fig-title", id: `${id}-title` },
    "Matrix iteration with sweeping, as in the paper (section 3), against the eigen-solver");
  const intro = el("p", { class: "fig-note" });
  intro.append("Each step multiplies a trial vector by the dynamical matrix ", renderMath("D = K^{-1}M"),
    " and normalises it; the vector turns towards the mode with the largest ", renderMath("1/\\omega^2"),
    ", the lowest remaining frequency. Sweeping then removes that mode (mass-orthogonally) before the next is sought. Each step shrinks the error of the vector by the eigenvalue ratio ",
    renderMath("r = (f_n/f_{n+1})^2"), " to the next mode up, and that of the frequency by about ", renderMath("r^2"),
    ": a ratio near 1 (a close neighbour) means slow convergence.");
  const table = el("table", { class: "fig-data-table fig-iteration-table" });
  const caption = el("caption", { class: "fig-left", text: "Choose a mode (first column) to plot its convergence." });
  const head = el("tr", {},
    ...["plot", "mode", "iterations", "converged", "matrix iteration (Hz)", "eigen-solver (Hz)", "relative difference", "paper (Hz)", "ratio (fₙ/fₙ₊₁)²"]
      .map((label, k) => el("th", { scope: "col", class: k < 2 ? "fig-left" : "", text: label })));
  const body = el("tbody");
  table.append(caption, el("thead", {}, head), body);
  const plotPicker = el("fieldset", { class: "fig-segmented" }, el("legend", { text: "Plot" }),
    [["estimate", "frequency estimate"], ["error", "relative error (log)"]].map(([value, label]) => el("label", {}, el("input", { type: "radio", name: `${id}-plot`, value }), label)));
  const canvas = el("canvas", { class: "fig-iteration-plot", role: "img" });
  const summary = el("p", { class: "fig-caption" });
  const sampledNote = el("p", { class: "fig-note" });
  figure.append(title, intro, el("div", { class: "fig-scroll" }, table),
    el("div", { class: "fig-toolbar fig-plot-bar" }, plotPicker), canvas, summary, sampledNote);
  return { figure, body, plotPicker, canvas, summary, sampledNote };
}

/** The plot's colours, from the figure stylesheet's custom properties (they follow the theme). */
function readColours(figure) {
  const style = getComputedStyle(figure);
  const get = (name, fallback) => style.getPropertyValue(name).trim() || fallback;
  return {
    fg: get("--fig-fg", "#1d2125"),
    muted: get("--fig-muted", "#5b636b"),
    border: get("--fig-border", "#d5d9dd"),
    g1: get("--fig-g1", "#1f77b4"),
    g2: get("--fig-g2", "#d95f02"),
  };
}

/** Each iteration result beside the eigen-solver's mode of the same id, and the next one up in its group. */
function pairs(results) {
  const byId = new Map(results.modes.map((mode) => [mode.id, mode]));
  return [...results.iteration]
    .sort((a, b) => a.group - b.group || a.order - b.order)
    .map((result) => {
      const mode = byId.get(result.id);
      const next = results.modes.find((m) => m.group === result.group && m.order === result.order + 1);
      const exact = mode?.frequencyHz;
      return { result, exact, rate: next ? (exact / next.frequencyHz) ** 2 : NaN, paper: mode?.paperFrequencyHz };
    });
}

/** One row of the table, its radio button named `name` (a click anywhere on the row picks it); onPick() when it is picked. */
function tableRow(name, onPick) {
  const radio = el("input", { type: "radio", name });
  radio.addEventListener("change", () => {
    if (radio.checked) onPick();
  });
  const cells = Array.from({ length: 7 }, () => el("td"));
  const modeCell = el("td", { class: "fig-left" });
  const tr = el("tr", {}, el("td", { class: "fig-left" }, radio), modeCell, ...cells);
  tr.addEventListener("click", (event) => {
    if (event.target !== radio) {
      radio.checked = true;
      radio.dispatchEvent(new Event("change"));
    }
  });
  return { tr, radio, modeCell, cells };
}

/** A row of the table as the iteration found its mode: iterations, convergence, the estimate beside the exact value and the paper's, the rate. */
function showRow(e, row) {
  const { result, exact, rate, paper } = row;
  const label = result.label;
  if (e.modeCell.textContent !== label) {
    e.modeCell.replaceChildren(el("span", { class: `fig-chip fig-group${result.group}`, text: result.id }), ` ${label.slice(result.id.length + 1)}`);
  }
  e.radio.setAttribute("aria-label", `Plot ${label}`);
  const difference = Number.isFinite(exact) ? (result.frequencyHz - exact) / exact : NaN;
  const values = [
    String(result.iterations),
    result.converged ? "yes" : "no",
    fixed(result.frequencyHz, 5),
    fixed(exact, 5),
    relative(difference),
    Number.isFinite(paper) ? String(paper) : "—",
    Number.isFinite(rate) ? fixed(rate, 4) : "— (last)",
  ];
  values.forEach((value, j) => { if (e.cells[j].textContent !== value) e.cells[j].textContent = value; });
  e.cells[1].className = result.converged ? "" : "fig-not-converged";
  e.tr.classList.toggle("fig-slow", result.iterations > 100);
}

/** The chosen mode's iterates against the iteration number (the estimate, or its relative error), with the summary in words. */
function drawIteration({ canvas, summary, sampledNote }, row, plotKind, colours) {
  const plot = preparePlot(canvas);
  if (!row) return;
  const { result, exact } = row;
  const history = result.history ?? [];
  const reference = Number.isFinite(exact) ? exact : result.frequencyHz;
  const xMax = Math.max(2, ...history.map((p) => p.iteration));
  const xs = (i) => plot.left + ((i - 1) / (xMax - 1 || 1)) * (plot.right - plot.left);
  const scale = plotKind === "estimate" ? estimateScale(history, reference, plot) : errorScale(history, reference, plot);
  drawAxes(plot, colours, scale, xs, xMax);
  if (plotKind === "estimate") drawReference(plot, colours, scale.ys(reference), reference);
  drawIterates(plot, result.group === 2 ? colours.g2 : colours.g1, history, xs, scale);
  summary.textContent = summaryText(row, history, reference);
  canvas.setAttribute("aria-label", `Plot of the ${plotKind === "estimate" ? "frequency estimate" : "relative error"} against iteration. ${summary.textContent}`);
  sampledNote.textContent = history.length && history.length < result.iterations
    ? `The history holds ${history.length} of the ${result.iterations} iterations (the solver thins long histories).`
    : "";
}

/** Call onTheme() whenever the theme changes (the system's, the page's toggle); returns the function that stops. */
function watchTheme(onTheme) {
  const darkQuery = window.matchMedia?.("(prefers-color-scheme: dark)");
  darkQuery?.addEventListener?.("change", onTheme);
  document.addEventListener("themechange", onTheme);
  const themeObserver = new MutationObserver(onTheme);
  themeObserver.observe(document.documentElement, { attributes: true, attributeFilter: ["data-theme", "class"] });
  return () => {
    themeObserver.disconnect();
    document.removeEventListener("themechange", onTheme);
    darkQuery?.removeEventListener?.("change", onTheme);
  };
}

/** Mounts the matrix-iteration figure into `container`. */
export function mount(container, ctx) {
  const id = `fig-iteration-${++mountCount}`;
  let selected = null; // the id of the mode plotted ("1.1" first)
  let plotKind = "estimate";
  let rows = [];
  let colours = {};

  const { figure, body, plotPicker, canvas, summary, sampledNote } = buildFigure(id);
  for (const input of plotPicker.querySelectorAll("input")) {
    input.checked = input.value === plotKind;
    input.addEventListener("change", () => {
      if (!input.checked) return;
      plotKind = input.value;
      draw();
    });
  }
  container.append(figure);

  function refreshColours() {
    colours = readColours(figure);
  }

  let rowElements = [];
  function buildRows(count) {
    body.replaceChildren();
    rowElements = [];
    for (let k = 0; k < count; k += 1) {
      const entry = tableRow(`${id}-mode`, () => {
        selected = rows[k].result.id;
        refreshSelection();
        draw();
      });
      body.append(entry.tr);
      rowElements.push(entry);
    }
  }

  function refreshTable(results) {
    rows = pairs(results);
    if (rowElements.length !== rows.length) buildRows(rows.length);
    rows.forEach((row, k) => showRow(rowElements[k], row));
    refreshSelection();
  }

  function current() {
    return rows.find((r) => r.result.id === selected) ?? rows[0];
  }

  function refreshSelection() {
    const row = current();
    rows.forEach((r, k) => {
      const on = r === row;
      rowElements[k].radio.checked = on;
      rowElements[k].tr.classList.toggle("fig-selected", on);
    });
  }

  function draw() {
    drawIteration({ canvas, summary, sampledNote }, current(), plotKind, colours);
  }

  const resize = new ResizeObserver(() => draw());
  resize.observe(canvas);
  const stopWatchingTheme = watchTheme(() => { refreshColours(); draw(); });

  refreshColours();

  return {
    update(results) {
      if (!results.iteration || !results.modes) return;
      refreshTable(results);
      draw();
    },
    destroy() {
      resize.disconnect();
      stopWatchingTheme();
      figure.remove();
    },
  };
}

/** Size the canvas to its box at the device's pixel ratio, clear it, and give the plot area. */
function preparePlot(canvas) {
  const ratio = window.devicePixelRatio || 1;
  const width = Math.max(100, Math.round(canvas.clientWidth * ratio));
  const height = Math.max(100, Math.round(canvas.clientHeight * ratio));
  if (canvas.width !== width || canvas.height !== height) {
    canvas.width = width;
    canvas.height = height;
  }
  const pen = canvas.getContext("2d");
  pen.setTransform(1, 0, 0, 1, 0, 0);
  pen.clearRect(0, 0, width, height);
  return { pen, ratio, left: 92 * ratio, right: width - 16 * ratio, top: 14 * ratio, bottom: height - 38 * ratio };
}

/** The y axis for the frequency estimates: linear, around the eigen-solver's value. */
function estimateScale(history, reference, { top, bottom }) {
  const values = history.map((p) => p.frequencyHz);
  let lo = Math.min(reference, ...values);
  let hi = Math.max(reference, ...values);
  if (hi - lo < 1e-9 * reference) {
    lo = reference * (1 - 1e-6);
    hi = reference * (1 + 1e-6);
  }
  const pad = 0.08 * (hi - lo);
  lo -= pad;
  hi += pad;
  const ys = (v) => bottom - ((v - lo) / (hi - lo)) * (bottom - top);
  const digits = Math.max(4, Math.ceil(-Math.log10((hi - lo) / reference)) + 2);
  return { values, ys, label: "f (Hz)", ticks: niceTicks(lo, hi, 5).map((v) => ({ y: ys(v), label: formatNumber(v, digits) })) };
}

/** The y axis for the relative error: logarithmic, down to round-off. */
function errorScale(history, reference, { top, bottom }) {
  const values = history.map((p) => Math.max(1e-16, Math.abs(p.frequencyHz - reference) / reference));
  const hiExp = Math.ceil(Math.log10(Math.max(...values, 1e-15)));
  const loExp = Math.max(-16, Math.floor(Math.log10(Math.min(...values))));
  const span = Math.max(1, hiExp - loExp);
  const ys = (v) => bottom - ((Math.log10(v) - loExp) / span) * (bottom - top);
  const ticks = [];
  for (let e = loExp; e <= hiExp; e += Math.ceil(span / 6)) ticks.push({ y: ys(10 ** e), label: `10${superscript(e)}` });
  return { values, ys, label: "|f − f_exact| / f_exact", ticks };
}

/** Grid lines, tick labels and the axes' names. */
function drawAxes({ pen, ratio, left, right, top, bottom }, colours, scale, xs, xMax) {
  pen.font = `${11 * ratio}px system-ui, sans-serif`;
  pen.lineWidth = 1;
  pen.strokeStyle = colours.border;
  pen.fillStyle = colours.muted;
  pen.textAlign = "right";
  pen.textBaseline = "middle";
  for (const t of scale.ticks) {
    pen.beginPath();
    pen.moveTo(left, t.y);
    pen.lineTo(right, t.y);
    pen.stroke();
    pen.fillText(t.label, left - 6 * ratio, t.y);
  }
  pen.textAlign = "center";
  pen.textBaseline = "top";
  for (const t of niceTicks(1, xMax, 6).filter((t) => t >= 1 && Number.isInteger(t))) {
    pen.beginPath();
    pen.moveTo(xs(t), bottom);
    pen.lineTo(xs(t), bottom + 4 * ratio);
    pen.stroke();
    pen.fillText(String(t), xs(t), bottom + 6 * ratio);
  }
  pen.strokeStyle = colours.muted;
  pen.beginPath();
  pen.moveTo(left, top);
  pen.lineTo(left, bottom);
  pen.lineTo(right, bottom);
  pen.stroke();
  pen.fillText("iteration", (left + right) / 2, bottom + 21 * ratio);
  pen.save();
  pen.translate(12 * ratio, (top + bottom) / 2);
  pen.rotate(-Math.PI / 2);
  pen.textBaseline = "middle";
  pen.fillText(scale.label, 0, 0);
  pen.restore();
}

/** The eigen-solver's value as a dashed line. */
function drawReference({ pen, ratio, left, right }, colours, y, reference) {
  pen.setLineDash([5 * ratio, 4 * ratio]);
  pen.strokeStyle = colours.fg;
  pen.beginPath();
  pen.moveTo(left, y);
  pen.lineTo(right, y);
  pen.stroke();
  pen.setLineDash([]);
  pen.fillStyle = colours.fg;
  pen.textAlign = "right";
  pen.textBaseline = "bottom";
  pen.fillText(`eigen-solver ${fixed(reference, 5)} Hz`, right, y - 3 * ratio);
}

/** The iterates as a line, with dots while there are few. */
function drawIterates({ pen, ratio }, colour, history, xs, { values, ys }) {
  pen.strokeStyle = colour;
  pen.fillStyle = colour;
  pen.lineWidth = 2 * ratio;
  pen.beginPath();
  history.forEach((p, k) => {
    if (k) pen.lineTo(xs(p.iteration), ys(values[k]));
    else pen.moveTo(xs(p.iteration), ys(values[k]));
  });
  pen.stroke();
  if (history.length > 60) return;
  for (const [k, p] of history.entries()) {
    pen.beginPath();
    pen.arc(xs(p.iteration), ys(values[k]), 3 * ratio, 0, 2 * Math.PI);
    pen.fill();
  }
}

/** What the plot shows, in words: first estimate, convergence, and the measured rate against r². */
function summaryText(row, history, reference) {
  const { result } = row;
  const first = history[0];
  if (!first) return "No iteration history.";
  const measured = measuredFactor(history, reference);
  return `${result.label}: the first estimate ${fixed(first.frequencyHz, 4)} Hz ${result.converged ? "converges" : "has not converged"} to ${fixed(result.frequencyHz, 6)} Hz after ${result.iterations} iterations; the eigen-solver gives ${fixed(reference, 6)} Hz.`
    + (Number.isFinite(row.rate) ? "" : " It is the last mode of its group: once the others are swept out, one step finds it.")
    + (Number.isFinite(measured) ? ` Measured: the frequency error falls by a factor ${fixed(measured, 4)} per iteration; r² = ${fixed(row.rate ** 2, 4)}.` : "");
}

/**
 * Geometric factor per iteration of the error, fitted between the first and the last iterate
 * whose relative error lies in 1e-4 … 1e-12 (away from the start-up and round-off).
 */
function measuredFactor(history, reference) {
  const points = history
    .map((p) => ({ k: p.iteration, e: Math.abs(p.frequencyHz - reference) / reference }))
    .filter((p) => p.e < 1e-4 && p.e > 1e-12);
  if (points.length < 3) return NaN;
  const a = points[0];
  const b = points[points.length - 1];
  if (b.k - a.k < 2) return NaN;
  return Math.exp(Math.log(b.e / a.e) / (b.k - a.k));
}
