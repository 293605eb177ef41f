// The glossary: the technical terms of the page, each marked where it first appears in a panel
// (its header and its figure's text) and explained in a small popover on hover, keyboard focus or
// tap, with the full list in a Glossary section before the footer (not in an embedded panel).
//
// Figures rebuild parts of their DOM whenever the car changes, so each panel is watched by a
// MutationObserver. Its callback only asks whether a change could matter (a mark removed, or added
// text that holds a term); the rescan itself waits for idle time, reads text nodes only, uses one
// precompiled regular expression of every term, and disconnects the observer while it edits.
//
// On a touch-primary device ("(hover: none)") the panels' instructions to hover or click are
// rewritten to touch and tap while the panel is scanned: the figures write them, and they are
// found here as a short list of phrases.

import { el } from "./dom.js";

/**
 * Every term: `id` (the list entry is `glossary-<id>`), `name` as the list shows it, `match` the
 * regular-expression sources of the forms the page writes (no capturing groups; a subscript is
 * read as "_" and its text, so a<sub>w</sub> is "a_w"), `text` in plain words (1–3 sentences), and
 * optionally `sort`, the key it is filed under when its name starts with a symbol.
 */
export const GLOSSARY = [
  {
    id: "a-w", name: "a_w, the weighted RMS acceleration", sort: "aw", match: ["a_w"],
    text: "The RMS of the acceleration after a frequency weighting (Wk for vertical vibration of a seated person): ISO 2631-1's basic measure of how much vibration reaches the body, in m/s². Its Annex C reads it as comfort, from below 0.315 m/s² (not uncomfortable) to above 2 m/s² (extremely uncomfortable).",
  },
  {
    id: "comfort-band", name: "Comfort bands (ISO 2631-1, Annex C)", match: ["[Cc]omfort bands?"],
    text: "ISO 2631-1's Annex C gives likely reactions to a weighted RMS acceleration a_w (m/s²): below 0.315 not uncomfortable, 0.315–0.63 a little uncomfortable, 0.5–1 fairly uncomfortable, 0.8–1.6 uncomfortable, 1.25–2.5 very uncomfortable, above 2 extremely uncomfortable. The bands overlap, so a value can lie in two.",
  },
  {
    id: "coherence", name: "Coherence", match: ["[Cc]oherences?", "[Cc]oherent"],
    text: "How much of one signal at a given frequency moves in step with another: 1 when the two rise and fall together, 0 when they are unrelated. A road's left and right tracks are nearly coherent for waves much longer than the track width and unrelated for short ones; the page's model is Project Chrono's random-terrain coherence, with a preset per road class.",
  },
  {
    id: "comfort-quantity", name: "Comfort quantity z²", match: ["[Cc]omfort quantity"],
    text: "The paper's own measure of ride comfort (section 5): at each instant, the sum of the squares of the vertical displacements of the body's four corners.",
  },
  {
    id: "crest-factor", name: "Crest factor", match: ["[Cc]rest factors?"],
    text: "The peak of the weighted acceleration divided by its RMS. ISO 2631-1 takes the RMS as enough up to a crest factor of 9; above that the vibration holds shocks, and the VDV or the MTVV judge it better.",
  },
  {
    id: "critical-speed", name: "Critical speed", match: ["[Cc]ritical speeds?"],
    text: "A speed at which a road of wavelength L shakes the car at one of its natural frequencies: V = fₙ·L (eq. 21). Driving near it makes that mode resonate.",
  },
  {
    id: "damped-frequency", name: "Damped frequency f_d", match: ["[Dd]amped (?:natural )?frequenc(?:y|ies)", "f_d"],
    text: "How fast a damped mode oscillates while it dies away: f_d = |s|·√(1 − ζ²)/2π for the mode's eigenvalue s. It is below |s|/2π, and close to the natural frequency when the damping is light.",
  },
  {
    id: "damping-ratio", name: "Damping ratio ζ", match: ["[Dd]amping ratios?"],
    text: "How quickly a mode's vibration dies away, as a fraction of critical damping (ζ = 1: no oscillation at all). From a mode's eigenvalue s it is ζ = −Re(s)/|s|; a passenger car's body modes usually have 0.2–0.4 (Gillespie, Fundamentals of Vehicle Dynamics).",
  },
  {
    id: "dof", name: "Degrees of freedom (DOF)", match: ["[Dd]egrees?[- ]of[- ]freedom", "DOF"],
    text: "The number of independent coordinates the motion needs: seven for the paper's full car (x1, x2, x3, λ, γ1, γ2, γ), eight with a seat, four for a half car and two for a quarter car.",
  },
  {
    id: "dissipation-function", name: "Dissipation function (Rayleigh's)", match: ["[Dd]issipation function"],
    text: "D = ½Σcδ̇², half the rate at which the dampers turn the motion's energy into heat. In Lagrange's equations its derivative ∂D/∂q̇ᵢ gives each equation's damping terms.",
  },
  {
    id: "dynamic-tyre-load", name: "Dynamic tyre load", match: ["[Dd]ynamic tyre loads?"],
    text: "The tyre's force beyond its static load, k1·(road − axle end). Its RMS as a share of the static load measures road holding; where the dynamic load reaches minus the static load, a real tyre would leave the road.",
  },
  {
    id: "dynamical-matrix", name: "Dynamical matrix D = K⁻¹M", match: ["[Dd]ynamical matrix"],
    text: "The matrix the paper's matrix iteration multiplies by. Its eigenvalues are 1/ω², so multiplying by it again and again turns a trial vector towards the mode with the largest 1/ω², the lowest frequency.",
  },
  {
    id: "eigenproblem", name: "Eigenproblem, generalized", match: ["(?:[Gg]enerali[sz]ed )?eigenproblems?"],
    text: "Kφ = ω²Mφ (eq. 20): the numbers ω² for which a nonzero shape φ solves it are the squared natural frequencies (in rad/s), and those shapes φ are the mode shapes.",
  },
  {
    id: "eigenvalue", name: "Eigenvalue", match: ["[Ee]igenvalues?"],
    text: "For the undamped car, the ω² of Kφ = ω²Mφ (eq. 20). For the damped car, the complex roots s of its first-order (state-space) equations, in pairs s = −ζ|s| ± i·2πf_d: the real part says how fast a mode decays, the imaginary part how fast it oscillates.",
  },
  {
    id: "frf", name: "Frequency response (FRF)", match: ["FRFs?", "[Ff]requency response(?: function)?s?"],
    text: "The steady response to a sinusoidal input, as a function of its frequency: at each frequency the ratio of the response's amplitude to the input's (the gain) and the phase between them. The frequency response function H(f) holds both as one complex number.",
  },
  {
    id: "groundhook", name: "Groundhook", match: ["[Gg]roundhook"],
    text: "A control law that damps the wheel against the ground: a force −c_g·u̇ on the axle, to keep the tyre load steady. An actuator between body and axle that makes it pushes the body the other way.",
  },
  {
    id: "invariant-points", name: "Invariant points", match: ["[Ii]nvariant points?"],
    text: "Frequencies at which a quarter car's response is the same whatever force acts between body and wheel (Hedrick and Butsuen): body acceleration at ω = √(kt/mu), the wheel's hop on its tyre alone, and suspension travel at ω = √(kt/(ms + mu)). No controller can move them.",
  },
  {
    id: "iri", name: "IRI, the International Roughness Index", match: ["IRI", "International Roughness Index"],
    text: "A road's roughness as one number (ASTM E1926; World Bank Technical Paper 46): a standard \"golden\" quarter car is driven over the profile at 80 km/h and the travel of its suspension, in and out, is added up per distance driven, in m/km. It rates the road, not the car that later drives on it.",
  },
  {
    id: "iso-2631-1", name: "ISO 2631-1", match: ["ISO 2631(?:-1)?"],
    text: "The international standard for evaluating human exposure to whole-body vibration (part 1, general requirements). It says how to weight a measured acceleration by frequency (Wk for vertical vibration of a seated person), how to average it (a_w, VDV, MTVV), and in its Annex C how comfortable a value is likely to feel.",
  },
  {
    id: "iso-8041-1", name: "ISO 8041-1", match: ["ISO 8041(?:-1)?"],
    text: "The standard for instruments that measure human vibration (2017). It gives the exact filters of the frequency weightings ISO 2631-1 uses (Wk, Wd, Wf, …), their tolerances and the test signals that check them.",
  },
  {
    id: "iso-8608", name: "ISO 8608", match: ["ISO 8608", "G_d\\(n[₀0]\\)", "Gd\\(n0\\)"],
    text: "The international standard for reporting road surface profiles. It rates a road by its displacement PSD G_d(n) = G_d(n₀)·(n/n₀)^−w, with n₀ = 0.1 cycles/m and waviness w = 2, in classes A (very good) to H (very poor) by G_d(n₀); each class has four times the PSD of the one before (class C: 256 × 10⁻⁶ m³).",
  },
  {
    id: "lagrange", name: "Lagrange's equations", match: ["Lagrange['’]s equations?", "Lagrange equations?"],
    text: "d/dt(∂T/∂q̇ᵢ) − ∂T/∂qᵢ + ∂D/∂q̇ᵢ + ∂V/∂qᵢ = Qᵢ: one equation of motion for each coordinate qᵢ, from the kinetic energy T, the potential energy V and the dissipation function D, with Qᵢ any other generalized force (an actuator's). No free-body diagram of each body is needed.",
  },
  {
    id: "lqr", name: "LQR, the linear–quadratic regulator", match: ["LQR", "LQ-optimal", "[Ll]inear[–-]quadratic", "Riccati equation"],
    text: "The state feedback F = −Gx that minimises the time integral of a weighted sum of squares (here body acceleration, suspension travel, tyre deflection and actuator force); G comes from an algebraic Riccati equation. It shows what an ideal actuator with every state measured could buy.",
  },
  {
    id: "mass-normalised", name: "Mass-normalised", match: ["[Mm]ass-normali[sz]ed"],
    text: "A mode shape φ scaled so that φᵀMφ = 1. Then φᵀKφ = ω² and φᵀCφ = 2ζω for that mode (the modal damping ratio); a mode shape's size has no physical meaning otherwise.",
  },
  {
    id: "mass-orthogonal", name: "Mass-orthogonal", match: ["[Mm]ass-orthogonal(?:ly|ity)?"],
    text: "Two mode shapes φᵢ and φⱼ are mass-orthogonal when φᵢᵀMφⱼ = 0, as the undamped car's modes always are. Sweeping uses this to strip the modes already found out of every new trial vector.",
  },
  {
    id: "matrix-exponential", name: "Matrix exponential (the exact method)", match: ["[Mm]atrix exponentials?", "[Ee]xact discreti[sz]ation", "[Ee]xact method"],
    text: "e^(AΔt), the exponential of the state matrix A times the time step: it carries a linear system's state exactly from one step to the next. The page's exact method uses it with the road taken as a straight line within each step, so it has no stability limit on the step and is exact for steps, pulses and ramps.",
  },
  {
    id: "matrix-iteration", name: "Matrix iteration", match: ["[Mm]atrix iteration"],
    text: "The paper's method for the natural frequencies (section 3): a trial vector, multiplied again and again by the dynamical matrix D = K⁻¹M and normalised, turns towards the lowest remaining mode. It converges slowly when the next mode is close, (fₙ/fₙ₊₁)² near 1.",
  },
  {
    id: "modal-damping-ratio", name: "Modal damping ratio", match: ["[Mm]odal damping ratios?", "[Mm]odal ζ"],
    text: "ζ = φᵀCφ/(2ω) for a mass-normalised undamped mode shape φ: the damping the mode would have if the dampers did not couple the modes. It equals the eigenvalue's ζ = −Re(s)/|s| only when the damping is proportional.",
  },
  {
    id: "mode-shape", name: "Mode shape", match: ["[Mm]ode shapes?"],
    text: "The pattern in which every coordinate moves in one natural mode: the ratios of their amplitudes, each in phase or in opposition with the others. Only the ratios matter, so the page scales a shape mass-normalised or to its largest component.",
  },
  {
    id: "mtvv", name: "MTVV, the maximum transient vibration value", match: ["MTVV", "[Mm]aximum transient vibration value"],
    text: "The largest running RMS of the weighted acceleration, each taken over the last second (ISO 2631-1, 6.3.1; the page integrates linearly over 1 s). It catches a short burst that the RMS of the whole record averages away.",
  },
  {
    id: "natural-frequency", name: "Natural frequency fₙ", match: ["[Nn]atural frequenc(?:y|ies)", "f_n"],
    text: "A frequency at which the undamped car, once disturbed, vibrates freely in one of its modes: fₙ = ω/2π with ω² from det(K − ω²M) = 0 (eq. 20). The paper's car has seven; a road that shakes it near one makes it resonate.",
  },
  {
    id: "nondimensional", name: "Nondimensional response", match: ["[Nn]on-?dimensional(?:i[sz]ed)?"],
    text: "The paper's eq. (24): each amplitude divided by the road's amplitude ym, x̃ = x/ym, with the angles turned into lengths, λ̃ = λ·L2/ym and γ̃ = B·γ/ym. A value of 1 means that part moves as much as the road.",
  },
  {
    id: "pareto-front", name: "Pareto front", match: ["Pareto front"],
    text: "The settings that no other setting beats in both measures at once, here comfort and road holding. Along it, a gain in one costs in the other, so the engineer's choice lies on it.",
  },
  {
    id: "proportional-damping", name: "Proportional damping", match: ["[Pp]roportional damping", "damping is (?:not |nearly )?proportional"],
    text: "Damping that the undamped mode shapes diagonalise, such as C = αM + βK: each mode then decays on its own with its undamped shape, and |s| equals ωₙ. The page's dampers, strong at the body and weak in the tyres, are not proportional, so damping couples the modes a little.",
  },
  {
    id: "psd", name: "PSD, the power spectral density", match: ["PSDs?", "[Pp]ower spectral densit(?:y|ies)"],
    text: "How a random signal's mean square is spread over frequency, per Hz (or, for a road's profile, per cycle/m). The area under it between two frequencies is the mean square in that band; a linear system's response PSD is |H(f)|² times its input's.",
  },
  {
    id: "reduced-models", name: "Quarter car and half car", match: ["[Qq]uarter cars?", "[Hh]alf cars?"],
    text: "The simpler models of the paper's Figure 1: a quarter car is one corner, a sprung and an unsprung mass on a spring and a tyre (2 DOF); a half car has bounce with pitch, or bounce with roll (4 DOF). They miss the full car's coupling of bounce, pitch and roll.",
  },
  {
    id: "resonance", name: "Resonance", match: ["[Rr]esonances?", "[Rr]esonates?", "[Rr]esonant"],
    text: "The large response of a system shaken near one of its natural frequencies, where each cycle adds to the motion of the one before. Damping sets how high the peak grows.",
  },
  {
    id: "rk4", name: "RK4, the fourth-order Runge–Kutta method", match: ["RK4", "Runge[–-]Kutta", "Runge Kutta"],
    text: "The paper's integrator: each time step samples the slope of the equations four times and combines them, so its error falls with the fourth power of the step. It is stable only for steps shorter than a limit set by the car's fastest mode, which the transient panel gives.",
  },
  {
    id: "rms", name: "RMS, the root mean square", match: ["RMS"],
    text: "The square root of the mean of a signal's squares: its typical size, whatever its sign. For a random response it is the square root of the area under its PSD.",
  },
  {
    id: "s-over-2pi", name: "|s|/2π", sort: "s/2π", match: ["\\|s\\|/2π"],
    text: "The magnitude of a damped mode's complex eigenvalue s = −ζ|s| ± i·2πf_d, divided by 2π to give hertz. With proportional damping it equals the undamped natural frequency fₙ; with damping that couples the modes, as the page's does, it can lie a little above or below.",
  },
  {
    id: "semi-active", name: "Semi-active damper", match: ["[Ss]emi-active"],
    text: "A damper whose damping c(t) is switched or varied between c_min and c_max as the car moves. Its force c·v_rel always opposes the relative velocity, so it can only dissipate energy, never push: it needs little power but cannot do all that an actuator can.",
  },
  {
    id: "skyhook", name: "Skyhook", match: ["[Ss]kyhook"],
    text: "Karnopp's control law: a force −c_sky·ż on the body, as if a damper tied it to an inertial \"sky\", which damps the body without passing the road's velocity on to it. An actuator between body and axle pushes the axle the other way; a semi-active damper can only approximate it (clipped or on-off skyhook).",
  },
  {
    id: "sprung-mass", name: "Sprung and unsprung mass", match: ["[Ss]prung mass(?:es)?", "[Uu]nsprung mass(?:es)?"],
    text: "The sprung mass is carried by the springs: the body m3 with its load. The unsprung mass lies below them and follows the road: the axles m1 and m2 with their wheels and tyres.",
  },
  {
    id: "state-space", name: "State space", match: ["[Ss]tate[- ]space", "[Ss]tate matrix"],
    text: "The car's second-order equations written as twice as many first-order ones (fourteen for the paper's car), ż = Az + (road terms), with the state z = (q, q̇). The eigenvalues of the state matrix A are the damped modes' s, and its matrix exponential steps the exact method.",
  },
  {
    id: "suspension-travel", name: "Suspension travel (working space)", match: ["[Ss]uspension travel", "[Ww]orking space"],
    text: "How far a spring and damper are compressed or extended: the body corner's displacement minus that of the axle end below it. Its RMS and peak say how much room the suspension needs before it hits its bump stops.",
  },
  {
    id: "sweeping", name: "Sweeping", match: ["[Ss]weeping"],
    text: "The step of the paper's matrix iteration that lets it find more than the lowest mode (section 3): once a mode has converged, a sweeping matrix removes it (mass-orthogonally) from every later trial vector, so the iteration converges on the next mode up.",
  },
  {
    id: "third-octave", name: "One-third-octave bands", match: ["(?:[Oo]ne-)?third-octaves?", "1/3-octaves?"],
    text: "Frequency bands three to an octave, each about 1.26 (10^0.1) times the one below, centred on 1, 1.25, 1.6, 2, 2.5, 3.15, 4, 5, 6.3 and 8 Hz and their multiples by ten (IEC 61260). The RMS in each band shows where a vibration's energy lies.",
  },
  {
    id: "transmissibility", name: "Transmissibility", match: ["[Tt]ransmissibilit(?:y|ies)"],
    text: "The ratio of a response's amplitude to its input's, at each frequency of a sinusoidal input. The paper's nondimensional x̃ = x/ym is the displacement transmissibility from the road to each coordinate.",
  },
  {
    id: "vdv", name: "VDV, the vibration dose value", match: ["VDV", "[Vv]ibration dose values?"],
    text: "The fourth root of the time integral of the weighted acceleration's fourth power, in m/s^1.75 (ISO 2631-1). The fourth power makes it dwell on shocks, and it keeps growing with the length of the ride, so it suits rides with jolts (crest factors above 9).",
  },
  {
    id: "wavenumber", name: "Wavenumber n", match: ["[Ww]avenumbers?"],
    text: "A road's spatial frequency, in cycles per metre: a wave of length L has n = 1/L. A car at speed V meets it at the frequency f = n·V, which is eq. (21) with n = 1/L.",
  },
  {
    id: "welch", name: "Welch's method", match: ["Welch['’]s method"],
    text: "A way to estimate a PSD from a record: cut it into overlapping segments, taper (window) each one and average their spectra. The averaging lowers the scatter, at the price of a coarser frequency resolution.",
  },
  {
    id: "wheel-hop", name: "Wheel hop", match: ["[Ww]heel[- ]hop"],
    text: "An axle bouncing or rolling between its tyres and springs while the body stays nearly still: the axles' modes (1.3 and 1.4 in bounce, 2.2 and 2.3 in roll for the paper's car), several times faster than the body's, since a light axle sits on stiff tyres.",
  },
  {
    id: "wk", name: "Wk, a frequency weighting", match: ["Wk", "W_k"],
    text: "ISO 2631-1's frequency weighting for vertical vibration of a seated person, a filter ISO 8041-1 specifies exactly. It counts vibration between about 4 and 12.5 Hz nearly in full but only about half at 1–2 Hz, where a car's body bounces, and little outside 0.4–100 Hz.",
  },
  {
    id: "wd-wf", name: "Wd and Wf, frequency weightings", match: ["Wd", "Wf", "W_d", "W_f"],
    text: "Two more weightings of ISO 2631-1, specified in ISO 8041-1: Wd for horizontal (fore-and-aft and lateral) vibration of a seated person, and Wf for the slow vertical motion, about 0.1–0.5 Hz, that causes motion sickness.",
  },
  {
    id: "ym", name: "ym, the road amplitude", match: ["y_?m1?"],
    text: "In the paper's eqs. (22)–(24), ym1 is the amplitude of the sinusoidal road y1 = ym1·sin 2πft under the front right wheel, and every response is divided by it (eq. 24). On this page several wheels can be driven; ym is the amplitude of the lowest-numbered one driven.",
  },
];

