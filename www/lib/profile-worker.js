// Reads a road profile's CSV file away from the page's thread (lib/profiles.js starts it): a file of
// a million lines takes seconds to read, and the page stays responsive meanwhile. It answers once,
// with the reader's result (its series handed over, not copied) or its refusal's line and column.
import { parseProfileCsv } from "./profile-csv.js";

self.addEventListener("message", async ({ data }) => {
  self.postMessage({ started: true });
  try {
    const profile = parseProfileCsv(await data.file.text());
    const buffers = [profile.distance, profile.left, profile.right].filter(Boolean).map((series) => series.buffer);
    self.postMessage({ ok: true, profile }, buffers);
  } catch (error) {
    self.postMessage({ ok: false, message: String(error?.message ?? error), line: error?.line, column: error?.column });
  }
});
