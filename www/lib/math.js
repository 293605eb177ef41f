// Math rendering for the figures: KaTeX from www/vendor, cached by LaTeX string, with the LaTeX
// source kept in the DOM (output "htmlAndMathml" leaves <annotation encoding="application/x-tex">)
// and a copy-LaTeX button per equation. KaTeX builds DOM nodes itself (katex.render), so no
// innerHTML is used anywhere here; a cached render is reused with cloneNode.

import katex from "../vendor/katex/katex.mjs";
import { enableStylesheet } from "./dom.js";

// KaTeX's stylesheet (21 KiB) and that of the figures that typeset math (the derivation, the
// matrices, the modes, the matrix iteration; 15 KiB) are not part of the first view: index.html
// carries them disabled, and the first such figure switches them on.
enableStylesheet("katex");
enableStylesheet("figures");

const KATEX_OPTIONS = { output: "htmlAndMathml", throwOnError: false, trust: false, strict: "ignore" };
const CACHE_LIMIT = 1500;
const renderCache = new Map(); // key "d|latex" or "i|latex" → rendered element (never attached)

/** A rendered copy of `latex` (a fresh node, safe to attach), cached by LaTeX string and mode. */
export function renderMath(latex, { display = false } = {}) {
  const key = (display ? "d|" : "i|") + latex;
  let cached = renderCache.get(key);
  if (cached) {
    renderCache.delete(key); // least recently used goes first when the cache is full
  } else {
    cached = document.createElement("span");
    cached.className = display ? "fig-math fig-math-display" : "fig-math";
    katex.render(latex, cached, { ...KATEX_OPTIONS, displayMode: display });
    if (renderCache.size >= CACHE_LIMIT) renderCache.delete(renderCache.keys().next().value);
  }
  renderCache.set(key, cached);
  return cached.cloneNode(true);
}

/** Replaces the content of `element` with `latex` rendered, unless it already shows that LaTeX. */
export function setMath(element, latex, { display = false } = {}) {
  if (element.dataset.latex === latex && element.dataset.display === String(display)) return false;
  element.replaceChildren(renderMath(latex, { display }));
  element.dataset.latex = latex;
  element.dataset.display = String(display);
  return true;
}

/** Renders text with inline math between \( \) or $ $ into `element`, as text nodes and KaTeX. */
export function setProse(element, text) {
  const parts = String(text).split(/(\\\(.+?\\\)|\$[^$]+\$)/s);
  const nodes = parts.filter((part) => part !== "").map((part) => {
    if (part.startsWith("\\(")) return renderMath(part.slice(2, -2));
    if (part.startsWith("$") && part.endsWith("$") && part.length > 2) return renderMath(part.slice(1, -1));
    return document.createTextNode(part);
  });
  element.replaceChildren(...nodes);
}

let statusRegion = null;

/** Announces a short message to screen readers through one shared polite live region. */
export function announce(message) {
  if (!statusRegion || !statusRegion.isConnected) {
    statusRegion = document.createElement("div");
    statusRegion.className = "fig-sr-only";
    statusRegion.setAttribute("role", "status");
    statusRegion.setAttribute("aria-live", "polite");
    document.body.append(statusRegion);
  }
  statusRegion.textContent = "";
  // A separate task makes screen readers read the same message twice in a row.
  setTimeout(() => { statusRegion.textContent = message; }, 30);
}

/** Copies text to the clipboard: the async Clipboard API, else a hidden textarea and execCommand. */
export async function copyText(text) {
  try {
    if (navigator.clipboard && window.isSecureContext) {
      await navigator.clipboard.writeText(text);
      return true;
    }
  } catch {
    // permission refused or unavailable: fall through to the textarea
  }
  const area = document.createElement("textarea");
  area.value = text;
  area.setAttribute("readonly", "");
  area.style.position = "fixed";
  area.style.opacity = "0";
  area.style.left = "-9999px";
  document.body.append(area);
  area.select();
  let ok = false;
  try {
    ok = document.execCommand("copy");
  } catch {
    ok = false;
  }
  area.remove();
  return ok;
}

/** A small button that copies `getText()` (called at click time) and says so. */
export function copyButton(getText, { label = "Copy LaTeX", what = "LaTeX" } = {}) {
  const button = document.createElement("button");
  button.type = "button";
  button.className = "fig-copy";
  button.textContent = label;
  button.title = `Copy the ${what} source to the clipboard`;
  let timer = 0;
  button.addEventListener("click", async () => {
    const ok = await copyText(getText());
    button.textContent = ok ? "Copied" : "Copy failed";
    announce(ok ? `${what} copied to the clipboard` : `Could not copy the ${what}`);
    clearTimeout(timer);
    timer = setTimeout(() => { button.textContent = label; }, 1500);
  });
  return button;
}

/**
 * An equation block: rendered display math and a copy-LaTeX button that copies what is shown.
 * Returns { element, math, set(latex) }; set() re-renders only when the LaTeX changed.
 */
export function equationBlock(latex, { label = "", copyLabel = "Copy LaTeX", className = "" } = {}) {
  const element = document.createElement("div");
  element.className = `fig-equation ${className}`.trim();
  const math = document.createElement("div");
  math.className = "fig-equation-math";
  const side = document.createElement("div");
  side.className = "fig-equation-side";
  if (label) {
    const number = document.createElement("span");
    number.className = "fig-equation-label";
    number.textContent = label;
    side.append(number);
  }
  let current = latex;
  side.append(copyButton(() => current, { label: copyLabel }));
  element.append(math, side);
  setMath(math, latex, { display: true });
  return {
    element,
    math,
    set(next) {
      current = next;
      return setMath(math, next, { display: true });
    },
  };
}

/** The LaTeX of a matrix given as rows of LaTeX strings. */
export function bmatrix(rows) {
  return "\\begin{bmatrix}" + rows.map((row) => row.join(" & ")).join(" \\\\ ") + "\\end{bmatrix}";
}
