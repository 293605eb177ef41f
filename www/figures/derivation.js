// Figure: the derivation of the equations of motion, step by step (paper, section 2), from the
// solver's derivation(params): coordinates, attachment points, deflections, energies, Lagrange's
// equation giving eqs. (1)–(7), the matrix form (8), the two groups (9)–(19) and the eigenproblem
// (20). "Substitute numbers" swaps each equation for the same one with the current values.
// Where the paper prints an equation differently, its printed form is shown beside the derived
// one with the erratum. Equations are rendered lazily, when they come near the viewport.

import { setMath, setProse, copyButton, equationBlock } from "../lib/math.js";
import { el } from "../lib/dom.js";

export const id = "derivation";
export const title = "The derivation, step by step";
export const needs = ["derivation"];

let mountCount = 0;

const KIND_TEXT = { typesetting: "typesetting", substance: "error in substance" };

function badge(kind, equationLabel) {
  const text = KIND_TEXT[kind] ?? kind ?? "difference";
  return el("span", {
    class: `fig-badge fig-badge-${kind === "substance" ? "substance" : "typesetting"}`,
    title: kind === "substance" ? "The printed equation is wrong, not just misprinted" : "A misprint or OCR damage; the meaning is recoverable",
    text: equationLabel ? `${/^\(/.test(equationLabel) ? "eq. " : ""}${equationLabel}: ${text}` : text,
  });
}

function structureKey(derivation) {
  return (derivation?.steps ?? []).map((s) => `${s.id}:${(s.equations ?? []).map((e) => e.id).join(",")}`).join("|")
    + `#${(derivation?.errata ?? []).length}`;
}

/**
 * The equations' rendering, time-sliced so that update() stays within a frame: an update only
 * records the new LaTeX; equations on screen are rendered first and those near the viewport next
 * (6 ms per frame), the rest 2 ms per frame (so find-in-page sees them all in the end, also while
 * an animation keeps the page from ever being idle). `wanted(item)` is the LaTeX an item should show.
 */
function createRenderQueue(wanted, onApply) {
  const items = []; // { block, symbolic, numeric, near, onScreen }
  const byElement = new Map();
  let frameHandle = 0;
  const watch = (flag, rootMargin) => new IntersectionObserver((entries) => {
    for (const entry of entries) {
      const item = byElement.get(entry.target);
      if (item) item[flag] = entry.isIntersecting;
    }
    pump();
  }, { rootMargin });
  const onScreen = watch("onScreen", "0px");
  const nearViewport = watch("near", "800px 0px");
  const rank = (item) => (item.onScreen ? 0 : item.near ? 1 : 2);
  const stale = (item) => item.block.math.dataset.latex !== wanted(item);

  function pump() {
    if (!frameHandle) frameHandle = requestAnimationFrame(renderSlice);
  }
  function renderSlice() {
    frameHandle = 0;
    const start = performance.now();
    const waiting = items.filter(stale).sort((a, b) => rank(a) - rank(b));
    for (const item of waiting) {
      if (performance.now() - start > (rank(item) < 2 ? 6 : 2)) {
        pump();
        return;
      }
      onApply(item);
    }
  }
  return {
    items,
    pump,
    add(item) {
      items.push(item);
      byElement.set(item.block.element, item);
      nearViewport.observe(item.block.element);
      onScreen.observe(item.block.element);
    },
    clear() {
      for (const item of items) {
        nearViewport.unobserve(item.block.element);
        onScreen.unobserve(item.block.element);
      }
      byElement.clear();
      items.length = 0;
    },
    destroy() {
      if (frameHandle) cancelAnimationFrame(frameHandle);
      nearViewport.disconnect();
      onScreen.disconnect();
    },
  };
}

/** LaTeX typeset as display math. */
function displayMath(latex) {
  const math = el("div", { class: "fig-equation-math" });
  setMath(math, latex, { display: true });
  return math;
}

/** An erratum's printed and derived pieces inline, with its note. */
function erratumDetail(erratum) {
  const p = el("p", { class: "fig-erratum-note" });
  if (!(erratum.printed && erratum.derived)) {
    p.textContent = erratum.note ?? "";
    return p;
  }
  const printedMath = el("span");
  const derivedMath = el("span");
  setMath(printedMath, erratum.printed);
  setMath(derivedMath, erratum.derived);
  p.append("Printed ", printedMath, ", derived ", derivedMath, erratum.note ? `: ${erratum.note}` : ".");
  return p;
}

