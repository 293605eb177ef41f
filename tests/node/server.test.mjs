// tools/serve.mjs under attack: files that cannot be read, files deleted or cut short during a
// request, symlinks out of the root; and the protocol it promises (HEAD, Range, If-None-Match,
// gzip, security headers). The server runs in this process on a free loopback port over a
// temporary folder; after every attack it must still answer the next request.
//
// The tests run as root, for whom chmod 000 changes nothing, so "a file that cannot be read" is
// made in ways that hold for root too: a FIFO named like a script (opening it for reading waits
// for a writer forever, reading it gives no data) and a directory named like a font (reading it
// fails with EISDIR). A file vanishing between the server's look and its read is provoked both
// deterministically (deleted, or truncated, after the first chunk of its answer has arrived) and
// by a bounded race of writes and deletes against requests.
import { test, before, after } from "node:test";
import assert from "node:assert/strict";
import crypto from "node:crypto";
import fs from "node:fs";
import http from "node:http";
import net from "node:net";
import os from "node:os";
import path from "node:path";
import zlib from "node:zlib";
import { execFileSync } from "node:child_process";
import { startServer } from "../../tools/serve.mjs";

const SECURITY_HEADERS = ["content-security-policy", "referrer-policy", "cross-origin-resource-policy", "permissions-policy", "x-content-type-options"];

let root, outside, server;
const script = "export const answer = 42;\n".repeat(200);
const binary = crypto.randomBytes(100_000);

before(async () => {
  root = fs.mkdtempSync(path.join(os.tmpdir(), "serve-test-root-"));
  outside = fs.mkdtempSync(path.join(os.tmpdir(), "serve-test-outside-"));
  fs.writeFileSync(path.join(root, "index.html"), "<!doctype html><title>test</title><p>served</p>\n");
  fs.writeFileSync(path.join(root, "app.js"), script);
  fs.writeFileSync(path.join(root, "font.woff2"), binary);
  fs.writeFileSync(path.join(outside, "secret.txt"), "not for the page\n");
  execFileSync("mkfifo", [path.join(root, "pipe.js")]);
  fs.mkdirSync(path.join(root, "folder.woff2"));
  fs.symlinkSync("/etc/passwd", path.join(root, "passwd.txt"));
  fs.symlinkSync(outside, path.join(root, "elsewhere"));
  fs.symlinkSync(path.join(root, "app.js"), path.join(root, "alias.js"));
  server = await startServer({ root, port: 0 });
});

after(async () => {
  await server?.close();
  fs.rmSync(root, { recursive: true, force: true });
  fs.rmSync(outside, { recursive: true, force: true });
});

