// The natural-frequency table: the seven undamped natural frequencies (eq. 20), by group, beside the
// paper's printed values with the difference in per cent, and the damped frequency and damping ratio
// of the matching damped mode (state-matrix eigenvalues).
import { el, clear } from "../lib/dom.js";
import { fixed, percent } from "../lib/format.js";

export const id = "frequencies";
export const title = "Natural frequencies";
export const needs = ["modes"];
/** The Export menu's item besides SVG and PNG (lib/export.js): a Python script that finds these frequencies. */
export const exportFormats = [
  {
    id: "python", label: "Reproduce in Python (.py)", file: "fullcar_frequencies.py", type: "text/x-python;charset=utf-8",
    text: async ({ code, symbolic, params, model, pageAddress }) => code.pythonScript({ params: params(), symbolic: await symbolic(), dofs: model.dofNames, address: pageAddress() }),
  },
];

/** "Group 1 · bounce and pitch (x₁, x₂, x₃, λ)", from the model. */
function groupTitle(model, number) {
  const group = model.group(number);
  return group ? `Group ${number} · ${group.name} (${group.dofs.map((name) => model.dof(name).plain).join(", ")})` : `Group ${number}`;
}

/** "1.3 front axle bounce (11.290 Hz)", a row of the paper's table. */
function paperRowText(row) {
  return `${row.id} ${row.name} (${fixed(row.frequencyHz, 3)} Hz)`;
}

/** "a, b and c" (or "a, b or c"). */
function listed(items, conjunction = "and") {
  return items.length < 2 ? items.join("") : `${items.slice(0, -1).join(", ")} ${conjunction} ${items.at(-1)}`;
}

/**
 * What the paper's column means for a car that is not the paper's: each printed value stands beside
 * the mode that moves as the paper's mode of that value did (the solver pairs them by mode shape);
 * a printed value no mode moves like is named, and so is a car with none paired at all.
 */
function changedCarNote(model, modes) {
  const claimed = new Set(modes.map((mode) => mode.paperMode).filter(Boolean));
  if (!claimed.size) {
    return "The printed values belong to the paper's car, and this car's modes are not the paper's (its coordinates or groups differ), so no frequency is compared with them and the difference column is empty.";
  }
  const moved = modes.filter((mode) => mode.paperMode && mode.paperMode !== mode.id).map((mode) => `${mode.id} takes the paper's ${mode.paperMode}`);
  const lost = (model.paperTable ?? []).filter((row) => !claimed.has(row.id)).map(paperRowText);
  let text = "The printed values belong to the paper's car; this car differs, so the difference column shows how far the change has moved each frequency. Each printed value stands beside this car's mode of the same motion, whatever its rank";
  text += moved.length ? ` (${listed(moved)}).` : ".";
  if (lost.length) text += ` No mode of this car moves as the paper's ${listed(lost, "or")}, so ${lost.length > 1 ? "these values are" : "this value is"} compared with none.`;
  return text;
}

