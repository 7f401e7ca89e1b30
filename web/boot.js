// groundvib explorer: starts fetching and compiling the core wasm module as soon as the page
// has this script (an async module in the head), while the rest of the page's modules load;
// app.js gets the same compiled module from web/wasm.js (loadWasm() starts it once).
import { loadWasm } from "./wasm.js";

loadWasm().catch(() => {}); // app.js reports a failure
