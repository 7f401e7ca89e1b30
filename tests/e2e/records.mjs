// The large record file of the measured-data figures, written the same way by the e2e test
// (tests/e2e/measured.test.mjs), the page benchmark (scripts/bench-page.mjs) and the long-task
// probe (scripts/probe-record-longtask.mjs): three stations at 500 Hz, a seeded sine in noise.
import { createWriteStream } from "node:fs";
import { stat } from "node:fs/promises";

/** Write `rows` rows (400 000: 14.5 MB) to `path`; resolves to the file's size in bytes. */
export async function writeRecords(path, rows = 400_000) {
  const out = createWriteStream(path);
  const write = (s) => new Promise((ok) => (out.write(s) ? ok() : out.once("drain", ok)));
  await write("time_s,a10m,a30m,a70m\n");
  let seed = 12345;
  const rnd = () => (seed = (seed * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5;
  for (let i = 0; i < rows; ) {
    let block = "";
    for (let k = 0; k < 5000 && i < rows; k++, i++) {
      const t = i / 500;
      const s = Math.sin(2 * Math.PI * 8 * t) * 1e-3;
      block += `${t.toFixed(3)},${(s + 2e-4 * rnd()).toExponential(3)},${(0.5 * s + 2e-4 * rnd()).toExponential(3)},${(0.2 * s + 2e-4 * rnd()).toExponential(3)}\n`;
    }
    await write(block);
  }
  await new Promise((ok) => out.end(ok));
  return (await stat(path)).size;
}
