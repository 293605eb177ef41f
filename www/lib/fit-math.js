// Long display equations broken over lines so that they fit their box: a sum too wide for the box
// is typeset again as KaTeX `aligned`, split at its top-level + and − signs (never inside braces,
// brackets, \left…\right or an environment), with the first = as the alignment point. The LaTeX
// the reader copies stays the one-line source: only the rendering changes.

import { renderMath } from "./math.js";
import { markScrolling } from "./scrolling.js";

export { markScrolling };

/** The most lines an equation is broken into before it is left to scroll sideways. */
const MAX_LINES = 14;

/**
 * The top-level pieces of `latex`: { lhs, terms }. With a short left-hand side, `lhs` is what
 * stands before the first top-level "=" and `terms` the right-hand side cut before each top-level
 * + or − (each term keeps its sign) and each later "=" or \qquad; otherwise (a long sum "= 0")
 * `lhs` is "" and the whole equation is cut so. A single bracketed sum, \left[ … \right], is cut
 * inside its brackets, which become \Big[ and \Big] so that they can span lines.
 */
export function topLevelTerms(latex) {
  const text = String(latex);
  const cuts = [];
  let depth = 0;
  let equals = -1;
  let last = ""; // the last significant character at depth 0, to tell a binary sign from a unary one
  for (let i = 0; i < text.length; i += 1) {
    const c = text[i];
    if (c === "\\") {
      const command = /^\\([a-zA-Z]+|.)/.exec(text.slice(i))[0];
      if (command === "\\left" || command === "\\begin") depth += 1;
      else if (command === "\\right" || command === "\\end") depth -= 1;
      if (depth === 0 && command === "\\qquad") cuts.push(i);
      if (command === "\\left" || command === "\\right") i += 1; // the delimiter that follows
      i += command.length - 1;
      last = "x";
      continue;
    }
    if (c === "{" || c === "(" || c === "[") depth += 1;
    else if (c === "}" || c === ")" || c === "]") depth -= 1;
    else if (depth === 0 && c === "=") {
      if (equals < 0) equals = i;
      else cuts.push(i);
    } else if (depth === 0 && (c === "+" || c === "-") && last !== "" && !"=+-,(&".includes(last)) {
      cuts.push(i);
    }
    if (c.trim() && depth === 0) last = c;
  }
  const piecesOf = (from, to) => {
    const points = [from, ...cuts.filter((k) => k > from && k < to), to];
    const out = [];
    for (let k = 0; k + 1 < points.length; k += 1) {
      const piece = text.slice(points[k], points[k + 1]).trim();
      if (piece) out.push(piece);
    }
    return out;
  };
  const lhs = equals < 0 ? "" : text.slice(0, equals).trim();
  if (equals >= 0 && lhs.length < 0.4 * text.length && !cuts.some((k) => k < equals)) {
    const terms = piecesOf(equals + 1, text.length);
    const bracket = terms.length === 1 ? /^(.*?)\\left\[(.*)\\right\](.*)$/s.exec(terms[0]) : null;
    if (bracket) {
      const inner = topLevelTerms(`x=${bracket[2]}`).terms;
      if (inner.length > 1) {
        inner[0] = `${bracket[1]}\\Big[${inner[0]}`;
        inner[inner.length - 1] = `${inner[inner.length - 1]}\\Big]${bracket[3]}`;
        return { lhs, terms: inner };
      }
    }
    return { lhs, terms };
  }
  return { lhs: "", terms: piecesOf(0, text.length) };
}

/** A rough printed width of a piece of LaTeX: its characters less the command names and braces. */
function visibleLength(latex) {
  return latex.replace(/\\(left|right|quad|qquad|,|;|!)/g, "").replace(/\\[a-zA-Z]+/g, "x").replace(/[{}_^]/g, "").length;
}

/** `lhs = terms…` as an aligned block of `lines` lines of about equal printed width. */
export function brokenLatex({ lhs, terms }, lines) {
  const total = terms.reduce((sum, t) => sum + visibleLength(t), 0);
  const target = total / lines;
  const rows = [[]];
  let width = 0;
  for (const term of terms) {
    const w = visibleLength(term);
    if (rows.at(-1).length && width + w / 2 > target && rows.length < lines) {
      rows.push([]);
      width = 0;
    }
    rows.at(-1).push(term);
    width += w;
  }
  const body = rows.map((row, k) => {
    const text = row.join(" ");
    if (k === 0) return `${lhs ? `${lhs} &= ` : "& "}${text}`;
    // A continued line starts with its sign; `{}` keeps it binary, as it was on one line.
    return `&\\quad {}${text}`;
  });
  return `\\begin{aligned}${body.join(" \\\\ ")}\\end{aligned}`;
}

function fits(box) {
  return box.scrollWidth <= box.clientWidth + 1;
}

/**
 * Typeset `latex` in `box` (a display-math container that scrolls sideways), broken over as many
 * lines as it needs to fit the box's width; one that cannot be broken enough (a matrix) is marked
 * as scrolling and made focusable, so that the keyboard can scroll it too. Returns the line count.
 */
export function fitDisplayMath(box, latex, { label = "Equation" } = {}) {
  if (!box.isConnected || box.clientWidth === 0) return 0;
  const current = box.dataset.fitted;
  if (current !== "1" || box.dataset.fittedLatex !== latex) {
    box.replaceChildren(renderMath(latex, { display: true }));
  }
  let lines = 1;
  if (!fits(box)) {
    const pieces = topLevelTerms(latex);
    const ratio = box.scrollWidth / Math.max(1, box.clientWidth);
    if (pieces.terms.length > 1) {
      for (lines = Math.max(2, Math.ceil(ratio)); lines <= Math.min(MAX_LINES, pieces.terms.length); lines += 1) {
        box.replaceChildren(renderMath(brokenLatex(pieces, lines), { display: true }));
        if (fits(box)) break;
      }
      if (!fits(box)) lines = Math.min(MAX_LINES, pieces.terms.length);
    }
  }
  box.dataset.fitted = lines === 1 ? "1" : "n";
  box.dataset.fittedLatex = latex;
  markScrolling(box, label);
  return lines;
}

