// A small static file server for www/ on 127.0.0.1, used by `make serve` and the browser tests.
// It sends correct MIME types (application/wasm matters for streaming compilation), refuses paths
// outside the root, sends the Content-Security-Policy the page is written to satisfy, and compresses
// text and wasm with gzip for clients that accept it, as a static host would.
import http from "node:http";
import fs from "node:fs";
import zlib from "node:zlib";
import path from "node:path";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const defaultRoot = path.resolve(here, "..", "www");

/** MIME types by file extension. Anything else is served as application/octet-stream. */
export const mimeTypes = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".json": "application/json; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".jpg": "image/jpeg",
  ".ico": "image/x-icon",
  ".woff2": "font/woff2",
  ".woff": "font/woff",
  ".ttf": "font/ttf",
  ".txt": "text/plain; charset=utf-8",
  ".csv": "text/csv; charset=utf-8",
  ".map": "application/json; charset=utf-8",
};

/** The policy the page must run under: nothing leaves the origin; wasm compilation is allowed. */
export const contentSecurityPolicy = [
  "default-src 'self'",
  "script-src 'self' 'wasm-unsafe-eval'",
  "style-src 'self' 'unsafe-inline'",
  "img-src 'self' data:",
  "font-src 'self' data:",
  "connect-src 'self'",
  "object-src 'none'",
  "base-uri 'none'",
  "frame-ancestors *",
].join("; ");

/** Types worth compressing (fonts and images are compressed already). */
const compressible = /^(text\/|application\/(wasm|json)|image\/svg)/;
const gzipCache = new Map(); // file → { mtimeMs, size, body }

/** The gzip encoding of a file, computed once per version of it. */
function gzipped(file, stats) {
  const cached = gzipCache.get(file);
  if (cached && cached.mtimeMs === stats.mtimeMs && cached.size === stats.size) return cached.body;
  const body = zlib.gzipSync(fs.readFileSync(file), { level: 9 });
  gzipCache.set(file, { mtimeMs: stats.mtimeMs, size: stats.size, body });
  return body;
}

function send(response, status, body, headers = {}) {
  response.writeHead(status, {
    "Content-Type": "text/plain; charset=utf-8",
    "Content-Security-Policy": contentSecurityPolicy,
    "X-Content-Type-Options": "nosniff",
    ...headers,
  });
  response.end(body);
}

/** Map a request path to a file under root, or null when it escapes root or is malformed. */
function resolveInside(root, requestUrl) {
  let pathname;
  try {
    pathname = decodeURIComponent(new URL(requestUrl, "http://localhost").pathname);
  } catch {
    return null;
  }
  if (pathname.includes("\0")) return null;
  const candidate = path.resolve(root, "." + path.posix.normalize("/" + pathname));
  if (candidate !== root && !candidate.startsWith(root + path.sep)) return null;
  return candidate;
}

/** Start the server; resolves to { server, port, url, close() }. Port 0 picks a free port. */
export function startServer({ root = defaultRoot, port = 8000, host = "127.0.0.1", quiet = true } = {}) {
  const absoluteRoot = path.resolve(root);
  const server = http.createServer((request, response) => {
    if (request.method !== "GET" && request.method !== "HEAD") {
      send(response, 405, "method not allowed\n", { Allow: "GET, HEAD" });
      return;
    }
    let file = resolveInside(absoluteRoot, request.url);
    if (!file) {
      send(response, 400, "bad path\n");
      return;
    }
    fs.stat(file, (error, stats) => {
      if (!error && stats.isDirectory()) {
        file = path.join(file, "index.html");
        stats = fs.existsSync(file) ? fs.statSync(file) : null;
      }
      if (error || !stats || !stats.isFile()) {
        if (!quiet) console.log(`404 ${request.url}`);
        send(response, 404, "not found\n");
        return;
      }
      const type = mimeTypes[path.extname(file).toLowerCase()] || "application/octet-stream";
      const gzip = compressible.test(type) && /\bgzip\b/.test(request.headers["accept-encoding"] || "");
      const body = gzip ? gzipped(file, stats) : null;
      response.writeHead(200, {
        "Content-Type": type,
        "Content-Length": body ? body.length : stats.size,
        ...(body ? { "Content-Encoding": "gzip" } : {}),
        "Vary": "Accept-Encoding",
        "Content-Security-Policy": contentSecurityPolicy,
        "X-Content-Type-Options": "nosniff",
        "Cache-Control": "no-cache",
      });
      if (request.method === "HEAD") {
        response.end();
        return;
      }
      if (body) response.end(body);
      else fs.createReadStream(file).pipe(response);
    });
  });
  return new Promise((resolve, reject) => {
    server.once("error", reject);
    server.listen(port, host, () => {
      const actualPort = server.address().port;
      resolve({
        server,
        port: actualPort,
        url: `http://${host}:${actualPort}/`,
        close: () => new Promise((done) => { server.closeAllConnections?.(); server.close(() => done()); }),
      });
    });
  });
}

function parseArguments(argv) {
  const options = { port: 8000, root: defaultRoot };
  for (let i = 0; i < argv.length; i += 1) {
    const argument = argv[i];
    const [flag, inline] = argument.split("=", 2);
    const value = inline ?? argv[i + 1];
    if (flag === "--port" || flag === "--root") {
      if (inline === undefined) i += 1;
      if (flag === "--port") {
        options.port = Number(value);
        if (!Number.isInteger(options.port) || options.port < 0 || options.port > 65535) {
          console.error(`serve: --port ${value} is not a port number (0–65535; 0 picks a free one)`);
          process.exit(2);
        }
      } else {
        options.root = path.resolve(value);
      }
    } else if (argument === "--help" || argument === "-h") {
      console.log("usage: node tools/serve.mjs [--port 8000] [--root www]");
      process.exit(0);
    } else {
      console.error(`serve: unknown argument ${argument}`);
      process.exit(2);
    }
  }
  return options;
}

if (import.meta.url === pathToFileURL(process.argv[1] || "").href) {
  const options = parseArguments(process.argv.slice(2));
  if (!fs.existsSync(path.join(options.root, "pkg", "fullcar.js"))) {
    console.warn(`serve: ${path.join(options.root, "pkg")} has no fullcar.js yet; run \`make build\``);
  }
  startServer({ ...options, quiet: false }).then(
    ({ url }) => console.log(`Serving ${path.relative(process.cwd(), options.root) || "."} at ${url} (Ctrl-C stops)`),
    (error) => {
      console.error(`serve: cannot listen on 127.0.0.1:${options.port}: ${error.message}`);
      process.exit(1);
    },
  );
}