/**
 * Where no term is marked: controls, links, typeset math, drawings, code, live regions (a change
 * there is announced), hidden text, and the marks themselves. Tested by tag, class, attribute and
 * role rather than one long selector: the test runs on every element of a panel.
 */
const EXCLUDED_TAGS = new Set(["BUTTON", "INPUT", "SELECT", "OPTION", "OPTGROUP", "TEXTAREA", "A", "SUMMARY", "CANVAS", "CODE", "PRE",
  "KBD", "SAMP", "SCRIPT", "STYLE", "TEMPLATE", "NOSCRIPT", "IFRAME", "OBJECT", "VIDEO", "AUDIO", "H1", "H2"]);
const EXCLUDED_CLASSES = ["katex", "term", "glossary-popover", "uplot", "u-legend", "visually-hidden", "fig-sr-only"];
const EXCLUDED_ROLES = new Set(["button", "link", "tab", "menuitem", "option", "status", "alert", "log", "timer", "marquee", "img",
  "presentation", "none", "grid", "gridcell", "slider", "switch", "checkbox", "radio", "textbox", "combobox", "listbox", "tooltip"]);
const HTML = "http://www.w3.org/1999/xhtml";

function excluded(element) {
  if (element.namespaceURI !== HTML || EXCLUDED_TAGS.has(element.tagName)) return true; // svg, MathML
  if (element.attributes.length === 0) return false;
  const classes = element.classList;
  for (const name of EXCLUDED_CLASSES) if (classes.contains(name)) return true;
  if (element.hidden || element.getAttribute("aria-hidden") === "true" || element.hasAttribute("aria-live") || element.isContentEditable) return true;
  const role = element.getAttribute("role");
  return role !== null && EXCLUDED_ROLES.has(role);
}

