// Figure: the matrices of M q̈ + C q̇ + K q = Ky y + Cy ẏ (paper eq. 8 and 10–19), and Bu of the
// control panel's actuators (… + Bu F), symbolic or
// numeric, with the two decoupled groups tinted. Hovering or focusing an entry names the springs
// and dampers that contribute to it. Symbolic cells are rendered once; update() only rewrites the
// numbers (and re-renders a symbolic cell only if its LaTeX changed, e.g. a changed model).

import { setMath, renderMath, copyButton, bmatrix } from "../lib/math.js";
import { formatNumber, latexNumber, symbolText } from "../lib/format.js";
import { el } from "../lib/dom.js";

export const id = "matrices";
export const title = "Mass, damping and stiffness matrices";
export const needs = ["matrices", "symbolic"];
/** The Export menu's items besides SVG and PNG (lib/export.js): the matrices as code, to paste. */
export const exportFormats = [
  { id: "numpy", label: "Copy as NumPy", copy: "NumPy matrices", text: ({ code, result }) => code.matricesAsNumpy(result("matrices")) },
  { id: "matlab", label: "Copy as MATLAB/Octave", copy: "MATLAB matrices", text: ({ code, result }) => code.matricesAsMatlab(result("matrices")) },
  { id: "julia", label: "Copy as Julia", copy: "Julia matrices", text: ({ code, result }) => code.matricesAsJulia(result("matrices")) },
  { id: "csv", label: "Copy as CSV", copy: "CSV matrices", text: ({ code, result }) => code.matricesAsCsv(result("matrices")) },
  { id: "sympy", label: "Copy as SymPy (symbolic)", copy: "SymPy matrices", text: async ({ code, symbolic, model }) => code.matricesAsSympy(await symbolic(), model.parameters.map((p) => p.name)) },
];

/** The paper's equation numbers of each group's equations. */
const GROUP_EQUATIONS = { 1: "eqs. (10)–(14)", 2: "eqs. (15)–(19)" };

/** The matrices as the model names them: { key, latex, name, columns, quantity } (modelInfo().matrices). */
let MATRICES = [];

let mountCount = 0;


function radioGroup(legend, name, options, checked, onChange) {
  const fieldset = el("fieldset", { class: "fig-segmented" }, el("legend", { text: legend }));
  for (const option of options) {
    const input = el("input", { type: "radio", name, value: option.value });
    input.checked = option.value === checked;
    input.addEventListener("change", () => { if (input.checked) onChange(option.value); });
    const label = el("label", { title: option.title ?? "" }, input);
    if (option.latex) label.append(renderMath(option.latex));
    else label.append(option.label);
    fieldset.append(label);
  }
  return fieldset;
}

// Units of entry (i, j): generalized force of row i per generalized coordinate (or road input, or
// actuator force) j.
function unitOf(matrixKey, rowRotational, columnRotational) {
  const force = rowRotational ? "N·m" : "N";
  // An actuator's lever: a force of 1 N is a moment of so many N·m about an angle's axis.
  if (MATRICES.find((m) => m.key === matrixKey)?.quantity === "lever") return rowRotational ? "m" : "";
  if (MATRICES.find((m) => m.key === matrixKey)?.quantity === "mass") {
    if (rowRotational && columnRotational) return "kg·m²";
    return rowRotational || columnRotational ? "kg·m" : "kg";
  }
  const seconds = MATRICES.find((m) => m.key === matrixKey)?.quantity === "damping" ? "·s" : "";
  const per = columnRotational ? "/rad" : "/m";
  if (force === "N·m" && per === "/m") return seconds ? "N·s" : "N"; // N·m per m
  return `${force}${seconds}${per}`;
}

function isZero(value, scale) {
  return Math.abs(value) <= 1e-12 * Math.max(scale, 1e-300);
}

function maxAbs(matrix) {
  let largest = 0;
  for (const row of matrix) for (const value of row) largest = Math.max(largest, Math.abs(value));
  return largest;
}

