// The browser tests' one static server, on 127.0.0.1 (a free port). It serves
// .wasm as application/wasm, can mount web/ under another path (the widget served
// from a "CDN" folder that is not the page's), serve pages a test writes in memory,
// and send a Content-Security-Policy header. It logs every response (path, bytes,
// the file it came from, its gzip -9 size on demand), so a test can count the wasm
// downloads and measure what a first load downloads.

import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";
import { gzipSync } from "node:zlib";

const TYPES = {
  ".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8", ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8", ".wasm": "application/wasm", ".json": "application/json",
  ".png": "image/png", ".svg": "image/svg+xml", ".woff2": "font/woff2", ".ts": "text/plain",
};

/**
 * `mounts`: { "/url/prefix/": "/a/folder" }, longest prefix first; `pages`:
 * { "/path.html": "text" } (served by their extension's type); `csp`: a
 * Content-Security-Policy value for HTML responses. The URL has no trailing slash.
 */
export async function serveWidget({ mounts, pages = {}, csp = null }) {
  const table = Object.entries(mounts).map(([prefix, dir]) => [prefix, resolve(dir)])
    .sort((a, b) => b[0].length - a[0].length);
  const log = [];
  const server = createServer(async (req, res) => {
    const path = decodeURIComponent(new URL(req.url, "http://x").pathname);
    const headers = { "cache-control": "no-store" };
    try {
      let body;
      let type;
      let file = null;
      if (path in pages) {
        body = Buffer.from(pages[path]);
        type = TYPES[extname(path)] || TYPES[".html"];
      } else {
        const hit = table.find(([prefix]) => path.startsWith(prefix));
        if (!hit) throw new Error("no mount");
        const [prefix, base] = hit;
        file = normalize(join(base, path.slice(prefix.length)));
        if (!file.startsWith(base)) {
          res.writeHead(403).end();
          return;
        }
        if ((await stat(file)).isDirectory()) file = join(file, "index.html");
        body = await readFile(file);
        type = TYPES[extname(file)] || "application/octet-stream";
      }
      if (csp && type.startsWith("text/html")) headers["content-security-policy"] = csp;
      let gzip = null;
      log.push({
        path, bytes: body.length, file,
        // Compressed only when a test asks: most responses are never weighed.
        get gzip() { return (gzip ??= gzipSync(body, { level: 9 }).length); },
      });
      res.writeHead(200, { ...headers, "content-type": type });
      res.end(body);
    } catch {
      log.push({ path, status: 404 });
      res.writeHead(404).end("not found");
    }
  });
  await new Promise((ok) => server.listen(0, "127.0.0.1", ok));
  const { port } = server.address();
  return { url: `http://127.0.0.1:${port}`, log, close: () => new Promise((ok) => server.close(ok)) };
}

/** `root` (web/, usually) at "/"; the URL ends with a slash. */
export async function serve(root) {
  const site = await serveWidget({ mounts: { "/": root } });
  return { ...site, url: `${site.url}/` };
}