/**
 * Elements whose text continues the text around them, so that a term may span them: a symbol
 * (a<sub>w</sub>, |<var>s</var>|/2π). Any other element starts a run of its own: a <span> may
 * be set apart by the style alone (a heading's subtitle), and its words are not the ones before it.
 */
const INLINE_TAGS = new Set(["VAR", "SUB", "SUP"]);

const OBSERVE = { childList: true, subtree: true, characterData: true, attributes: true, attributeFilter: ["hidden", "open"] };

/**
 * One pattern of every term, a group per term in GLOSSARY order, not followed by a letter or digit;
 * that none precedes it either is checked by hand (a leading lookbehind makes the search slower).
 */
const SOURCE = `(?:${GLOSSARY.map((entry) => `(${entry.match.join("|")})`).join("|")})(?![\\p{L}\\p{N}_])`;
const FIND = new RegExp(SOURCE, "gu");
const HOLDS_TERM = new RegExp(SOURCE, "u");
const WORD_CHARACTER = /[\p{L}\p{N}_]/u;

/**
 * The panels' instructions written for a mouse, and what they say on a touch screen. The whole
 * sentences come first: on a phone a drag scrolls the page, so zooming by dragging needs a mouse.
 * The single words after them cover instructions this list does not know.
 */
const TOUCH_WORDING = [
  ["Hover a plot to read values; drag across one to zoom, double-click to zoom out.", "Touch a plot to read values (zooming in by dragging needs a mouse)."],
  ["Hover to read values at one instant on every plot; drag across a plot to zoom all of them in time, double-click to zoom out.", "Touch a plot to read values at one instant on every plot (zooming in time by dragging needs a mouse)."],
  ["Hover over or focus an entry", "Tap or focus an entry"],
];
const TOUCH_WORDS = [
  [/\bHover over\b/g, "Tap"], [/\bhover over\b/g, "tap"], [/\bHovering over\b/g, "Tapping"], [/\bhovering over\b/g, "tapping"],
  [/\bHover\b/g, "Touch"], [/\bhover\b/g, "touch"], [/\bHovering\b/g, "Touching"], [/\bhovering\b/g, "touching"],
  [/\bDouble-click\b/g, "Double-tap"], [/\bdouble-click\b/g, "double-tap"],
  [/\bClicking\b/g, "Tapping"], [/\bclicking\b/g, "tapping"], [/\bClick\b/g, "Tap"], [/\bclick\b/g, "tap"],
];
const MOUSE_WORDING_TEST = /\b(?:[Hh]over|[Cc]lick|[Dd]ouble-click)/;
const TOUCH_WORDING_TEST = /\b(?:Touch a plot|Tap or focus an entry)/;

