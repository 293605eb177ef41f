// Real roads: a road profile (the ready one, generated, or a file of a measured one) drawn, rated
// and driven. The ratings are the solver's roadAnalysis: each track's displacement PSD on ISO
// 8608's class bands with its fitted line and class, the IRI, and the two tracks' coherence beside
// the coherence model for this car's track width. Then the car drives over the profile at a chosen
// speed (transientResponse with road: { kind: "profile" }) and the panel gives its ride measures.
import { el, uid } from "../lib/dom.js";
import { createPlot } from "../lib/plot.js";
import { sig, fixed, formatNumber, kmhPerMps } from "../lib/format.js";
import { ensureProfile, onProfileChange, currentProfile, decimate, stretch } from "../lib/profiles.js";
import { profileSource } from "./profile-source.js";
import { solverRefusal } from "../lib/messages.js";

export const id = "profile";
export const title = "Real roads: a road profile rated and driven";
export const needs = ["profileRating", "profileDrive"];
/** What this figure's own results are called in its error line. */
export const resultNames = { profileRating: "the profile's ratings", profileDrive: "the drive over the profile" };
export const reportsErrors = ["profileRating", "profileDrive"];

/** The drive: at most this long (s), at this step (s), and at least this long once all four wheels are on the profile. */
const MAX_DRIVE = 60;
const STEP = 0.002;
const MIN_DRIVE = 1;
/** At most this many points per PSD curve drawn (a million-point profile has 65 536 bins). */
const PSD_POINTS = 1200;
const TRACK_CHOICES = [["both", "Both tracks as they are"], ["left", "Left track under both sides"], ["right", "Right track under both sides"]];

function defaults(view, model) {
  view.speedKmh ??= 72;
  view.tracks ??= "both";
  view.coherencePreset ??= model.info.roads.defaultCoherence;
  view.profile ??= currentProfile();
  return view;
}

/** The series the solver drives under the left and the right wheels for the view's choice. */
function drivenTracks(part, choice) {
  const right = part.right ?? part.left;
  if (choice === "left") return { left: part.left, right: part.left };
  if (choice === "right") return { left: right, right };
  return { left: part.left, right };
}

/** This figure's results: the profile's ratings (redone only for a new profile) and the drive over it. */
export const computations = {
  profileRating: Object.assign(({ solver, view, params, previous, model }) => {
    const { profile, coherencePreset } = defaults(view, model);
    if (!profile) return undefined; // the ready profile is still loading
    const rating = previous?.profileId === profile.id ? previous.rating
      : solver.roadAnalysis({ distance: profile.distance, left: profile.left, ...(profile.right ? { right: profile.right } : {}) });
    const trackWidth = 2 * params.B;
    const coherence = rating.coherence ? solver.trackCoherence({ wavenumber: rating.wavenumber, trackWidth, coherence: { preset: coherencePreset } }) : null;
    return { profileId: profile.id, rating, coherence, trackWidth, coherencePreset };
  }, { deferred: true }),
  profileDrive: ({ car, view, params, model }) => {
    const { profile, speedKmh, tracks } = defaults(view, model);
    if (!profile) return undefined;
    const speed = speedKmh / kmhPerMps;
    const wheelbase = params.L1 + params.L2;
    const available = (profile.length - wheelbase) / speed;
    if (!(available >= MIN_DRIVE)) {
      throw new Error(`this profile is ${sig(profile.length, 3)} m long, so at ${sig(speedKmh, 3)} km/h the car is on it with all four wheels for less than ${MIN_DRIVE} s; drive slower or use a longer profile`);
    }
    const duration = Math.floor(Math.min(MAX_DRIVE, available) / STEP) * STEP;
    const part = stretch(profile, 0, wheelbase + speed * duration);
    // The car starts on the profile: its rear wheels on the first point, its front wheels a wheelbase in.
    const run = car.transientResponse({
      duration, timeStep: STEP, method: "exact", outputs: ["staticTyreLoad", "tyreLoad"],
      road: { kind: "profile", distance: part.distance, ...drivenTracks(part, tracks), speed, start: -wheelbase / speed },
    });
    // A wheel lifts where its dynamic unloading exceeds its static load (the series are not kept).
    const lifts = model.wheels.map((w, i) => run.tyreLoad[`f${i + 1}`].some((f) => -f > run.staticTyreLoad[i]));
    return { ride: run.ride, warnings: run.warnings, staticTyreLoad: run.staticTyreLoad, lifts, duration, speedKmh, tracks, profileId: profile.id, distance: speed * duration, whole: duration < MAX_DRIVE };
  },
};

