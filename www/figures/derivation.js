// Figure: the derivation of the equations of motion, step by step (paper, section 2), from the
// solver's derivation(params): coordinates, attachment points, deflections, energies, Lagrange's
// equation giving eqs. (1)–(7), the matrix form (8), the two groups (9)–(19) and the eigenproblem
// (20). "Substitute numbers" swaps each equation for the same one with the current values.
// Where the paper prints an equation differently, its printed form is shown beside the derived
// one with the erratum. Equations are rendered lazily, when they come near the viewport.
// Each step is shown in two layers: its result (title, first sentence, result equations) and, on
// request, its working (the rest of the prose and the other equations); print shows both.

import { setMath, setProse, copyButton, equationBlock } from "../lib/math.js";
import { fitDisplayMath } from "../lib/fit-math.js";
import { el } from "../lib/dom.js";
import { carSketch } from "./car-sketch.js";

export const id = "derivation";
export const title = "The derivation, step by step";
export const needs = ["derivation"];
/**
 * This figure's result: the derivation's symbols change only with the car's structure; its numbers
 * are only worth recomputing while they are shown (view.numbers).
 */
export const computations = {
  derivation: Object.assign(({ text, params, view, previous }) => (previous && !view?.numbers ? previous : text.derivation(params)), { text: true, view: true, structural: true }),
};
export const resultNames = { derivation: "the derivation" };

let mountCount = 0;

/** Each kind of erratum: its badge's words, its class and what it means. */
const KINDS = {
  typesetting: { text: "typesetting", className: "typesetting", title: "A misprint or OCR damage; the meaning is recoverable" },
  substance: { text: "error in substance", className: "substance", title: "The printed equation is wrong, not just misprinted" },
  notReproduced: { text: "not reproduced", className: "unverified", title: "A claim this model does not reproduce but cannot refute: it rests on assumed damping or on a figure missing from the text" },
};
const kindOf = (kind) => KINDS[kind] ?? KINDS.typesetting;

function badge(kind, equationLabel) {
  const k = kindOf(kind);
  return el("span", {
    class: `fig-badge fig-badge-${k.className}`,
    title: k.title,
    text: equationLabel ? `${/^\(/.test(equationLabel) ? "eq. " : ""}${equationLabel}: ${k.text}` : k.text,
  });
}

