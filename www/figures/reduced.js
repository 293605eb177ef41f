// Simpler models beside the full car: the quarter cars (2 DOF, one corner) and the half cars
// (4 DOF, bounce with pitch or with roll) of the paper's Figure 1, built from the same parameters.
// A frequency "ladder" on a log axis shows where each model puts its natural frequencies.
import { el } from "../lib/dom.js";
import { fixed, percent } from "../lib/format.js";
import { solverRefusal } from "../lib/messages.js";

export const id = "reduced";
export const title = "Simpler models: quarter car and half car";
export const needs = ["reduced", "modes"];
/** This figure's result: the quarter and half cars built from the same parameters. */
export const computations = { reduced: ({ car }) => car.reducedModels() };
export const resultNames = { reduced: "the simpler models" };

const SVG = "http://www.w3.org/2000/svg";
function svg(tag, attributes = {}, ...children) {
  const node = document.createElementNS(SVG, tag);
  for (const [key, value] of Object.entries(attributes)) if (value !== undefined && value !== null) node.setAttribute(key, String(value));
  for (const child of children) if (child !== null && child !== undefined) node.append(child);
  return node;
}

const MODELS = [
  { key: "halfPitch", title: "Half car: bounce and pitch", compare: 1 },
  { key: "halfRoll", title: "Half car: bounce and roll", compare: 2 },
  { key: "quarterFront", title: "Quarter car: front corner", compare: 1 },
  { key: "quarterRear", title: "Quarter car: rear corner", compare: 1 },
];

/**
 * The full-car mode that moves most in `coordinates` (the solver's motion of a reduced mode), by
 * the solver's kinetic-energy shares of each full-car mode; `taken` holds the modes already paired
 * within this model, so two reduced modes never claim the same one.
 */
function pairByMotion(model, modes, coordinates, taken) {
  const indices = coordinates.map((name) => model.dof(name)?.index).filter((i) => i !== undefined);
  if (!indices.length) return null;
  let best = null;
  let bestShare = 0.2; // less than this in those coordinates is not the same motion
  for (const mode of modes) {
    if (taken.has(mode.id)) continue;
    const share = indices.reduce((sum, i) => sum + (mode.energyShare?.[i] ?? 0), 0);
    if (share > bestShare) {
      best = mode;
      bestShare = share;
    }
  }
  if (best) taken.add(best.id);
  return best;
}

/** What a reduced mode's motion is called: the coordinates' one wording, from the model. */
function motionName(model, coordinates) {
  const names = coordinates.map((name) => model.dof(name)?.description).filter(Boolean);
  if (names.length === 2 && coordinates.every((c) => model.dof(c)?.motion === "bounce")) return "wheel hop, in phase (axle bounce)";
  if (names.length === 2) return "wheel hop, in opposition (axle roll)";
  return names.join(" and ") || "—";
}

