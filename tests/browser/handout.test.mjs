// Handouts: ?panel=NAME&print prints that panel with the car's parameters on one or two A4 pages,
// with no "—" placeholder in a plot legend and no heading left of a control the print hides.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import { launch, serve, openPage } from "./harness.mjs";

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

for (const panel of ["frequencies", "frf", "transient", "ride"]) {
  test(`the ${panel} handout prints on one or two pages with its parameters and no placeholders`, async () => {
    const { page, context, record } = await openPage(browser);
    await page.goto(`${server.url}?panel=${panel}&print#k2=60000`);
    await page.waitForFunction(() => document.documentElement.dataset.ready === "true", null, { timeout: 20000 });
    await page.waitForFunction((name) => document.querySelector(`#${name} .figure-host`)?.dataset.car, panel, { timeout: 20000 });
    await page.emulateMedia({ media: "print" });
    const pdf = await page.pdf({ format: "A4" });
    const pages = (pdf.toString("latin1").match(/\/Type\s*\/Page[^s]/g) ?? []).length;
    assert.ok(pages >= 1 && pages <= 2, `${pages} pages`);
    const facts = await page.evaluate(() => {
      const shown = (node) => node.getClientRects().length > 0 && getComputedStyle(node).visibility !== "hidden";
      const legendDashes = [...document.querySelectorAll(".u-legend *")].filter((n) => shown(n) && n.children.length === 0 && n.textContent.trim() === "—").length;
      // A group heading whose controls are all hidden.
      const orphanHeadings = [...document.querySelectorAll("fieldset > legend, .control > span:first-child")].filter((heading) => {
        if (!shown(heading)) return false;
        const rest = [...heading.parentElement.children].filter((n) => n !== heading);
        return rest.length > 0 && rest.every((n) => !shown(n));
      }).map((n) => n.textContent.trim());
      const k2 = [...document.querySelectorAll(".handout-parameters tr")].find((tr) => tr.querySelector("th")?.textContent === "k2");
      return { legendDashes, orphanHeadings, k2: k2 && shown(k2.querySelector("td")) ? k2.querySelector("td").textContent : null, printButton: shown(document.querySelector(".handout-print")) };
    });
    assert.equal(facts.legendDashes, 0, "no — in a printed legend");
    assert.deepEqual(facts.orphanHeadings, [], "no heading of a hidden control");
    assert.equal(facts.k2, "60000", "the handout lists the car's parameters");
    assert.equal(facts.printButton, false, "the Print button is not printed");
    assert.deepEqual(record.pageErrors, []);
    await context.close();
  });
}