const TABBABLE = "a[href], button:not([disabled]), input:not([disabled]):not([type='hidden']), select:not([disabled]), textarea:not([disabled]), summary, [tabindex]:not([tabindex='-1']), [contenteditable='true']";

/** The id of a term's entry in the list, and of its description for screen readers. */
const entryId = (entry) => `glossary-${entry.id}`;
const descriptionId = (entry) => `glossary-description-${entry.id}`;
const byId = new Map(GLOSSARY.map((entry) => [entry.id, entry]));

/** The list's order: alphabetical by name (or sort key), ignoring case and leading symbols. */
export function glossaryOrder() {
  const key = (entry) => (entry.sort ?? entry.name).replace(/^[^\p{L}\p{N}]+/u, "");
  return [...GLOSSARY].sort((a, b) => key(a).localeCompare(key(b), "en", { sensitivity: "base" }));
}

/**
 * Mark the glossary's terms in every panel under `root` and keep them marked as the figures
 * re-render; show a term's popover on hover, focus or tap; add the Glossary section before the
 * footer unless the page is an embedded panel. Returns `{ destroy }`.
 */
export function setupGlossary({ root = document.body, embed = false } = {}) {
  const doc = root.ownerDocument ?? document;
  const touchQuery = doc.defaultView.matchMedia?.("(hover: none)");

  const descriptions = el("div", { id: "glossary-descriptions", hidden: true },
    GLOSSARY.map((entry) => el("p", { id: descriptionId(entry) }, entry.text)));
  root.append(descriptions);
  const list = embed ? null : buildList(root);
  const popover = buildPopover(root, embed);
  const shown = createShownTerm(doc, popover);

  // An embedded page shows one panel: only that one is marked.
  const panels = [...root.querySelectorAll("section.panel[data-panel]")].filter((section) => !embed || section.classList.contains("embedded-panel"));
  // After each round of scans: a popover whose term was re-rendered follows it, and the list's
  // "on this page" links are brought up to date.
  const marking = createMarking(doc, panels, Boolean(touchQuery?.matches), (states) => {
    shown.follow(states);
    if (list) list.update(states);
  });
  const stopListening = listenForTerms(doc, shown, popover);

  // The link from a popover to the list moves there without writing the address: the list is
  // added after the page reads its address, so "#glossary-…" would not survive a reload.
  popover.onLink((entry) => {
    shown.hide();
    list?.focusEntry(entry);
  });

  const onTouchChange = () => {
    const touch = Boolean(touchQuery?.matches);
    marking.setTouch(touch);
    list?.setTouch(touch);
    marking.rescanAll();
  };
  touchQuery?.addEventListener?.("change", onTouchChange);
  list?.setTouch(marking.touch);

  marking.schedule();

  return {
    /** Remove the marks, the list, the popover and every listener. */
    destroy() {
      touchQuery?.removeEventListener?.("change", onTouchChange);
      marking.destroy();
      stopListening();
      popover.element.remove();
      descriptions.remove();
      list?.element.remove();
    },
  };
}

