// Small DOM helpers. Text always goes in through textContent / createTextNode, never as HTML,
// so values that come from the URL or from inputs can never inject markup.

/**
 * Create an element: el("p", { class: "note", "aria-live": "polite" }, "text", childNode).
 * Attribute values are set with setAttribute; `on*` keys given as functions become listeners;
 * `dataset`, `style` (object) and boolean properties (checked, disabled, hidden, value) are handled.
 */
export function el(tag, attributes = {}, ...children) {
  const node = document.createElement(tag);
  for (const [key, value] of Object.entries(attributes || {})) {
    if (value === undefined || value === null || value === false) continue;
    if (key.startsWith("on") && typeof value === "function") {
      node.addEventListener(key.slice(2).toLowerCase(), value);
    } else if (key === "dataset") {
      Object.assign(node.dataset, value);
    } else if (key === "style" && typeof value === "object") {
      for (const [property, v] of Object.entries(value)) node.style.setProperty(property, v);
    } else if (key === "checked" || key === "value" || key === "selected" || key === "disabled" || key === "hidden") {
      node[key] = value;
    } else if (key === "text") {
      node.textContent = value;
    } else {
      node.setAttribute(key, value === true ? "" : String(value));
    }
  }
  append(node, ...children);
  return node;
}

/** Append children (nodes, strings, numbers, arrays of those; null/false skipped). */
export function append(parent, ...children) {
  for (const child of children.flat(Infinity)) {
    if (child === null || child === undefined || child === false) continue;
    parent.append(child instanceof Node ? child : document.createTextNode(String(child)));
  }
  return parent;
}

/** Remove every child of a node. */
export function clear(node) {
  while (node.firstChild) node.firstChild.remove();
  return node;
}

/** Makes `zone` take a dropped file: marked "dragging" while a file is over it, `onFile(file)` on a drop. */
export function dropZone(zone, onFile) {
  zone.addEventListener("dragover", (event) => {
    event.preventDefault();
    zone.classList.add("dragging");
  });
  zone.addEventListener("dragleave", () => zone.classList.remove("dragging"));
  zone.addEventListener("drop", (event) => {
    event.preventDefault();
    zone.classList.remove("dragging");
    onFile(event.dataTransfer?.files?.[0]);
  });
}

let uniqueCounter = 0;
/** A document-unique id with a readable prefix, for label/for and aria-describedby pairs. */
export function uid(prefix = "id") {
  uniqueCounter += 1;
  return `${prefix}-${uniqueCounter}`;
}

/**
 * Switch on a stylesheet that index.html carries disabled (`data-lazy-stylesheet="name"`) because
 * the first view does not need it; the single-file build inlines it as a <style media="not all">.
 */
export function enableStylesheet(name) {
  for (const sheet of document.querySelectorAll(`[data-lazy-stylesheet="${name}"]`)) {
    if (sheet instanceof HTMLLinkElement) sheet.disabled = false;
    else sheet.media = "all";
  }
}

/** The lines an embedding page adds once so that each of its frames of this page takes the height the page posts. */
export const RESIZE_SNIPPET = `<script>addEventListener("message", (e) => { if (e.data?.type !== "fullcar:height") return; for (const f of document.querySelectorAll("iframe")) if (f.contentWindow === e.source) f.style.height = e.data.height + "px"; });</script>`;