/** The link keys this figure owns (the profile's data are never in the link). */
export function viewKeys(model) {
  const presets = model.info.roads.coherencePresets.map((p) => p.class);
  return {
    profkmh: { rule: { number: true, min: 1, max: 720 }, get: (view) => view.speedKmh, set: (view, v) => { view.speedKmh = v; }, fallback: 72 },
    proftracks: { rule: { values: TRACK_CHOICES.map(([v]) => v) }, get: (view) => view.tracks, set: (view, v) => { view.tracks = v; }, fallback: "both" },
    profcoh: { rule: { values: presets }, get: (view) => view.coherencePreset, set: (view, v) => { view.coherencePreset = v; }, fallback: model.info.roads.defaultCoherence },
  };
}

/** Thin a PSD to at most `count` points by averaging over log-spaced bins (the drawn curve only). */
function thinLog(x, series, count) {
  if (x.length <= count) return [x, ...series];
  const lo = Math.log(x[0]);
  const span = Math.log(x[x.length - 1]) - lo;
  const sums = Array.from({ length: series.length + 1 }, () => new Float64Array(count));
  const counts = new Float64Array(count);
  for (let i = 0; i < x.length; i += 1) {
    const bin = Math.min(count - 1, Math.floor(((Math.log(x[i]) - lo) / span) * count));
    counts[bin] += 1;
    sums[0][bin] += Math.log(x[i]);
    series.forEach((s, k) => { sums[k + 1][bin] += s[i]; });
  }
  const kept = [...counts.keys()].filter((b) => counts[b] > 0);
  return sums.map((sum, k) => Float64Array.from(kept, (b) => (k === 0 ? Math.exp(sum[b] / counts[b]) : sum[b] / counts[b])));
}

/** The tracks of a rating that exist, with their colours (the model's wheels on that side). */
function tracksOf(rating, model) {
  return ["left", "right"].filter((side) => rating[side]).map((side) => ({ side, color: model.colour(model.wheelsWhere({ side })[0]) }));
}

/** The profile itself: its tracks against distance, drawn from at most a few thousand points. */
function profilePart(model) {
  const host = el("div", { class: "plot-card" }, el("h3", {}, "The profile", el("span", { class: "sub" }, "elevation of each track against distance")));
  let plot = null;
  let shape = null;
  let shown = null;
  return {
    node: host,
    update(profile) {
      if (!profile || profile === shown) return;
      shown = profile;
      const sides = ["left", "right"].filter((side) => profile[side]);
      if (sides.join() !== shape) {
        plot?.destroy();
        const series = sides.map((side) => ({ key: side, label: profile.right ? `${side} track` : "the one track", color: model.colour(model.wheelsWhere({ side })[0]), format: (v) => `${fixed(v, 1)} mm` }));
        plot = createPlot(host, { height: 200, xLabel: "distance (m)", yLabel: "elevation (mm)", xFormat: (v) => `${fixed(v, 1)} m`, series, ariaLabel: "Road profile: elevation against distance" });
        shape = sides.join();
      }
      const drawn = decimate(profile);
      plot.update({ data: [drawn.distance, ...sides.map((side) => Float64Array.from(drawn[side], (z) => z * 1000))] });
    },
    destroy: () => plot?.destroy(),
  };
}