/**
 * The marking of `panels`: each watched by a MutationObserver, rescanned in idle time when a change
 * could matter, with `onScanned(states)` after each round. A state is `{ panel, marked, dirty,
 * observer }`, `marked` a Map from a term's id to its mark. `touch` says whether the panels'
 * instructions are reworded for a touch screen.
 */
function createMarking(doc, panels, touch, onScanned) {
  const win = doc.defaultView;
  const states = panels.map((panel) => ({ panel, marked: new Map(), dirty: true, observer: null }));
  let scanQueued = false;
  let idleHandle = null;

  function schedule() {
    if (scanQueued) return;
    scanQueued = true;
    idleHandle = win.requestIdleCallback ? win.requestIdleCallback(runScans, { timeout: 400 }) : win.setTimeout(() => runScans(null), 40);
  }
  /**
   * Rescan the panels that changed: one at least, then more while the idle time lasts, and never
   * more than 4 ms of work at once (a timed-out idle callback runs inside a busy frame, as when a
   * slider is dragged); the rest wait for the next idle time.
   */
  function runScans(deadline) {
    scanQueued = false;
    const start = performance.now();
    let first = true;
    for (const state of states) {
      if (!state.dirty) continue;
      const spent = performance.now() - start;
      if (!first && (spent > 4 || (deadline && !deadline.didTimeout && deadline.timeRemaining() < 3))) {
        schedule();
        break;
      }
      first = false;
      state.dirty = false;
      scanPanel(state, doc, touch);
    }
    onScanned(states);
  }

  for (const state of states) {
    state.observer = new MutationObserver((records) => {
      if (touch) sayTouchNow(state, records, doc);
      if (state.dirty || !records.some((record) => mayMatter(record, touch))) return;
      state.dirty = true;
      schedule();
    });
    state.observer.observe(state.panel, OBSERVE);
  }

  return {
    states,
    schedule,
    get touch() {
      return touch;
    },
    /** Say the instructions for a touch screen or, when a mouse takes over, the mouse's again. */
    setTouch(value) {
      touch = value;
      if (!touch) for (const state of states) restoreMouseWording(state.panel);
    },
    /** Rescan every panel at the next idle time. */
    rescanAll() {
      for (const state of states) state.dirty = true;
      schedule();
    },
    /** Stop watching and take every mark away. */
    destroy() {
      if (idleHandle !== null) (win.cancelIdleCallback ?? win.clearTimeout)(idleHandle);
      for (const state of states) {
        state.observer.disconnect();
        for (const mark of state.panel.querySelectorAll(".term[data-term]")) unwrap(mark);
      }
    },
  };
}

/**
 * Mark each term at its first appearance in the panel's shown text: new terms, terms whose mark
 * went with the text it was in or was hidden (a closed <details>), and terms that now appear
 * before their mark (text added above it). A mark with the focus stays where it is.
 */
function scanPanel(state, doc, touch) {
  const { panel, marked, observer } = state;
  observer.disconnect();
  try {
    for (const [id, mark] of marked) {
      if (!mark.isConnected || !panel.contains(mark)) marked.delete(id);
      else if (mark.closest("details:not([open]), [hidden]") && mark !== doc.activeElement) {
        unwrap(mark);
        marked.delete(id);
      }
    }
    const runs = [];
    collectRuns(panel, runs, touch);
    const edits = [];
    const decided = new Set();
    for (const run of runs) {
      if (!HOLDS_TERM.test(run.text)) continue;
      FIND.lastIndex = 0;
      for (let match = FIND.exec(run.text); match; match = FIND.exec(run.text)) {
        if (match.index > 0 && WORD_CHARACTER.test(run.text[match.index - 1])) {
          FIND.lastIndex = match.index + 1; // inside a word: look again from the next character
          continue;
        }
        const entry = GLOSSARY[match.findIndex((group, k) => k > 0 && group !== undefined) - 1];
        if (!entry || decided.has(entry.id)) continue;
        const place = locate(run, match.index, match.index + match[0].length);
        if (!place) continue;
        decided.add(entry.id); // runs come in document order: this is the term's first appearance
        const mark = marked.get(entry.id);
        if (mark && (mark === doc.activeElement || !(place.first.node.compareDocumentPosition(mark) & 4))) continue;
        edits.push({ entry, place, old: mark });
      }
    }
    // Last first: splitting a text node keeps its head in place, so earlier places stay valid.
    for (const { entry, place } of edits.reverse()) marked.set(entry.id, wrap(place, entry, doc));
    for (const { old } of edits) if (old) unwrap(old);
  } finally {
    observer.observe(panel, OBSERVE);
  }
}

/**
 * On a touch screen, an instruction a figure has just written for a mouse is reworded before it is
 * painted, rather than in the next idle time with the marks.
 */