/** The frequency ladder, `width` px wide: each model's natural frequencies on one log axis (a narrow one puts each model's name above its line). */
function ladderChart(rows, width) {
  const all = rows.flatMap((r) => r.frequencies).filter((f) => f > 0);
  const lo = Math.max(0.1, Math.min(...all) / 1.6);
  const hi = Math.max(...all) * 1.5;
  const stacked = width < 600;
  const left = stacked ? 12 : 230;
  const right = 16;
  const rowHeight = stacked ? 46 : 34;
  const top = 10;
  const height = top + rows.length * rowHeight + 34;
  const x = (f) => left + ((Math.log(f) - Math.log(lo)) / (Math.log(hi) - Math.log(lo))) * (width - left - right);
  const chart = svg("svg", { class: "ladder", viewBox: `0 0 ${width} ${height}`, width, height, role: "img", "aria-label": "Natural frequencies of each model on a logarithmic frequency axis; the table below gives the same numbers" });
  const ticks = [0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50, 100, 200].filter((t) => t >= lo && t <= hi);
  for (const t of ticks) {
    chart.append(svg("line", { class: "tick", x1: x(t), x2: x(t), y1: top - 4, y2: top + rows.length * rowHeight, "stroke-width": 1 }));
    const label = svg("text", { x: x(t), y: top + rows.length * rowHeight + 16, "text-anchor": "middle", class: "muted" });
    label.textContent = String(t);
    chart.append(label);
  }
  const axisLabel = svg("text", { x: (left + width - right) / 2, y: height - 2, "text-anchor": "middle", class: "muted" });
  axisLabel.textContent = "natural frequency (Hz, logarithmic)";
  chart.append(axisLabel);
  rows.forEach((row, index) => {
    const y = top + index * rowHeight + rowHeight / 2 + (stacked ? 8 : 0);
    if (index % 2 === 0) chart.append(svg("rect", { x: 0, y: top + index * rowHeight, width, height: rowHeight, fill: "var(--panel-2)", opacity: 0.7 }));
    const name = svg("text", { x: 8, y: stacked ? y - 12 : y + 4, "font-weight": row.full ? 650 : 400 });
    name.textContent = row.title;
    chart.append(name);
    chart.append(svg("line", { class: "axis", x1: left, x2: width - right, y1: y, y2: y, "stroke-width": 1 }));
    let lastLabel = -Infinity;
    for (const f of [...row.frequencies].sort((a, b) => a - b)) {
      const px = x(f);
      const color = row.color;
      const mark = svg("g", {},
        svg("line", { x1: px, x2: px, y1: y - 9, y2: y + 9, stroke: color, "stroke-width": 2.5, "stroke-linecap": "round" }),
        svg("title", {}, document.createTextNode(`${row.title}: ${fixed(f, 3)} Hz`)));
      chart.append(mark);
      if (px - lastLabel > 44) {
        const label = svg("text", { x: px + 4, y: stacked ? y + 16 : y - 6, fill: color, "font-size": 12 });
        label.textContent = fixed(f, f < 10 ? 2 : 1);
        chart.append(label);
        lastLabel = px;
      }
    }
  });
  return chart;
}

/** Each reduced mode beside the full-car mode of the same motion (the solver names both): the table, and the pairs by model. */
function comparisonTable(rows, reduced, modes, model) {
  const body = el("tbody");
  const matches = {};
  for (const row of rows.filter((r) => !r.full)) {
    const reducedModel = reduced[row.model.key];
    const taken = new Set();
    const comparisons = row.frequencies.map((f, k) => {
      const coordinates = reducedModel.motions?.[k] ?? [];
      const mode = pairByMotion(model, modes, coordinates, taken);
      return { frequency: f, motion: motionName(model, coordinates), mode, difference: mode ? ((f - mode.frequencyHz) / mode.frequencyHz) * 100 : NaN };
    });
    matches[row.model.key] = comparisons;
    comparisons.forEach((c, k) => {
      body.append(el("tr", { dataset: { model: row.model.key, order: k + 1, pairs: c.mode?.id ?? "" } },
        k === 0 ? el("th", { scope: "rowgroup", rowspan: comparisons.length }, row.title, el("div", { class: "caption" }, reducedModel.reduction || "")) : null,
        el("td", { class: "motion" }, c.motion),
        el("td", { class: "reduced-f" }, fixed(c.frequency, 3)),
        el("td", { class: "mode-label" }, c.mode ? [el("span", { class: `group-chip g${c.mode.group}` }, c.mode.id), ` ${c.mode.name}`] : "no full-car mode moves so"),
        el("td", { class: "full-f" }, c.mode ? fixed(c.mode.frequencyHz, 3) : "—"),
        el("td", {}, c.mode ? percent(c.difference, 1) : "—"),
      ));
    });
  }
  const table = el("table", { class: "data wrap reduced-table" },
    el("caption", { class: "caption" }, "Each mode of a simpler model beside the full-car mode that makes the same motion (the largest share of its kinetic energy in the same coordinates), not beside the nearest frequency."),
    el("thead", {}, el("tr", {},
      el("th", { scope: "col" }, "Model and how it is built from the car"),
      el("th", { scope: "col" }, "Its mode: what moves"),
      el("th", { scope: "col" }, "Frequency (Hz)"),
      el("th", { scope: "col" }, "Full-car mode of that motion"),
      el("th", { scope: "col" }, "Full car (Hz)"),
      el("th", { scope: "col" }, "Difference"))),
    body);
  return { table, matches };
}