/** The group of each coordinate (0 for none), from the solver's matrices. */
function groupIndex(result) {
  const groupOf = new Array(result.dofs.length).fill(0);
  for (const group of result.groups ?? []) for (const index of group.indices) groupOf[index] = group.group;
  return groupOf;
}

/** Whether a coordinate is an angle. */
function rotational(model, index) {
  return model.dofs[index].unit === "rad";
}

/** The LaTeX of a matrix's columns: the coordinates, the wheels (Ky, Cy) or the actuators (Bu). */
function columnLatex(result, model, key) {
  const columns = MATRICES.find((m) => m.key === key).columns;
  if (columns === "dofs") return result.dofsLatex ?? result.dofs;
  if (columns === "actuators") return model.info.actuators.map((a) => a.latex);
  return model.wheels.map((wheel) => wheel.latex);
}

/** The names of a matrix's columns, as the results key them. */
function columnNames(result, key) {
  const columns = MATRICES.find((m) => m.key === key).columns;
  return columns === "dofs" ? result.dofs : columns === "actuators" ? result.actuators : result.inputs;
}

/** "K", "K_y", … */
function matrixSymbol(key) {
  return MATRICES.find((m) => m.key === key)?.latex ?? key;
}

/** A whole matrix as LaTeX, symbolic or numeric. */
function matrixLatex(result, key, form) {
  const rows = form === "numeric" ? result[key].map((row) => row.map((v) => latexNumber(v, 6))) : result.symbolic[key].latex;
  return `${matrixSymbol(key)} = ${bmatrix(rows)}`;
}

/** How many entries of M, C and K couple two groups. */
function offBlockNonzero(result) {
  const groupOf = groupIndex(result);
  let count = 0;
  for (const key of MATRICES.filter((m) => m.columns === "dofs").map((m) => m.key)) {
    const scale = maxAbs(result[key]);
    result[key].forEach((row, i) => row.forEach((v, j) => {
      if (groupOf[i] !== groupOf[j] && !isZero(v, scale)) count += 1;
    }));
  }
  return count;
}

/** Arrow keys, Home and End move the focus between a grid's cells. */
function moveInGrid(event, cells) {
  const cell = event.target.closest("td[data-i]");
  if (!cell) return;
  let i = Number(cell.dataset.i);
  let j = Number(cell.dataset.j);
  const rows = cells.length;
  const cols = cells[0].length;
  switch (event.key) {
    case "ArrowRight": j = Math.min(cols - 1, j + 1); break;
    case "ArrowLeft": j = Math.max(0, j - 1); break;
    case "ArrowDown": i = Math.min(rows - 1, i + 1); break;
    case "ArrowUp": i = Math.max(0, i - 1); break;
    case "Home": j = 0; if (event.ctrlKey) i = 0; break;
    case "End": j = cols - 1; if (event.ctrlKey) i = rows - 1; break;
    default: return;
  }
  event.preventDefault();
  cells[i][j].cell.focus();
}

/** One matrix as a grid: headers typeset, a symbol and a number per cell (filled by fillTable). */
function tableFor(key, result, model, detailId) {
  const spec = MATRICES.find((m) => m.key === key);
  const rowsLatex = result.dofsLatex ?? result.dofs;
  const colsLatex = columnLatex(result, model, key);
  const table = el("table", {
    class: "fig-matrix-table",
    role: "grid",
    "aria-label": `${spec.name} ${key}, ${rowsLatex.length} rows by ${colsLatex.length} columns; arrow keys move between entries`,
    "aria-describedby": detailId,
  });
  const head = el("tr", {}, el("th", { scope: "col", class: "fig-corner" }, renderMath(matrixSymbol(key))));
  colsLatex.forEach((latex) => head.append(el("th", { scope: "col", class: "fig-colhead" }, renderMath(latex))));
  table.append(el("thead", {}, head));
  const body = el("tbody");
  const cells = rowsLatex.map((latex, i) => {
    const row = el("tr", {}, el("th", { scope: "row", class: "fig-rowhead" }, renderMath(latex)));
    body.append(row);
    return colsLatex.map((_, j) => {
      const sym = el("span", { class: "fig-sym" });
      const num = el("span", { class: "fig-num" });
      const cell = el("td", { role: "gridcell", tabindex: "-1", "data-i": i, "data-j": j }, sym, num);
      row.append(cell);
      return { cell, sym, num, text: "" };
    });
  });
  table.append(body);
  cells[0][0].cell.tabIndex = 0;
  table.addEventListener("keydown", (event) => moveInGrid(event, cells));
  return { key, table, cells };
}

