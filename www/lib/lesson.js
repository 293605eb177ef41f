// The lesson's reading aids. The navigation stays at hand and shows where the reader is (a sticky bar
// on a laptop, a menu button on a phone); each section's "Try it" button applies the change its
// prompt asks for (and undoes it); each section of the path ends with a link to the next one. The
// path's order is the navigation's list in index.html (its side trips marked `aside`): the one list
// that the "Start here" list, the navigation and the "Next" links follow.

import { el } from "./dom.js";

/** The navigation's entries in order: { link, id, title, aside }. */
function navigationEntries(nav) {
  return [...nav.querySelectorAll("li > a[href^='#']")].map((link) => ({
    link,
    id: link.getAttribute("href").slice(1),
    title: link.textContent.trim(),
    aside: link.parentElement.classList.contains("aside"),
  })).filter((entry) => document.getElementById(entry.id));
}

/** "k2=60000&c3=1000" → { k2: 60000, c3: 1000 } (the link's own form, so a prompt reads like an address). */
export function parseEdits(text) {
  const edits = {};
  for (const pair of String(text ?? "").split("&")) {
    const [name, raw] = pair.split("=");
    const value = Number(raw);
    if (name && raw !== undefined && Number.isFinite(value)) edits[name] = value;
  }
  return edits;
}

/**
 * The entry a "Next" link at the end of `index` points to: the next entry of the path, skipping side
 * trips (a side trip leads back to the path's next section).
 */
export function nextOnPath(entries, index) {
  for (let i = index + 1; i < entries.length; i += 1) if (!entries[i].aside) return entries[i];
  return null;
}

/** Keep the navigation's height in --nav-h, so that the sidebar and the jumps land below it. */
function trackHeight(nav) {
  const set = () => document.documentElement.style.setProperty("--nav-h", `${Math.ceil(nav.getBoundingClientRect().height)}px`);
  new ResizeObserver(set).observe(nav);
  set();
}

/** The phone's menu: a button that opens and closes the list; a chosen link, Escape or a tap elsewhere close it. */
function setupMenu(nav) {
  const toggle = nav.querySelector(".nav-toggle");
  if (!toggle) return () => {};
  const setOpen = (open) => {
    nav.classList.toggle("open", open);
    toggle.setAttribute("aria-expanded", String(open));
  };
  toggle.addEventListener("click", () => setOpen(!nav.classList.contains("open")));
  nav.addEventListener("click", (event) => { if (event.target.closest("a")) setOpen(false); });
  nav.addEventListener("keydown", (event) => {
    if (event.key === "Escape" && nav.classList.contains("open")) {
      setOpen(false);
      toggle.focus();
    }
  });
  document.addEventListener("pointerdown", (event) => { if (!nav.contains(event.target)) setOpen(false); });
  return setOpen;
}

/**
 * Where the reader is: the last section whose top has passed a line a third of the way down the
 * viewport (below the navigation), or at the page's end the last whose top is in view. Its link carries aria-current="location"; the phone's button
 * names it. Read from the sections' boxes once per frame while the page scrolls or grows.
 */
function trackCurrent(nav, entries) {
  const label = nav.querySelector(".nav-current");
  const placed = entries.map((entry) => ({ entry, element: document.getElementById(entry.id) }));
  let current = null;
  let queued = 0;
  const show = (entry) => {
    if (entry === current) return;
    current?.link.removeAttribute("aria-current");
    current = entry;
    if (!entry) return;
    entry.link.setAttribute("aria-current", "location");
    if (label) label.textContent = entry.title;
  };
  const measure = () => {
    queued = 0;
    const line = nav.getBoundingClientRect().bottom + (innerHeight - nav.getBoundingClientRect().bottom) / 3;
    // At the page's end the last sections cannot scroll up to the line: the last one whose top is
    // in view is then the one being read (a jump to it ends there).
    const atEnd = scrollY + innerHeight >= document.documentElement.scrollHeight - 2;
    let found = placed[0]?.entry ?? null;
    for (const { entry, element } of placed) {
      const box = element.getBoundingClientRect();
      if (box.height > 0 && (box.top <= line || (atEnd && box.top < innerHeight))) found = entry;
    }
    show(found);
  };
  const queue = () => { queued ||= requestAnimationFrame(measure); };
  addEventListener("scroll", queue, { passive: true });
  addEventListener("resize", queue, { passive: true });
  new ResizeObserver(queue).observe(document.body);
  measure();
  return { current: () => current };
}

/** The "Try it" buttons: apply the prompt's change to the car, and offer to undo it. */
function setupTryButtons(root, { applyEdits, params }) {
  for (const button of root.querySelectorAll("button.try-apply[data-try]")) {
    const edits = parseEdits(button.dataset.try);
    const names = Object.keys(edits);
    if (!names.length) continue;
    const words = button.textContent;
    let before = null; // the values the change replaced, while it can be undone
    button.setAttribute("aria-live", "polite");
    button.addEventListener("click", () => {
      if (before) {
        applyEdits(before);
        before = null;
        button.textContent = words;
        return;
      }
      const now = params();
      before = Object.fromEntries(names.map((name) => [name, now[name]]));
      applyEdits(edits);
      button.textContent = "Undo";
    });
  }
}

/** A "Next" link at the end of every section of the path (a side trip's leads back to the path). */
function addNextLinks(entries) {
  entries.forEach((entry, index) => {
    const next = nextOnPath(entries, index);
    const section = document.getElementById(entry.id);
    if (!next || !section || section.querySelector(":scope > .lesson-next")) return;
    const words = entry.aside ? "Back to the lesson: " : "Next: ";
    section.append(el("p", { class: "lesson-next" }, el("a", { href: `#${next.id}` }, `${words}${next.title} →`)));
  });
}

/**
 * Set the aids up. `applyEdits(edits)` changes the car as typing would; `params()` gives the values
 * in effect. In an embedded panel only its "Try it" buttons are wired (the page around it is hidden).
 */
export function setupLesson({ applyEdits, params, embed = false }) {
  const nav = document.querySelector(".site-nav");
  setupTryButtons(document, { applyEdits, params });
  if (embed || !nav) return null;
  const entries = navigationEntries(nav);
  trackHeight(nav);
  setupMenu(nav);
  addNextLinks(entries);
  return trackCurrent(nav, entries);
}