/** The ratings: class, Gd(n0), waviness and IRI, one column per track (narrow enough for a phone). */
function ratingTable(rating, model) {
  const { n0 } = model.info.roads;
  const tracks = tracksOf(rating, model);
  const row = (label, key, format) => el("tr", {}, el("th", { scope: "row" }, label),
    ...tracks.map(({ side }) => el("td", { class: `profile-${key}`, dataset: { track: side } }, format(rating[side]))));
  return el("table", { class: "data wrap profile-ratings" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, "ISO 8608 and IRI ratings of each track"),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, "Measure"), ...tracks.map(({ side }) => el("th", { scope: "col" }, rating.right ? `${side} track` : "the one track")))),
    el("tbody", {},
      row("ISO 8608 class", "class", (t) => t.roadClass ?? "—"),
      row(`G_d(n₀) at n₀ = ${n0} cycles/m (10⁻⁶ m³)`, "gd0", (t) => (t.gd0 === null ? "—" : sig(t.gd0 * 1e6, 3))),
      row("Waviness w", "waviness", (t) => (t.waviness === null ? "—" : fixed(t.waviness, 2))),
      row("IRI (m/km)", "iri", (t) => (t.iri === null ? "—" : sig(t.iri, 4)))));
}

/** How the ratings were estimated, in a sentence. */
function ratingMethod(rating) {
  const fit = rating.fitRange ? `The ISO 8608 line is fitted over ${sig(rating.fitRange[0], 2)}–${sig(rating.fitRange[1], 3)} cycles/m, the part of the standard's range this profile covers; ` : "This profile is too short for an ISO 8608 fit; ";
  return `${fit}the PSD is estimated by Welch's method in segments of ${formatNumber(rating.segmentLength, 4)} m.`;
}

/** The displacement PSD of each track on ISO 8608's class bands, with the fitted lines. */
function spectrumPart(model) {
  const { classes, n0 } = model.info.roads;
  const host = el("div", { class: "plot-card" }, el("h3", {}, "Displacement PSD", el("span", { class: "sub" }, "each track's G_d(n) on ISO 8608's classes A–H, the fitted line dashed")));
  const bands = classes.map((c, i) => ({
    label: c.class,
    color: "--fg-muted",
    alpha: i % 2 ? 0.14 : 0.05,
    lower: (n) => c.lower * (n / n0) ** -model.info.roads.waviness,
    upper: (n) => c.upper * (n / n0) ** -model.info.roads.waviness,
  }));
  let plot = null;
  let shape = null;
  return {
    node: host,
    update(rating) {
      const tracks = tracksOf(rating, model);
      const key = tracks.map((t) => t.side).join();
      if (key !== shape) {
        plot?.destroy();
        const name = (side) => (rating.right ? `${side} track` : "the one track");
        const series = tracks.flatMap(({ side, color }) => [
          { key: side, label: name(side), color },
          { key: `${side}-fit`, label: `${name(side)}, ISO fit`, color, dash: [6, 4], width: 1.25 },
        ]);
        plot = createPlot(host, { height: 240, xLog: true, yLog: true, xLabel: "wavenumber n (cycles/m)", yLabel: "G_d(n) (m³)", xFormat: (v) => `${sig(v, 3)} cycles/m`, series, bands, ariaLabel: "Displacement PSD of the profile against wavenumber, on the ISO 8608 class bands" });
        shape = key;
      }
      const fit = (t) => Float64Array.from(rating.wavenumber, (n) => (t.gd0 !== null && rating.fitRange && n >= rating.fitRange[0] && n <= rating.fitRange[1] ? t.gd0 * (n / n0) ** -t.waviness : NaN));
      const curves = tracks.flatMap(({ side }) => [rating[side].psd, fit(rating[side])]);
      plot.update({ data: thinLog(rating.wavenumber, curves, PSD_POINTS) });
    },
    destroy: () => plot?.destroy(),
  };
}