/**
 * The paper's printed form of an equation with its erratum badge; the errata list holds each
 * difference with its printed and derived pieces as LaTeX: those for this equation number are
 * shown, else the equation's own note.
 */
function printedColumn(equation, errata) {
  const printed = el("div", { class: "fig-eq-printed" });
  const head = el("div", { class: "fig-eq-caption" }, `As printed in the paper${equation.label ? `, eq. ${equation.label}` : ""} `);
  if (equation.erratum) head.append(badge(equation.erratum.kind));
  printed.append(head);
  if (equation.printed) {
    printed.append(el("div", { class: "fig-equation" }, displayMath(equation.printed),
      el("div", { class: "fig-equation-side" }, copyButton(() => equation.printed, { label: "Copy LaTeX" }))));
  }
  const listed = errata.filter((e) => equation.label && e.equation === equation.label);
  if (listed.length) for (const erratum of listed) printed.append(erratumDetail(erratum));
  else if (equation.erratum?.note) printed.append(el("p", { class: "fig-erratum-note", text: equation.erratum.note }));
  return printed;
}

/** The closing errata list: every difference between the printed equations and the derivation. */
function errataSection(errata, headingId) {
  const heading = el("h3", { id: headingId, text: "Errata: where the printed equations differ from the derivation" });
  const counts = errata.reduce((c, e) => ({ ...c, [e.kind]: (c[e.kind] ?? 0) + 1 }), {});
  const summary = el("p", { class: "fig-note", text: `${errata.length} difference${errata.length === 1 ? "" : "s"}: ${counts.substance ?? 0} in substance, ${counts.typesetting ?? 0} typesetting (OCR damage or misprints whose meaning is clear).` });
  const list = el("ul", { class: "fig-errata-list" });
  for (const erratum of errata) {
    const item = el("li", { class: `fig-erratum fig-erratum-${erratum.kind === "substance" ? "substance" : "typesetting"}` });
    item.append(el("div", { class: "fig-erratum-head" }, badge(erratum.kind, erratum.equation)), el("p", { text: erratum.note ?? "" }));
    const pair = el("div", { class: "fig-erratum-pair" });
    if (erratum.printed) pair.append(el("div", {}, el("div", { class: "fig-eq-caption", text: "printed" }), displayMath(erratum.printed)));
    if (erratum.derived) pair.append(el("div", {}, el("div", { class: "fig-eq-caption", text: "derived" }), displayMath(erratum.derived)));
    item.append(pair);
    list.append(item);
  }
  return [heading, summary, list];
}

/** A link in the list of steps that scrolls to its step and moves the focus there. */
function stepLink(stepId, title) {
  const link = el("a", { href: `#${stepId}`, text: title });
  link.addEventListener("click", (event) => {
    event.preventDefault();
    const target = document.getElementById(stepId);
    target?.scrollIntoView({ behavior: "smooth", block: "start" });
    target?.focus({ preventScroll: true });
  });
  return el("li", {}, link);
}

/** The figure's elements. */
function buildFigure(id) {
  const figure = el("figure", { class: "fig-figure fig-derivation", "aria-labelledby": `${id}-title` });
  const title = el("figcaption", { class: "fig-title", id: `${id}-title` },
    "Deriving the equations of motion, step by step (section 2, eqs. 1–20)");
  const numericButton = el("button", { type: "button", class: "fig-toggle", "aria-pressed": "false", text: "Substitute numbers" });
  const printedButton = el("button", { type: "button", class: "fig-toggle", "aria-pressed": "true", text: "Show the paper's printed forms" });
  const toolbar = el("div", { class: "fig-toolbar" }, numericButton, printedButton);
  const contents = el("nav", { class: "fig-contents", "aria-label": "Steps of the derivation" });
  const stepsHolder = el("div", { class: "fig-steps" });
  const errataHolder = el("section", { class: "fig-errata", "aria-labelledby": `${id}-errata` });
  const unavailable = el("p", { class: "fig-note fig-unavailable", text: "Loading the derivation…" });
  figure.append(title, toolbar, contents, stepsHolder, errataHolder, unavailable);
  return { figure, numericButton, printedButton, toolbar, contents, stepsHolder, errataHolder, unavailable };
}

