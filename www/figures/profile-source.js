// Where the road profile comes from, as one view part for every panel that drives or rates one
// (the profile panel, the transient panel's profile input): which profile is in use and where it
// came from, a file chooser, a drop zone, a way back to the ready profile, and the reader's
// refusal of a bad file at its line (the profile in use stays). The profile itself is the page's
// one profile (lib/profiles.js): a file chosen here is the one every panel uses.
import { el, uid, dropZone } from "../lib/dom.js";
import { fixed, formatNumber } from "../lib/format.js";
import { readProfileFile, useProfile, useReadyProfile } from "../lib/profiles.js";

/** The largest file read (a million lines of three columns fit in well under this). */
const MAX_FILE_BYTES = 100 * 1024 * 1024;

/** A length in words: "500 m", "12.3 km", "5 cm". */
const length = (metres) => (metres >= 10000 ? `${formatNumber(metres / 1000, 3)} km` : metres < 1 ? `${formatNumber(metres * 100, 3)} cm` : `${formatNumber(metres, 3)} m`);

/** A sentence on the profile in use: what it is, where it came from, how many points over what length. */
export function describeProfile(profile) {
  if (!profile) return "Loading the ready profile…";
  const tracks = profile.right ? "both tracks" : "one track, used for both sides";
  const every = length(profile.length / (profile.points - 1));
  if (profile.origin === "ready") {
    return `The ready profile: ${length(profile.length)} of an ISO 8608 class ${profile.roadClass} road, ${tracks} every ${every}. `
      + "It was made by this project's road generator, not measured: a generated road with coherent tracks, whose class and coherence are known beforehand.";
  }
  return `Your file “${profile.name}”: ${count(profile.points)} points over ${length(profile.length)}, ${tracks}, about every ${every}.`;
}

/** A count with thin-space thousands, however large ("1 000 000", not "1×10⁶"). */
const count = (n) => new Intl.NumberFormat("en-US").format(n).replace(/,/g, "\u2009");

/** A file's size in words. */
const size = (bytes) => (bytes >= 1024 * 1024 ? `${fixed(bytes / (1024 * 1024), 1)} MB` : `${Math.max(1, Math.round(bytes / 1024))} KB`);

/**
 * The profile source view part: `{ node, update(profile) }`. `update` shows the profile in use.
 * A chosen or dropped file is read and, if the reader takes it, becomes the page's profile.
 */
export function profileSource() {
  const inputId = uid("profile-file");
  const errorId = `${inputId}-error`;
  const input = el("input", { type: "file", id: inputId, accept: ".csv,.txt,.tsv,text/csv,text/plain", "aria-describedby": `${inputId}-help ${errorId}` });
  const ready = el("button", { type: "button", hidden: true }, "Use the ready profile");
  const description = el("p", { class: "profile-description" });
  const status = el("p", { class: "note profile-status", role: "status" });
  const error = el("p", { class: "figure-error profile-error", id: errorId, role: "alert" });
  const warnings = el("ul", { class: "warnings profile-warnings" });
  const drop = el("div", { class: "profile-drop" },
    el("label", { for: inputId }, "Your own profile (CSV file)"), input,
    el("span", { class: "note" }, "or drop a file here"));
  const help = el("p", { class: "note", id: `${inputId}-help` },
    "A distance column and one or two elevation columns (left, then right), separated by commas, semicolons, tabs or spaces; ",
    "a header line may name the units (distance_m, left_mm, right_mm), metres otherwise. ",
    "The file is read in this browser and sent nowhere.");
  const node = el("div", { class: "profile-source" }, description, el("div", { class: "toolbar" }, drop, ready), help, status, error, warnings);
  let shown = null;

  async function read(file) {
    if (!file) return;
    error.textContent = "";
    if (file.size > MAX_FILE_BYTES) {
      error.textContent = `“${file.name}” (${size(file.size)}) was not read: a profile file may be at most ${size(MAX_FILE_BYTES)} (a million points fit in far less). The profile in use stays.`;
      return;
    }
    status.textContent = `Reading “${file.name}” (${size(file.size)})…`;
    try {
      useProfile(await readProfileFile(file));
      status.textContent = "";
    } catch (refusal) {
      status.textContent = "";
      const reason = String(refusal?.message ?? refusal).replace(/\.$/, "");
      error.textContent = `“${file.name}” was not used: ${reason}. The profile in use stays: ${shown?.origin === "file" ? `“${shown.name}”` : "the ready profile"}.`;
    } finally {
      input.value = "";
    }
  }

  input.addEventListener("change", () => read(input.files?.[0]));
  dropZone(drop, read);
  ready.addEventListener("click", () => {
    error.textContent = "";
    useReadyProfile().catch((failure) => { error.textContent = `The ready profile could not be loaded: ${failure?.message ?? failure}.`; });
  });

  return {
    node,
    update(profile) {
      if (profile === shown) return;
      shown = profile;
      description.textContent = describeProfile(profile);
      ready.hidden = !profile || profile.origin === "ready";
      warnings.replaceChildren(...(profile?.warnings ?? []).map((w) => el("li", {}, `The reader assumed: ${w}.`)));
    },
    /** Say that the profile could not be loaded. */
    fail(message) {
      error.textContent = message;
    },
  };
}