function structureKey(derivation) {
  return (derivation?.steps ?? []).map((s) => `${s.id}:${(s.equations ?? []).map((e) => e.id).join(",")}:${layersOf(s).paragraphs.length}`).join("|")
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
    /** Renders every waiting equation now (before printing, when nothing may stay blank). */
    flush() {
      for (const item of items) if (stale(item)) onApply(item);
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

/** The closing errata list: every difference between the printed equations and the derivation, on request. */
function errataSection(errata, headingId, open) {
  const heading = el("h3", { id: headingId, text: "Errata: where the printed equations differ from the derivation" });
  const counts = errata.reduce((c, e) => ({ ...c, [e.kind]: (c[e.kind] ?? 0) + 1 }), {});
  const summary = el("p", { class: "fig-note", text: `${errata.length} difference${errata.length === 1 ? "" : "s"}: ${counts.substance ?? 0} in substance, ${counts.typesetting ?? 0} typesetting (OCR damage or misprints whose meaning is clear)${counts.notReproduced ? `, ${counts.notReproduced} not reproduced (claims about a figure the text lacks, resting on assumed damping)` : ""}.` });
  const list = el("ul", { class: "fig-errata-list" });
  for (const erratum of errata) {
    const item = el("li", { class: `fig-erratum fig-erratum-${kindOf(erratum.kind).className}` });
    item.append(el("div", { class: "fig-erratum-head" }, badge(erratum.kind, erratum.equation)), el("p", { text: erratum.note ?? "" }));
    const pair = el("div", { class: "fig-erratum-pair" });
    if (erratum.printed) pair.append(el("div", {}, el("div", { class: "fig-eq-caption", text: "printed" }), displayMath(erratum.printed)));
    if (erratum.derived) pair.append(el("div", {}, el("div", { class: "fig-eq-caption", text: "derived" }), displayMath(erratum.derived)));
    item.append(pair);
    list.append(item);
  }
  const details = el("details", { class: "fig-working fig-errata-working", open: handout() || open },
    el("summary", {}, `The ${errata.length} difference${errata.length === 1 ? "" : "s"}, each printed beside the derived form`), list);
  return [heading, summary, details];
}

/**
 * The equations that are a step's result, shown before its working: the paper's first numbered
 * equation in the step with the others of the same number (9a with 9b, 20a with 20b), or, in a
 * step the paper numbers none of, its first equation.
 */
function resultEquations(step) {
  const equations = step.equations ?? [];
  const number = (equation) => /^\((\d+)/.exec(equation.label ?? "")?.[1];
  const first = equations.find(number);
  return first ? equations.filter((equation) => number(equation) === number(first)) : equations.slice(0, 1);
}

/** `text` cut after its first sentence (a full stop outside inline math, then a capital): [first, rest]. */
function firstSentence(text) {
  let math = false;
  for (let i = 0; i < text.length; i += 1) {
    const c = text[i];
    if (c === "$") math = !math;
    else if (c === "\\" && (text[i + 1] === "(" || text[i + 1] === ")")) {
      math = text[i + 1] === "(";
      i += 1;
    } else if (!math && c === "." && /^\s+\p{Lu}/u.test(text.slice(i + 1, i + 4))) {
      return [text.slice(0, i + 1), text.slice(i + 1).trim()];
    }
  }
  return [text, ""];
}

/**
 * A step in its two layers: the summary (the first sentence of its prose) and result equations
 * always shown; the rest of its prose and its other equations, the working, on request. The
 * order of the pieces here is the order of their nodes (build and refreshContent rely on it).
 */
function layersOf(step) {
  const [summary, rest] = firstSentence(step.prose?.[0] ?? "");
  const results = resultEquations(step);
  return {
    summary,
    paragraphs: [rest, ...(step.prose ?? []).slice(1)].filter(Boolean),
    results,
    working: (step.equations ?? []).filter((equation) => !results.includes(equation)),
  };
}

/** What a step's working holds, in words: "2 paragraphs and 13 equations". */
function workingContents({ paragraphs, working }) {
  const count = (n, word) => (n ? `${n} ${word}${n === 1 ? "" : "s"}` : "");
  return [count(paragraphs.length, "paragraph"), count(working.length, "equation")].filter(Boolean).join(" and ");
}

/**
 * The whole of a step as LaTeX, whatever is open: its title and prose as comments, then every
 * equation (as shown: with numbers when they are substituted) with the paper's number as its tag.
 */
function stepLatex(step, k, numeric) {
  const lines = [`% Step ${k + 1}: ${step.title}`, ...(step.prose ?? []).map((paragraph) => `% ${paragraph}`)];
  for (const equation of step.equations ?? []) {
    const latex = numeric && equation.numeric ? equation.numeric : equation.latex;
    const tag = equation.label ? ` \\tag{${equation.label.replace(/^\(|\)$/g, "")}}` : "";
    lines.push(`\\[ ${latex}${tag} \\]`);
  }
  return lines.join("\n\n");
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
    "Lagrange's equations, step by step: from the car's energies to its equations of motion (section 2, eqs. 1–20)");
  const numericButton = el("button", { type: "button", class: "fig-toggle", "aria-pressed": "false", text: "Substitute numbers" });
  const printedButton = el("button", { type: "button", class: "fig-toggle", "aria-pressed": "true", text: "Show the paper's printed forms" });
  const openAllButton = el("button", { type: "button", class: "fig-open-all", text: "Open all steps" });
  const closeAllButton = el("button", { type: "button", class: "fig-close-all", text: "Close all steps" });
  const layerButtons = el("div", { class: "fig-layer-buttons", role: "group", "aria-label": "The working of every step" }, openAllButton, closeAllButton);
  const toolbar = el("div", { class: "fig-toolbar" }, numericButton, printedButton, layerButtons);
  const contents = el("nav", { class: "fig-contents", "aria-label": "Steps of the derivation" });
  const stepsHolder = el("div", { class: "fig-steps" });
  const errataHolder = el("section", { class: "fig-errata", "aria-labelledby": `${id}-errata` });
  const unavailable = el("p", { class: "fig-note fig-unavailable", text: "Loading the derivation…" });
  const sketchHolder = el("div", { class: "fig-sketch-holder" });
  // The Copy LaTeX buttons are one stop per step for Tab; the arrow keys move between a step's.
  const keysHint = el("p", { class: "fig-note", id: `${id}-copy-keys`, text: "Each step's Copy LaTeX buttons are one stop for the Tab key: the up and down arrow keys move between them." });
  figure.append(title, sketchHolder, toolbar, keysHint, contents, stepsHolder, errataHolder, unavailable);
  return { figure, numericButton, printedButton, openAllButton, closeAllButton, toolbar, contents, stepsHolder, errataHolder, unavailable, sketchHolder, keysHint };
}

/** One equation's row: the derived equation, typeset when it nears the viewport, and the paper's printed form beside it. */
function buildEquation(equation, { queue, wanted, errata }) {
  const row = el("div", { class: "fig-eq-row" });
  const derived = el("div", { class: "fig-eq-derived" });
  // Rendered for real when it nears the viewport (see createRenderQueue); empty until then.
  const block = equationBlock("", { label: equation.label ?? "" });
  block.element.setAttribute("aria-label", `Equation ${equation.label || equation.id}`);
  derived.append(block.element);
  row.append(derived);
  const item = { block, symbolic: equation.latex, numeric: equation.numeric ?? "", near: false, onScreen: false, id: equation.id, label: equation.label || "" };
  // Its Copy LaTeX copies what the equation shows, also before it has been typeset (in a closed step).
  block.element.querySelector(".fig-copy").replaceWith(copyButton(() => wanted(item), { label: "Copy LaTeX" }));
  queue.add(item);
  if (equation.printed || equation.erratum) {
    row.classList.add("fig-has-printed");
    derived.prepend(el("div", { class: "fig-eq-caption", text: "Derived" }));
    row.append(printedColumn(equation, errata));
  }
  return row;
}

/** One step's section: its title and Copy button, its result, and its working folded under it. */
function stepSection(step, k, { stepId, numeric, derivation, prose, equationRow, open }) {
  const layers = layersOf(step);
  const copyStep = copyButton(() => stepLatex(derivation.steps[k], k, numeric()), { label: "Copy the step's LaTeX", what: "step's LaTeX" });
  copyStep.classList.add("fig-copy-step");
  const section = el("section", { class: "fig-step", id: stepId, tabindex: "-1", "aria-labelledby": `${stepId}-h`, dataset: { step: step.id } },
    el("div", { class: "fig-step-head" },
      el("h3", { id: `${stepId}-h` }, el("span", { class: "fig-step-number", text: `Step ${k + 1}` }), " ", step.title),
      copyStep));
  if (layers.summary) section.append(prose(layers.summary, "fig-step-summary"));
  if (layers.results.length) section.append(el("div", { class: "fig-step-result" }, layers.results.map(equationRow)));
  if (layers.paragraphs.length || layers.working.length) {
    // The working stays closed until asked for, except in the printed handout, which shows it all.
    const working = el("details", { class: "fig-working fig-step-working", open },
      el("summary", {}, "The working", el("span", { class: "fig-sr-only", text: ` of step ${k + 1}` }), `: ${workingContents(layers)}`));
    for (const paragraph of layers.paragraphs) working.append(prose(paragraph));
    for (const equation of layers.working) working.append(equationRow(equation));
    section.append(working);
  }
  return section;
}

/** The workings' behaviour: Open all and Close all, typesetting one as it opens, and opening a step's when the step is jumped to. */
function watchWorkings(dom, queue) {
  const workings = () => [...dom.figure.querySelectorAll(".fig-step-working")];
  dom.openAllButton.addEventListener("click", () => { for (const working of workings()) working.open = true; });
  dom.closeAllButton.addEventListener("click", () => { for (const working of workings()) working.open = false; });
  // An opened working (by its summary, Open all, a jump to its step or find-in-page) is typeset
  // first: the render queue sees it come into view. Its equations were fitted to the width while
  // closed (a closed <details> still lays out on request); a browser that gave them no width then
  // fits them now. A closed one gives its Tab stop back to its step.
  dom.figure.addEventListener("toggle", (event) => {
    const working = event.target;
    if (!working.matches?.(".fig-working")) return;
    if (working.open) {
      for (const math of working.querySelectorAll(".fig-equation-math[data-latex]:not([data-fitted])")) {
        const label = math.closest(".fig-eq-printed, .fig-erratum-pair") ? "Printed equation" : math.closest(".fig-equation")?.getAttribute("aria-label");
        fitDisplayMath(math, math.dataset.latex, { label: label ?? "Equation" });
      }
      queue.pump();
    } else {
      keepTabStopVisible(working.closest(".fig-step"));
    }
  }, true);
  // A jump to a step (its link in the list of steps, an exercise's hint) moves the focus to the
  // step, which opens its working; a click inside the step, which focuses it too, does not.
  let pointerFocus = false;
  dom.stepsHolder.addEventListener("pointerdown", () => {
    pointerFocus = true;
    setTimeout(() => { pointerFocus = false; });
  });
  dom.stepsHolder.addEventListener("focusin", (event) => {
    if (pointerFocus || !event.target.matches?.(".fig-step")) return;
    const working = event.target.querySelector(":scope > .fig-step-working");
    if (working) working.open = true;
  });
}

/** Printing shows every working typeset; returns the function that stops listening. */
function preparePrint(dom, queue) {
  // Printing shows every working (figures.css) with every equation typeset. Where the browser
  // cannot show a closed <details>' content by CSS, the closed ones are opened for the print.
  const reopened = [];
  const printMedia = matchMedia("print");
  const typesetForPrint = (event) => { if (event.matches) queue.flush(); };
  const beforePrint = () => {
    queue.flush();
    for (const working of dom.figure.querySelectorAll(".fig-working")) {
      if (working.open || CSS.supports("selector(::details-content)")) continue;
      working.open = true;
      reopened.push(working);
    }
  };
  const afterPrint = () => { for (const working of reopened.splice(0)) working.open = false; };
  printMedia.addEventListener("change", typesetForPrint);
  window.addEventListener("beforeprint", beforePrint);
  window.addEventListener("afterprint", afterPrint);
  return () => {
    printMedia.removeEventListener("change", typesetForPrint);
    window.removeEventListener("beforeprint", beforePrint);
    window.removeEventListener("afterprint", afterPrint);
  };
}

/** A new width fits every typeset equation again, once the resize settles; refitSoon() does so on request. */
function watchWidth(dom, queue, fit) {
  let lastWidth = 0;
  let refitTimer = 0;
  const resize = new ResizeObserver(() => {
    const width = dom.stepsHolder.clientWidth;
    if (Math.abs(width - lastWidth) < 2) return;
    lastWidth = width;
    refitSoon();
  });
  function refitSoon() {
    clearTimeout(refitTimer);
    refitTimer = setTimeout(() => {
      for (const item of queue.items) if (item.block.math.dataset.latex) fit(item);
      for (const math of dom.figure.querySelectorAll(".fig-eq-printed .fig-equation-math, .fig-erratum-pair .fig-equation-math")) {
        if (math.dataset.latex) fitDisplayMath(math, math.dataset.latex, { label: "Printed equation" });
      }
    }, 120);
  }
  resize.observe(dom.stepsHolder);
  return {
    refitSoon,
    destroy() {
      resize.disconnect();
      clearTimeout(refitTimer);
    },
  };
}

/** The numbers in place: they change with every parameter change, the structure only with the model. */
function refreshContent(derivation, proseNodes, queue) {
  const layers = (derivation?.steps ?? []).map(layersOf);
  const prose = layers.flatMap((step) => [step.summary, ...step.paragraphs].filter(Boolean));
  prose.forEach((paragraph, p) => {
    const node = proseNodes[p];
    if (!node || node.text === paragraph) return;
    setProse(node.element, paragraph);
    node.text = paragraph;
  });
  const equations = layers.flatMap((step) => [...step.results, ...step.working]);
  equations.forEach((equation, k) => {
    const item = queue.items[k];
    if (!item) return;
    item.symbolic = equation.latex;
    item.numeric = equation.numeric ?? "";
  });
}

/** The labelled sketch of the car, drawn from the model and this car's L1, L2 and B. */
function drawSketch(dom, ctx) {
  const params = ctx.params?.();
  if (!params) return;
  const key = ["L1", "L2", "B"].map((name) => params[name]).join(",");
  if (dom.sketchHolder.dataset.key === key) return;
  dom.sketchHolder.dataset.key = key;
  dom.sketchHolder.replaceChildren(carSketch(ctx.model, params));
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
  const fit = (item) => fitDisplayMath(item.block.math, wanted(item), { label: `Equation ${item.label || ""}`.trim() });
  const queue = createRenderQueue(wanted, (item) => {
    item.block.set(wanted(item));
    fit(item);
    item.block.element.classList.toggle("fig-is-numeric", numeric && Boolean(item.numeric));
  });
  const refit = watchWidth(dom, queue, fit);

  function build() {
    // A new structure (an extension switched on) keeps open the workings that were open.
    const wasOpen = new Set([...dom.figure.querySelectorAll(".fig-working[open]")].map((working) => working.closest("[data-step]")?.dataset.step ?? "errata"));
    queue.clear();
    proseNodes.length = 0;
    dom.stepsHolder.replaceChildren();
    dom.contents.replaceChildren();
    dom.errataHolder.replaceChildren();
    const list = el("ol");
    const prose = (text, className) => {
      const p = el("p", { class: className });
      setProse(p, text);
      proseNodes.push({ element: p, text });
      return p;
    };
    const equationRow = (equation) => buildEquation(equation, { queue, wanted, errata: derivation?.errata ?? [] });
    const isNumeric = () => numeric;
    (derivation?.steps ?? []).forEach((step, k) => {
      const stepId = `${id}-step-${k + 1}`;
      list.append(stepLink(stepId, step.title));
      dom.stepsHolder.append(stepSection(step, k, { stepId, numeric: isNumeric, derivation, prose, equationRow, open: handout() || wasOpen.has(step.id) }));
    });
    dom.contents.append(el("span", { class: "fig-note", text: "Steps: " }), list);
    rovingCopyButtons(dom.stepsHolder, dom.keysHint.id);
    const errata = derivation?.errata ?? [];
    if (errata.length) dom.errataHolder.append(...errataSection(errata, `${id}-errata`, wasOpen.has("errata")));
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
      refit.refitSoon();
    }
    refreshContent(derivation, proseNodes, queue);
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

  dom.stepsHolder.addEventListener("keydown", (event) => moveBetweenCopyButtons(event));

  watchWorkings(dom, queue);
  const printing = preparePrint(dom, queue);

  return {
    update(results) {
      refresh(results);
      drawSketch(dom, ctx);
    },
    destroy() {
      queue.destroy();
      refit.destroy();
      printing();
      dom.figure.remove();
    },
  };
}

/** The page's printed handout (?panel=…&print) shows every step's working. */
const handout = () => document.body.classList.contains("handout");

/** Whether a button can be seen (not in a closed step's working). */
const shown = (button) => (button.checkVisibility ? button.checkVisibility() : button.offsetParent !== null);

/** A step whose Tab stop was in a working just closed takes it back on its first Copy button. */
function keepTabStopVisible(step) {
  const buttons = [...(step?.querySelectorAll(".fig-copy") ?? [])];
  if (!buttons.length || buttons.some((button) => button.tabIndex === 0 && shown(button))) return;
  buttons.forEach((button, k) => { button.tabIndex = k === 0 ? 0 : -1; });
}

/** In each step only the first Copy LaTeX button is in the Tab order (see moveBetweenCopyButtons). */
function rovingCopyButtons(holder, hintId) {
  for (const step of holder.querySelectorAll(".fig-step")) {
    step.querySelectorAll(".fig-copy").forEach((button, k) => {
      button.tabIndex = k === 0 ? 0 : -1;
      button.setAttribute("aria-describedby", hintId);
    });
  }
}

/** Up and down arrows (and Home, End) move the focus, and the Tab stop, among a step's Copy buttons. */
function moveBetweenCopyButtons(event) {
  const button = event.target.closest?.(".fig-copy");
  if (!button || !["ArrowDown", "ArrowUp", "Home", "End"].includes(event.key)) return;
  const step = button.closest(".fig-step");
  const buttons = [...(step ?? document).querySelectorAll(".fig-copy")].filter(shown);
  const k = buttons.indexOf(button);
  const next = event.key === "Home" ? 0 : event.key === "End" ? buttons.length - 1 : k + (event.key === "ArrowDown" ? 1 : -1);
  if (next < 0 || next >= buttons.length || next === k) return;
  event.preventDefault();
  button.tabIndex = -1;
  buttons[next].tabIndex = 0;
  buttons[next].focus();
}
