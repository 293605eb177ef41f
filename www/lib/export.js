// Exports for instructors: every panel's figure as SVG (vector, with its title, axes, tick labels and
// legend as text) and as PNG at twice its size, from an "Export" menu beside the panel's Embed
// button; the matrices as NumPy, MATLAB/Octave, Julia, CSV and SymPy text, pasteable as is; and a
// "Reproduce in Python" script (NumPy/SciPy) that rebuilds the current car's matrices from its
// parameters and finds its natural frequencies. Numbers are written in their shortest round-trip
// form, so pasted matrices are the page's matrices exactly. Downloads are blob: URLs (no request).
import { el } from "./dom.js";
import { download, downloadBlob } from "./csv.js";
import { cssColor } from "./theme.js";
import { placeMarkerLabels } from "./plot.js";

const SVG_NS = "http://www.w3.org/2000/svg";

/** A number as code: shortest round-trip text (what the page computed), "0" for zeros. */
const num = (v) => (Object.is(v, -0) || v === 0 ? "0" : String(v));

/** The matrices of M q̈ + C q̇ + K q = Ky y + Cy ẏ + Bu F, in the order the page shows them, with
 * what their columns are: set once from modelInfo().matrices (setupExports). */
let MATRICES = [];
const keys = () => MATRICES.map((m) => m.key);

/** Rows and columns of each matrix, for comments and CSV headers. */
function labels(matrices, key) {
  const columns = MATRICES.find((m) => m.key === key)?.columns;
  return { rows: matrices.dofs, cols: columns === "inputs" ? matrices.inputs : columns === "actuators" ? matrices.actuators : matrices.dofs };
}

/** The matrices as NumPy code: `import numpy as np` and one np.array per matrix. */
export function matricesAsNumpy(matrices) {
  const out = ["import numpy as np", "", `# coordinates q = [${matrices.dofs.join(", ")}], road inputs y = [${matrices.inputs.join(", ")}], actuator forces F = [${matrices.actuators.join(", ")}] (SI units)`];
  for (const key of keys()) {
    out.push(`${key} = np.array([`, ...matrices[key].map((row) => `    [${row.map(num).join(", ")}],`), "])");
  }
  return `${out.join("\n")}\n`;
}

/** The matrices as MATLAB/Octave code. */
export function matricesAsMatlab(matrices) {
  const out = [`% coordinates q = [${matrices.dofs.join(", ")}], road inputs y = [${matrices.inputs.join(", ")}], actuator forces F = [${matrices.actuators.join(", ")}] (SI units)`];
  for (const key of keys()) out.push(`${key} = [${matrices[key].map((row) => row.map(num).join(", ")).join(";\n     ")}];`);
  return `${out.join("\n")}\n`;
}

/** The matrices as Julia code. */
export function matricesAsJulia(matrices) {
  const out = [`# coordinates q = [${matrices.dofs.join(", ")}], road inputs y = [${matrices.inputs.join(", ")}], actuator forces F = [${matrices.actuators.join(", ")}] (SI units)`];
  for (const key of keys()) out.push(`${key} = [${matrices[key].map((row) => row.map((v) => (Number.isInteger(v) ? `${num(v)}.0` : num(v))).join(" ")).join(";\n     ")}]`);
  return `${out.join("\n")}\n`;
}

/** The matrices as CSV: one block per matrix, a header row of column names and the row's name first. */
export function matricesAsCsv(matrices) {
  const blocks = keys().map((key) => {
    const { rows, cols } = labels(matrices, key);
    return [`${key},${cols.join(",")}`, ...matrices[key].map((row, i) => `${rows[i]},${row.map(num).join(",")}`)].join("\n");
  });
  return `${blocks.join("\n\n")}\n`;
}

/** Plain symbolic text (`2*(k1 + k2)*B^2`) as Python (`**` for powers). */
const python = (text) => text.replace(/\^/g, "**");

/** The symbolic matrices as SymPy code: the parameters as positive symbols, one Matrix per matrix. */
export function matricesAsSympy(symbolic, parameterNames) {
  const out = ["from sympy import Matrix, symbols", "", `${parameterNames.join(", ")} = symbols("${parameterNames.join(" ")}", positive=True)`];
  for (const key of keys()) {
    out.push(`${key} = Matrix([`, ...symbolic[key].text.map((row) => `    [${row.map(python).join(", ")}],`), "])");
  }
  return `${out.join("\n")}\n`;
}

/**
 * A Python script that rebuilds the car's matrices from its parameters (the symbolic entries with
 * this car's values) and prints its undamped natural frequencies, det(K − ω²M) = 0 (eq. 20),
 * with SciPy's generalized symmetric eigen-solver.
 */
