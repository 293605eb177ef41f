// A measured ride: a recorded vertical acceleration (a CSV file, the phone's own accelerometer, or
// the ready sample) evaluated as ISO 2631-1 asks, with an ISO 8041-1 weighting: the weighted
// series, its 1 s running RMS and MTVV, VDV, crest factor, peak and comfort band, the PSD and the
// one-third-octave bands; beside it the model's prediction for a chosen road class and speed, and
// what the record says about the car and the road (its bounce frequency and damping, the ISO 8608
// class that explains it at the speed driven). The record stays in the browser: it is in the
// figure's view, never in the link.
import { el, uid, dropZone } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { sig, fixed, formatNumber, kmhPerMps } from "../lib/format.js";
import { toCsv, download, parameterComment } from "../lib/csv.js";
import { ROAD_CLASSES, SPEED_KMH, SPEED_RULE } from "../lib/signals.js";
import { parseRecordCsv, RecordCsvError } from "../lib/record-csv.js";
import { fromDeviceMotionEvent, verticalAcceleration, DEFAULT_RATE_HZ } from "../lib/motion.js";
import { solverRefusal } from "../lib/messages.js";

export const id = "measured";
export const title = "A measured ride";
export const needs = ["modes", "measuredEvaluation", "measuredModel", "measuredEstimate"];
/** What this figure's own results are called in its error line. */
export const resultNames = { measuredEvaluation: "the evaluation of the record", measuredModel: "the model's ride on the chosen road", measuredEstimate: "the estimates from the record" };

/** The weightings of ISO 8041-1 the solver applies, and what each is for. */
const WEIGHTINGS = [
  ["Wk", "Wk (vertical, seated: ISO 2631-1)"],
  ["Wd", "Wd (horizontal)"],
  ["Wf", "Wf (motion sickness)"],
  ["none", "None (unweighted)"],
];
/** The ready record, and the element the single-file build carries it in (tools/dist.mjs). */
const SAMPLE_URL = new URL("../data/sample-ride.csv", import.meta.url);
const SAMPLE_ELEMENT = "fullcar-sample-ride";

function defaults(view) {
  view.speedKmh ??= 72;
  view.roadClass ??= "C";
  view.weighting ??= "Wk";
  view.column ??= 1;
  view.record ??= null; // { source, name, note, sampleRateHz, columns: [{ name, unit, values }], warnings }
  return view;
}

/** The samples the view evaluates: the chosen column of its record. */
function chosen(view) {
  const v = defaults(view);
  if (!v.record) return null;
  const column = Math.min(Math.max(1, v.column), v.record.columns.length);
  return { record: v.record, column, samples: v.record.columns[column - 1].values, sampleRateHz: v.record.sampleRateHz };
}

/** The band over which the model's RMS is compared with the record's: 0.5 Hz to Nyquist (at most 50 Hz). */
const comparisonBand = (sampleRateHz) => [0.5, Math.min(50, sampleRateHz / 2)];

/**
 * The record needs no car: evaluateVibration is a function of the solver module, and a new car
 * (or a link that changes only the speed or the class) keeps the last evaluation of the same
 * samples and weighting. The model's prediction and the estimates need the car. Each result
 * carries the record it was computed from, so the panel can keep the last good one when the
 * solver refuses a new one.
 */
export const computations = {
  measuredEvaluation: ({ solver, view, previous }) => {
    const c = chosen(view);
    if (!c) return null;
    if (previous && previous.record === c.record && previous.column === c.column && previous.evaluation.weighting === view.weighting) return previous;
    return { record: c.record, column: c.column, evaluation: solver.evaluateVibration(c.samples, { sampleRateHz: c.sampleRateHz, weighting: view.weighting }) };
  },
  measuredModel: ({ car, view, get }) => {
    const v = defaults(view);
    const measured = get("measuredEvaluation");
    const speedMps = v.speedKmh / kmhPerMps;
    if (!measured) return { spectrum: car.rideSpectrum({ roadClass: v.roadClass, speedMps }), grid: null };
    // On the record's own frequency bins (without 0 Hz), so that both PSDs share one axis.
    const grid = measured.evaluation.frequencyHz.slice(1);
    const spectrum = car.rideSpectrum({ roadClass: v.roadClass, speedMps, frequenciesHz: grid, bandHz: comparisonBand(measured.evaluation.sampleRateHz) });
    return { spectrum, grid: measured.evaluation.frequencyHz, record: measured.record };
  },
  measuredEstimate: ({ car, view }) => {
    const c = chosen(view);
    if (!c) return null;
    return { record: c.record, column: c.column, speedKmh: view.speedKmh, estimate: car.estimateRide(c.samples, { sampleRateHz: c.sampleRateHz, speedMps: view.speedKmh / kmhPerMps }) };
  },
};

