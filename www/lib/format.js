// Every number the page writes (one exponent rule, one superscript table) and simple symbols.

const GREEK = {
  "\\lambda": "λ", "\\gamma": "γ", "\\omega": "ω", "\\zeta": "ζ", "\\phi": "φ", "\\varphi": "φ",
  "\\theta": "θ", "\\alpha": "α", "\\beta": "β", "\\delta": "δ", "\\mu": "μ", "\\tau": "τ",
};

/**
 * A DOM rendering of a simple LaTeX symbol such as "m_1", "\\gamma_2" or "\\lambda":
 * an italic <var> (upright for Greek capitals, which the model does not use) with a <sub>.
 * Enough for parameter and coordinate names without loading KaTeX.
 */
export function symbol(latex) {
  const match = /^(\\[a-zA-Z]+|[A-Za-z])(?:_\{?([^}]*)\}?)?$/.exec(String(latex).trim());
  const wrapper = document.createElement("span");
  wrapper.className = "sym";
  if (!match) {
    wrapper.textContent = String(latex);
    return wrapper;
  }
  const base = document.createElement("var");
  base.textContent = GREEK[match[1]] ?? match[1];
  wrapper.append(base);
  if (match[2]) {
    const sub = document.createElement("sub");
    sub.textContent = match[2];
    wrapper.append(sub);
  }
  return wrapper;
}

/** Plain-text version of a simple LaTeX symbol ("\\gamma_1" → "γ1"), for CSV headers and aria labels. */
export function symbolText(latex) {
  return String(latex).replace(/\\[a-zA-Z]+/g, (g) => GREEK[g] ?? g.slice(1)).replace(/[_{}]/g, "");
}

/** Fixed decimals with a real minus sign; "—" for non-finite values. */
export function fixed(value, digits = 3) {
  if (value === null || value === undefined || !Number.isFinite(value)) return "—";
  const text = value.toFixed(digits);
  return text.startsWith("-") && Number(text) !== 0 ? "−" + text.slice(1) : text.replace(/^-/, "");
}

/** Whether a magnitude is written with a power of ten: the one rule for every number on the page. */
function exponential(magnitude) {
  return magnitude >= 1e6 || magnitude < 1e-3;
}

/** About `significant` significant figures as fixed decimals, ×10ⁿ for very large or small values. */
export function sig(value, significant = 4) {
  if (value === null || value === undefined || !Number.isFinite(value)) return "—";
  if (value === 0) return "0";
  const magnitude = Math.abs(value);
  if (exponential(magnitude)) {
    const [mantissa, exponent] = value.toExponential(significant - 1).split("e");
    return `${mantissa.replace("-", "−")}×10${superscript(Number(exponent))}`;
  }
  const decimals = Math.max(0, significant - 1 - Math.floor(Math.log10(magnitude)));
  return fixed(value, Math.min(decimals, 10));
}

const SUPERSCRIPTS = { "-": "⁻", 0: "⁰", 1: "¹", 2: "²", 3: "³", 4: "⁴", 5: "⁵", 6: "⁶", 7: "⁷", 8: "⁸", 9: "⁹" };
/** An integer in Unicode superscript digits. */
export function superscript(integer) {
  return String(integer).split("").map((c) => SUPERSCRIPTS[c] ?? c).join("");
}

/** Mantissa (shortest text within `digits` significant figures) and exponent of x. */
function splitExponent(x, digits) {
  const [mantissa, exponent] = x.toExponential(digits - 1).split("e");
  return { mantissa: String(Number(mantissa)), exponent: Number(exponent) };
}

const groupedFormatters = new Map(); // Intl.NumberFormat is slow to create: one per digit count

function grouped(x, digits) {
  let formatter = groupedFormatters.get(digits);
  if (!formatter) {
    formatter = new Intl.NumberFormat("en-US", { maximumSignificantDigits: digits });
    groupedFormatters.set(digits, formatter);
  }
  return formatter.format(x).replace(/,/g, "\u2009").replace("-", "−");
}

/** A table entry: at most `digits` significant figures, thin-space thousands, ×10ⁿ when large or small. */
export function formatNumber(x, digits = 4) {
  if (!Number.isFinite(x)) return String(x);
  if (x === 0) return "0";
  if (exponential(Math.abs(x))) {
    const { mantissa, exponent } = splitExponent(x, digits);
    return `${mantissa.replace("-", "−")}×10${superscript(exponent)}`;
  }
  return grouped(x, digits);
}

/** The same number as LaTeX, e.g. 5\times10^{6} or 2\,362.5. */
export function latexNumber(x, digits = 4) {
  if (!Number.isFinite(x)) return `\\text{${String(x)}}`;
  if (x === 0) return "0";
  if (exponential(Math.abs(x))) {
    const { mantissa, exponent } = splitExponent(x, digits);
    return `${mantissa}\\times10^{${exponent}}`;
  }
  return grouped(x, digits).replace(/\u2009/g, "\\,").replace("−", "-");
}

/** A relative difference: "< 10⁻¹⁵" at round-off, else two significant figures. */
export function relative(value) {
  if (!Number.isFinite(value)) return "—";
  return Math.abs(value) < 1e-15 ? "< 10⁻¹⁵" : formatNumber(value, 2);
}

/** A signed percentage with `digits` decimals, e.g. "+0.04 %". */
export function percent(value, digits = 2) {
  if (!Number.isFinite(value)) return "—";
  const text = fixed(Math.abs(value), digits);
  const sign = Number(text) === 0 ? "±" : value > 0 ? "+" : "−";
  return `${sign}${text} %`;
}

/** A number for an <input>: plain JS notation, short but exact enough to round-trip the value shown. */
export function inputValue(value) {
  if (!Number.isFinite(value)) return "";
  return String(Number(value.toPrecision(12)));
}

/** A value for the URL hash: the shortest form that parses back to the same number. */
export function hashValue(value) {
  return String(value);
}

/** Speed conversions: the model works in m/s, the page shows km/h. */
export const kmhPerMps = 3.6;