/** The tracks' coherence against wavenumber, beside the coherence model for this car. */
function coherencePart(model, ctx) {
  const presetId = uid("profcoh");
  const select = el("select", { id: presetId }, model.info.roads.coherencePresets.map((p) => el("option", { value: p.class }, `class ${p.class} (Ω_p = ${p.omegaP} rad/m, p = ${p.p})`)));
  select.addEventListener("change", () => ctx.setView({ coherencePreset: select.value }));
  const host = el("div", { class: "plot-card" }, el("h3", {}, "Left and right", el("span", { class: "sub" }, "the tracks' coherence γ² against wavenumber, and the model's")));
  const controls = el("div", { class: "controls" }, el("div", { class: "control" }, el("label", { for: presetId }, "Coherence model (Chrono's preset)"), select));
  const note = el("p", { class: "note" });
  const single = el("p", { class: "note", hidden: true }, "This profile has one track, so there is no left–right coherence to show: the car gets the same road under both sides.");
  const plot = createPlot(host, {
    height: 220, xLog: true, yRange: [0, 1.05], xLabel: "wavenumber n (cycles/m)", yLabel: "coherence γ²", xFormat: (v) => `${sig(v, 3)} cycles/m`,
    series: [{ key: "estimate", label: "this profile", color: "--c-body" }, { key: "model", label: "model", color: "--c-pitch", dash: [6, 4] }],
    ariaLabel: "Coherence of the left and right tracks against wavenumber, with the model",
  });
  return {
    node: el("div", {}, host, controls, single, note),
    update(result, profile) {
      select.value = result.coherencePreset;
      const two = Boolean(result.rating.coherence);
      host.hidden = !two;
      controls.hidden = !two;
      single.hidden = two;
      if (!two) {
        note.textContent = "";
        return;
      }
      plot.update({ data: thinLog(result.rating.wavenumber, [result.rating.coherence, result.coherence.squared], PSD_POINTS) });
      note.textContent = "The coherence says how much of one track's roughness at a wavelength moves with the other's: 1 where both sides rise and fall together, 0 where they are unrelated. "
        + `Waves much longer than the track width lift both sides at once; short ones do not. The dashed line is Project Chrono's coherence model, class ${result.coherencePreset} preset, for this car's track width 2B = ${sig(result.trackWidth, 3)} m`
        + (profile?.origin === "ready" ? `; the generator made the ready profile with the class C preset for 1.5 m, so its estimate scatters about that line up to ${sig(model.info.roads.band[1], 3)} cycles/m. Beyond, the generated road has no roughness left, only its rounding to 0.1 mm, and the estimate means nothing.` : ".");
    },
    destroy: () => plot.destroy(),
  };
}

/** The drive: speed and tracks, then the ride measures of the run. */
function drivePart(ctx, view) {
  const speedId = uid("profkmh");
  const speed = el("input", { type: "number", id: speedId, min: 1, max: 720, step: "any", "aria-describedby": `${speedId}-error` });
  const slider = el("input", { type: "range", min: 10, max: 150, step: 1, "aria-label": "Speed (slider, 10 to 150 km/h)" });
  const speedError = el("span", { class: "field-error", id: `${speedId}-error`, role: "alert" });
  const setSpeed = (value, fromText) => {
    if (!(value >= 1 && value <= 720)) {
      speedError.textContent = `Speed must be a number from 1 to 720 km/h; the panel keeps ${view.speedKmh} km/h.`;
      return;
    }
    speedError.textContent = "";
    if (!fromText) speed.value = String(value);
    ctx.setView({ speedKmh: value });
  };
  speed.addEventListener("change", () => setSpeed(speed.value.trim() === "" ? NaN : Number(speed.value), true));
  slider.addEventListener("input", () => setSpeed(Number(slider.value), false));
  const trackButtons = TRACK_CHOICES.map(([value, label]) => {
    const button = el("button", { type: "button", "aria-pressed": "false" }, label);
    button.addEventListener("click", () => ctx.setView({ tracks: value }));
    return [value, button];
  });
  const tracksControl = el("div", { class: "control" }, el("span", {}, "Under the wheels"), el("div", { class: "segmented", role: "group", "aria-label": "Tracks under the wheels" }, trackButtons.map(([, b]) => b)));
  const caption = el("p", { class: "note" });
  const tables = el("div", { class: "ride" });
  const node = el("div", {},
    el("div", { class: "controls" },
      el("div", { class: "control" }, el("label", { for: speedId }, "Speed (km/h)"), el("div", { class: "toolbar" }, speed, el("span", { style: { width: "10rem", display: "inline-block" } }, slider)), speedError),
      tracksControl),
    caption, tables);
  return {
    node,
    update(drive, profile, model) {
      if (document.activeElement !== speed) speed.value = String(view.speedKmh);
      if (document.activeElement !== slider) slider.value = String(Math.min(150, Math.max(10, view.speedKmh)));
      for (const [value, button] of trackButtons) button.setAttribute("aria-pressed", String(view.tracks === value));
      tracksControl.hidden = !profile?.right;
      if (!drive) {
        caption.textContent = profile ? "The drive follows." : "";
        return;
      }
      caption.textContent = `The car starts on the profile, its rear wheels on the first point, and drives ${formatNumber(drive.distance, 4)} m at ${formatNumber(drive.speedKmh, 4)} km/h`
        + `${drive.whole ? " (the whole profile)" : ` (the first ${MAX_DRIVE} s)`}: ${fixed(drive.duration, 1)} s by the exact method in steps of ${STEP * 1000} ms.`;
      tables.replaceChildren(...driveTables(drive, model));
    },
  };
}

