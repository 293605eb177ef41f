// Regions wider than their box (a table on a phone, a matrix equation): each says that it scrolls and
// takes the focus, so that the keyboard can scroll it too (WCAG 2.1.1; axe's scrollable-region-focusable).
// A region is marked again whenever its size or its content's size changes, since a box that fitted
// when it was drawn can scroll later (a narrower window, a wider table).

/** A box whose content is wider than itself says so, and takes the focus so the keys can scroll it. */
export function markScrolling(box, label = box.dataset.scrollLabel || "Scrolling region") {
  box.dataset.scrollLabel = label;
  const scrolls = box.scrollWidth > box.clientWidth; // even by a pixel: the region can then be scrolled, and needs the keys too
  box.classList.toggle("fig-scrolls", scrolls);
  if (scrolls) {
    box.tabIndex = 0;
    box.setAttribute("role", "group");
    box.setAttribute("aria-label", `${label} (wider than the page: scroll sideways, or use the arrow keys when focused)`);
  } else if (box.hasAttribute("tabindex")) {
    box.removeAttribute("tabindex");
    box.removeAttribute("role");
    box.removeAttribute("aria-label");
  }
}

/** The regions that can scroll sideways, and the name each has when it does (a table's its caption). */
const REGIONS = ".table-wrap, .fig-scroll, .fig-equation-math[data-fitted]";
function labelOf(box) {
  if (!box.querySelector("caption") && !box.matches(".table-wrap")) return box.dataset.scrollLabel || "Equation";
  const caption = box.querySelector("caption")?.textContent.trim();
  return caption ? `Table: ${caption}` : "Table";
}

/** Keep every scrolling region under `root` marked (markScrolling) as the page changes; returns a stop function. */
export function watchScrollRegions(root = document.body) {
  if (typeof ResizeObserver !== "function" || typeof MutationObserver !== "function") return () => {};
  const contentOf = new WeakMap(); // box → the content element observed for its size
  const resize = new ResizeObserver((entries) => {
    const boxes = new Set(entries.map((entry) => (entry.target.matches(REGIONS) ? entry.target : entry.target.parentElement)).filter((box) => box?.matches(REGIONS)));
    for (const box of boxes) markScrolling(box, labelOf(box));
  });
  const watch = (box) => {
    if (!contentOf.has(box)) resize.observe(box);
    const content = box.firstElementChild;
    if (content && contentOf.get(box) !== content) {
      resize.observe(content); // content that grows inside a box of fixed width
      contentOf.set(box, content);
    }
  };
  const mutations = new MutationObserver((records) => {
    const boxes = new Set();
    for (const record of records) {
      const target = record.target instanceof Element ? record.target : null;
      const inside = target?.closest(REGIONS);
      if (inside) boxes.add(inside);
      for (const node of record.addedNodes) {
        if (!(node instanceof Element)) continue;
        if (node.matches(REGIONS)) boxes.add(node);
        for (const box of node.querySelectorAll(REGIONS)) boxes.add(box);
      }
    }
    for (const box of boxes) {
      watch(box);
      markScrolling(box, labelOf(box));
    }
  });
  mutations.observe(root, { childList: true, subtree: true, attributes: true, attributeFilter: ["data-fitted"] });
  for (const box of root.querySelectorAll(REGIONS)) watch(box);
  // A web font arriving (KaTeX's) widens text without resizing any observed box: mark every region again.
  const again = () => {
    for (const box of root.querySelectorAll(REGIONS)) markScrolling(box, labelOf(box));
  };
  document.fonts?.addEventListener?.("loadingdone", again);
  return () => {
    resize.disconnect();
    mutations.disconnect();
    document.fonts?.removeEventListener?.("loadingdone", again);
  };
}