export function pythonScript({ params, symbolic, dofs, address }) {
  const names = Object.keys(params);
  const matrix = (key) => [`${key} = np.array([`, ...symbolic[key].text.map((row) => `    [${row.map(python).join(", ")}],`), "], dtype=float)"];
  return [
    '"""The full-car model (Bala Raju and Venkatachalam, IJSER) for one car: its matrices rebuilt from the',
    "parameters, and its undamped natural frequencies from det(K - w^2 M) = 0 (eq. 20).",
    `Written by the full-car teaching page${address ? ` (${address})` : ""}; needs numpy and scipy."""`,
    "import numpy as np",
    "from scipy.linalg import eigh",
    "",
    "# The car's parameters (SI units: kg, kg m^2, N/m, N s/m, m).",
    ...names.map((name) => `${name} = ${num(params[name])}`),
    "",
    `# Coordinates, in the order of the rows: ${dofs.join(", ")}.`,
    ...matrix("M"), ...matrix("C"), ...matrix("K"),
    "",
    "# Free undamped motion q = phi sin(w t): (K - w^2 M) phi = 0.",
    "w2, phi = eigh(K, M)",
    "f = np.sqrt(w2) / (2 * np.pi)",
    'print("natural frequencies (Hz):")',
    "for value in f:",
    '    print(f"{value:.9f}")',
    "",
  ].join("\n");
}

// ---------------------------------------------------------------- SVG and PNG of a figure

function svg(tag, attributes = {}, text) {
  const node = document.createElementNS(SVG_NS, tag);
  for (const [key, value] of Object.entries(attributes)) if (value !== undefined && value !== null) node.setAttribute(key, String(value));
  if (text !== undefined) node.textContent = text;
  return node;
}

const FONT = "system-ui, -apple-system, 'Segoe UI', Roboto, Arial, sans-serif";

/** A colour as the plot drew it: a CSS custom property resolved, anything else as it is. */
const colour = (c, fallback = "#333") => (typeof c === "string" && c.startsWith("--") ? cssColor(c) || fallback : c || fallback);