/** The link keys this figure owns: the view, never the data. */
export const viewKeys = {
  measkmh: { rule: SPEED_RULE, get: (view) => view.speedKmh, set: (view, v) => { view.speedKmh = v; }, fallback: 72 },
  measclass: { rule: { values: ROAD_CLASSES }, get: (view) => view.roadClass, set: (view, v) => { view.roadClass = v; }, fallback: "C" },
  measw: { rule: { values: WEIGHTINGS.map(([w]) => w) }, get: (view) => view.weighting, set: (view, v) => { view.weighting = v; }, fallback: "Wk" },
  meascol: { rule: { number: true, min: 1, max: 3, integer: true }, get: (view) => view.column, set: (view, v) => { view.column = v; }, fallback: 1 },
};
/** The results whose refusals this panel shows at its own fields. */
export const reportsErrors = ["measuredEvaluation", "measuredModel", "measuredEstimate"];

// ---------------------------------------------------------------- bringing a record in

/** A record from CSV text: the reader's result as the panel keeps it (throws RecordCsvError). */
export function recordFromCsv(text, { source, name }) {
  const parsed = parseRecordCsv(text);
  const first = text.replace(/^\uFEFF/, "").split(/\r\n|\n|\r/, 1)[0];
  return {
    source,
    name,
    note: /^\s*#/.test(first) ? first.replace(/^\s*#\s*/, "") : "",
    sampleRateHz: parsed.sampleRateHz,
    columns: parsed.columns,
    warnings: parsed.warnings,
  };
}

/** The ready sample record's text: from the single file's own copy, else from the site. */
async function sampleText() {
  const embedded = document.getElementById(SAMPLE_ELEMENT);
  if (embedded) return embedded.textContent;
  const response = await fetch(SAMPLE_URL);
  if (!response.ok) throw new Error(`the server answered ${response.status}`);
  return response.text();
}

/** "“name” (…)": how the panel names a record in its sentences. */
function recordName(record) {
  if (!record) return "no record";
  if (record.source === "sample") return "the sample record";
  if (record.source === "phone") return "the phone's recording";
  return `“${record.name}”`;
}

/** A refusal of the solver as a sentence about the record, and the line of the record box it belongs to. */
function refusalOf(record, info) {
  const field = info?.field ?? "";
  const name = recordName(record);
  const index = /^samples\[(\d+)\]$/.exec(field);
  if (index) {
    const i = Number(index[1]);
    return { at: "samples", text: `The solver refused ${name}: sample ${i + 1} (at ${formatNumber(i / record.sampleRateHz, 4)} s) is ${info.value}, and every sample must be a finite acceleration.` };
  }
  if (field === "samples") return { at: "samples", text: `The solver refused ${name}: it has ${info.value}, and it needs ${info.expected}.` };
  if (field === "sampleRateHz" || field === "timeStep") return { at: "rate", text: `The solver refused ${name}: its sample rate is ${formatNumber(record.sampleRateHz, 4)} Hz, and it needs ${info.expected}.` };
  return { at: "general", text: `The solver refused ${name}. ${info ? solverRefusal(info) : "It could not be evaluated."}` };
}

/** Why the estimates could not be read from a record the evaluation took, as a sentence. */
function estimateRefusal(record, view, info) {
  const why = info?.field === "samples" && info.expected ? `it needs ${info.expected} (here: ${info.value})` : info ? solverRefusal(info).replace(/\.$/, "") : "the solver refused it";
  return `The estimates could not be read from ${recordName(record)} at ${fixed(view.speedKmh, 0)} km/h: ${why}. The evaluation above does not need them.`;
}