/** Mounts the derivation figure into `container`. */
export function mount(container, ctx) {
  const id = `fig-derivation-${++mountCount}`;
  let numeric = Boolean(ctx.view.numbers);
  let showPrinted = true;
  let derivation = null;
  let key = "";
  const proseNodes = []; // { element, text }
  const dom = buildFigure(id);
  container.append(dom.figure);
  const wanted = (item) => (numeric && item.numeric ? item.numeric : item.symbolic);
  const queue = createRenderQueue(wanted, (item) => {
    item.block.set(wanted(item));
    item.block.element.classList.toggle("fig-is-numeric", numeric && Boolean(item.numeric));
  });

  function build() {
    queue.clear();
    proseNodes.length = 0;
    dom.stepsHolder.replaceChildren();
    dom.contents.replaceChildren();
    dom.errataHolder.replaceChildren();
    const list = el("ol");
    (derivation?.steps ?? []).forEach((step, k) => {
      const stepId = `${id}-step-${k + 1}`;
      list.append(stepLink(stepId, step.title));
      const section = el("section", { class: "fig-step", id: stepId, tabindex: "-1", "aria-labelledby": `${stepId}-h`, dataset: { step: step.id } },
        el("h3", { id: `${stepId}-h` }, el("span", { class: "fig-step-number", text: `Step ${k + 1}` }), " ", step.title));
      for (const paragraph of step.prose ?? []) {
        const p = el("p");
        setProse(p, paragraph);
        section.append(p);
        proseNodes.push({ element: p, text: paragraph });
      }
      for (const equation of step.equations ?? []) section.append(buildEquation(equation));
      dom.stepsHolder.append(section);
    });
    dom.contents.append(el("span", { class: "fig-note", text: "Steps: " }), list);
    const errata = derivation?.errata ?? [];
    if (errata.length) dom.errataHolder.append(...errataSection(errata, `${id}-errata`));
  }

  function buildEquation(equation) {
    const row = el("div", { class: "fig-eq-row" });
    const derived = el("div", { class: "fig-eq-derived" });
    // Rendered for real when it nears the viewport (see createRenderQueue); empty until then.
    const block = equationBlock("", { label: equation.label ?? "" });
    block.element.setAttribute("aria-label", `Equation ${equation.label || equation.id}`);
    derived.append(block.element);
    row.append(derived);
    queue.add({ block, symbolic: equation.latex, numeric: equation.numeric ?? "", near: false, onScreen: false, id: equation.id });
    if (equation.printed || equation.erratum) {
      row.classList.add("fig-has-printed");
      derived.prepend(el("div", { class: "fig-eq-caption", text: "Derived" }));
      row.append(printedColumn(equation, derivation?.errata ?? []));
    }
    return row;
  }

  // Numbers change with every parameter change; the structure only with the model.
  function refreshContent() {
    const prose = (derivation?.steps ?? []).flatMap((step) => step.prose ?? []);
    prose.forEach((paragraph, p) => {
      const node = proseNodes[p];
      if (!node || node.text === paragraph) return;
      setProse(node.element, paragraph);
      node.text = paragraph;
    });
    const equations = (derivation?.steps ?? []).flatMap((step) => step.equations ?? []);
    equations.forEach((equation, k) => {
      const item = queue.items[k];
      if (!item) return;
      item.symbolic = equation.latex;
      item.numeric = equation.numeric ?? "";
    });
  }

  function refresh(results) {
    const next = results.derivation;
    const available = Boolean(next?.steps);
    const error = results.errors.derivation;
    dom.unavailable.hidden = available && !error;
    dom.unavailable.textContent = error ? `The derivation could not be computed: ${error}` : "Loading the derivation…";
    dom.toolbar.hidden = !available;
    dom.contents.hidden = !available;
    derivation = available ? next : null;
    const nextKey = structureKey(derivation);
    if (nextKey !== key) {
      key = nextKey;
      build();
    }
    refreshContent();
    queue.pump();
  }

  const showNumeric = () => {
    dom.numericButton.setAttribute("aria-pressed", String(numeric));
    dom.figure.classList.toggle("fig-numeric", numeric);
  };
  dom.numericButton.addEventListener("click", () => {
    numeric = !numeric;
    showNumeric();
    // The scheduler skips the numbers while they are hidden: this brings them up to date.
    ctx.setView({ numbers: numeric });
    queue.pump();
  });
  dom.printedButton.addEventListener("click", () => {
    showPrinted = !showPrinted;
    dom.printedButton.setAttribute("aria-pressed", String(showPrinted));
    dom.figure.classList.toggle("fig-hide-printed", !showPrinted);
  });
  showNumeric();

  return {
    update: refresh,
    destroy() {
      queue.destroy();
      dom.figure.remove();
    },
  };
}
