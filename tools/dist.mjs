// Build the distributable page:
//   dist/fullcar.html — one self-contained file: the two wasm modules as base64, all JavaScript bundled
//                        by esbuild into one inline module (the figures' dynamic imports included),
//                        every stylesheet inlined with KaTeX's fonts and the favicon as data: URLs.
//                        It works opened from file:// and makes no request at all.
//   dist/site/         — a copy of www/ for any static host.
import crypto from "node:crypto";
import fs from "node:fs";
import path from "node:path";
import { spawnSync } from "node:child_process";
import { fileURLToPath } from "node:url";
import * as esbuild from "esbuild";

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), "..");
const www = path.join(root, "www");
const dist = path.join(root, "dist");

const mime = { ".woff2": "font/woff2", ".woff": "font/woff", ".ttf": "font/ttf", ".svg": "image/svg+xml", ".png": "image/png" };
const dataUrl = (file) => `data:${mime[path.extname(file)] || "application/octet-stream"};base64,${fs.readFileSync(file).toString("base64")}`;

function fail(message) {
  console.error(`dist: ${message}`);
  process.exit(1);
}

for (const module of ["fullcar_bg.wasm", "fullcar_text_bg.wasm"]) {
  if (!fs.existsSync(path.join(www, "pkg", module))) fail(`www/pkg/${module} is missing; run \`make build\` first`);
}
if (!fs.existsSync(path.join(www, "vendor", "uplot", "uPlot.esm.js")) || !fs.existsSync(path.join(www, "vendor", "katex", "katex.mjs"))) {
  const copy = spawnSync(process.execPath, [path.join(root, "tools", "copy-vendor.mjs")], { stdio: "inherit" });
  if (copy.status !== 0) fail("could not copy the vendor files");
}

// A figure module that does not exist yet becomes a stub that fails to mount, exactly as a missing
// file does on the served page ("figure unavailable"), instead of failing the whole build.
const missingFigures = [];
const stubMissingFigures = {
  name: "stub-missing-figures",
  setup(build) {
    build.onResolve({ filter: /\/figures\/[\w-]+\.js$/ }, (args) => {
      const resolved = path.resolve(args.resolveDir, args.path);
      if (fs.existsSync(resolved)) return undefined;
      missingFigures.push(path.relative(root, resolved));
      return { path: resolved, namespace: "missing-figure" };
    });
    build.onLoad({ filter: /.*/, namespace: "missing-figure" }, (args) => ({
      contents: `export function mount() { throw new Error(${JSON.stringify(`${path.basename(args.path)} was not part of this build`)}); }`,
      loader: "js",
    }));
  },
};

const bundle = await esbuild.build({
  entryPoints: [path.join(www, "app.js")],
  bundle: true,
  format: "esm",
  platform: "browser",
  target: "es2022",
  minify: true,
  legalComments: "none",
  write: false,
  plugins: [stubMissingFigures],
  logLevel: "warning",
});
let script = bundle.outputFiles[0].text;
// Inside an inline <script>, "</script" would end the element early; "<\/script" means the same in JS.
script = script.replace(/<\/(script)/gi, "<\\/$1");