function sayTouchNow(state, records, doc) {
  const texts = [];
  for (const record of records) {
    if (record.type === "characterData") texts.push(record.target);
    else for (const node of record.addedNodes) {
      if (node.nodeType === 3) texts.push(node);
      else if (node.nodeType === 1 && MOUSE_WORDING_TEST.test(node.textContent)) {
        const walker = doc.createTreeWalker(node, 4);
        for (let text = walker.nextNode(); text; text = walker.nextNode()) texts.push(text);
      }
    }
  }
  const reword = texts.filter((text) => text.isConnected && MOUSE_WORDING_TEST.test(text.data) && shownText(text, state.panel));
  if (!reword.length) return;
  state.observer.disconnect();
  for (const text of reword) text.data = touchWording(text.data);
  state.observer.observe(state.panel, OBSERVE);
}

/** Whether a change in a panel could add a term or remove a mark (cheap: it runs on every change). */
function mayMatter(record, touch) {
  if (record.type === "characterData") return HOLDS_TERM.test(record.target.data) || (touch && MOUSE_WORDING_TEST.test(record.target.data));
  if (record.type === "attributes") return HOLDS_TERM.test(record.target.textContent); // shown or hidden: its marks may move
  if (record.target.closest?.(".katex, svg, .uplot")) return false; // typeset math and drawings hold no marks
  for (const node of record.removedNodes) {
    if (node.nodeType === 1 && (node.classList.contains("term") || node.querySelector(".term"))) return true;
  }
  for (const node of record.addedNodes) {
    const text = node.nodeType === 3 ? node.data : node.nodeType === 1 ? node.textContent : "";
    if (text && (HOLDS_TERM.test(text) || (touch && MOUSE_WORDING_TEST.test(text)))) return true;
  }
  return false;
}

/**
 * The term whose popover is shown (`current`), whether a click pinned it open, and the popover's
 * showing, hiding and placing.
 */
function createShownTerm(doc, popover) {
  const win = doc.defaultView;
  let current = null;
  let currentPanel = null;
  let pinned = false;
  let hideTimer = null;

  function show(term, { pin = false } = {}) {
    win.clearTimeout(hideTimer);
    const entry = byId.get(term.dataset.term);
    if (!entry) return;
    if (current && current !== term) current.setAttribute("aria-expanded", "false");
    current = term;
    currentPanel = term.closest("section.panel");
    pinned = pin;
    term.setAttribute("aria-expanded", String(pin));
    popover.fill(entry);
    place();
  }
  function hide() {
    win.clearTimeout(hideTimer);
    if (current) current.setAttribute("aria-expanded", "false");
    current = null;
    pinned = false;
    popover.element.hidden = true;
  }
  function place() {
    if (current) placePopover(popover.element, current, doc);
  }

  return {
    get current() {
      return current;
    },
    get pinned() {
      return pinned;
    },
    show,
    hide,
    place,
    /** Keep the popover: a pending hide is called off. */
    keep() {
      win.clearTimeout(hideTimer);
    },
    /** Hide after a moment, unless the pointer or the focus has come to the term or its popover by then. */
    hideSoon() {
      win.clearTimeout(hideTimer);
      hideTimer = win.setTimeout(() => {
        if (!pinned && !popover.element.matches(":hover") && !popover.element.contains(doc.activeElement) && doc.activeElement !== current) hide();
      }, 300);
    },
    /** After a rescan: a term re-rendered away is followed to its new mark, or its popover hidden. */
    follow(states) {
      if (!current || current.isConnected) return;
      const state = states.find((s) => s.panel === currentPanel);
      const again = state?.marked.get(current.dataset.term);
      if (again) {
        current = again;
        place();
      } else {
        hide();
      }
    },
  };
}

/** Place `box` below `term` if it fits, else above; never over the term, always inside the viewport. */
function placePopover(box, term, doc) {
  const win = doc.defaultView;
  // The term's whole box: a term broken over two lines keeps both parts in view.
  const rect = term.getClientRects().length ? term.getBoundingClientRect() : null;
  const viewWidth = doc.documentElement.clientWidth;
  const viewHeight = win.innerHeight;
  if (!rect || rect.bottom < 0 || rect.top > viewHeight) {
    box.hidden = true; // out of view (on its way in, as a focused term scrolls): shown when it is back
    return;
  }
  const margin = 8;
  const gap = 6;
  box.style.maxHeight = "";
  box.style.left = "0px";
  box.style.top = "0px";
  box.style.visibility = "hidden";
  box.hidden = false;
  const width = box.offsetWidth;
  let height = box.offsetHeight;
  const below = viewHeight - margin - (rect.bottom + gap);
  const above = rect.top - gap - margin;
  let top;
  if (height <= below) top = rect.bottom + gap;
  else if (height <= above) top = rect.top - gap - height;
  else if (below >= above) {
    height = Math.max(below, 48);
    box.style.maxHeight = `${height}px`;
    top = rect.bottom + gap;
  } else {
    height = Math.max(above, 48);
    box.style.maxHeight = `${height}px`;
    top = rect.top - gap - height;
  }
  const left = Math.min(Math.max(margin, rect.left), Math.max(margin, viewWidth - margin - width));
  box.style.left = `${Math.round(left)}px`;
  box.style.top = `${Math.round(top)}px`;
  box.style.visibility = "";
}

/**
 * The page's listeners that show and hide a term's popover (pointer, focus, click, keys) and keep
 * it beside its term (scroll, resize). Returns the function that removes them.
 */
