// The mode view's text beside the drawing: the chosen mode's frequencies, damping and paper value,
// or the forced response's summary; the drawing scale; the shape or amplitude table. Every name
// and symbol comes from the model, every mode's id, name, label and damped partner from the solver.

import { el as h } from "../../lib/dom.js";
import { fixed, sig, symbol } from "../../lib/format.js";
import { CORNER_DRAWN, FORCED_ROAD } from "./geometry.js";

/** A frequency in Hz with `digits` decimals, in exponent form when too large to read so. */
export function hz(value, digits = 2) {
  return Math.abs(value) < 1e4 ? fixed(value, digits) : sig(value, 4);
}

/** "1/10 speed: 11.29 Hz shown at 1.13 Hz", with a warning when still too fast to follow. */
export function timeScaleText(frequencyHz, speed) {
  const shown = frequencyHz * speed;
  const name = speed === 1 ? "Real time" : `1/${Math.round(1 / speed)} speed`;
  return `${name}: ${hz(frequencyHz)} Hz shown at ${hz(shown)} Hz` + (shown > 6 ? " — too fast to follow, choose a slower speed" : "");
}

function infoRow(label, value) {
  return h("div", { class: "fig-info-row" }, h("span", { class: "fig-info-label", text: label }), h("span", { class: "fig-info-value" }, value));
}

/** The info panel's rows for a mode; `groupName` is the model's name of its group. */
export function modeInfo(mode, groupName) {
  const chip = h("span", { class: `fig-chip fig-group${mode.group}`, text: `group ${mode.group}${groupName ? `: ${groupName}` : ""}` });
  const rows = [
    h("div", { class: "fig-info-title" }, `${mode.label} `, chip),
    infoRow("natural frequency (undamped)", `${hz(mode.frequencyHz, 3)} Hz  (ω = ${hz(mode.omega, 2)} rad/s)`),
  ];
  const d = mode.damped;
  if (d) {
    rows.push(infoRow("with damping", `${hz(d.dampedFrequencyHz, 3)} Hz damped, damping ratio ζ = ${fixed(d.dampingRatio, 3)}`));
    rows.push(h("p", { class: "fig-note", text: `From the eigenvalues s = ${fixed(d.real, 2)} ± ${fixed(d.imag, 2)}i of the state matrix, the damped mode the solver pairs with ${mode.id}. Damping is assumed: the paper gives none.` }));
  } else {
    rows.push(infoRow("with damping", "no oscillatory damped mode pairs with this one (overdamped)"));
  }
  const paper = mode.paperFrequencyHz;
  if (Number.isFinite(paper)) {
    rows.push(infoRow("paper (section 3)", `${paper} Hz, difference ${fixed((100 * (mode.frequencyHz - paper)) / paper, 2)} %`));
  }
  return rows;
}

/** The info panel's rows for the forced response at `frequency` (Hz) with the driven wheels `choiceLabel`. */
export function forcedInfo(frequency, choiceLabel, error, modes) {
  const rows = [h("div", { class: "fig-info-title", text: `Forced response at ${hz(frequency)} Hz — road input at ${choiceLabel}` })];
  if (error) rows.push(h("p", { class: "fig-warning", text: `No steady state to show: ${error}` }));
  const distance = (m) => Math.abs(Math.log(m.frequencyHz / frequency));
  const near = modes.reduce((best, m) => (best && distance(best) <= distance(m) ? best : m), null);
  if (near && Math.abs(near.frequencyHz - frequency) / near.frequencyHz < 0.06) {
    rows.push(h("p", { class: "fig-note", text: `Close to mode ${near.label} (${hz(near.frequencyHz)} Hz): resonance.` }));
  }
  return rows;
}

/** The note under the info panel on how the motion is scaled. */
export function scaleText(forced, scale) {
  const cm = CORNER_DRAWN * 100;
  if (!forced) return `Mode shapes have no absolute size; drawn so that the largest corner moves ${cm} cm. Heights of the parts are for drawing only.`;
  return `Drawn ×${fixed(scale, scale < 10 ? 1 : 0)}: the road moves ${FORCED_ROAD * 100} cm, drawn as ${fixed(FORCED_ROAD * scale * 100, 0)} cm, so that the largest corner or road motion is ${cm} cm on screen.`;
}

