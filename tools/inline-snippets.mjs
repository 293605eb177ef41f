// Inline wasm-bindgen's `inline_js` snippets into the glue modules that import them, so that the
// page's first module needs no second request, found only once the glue has arrived (a browser's
// modulepreload fetches a module, not its imports: on a phone over 3G that cost one round trip
// before the frequencies could be drawn). Each snippet may only define the functions the glue
// imports from it, as `export function NAME`; anything else fails the build. The glue's first line,
// wasm-bindgen's `/* @ts-self-types="./NAME.d.ts" */`, is dropped: TypeScript finds the declarations
// beside the glue by name alone, and the page need not download the comment. So are the glue's
// JSDoc `@param {…}` and `@returns {…}` lines: the .d.ts files carry the same types.
//   node tools/inline-snippets.mjs www/pkg/fullcar_first.js www/pkg/fullcar.js …
import fs from "node:fs";
import path from "node:path";

const files = process.argv.slice(2);
if (!files.length) {
  console.error("usage: node tools/inline-snippets.mjs GLUE.js …");
  process.exit(2);
}
const importLine = /^import \{ ([\w, ]+) \} from '(\.\/snippets\/[^']+)';\n/gm;
for (const file of files) {
  const source = fs.readFileSync(file, "utf8").replace(/^\/\* @ts-self-types="[^"]*" \*\/\n/, "").replace(/^ *\* @(param|returns) \{.*\n/gm, "");
  let inlined = 0;
  const out = source.replace(importLine, (line, names, relative) => {
    const snippet = fs.readFileSync(path.join(path.dirname(file), relative), "utf8");
    const exported = [...snippet.matchAll(/^export function (\w+)\(/gm)].map((m) => m[1]);
    const wanted = names.split(",").map((n) => n.trim());
    const body = snippet.replace(/^export function /gm, "function ");
    if (/^\s*(export|import)\b/m.test(body) || wanted.some((n) => !exported.includes(n))) {
      console.error(`inline-snippets: ${relative} (imported by ${file}) is not a plain list of exported functions; leaving the build failed`);
      process.exit(1);
    }
    inlined += 1;
    return `// inlined from ${relative} by tools/inline-snippets.mjs\n${body.trimEnd()}\n`;
  });
  fs.writeFileSync(file, out);
  console.log(`inline-snippets: ${file}: ${inlined} snippet(s) inlined`);
}