function listenForTerms(doc, shown, popover) {
  const win = doc.defaultView;
  const onPointerOver = (event) => {
    if (event.pointerType === "touch") return;
    const term = event.target.closest?.(".term");
    if (term && term.dataset.term) {
      if (term !== shown.current) shown.show(term);
      else shown.keep();
    } else if (popover.element.contains(event.target)) {
      shown.keep();
    }
  };
  const onPointerOut = (event) => {
    if (event.pointerType === "touch" || !shown.current || shown.pinned) return;
    const from = event.target;
    const to = event.relatedTarget;
    const inside = (node) => node && (shown.current.contains(node) || popover.element.contains(node));
    if (inside(from) && !inside(to)) shown.hideSoon();
  };
  const onFocusIn = (event) => {
    const term = event.target.closest?.(".term");
    if (term && term.dataset.term && term !== shown.current) shown.show(term);
  };
  const onFocusOut = (event) => {
    const current = shown.current;
    if (!current) return;
    const to = event.relatedTarget;
    if (to && (current.contains(to) || popover.element.contains(to))) return;
    if (popover.element.contains(event.target) || event.target === current) {
      // Focus left for elsewhere on the page: a pointer still over the popover keeps it.
      if (!to && popover.element.matches(":hover")) return;
      shown.hide();
    }
  };
  const onClick = (event) => {
    const term = event.target.closest?.(".term");
    if (term && term.dataset.term) {
      event.preventDefault(); // a term inside a <label> does not work its control
      if (term === shown.current && shown.pinned) shown.hide();
      else shown.show(term, { pin: true });
      return;
    }
    if (shown.current && !popover.element.contains(event.target)) shown.hide();
  };
  // A press outside the term and its popover closes it (on a touch screen too, where a tap on
  // plain text may neither move the focus nor send a click to the document).
  const onPointerDown = (event) => {
    if (!shown.current || event.target.closest?.(".term[data-term]") || popover.element.contains(event.target)) return;
    shown.hide();
  };
  const onKeyDown = (event) => termKeyDown(event, doc, shown, popover);
  // Space acts on release, as on a native button.
  const onKeyUp = (event) => {
    const term = event.target.closest?.(".term[data-term]");
    if (term && event.key === " ") term.click();
  };
  let placeFrame = 0;
  const onScroll = () => {
    if (!shown.current || placeFrame) return;
    placeFrame = win.requestAnimationFrame(() => {
      placeFrame = 0;
      shown.place();
    });
  };
  const listeners = [["pointerover", onPointerOver], ["pointerout", onPointerOut], ["focusin", onFocusIn], ["focusout", onFocusOut],
    ["click", onClick], ["pointerdown", onPointerDown], ["keydown", onKeyDown], ["keyup", onKeyUp]];
  for (const [type, listener] of listeners) doc.addEventListener(type, listener);
  win.addEventListener("scroll", onScroll, { capture: true, passive: true });
  win.addEventListener("resize", onScroll, { passive: true });
  return () => {
    for (const [type, listener] of listeners) doc.removeEventListener(type, listener);
    win.removeEventListener("scroll", onScroll, { capture: true });
    win.removeEventListener("resize", onScroll);
  };
}

/**
 * A key on a term or while its popover is shown: Enter and Space work the term as a button, Escape
 * closes the popover (the focus back on the term if it was inside), and Tab goes from a pinned term
 * to the popover's link and from the link on to what follows the term.
 */
function termKeyDown(event, doc, shown, popover) {
  const term = event.target.closest?.(".term[data-term]");
  if (term && (event.key === "Enter" || event.key === " ") && !event.repeat) {
    event.preventDefault(); // Space would scroll the page
    if (event.key === "Enter") term.click();
    return;
  }
  const current = shown.current;
  if (!current) return;
  if (event.key === "Escape") {
    const focusInside = popover.element.contains(doc.activeElement);
    shown.hide();
    if (focusInside) current.focus();
    return;
  }
  if (event.key !== "Tab") return;
  const link = popover.link();
  if (doc.activeElement === current && shown.pinned && link && !event.shiftKey) {
    event.preventDefault();
    link.focus();
  } else if (link && doc.activeElement === link) {
    event.preventDefault();
    if (event.shiftKey) {
      current.focus();
    } else {
      shown.hide();
      nextTabbable(current, doc)?.focus();
    }
  }
}

/**
 * The runs of text under `element` in document order: consecutive text nodes and inline elements
 * that hold only text, as one string with the nodes that make it up. On a touch screen the
 * instructions for a mouse in those text nodes are rewritten on the way.
 */
function collectRuns(element, runs, touch) {
  let run = null;
  for (let child = element.firstChild; child; child = child.nextSibling) {
    if (child.nodeType === 3) {
      if (touch && MOUSE_WORDING_TEST.test(child.data)) child.data = touchWording(child.data);
      if (!run) runs.push(run = { parent: element, text: "", segments: [] });
      run.segments.push({ node: child, from: run.text.length, to: run.text.length + child.data.length, text: true });
      run.text += child.data;
    } else if (child.nodeType === 1) {
      if (excluded(child)) {
        run = null;
      } else if (child.tagName === "DETAILS" && !child.open) {
        run = null; // a closed <details> shows only its summary, and a summary is a control
        if (touch && MOUSE_WORDING_TEST.test(child.textContent)) rewordTree(child);
      } else if (INLINE_TAGS.has(child.tagName) && child.childElementCount === 0) {
        if (touch && MOUSE_WORDING_TEST.test(child.textContent)) child.textContent = touchWording(child.textContent);
        if (!run) runs.push(run = { parent: element, text: "", segments: [] });
        const text = (child.tagName === "SUB" ? "_" : "") + child.textContent;
        run.segments.push({ node: child, from: run.text.length, to: run.text.length + text.length, text: false });
        run.text += text;
      } else {
        run = null;
        collectRuns(child, runs, touch);
      }
    }
  }
}

/** Whether a text node is part of the panel's prose (not in a control, math, a drawing …); a closed <details> counts. */
function shownText(node, panel) {
  for (let element = node.parentElement; element && element !== panel; element = element.parentElement) {
    if (excluded(element)) return false;
  }
  return true;
}

/** Reword the instructions for a mouse under `element` (a closed <details>: its text is shown once opened). */
function rewordTree(element) {
  const walker = element.ownerDocument.createTreeWalker(element, 4);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    if (MOUSE_WORDING_TEST.test(node.data) && shownText(node, element)) node.data = touchWording(node.data);
  }
}

function touchWording(text) {
  let result = text;
  for (const [mouse, touchText] of TOUCH_WORDING) result = result.split(mouse).join(touchText);
  for (const [pattern, replacement] of TOUCH_WORDS) result = result.replace(pattern, replacement);
  return result;
}

/** Back to the mouse's sentences (when a touch screen gives way to a mouse). */
function restoreMouseWording(panel) {
  const walker = panel.ownerDocument.createTreeWalker(panel, 4);
  for (let node = walker.nextNode(); node; node = walker.nextNode()) {
    if (!TOUCH_WORDING_TEST.test(node.data)) continue;
    let text = node.data;
    for (const [mouse, touchText] of TOUCH_WORDING) text = text.split(touchText).join(mouse);
    node.data = text;
  }
}

/** Take a mark away, leaving its words. */
function unwrap(mark) {
  mark.replaceWith(...mark.childNodes);
}

/** Where [start, end) of a run lies in its nodes: inside text nodes or on an inline element's edges. */
function locate(run, start, end) {
  const first = run.segments.find((s) => start >= s.from && start < s.to);
  const last = run.segments.find((s) => end > s.from && end <= s.to);
  if (!first || !last) return null;
  if (!first.text && start !== first.from) return null;
  if (!last.text && end !== last.to) return null;
  return { parent: run.parent, first, last, startOffset: start - first.from, endOffset: end - last.from };
}