/** The record box: the file input and drop zone, the sample, what the record is, and refusals at their lines. */
function recordPart(ctx, accept, readFailed) {
  const inputId = uid("measfile");
  const file = el("input", { type: "file", id: inputId, accept: ".csv,.txt,.tsv,text/csv,text/plain", "aria-describedby": `${inputId}-error` });
  const sampleButton = el("button", { type: "button" }, "Load the sample record");
  const readError = el("p", { class: "field-error", id: `${inputId}-error`, role: "alert" });
  const description = el("p", { class: "measured-record" });
  const lines = { samples: el("span", { class: "field-error", role: "alert" }), rate: el("span", { class: "field-error", role: "alert" }), general: el("span", { class: "field-error", role: "alert" }) };
  const samplesLine = el("span");
  const rateLine = el("span");
  const provenance = el("p", { class: "note" });
  const warnings = el("ul", { class: "warnings" });
  const drop = el("div", { class: "measured-drop" },
    el("label", { for: inputId }, "Drop a CSV file here or choose one"), file, sampleButton, readError,
    el("p", { class: "note" }, "A time column (s) and one to three acceleration columns (m/s², g or mg), or one column with its sample rate stated (# sample rate: 100 Hz). The file is read here in your browser; it is not sent anywhere."));

  async function readFile(chosenFile) {
    if (!chosenFile) return;
    try {
      accept(recordFromCsv(await chosenFile.text(), { source: "file", name: chosenFile.name }));
    } catch (error) {
      const where = error instanceof RecordCsvError ? error.message : String(error?.message ?? error);
      readFailed(); // only this message stands: an earlier refusal is no longer news
      readError.textContent = `“${chosenFile.name}” could not be read: ${where}. The panel keeps ${recordName(ctx.view.record)}.`;
    }
  }
  async function loadSample() {
    try {
      accept(recordFromCsv(await sampleText(), { source: "sample", name: "sample-ride.csv" }));
    } catch (error) {
      readFailed();
      readError.textContent = `The sample record could not be loaded (${error?.message ?? error}); choose a CSV file instead.`;
    }
  }
  file.addEventListener("change", async () => {
    await readFile(file.files?.[0]);
    file.value = ""; // so that the same file, corrected, can be chosen again
  });
  sampleButton.addEventListener("click", loadSample);
  dropZone(drop, readFile);
  const box = el("div", { class: "measured-source" }, drop,
    el("div", { class: "measured-about" }, description,
      el("p", { class: "measured-lines" }, samplesLine, lines.samples, el("br"), rateLine, lines.rate, lines.general), provenance, warnings));
  return {
    box,
    readFile,
    loadSample,
    /** What the record in use is. */
    show(record, column) {
      if (!record) {
        description.textContent = "No record yet.";
        return;
      }
      const values = record.columns[column - 1].values;
      description.textContent = `Showing ${recordName(record)}${record.columns.length > 1 ? `, column ${column} of ${record.columns.length} (“${record.columns[column - 1].name}”)` : ""}.`;
      samplesLine.textContent = `Samples: ${values.length}, ${formatNumber(values.length / record.sampleRateHz, 4)} s.`;
      rateLine.textContent = `Sample rate: ${formatNumber(record.sampleRateHz, 4)} Hz.`;
      provenance.textContent = record.source === "sample"
        ? `This record was not measured: it was made by the model, the paper's car driven over a generated road, plus noise. Its first line: ${record.note}`
        : record.source === "phone" ? "Recorded by this device's accelerometer: the vertical from the gravity direction, gravity removed." : "";
      warnings.replaceChildren(...record.warnings.map((w) => el("li", {}, `The reader assumed: ${w}.`)));
    },
    /** A record came in: the last read error no longer applies. */
    clearReadError() {
      readError.textContent = "";
    },
    /** A refusal at its line ("samples", "rate" or "general"), or none. */
    refuse(refusal) {
      for (const [at, line] of Object.entries(lines)) line.textContent = refusal?.at === at ? ` ${refusal.text} The panel keeps the record it shows.` : "";
    },
  };
}

// ---------------------------------------------------------------- the phone

/** The live level: the RMS over the last second of the vertical with a slowly tracked gravity removed. */
function levelMeter(rateHz = DEFAULT_RATE_HZ) {
  const ring = new Float64Array(rateHz);
  let count = 0;
  let g = null;
  return {
    add({ x, y, z }) {
      if (![x, y, z].every(Number.isFinite)) return;
      const a = [x, y, z];
      g = g ? g.map((gi, i) => gi + 0.01 * (a[i] - gi)) : a; // about 1 s at 100 readings per second
      const norm = Math.hypot(...g);
      const vertical = norm > 0 ? a.reduce((s, ai, i) => s + (ai - g[i]) * g[i], 0) / norm : 0;
      ring[count % ring.length] = vertical;
      count += 1;
    },
    rms() {
      const n = Math.min(count, ring.length);
      let s = 0;
      for (let k = 0; k < n; k += 1) s += ring[k] * ring[k];
      return n ? Math.sqrt(s / n) : 0;
    },
  };
}

