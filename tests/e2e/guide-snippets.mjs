// The snippets of docs/guide-embed.md, for the end-to-end tests that follow them as written:
// each is the code block after a `<!-- snippet: NAME -->` line, with the guide's stand-in
// addresses (the explorer at https://explorer.example/groundvib/) replaced by the test server's.
import { readFile } from "node:fs/promises";

const GUIDE = new URL("../../docs/guide-embed.md", import.meta.url);
/** The guide's stand-in for the explorer's URL and its origin. */
export const EXPLORER = "https://explorer.example/groundvib/";
const EXPLORER_ORIGIN = "https://explorer.example";

/** The code block named `name` in the guide, with the explorer at `explorerUrl` (ends with "/"). */
export async function snippet(name, explorerUrl = EXPLORER) {
  const text = await readFile(GUIDE, "utf8");
  const at = text.indexOf(`<!-- snippet: ${name} -->`);
  if (at < 0) throw new Error(`docs/guide-embed.md has no snippet ${name}`);
  const m = /```[\w-]*\n([\s\S]*?)\n```/.exec(text.slice(at));
  if (!m) throw new Error(`docs/guide-embed.md: the snippet ${name} has no code block`);
  return m[1].split(EXPLORER).join(explorerUrl).split(EXPLORER_ORIGIN).join(new URL(explorerUrl).origin);
}

/** The response headers of a `_headers` file's text (its indented "Name: value" lines), lower-cased names. */
export function headersOf(text) {
  const out = {};
  for (const line of text.split("\n")) {
    const m = /^\s+([\w-]+):\s*(.+)$/.exec(line);
    if (m) out[m[1].toLowerCase()] = m[2].trim();
  }
  return out;
}
