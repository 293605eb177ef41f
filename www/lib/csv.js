// CSV export: columns of numbers to RFC 4180 text, and a download that stays on the page's origin
// (a blob: URL, so no request leaves the page).

function quote(cell) {
  const text = String(cell);
  return /[",\n\r]/.test(text) ? `"${text.replace(/"/g, '""')}"` : text;
}

/**
 * Build CSV text from columns: [{ name, values }] where values is an array or typed array.
 * Optional comment lines (e.g. the parameters used) go first, prefixed with "# ".
 */
export function toCsv(columns, comments = []) {
  const rows = [];
  for (const comment of comments) rows.push(`# ${String(comment).replace(/[\r\n]+/g, " ")}`);
  rows.push(columns.map((column) => quote(column.name)).join(","));
  const length = Math.max(0, ...columns.map((column) => column.values.length));
  for (let i = 0; i < length; i += 1) {
    rows.push(columns.map((column) => {
      const value = column.values[i];
      return value === undefined || value === null ? "" : typeof value === "number" ? (Number.isFinite(value) ? String(value) : "") : quote(value);
    }).join(","));
  }
  return rows.join("\n") + "\n";
}

/** Offer text as a file download. */
export function download(filename, text, type = "text/csv;charset=utf-8") {
  downloadBlob(filename, new Blob([text], { type }));
}

/** Offer a blob (text, an image) as a file download. */
export function downloadBlob(filename, blob) {
  const url = URL.createObjectURL(blob);
  const link = document.createElement("a");
  link.href = url;
  link.download = filename;
  link.hidden = true;
  document.body.append(link);
  link.click();
  link.remove();
  setTimeout(() => URL.revokeObjectURL(url), 1000);
}

/** A one-line description of the parameters, for the header comment of an exported file. */
export function parameterComment(params) {
  return "parameters (SI): " + Object.entries(params).map(([name, value]) => `${name}=${value}`).join(" ");
}