/** Record a drive with this device's accelerometer; on stop, the vertical becomes the record. */
function phonePart(accept) {
  const start = el("button", { type: "button" }, "Record a drive");
  const stop = el("button", { type: "button", disabled: true }, "Stop");
  const save = el("button", { type: "button", disabled: true }, "Save as CSV");
  const meterId = uid("measmeter");
  const meter = el("meter", { id: meterId, min: 0, max: 3, low: 0.315, high: 1, optimum: 0, value: 0 });
  const level = el("span", { class: "measured-level" }, "—");
  const elapsed = el("span", { class: "measured-elapsed" }, "0.0 s");
  const status = el("p", { class: "note", role: "status" });
  const secure = globalThis.isSecureContext !== false;
  const supported = typeof globalThis.DeviceMotionEvent === "function";
  const why = !secure
    ? `Recording needs a secure page: this one was opened over plain http from ${location.host}, and a browser gives the motion sensor only to https pages and to localhost. Open the page over https, or from localhost on this device, to record.`
    : !supported ? "This browser has no motion sensor interface (DeviceMotionEvent), so it cannot record a drive; a CSV file still works." : "";
  start.disabled = Boolean(why);
  status.textContent = why;
  let samples = [];
  let meterState = null;
  let startedAt = 0;
  let timer = null;
  let lastRecording = null;
  const listener = (event) => {
    const sample = fromDeviceMotionEvent(event);
    // A browser without the sensor fires one event whose readings are all null: it is no reading.
    if (![sample.x, sample.y, sample.z].every(Number.isFinite)) return;
    samples.push(sample);
    meterState.add(sample);
  };
  const tick = () => {
    const seconds = (performance.now() - startedAt) / 1000;
    elapsed.textContent = `${fixed(seconds, 1)} s, ${samples.length} readings`;
    const rms = meterState.rms();
    meter.value = Math.min(3, rms);
    level.textContent = `${sig(rms, 2)} m/s²`;
    if (seconds > 3 && samples.length === 0) status.textContent = "No motion readings have arrived: this device may have no accelerometer, or the browser withholds it.";
  };
  function finish() {
    if (!timer) return;
    removeEventListener("devicemotion", listener);
    clearInterval(timer);
    timer = null;
    start.disabled = false;
    stop.disabled = true;
  }
  start.addEventListener("click", async () => {
    // iOS asks the user once, and only from a tap: the sensor is not read before this.
    if (typeof DeviceMotionEvent.requestPermission === "function") {
      let answer = "denied";
      try {
        answer = await DeviceMotionEvent.requestPermission();
      } catch { /* refused without asking: treated as denied */ }
      if (answer !== "granted") {
        status.textContent = "Motion access was not granted, so nothing was recorded. Allow motion and orientation access for this site in the browser's settings, then try again.";
        return;
      }
    }
    samples = [];
    meterState = levelMeter();
    startedAt = performance.now();
    addEventListener("devicemotion", listener);
    timer = setInterval(tick, 200);
    start.disabled = true;
    stop.disabled = false;
    status.textContent = "Recording. Keep this page open and the phone still against the car (flat on the floor or the seat); press Stop when you have driven at a steady speed.";
  });
  stop.addEventListener("click", () => {
    finish();
    tick();
    const motion = verticalAcceleration(samples);
    if (motion.vertical.length < 2) {
      status.textContent = "The recording holds no usable readings, so there is nothing to evaluate; the panel keeps the record it shows.";
      return;
    }
    lastRecording = motion;
    save.disabled = false;
    status.textContent = `Recorded ${fixed(motion.vertical.length / motion.sampleRateHz, 1)} s at ${motion.sampleRateHz} Hz (gravity ${sig(motion.gravity, 4)} m/s²${motion.dropped ? `, ${motion.dropped} readings without all three axes left out` : ""}). Enter the speed you drove for the estimates.`;
    accept({ source: "phone", name: "phone recording", note: "", sampleRateHz: motion.sampleRateHz, columns: [{ name: "vertical acceleration", unit: "m/s²", values: motion.vertical }], warnings: [] });
  });
  save.addEventListener("click", () => {
    if (!lastRecording) return;
    download("fullcar-phone-recording.csv", toCsv([{ name: "time_s", values: lastRecording.time }, { name: "acceleration_m_s2", values: lastRecording.vertical }],
      [`Vertical acceleration recorded by a phone's accelerometer, gravity removed (mean ${lastRecording.gravity} m/s^2), resampled to ${lastRecording.sampleRateHz} Hz`, `sample rate: ${lastRecording.sampleRateHz} Hz`]));
  });
  const box = el("div", { class: "measured-phone" },
    el("h3", {}, "Record with this phone"),
    el("div", { class: "toolbar" }, start, stop, save),
    el("div", { class: "toolbar" }, el("label", { for: meterId }, "Level (RMS, last second)"), meter, level, el("span", { "aria-hidden": "true" }, "·"), elapsed),
    status);
  return { box, destroy: finish };
}

// ---------------------------------------------------------------- the view's settings

