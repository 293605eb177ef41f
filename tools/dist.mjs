// Build the distributable page:
//   dist/fullcar.html — one self-contained file: the three wasm modules as base64, all JavaScript bundled
//                        by esbuild into one inline module (the figures' dynamic imports included),
//                        every stylesheet inlined with KaTeX's fonts and the favicon as data: URLs.
//                        It works opened from file:// and makes no request at all. Its one inline
//                        module script is admitted by its hash (CSP) and holds the SHA-256 of each
//                        wasm block, which it checks before anything is instantiated; a static
//                        message, shown unless that script runs, says why a changed copy does nothing.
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

for (const module of ["fullcar_first_bg.wasm", "fullcar_bg.wasm", "fullcar_text_bg.wasm"]) {
  if (!fs.existsSync(path.join(www, "pkg", module))) fail(`www/pkg/${module} is missing; run \`make build\` first`);
}
if (!fs.existsSync(path.join(www, "vendor", "uplot", "uPlot.esm.js")) || !fs.existsSync(path.join(www, "vendor", "katex", "katex.mjs"))) {
  const copy = spawnSync(process.execPath, [path.join(root, "tools", "copy-vendor.mjs")], { stdio: "inherit" });
  if (copy.status !== 0) fail("could not copy the vendor files");
}

const bundle = await esbuild.build({
  entryPoints: [path.join(www, "app.js")],
  bundle: true,
  format: "esm",
  platform: "browser",
  target: "es2022",
  minify: true,
  legalComments: "none",
  write: false,
  logLevel: "warning",
}).catch(() => fail("esbuild could not bundle www/app.js and its imports (a missing file fails the build; see above)"));
const bundled = bundle.outputFiles[0].text;