/** The tint of a cell: its group's block, off-block (outlined when it couples), a tinted row for Ky and Cy. */
function cellClass(square, groupOf, i, j, zero) {
  let block;
  if (!square) block = groupOf[i] === 1 ? "fig-g1 fig-rowtint" : groupOf[i] === 2 ? "fig-g2 fig-rowtint" : "fig-gx";
  else if (groupOf[i] === groupOf[j]) block = groupOf[i] === 1 ? "fig-g1" : groupOf[i] === 2 ? "fig-g2" : "fig-gx";
  else block = zero ? "fig-off" : "fig-off fig-coupling";
  return `${block}${zero ? " fig-zero" : ""}`;
}

/** Writes symbols (only when changed), numbers, classes and labels into one table. */
function fillTable(entry, result, model) {
  const { key, cells } = entry;
  const values = result[key];
  const symbolic = result.symbolic[key];
  const sources = result.sources?.[key];
  const groupOf = groupIndex(result);
  const square = MATRICES.find((m) => m.key === key).columns === "dofs";
  const scale = maxAbs(values);
  cells.forEach((rowCells, i) => rowCells.forEach((c, j) => {
    const value = values[i][j];
    setMath(c.sym, symbolic.latex[i][j]);
    const text = formatNumber(value, 6);
    if (c.num.textContent !== text) c.num.textContent = text;
    const zero = isZero(value, scale);
    const className = cellClass(square, groupOf, i, j, zero);
    if (c.cell.className !== className) c.cell.className = className;
    const contributors = sources?.[i]?.[j] ?? [];
    const label = `${key} row ${result.dofs[i]}, column ${columnNames(result, key)[j]}: `
      + `${symbolic.text[i][j]} = ${text}${zero ? "" : " " + unitOf(key, rotational(model, i), square ? rotational(model, j) : false)}`
      + (contributors.length ? `; from ${contributors.join(", ")}` : "");
    if (c.text !== label) {
      c.cell.setAttribute("aria-label", label);
      c.text = label;
    }
  }));
}

/** The figure's title: eq. (8) with the coordinates, the road inputs and the actuators' forces. */
function figureTitle(id, model) {
  const title = el("figcaption", { class: "fig-title", id: `${id}-title` });
  title.append("The matrices of ", renderMath("M\\ddot q + C\\dot q + Kq = K_y\\,y + C_y\\,\\dot y"),
    " (eq. 8), with ", renderMath(`q = [${model.dofs.map((d) => d.latex).join(", ")}]^T`),
    " and ", renderMath(`y = [${model.wheels.map((w) => w.latex).join(", ")}]^T`),
    "; with the control panel's actuators the right-hand side gains ", renderMath("B_u F"), ", ",
    renderMath(`F = [${model.info.actuators.map((a) => a.latex).join(", ")}]^T`));
  return title;
}

/** Whether the groups split in this car, in words: the zero blocks, or the entries that couple them, and the solver's reason. */
function structureText(result, model) {
  const count = offBlockNonzero(result);
  const coupled = result.coupled || count > 0;
  const note = coupled && count === 0
    ? "The solver reports that the coordinates no longer split into two independent groups in this model."
    : coupled
    ? `The groups are coupled in this model: ${count} entr${count === 1 ? "y" : "ies"} of M, C, K outside the two blocks ${count === 1 ? "is" : "are"} nonzero (outlined), so bounce–pitch and roll can no longer be solved separately.`
    : "Every entry of M, C and K outside the two tinted blocks is zero, so the seven equations split into group 1 (eq. 9a) and group 2 (eq. 9b). The road drives both: Ky and Cy feed the sum of a pair's inputs to group 1 and their difference to group 2.";
  // The solver's sentence on why the groups split, or what breaks the split in this car.
  const why = model.structure?.explanation;
  return why ? `${note} ${why}` : note;
}

