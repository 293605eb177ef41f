// A small static file server for www/ on 127.0.0.1, used by `make serve` and the browser tests.
// It sends correct MIME types (application/wasm matters for streaming compilation), serves only
// regular files whose real path lies inside the root, sends the Content-Security-Policy the page is
// written to satisfy and the usual security headers, answers HEAD, Range (206/416) and
// If-None-Match (304), and compresses text and wasm with gzip for clients that accept it, as a
// static host would. No file error stops it: `make build` rewrites www/pkg while a page is open, so
// a file may vanish, change or be replaced by anything between two requests or during one.
import http from "node:http";
import fs from "node:fs";
import zlib from "node:zlib";
import path from "node:path";
import { pipeline } from "node:stream";
import { promisify } from "node:util";
import { fileURLToPath, pathToFileURL } from "node:url";

const here = path.dirname(fileURLToPath(import.meta.url));
const defaultRoot = path.resolve(here, "..", "www");
const gzip = promisify(zlib.gzip);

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

/**
 * Headers sent with every answer: the page's CSP; no referrer to other sites; its files are not
 * for other origins' pages; no powerful feature (the page uses none); no type sniffing.
 */
export const securityHeaders = {
  "Content-Security-Policy": contentSecurityPolicy,
  "Referrer-Policy": "no-referrer",
  "Cross-Origin-Resource-Policy": "same-origin",
  "Permissions-Policy": "camera=(), microphone=(), geolocation=(), payment=(), usb=()",
  "X-Content-Type-Options": "nosniff",
};

/** Types worth compressing (fonts and images are compressed already). */
const compressible = /^(text\/|application\/(wasm|json)|image\/svg)/;
/** Gzip encodings by real path, each valid for one version of its file (device, inode, size, mtime). */
const gzipCache = new Map();
const GZIP_CACHE_BYTES = 64 << 20;

/** An identifier of one version of a file; also its strong ETag (with the encoding appended). */
const versionOf = (stats) => `${stats.dev.toString(36)}-${stats.ino.toString(36)}-${stats.size.toString(36)}-${Math.round(stats.mtimeMs * 1000).toString(36)}`;

/** The gzip encoding of an open file, computed once per version of it. */
async function gzipped(handle, realPath, stats) {
  const version = versionOf(stats);
  const cached = gzipCache.get(realPath);
  if (cached && cached.version === version) return cached.body;
  const data = await readExactly(handle, stats.size);
  const body = await gzip(data, { level: 9 });
  gzipCache.delete(realPath);
  gzipCache.set(realPath, { version, body });
  // Oldest first out, so that a long session of rebuilds does not grow the cache without bound.
  let total = 0;
  for (const entry of gzipCache.values()) total += entry.body.length;
  for (const [key, entry] of gzipCache) {
    if (total <= GZIP_CACHE_BYTES) break;
    gzipCache.delete(key);
    total -= entry.body.length;
  }
  return body;
}

/** Reads `size` bytes from the start of an open file; a file cut short meanwhile is an error. */
async function readExactly(handle, size) {
  const buffer = Buffer.alloc(size);
  let offset = 0;
  while (offset < size) {
    const { bytesRead } = await handle.read(buffer, offset, size - offset, offset);
    if (bytesRead === 0) throw Object.assign(new Error("the file became shorter while it was read"), { code: "ESHORT" });
    offset += bytesRead;
  }
  return buffer;
}

/** Sends a short plain-text answer (errors, 304, 416) unless the headers are gone already. */
function send(request, response, status, body, headers = {}) {
  if (response.headersSent) {
    response.destroy();
    return;
  }
  response.writeHead(status, {
    "Content-Type": "text/plain; charset=utf-8",
    "Content-Length": Buffer.byteLength(body),
    ...securityHeaders,
    ...headers,
  });
  response.end(request.method === "HEAD" ? undefined : body);
}

/** Map a request path to a path under root, or null when it escapes root or is malformed. */
function resolveInside(root, requestUrl) {
  let pathname;
  try {
    pathname = decodeURIComponent(new URL(requestUrl, "http://localhost").pathname);
  } catch {
    return null;
  }
  if (pathname.includes("\0")) return null;
  const candidate = path.resolve(root, "." + path.posix.normalize("/" + pathname));
  if (!isInside(root, candidate)) return null;
  return candidate;
}