/** Speed, road class, weighting and column. */
function settingsPart(ctx) {
  const speedId = uid("measkmh");
  const speed = el("input", { type: "number", id: speedId, min: SPEED_KMH.min, max: SPEED_KMH.max, step: "any", "aria-describedby": `${speedId}-error` });
  const speedError = el("span", { class: "field-error", id: `${speedId}-error`, role: "alert" });
  speed.addEventListener("change", () => {
    const value = speed.value.trim() === "" ? NaN : Number(speed.value);
    if (!(value >= SPEED_KMH.min && value <= SPEED_KMH.max)) {
      speedError.textContent = `The speed must be a number from ${SPEED_KMH.min} to ${SPEED_KMH.max} km/h; the panel keeps ${ctx.view.speedKmh} km/h.`;
      speed.setAttribute("aria-invalid", "true");
      return;
    }
    speedError.textContent = "";
    speed.setAttribute("aria-invalid", "false");
    ctx.setView({ speedKmh: value });
  });
  const select = (label, options, key, parse = (v) => v) => {
    const selectId = uid("meas");
    const s = el("select", { id: selectId }, options.map(([value, text]) => el("option", { value }, text)));
    s.addEventListener("change", () => ctx.setView({ [key]: parse(s.value) }));
    return { box: el("div", { class: "control" }, el("label", { for: selectId }, label), s), s };
  };
  const roadClass = select("Road class for the model", ROAD_CLASSES.map((c) => [c, c]), "roadClass");
  const weighting = select("Weighting", WEIGHTINGS, "weighting");
  const column = select("Column", [], "column", Number);
  const box = el("div", { class: "controls" },
    el("div", { class: "control" }, el("label", { for: speedId }, "Speed driven (km/h)"), speed, speedError),
    roadClass.box, weighting.box, column.box);
  return {
    box,
    update(view, record) {
      if (document.activeElement !== speed && speed.getAttribute("aria-invalid") !== "true") speed.value = String(view.speedKmh);
      roadClass.s.value = view.roadClass;
      weighting.s.value = view.weighting;
      const names = record?.columns.map((c, i) => [String(i + 1), `${i + 1}: ${c.name}`]) ?? [];
      if (column.s.options.length !== names.length || names.some(([, t], i) => column.s.options[i].textContent !== t)) column.s.replaceChildren(...names.map(([value, text]) => el("option", { value }, text)));
      column.box.hidden = names.length < 2;
      column.s.value = String(Math.min(view.column, names.length || 1));
    },
  };
}

// ---------------------------------------------------------------- plots and tables

function card(heading, sub) {
  return el("div", { class: "plot-card" }, el("h3", {}, heading, sub ? el("span", { class: "sub" }, sub) : null));
}

/** A time axis for a record, made once per record. */
const timeAxes = new WeakMap();
function timeOf(values, rateHz) {
  if (!timeAxes.has(values)) timeAxes.set(values, Float64Array.from(values, (_, k) => k / rateHz));
  return timeAxes.get(values);
}

/** The one-third-octave bands as the outline of bars: up the low edge, across, down the high edge. */
function bandOutline(bands) {
  const x = [];
  const y = [];
  for (const band of bands) {
    const low = Math.max(band.lowHz, x.at(-1) ?? 0);
    x.push(low, low, band.highHz, band.highHz);
    y.push(0, band.rms, band.rms, 0);
  }
  return [x, y];
}