/** The ride measures of a drive: comfort, and per corner travel, tyre load and whether the wheel lifts. */
function driveTables(drive, model) {
  const { ride } = drive;
  const aw = ride.seat?.weightedRms ?? ride.weightedRms;
  // Two columns, the remark under the value, so that a phone shows the table whole.
  const row = (label, value, remark, valueClass) => el("tr", {}, el("th", { scope: "row" }, label),
    el("td", {}, el("span", { class: `ride-value ${valueClass ?? ""}` }, value), remark ? el("span", { class: "ride-remark" }, remark) : null));
  const summary = el("table", { class: "data wrap profile-drive" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, "Ride measures over the drive (ISO 2631-1, vertical, seated)"),
    el("tbody", {},
      row(`Wk-weighted RMS acceleration a_w${ride.seat ? " at the seat" : ""}`, `${sig(aw, 3)} m/s²`, `ISO 2631-1: ${ride.comfort}`, "profile-aw"),
      ride.vibrationDoseValue !== null ? row("Vibration dose value", `${sig(ride.vibrationDoseValue, 3)} m/s¹·⁷⁵`) : null,
      row("Unweighted RMS body acceleration", `${sig(ride.unweightedRms, 3)} m/s²`, `peak ${sig(ride.peakAcceleration, 3)} m/s²`)));
  // One column per corner, named as the model names it, so that a phone shows the table whole.
  const cornerRow = (label, value) => el("tr", {}, el("th", { scope: "row" }, label), ...model.wheels.map((w, i) => el("td", {}, value(i))));
  const loads = drive.staticTyreLoad;
  const corners = el("table", { class: "data wrap profile-corners" },
    el("caption", { class: "caption", style: { "text-align": "left" } }, `Each corner: ${model.wheels.map((w) => `${w.short} ${w.corner}`).join(", ")}`),
    el("thead", {}, el("tr", {}, el("th", { scope: "col" }, "Measure"), ...model.wheels.map((w) => el("th", { scope: "col" }, el("abbr", { title: w.corner }, w.short))))),
    el("tbody", {},
      cornerRow("Suspension travel RMS (mm)", (i) => fixed(ride.suspensionTravelRms[i] * 1000, 2)),
      cornerRow("Travel peak (mm)", (i) => fixed(ride.suspensionTravelPeak[i] * 1000, 2)),
      cornerRow("Dynamic tyre load RMS (N)", (i) => sig(ride.tyreLoadRms[i], 3)),
      loads ? cornerRow("… as % of the static load", (i) => fixed((ride.tyreLoadRms[i] / loads[i]) * 100, 1)) : null,
      cornerRow("Peak tyre load ÷ static load", (i) => fixed(ride.tyreLoadRatioPeak[i], 2)),
      cornerRow("Wheel lifts", (i) => (drive.lifts[i] ? "yes" : "no"))));
  // A lift is said by the solver's warning below; the transient panel's tyres that can lift show what then happens.
  const lift = el("p", { class: "note profile-lift" }, ride.wheelLift
    ? "A wheel lifts: try the transient panel with this profile and tyres that can lift to see the wheel leave the road and land."
    : "No wheel lifts: every tyre keeps pressing on the road all the way.");
  const warnings = el("ul", { class: "warnings" }, (drive.warnings ?? []).map((w) => el("li", {}, `⚠ ${w}`)));
  return [el("div", { class: "table-wrap" }, summary), el("div", { class: "table-wrap" }, corners), lift, warnings];
}

