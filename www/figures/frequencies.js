// The natural-frequency table: the seven undamped natural frequencies (eq. 20), by group, beside the
// paper's printed values with the difference in per cent, and the damped frequency and damping ratio
// of the matching damped mode (state-matrix eigenvalues).
import { el, clear } from "../lib/dom.js";
import { fixed, percent } from "../lib/format.js";

export const id = "frequencies";
export const title = "Natural frequencies";
export const needs = ["modes"];

/** "Group 1 · bounce and pitch (x₁, x₂, x₃, λ)", from the model. */
function groupTitle(model, number) {
  const group = model.group(number);
  return group ? `Group ${number} · ${group.name} (${group.dofs.map((name) => model.dof(name).plain).join(", ")})` : `Group ${number}`;
}

/** Mount the table. */
export function mount(container, ctx) {
  const { model } = ctx;
  const root = el("div", { class: "frequencies" });
  const table = el("table", { class: "data", "aria-describedby": "frequencies-caption" });
  const head = el("thead", {}, el("tr", {},
    el("th", { scope: "col" }, "Mode"),
    el("th", { scope: "col" }, "This page, undamped ", el("var", {}, "f"), el("sub", {}, "n"), " (Hz)"),
    el("th", { scope: "col" }, "Paper, printed (Hz)"),
    el("th", { scope: "col" }, "Difference"),
    el("th", { scope: "col", title: "Imaginary part of the state-matrix eigenvalue over 2π" }, "Damped ", el("var", {}, "f"), el("sub", {}, "d"), " (Hz)"),
    el("th", { scope: "col", title: "ζ = −Re(s)/|s|" }, "Damping ratio ", el("var", {}, "ζ")),
  ));
  const body = el("tbody");
  table.append(head, body);
  const note = el("p", { class: "note" });
  const caption = el("p", { class: "caption", id: "frequencies-caption" },
    "Undamped frequencies solve det(K − ω²M) = 0 for each group (eq. 20); the paper found them by matrix iteration with sweeping. ",
    "Damped values come from the eigenvalues s of the first-order system with the assumed damping; ",
    "because the damping is not proportional to M or K, each damped mode is complex and its frequency shifts a little.");
  root.append(el("div", { class: "table-wrap" }, table), note, caption);
  container.append(root);

  function update(results) {
    const { modes } = results;
    if (!modes) return;
    const rows = [...modes].sort((a, b) => a.group - b.group || a.order - b.order);
    clear(body);
    let lastGroup = null;
    let worst = 0;
    for (const mode of rows) {
      if (mode.group !== lastGroup) {
        lastGroup = mode.group;
        body.append(el("tr", { class: `group-row g${mode.group}` }, el("th", { colspan: 6, scope: "rowgroup" }, groupTitle(model, mode.group))));
      }
      const printed = mode.paperFrequencyHz;
      const difference = Number.isFinite(printed) ? ((mode.frequencyHz - printed) / printed) * 100 : NaN;
      if (Number.isFinite(difference)) worst = Math.max(worst, Math.abs(difference));
      const d = mode.damped;
      body.append(el("tr", { dataset: { group: mode.group, order: mode.order, mode: mode.id } },
        el("td", { class: "mode-label" }, el("span", { class: `group-chip g${mode.group}` }, mode.id), ` ${mode.name}`),
        el("td", { class: "ours", dataset: { hz: mode.frequencyHz } }, fixed(mode.frequencyHz, 3)),
        el("td", { class: "paper" }, Number.isFinite(printed) ? fixed(printed, 3) : "—"),
        el("td", { class: Math.abs(difference) <= 0.2 ? "good" : Math.abs(difference) > 2 ? "far" : "" }, percent(difference, 2)),
        el("td", {}, d ? fixed(d.dampedFrequencyHz, 3) : "—"),
        el("td", {}, d ? fixed(d.dampingRatio, 3) : "—"),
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
      : `The printed values belong to the paper's car; this car differs, so the difference column shows how far the change has moved each frequency.${overdamped}`;
  }

  return { update, destroy: () => root.remove() };
}