/** The panel's four plots: the weighted series, the running RMS, the PSDs and the bands. */
function plotsPart(parent) {
  const timeGrid = el("div", { class: "plot-grid" });
  const spectrumGrid = el("div", { class: "plot-grid" });
  const cards = { weighted: card("Weighted acceleration", "a_w(t), m/s²"), running: card("Running RMS", "1 s linear integration"), psd: card("Power spectral density", "the record beside the model"), bands: card("One-third-octave bands", "weighted RMS per band, m/s²") };
  timeGrid.append(cards.weighted, cards.running);
  const runningSub = cards.running.querySelector(".sub");
  spectrumGrid.append(cards.psd, cards.bands);
  parent.append(timeGrid, spectrumGrid);
  const time = { height: 200, xLabel: "time (s)", xFormat: (v) => `${fixed(v, 2)} s` };
  const plots = {
    weighted: createPlot(cards.weighted, { ...time, yLabel: "m/s²", series: [{ key: "aw", label: "a_w", color: "--c-body", width: 1 }], ariaLabel: "Weighted acceleration against time" }),
    running: createPlot(cards.running, { ...time, yLabel: "m/s²", yZero: true, series: [{ key: "r", label: "running RMS", color: "--c-pitch" }, { key: "a", label: "RMS over the record", color: "--fg-muted", dash: [4, 4] }], ariaLabel: "Running RMS against time" }),
    psd: null,
    bands: createPlot(cards.bands, { height: 220, xLog: true, yZero: true, xLabel: "frequency (Hz)", xFormat: (v) => `${sig(v, 3)} Hz`, yLabel: "m/s²", series: [{ key: "b", label: "band RMS", color: "--c-body" }], ariaLabel: "Weighted RMS in each one-third-octave band" }),
  };
  let psdKind = null;
  let drawn = null; // the evaluation the time plots and the bands show: a new car changes only the model's lines
  return {
    draw({ evaluation, model, estimate, view, modes }) {
      const rate = evaluation.sampleRateHz;
      if (evaluation !== drawn) {
        drawn = evaluation;
        const t = timeOf(evaluation.weighted, rate);
        plots.weighted.update({ data: [t, evaluation.weighted] });
        let at = 0;
        for (let k = 1; k < evaluation.runningRms.length; k += 1) if (evaluation.runningRms[k] > evaluation.runningRms[at]) at = k;
        plots.running.update({ data: [t, evaluation.runningRms, t.map(() => evaluation.rms)], markers: [{ x: at / rate, label: "MTVV", color: "--c-pitch" }] });
        runningSub.textContent = `1 s linear integration; its largest value, the MTVV, ${sig(evaluation.mtvv, 3)} m/s² at ${fixed(at / rate, 1)} s, is marked`;
        plots.bands.update({ data: bandOutline(evaluation.thirdOctave) });
      }
      const weighted = evaluation.weighting !== "none";
      const onGrid = model?.grid && model.grid.length === evaluation.frequencyHz.length;
      const series = [
        { key: "record", label: "record", color: "--fg-muted", values: evaluation.recordPsd },
        ...(weighted ? [{ key: "weighted", label: `record, ${evaluation.weighting}`, color: "--c-body", values: evaluation.psd }] : []),
        ...(onGrid ? [{ key: "model", label: `model, class ${view.roadClass} at ${fixed(view.speedKmh, 0)} km/h`, color: "--c-front", values: [0, ...model.spectrum.psd.bodyAcceleration] }] : []),
        ...(estimate && estimate.frequencyHz.length === evaluation.frequencyHz.length ? [{ key: "fit", label: `model, fitted class ${estimate.road.roadClass}`, color: "--c-rear", dash: [5, 4], values: estimate.modelPsd }] : []),
      ];
      const kind = series.map((s) => s.label).join("|");
      if (kind !== psdKind) {
        plots.psd?.destroy();
        plots.psd = createPlot(cards.psd, { height: 220, xLog: true, yLog: true, xLabel: "frequency (Hz)", xFormat: (v) => `${sig(v, 3)} Hz`, yLabel: "(m/s²)²/Hz", series: series.map(({ values, ...s }) => s), ariaLabel: "Acceleration PSD of the record and of the model against frequency" });
        psdKind = kind;
      }
      const markers = (modes ?? []).filter((m) => m.group === 1 && m.frequencyHz < rate / 2).map((m) => ({ x: m.frequencyHz, label: m.id, color: `--group${m.group}` }));
      // Without the 0 Hz bin, which a logarithmic axis cannot place.
      plots.psd.update({ data: [evaluation.frequencyHz.subarray(1), ...series.map((s) => s.values.slice(1))], markers });
    },
    destroy() {
      for (const plot of Object.values(plots)) plot?.destroy();
    },
  };
}

/** A table cell holding a number: its text, and its exact value for a reader who checks it. */
const valueCell = (value, text) => el("td", { dataset: Number.isFinite(value) ? { value: String(value) } : {} }, text);

/** The ISO 2631-1 measures of the record, beside the model's on the chosen road. */
function measuresTable(evaluation, model, view) {
  const w = evaluation.weighting;
  const rms = model?.spectrum.rms;
  const modelRms = w === "Wk" ? rms?.weightedBodyAcceleration : w === "none" ? rms?.bodyAcceleration : undefined;
  const seated = rms?.weightedSeatAcceleration !== undefined;
  const row = (key, label, value, text, modelCell) => el("tr", { dataset: { measure: key } }, el("th", { scope: "row" }, label), valueCell(value, text), modelCell ?? el("td", {}, "—"));
  const band = (text) => el("span", { class: "comfort-band" }, text ?? "—");
  return el("table", { class: "data wrap measured-measures" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, `ISO 2631-1 measures of the record (${w === "none" ? "unweighted" : `${w}-weighted`}), beside the model's body acceleration at G₃ on a class ${view.roadClass} road at ${fixed(view.speedKmh, 0)} km/h`),
    el("thead", {}, el("tr", {}, ...["Measure", "This record", "The model"].map((h) => el("th", { scope: "col" }, h)))),
    el("tbody", {},
      row("rms", w === "none" ? "RMS acceleration" : ["Weighted RMS acceleration a", el("sub", {}, "w")], evaluation.rms, `${sig(evaluation.rms, 3)} m/s²`,
        valueCell(modelRms, modelRms === undefined ? "— (the model gives Wk-weighted and unweighted values)" : `${sig(modelRms, 3)} m/s²`)),
      row("vdv", "Vibration dose value VDV", evaluation.vdv, `${sig(evaluation.vdv, 3)} m/s¹·⁷⁵`),
      row("mtvv", "Largest 1 s running RMS (MTVV)", evaluation.mtvv, `${sig(evaluation.mtvv, 3)} m/s²`),
      row("crest", "Crest factor (peak ÷ RMS)", evaluation.crestFactor, evaluation.crestFactor === null ? "—" : sig(evaluation.crestFactor, 3)),
      row("peak", ["Peak |a", el("sub", {}, w === "none" ? "" : "w"), "|"], evaluation.peak, `${sig(evaluation.peak, 3)} m/s²`),
      el("tr", { dataset: { measure: "comfort" } }, el("th", { scope: "row" }, "ISO 2631-1 comfort band (annex C)"),
        el("td", {}, evaluation.comfort ? band(evaluation.comfort) : "— (the bands are for Wk)"),
        el("td", {}, w === "Wk" && !seated && model ? band(model.spectrum.comfort) : "—"))));
}