/** One uPlot chart as SVG: the plot area's lines, markers, both axes' ticks and labels, and the legend. */
function plotGroup({ chart, config }, title, { bandOutline, bandLabelAt }) {
  const g = svg("g");
  const ratio = chart.ctx.canvas.width / chart.width || 1;
  const left = chart.bbox.left / ratio;
  const top = chart.bbox.top / ratio;
  const width = chart.bbox.width / ratio;
  const height = chart.bbox.height / ratio;
  const fg = colour("--fg", "#222");
  const muted = colour("--fg-muted", "#555");
  const grid = colour("--grid", "#ddd");
  let y0 = 0;
  if (title) {
    g.append(svg("text", { x: 0, y: 14, "font-size": 13, "font-weight": 600, fill: fg, "font-family": FONT }, title));
    y0 = 22;
  }
  const plot = svg("g", { transform: `translate(0 ${y0})` });
  g.append(plot);
  const clipId = `clip-${Math.random().toString(36).slice(2, 9)}`;
  const clip = svg("clipPath", { id: clipId });
  clip.append(svg("rect", { x: left, y: top, width, height }));
  plot.append(clip, svg("rect", { x: left, y: top, width, height, fill: "none", stroke: grid }));
  const [xAxis, yAxis] = chart.axes;
  (xAxis._splits ?? []).forEach((value, i) => {
    const x = left + chart.valToPos(value, "x");
    plot.append(svg("line", { x1: x, x2: x, y1: top, y2: top + height, stroke: grid }));
    const label = xAxis._values?.[i];
    if (label) plot.append(svg("text", { x, y: top + height + 16, "text-anchor": "middle", "font-size": 11, fill: muted, "font-family": FONT, class: "tick x" }, label));
  });
  (yAxis._splits ?? []).forEach((value, i) => {
    const y = top + chart.valToPos(value, "y");
    plot.append(svg("line", { x1: left, x2: left + width, y1: y, y2: y, stroke: grid }));
    const label = yAxis._values?.[i];
    if (label) plot.append(svg("text", { x: left - 6, y: y + 4, "text-anchor": "end", "font-size": 11, fill: muted, "font-family": FONT, class: "tick y" }, label));
  });
  if (config.xLabel) plot.append(svg("text", { x: left + width / 2, y: top + height + 34, "text-anchor": "middle", "font-size": 12, fill: fg, "font-family": FONT, class: "axis-label x" }, config.xLabel));
  if (config.yLabel) plot.append(svg("text", { x: 0, y: 0, transform: `translate(12 ${top + height / 2}) rotate(-90)`, "text-anchor": "middle", "font-size": 12, fill: fg, "font-family": FONT, class: "axis-label y" }, config.yLabel));
  const lines = svg("g", { "clip-path": `url(#${clipId})` });
  // Shaded bands (the road classes), under the lines, as the page draws them.
  const logY = chart.scales.y?.distr === 3;
  for (const band of config.bands ?? []) {
    const points = bandOutline(chart, band).filter(([, lower, upper]) => !logY || (lower > 0 && upper > 0));
    if (points.length < 2) continue;
    const at = (x, y) => `${(left + chart.valToPos(x, "x")).toFixed(2)} ${(top + chart.valToPos(y, "y")).toFixed(2)}`;
    const outline = [...points.map(([x, , upper]) => at(x, upper)), ...[...points].reverse().map(([x, lower]) => at(x, lower))];
    lines.append(svg("path", { d: `M${outline.join("L")}Z`, fill: colour(band.color, muted), "fill-opacity": band.alpha ?? 0.08, stroke: "none" }));
    const toPixel = (x, y) => ({ x: left + chart.valToPos(x, "x"), y: top + chart.valToPos(y, "y") });
    const label = band.label ? bandLabelAt(points, logY, toPixel, (y) => y > top + 8 && y < top + height - 6) : null;
    if (label) lines.append(svg("text", { x: label.x, y: label.y + 4, "text-anchor": "end", "font-size": 11, fill: muted, "font-family": FONT, class: "band" }, band.label));
  }
  const xs = chart.data[0];
  chart.series.forEach((series, index) => {
    if (index === 0 || series.show === false) return;
    const ys = chart.data[index];
    const parts = [];
    let pen = "M";
    for (let i = 0; i < xs.length; i += 1) {
      const x = xs[i];
      const y = ys?.[i];
      if (x === null || y === null || y === undefined || !Number.isFinite(x) || !Number.isFinite(y) || (config.xLog && x <= 0) || (config.yLog && y <= 0)) {
        pen = "M";
        continue;
      }
      parts.push(`${pen}${(left + chart.valToPos(x, "x")).toFixed(2)} ${(top + chart.valToPos(y, "y")).toFixed(2)}`);
      pen = "L";
    }
    const spec = config.series[index - 1] ?? {};
    lines.append(svg("path", { d: parts.join(""), fill: "none", stroke: colour(spec.color), "stroke-width": spec.width ?? 1.75, "stroke-dasharray": spec.dash?.join(" ") }));
  });
  // The labels where the page puts them (placeMarkerLabels), at the SVG's text size.
  const markers = [...(config.markers ?? [])].sort((a, b) => a.x - b.x).filter((m) => Number.isFinite(m.x) && m.x >= chart.scales.x.min && m.x <= chart.scales.x.max);
  const labelled = markers.filter((m) => m.label);
  const places = placeMarkerLabels(labelled.map((m) => ({ x: left + chart.valToPos(m.x, "x"), width: 5.6 * m.label.length })), { left, right: left + width });
  for (const marker of markers) {
    const x = left + chart.valToPos(marker.x, "x");
    lines.append(svg("line", { x1: x, x2: x, y1: top, y2: top + height, stroke: colour(marker.color, muted), "stroke-dasharray": "4 3" }));
    const place = marker.label ? places[labelled.indexOf(marker)] : null;
    if (place) lines.append(svg("text", { x: place.x, y: top + 12 + 13 * place.row, "font-size": 10, fill: colour(marker.color, muted), "font-family": FONT }, marker.label));
  }
  plot.append(lines);
  // The legend: each series' colour and label, in one row under the axis label.
  let lx = left;
  const ly = top + height + 54;
  config.series.forEach((spec) => {
    plot.append(svg("line", { x1: lx, x2: lx + 18, y1: ly - 4, y2: ly - 4, stroke: colour(spec.color), "stroke-width": 2.5, "stroke-dasharray": spec.dash?.join(" ") }));
    const text = svg("text", { x: lx + 22, y: ly, "font-size": 11, fill: fg, "font-family": FONT, class: "legend" }, spec.label ?? spec.key ?? "");
    plot.append(text);
    lx += 30 + 6.5 * String(spec.label ?? "").length;
  });
  return { node: g, width: chart.width, height: y0 + top + height + 64 };
}

