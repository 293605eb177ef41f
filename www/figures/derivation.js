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

/** Mounts the derivation figure into `container`. */
export function mount(container, ctx) {
  const id = `fig-derivation-${++mountCount}`;
  let numeric = Boolean(ctx.view.numbers);
  let showPrinted = true;
  let derivation = null;
  let key = "";
  const equations = []; // { block, symbolic, numeric, near, onScreen }
  const proseNodes = []; // { element, text }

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
  container.append(figure);

  // Rendering is time-sliced so that update() stays within a frame: an update only records the
  // new LaTeX; equations on screen are rendered first (about 6 ms per frame), those near the
  // viewport next, and the rest when the browser is idle (so find-in-page sees them all).
  const byElement = new Map();
  const watch = (flag, rootMargin) => new IntersectionObserver((entries) => {
    for (const entry of entries) {
      const item = byElement.get(entry.target);
      if (!item) continue;
      item[flag] = entry.isIntersecting;
    }
    pump();
  }, { rootMargin });
  const onScreen = watch("onScreen", "0px");
  const nearViewport = watch("near", "800px 0px");

  const rank = (item) => (item.onScreen ? 0 : item.near ? 1 : 2);
  const stale = (item) => item.block.math.dataset.latex !== wanted(item);

  let frameHandle = 0;
  function pump() {
    if (!frameHandle) frameHandle = requestAnimationFrame(renderSlice);
  }
  function renderSlice() {
    frameHandle = 0;
    const start = performance.now();
    const waiting = equations.filter((item) => rank(item) < 2 && stale(item)).sort((a, b) => rank(a) - rank(b));
    for (const item of waiting) {
      if (performance.now() - start > 6) {
        pump();
        break;
      }
      apply(item);
    }
    scheduleIdle();
  }

  let idleHandle = 0;
  const idle = window.requestIdleCallback ?? ((callback) => setTimeout(() => callback({ timeRemaining: () => 8 }), 50));
  const cancelIdle = window.cancelIdleCallback ?? clearTimeout;
  function scheduleIdle() {
    if (idleHandle) return;
    idleHandle = idle((deadline) => {
      idleHandle = 0;
      for (const item of equations) {
        if (!stale(item)) continue;
        if (deadline.timeRemaining() < 3) {
          scheduleIdle();
          break;
        }
        apply(item);
      }
    });
  }

  function wanted(item) {
    return numeric && item.numeric ? item.numeric : item.symbolic;
  }

  function apply(item) {
    item.block.set(wanted(item));
    item.block.element.classList.toggle("fig-is-numeric", numeric && Boolean(item.numeric));
  }


  function build() {
    for (const item of equations) {
      nearViewport.unobserve(item.block.element);
      onScreen.unobserve(item.block.element);
    }
    byElement.clear();
    equations.length = 0;
    proseNodes.length = 0;
    stepsHolder.replaceChildren();
    contents.replaceChildren();
    errataHolder.replaceChildren();
    const steps = derivation?.steps ?? [];
    const list = el("ol");
    steps.forEach((step, k) => {
      const stepId = `${id}-step-${k + 1}`;
      const link = el("a", { href: `#${stepId}`, text: step.title });
      link.addEventListener("click", (event) => {
        event.preventDefault();
        const target = document.getElementById(stepId);
        target?.scrollIntoView({ behavior: "smooth", block: "start" });
        target?.focus({ preventScroll: true });
      });
      list.append(el("li", {}, link));
      const section = el("section", { class: "fig-step", id: stepId, tabindex: "-1", "aria-labelledby": `${stepId}-h` },
        el("h3", { id: `${stepId}-h` }, el("span", { class: "fig-step-number", text: `Step ${k + 1}` }), " ", step.title));
      for (const paragraph of step.prose ?? []) {
        const p = el("p");
        setProse(p, paragraph);
        section.append(p);
        proseNodes.push({ element: p, text: paragraph });
      }
      for (const equation of step.equations ?? []) section.append(buildEquation(equation));
      stepsHolder.append(section);
    });
    contents.append(el("span", { class: "fig-note", text: "Steps: " }), list);
    buildErrata();
  }

  function buildEquation(equation) {
    const row = el("div", { class: "fig-eq-row" });
    const derived = el("div", { class: "fig-eq-derived" });
    // Rendered for real when it nears the viewport (see nearViewport); empty until then.
    const block = equationBlock("", { label: equation.label ?? "" });
    block.element.setAttribute("aria-label", `Equation ${equation.label || equation.id}`);
    derived.append(block.element);
    row.append(derived);
    const item = { block, symbolic: equation.latex, numeric: equation.numeric ?? "", near: false, onScreen: false, id: equation.id };
    equations.push(item);
    byElement.set(block.element, item);
    nearViewport.observe(block.element);
    onScreen.observe(block.element);
    if (equation.printed || equation.erratum) {
      row.classList.add("fig-has-printed");
      derived.prepend(el("div", { class: "fig-eq-caption", text: "Derived" }));
      const printed = el("div", { class: "fig-eq-printed" });
      const head = el("div", { class: "fig-eq-caption" }, `As printed in the paper${equation.label ? `, eq. ${equation.label}` : ""} `);
      if (equation.erratum) head.append(badge(equation.erratum.kind));
      printed.append(head);
      if (equation.printed) {
        const math = el("div", { class: "fig-equation-math" });
        setMath(math, equation.printed, { display: true });
        printed.append(el("div", { class: "fig-equation" }, math,
          el("div", { class: "fig-equation-side" }, copyButton(() => equation.printed, { label: "Copy LaTeX" }))));
      }
      // The errata list holds each difference with its printed and derived pieces as LaTeX;
      // show those for this equation number, else the equation's own note.
      const listed = (derivation?.errata ?? []).filter((e) => equation.label && e.equation === equation.label);
      if (listed.length) {
        for (const erratum of listed) printed.append(erratumDetail(erratum));
      } else if (equation.erratum?.note) {
        printed.append(el("p", { class: "fig-erratum-note", text: equation.erratum.note }));
      }
      row.append(printed);
    }
    return row;
  }

  function erratumDetail(erratum) {
    const p = el("p", { class: "fig-erratum-note" });
    if (erratum.printed && erratum.derived) {
      const printedMath = el("span");
      const derivedMath = el("span");
      setMath(printedMath, erratum.printed);
      setMath(derivedMath, erratum.derived);
      p.append("Printed ", printedMath, ", derived ", derivedMath, erratum.note ? `: ${erratum.note}` : ".");
    } else {
      p.textContent = erratum.note ?? "";
    }
    return p;
  }

  function buildErrata() {
    const errata = derivation?.errata ?? [];
    if (!errata.length) return;
    const heading = el("h3", { id: `${id}-errata`, text: "Errata: where the printed equations differ from the derivation" });
    const counts = errata.reduce((c, e) => ({ ...c, [e.kind]: (c[e.kind] ?? 0) + 1 }), {});
    const summary = el("p", { class: "fig-note", text: `${errata.length} difference${errata.length === 1 ? "" : "s"}: ${counts.substance ?? 0} in substance, ${counts.typesetting ?? 0} typesetting (OCR damage or misprints whose meaning is clear).` });
    const list = el("ul", { class: "fig-errata-list" });
    for (const erratum of errata) {
      const item = el("li", { class: `fig-erratum fig-erratum-${erratum.kind === "substance" ? "substance" : "typesetting"}` });
      item.append(el("div", { class: "fig-erratum-head" }, badge(erratum.kind, erratum.equation)), el("p", { text: erratum.note ?? "" }));
      const pair = el("div", { class: "fig-erratum-pair" });
      if (erratum.printed) {
        const m = el("div", { class: "fig-equation-math" });
        setMath(m, erratum.printed, { display: true });
        pair.append(el("div", {}, el("div", { class: "fig-eq-caption", text: "printed" }), m));
      }
      if (erratum.derived) {
        const m = el("div", { class: "fig-equation-math" });
        setMath(m, erratum.derived, { display: true });
        pair.append(el("div", {}, el("div", { class: "fig-eq-caption", text: "derived" }), m));
      }
      item.append(pair);
      list.append(item);
    }
    errataHolder.append(heading, summary, list);
  }

  // Numbers change with every parameter change; the structure only with the model.
  function refreshContent() {
    const steps = derivation?.steps ?? [];
    let k = 0;
    let p = 0;
    for (const step of steps) {
      for (const paragraph of step.prose ?? []) {
        const node = proseNodes[p++];
        if (node && node.text !== paragraph) {
          setProse(node.element, paragraph);
          node.text = paragraph;
        }
      }
      for (const equation of step.equations ?? []) {
        const item = equations[k++];
        if (!item) continue;
        item.symbolic = equation.latex;
        item.numeric = equation.numeric ?? "";
      }
    }
  }

  function refresh(results) {
    const next = results.derivation;
    const available = Boolean(next?.steps);
    const error = results.errors.derivation;
    unavailable.hidden = available && !error;
    unavailable.textContent = error ? `The derivation could not be computed: ${error}` : "Loading the derivation…";
    toolbar.hidden = !available;
    contents.hidden = !available;
    derivation = available ? next : null;
    const nextKey = structureKey(derivation);
    if (nextKey !== key) {
      key = nextKey;
      build();
    }
    refreshContent();
    pump();
  }

  numericButton.addEventListener("click", () => {
    numeric = !numeric;
    numericButton.setAttribute("aria-pressed", String(numeric));
    figure.classList.toggle("fig-numeric", numeric);
    // The scheduler skips the numbers while they are hidden: this brings them up to date.
    ctx.setView({ numbers: numeric });
    pump();
  });
  printedButton.addEventListener("click", () => {
    showPrinted = !showPrinted;
    printedButton.setAttribute("aria-pressed", String(showPrinted));
    figure.classList.toggle("fig-hide-printed", !showPrinted);
  });

  numericButton.setAttribute("aria-pressed", String(numeric));
  figure.classList.toggle("fig-numeric", numeric);

  return {
    update(results) {
      refresh(results);
    },
    destroy() {
      if (idleHandle) cancelIdle(idleHandle);
      if (frameHandle) cancelAnimationFrame(frameHandle);
      nearViewport.disconnect();
      onScreen.disconnect();
      figure.remove();
    },
  };
}
