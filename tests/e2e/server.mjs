// A tiny static file server for dist/ on 127.0.0.1 (test use only).
import { createServer } from "node:http";
import { readFile, stat } from "node:fs/promises";
import { extname, join, normalize, resolve } from "node:path";

const TYPES = {
  ".html": "text/html; charset=utf-8",
  ".js": "text/javascript; charset=utf-8",
  ".mjs": "text/javascript; charset=utf-8",
  ".css": "text/css; charset=utf-8",
  ".wasm": "application/wasm",
  ".svg": "image/svg+xml",
  ".png": "image/png",
  ".json": "application/json",
};

/**
 * Serve `root` on 127.0.0.1 at a free port; resolves to {url, close}. With `prefix` (e.g.
 * "/sub/path/") the files are served under that path only (anything else is a 404), as from
 * a sub-path of a static host; `url` then ends with the prefix. `headers`: extra response
 * headers of every file found (e.g. the CORS header that docs/guide-embed.md documents), or a
 * function of the file's path in the site returning them. Each served server is its own
 * origin (its own port): two servers are two origins, as for the embedding tests.
 */
export function serve(root, { prefix = "/", headers = {} } = {}) {
  const base = resolve(root);
  const pre = prefix.endsWith("/") ? prefix : `${prefix}/`;
  const server = createServer(async (req, res) => {
    try {
      const full = decodeURIComponent(new URL(req.url, "http://x").pathname);
      if (!full.startsWith(pre)) {
        res.writeHead(404).end("not found");
        return;
      }
      const path = `/${full.slice(pre.length)}`;
      let file = normalize(join(base, path));
      if (!file.startsWith(base)) {
        res.writeHead(403).end();
        return;
      }
      if ((await stat(file).catch(() => null))?.isDirectory()) file = join(file, "index.html");
      const body = await readFile(file);
      const extra = typeof headers === "function" ? headers(path) : headers;
      res.writeHead(200, { "content-type": TYPES[extname(file)] || "application/octet-stream", ...extra });
      res.end(body);
    } catch {
      res.writeHead(404).end("not found");
    }
  });
  return new Promise((ok) => {
    server.listen(0, "127.0.0.1", () => {
      const { port } = server.address();
      ok({ url: `http://127.0.0.1:${port}${pre}`, close: () => new Promise((c) => server.close(c)) });
    });
  });
}
