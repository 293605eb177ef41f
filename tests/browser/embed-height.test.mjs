// An embedded panel fits its frame: inside an iframe on another origin, the page posts its height,
// and the README's few lines make the frame take it (first the frequency table, then a taller panel).
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import http from "node:http";
import { launch, serve, openPage } from "./harness.mjs";

let browser;
let server;
let embedder; // a page on another origin (another port), as a course page would be
let embedderUrl;
let hostHtml = "";
before(async () => {
  browser = await launch();
  server = await serve();
  embedder = http.createServer((request, response) => {
    response.writeHead(200, { "Content-Type": "text/html; charset=utf-8" });
    response.end(hostHtml);
  });
  await new Promise((resolve) => embedder.listen(0, "127.0.0.1", resolve));
  embedderUrl = `http://127.0.0.1:${embedder.address().port}/`;
});
after(async () => {
  await browser?.close();
  await server?.close();
  await new Promise((resolve) => embedder?.close(resolve));
});

const host = (src) => `<!doctype html><html><body style="margin:0">
<iframe id="panel" src="${src}" title="panel" width="100%" height="640" style="border:0"></iframe>
<script>
  addEventListener("message", (e) => {
    if (e.data?.type !== "fullcar:height") return;
    for (const f of document.querySelectorAll("iframe")) if (f.contentWindow === e.source) f.style.height = e.data.height + "px";
  });
</script></body></html>`;

for (const panel of ["frequencies", "frf"]) {
  test(`an embedded ${panel} panel's frame takes the height the panel posts`, async () => {
    const { page, record } = await openPage(browser);
    hostHtml = host(`${server.url}?panel=${panel}`);
    await page.goto(embedderUrl);
    const frame = page.frame({ url: /panel=/ }) ?? (await (await page.waitForSelector("#panel")).contentFrame());
    await frame.waitForFunction(() => document.querySelector(".embedded-panel .figure-host")?.dataset.car, null, { timeout: 20000 });
    await page.waitForFunction(() => document.getElementById("panel").style.height !== "", null, { timeout: 10000 });
    await page.waitForTimeout(500); // late layout (plots, fonts) posts again
    const content = await frame.evaluate(() => Math.ceil(document.body.getBoundingClientRect().height));
    const height = await page.evaluate(() => document.getElementById("panel").getBoundingClientRect().height);
    assert.ok(Math.abs(height - content) <= 24, `frame ${height} px for content of ${content} px`);
    assert.notEqual(Math.round(height), 640, "not the snippet's default");
    assert.deepEqual([...record.consoleErrors, ...record.pageErrors], []);
  });
}