// Stylesheets: every <link rel="stylesheet"> of index.html, in order, whatever its attributes'
// order, each url() resolved against its own file and each @import inlined. One the page switches
// on later (data-lazy-stylesheet, KaTeX's and uPlot's) stays inline but off (media="not all").
const html = fs.readFileSync(path.join(www, "index.html"), "utf8");
const attributesOf = (tag) => Object.fromEntries([...tag.matchAll(/([\w-]+)(?:="([^"]*)")?/g)].slice(1).map((m) => [m[1].toLowerCase(), m[2] ?? ""]));
const linkTag = /<link\b[^>]*>/g;
const isStylesheet = (tag) => attributesOf(tag).rel?.split(/\s+/).includes("stylesheet");
const stylesheets = [...html.matchAll(linkTag)].map((m) => m[0]).filter(isStylesheet).map((tag) => attributesOf(tag).href);
function inlineCss(relative, from = "index.html", seen = []) {
  const file = path.join(www, relative);
  if (!relative || !fs.existsSync(file)) fail(`${relative} is linked from ${from} but missing`);
  if (seen.includes(file)) fail(`${relative} imports itself (through ${seen.map((f) => path.relative(www, f)).join(" → ")})`);
  const css = fs.readFileSync(file, "utf8");
  return css
    .replace(/@import\s+(?:url\()?\s*(['"]?)([^'")\s]+)\1\s*\)?\s*([^;]*);/g, (whole, quote, target, media) => {
      if (media.trim()) fail(`${relative} imports ${target} for "${media.trim()}", which the single file cannot inline`);
      if (/^[a-z]+:/i.test(target)) fail(`${relative} imports ${target}, which the single file cannot include`);
      return inlineCss(path.relative(www, path.join(path.dirname(file), target)), relative, [...seen, file]);
    })
    .replace(/url\((['"]?)([^'")]+)\1\)/g, (whole, quote, target) => {
      if (/^(data:|#)/.test(target)) return whole;
      if (/^[a-z]+:/i.test(target)) fail(`${relative} refers to ${target}, which the single file cannot include`);
      const asset = path.join(path.dirname(file), target.split(/[?#]/)[0]);
      if (!fs.existsSync(asset)) fail(`${relative} refers to ${target}, which does not exist`);
      return `url(${dataUrl(asset)})`;
    })
    .replace(/<\/(style)/gi, "<\\/$1");
}

// ---------------------------------------------------------------- integrity
// The CSP admits the one inline script by its hash, but 'wasm-unsafe-eval' admits any wasm, and
// the wasm blocks are plain text beside it. So the script carries the SHA-256 of each block's bytes
// and checks them before the page's code runs (it is prepended to the bundle, whose module
// evaluation waits on it). crypto.subtle exists only in a secure context: file:// is one in
// Chromium and Firefox, but a copy served over plain http from another host is not, so a small
// SHA-256 in JavaScript stands in for it. On a mismatch the message names the block and both
// digests, and the script waits forever instead of going on: nothing is instantiated.

/** FIPS 180-4 SHA-256 of a Uint8Array, as lowercase hex; inlined into the page as source text. */
const sha256Source = `function sha256(bytes) {
  const k = new Uint32Array([0x428a2f98,0x71374491,0xb5c0fbcf,0xe9b5dba5,0x3956c25b,0x59f111f1,0x923f82a4,0xab1c5ed5,0xd807aa98,0x12835b01,0x243185be,0x550c7dc3,0x72be5d74,0x80deb1fe,0x9bdc06a7,0xc19bf174,0xe49b69c1,0xefbe4786,0x0fc19dc6,0x240ca1cc,0x2de92c6f,0x4a7484aa,0x5cb0a9dc,0x76f988da,0x983e5152,0xa831c66d,0xb00327c8,0xbf597fc7,0xc6e00bf3,0xd5a79147,0x06ca6351,0x14292967,0x27b70a85,0x2e1b2138,0x4d2c6dfc,0x53380d13,0x650a7354,0x766a0abb,0x81c2c92e,0x92722c85,0xa2bfe8a1,0xa81a664b,0xc24b8b70,0xc76c51a3,0xd192e819,0xd6990624,0xf40e3585,0x106aa070,0x19a4c116,0x1e376c08,0x2748774c,0x34b0bcb5,0x391c0cb3,0x4ed8aa4a,0x5b9cca4f,0x682e6ff3,0x748f82ee,0x78a5636f,0x84c87814,0x8cc70208,0x90befffa,0xa4506ceb,0xbef9a3f7,0xc67178f2]);
  const h = new Uint32Array([0x6a09e667,0xbb67ae85,0x3c6ef372,0xa54ff53a,0x510e527f,0x9b05688c,0x1f83d9ab,0x5be0cd19]);
  const length = bytes.length;
  const padded = new Uint8Array(((length + 9 + 63) >> 6) << 6);
  padded.set(bytes);
  padded[length] = 0x80;
  const view = new DataView(padded.buffer);
  view.setUint32(padded.length - 8, Math.floor(length / 0x20000000));
  view.setUint32(padded.length - 4, (length * 8) >>> 0);
  const w = new Uint32Array(64);
  const rotr = (x, n) => (x >>> n) | (x << (32 - n));
  for (let block = 0; block < padded.length; block += 64) {
    for (let t = 0; t < 16; t += 1) w[t] = view.getUint32(block + 4 * t);
    for (let t = 16; t < 64; t += 1) {
      const s0 = rotr(w[t - 15], 7) ^ rotr(w[t - 15], 18) ^ (w[t - 15] >>> 3);
      const s1 = rotr(w[t - 2], 17) ^ rotr(w[t - 2], 19) ^ (w[t - 2] >>> 10);
      w[t] = (w[t - 16] + s0 + w[t - 7] + s1) >>> 0;
    }
    let [a, b, c, d, e, f, g, hh] = h;
    for (let t = 0; t < 64; t += 1) {
      const t1 = (hh + (rotr(e, 6) ^ rotr(e, 11) ^ rotr(e, 25)) + ((e & f) ^ (~e & g)) + k[t] + w[t]) >>> 0;
      const t2 = ((rotr(a, 2) ^ rotr(a, 13) ^ rotr(a, 22)) + ((a & b) ^ (a & c) ^ (b & c))) >>> 0;
      hh = g; g = f; f = e; e = (d + t1) >>> 0; d = c; c = b; b = a; a = (t1 + t2) >>> 0;
    }
    h[0] += a; h[1] += b; h[2] += c; h[3] += d; h[4] += e; h[5] += f; h[6] += g; h[7] += hh;
  }
  return Array.from(h, (x) => x.toString(16).padStart(8, "0")).join("");
}`;

// The JavaScript SHA-256 must agree with Node's before it guards anything.
const jsSha256 = new Function(`${sha256Source}; return sha256;`)();
const nodeSha256 = (bytes) => crypto.createHash("sha256").update(bytes).digest("hex");
for (const sample of [Buffer.alloc(0), Buffer.from("abc"), crypto.randomBytes(1000), crypto.randomBytes(64 * 5 + 55)]) {
  if (jsSha256(new Uint8Array(sample)) !== nodeSha256(sample)) fail("the inlined SHA-256 disagrees with node:crypto; the single file would refuse its own wasm");
}

const blocks = [
  { id: "fullcar-first-wasm", file: "fullcar_first_bg.wasm", name: "the first-view module (WebAssembly)" },
  { id: "fullcar-wasm", file: "fullcar_bg.wasm", name: "the solver module (WebAssembly)" },
  { id: "fullcar-text-wasm", file: "fullcar_text_bg.wasm", name: "the text module (WebAssembly)" },
].map((block) => {
  const bytes = fs.readFileSync(path.join(www, "pkg", block.file));
  if (jsSha256(new Uint8Array(bytes)) !== nodeSha256(bytes)) fail(`the inlined SHA-256 disagrees with node:crypto on ${block.file}`);
  return { ...block, base64: bytes.toString("base64"), sha256: nodeSha256(bytes) };
});

const guardId = "single-file-guard";
// Shown unless the script runs (it removes it): scripts off, or a changed script the CSP refused.
// It appears after a second so that a normal start, which removes it, never flashes it.
const guardStyle = `<style>#${guardId} { font-weight: 600; animation: ${guardId}-appear 0s linear 1s both; } @keyframes ${guardId}-appear { from { visibility: hidden; } to { visibility: visible; } }</style>`;
const guardHtml = `<div id="${guardId}" class="banner" role="alert">This page did not start: its script did not run. Either scripts are switched off in this browser, or this copy of fullcar.html was changed after it was built, and the browser refused the changed script (the page's Content-Security-Policy admits only the script the file was built with). Nothing was computed. Open an unchanged copy of fullcar.html in a browser with scripts on.</div>`;

const prologue = `{
  ${sha256Source}
  const guard = document.getElementById(${JSON.stringify(guardId)});
  const blocks = ${JSON.stringify(blocks.map(({ id, name, sha256 }) => ({ id, name, sha256 })))};
  let refusal = null;
  for (const block of blocks) {
    const element = document.getElementById(block.id);
    let bytes = null;
    try {
      const binary = atob(element.textContent.trim());
      bytes = new Uint8Array(binary.length);
      for (let i = 0; i < binary.length; i += 1) bytes[i] = binary.charCodeAt(i);
    } catch {
      refusal = \`\${block.name} (the block "\${block.id}") is missing or is not base64 text.\`;
      break;
    }
    let digest = null;
    try {
      if (globalThis.crypto?.subtle) digest = Array.from(new Uint8Array(await crypto.subtle.digest("SHA-256", bytes)), (b) => b.toString(16).padStart(2, "0")).join("");
    } catch {}
    digest ??= sha256(bytes);
    if (digest !== block.sha256) {
      refusal = \`\${block.name} (the block "\${block.id}") does not match the SHA-256 recorded when this file was built: expected \${block.sha256}, found \${digest}.\`;
      break;
    }
  }
  if (refusal) {
    for (const block of blocks) document.getElementById(block.id)?.remove();
    guard.textContent = \`This copy of fullcar.html was changed after it was built, so it was refused and nothing was run: \${refusal} Open an unchanged copy of fullcar.html.\`;
    guard.dataset.refused = "wasm";
    guard.style.animation = "none";
    await new Promise(() => {});
  }
  guard.remove();
}
`;

// Inside an inline <script>, "</script" would end the element early; "<\/script" means the same in JS.
const script = (prologue + bundled).replace(/<\/(script)/gi, "<\\/$1");

let page = html;
page = page.replace(linkTag, (tag) => {
  if (!isStylesheet(tag)) return tag;
  const attributes = attributesOf(tag);
  if (attributes.disabled !== undefined && attributes["data-lazy-stylesheet"] === undefined) fail(`${attributes.href} is linked disabled without data-lazy-stylesheet, so nothing could switch it on`);
  const lazy = attributes["data-lazy-stylesheet"] === undefined ? "" : ` media="not all" data-lazy-stylesheet="${attributes["data-lazy-stylesheet"]}"`;
  return `<style data-source="${attributes.href}"${lazy}>\n${inlineCss(attributes.href)}\n</style>`;
});
// Preload hints name files that the single file carries inline: drop them.
page = page.replace(/\s*<link rel="(?:preload|modulepreload)"[^>]*>/g, "");
page = page.replace(/<link rel="icon" href="([^"]+)" type="image\/svg\+xml">/, (whole, href) => `<link rel="icon" href="${dataUrl(path.join(www, href))}" type="image/svg+xml">`);
// Anything in the markup that would still make the browser fetch: src= or href= on an element
// that loads it (plain <a> links are not requests until followed).
const leftovers = [...page.replace(/<script type="module" src="app\.js"><\/script>/, "").matchAll(/<(link|script|img|source|iframe|video|audio)\b[^>]*\b(?:src|href)="(?!data:)([^"]+)"/g)].map((m) => m[2]);
if (leftovers.length) fail(`the single file would still request: ${leftovers.join(", ")}`);
const scriptTag = /<script type="module" src="app\.js"><\/script>/;
if (!scriptTag.test(page)) fail("index.html no longer loads app.js the way dist.mjs expects");
// The measured-ride panel's ready record, which the page otherwise fetches: as text beside the
// wasm blocks (a <script> of a type the browser does not run), read by figures/measured.js.
const sampleRide = fs.readFileSync(path.join(www, "data", "sample-ride.csv"), "utf8");
if (/<\/script/i.test(sampleRide)) fail("www/data/sample-ride.csv holds \"</script\", which would end its block early");
page = page.replace(scriptTag, () =>
  blocks.map((block) => `<script type="application/wasm;base64" id="${block.id}">${block.base64}</script>\n  `).join("")
  + `<script type="text/csv" id="fullcar-sample-ride">${sampleRide}</script>\n  `
  + `<script type="module">${script}</script>\n  ${guardStyle}`);
if (!/<body\b[^>]*>/.test(page)) fail("index.html has no <body> tag for the start-up message");
page = page.replace(/<body\b[^>]*>/, (tag) => `${tag}\n  ${guardHtml}`);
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
console.log(`dist: dist/fullcar.html ${kib(Buffer.byteLength(page))} (wasm ${blocks.map((b) => kib(b.base64.length)).join(" + ")} as base64, each checked by SHA-256 before use; script ${kib(script.length)}, ${stylesheets.length} stylesheets)`);
console.log("dist: dist/site/ is a copy of www/ for static hosting");