/** What one entry is: its row and column, its symbolic and numeric value with the unit, and which springs and dampers make it up. */
function entryDetail({ key, i, j }, result, model) {
  const square = MATRICES.find((m) => m.key === key).columns === "dofs";
  const value = result[key][i][j];
  const zero = isZero(value, maxAbs(result[key]));
  const symbolic = result.symbolic[key].latex[i][j];
  const rowName = model.dofs[i].description;
  const columns = MATRICES.find((m) => m.key === key).columns;
  const colName = square ? model.dofs[j].description : columns === "actuators" ? `force of the ${model.info.actuators[j].corner} actuator` : `road at the ${model.wheels[j].corner} wheel`;
  const unit = zero ? "" : `\\ \\text{${unitOf(key, rotational(model, i), square ? rotational(model, j) : false)}}`;
  const colsLatex = columnLatex(result, model, key);
  const symbol = key.length > 1 ? `(${matrixSymbol(key)})` : key;
  const numeric = `${latexNumber(value, 6)}${unit}`;
  const formula = `${symbol}_{${i + 1}${j + 1}} = ${symbolic === "0" ? "" : symbolic + " = "}${numeric}`;
  const where = el("div", { class: "fig-detail-where" }, "Row ", renderMath((result.dofsLatex ?? result.dofs)[i]),
    ` (equation of the ${rowName}), column `, renderMath(colsLatex[j]), ` (${colName}).`);
  const math = el("div", { class: "fig-detail-formula" });
  setMath(math, formula);
  const contributors = result.sources?.[key]?.[i]?.[j] ?? [];
  let from;
  if (key === "M") {
    from = el("div", {}, i === j ? `Inertia of the ${rowName.replace(/ (bounce|pitch|roll).*$/, "")} for this coordinate.` : "The mass matrix is diagonal: each coordinate is measured at a centre of mass.");
  } else if (columns === "actuators") {
    from = el("div", {}, zero ? "This actuator does not move this coordinate." : `The lever of the ${model.info.actuators[j].corner} actuator on the ${rowName}: its corner's displacement row minus its axle end's.`);
  } else if (contributors.length === 0) {
    from = el("div", {}, "No spring or damper links these two coordinates.");
  } else {
    from = el("div", {}, zero ? "Contributions from " : "From ");
    const list = el("ul", { class: "fig-contributors" });
    for (const name of contributors) list.append(el("li", { class: /damp/.test(name) ? "fig-damper" : "fig-spring", text: name }));
    from.append(list);
    if (zero) from.append(" cancel: the right and left members sit at the same distance B from the centre line, one at −B and one at +B.");
  }
  return [where, math, from];
}