/** Wrap a located term in its mark. */
function wrap({ parent, first, last, startOffset, endOffset }, entry, doc) {
  if (last.text && endOffset < last.node.data.length) last.node.splitText(endOffset);
  let startNode = first.node;
  let endNode = last.node;
  if (first.text && startOffset > 0) {
    startNode = first.node.splitText(startOffset);
    if (first === last) endNode = startNode;
  }
  // A span with the button role rather than a <button>: a button is laid out as an inline block,
  // so a term of several words could not break across lines with the text around it.
  const mark = doc.createElement("span");
  mark.className = "term";
  mark.tabIndex = 0;
  mark.setAttribute("role", "button");
  mark.dataset.term = entry.id;
  mark.setAttribute("aria-describedby", descriptionId(entry));
  mark.setAttribute("aria-expanded", "false");
  parent.insertBefore(mark, startNode);
  for (let node = startNode; node;) {
    const next = node.nextSibling;
    mark.append(node);
    if (node === endNode) break;
    node = next;
  }
  return mark;
}

/** The next element after `node` that Tab would reach. */
function nextTabbable(node, doc) {
  for (const candidate of doc.querySelectorAll(TABBABLE)) {
    if (!(node.compareDocumentPosition(candidate) & 4) || node.contains(candidate)) continue;
    if (candidate.closest(".glossary-popover, [hidden], [inert]")) continue;
    if (candidate.getClientRects().length === 0) continue;
    return candidate;
  }
  return null;
}

/** The popover: one element for every term, filled with the term shown. */
function buildPopover(root, embed) {
  const title = el("p", { class: "glossary-popover-title" });
  const text = el("p", { class: "glossary-popover-text" });
  const link = embed ? null : el("a", { class: "glossary-popover-link", href: "#glossary" });
  const element = el("div", { class: "glossary-popover", id: "glossary-popover", hidden: true }, title, text, link);
  root.append(element);
  let shown = null;
  let onLink = () => {};
  link?.addEventListener("click", (event) => {
    if (event.button !== 0 || event.metaKey || event.ctrlKey || event.shiftKey || event.altKey) return;
    event.preventDefault();
    if (shown) onLink(shown);
  });
  return {
    element,
    link: () => link,
    onLink(callback) {
      onLink = callback;
    },
    fill(entry) {
      shown = entry;
      title.replaceChildren(...rich(entry.name));
      text.replaceChildren(...rich(entry.text));
      if (link) {
        link.href = `#${entryId(entry)}`;
        link.replaceChildren(...rich(entry.name.split(",")[0]), " in the glossary");
      }
    },
  };
}

/**
 * The Glossary section before the page's footer: every term alphabetically in a <dl>, each entry
 * with its id and, once marked, links to the panels that use it.
 */
function buildList(root) {
  const lede = el("p", { class: "lede" });
  const entries = new Map();
  const dl = el("dl", { class: "glossary-list" }, glossaryOrder().map((entry) => {
    const where = el("p", { class: "glossary-where", hidden: true });
    const item = el("div", { class: "glossary-entry", id: entryId(entry), tabindex: "-1" },
      el("dt", {}, rich(entry.name)), el("dd", {}, el("p", {}, rich(entry.text)), where));
    entries.set(entry.id, { item, where, panels: "" });
    return item;
  }));
  // The page's own section (index.html has it, so the navigation and the address can name it),
  // else one made before the footer.
  // The list folds (a page of terms is read one at a time, from a marked term); print opens it.
  const all = el("details", { class: "glossary-all" }, el("summary", {}, `All ${entries.size} terms, A to Z`), dl);
  addEventListener("beforeprint", () => { all.open = true; });
  let element = root.querySelector("section#glossary");
  if (element) {
    const header = element.querySelector(".panel-header") ?? element;
    header.querySelector(".lede")?.remove();
    header.append(lede);
    element.append(all);
  } else {
    element = el("section", { id: "glossary", class: "panel glossary", "aria-labelledby": "glossary-title" },
      el("header", { class: "panel-header" }, el("h2", { id: "glossary-title" }, "Glossary"), lede), all);
    const footer = root.querySelector("main#main > footer.site-footer, main#main footer.site-footer");
    if (footer) footer.before(element);
    else (root.querySelector("main#main") ?? root).append(element);
  }
  let highlighted = null;
  return {
    element,
    setTouch(touch) {
      lede.textContent = `The terms this page uses, in plain words. A dotted underline marks each where it first appears in a panel: ${touch ? "tap it" : "hover over it, focus it or click it"} to read what it means.`;
    },
    /** Bring an entry into view and give it the focus, so that Tab goes on from there. */
    focusEntry(entry) {
      const item = entries.get(entry.id)?.item;
      if (!item) return;
      all.open = true;
      highlighted?.classList.remove("glossary-current");
      highlighted = item;
      item.classList.add("glossary-current");
      item.focus({ preventScroll: true });
      keepInView(item);
    },
    /** Each entry's links to the panels where its term is marked, in the page's order. */
    update(states) {
      const used = new Map();
      for (const { panel, marked } of states) {
        if (!panel.id) continue;
        for (const id of marked.keys()) {
          if (!used.has(id)) used.set(id, []);
          used.get(id).push(panel);
        }
      }
      for (const [id, entry] of entries) {
        const panels = used.get(id) ?? [];
        const key = panels.map((p) => p.id).join(" ");
        if (key === entry.panels) continue;
        entry.panels = key;
        const links = panels.map((panel) => el("a", { href: `#${panel.id}` }, panelName(panel)));
        entry.where.replaceChildren(...(links.length ? ["On this page: ", ...links.flatMap((a, k) => (k ? [", ", a] : [a]))] : []));
        entry.where.hidden = links.length === 0;
      }
    },
  };
}

/** Text as nodes, a symbol's "_x" as a subscript (a_w, f_d, G_d, c_min) as the page sets them. */
function rich(text) {
  return text.split(/(?<=[A-Za-zΦ])_([A-Za-z0-9]+)/).map((part, k) => (k % 2 ? el("sub", {}, part) : part)).filter((part) => part !== "");
}

/**
 * Scroll to `target` and back to it whenever the page's height changes (panels above it mount as
 * the page scrolls past them), for 5 s at most or until the reader scrolls, types or touches.
 */
function keepInView(target) {
  const win = target.ownerDocument.defaultView;
  const events = ["wheel", "touchstart", "keydown", "pointerdown"];
  const go = () => target.scrollIntoView({ block: "center", behavior: "instant" });
  const watcher = new ResizeObserver(go);
  const stop = () => {
    watcher.disconnect();
    for (const type of events) win.removeEventListener(type, stop, true);
  };
  for (const type of events) win.addEventListener(type, stop, { capture: true, passive: true });
  watcher.observe(target.ownerDocument.body);
  win.setTimeout(stop, 5000);
  go();
}

/** A panel's name as its heading gives it. */
function panelName(panel) {
  return panel.querySelector("h2")?.textContent.trim() || panel.id;
}