/** What the record says beside the model: the bounce and the road class. */
function estimatesTable(estimate, modes, view) {
  const { bounce, road } = estimate;
  const label = modes?.find((m) => m.id === bounce.model.mode)?.label ?? bounce.model.mode;
  const micro = (v) => sig(v * 1e6, 3);
  const row = (key, labelText, value, text, modelText) => el("tr", { dataset: { estimate: key } }, el("th", { scope: "row" }, labelText), valueCell(value, text), el("td", {}, modelText));
  return el("table", { class: "data wrap measured-estimates" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, `Read from the record's PSD at ${fixed(estimate.speedKmh ?? view.speedKmh, 0)} km/h, with one standard uncertainty (statistical only)`),
    el("thead", {}, el("tr", {}, ...["Estimate", "From the record", "The model"].map((h) => el("th", { scope: "col" }, h)))),
    el("tbody", {},
      row("frequency", "Body bounce frequency", bounce.frequencyHz, `${sig(bounce.frequencyHz, 3)} ± ${sig(bounce.frequencyUncertaintyHz, 2)} Hz`, `${sig(bounce.model.frequencyHz, 3)} Hz (${label})`),
      row("damping", "Bounce damping ratio ζ", bounce.dampingRatio, `${fixed(bounce.dampingRatio, 3)} ± ${fixed(bounce.dampingRatioUncertainty, 3)}`, fixed(bounce.model.dampingRatio, 3)),
      row("road", ["Road roughness G", el("sub", {}, "d"), "(n₀)"], road.gd0, `${micro(road.gd0)} ± ${micro(road.gd0Uncertainty)} ×10⁻⁶ m³`, `class ${view.roadClass} chosen`),
      row("class", "ISO 8608 road class", null, `${road.roadClass}${road.classRange[0] !== road.classRange[1] ? ` (${road.classRange[0]} to ${road.classRange[1]} within 2σ)` : ""}`, "")));
}

/** CSV of the evaluation: the series, and the spectra with the bands. */
function exportCsv(kind, evaluation, estimate, model, ctx) {
  const view = ctx.view;
  const comments = [`${evaluation.weighting} evaluation of ${recordName(view.record)}: a_w = ${evaluation.rms} m/s2, VDV = ${evaluation.vdv} m/s^1.75, MTVV = ${evaluation.mtvv} m/s2, crest factor = ${evaluation.crestFactor}, peak = ${evaluation.peak} m/s2, comfort = ${evaluation.comfort ?? "n/a"}`,
    ...(estimate ? [`estimates at ${view.speedKmh} km/h: bounce ${estimate.bounce.frequencyHz} +- ${estimate.bounce.frequencyUncertaintyHz} Hz, zeta ${estimate.bounce.dampingRatio} +- ${estimate.bounce.dampingRatioUncertainty}, Gd(n0) ${estimate.road.gd0} +- ${estimate.road.gd0Uncertainty} m^3, class ${estimate.road.roadClass}`] : []),
    parameterComment(ctx.params())];
  if (kind === "series") {
    download("fullcar-measured-series.csv", toCsv([{ name: "time_s", values: timeOf(evaluation.weighted, evaluation.sampleRateHz) }, { name: "weighted_m_s2", values: evaluation.weighted }, { name: "running_rms_m_s2", values: evaluation.runningRms }], comments));
    return;
  }
  const modelPsd = model?.grid && model.grid.length === evaluation.frequencyHz.length ? [NaN, ...model.spectrum.psd.bodyAcceleration] : [];
  download("fullcar-measured-spectra.csv", toCsv([
    { name: "frequency_Hz", values: evaluation.frequencyHz }, { name: "record_psd", values: evaluation.recordPsd }, { name: "weighted_psd", values: evaluation.psd },
    { name: `model_class_${view.roadClass}_psd`, values: modelPsd }, { name: "model_fitted_psd", values: estimate?.modelPsd ?? [] },
    { name: "band_centre_Hz", values: evaluation.thirdOctave.map((b) => b.centreHz) }, { name: "band_rms_m_s2", values: evaluation.thirdOctave.map((b) => b.rms) },
  ], comments));
}