/** A table (a frequency table, the matrices' grid) as SVG text in a grid. */
function tableGroup(table) {
  const g = svg("g");
  const rows = [...table.rows].map((row) => [...row.cells].map((cell) => cell.textContent.replace(/\s+/g, " ").trim()));
  const columns = Math.max(...rows.map((r) => r.length));
  const widths = Array.from({ length: columns }, (_, j) => Math.min(260, 14 + 6.6 * Math.max(...rows.map((r) => (r.length === columns ? (r[j] ?? "").length : 0)))));
  const fg = colour("--fg", "#222");
  rows.forEach((cells, i) => {
    let x = 0;
    const y = 16 + 20 * i;
    if (cells.length < columns) {
      g.append(svg("text", { x: 0, y, "font-size": 12, "font-weight": 600, fill: fg, "font-family": FONT }, cells.join(" ")));
      return;
    }
    cells.forEach((text, j) => {
      g.append(svg("text", { x, y, "font-size": 12, "font-weight": i === 0 ? 600 : 400, fill: fg, "font-family": FONT }, text));
      x += widths[j];
    });
  });
  return { node: g, width: widths.reduce((a, b) => a + b, 0), height: 20 * rows.length + 8 };
}

/** A canvas (the mode view, a carpet) as an image inside the SVG. */
function canvasGroup(canvas) {
  const rect = canvas.getBoundingClientRect();
  const width = Math.round(rect.width || canvas.width);
  const height = Math.round(rect.height || canvas.height);
  const g = svg("g");
  g.append(svg("image", { href: canvas.toDataURL("image/png"), width, height }));
  return { node: g, width, height };
}

/** The panel's figure as an SVG document: its title, then each plot, canvas and table in page order. */
export async function figureSvg(section, { subtitle = "" } = {}) {
  const plots = await import("./plot.js"); // loaded with the first plot
  const { plotOf } = plots;
  const host = section.querySelector(".figure-host") ?? section;
  const parts = [];
  const seen = new Set();
  for (const node of host.querySelectorAll(".plot, canvas, table")) {
    if ([...seen].some((done) => done.contains(node)) || node.closest("[hidden]") || node.getClientRects().length === 0) continue;
    const entry = node.classList.contains("plot") ? plotOf(node) : null;
    if (entry?.chart) {
      parts.push(plotGroup(entry, node.getAttribute("aria-label"), plots));
      seen.add(node);
    } else if (node.tagName === "CANVAS" && !node.closest(".plot")) {
      parts.push(canvasGroup(node));
      seen.add(node);
    } else if (node.tagName === "TABLE") {
      parts.push(tableGroup(node));
      seen.add(node);
    }
  }
  if (!parts.length) {
    // Text only (the derivation): its headings and paragraphs, one line each.
    const g = svg("g");
    const lines = [...host.querySelectorAll("h3, h4, p")].map((n) => n.textContent.replace(/\s+/g, " ").trim()).filter(Boolean).slice(0, 60);
    lines.forEach((text, i) => g.append(svg("text", { x: 0, y: 16 + 18 * i, "font-size": 12, fill: colour("--fg", "#222"), "font-family": FONT }, text.length > 140 ? `${text.slice(0, 137)}…` : text)));
    parts.push({ node: g, width: 900, height: 18 * lines.length + 8 });
  }
  const title = section.querySelector("h2")?.textContent.trim() ?? "";
  const margin = 16;
  const width = Math.ceil(Math.max(320, ...parts.map((p) => p.width)) + 2 * margin);
  const root = svg("svg", { xmlns: SVG_NS, version: "1.1" });
  root.append(svg("title", {}, title));
  const background = svg("rect", { x: 0, y: 0, width, fill: colour("--plot-bg", "#fff") });
  root.append(background);
  root.append(svg("text", { x: margin, y: margin + 14, "font-size": 16, "font-weight": 700, fill: colour("--fg", "#222"), "font-family": FONT, class: "title" }, title));
  let y = margin + 24;
  if (subtitle) {
    root.append(svg("text", { x: margin, y: y + 10, "font-size": 11, fill: colour("--fg-muted", "#555"), "font-family": FONT }, subtitle));
    y += 20;
  }
  for (const part of parts) {
    part.node.setAttribute("transform", `translate(${margin} ${y + 8})`);
    root.append(part.node);
    y += part.height + 16;
  }
  const height = Math.ceil(y + margin);
  root.setAttribute("width", width);
  root.setAttribute("height", height);
  root.setAttribute("viewBox", `0 0 ${width} ${height}`);
  background.setAttribute("height", height);
  return { text: new XMLSerializer().serializeToString(root), width, height };
}