/** The lesson, stated from the numbers rather than assumed; group(g) gives the full car's frequencies in group g. */
function lessonText(matches, reduced, group) {
  const sentences = [];
  const pitch = matches.halfPitch;
  if (pitch) {
    const worst = Math.max(...pitch.map((c) => Math.abs(Number.isFinite(c.difference) ? c.difference : Infinity)));
    sentences.push(worst < 0.01
      ? "The bounce–pitch half car reproduces group 1 exactly: because tyres and springs share the track ±B, the full car's bounce–pitch motion is that half car, so nothing is lost for inputs equal on both sides."
      : `The bounce–pitch half car differs from group 1 by up to ${fixed(worst, 2)} %: this car couples roll with bounce and pitch.`);
  }
  const front = matches.quarterFront?.[0];
  const rear = matches.quarterRear?.[0];
  if (front && rear) {
    sentences.push(`The quarter cars put the body's ride frequency at ${fixed(reduced.quarterFront.frequenciesHz[0], 2)} Hz (front) and ${fixed(reduced.quarterRear.frequenciesHz[0], 2)} Hz (rear), where the full car has a bounce mode at ${fixed(group(1)[0], 2)} Hz and a pitch mode at ${fixed(group(1)[1], 2)} Hz: a single corner cannot show how bounce and pitch share the springs.`);
  }
  const roll = matches.halfRoll;
  if (roll) sentences.push(`The bounce–roll half car lumps both axles into one, so it has a single wheel-hop pair where the full car has separate front and rear axle-roll modes (${fixed(group(2)[1] ?? NaN, 2)} and ${fixed(group(2)[2] ?? NaN, 2)} Hz), and it ignores pitch altogether.`);
  return sentences.join(" ");
}

/** Mount the figure. */
export function mount(container, ctx) {
  const { model } = ctx;
  const root = el("div", { class: "reduced" });
  const ladderHost = el("div", { class: "ladder-host" });
  const message = el("p", { class: "figure-error", role: "alert" });
  const tableHost = el("div", { class: "table-wrap" });
  const lesson = el("p", { class: "note" });
  root.append(message, ladderHost, lesson, tableHost);
  container.append(root);

  // Drawn at the width it is shown, so that its text keeps its size (12 px) on a phone: a narrow
  // ladder puts each model's name above its line instead of beside it.
  let lastRows = null;
  const resize = new ResizeObserver(() => {
    if (lastRows && Math.abs(ladderHost.clientWidth - (ladderHost.dataset.width ?? 0)) > 2) drawLadder(lastRows);
  });
  resize.observe(ladderHost);
  function drawLadder(rows) {
    lastRows = rows;
    const width = Math.max(280, Math.round(ladderHost.clientWidth || 760));
    ladderHost.dataset.width = String(width);
    ladderHost.replaceChildren(ladderChart(rows, width));
  }

  function update(results) {
    const { reduced, modes } = results;
    message.textContent = results.errors.reduced ? `The solver refused the simpler models. ${solverRefusal(results.errorInfo.reduced)}` : "";
    if (!reduced || !modes) return;
    const group = (g) => modes.filter((m) => m.group === g).sort((a, b) => a.order - b.order).map((m) => m.frequencyHz);
    const rows = [
      ...model.groups.map((g) => ({ title: `Full car: group ${g.group} (${g.name})`, frequencies: group(g.group), color: `var(--group${g.group})`, full: true })),
      ...MODELS.filter((m) => reduced[m.key]).map((m) => ({ title: m.title, frequencies: reduced[m.key].frequenciesHz, color: "var(--fg-muted)", model: m })),
    ];
    drawLadder(rows);

    const { table, matches } = comparisonTable(rows, reduced, modes, model);
    tableHost.replaceChildren(table);

    lesson.textContent = lessonText(matches, reduced, group);
  }

  return { update, destroy: () => { resize.disconnect(); root.remove(); } };
}
