// SCORM 1.2 reporting: inside a learning-management system the page finds the LMS's `API` object
// in a parent frame (or the opener's) and reports the exercise's score and status through it;
// outside one there is no API and every call does nothing, so the same file works everywhere.
// The calls and the data model elements are those of SCORM 1.2's run-time environment
// (ADL, SCORM 1.2 RTE: LMSInitialize, LMSSetValue, LMSCommit, LMSFinish; cmi.core.score.raw,
// cmi.core.score.min/max, cmi.core.lesson_status, and on leaving cmi.core.session_time and cmi.core.exit).

/** A duration as SCORM 1.2's CMITimespan, HHHH:MM:SS.SS (hours of two to four digits). */
export function timespan(milliseconds) {
  const centiseconds = Math.min(Math.max(0, Math.round(milliseconds / 10)), 9999 * 360000 + 359999);
  const hours = Math.floor(centiseconds / 360000);
  const minutes = Math.floor((centiseconds % 360000) / 6000);
  const seconds = (centiseconds % 6000) / 100;
  const two = (n) => String(n).padStart(2, "0");
  return `${two(hours)}:${two(minutes)}:${seconds.toFixed(2).padStart(5, "0")}`;
}

/** The SCORM 1.2 API of the LMS around this window, or null: searched up the frames, then the opener's. */
export function findScormApi(start = window) {
  const search = (win) => {
    for (let depth = 0; win && depth < 8; depth += 1) {
      try {
        if (win.API && typeof win.API.LMSInitialize === "function") return win.API;
      } catch {
        return null; // a frame of another origin: no LMS of ours there
      }
      if (win.parent === win) break;
      win = win.parent;
    }
    return null;
  };
  let api = search(start);
  try {
    if (!api && start.opener) api = search(start.opener);
  } catch {
    api = null;
  }
  return api;
}

/** How far a lesson status has got: a report never moves an attempt back (a relaunch starts at "incomplete"). */
const STATUS_RANK = { "not attempted": 0, browsed: 0, incomplete: 1, failed: 2, completed: 2, passed: 3 };

/**
 * A reporter for one attempt: report({ score, status }) sends the score (0–100) and the lesson
 * status ("incomplete", "passed", "failed", "completed") and commits; finish() ends the session.
 * The LMS's stored result (LMSGetValue of cmi.core.lesson_status and cmi.core.score.raw, read at
 * start) is never lowered: a relaunched exercise cannot overwrite a passed result with a lower one.
 * finish() tells the LMS how long the session lasted and how it ends: "suspend" while the attempt is
 * unfinished (so that the LMS keeps it for a relaunch), a normal exit once it is passed, failed or completed.
 * Without an LMS, `connected` is false and the calls do nothing.
 */
export function connectScorm(start = window) {
  const api = findScormApi(start);
  const startedAt = Date.now();
  let open = false;
  if (api) {
    try {
      open = String(api.LMSInitialize("")) === "true";
    } catch {
      open = false;
    }
  }
  const call = (name, ...args) => {
    if (!open) return false;
    try {
      return String(api[name](...args)) === "true";
    } catch {
      return false;
    }
  };
  const read = (key) => {
    try {
      return String(api.LMSGetValue(key) ?? "");
    } catch {
      return "";
    }
  };
  let best = { score: -Infinity, rank: 0 };
  // Interactions are a journal in SCORM 1.2: each answer is a new record at the next index.
  let interactions = 0;
  let studentId = "";
  let suspendData = "";
  if (open) {
    studentId = read("cmi.core.student_id").trim();
    suspendData = read("cmi.suspend_data");
    const count = Number(read("cmi.interactions._count"));
    interactions = Number.isInteger(count) && count > 0 ? count : 0;
    const raw = read("cmi.core.score.raw");
    best = { score: raw.trim() === "" ? -Infinity : Number(raw), rank: STATUS_RANK[read("cmi.core.lesson_status")] ?? 0 };
    if (!Number.isFinite(best.score)) best.score = -Infinity;
  }
  return {
    connected: open,
    /** The learner's id as the LMS knows it (cmi.core.student_id), or "". */
    studentId,
    /** What the last session of this SCO left in cmi.suspend_data, or "". */
    suspendData,
    /** Keep `text` for the next session (cmi.suspend_data, at most 4096 characters; a longer one is not sent). */
    suspend(text) {
      if (!open || String(text).length > 4096) return false;
      return call("LMSSetValue", "cmi.suspend_data", String(text));
    },
    report({ score, status }) {
      if (!open) return false;
      const higherScore = Number.isFinite(score) && score > best.score;
      const furtherStatus = Boolean(status) && (STATUS_RANK[status] ?? 0) > best.rank;
      if (higherScore) {
        best.score = score;
        call("LMSSetValue", "cmi.core.score.min", "0");
        call("LMSSetValue", "cmi.core.score.max", "100");
        call("LMSSetValue", "cmi.core.score.raw", String(Math.round(score)));
      }
      if (furtherStatus) {
        best.rank = STATUS_RANK[status];
        call("LMSSetValue", "cmi.core.lesson_status", status);
      }
      return call("LMSCommit", "");
    },
    /**
     * One answer checked, as the next cmi.interactions record (so that the gradebook shows which
     * questions were right): its id ("q1"), the answer as typed (fill-in, at most 255 characters),
     * the result and the time of day. The next report() commits it.
     */
    interaction({ id, response, correct }) {
      if (!open) return false;
      const base = `cmi.interactions.${interactions}`;
      interactions += 1;
      const now = new Date();
      const two = (n) => String(n).padStart(2, "0");
      return [
        call("LMSSetValue", `${base}.id`, id),
        call("LMSSetValue", `${base}.type`, "fill-in"),
        call("LMSSetValue", `${base}.student_response`, String(response).trim().slice(0, 255)),
        call("LMSSetValue", `${base}.result`, correct ? "correct" : "wrong"),
        call("LMSSetValue", `${base}.time`, `${two(now.getHours())}:${two(now.getMinutes())}:${two(now.getSeconds())}`),
      ].every(Boolean);
    },
    finish() {
      if (!open) return false;
      call("LMSSetValue", "cmi.core.session_time", timespan(Date.now() - startedAt));
      call("LMSSetValue", "cmi.core.exit", best.rank >= STATUS_RANK.completed ? "" : "suspend");
      const done = call("LMSFinish", "");
      open = false;
      return done;
    },
  };
}

/** The whole page launched as a SCO (no exercise): visiting it completes it. */
export function reportVisit(start = window) {
  const scorm = connectScorm(start);
  if (!scorm.connected) return;
  scorm.report({ status: "completed" });
  addEventListener("pagehide", () => scorm.finish(), { once: true });
}