/** One request on its own connection; resolves to { status, headers, body } or { error }. */
function request(pathname, { method = "GET", headers = {}, onFirstChunk, agent = false } = {}) {
  return new Promise((resolve) => {
    // A bound on a hang, not a timing assertion: an answer that stalls for 5 s is "timed out".
    let timedOut = false;
    const failure = (error) => (timedOut ? "timed out" : error.code || error.message);
    const req = http.request({ host: "127.0.0.1", port: server.port, path: pathname, method, headers, agent }, (res) => {
      const chunks = [];
      res.once("data", () => onFirstChunk?.());
      res.on("data", (chunk) => chunks.push(chunk));
      res.on("end", () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
      res.on("error", (error) => resolve({ status: res.statusCode, error: failure(error), received: Buffer.concat(chunks).length }));
    });
    req.on("error", (error) => resolve({ error: failure(error) }));
    req.setTimeout(5000, () => {
      timedOut = true;
      req.destroy(new Error("timed out"));
    });
    req.end();
  });
}

/** The server still serves the index page. */
async function assertStillAnswers() {
  const r = await request("/index.html");
  assert.equal(r.status, 200, `the server no longer answers: ${JSON.stringify(r.error ?? r.status)}`);
  assert.match(r.body.toString(), /served/);
}

test("a symlink out of the root is refused and the server still answers", async () => {
  for (const target of ["/passwd.txt", "/elsewhere/secret.txt"]) {
    const r = await request(target);
    assert.equal(r.status, 403, `${target}: ${r.status}`);
    assert.doesNotMatch(r.body.toString(), /root:|not for the page/);
    await assertStillAnswers();
  }
  // A symlink that stays inside is an ordinary file.
  const r = await request("/alias.js");
  assert.equal(r.status, 200);
  assert.equal(r.body.toString(), script);
});

test("files that cannot be read (a FIFO, a directory named like a file) give an error status", async () => {
  const fifo = await request("/pipe.js");
  assert.equal(fifo.status, 403, `FIFO: ${JSON.stringify(fifo.error ?? fifo.status)}`);
  await assertStillAnswers();
  const folder = await request("/folder.woff2");
  assert.equal(folder.status, 404);
  await assertStillAnswers();
  for (const bad of ["/%00", "/..%2f..%2fetc/passwd", "/%E0%A4%A"]) {
    const r = await request(bad);
    assert.ok(r.status === 400 || r.status === 404, `${bad}: ${r.status}`);
  }
  await assertStillAnswers();
});

test("a file deleted during its answer is sent whole; one cut short closes the connection", async () => {
  const big = crypto.randomBytes(16 << 20);
  const file = path.join(root, "big.woff2");
  fs.writeFileSync(file, big);
  // The server opened the file before answering, so deleting it leaves what it sends intact.
  const deleted = await request("/big.woff2", { onFirstChunk: () => fs.rmSync(file) });
  assert.equal(deleted.status, 200);
  assert.equal(deleted.body.length, big.length);
  assert.ok(deleted.body.equals(big), "the body is the file as it was opened");
  await assertStillAnswers();
  assert.equal((await request("/big.woff2")).status, 404, "and afterwards it is gone");

  // Truncated in place (as a rebuild rewrites a file): the promised length cannot be sent. On a
  // kept-alive connection, as a browser's, the client would wait for the missing bytes forever.
  fs.writeFileSync(file, big);
  const agent = new http.Agent({ keepAlive: true });
  const cut = await request("/big.woff2", { agent, onFirstChunk: () => fs.truncateSync(file, 0) });
  agent.destroy();
  assert.ok(cut.error, `a truncated answer is an error for the client, not a hang or a short 200: ${JSON.stringify(cut.status)}`);
  assert.notEqual(cut.error, "timed out");
  await assertStillAnswers();
  fs.rmSync(file, { force: true });
});

test("a race of writes and deletes against requests: every answer is whole or 404", async () => {
  for (const [name, headers] of [["race.js", { "accept-encoding": "gzip" }], ["race.woff2", {}]]) {
    const file = path.join(root, name);
    const content = Buffer.from("x".repeat(8192));
    const seen = {};
    for (let i = 0; i < 150; i += 1) {
      fs.writeFileSync(file, content);
      const pending = request(`/${name}`, { headers });
      // Delete at varying points of the request: before it is read, during stat, during the read.
      if (i % 3 === 1) await new Promise((resolve) => setImmediate(resolve));
      if (i % 3 === 2) await new Promise((resolve) => setTimeout(resolve, 1));
      fs.rmSync(file, { force: true });
      const r = await pending;
      seen[r.status] = (seen[r.status] ?? 0) + 1;
      assert.ok(r.status === 200 || r.status === 404, `${name} #${i}: ${JSON.stringify(r.error ?? r.status)}`);
      if (r.status === 200) {
        const body = r.headers["content-encoding"] === "gzip" ? zlib.gunzipSync(r.body) : r.body;
        assert.ok(body.equals(content), `${name} #${i}: a partial body`);
      }
    }
    await assertStillAnswers();
  }
});

test("Range: 206 with the right bytes and Content-Range; 416 when unsatisfiable", async () => {
  const size = binary.length;
  for (const [range, start, end] of [["bytes=10-19", 10, 19], ["bytes=-5", size - 5, size - 1], [`bytes=${size - 3}-`, size - 3, size - 1], ["bytes=99990-200000", 99990, size - 1]]) {
    const r = await request("/font.woff2", { headers: { range } });
    assert.equal(r.status, 206, range);
    assert.equal(r.headers["content-range"], `bytes ${start}-${end}/${size}`);
    assert.equal(Number(r.headers["content-length"]), end - start + 1);
    assert.ok(r.body.equals(binary.subarray(start, end + 1)), `${range}: the bytes`);
  }
  // A range of a compressible file is of its identity encoding, even when gzip is accepted.
  const text = await request("/app.js", { headers: { range: "bytes=0-5", "accept-encoding": "gzip" } });
  assert.equal(text.status, 206);
  assert.equal(text.headers["content-encoding"], undefined);
  assert.equal(text.body.toString(), script.slice(0, 6));
  for (const range of [`bytes=${size}-`, "bytes=200000-300000", "bytes=-0"]) {
    const r = await request("/font.woff2", { headers: { range } });
    assert.equal(r.status, 416, range);
    assert.equal(r.headers["content-range"], `bytes */${size}`);
  }
  // A malformed or multiple range is ignored: the whole file.
  const whole = await request("/font.woff2", { headers: { range: "bytes=0-1,5-6" } });
  assert.equal(whole.status, 200);
  assert.ok(whole.body.equals(binary));
  // If-Range with another version's tag: the whole file, not a piece of the wrong version.
  const stale = await request("/font.woff2", { headers: { range: "bytes=0-9", "if-range": '"an-old-version"' } });
  assert.equal(stale.status, 200);
  const { headers } = await request("/font.woff2");
  const fresh = await request("/font.woff2", { headers: { range: "bytes=0-9", "if-range": headers.etag } });
  assert.equal(fresh.status, 206);
});

test("ETag and If-None-Match: 304 without a body for the same version, 200 after a change", async () => {
  const first = await request("/app.js");
  assert.equal(first.status, 200);
  const etag = first.headers.etag;
  assert.match(etag, /^"[^"]+"$/);
  for (const tag of [etag, `W/${etag}`, `"other", ${etag}`, "*"]) {
    const r = await request("/app.js", { headers: { "if-none-match": tag } });
    assert.equal(r.status, 304, tag);
    assert.equal(r.body.length, 0);
    assert.equal(r.headers.etag, etag);
  }
  assert.equal((await request("/app.js", { headers: { "if-none-match": '"other"' } })).status, 200);
  // The gzip encoding is another representation with its own tag.
  const zipped = await request("/app.js", { headers: { "accept-encoding": "gzip" } });
  assert.equal(zipped.headers["content-encoding"], "gzip");
  assert.notEqual(zipped.headers.etag, etag);
  assert.equal((await request("/app.js", { headers: { "accept-encoding": "gzip", "if-none-match": zipped.headers.etag } })).status, 304);
  // A new version of the file has a new tag.
  const file = path.join(root, "app.js");
  fs.writeFileSync(file, script + "// changed\n");
  const changed = await request("/app.js", { headers: { "if-none-match": etag } });
  assert.equal(changed.status, 200);
  assert.notEqual(changed.headers.etag, etag);
  fs.writeFileSync(file, script);
});

/** The raw bytes of a HEAD answer, read off the socket until the server closes it. */
function rawHead(pathname, extra = "") {
  return new Promise((resolve, reject) => {
    const socket = net.connect(server.port, "127.0.0.1", () => {
      socket.write(`HEAD ${pathname} HTTP/1.1\r\nHost: 127.0.0.1\r\n${extra}Connection: close\r\n\r\n`);
    });
    const chunks = [];
    socket.on("data", (chunk) => chunks.push(chunk));
    socket.on("end", () => resolve(Buffer.concat(chunks).toString("latin1")));
    socket.on("error", reject);
    socket.setTimeout(5000, () => socket.destroy(new Error("timed out")));
  });
}

test("HEAD answers the GET headers with no body", async () => {
  for (const [pathname, extra, encoding] of [["/app.js", "", undefined], ["/app.js", "Accept-Encoding: gzip\r\n", "gzip"], ["/font.woff2", "", undefined]]) {
    const raw = await rawHead(pathname, extra);
    const [head, body] = raw.split("\r\n\r\n");
    assert.equal(body, "", `${pathname}: nothing after the headers`);
    assert.match(head, /^HTTP\/1\.1 200 /);
    const get = await request(pathname, { headers: encoding ? { "accept-encoding": encoding } : {} });
    const length = /\r\ncontent-length: (\d+)/i.exec(head)?.[1];
    assert.equal(Number(length), Number(get.headers["content-length"]), `${pathname}: HEAD announces the GET's length`);
    assert.equal(/\r\netag: (.+)/i.exec(head)?.[1], get.headers.etag);
  }
});

test("every answer carries the security headers; other methods are refused", async () => {
  for (const [pathname, options, status] of [
    ["/index.html", {}, 200],
    ["/missing.js", {}, 404],
    ["/passwd.txt", {}, 403],
    ["/font.woff2", { headers: { range: "bytes=0-0" } }, 206],
    ["/font.woff2", { headers: { range: "bytes=999999-" } }, 416],
    ["/index.html", { method: "POST" }, 405],
  ]) {
    const r = await request(pathname, options);
    assert.equal(r.status, status, pathname);
    for (const header of SECURITY_HEADERS) assert.ok(r.headers[header], `${pathname} (${status}): ${header}`);
  }
  const { headers } = await request("/index.html");
  const etag = headers.etag;
  const notModified = await request("/index.html", { headers: { "if-none-match": etag } });
  assert.equal(notModified.status, 304);
  for (const header of SECURITY_HEADERS) assert.ok(notModified.headers[header], `304: ${header}`);
  assert.equal(headers["x-content-type-options"], "nosniff");
  assert.equal(headers["referrer-policy"], "no-referrer");
  assert.equal(headers["cross-origin-resource-policy"], "same-origin");
});

test("text is sent gzip-compressed to a client that accepts it, as before", async () => {
  const r = await request("/app.js", { headers: { "accept-encoding": "gzip, br" } });
  assert.equal(r.headers["content-encoding"], "gzip");
  assert.equal(r.headers["content-type"], "text/javascript; charset=utf-8");
  assert.equal(zlib.gunzipSync(r.body).toString(), script);
  assert.ok(r.body.length < script.length / 4, `compressed to ${r.body.length} of ${script.length} bytes`);
  const font = await request("/font.woff2", { headers: { "accept-encoding": "gzip" } });
  assert.equal(font.headers["content-encoding"], undefined, "fonts are compressed already");
  assert.ok(font.body.equals(binary));
});
