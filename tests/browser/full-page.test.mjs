// The full page with every panel mounted, once per device, and everything that needs the whole page
// checked on that one mount:
// - the layout on a phone (390×844) and a laptop (1400×900): nothing wider than the viewport except
//   inside a scroll container that says it scrolls, no text under 11 px, and on the laptop no
//   derivation equation that needs sideways scrolling unless it is a matrix; with
//   FULLCAR_SCREENSHOTS=1, screenshots of every panel go to tests/artifacts/ for a reader to look at;
// - accessibility with axe-core (the standard accessibility engine, from npm): no serious or critical
//   violation of WCAG 2.x A/AA on the laptop and on the phone, where tables and equations scroll, and
//   in the dark theme on the laptop none of the colour rules (the page follows the system's scheme
//   until the reader picks one, and its figures redraw; a theme changes nothing but colours). Every
//   derivation step is open, so that its working is checked too.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, waitForFrequencies, mountEverything, screenshot, seriousViolations, SCREENSHOTS } from "./harness.mjs";

let browser;
let server;
before(async () => {
  browser = await launch();
  server = await serve();
});
after(async () => {
  await browser?.close();
  await server?.close();
});

/** What the layout breaks: elements past the viewport outside a labelled scroller, and small text. */
function layoutProblems() {
  const width = document.documentElement.clientWidth;
  const wide = [];
  const small = [];
  const scroller = (node) => {
    for (let n = node.parentElement; n && n !== document.body; n = n.parentElement) {
      const style = getComputedStyle(n);
      if (/(auto|scroll)/.test(style.overflowX) && n.scrollWidth > n.clientWidth + 1) return n;
      if (/(auto|scroll|hidden|clip)/.test(style.overflowX)) return n.getBoundingClientRect().right <= width + 1 ? n : null;
    }
    return null;
  };
  const describe = (n) => `${n.tagName.toLowerCase()}${n.id ? `#${n.id}` : ""}${n.className && typeof n.className === "string" ? `.${n.className.trim().split(/\s+/).join(".")}` : ""}`;
  const says = (box) => box.matches(".fig-scrolls, .fig-scroll, [data-scrolls]") || /scroll/i.test(box.getAttribute("aria-label") ?? "") || box.querySelector(".scroll-cue");
  for (const node of document.querySelectorAll("body *")) {
    if (node.closest(".visually-hidden, .fig-sr-only, .katex-mathml, [hidden]")) continue;
    const rect = node.getBoundingClientRect();
    if (rect.width === 0 || rect.height === 0) continue;
    // Wholly off screen on purpose (the skip link until focused), or drawn inside an <svg> that clips it.
    const offScreen = rect.right <= 0 || rect.left >= width;
    if (!offScreen && !(node instanceof SVGElement && node.ownerSVGElement) && (rect.right > width + 1 || rect.left < -1)) {
      const box = scroller(node);
      if (!box) wide.push(`${describe(node)} reaches ${Math.round(rect.right)} px of ${width}`);
      else if (box.scrollWidth > box.clientWidth + 1 && !says(box)) wide.push(`${describe(box)} scrolls without saying so`);
    }
    const ownText = [...node.childNodes].some((c) => c.nodeType === 3 && c.textContent.replace(/[\u200b\s]/g, ""));
    if (!ownText) continue;
    let size = parseFloat(getComputedStyle(node).fontSize);
    if (node instanceof SVGElement && node.ownerSVGElement) size *= node.ownerSVGElement.getScreenCTM()?.a ?? 1;
    if (size < 10.95) small.push(`${describe(node)} “${node.textContent.trim().slice(0, 24)}” at ${size.toFixed(1)} px`);
  }
  return { wide: [...new Set(wide)], small: [...new Set(small)] };
}

/** The rules whose outcome depends on the colours: what a theme can change. */
const COLOUR_RULES = ["color-contrast", "link-in-text-block"];

for (const [device, viewport] of [["phone", { width: 390, height: 844 }], ["laptop", { width: 1400, height: 900 }]]) {
  test(`on a ${device} (${viewport.width}×${viewport.height}), every panel mounted: nothing overflows unannounced, no text is under 11 px, no serious or critical axe violation`, { timeout: 300000 }, async () => {
    // The context bypasses the page's CSP, which would refuse the injected axe script.
    const context = await browser.newContext({ viewport, deviceScaleFactor: 1, colorScheme: "light", bypassCSP: true });
    const page = await context.newPage();
    await page.goto(server.url);
    await waitForFrequencies(page);
    const names = await mountEverything(page, { openDerivation: true });
    const { wide, small } = await page.evaluate(layoutProblems);
    for (const name of SCREENSHOTS ? names : []) {
      await page.locator(`section[data-panel="${name}"]`).scrollIntoViewIfNeeded();
      await page.waitForTimeout(200);
      await screenshot(page.locator(`section[data-panel="${name}"]`), `${device}-${name}`);
    }
    assert.deepEqual({ wide, small }, { wide: [], small: [] }, `wider than the viewport:\n${wide.join("\n")}\ntext under 11 px:\n${small.join("\n")}`);
    if (device === "laptop") {
      // Equations that still scroll on a laptop are matrices (no top-level sum to break).
      const scrolling = await page.$$eval("#derivation .fig-equation-math.fig-scrolls", (boxes) => boxes.map((b) => b.dataset.latex).filter((latex) => !/\\begin\{bmatrix\}/.test(latex)));
      assert.deepEqual(scrolling, [], "every long sum is broken over lines");
    }
    // On the phone the typeset equations' drawn spans (.katex-html, aria-hidden, 27 000 of the page's
    // 43 000 elements with every step open) are left to the laptop's audits: the same spans in the
    // same colours, where both themes check them. Everything else is audited on both devices.
    const within = device === "phone" ? { include: [["body"]], exclude: [[".katex-html"]] } : null;
    const violations = (await seriousViolations(page, { context: within })).map((line) => `light: ${line}`);
    if (device === "laptop") {
      await page.emulateMedia({ colorScheme: "dark" });
      await page.waitForFunction(() => matchMedia("(prefers-color-scheme: dark)").matches);
      await page.waitForTimeout(600);
      violations.push(...(await seriousViolations(page, { rules: COLOUR_RULES })).map((line) => `dark: ${line}`));
    }
    assert.deepEqual(violations, [], violations.join("\n"));
    await context.close();
  });
}