const isInside = (root, candidate) => candidate === root || candidate.startsWith(root + path.sep);

/**
 * Opens what a request names: its real path must lie inside root (a symlink out of it is refused),
 * a directory stands for its index.html, and only a regular file is served. The file is opened
 * before it is examined (fstat on the open descriptor), so what is checked is what is sent: a
 * file replaced or deleted afterwards no longer matters. Resolves to { handle, stats, realPath }
 * or { status, message }.
 */
async function openInside(root, file, depth = 0) {
  let realPath;
  try {
    realPath = await fs.promises.realpath(file);
  } catch {
    return { status: 404, message: "not found\n" };
  }
  if (!isInside(root, realPath)) return { status: 403, message: "forbidden: the path leads outside the served folder\n" };
  let handle;
  try {
    // O_NONBLOCK: opening a FIFO must not wait for a writer; O_NOFOLLOW: a symlink put in place
    // since realpath() is refused rather than followed.
    handle = await fs.promises.open(realPath, fs.constants.O_RDONLY | fs.constants.O_NONBLOCK | fs.constants.O_NOFOLLOW);
    const stats = await handle.stat();
    if (stats.isDirectory() && depth === 0) {
      await handle.close();
      return openInside(root, path.join(realPath, "index.html"), 1);
    }
    if (!stats.isFile()) {
      await handle.close();
      return stats.isDirectory() ? { status: 404, message: "not found\n" } : { status: 403, message: "forbidden: not a regular file\n" };
    }
    return { handle, stats, realPath };
  } catch (error) {
    await handle?.close().catch(() => {});
    return error.code === "ENOENT" ? { status: 404, message: "not found\n" } : { status: 403, message: `forbidden: the file cannot be read (${error.code || "error"})\n` };
  }
}