// Stylesheets in the order index.html links them, each url() resolved against its own file.
const html = fs.readFileSync(path.join(www, "index.html"), "utf8");
const linkPattern = /<link\s+rel="stylesheet"\s+href="([^"]+)"\s*>/g;
const stylesheets = [...html.matchAll(linkPattern)].map((m) => m[1]);
function inlineCss(relative) {
  const file = path.join(www, relative);
  if (!fs.existsSync(file)) fail(`${relative} is linked from index.html but missing`);
  const css = fs.readFileSync(file, "utf8");
  return css.replace(/url\((['"]?)([^'")]+)\1\)/g, (whole, quote, target) => {
    if (/^(data:|#)/.test(target)) return whole;
    if (/^[a-z]+:/i.test(target)) fail(`${relative} refers to ${target}, which the single file cannot include`);
    const asset = path.join(path.dirname(file), target.split(/[?#]/)[0]);
    if (!fs.existsSync(asset)) fail(`${relative} refers to ${target}, which does not exist`);
    return `url(${dataUrl(asset)})`;
  }).replace(/<\/(style)/gi, "<\\/$1");
}

const wasmBase64 = fs.readFileSync(path.join(www, "pkg", "fullcar_bg.wasm")).toString("base64");
const textWasmBase64 = fs.readFileSync(path.join(www, "pkg", "fullcar_text_bg.wasm")).toString("base64");
let page = html;
page = page.replace(linkPattern, (whole, href) => `<style data-source="${href}">\n${inlineCss(href)}\n</style>`);
// A stylesheet the page switches on later (KaTeX's, uPlot's) stays inline but off until then.
const lazyLinkPattern = /<link\s+rel="stylesheet"\s+href="([^"]+)"\s+disabled\s+data-lazy-stylesheet="([\w-]+)"\s*>/g;
page = page.replace(lazyLinkPattern, (whole, href, name) => `<style data-source="${href}" media="not all" data-lazy-stylesheet="${name}">\n${inlineCss(href)}\n</style>`);
// Preload hints name files that the single file carries inline: drop them.
page = page.replace(/\s*<link rel="(?:preload|modulepreload)"[^>]*>/g, "");
page = page.replace(/<link rel="icon" href="([^"]+)" type="image\/svg\+xml">/, (whole, href) => `<link rel="icon" href="${dataUrl(path.join(www, href))}" type="image/svg+xml">`);
// Anything in the markup that would still make the browser fetch: src= or href= on an element
// that loads it (plain <a> links are not requests until followed).
const leftovers = [...page.replace(/<script type="module" src="app\.js"><\/script>/, "").matchAll(/<(link|script|img|source|iframe|video|audio)\b[^>]*\b(?:src|href)="(?!data:)([^"]+)"/g)].map((m) => m[2]);
if (leftovers.length) fail(`the single file would still request: ${leftovers.join(", ")}`);
const scriptTag = /<script type="module" src="app\.js"><\/script>/;
if (!scriptTag.test(page)) fail("index.html no longer loads app.js the way dist.mjs expects");
page = page.replace(scriptTag, () =>
  `<script type="application/wasm;base64" id="fullcar-wasm">${wasmBase64}</script>\n`
  + `  <script type="application/wasm;base64" id="fullcar-text-wasm">${textWasmBase64}</script>\n`
  + `  <script type="module">${script}</script>`);
page = page.replace("<html lang=\"en\">", "<html lang=\"en\" data-build=\"single-file\">");
// The single file's policy: its one inline module by hash, wasm compiled from bytes, no network at all.
const scriptHash = crypto.createHash("sha256").update(script, "utf8").digest("base64");
const cspPattern = /<meta http-equiv="Content-Security-Policy" content="[^"]*">/;
if (!cspPattern.test(page)) fail("index.html no longer carries the Content-Security-Policy meta element");
page = page.replace(cspPattern, () =>
  `<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'sha256-${scriptHash}' 'wasm-unsafe-eval'; style-src 'unsafe-inline'; img-src data: blob:; font-src data:; connect-src 'none'; object-src 'none'; base-uri 'none'; form-action 'none'">`);


fs.mkdirSync(dist, { recursive: true });
fs.writeFileSync(path.join(dist, "fullcar.html"), page);

// dist/site: a plain copy of www/ (pkg and vendor included) for static hosting.
fs.rmSync(path.join(dist, "site"), { recursive: true, force: true });
fs.cpSync(www, path.join(dist, "site"), { recursive: true, filter: (source) => !path.basename(source).startsWith(".") });

const kib = (n) => `${(n / 1024).toFixed(0)} KiB`;
console.log(`dist: dist/fullcar.html ${kib(Buffer.byteLength(page))} (wasm ${kib(wasmBase64.length)} + ${kib(textWasmBase64.length)} as base64, script ${kib(script.length)}, ${stylesheets.length + [...html.matchAll(lazyLinkPattern)].length} stylesheets)`);
if (missingFigures.length) console.log(`dist: not yet written, shown as "figure unavailable": ${missingFigures.join(", ")}`);
console.log("dist: dist/site/ is a copy of www/ for static hosting");
