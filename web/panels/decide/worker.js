// groundvib explorer: the worker of the decision panels (issue 14): the groundvib-wasm-assess wasm
// module (crates/wasm-assess), started when a panel is first used. A module worker from the
// page's own origin (CSP script-src 'self'), listed as a Trunk copy-file in web/index.html;
// its side of the calls is web/rpc/worker-serve.js, the page's web/rpc/worker-rpc.js. Calls:
//   solve({params, railway, request})            → solve_criterion's answer;
//   time_stats({state, duration_s, size: [w, h]}) → {out, bitmap}: the statistics and their
//                                                   plot, drawn here on an OffscreenCanvas;
//   area({state, band: [lo, hi], size: [w, h]})    → {out, bitmap}: the area under the PSD over
//                                                   the band (its m0), drawn here;
//   report({state, criteria, duration_s})          → the summary's content.
// `state` is the main plot as drawn ({params, options, frequency_hz, psd, mix}: with a vehicle
// mix, its streams, whose total the statistics and the summary describe); every call carries
// it, so calls may come in any order. The page (web/panels/decide/panel.js) starts one worker for the
// solver and one for the rest, and drops answers that a newer request has overtaken.
import init, { Assess, solve_criterion } from "../../groundvib-wasm-assess.js";
import { serve, withTransfer } from "../../rpc/worker-serve.js";

const ready = init({ module_or_path: new URL("../../groundvib-wasm-assess_bg.wasm", import.meta.url) });
let assess = null;

function setState(s) {
  if (!assess) assess = new Assess();
  assess.set_state(s.params, s.options, s.frequency_hz, s.psd, s.mix || null);
}

serve(ready, {
  solve({ params, railway, request }) {
    return solve_criterion(params, railway, request);
  },
  time_stats({ state, duration_s, size }) {
    setState(state);
    const canvas = new OffscreenCanvas(size[0], size[1]);
    const out = assess.time_stats(duration_s, canvas);
    const bitmap = canvas.transferToImageBitmap();
    return withTransfer({ out, bitmap }, [bitmap]);
  },
  area({ state, band, size }) {
    setState(state);
    const canvas = new OffscreenCanvas(size[0], size[1]);
    const out = assess.draw_area(band[0], band[1], canvas);
    const bitmap = canvas.transferToImageBitmap();
    return withTransfer({ out, bitmap }, [bitmap]);
  },
  report({ state, criteria, duration_s }) {
    setState(state);
    return assess.report(criteria, duration_s);
  },
});