/** Whether an If-None-Match header matches the ETag (weak comparison, RFC 9110 §13.1.2). */
function noneMatchHits(header, etag) {
  if (header === undefined) return false;
  if (header.trim() === "*") return true;
  const opaque = (tag) => tag.trim().replace(/^W\//, "");
  return header.split(",").some((tag) => opaque(tag) === opaque(etag));
}

/**
 * One byte range of a file of `size` bytes from a Range header: { start, end } (inclusive),
 * "unsatisfiable", or null to answer with the whole file (no header, another unit, several ranges
 * or a malformed one, which RFC 9110 §14.2 lets a server ignore).
 */
function parseRange(header, size) {
  if (header === undefined) return null;
  const match = /^bytes=(\d*)-(\d*)$/.exec(header.trim());
  if (!match || (match[1] === "" && match[2] === "")) return null;
  if (size === 0) return "unsatisfiable";
  if (match[1] === "") {
    const suffix = Number(match[2]);
    if (suffix === 0) return "unsatisfiable";
    return { start: Math.max(0, size - suffix), end: size - 1 };
  }
  const start = Number(match[1]);
  const end = match[2] === "" ? size - 1 : Math.min(Number(match[2]), size - 1);
  if (match[2] !== "" && Number(match[2]) < start) return null;
  if (start >= size) return "unsatisfiable";
  return { start, end };
}

/** Answers one request; every error becomes a status, never an exception. */
async function handle(root, request, response, log) {
  if (request.method !== "GET" && request.method !== "HEAD") {
    send(request, response, 405, "method not allowed\n", { Allow: "GET, HEAD" });
    return;
  }
  const file = resolveInside(root, request.url);
  if (!file) {
    send(request, response, 400, "bad path\n");
    return;
  }
  const opened = await openInside(root, file);
  if (!opened.handle) {
    log(`${opened.status} ${request.url}`);
    send(request, response, opened.status, opened.message);
    return;
  }
  const { handle, stats, realPath } = opened;
  let streaming = false;
  try {
    const type = mimeTypes[path.extname(realPath).toLowerCase()] || "application/octet-stream";
    const rangeHeader = request.headers.range;
    const ifRange = request.headers["if-range"];
    const identityTag = `"${versionOf(stats)}"`;
    // A range is of the identity encoding; If-Range (an ETag) keeps it only for this version.
    const range = ifRange !== undefined && ifRange.trim() !== identityTag ? null : parseRange(rangeHeader, stats.size);
    const useGzip = range === null && compressible.test(type) && /\bgzip\b/.test(request.headers["accept-encoding"] || "");
    const etag = useGzip ? `"${versionOf(stats)}-gzip"` : identityTag;
    const common = {
      ...securityHeaders,
      "Content-Type": type,
      "Vary": "Accept-Encoding",
      "Cache-Control": "no-cache",
      "ETag": etag,
      "Last-Modified": new Date(stats.mtimeMs).toUTCString(),
      "Accept-Ranges": "bytes",
    };
    if (noneMatchHits(request.headers["if-none-match"], etag)) {
      response.writeHead(304, { ...securityHeaders, "ETag": etag, "Vary": "Accept-Encoding", "Cache-Control": "no-cache" });
      response.end();
      return;
    }
    if (range === "unsatisfiable") {
      send(request, response, 416, "range not satisfiable\n", { "Content-Range": `bytes */${stats.size}`, "Accept-Ranges": "bytes" });
      return;
    }
    if (useGzip) {
      const body = await gzipped(handle, realPath, stats);
      response.writeHead(200, { ...common, "Content-Encoding": "gzip", "Content-Length": body.length });
      response.end(request.method === "HEAD" ? undefined : body);
      return;
    }
    const { start, end } = range ?? { start: 0, end: stats.size - 1 };
    const length = Math.max(0, end - start + 1);
    response.writeHead(range ? 206 : 200, {
      ...common,
      "Content-Length": length,
      ...(range ? { "Content-Range": `bytes ${start}-${end}/${stats.size}` } : {}),
    });
    if (request.method === "HEAD" || length === 0) {
      response.end();
      return;
    }
    let sent = 0;
    const stream = handle.createReadStream({ start, end, autoClose: true });
    streaming = true;
    stream.on("data", (chunk) => { sent += chunk.length; });
    // A file cut short while it streams ends the stream early: the promised length cannot be
    // sent, so the connection is closed at once and the client sees a truncated answer, not a hang.
    stream.on("end", () => {
      if (sent < length) {
        log(`aborted ${request.url}: the file became shorter, ${sent} of ${length} bytes sent`);
        response.destroy();
      }
    });
    pipeline(stream, response, (error) => {
      if (error) {
        log(`aborted ${request.url} after ${sent} of ${length} bytes (${error.code || error.message})`);
        response.destroy();
      }
    });
  } catch (error) {
    log(`500 ${request.url} (${error.code || error.message})`);
    send(request, response, error.code === "ESHORT" ? 503 : 500, `the file could not be read (${error.code || "error"}); try again\n`, { "Retry-After": "1" });
  } finally {
    if (!streaming) await handle.close().catch(() => {});
  }
}

/** Start the server; resolves to { server, port, url, close() }. Port 0 picks a free port. */
export async function startServer({ root = defaultRoot, port = 8000, host = "127.0.0.1", quiet = true } = {}) {
  // The root's own real path: a root reached through a symlink (a temporary folder) still serves.
  const absoluteRoot = await fs.promises.realpath(path.resolve(root));
  const log = quiet ? () => {} : (line) => console.log(line);
  const server = http.createServer((request, response) => {
    response.on("error", () => response.destroy());
    handle(absoluteRoot, request, response, log).catch((error) => {
      log(`500 ${request.url} (${error.message})`);
      send(request, response, 500, "internal error\n");
    });
  });
  server.on("clientError", (error, socket) => {
    if (socket.writable && !socket.destroyed) socket.end("HTTP/1.1 400 Bad Request\r\nConnection: close\r\n\r\n");
    else socket.destroy();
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
      console.error(`serve: cannot serve ${options.root} on 127.0.0.1:${options.port}: ${error.message}`);
      process.exit(1);
    },
  );
}