/** A coordinate's wording, with the sense of a rotation ("body pitch, front up"). */
function describe(dof) {
  return dof.unit === "rad" && dof.positive ? `${dof.description}, ${dof.positive}` : dof.description;
}

/** A table of one row per coordinate (symbol, description, three value cells, a bar), built once per model. */
export function shapeTable(head, body, dofs) {
  const rows = dofs.map((dof) => {
    const cells = [h("td"), h("td"), h("td")];
    const bar = h("span", { class: "fig-bar" });
    const barCell = h("td", { class: "fig-left" }, bar);
    const row = h("tr", {}, h("th", { scope: "row", class: "fig-left" }, symbol(dof.latex)),
      h("td", { class: "fig-left fig-dof-name", text: describe(dof) }), ...cells, barCell);
    return { row, cells, bar, barCell, dof };
  });
  body.replaceChildren(...rows.map((r) => r.row));
  let headKey = "";
  const setHead = (labels) => {
    const key = labels.join("|");
    if (key === headKey) return;
    headKey = key;
    const row = h("tr");
    labels.forEach((label, k) => row.append(h("th", { scope: "col", class: k < 2 ? "fig-left" : "", text: label })));
    row.append(h("th", { scope: "col", class: "fig-left", text: "" }));
    head.replaceChildren(row);
  };
  return { rows, setHead };
}

/** The table for a mode: φ, φ over its largest component, and each coordinate's energy share. */
export function showModeShape(table, caption, mode) {
  caption.textContent = "Mode shape φ (mass-normalised, φᵀMφ = 1), the same shape scaled to its largest component, and each coordinate's share of the kinetic energy.";
  table.setHead(["", "coordinate", "φ", "φ ÷ max", "energy"]);
  const largest = Math.max(...mode.shape.map(Math.abs)) || 1;
  table.rows.forEach((r, i) => {
    const v = mode.shape[i];
    const share = mode.energyShare?.[i] ?? NaN;
    r.cells[0].textContent = sig(v, 4);
    r.cells[1].textContent = fixed(v / largest, 3);
    r.cells[2].textContent = `${fixed(100 * share, 1)} %`;
    r.bar.style.width = `${fixed(Math.max(0, Number.isFinite(share) ? share * 3 : 0), 2)}rem`;
    r.bar.className = `fig-bar fig-bar-g${r.dof.group}`;
    r.barCell.hidden = false;
    r.row.classList.toggle("fig-inactive", Math.abs(v) < 1e-9 * largest);
  });
}

/** The table for the forced response: amplitude, phase and eq. (24)'s nondimensional value (the solver's). */
export function showForcedShape(table, caption, forced) {
  caption.textContent = "Steady-state amplitude and phase of each coordinate (phase relative to the road at the driven wheel), and the paper's nondimensional response, eq. (24): x/y₀, λ·L₂/y₀, B·γ/y₀ with y₀ = 1 cm.";
  table.setHead(["", "coordinate", "amplitude", "phase", "eq. (24)"]);
  table.rows.forEach((r, i) => {
    const rotational = r.dof.unit === "rad";
    const a = forced ? forced.amplitude[i] : NaN;
    const p = forced ? forced.phaseDeg[i] : NaN;
    const nondimensional = forced ? forced.nondimensional[i] : NaN;
    r.cells[0].textContent = Number.isFinite(a) ? `${sig(a * 1000, 3)} ${rotational ? "mrad" : "mm"}` : "—";
    r.cells[1].textContent = Number.isFinite(p) ? `${fixed(p, 0)}°` : "—";
    r.cells[2].textContent = Number.isFinite(nondimensional) ? sig(nondimensional, 3) : "—";
    r.barCell.hidden = true;
    r.row.classList.remove("fig-inactive");
  });
}