// ---------------------------------------------------------------- the panel

/** Mount the panel. */
export function mount(container, ctx) {
  const view = defaults(ctx.view);
  const root = el("div", { class: "measured" });
  let refusal = null; // the last refusal of a new record, kept until the next record is accepted
  let last = {}; // the last good results, for the exports
  const accept = (record) => {
    refusal = null;
    records.clearReadError();
    ctx.setView({ record, column: Math.min(view.column, record.columns.length) });
  };
  const records = recordPart(ctx, accept, () => {
    refusal = null;
    records.refuse(null);
  });
  const phone = phonePart(accept);
  const settings = settingsPart(ctx);
  const message = el("p", { class: "figure-error", role: "alert" });
  const explain = el("p", { class: "note" },
    "ISO 2631-1 judges a ride by the weighted acceleration: the record is filtered by the weighting of ISO 8041-1 (Wk for vertical vibration of a seated person), ",
    "then its RMS a_w, its fourth-power dose VDV and the largest running RMS (MTVV) say how much vibration reached the body. Crest factors above 9 mean shocks, for which VDV is the better measure. ",
    "The model's line is what this car would feel on an ISO 8608 road of the chosen class at that speed; the estimates read the car's bounce and the road's roughness from the record itself.");
  const measuresHost = el("div", { class: "table-wrap" });
  const estimatesHost = el("div", { class: "table-wrap" });
  const useClass = el("button", { type: "button" }, "Use the fitted class for the model");
  const useClassBox = el("p", { hidden: true }, useClass);
  const csvSeries = el("button", { type: "button" }, "⬇ CSV (series)");
  const csvSpectra = el("button", { type: "button" }, "⬇ CSV (spectra and bands)");
  root.append(el("h3", {}, "The record"), records.box, phone.box, el("h3", {}, "Evaluation"), settings.box, explain, message, measuresHost);
  const plots = plotsPart(root);
  root.append(el("div", { class: "toolbar" }, csvSeries, csvSpectra), el("h3", {}, "What the record says about the car and the road"), estimatesHost, useClassBox);
  container.append(root);
  csvSeries.addEventListener("click", () => last.evaluation && exportCsv("series", last.evaluation, last.estimate, last.model, ctx));
  csvSpectra.addEventListener("click", () => last.evaluation && exportCsv("spectra", last.evaluation, last.estimate, last.model, ctx));
  useClass.addEventListener("click", () => last.estimate && ctx.setView({ roadClass: last.estimate.road.roadClass }));
  if (!view.record) records.loadSample();

  function update(results) {
    const measured = results.measuredEvaluation;
    // A new record the solver refuses: say so at its field and go back to the last good one.
    if (results.errors.measuredEvaluation && view.record && view.record !== measured?.record) {
      refusal = refusalOf(view.record, results.errorInfo.measuredEvaluation);
      ctx.setView({ record: measured?.record ?? null, column: measured?.column ?? 1 });
    }
    settings.update(view, measured?.record ?? null);
    records.refuse(refusal);
    records.show(measured?.record ?? null, measured?.column ?? 1);
    const model = results.measuredModel;
    const estimate = results.measuredEstimate?.record === measured?.record ? results.measuredEstimate : null;
    const modelFailed = results.errors.measuredModel && !results.errors.measuredEvaluation;
    message.textContent = modelFailed ? `The solver refused the model's road. ${solverRefusal(results.errorInfo.measuredModel)} The panel shows the last good result.` : "";
    if (!measured) {
      measuresHost.replaceChildren(el("p", { class: "note" }, "Load a record to evaluate it."));
      return;
    }
    last = { evaluation: measured.evaluation, estimate: estimate?.estimate ?? null, model };
    measuresHost.replaceChildren(measuresTable(measured.evaluation, model, view));
    plots.draw({ evaluation: measured.evaluation, model, estimate: estimate?.estimate ?? null, view, modes: results.modes });
    const estimateFailed = results.errors.measuredEstimate && !results.errors.measuredEvaluation;
    estimatesHost.replaceChildren(estimateFailed ? el("p", { class: "figure-error" }, estimateRefusal(measured.record, view, results.errorInfo.measuredEstimate))
      : estimate ? estimatesTable({ ...estimate.estimate, speedKmh: estimate.speedKmh }, results.modes, view) : el("p", { class: "note" }, "The estimates follow."));
    useClassBox.hidden = !estimate || estimate.estimate.road.roadClass === view.roadClass;
  }

  return {
    update,
    destroy() {
      phone.destroy();
      plots.destroy();
      root.remove();
    },
  };
}