/** Mount the tables. */
export function mount(container, ctx) {
  const { model } = ctx;
  const root = el("div", { class: "frequencies" });
  const table = el("table", { class: "data", "aria-describedby": "frequencies-caption" });
  const head = el("thead", {}, el("tr", {},
    el("th", { scope: "col" }, "Mode"),
    el("th", { scope: "col" }, "This page, undamped ", el("var", {}, "f"), el("sub", {}, "n"), " (Hz)"),
    el("th", { scope: "col" }, "Paper, printed (Hz)"),
    el("th", { scope: "col" }, "Difference"),
  ));
  const body = el("tbody");
  table.append(head, body);
  const note = el("p", { class: "note" });
  const caption = el("p", { class: "caption", id: "frequencies-caption" },
    "Undamped frequencies solve det(K − ω²M) = 0 for each group (eq. 20); the paper found them by matrix iteration with sweeping.");

  // What damping does: the damped modes beside the undamped ones, and why they differ.
  const dampedTable = el("table", { class: "data damped-table", "aria-labelledby": "frequencies-damped-title", "aria-describedby": "frequencies-damped-caption" });
  const dampedHead = el("thead", {}, el("tr", {},
    el("th", { scope: "col" }, "Mode"),
    el("th", { scope: "col", title: "the magnitude of the eigenvalue s over 2π" }, "|", el("var", {}, "s"), "|/2π (Hz)"),
    el("th", { scope: "col", title: "the imaginary part of s over 2π: how fast the damped mode oscillates" }, "Damped ", el("var", {}, "f"), el("sub", {}, "d"), " (Hz)"),
    el("th", { scope: "col", title: "ζ = −Re(s)/|s|, from the damped mode's eigenvalue" }, el("var", {}, "ζ"), " of the eigenvalue"),
    el("th", { scope: "col", title: "ζ = φᵀCφ/(2ω), from the undamped mode shape φ" }, "Modal ", el("var", {}, "ζ"), " = φ", el("sup", {}, "T"), "Cφ/2ω"),
  ));
  const dampedBody = el("tbody");
  dampedTable.append(dampedHead, dampedBody);
  const dampedTitle = el("h3", { class: "subhead", id: "frequencies-damped-title" }, "What damping does to each mode");
  const dampedCaption = el("div", { class: "caption damped-explanation", id: "frequencies-damped-caption" },
    el("p", {}, "With damping, each mode's motion is e", el("sup", {}, "st"), " with a complex eigenvalue ", el("var", {}, "s"), " = −ζ|", el("var", {}, "s"), "| ± i·2π", el("var", {}, "f"), el("sub", {}, "d"),
      " of the first-order (state-space) system. Its magnitude |", el("var", {}, "s"), "| plays the part of the natural frequency and ", el("var", {}, "f"), el("sub", {}, "d"), " = |", el("var", {}, "s"), "|√(1 − ζ²)/2π is how fast the mode oscillates as it decays."),
    el("p", {}, "Why |", el("var", {}, "s"), "|/2π is not the undamped ", el("var", {}, "f"), el("sub", {}, "n"),
      ": the assumed damping is not proportional to M or K (the tyres damp little, the dampers much), so C does not diagonalise with the undamped mode shapes: φ", el("sub", {}, "i"), el("sup", {}, "T"), "Cφ", el("sub", {}, "j"),
      " ≠ 0 for two different modes. Damping then couples the modes and changes their shapes, and |", el("var", {}, "s"), "| moves away from ω", el("sub", {}, "n"), ", up or down."),
    el("p", {}, "For the same reason the two damping ratios differ: the modal ζ = φ", el("sup", {}, "T"), "Cφ/2ω uses the undamped shape and ignores the coupling; the eigenvalue's ζ = −Re(", el("var", {}, "s"), ")/|", el("var", {}, "s"), "| is the decay the car really shows. Where they agree the damping is nearly proportional for that mode."));
  root.append(el("div", { class: "table-wrap" }, table), note, caption,
    dampedTitle, el("div", { class: "table-wrap" }, dampedTable), el("p", { class: "note damped-summary" }), dampedCaption);
  const dampedSummary = root.querySelector(".damped-summary");
  container.append(root);

  function update(results) {
    const { modes } = results;
    if (!modes) return;
    const rows = [...modes].sort((a, b) => a.group - b.group || a.order - b.order);
    clear(body);
    clear(dampedBody);
    let lastGroup = null;
    let worst = 0;
    let higher = [];
    for (const mode of rows) {
      if (mode.group !== lastGroup) {
        lastGroup = mode.group;
        body.append(el("tr", { class: `group-row g${mode.group}` }, el("th", { colspan: 4, scope: "rowgroup" }, groupTitle(model, mode.group))));
        dampedBody.append(el("tr", { class: `group-row g${mode.group}` }, el("th", { colspan: 5, scope: "rowgroup" }, groupTitle(model, mode.group))));
      }
      // The solver pairs each printed value with the mode of the same motion, whatever its rank.
      const printed = mode.paperFrequencyHz;
      const difference = Number.isFinite(printed) ? ((mode.frequencyHz - printed) / printed) * 100 : NaN;
      if (Number.isFinite(difference)) worst = Math.max(worst, Math.abs(difference));
      const d = mode.damped;
      const label = () => el("td", { class: "mode-label" }, el("span", { class: `group-chip g${mode.group}` }, mode.id), ` ${mode.name}`);
      body.append(el("tr", { dataset: { group: mode.group, order: mode.order, mode: mode.id } },
        label(),
        el("td", { class: "ours", dataset: { hz: mode.frequencyHz } }, fixed(mode.frequencyHz, 3)),
        el("td", { class: "paper", dataset: { paperMode: mode.paperMode ?? "" } }, Number.isFinite(printed) ? fixed(printed, 3) : "—",
          Number.isFinite(printed) && mode.paperMode !== mode.id ? el("span", { class: "muted" }, ` (the paper's ${mode.paperMode})`) : null),
        el("td", { class: Math.abs(difference) <= 0.2 ? "good" : Math.abs(difference) > 2 ? "far" : "" }, percent(difference, 2)),
      ));
      if (d && d.naturalFrequencyHz > mode.frequencyHz) higher.push(mode.id);
      dampedBody.append(el("tr", { dataset: { dampedMode: mode.id } },
        label(),
        el("td", { class: "magnitude" }, d ? fixed(d.naturalFrequencyHz, 3) : "—"),
        el("td", { class: "damped" }, d ? fixed(d.dampedFrequencyHz, 3) : "—"),
        el("td", { class: "zeta-eigen" }, d ? fixed(d.dampingRatio, 3) : "—"),
        el("td", { class: "zeta-modal" }, Number.isFinite(mode.modalDampingRatio) ? fixed(mode.modalDampingRatio, 3) : "—"),
      ));
    }
    const car = ctx.car();
    const isPaperCar = car.presetId === car.presets[0]?.id && !car.modified;
    // The solver pairs each mode with its damped partner; a mode without one is overdamped.
    const unpaired = modes.filter((mode) => mode.damped === null).length;
    const overdamped = unpaired ? ` ${unpaired} mode${unpaired > 1 ? "s are" : " is"} overdamped with this damping (no oscillation).` : "";
    note.className = isPaperCar ? "note" : "note warning";
    note.textContent = isPaperCar
      ? `For the paper's car the computed frequencies agree with the printed ones within ${fixed(worst, 2)} %.${overdamped}`
      : `${changedCarNote(model, modes)}${overdamped}`;
    dampedSummary.textContent = higher.length
      ? `For mode${higher.length > 1 ? "s" : ""} ${higher.join(", ")} the damped |s|/2π is higher than the undamped frequency: damping that couples the modes can raise a mode's frequency as well as lower it.`
      : "Every damped |s|/2π here is at or below its undamped frequency.";
  }

  return { update, destroy: () => root.remove() };
}