/** Mounts the matrices figure into `container`. */
export function mount(container, ctx) {
  const { model } = ctx;
  MATRICES = model.info.matrices;
  const id = `fig-matrices-${++mountCount}`;
  // The numbers come from the solver, the symbols and contributors from the text module.
  let result = null;
  let current = "K";
  let view = "symbolic";
  const tables = new Map(); // matrix key → { table, cells: [[{ cell, sym, num, latex, text }]] }
  let activeCell = null; // { key, i, j } shown in the detail area
  let focusedCell = null;

  const figure = el("figure", { class: "fig-figure fig-matrices", "aria-labelledby": `${id}-title` });
  const title = figureTitle(id, model);

  const matrixPicker = radioGroup("Matrix", `${id}-matrix`,
    MATRICES.map((m) => ({ value: m.key, latex: m.latex, title: m.name })),
    current, (value) => { current = value; show(); });
  const viewPicker = radioGroup("Entries", `${id}-view`, [
    { value: "symbolic", label: "symbolic" },
    { value: "numeric", label: "numeric" },
  ], view, (value) => { view = value; figure.classList.toggle("fig-show-numeric", view === "numeric"); refreshDetail(); });
  const copy = copyButton(() => matrixLatex(result, current, view), { label: "Copy matrix LaTeX" });
  const toolbar = el("div", { class: "fig-toolbar" }, matrixPicker, viewPicker, copy);

  const structureNote = el("p", { class: "fig-note", "aria-live": "polite" });
  const heading = el("p", { class: "fig-matrix-heading" });
  const tableHolder = el("div", { class: "fig-scroll fig-matrix-holder" });
  // Not a live region: each cell's aria-label already carries the same facts when focused.
  const detail = el("div", { class: "fig-matrix-detail", id: `${id}-detail` });
  const legend = el("p", { class: "fig-caption fig-matrix-legend" },
    model.groups.map((group) => [
      el("span", { class: `fig-swatch fig-swatch-g${group.group}`, "aria-hidden": "true" }), ` group ${group.group}: ${group.name} `,
      renderMath(`(${group.dofs.map((name) => model.dof(name).latex).join(", ")})`), `${model.structure?.coupled ? "" : `, ${GROUP_EQUATIONS[group.group] ?? ""}`}   `,
    ]),
    el("span", { class: "fig-swatch fig-swatch-zero", "aria-hidden": "true" }), " zero entries");

  figure.append(title, toolbar, structureNote, heading, tableHolder, detail, legend);
  container.append(figure);

  function buildTable(key) {
    const entry = tableFor(key, result, model, `${id}-detail`);
    const at = (cell) => ({ key, i: Number(cell.dataset.i), j: Number(cell.dataset.j) });
    entry.table.addEventListener("mouseover", (event) => {
      const cell = event.target.closest("td[data-i]");
      if (cell) setDetail(at(cell));
    });
    entry.table.addEventListener("mouseleave", () => setDetail(focusedCell));
    entry.table.addEventListener("focusin", (event) => {
      const cell = event.target.closest("td[data-i]");
      if (!cell) return;
      for (const rowCells of entry.cells) for (const c of rowCells) c.cell.tabIndex = -1;
      cell.tabIndex = 0;
      focusedCell = at(cell);
      setDetail(focusedCell);
    });
    tables.set(key, entry);
    fillTable(entry, result, model);
    return entry;
  }

  function refreshStructure() {
    structureNote.className = result.coupled || offBlockNonzero(result) > 0 ? "fig-warning" : "fig-note";
    const text = structureText(result, model);
    if (structureNote.textContent !== text) structureNote.textContent = text; // a live region: only real changes
  }

  function show() {
    const spec = MATRICES.find((m) => m.key === current);
    const entry = tables.get(current) ?? buildTable(current);
    tableHolder.replaceChildren(entry.table);
    heading.replaceChildren(renderMath(matrixSymbol(current)), ` — the ${spec.name}`,
      current === "M" ? " (in coordinate order, so the pitch inertia I₄ comes before the roll inertias I₁, I₂, I₃)" : "",
      spec.columns === "inputs" ? ` (rows: equations; columns: wheels ${model.wheels.map((w) => `${symbolText(w.latex)} ${w.corner}`).join(", ")})` : "",
      spec.columns === "actuators" ? ` (rows: equations; columns: the actuators ${model.info.actuators.map((a) => `${a.plain} ${a.corner}`).join(", ")}, each pushing its body corner up and its axle end down)` : "");
    activeCell = null;
    setDetail(null);
  }

  function setDetail(cellRef) {
    activeCell = cellRef && cellRef.key === current ? cellRef : null;
    refreshDetail();
  }

  function refreshDetail() {
    if (!activeCell) {
      detail.replaceChildren(el("span", { class: "fig-hint interaction-hint", text: "Hover over or focus an entry (Tab into the matrix, then arrow keys) to see which springs and dampers make it up." }));
      return;
    }
    detail.replaceChildren(...entryDetail(activeCell, result, model));
  }

  return {
    update(results) {
      if (!results.matrices || !results.symbolic) return;
      const first = result === null;
      result = { ...results.matrices, ...results.symbolic };
      if (first) show();
      for (const entry of tables.values()) fillTable(entry, result, model);
      refreshStructure();
      refreshDetail();
    },
    destroy() {
      figure.remove();
      tables.clear();
    },
  };
}