/** The SVG drawn at `scale` times its size into a PNG blob. */
export async function svgToPng({ text, width, height }, scale = 2) {
  // A data: URL, which the page's Content-Security-Policy admits for images (blob: it may not).
  const url = `data:image/svg+xml;charset=utf-8,${encodeURIComponent(text)}`;
  {
    const image = new Image();
    await new Promise((resolve, reject) => {
      image.onload = resolve;
      image.onerror = () => reject(new Error("the figure's SVG could not be drawn"));
      image.src = url;
    });
    const canvas = document.createElement("canvas");
    canvas.width = Math.round(width * scale);
    canvas.height = Math.round(height * scale);
    const pen = canvas.getContext("2d");
    pen.scale(scale, scale);
    pen.drawImage(image, 0, 0, width, height);
    return await new Promise((resolve) => canvas.toBlob(resolve, "image/png"));
  }
}

// ---------------------------------------------------------------- the page's buttons

/** The code writers a figure's export formats receive (as `code`). */
const CODE = { matricesAsNumpy, matricesAsMatlab, matricesAsJulia, matricesAsCsv, matricesAsSympy, pythonScript };

/**
 * Add the Export menu to each panel's header (beside Embed), once the panel's module has loaded:
 * SVG and PNG of its figure, then the items its module declares in `exportFormats` (none to leave
 * the menu out). A format is { id, label, text(tools) } and either `copy` (what the copied text
 * is called) or `file` and `type` (a download); `tools` holds { code, result(name), params(),
 * symbolic() (the car's symbolic matrices), model, pageAddress() }.
 * sections: name → <section>; figureModule(name): the promise of a panel's module;
 * scheduler: lib/scheduler.js; loadText(): the text module's promise.
 */
export function setupExports({ sections, figureModule, scheduler, model, loadText, carInfo, pageAddress }) {
  MATRICES = model.matrices;
  const subtitle = () => {
    const info = carInfo();
    const changed = Object.entries(info.params).filter(([name, value]) => value !== info.base[name]);
    const preset = info.presets.find((p) => p.id === info.presetId)?.name ?? "";
    return `${preset}${changed.length ? `, with ${changed.map(([k, v]) => `${k} = ${v}`).join(", ")}` : ""} — full-car model, computed by the page`;
  };
  const status = (menu, message) => {
    menu.querySelector(".export-status").textContent = message;
    setTimeout(() => { menu.querySelector(".export-status").textContent = ""; }, 2500);
  };
  const copy = async (menu, text, what) => {
    try {
      await navigator.clipboard.writeText(text);
      status(menu, `${what} copied`);
    } catch {
      download(`${what.replace(/\W+/g, "-").toLowerCase()}.txt`, text, "text/plain;charset=utf-8");
      status(menu, `${what} downloaded (the clipboard was refused)`);
    }
  };
  const tools = {
    code: CODE,
    result: (name) => scheduler.result(name),
    params: () => scheduler.params(),
    symbolic: async () => (await loadText()).symbolicMatrices(scheduler.params()).symbolic,
    model,
    pageAddress,
  };
  const addMenu = (name, section, formats) => {
    const header = section.querySelector(".panel-header");
    if (!header || formats === null) return;
    const items = el("div", { class: "export-items" });
    const menu = el("details", { class: "export-menu" }, el("summary", { title: "Download this figure as SVG or PNG, or copy its numbers as code" }, "Export"), items,
      el("span", { class: "export-status", role: "status" }));
    const button = (label, action, attributes = {}) => {
      const b = el("button", { type: "button", ...attributes }, label);
      b.addEventListener("click", async () => {
        try {
          await action();
        } catch (error) {
          status(menu, `Export failed: ${error?.message || error}`);
        }
      });
      items.append(b);
    };
    button("SVG", async () => {
      const figure = await figureSvg(section, { subtitle: subtitle() });
      downloadBlob(`fullcar-${name}.svg`, new Blob([figure.text], { type: "image/svg+xml" }));
    }, { dataset: { export: "svg" } });
    button("PNG (2×)", async () => {
      const figure = await figureSvg(section, { subtitle: subtitle() });
      downloadBlob(`fullcar-${name}.png`, await svgToPng(figure, 2));
    }, { dataset: { export: "png" } });
    for (const format of formats ?? []) {
      button(format.label, async () => {
        const text = await format.text(tools);
        if (format.file) download(format.file, text, format.type);
        else await copy(menu, text, format.copy);
      }, { dataset: { export: format.id } });
    }
    const embed = header.querySelector(".embed-button");
    if (embed) embed.after(menu);
    else header.prepend(menu);
  };
  for (const [name, section] of sections) {
    figureModule(name).then((module) => addMenu(name, section, module.exportFormats), () => {}); // a figure that failed to load says so in its panel
  }
}