/** Mount the panel. */
export function mount(container, ctx) {
  const { model } = ctx;
  const view = defaults(ctx.view, model);
  const root = el("div", { class: "profile-panel" });
  const source = profileSource();
  const profilePlot = profilePart(model);
  const spectrum = spectrumPart(model);
  const coherence = coherencePart(model, ctx);
  const drive = drivePart(ctx, view);
  const message = el("p", { class: "figure-error", role: "alert" });
  const pending = el("p", { class: "note profile-pending" });
  const ratingHost = el("div", { class: "table-wrap" });
  const method = el("p", { class: "note" });
  const { n0, band } = model.info.roads;
  const explainClass = el("p", { class: "note" },
    `ISO 8608 rates a road by its displacement PSD G_d(n): the line G_d(n₀)·(n/n₀)^−w fitted over ${sig(band[0], 2)}–${sig(band[1], 3)} cycles/m gives its class from G_d(n₀) at n₀ = ${n0} cycles/m, `
    + "each class with four times the PSD of the one before, twice its amplitude (A very good … H very poor), and its waviness w (2 for the standard's roads).");
  const explainIri = el("p", { class: "note" },
    "The IRI (International Roughness Index, ASTM E1926) drives the standard's golden quarter car over the profile at 80 km/h and adds up how far its suspension moves, "
    + "in and out, per kilometre driven: metres per kilometre. It rates how a road rides, whatever the car that later drives it.");
  root.append(source.node, profilePlot.node, pending, message,
    el("h3", {}, "How rough is it?"), explainClass, ratingHost, method, explainIri,
    el("div", { class: "plot-grid" }, spectrum.node, coherence.node),
    el("h3", {}, "Driving this car over it"), drive.node);
  container.append(root);

  let drawnRating = null;
  const follow = (profile) => ctx.setView({ profile }, { link: false });
  const stop = onProfileChange(follow);
  ensureProfile().then((profile) => { if (view.profile !== profile) follow(profile); })
    .catch((failure) => source.fail(`The ready profile could not be loaded: ${failure?.message ?? failure}. Choose a file instead.`));

  function update(results) {
    source.update(view.profile);
    profilePlot.update(view.profile);
    const rated = results.profileRating;
    const current = rated && rated.profileId === view.profile?.id;
    pending.textContent = view.profile && !current ? "Rating the profile…" : "";
    const refused = [["the ratings", "profileRating"], ["the drive", "profileDrive"]].filter(([, need]) => results.errors[need]);
    message.textContent = refused.map(([what, need]) => `The solver refused ${what}. ${solverRefusal(results.errorInfo[need])} The panel shows the last good result.`).join(" ");
    if (rated && rated !== drawnRating) {
      drawnRating = rated; // a drive's change leaves the ratings as they are
      ratingHost.replaceChildren(ratingTable(rated.rating, model));
      method.textContent = ratingMethod(rated.rating);
      spectrum.update(rated.rating);
      coherence.update(rated, view.profile);
    }
    drive.update(results.profileDrive, view.profile, model);
  }

  return {
    update,
    destroy() {
      stop();
      profilePlot.destroy();
      spectrum.destroy();
      coherence.destroy();
      root.remove();
    },
  };
}
