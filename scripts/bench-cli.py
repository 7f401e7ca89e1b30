#!/usr/bin/env python3
"""Whole-process time of `groundvib psd` (paper case, log axis 0.5-100 Hz), per frequency: an
old binary against a new one, alternating in one run, over N wall-clock runs each.

    python3 scripts/bench-cli.py OLD_BINARY NEW_BINARY [N=7] [POINTS=20000] [--same]

Without --same: the old binary as it runs by default, the new one on one thread (--threads 1)
and on every core; the best of N each (for an old binary without --threads). With --same: both
binaries on one thread and on every core, with the best, the 10th percentile and the median of
N each (the development machine's timings spread widely from run to run, so a best alone can
mislead).

Build the old binary from the old commit (`git worktree add`, `cargo build --release --bin
groundvib`) and the new one here. Not used by the build or the tests.
"""
import os
import subprocess
import sys
import time

args = [a for a in sys.argv[1:] if a != "--same"]
same = "--same" in sys.argv[1:]
if len(args) < 2:
    sys.exit(__doc__)
old, new = args[0], args[1]
N = int(args[2]) if len(args) > 2 else 7
P = int(args[3]) if len(args) > 3 else 20000
cores = str(os.cpu_count() or 1)
if same:
    cmds = {
        f"{name} --threads {t}": [b, "psd", "--points", str(P), "--threads", t]
        for t in ("1", cores)
        for name, b in (("old", old), ("new", new))
    }
else:
    cmds = {
        "old": [old, "psd", "--points", str(P)],
        "new --threads 1": [new, "psd", "--points", str(P), "--threads", "1"],
        "new (every core)": [new, "psd", "--points", str(P)],
    }
times = {k: [] for k in cmds}
for _ in range(N):
    for k, c in cmds.items():
        t = time.perf_counter()
        subprocess.run(c, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        times[k].append(time.perf_counter() - t)
per = lambda t: f"{t * 1e3:.1f} ms = {t / P * 1e6:.2f} us per frequency"
for k, ts in times.items():
    ts.sort()
    if same:
        print(f"{k}: of {N} runs for {P} points, best {per(ts[0])}; 10th percentile "
              f"{per(ts[len(ts) // 10])}; median {per(ts[len(ts) // 2])}")
    else:
        print(f"{k}: best of {N} {per(ts[0])} for {P} points")
if same:
    for t in ("1", cores):
        o, n = times[f"old --threads {t}"], times[f"new --threads {t}"]
        print(f"new/old on {t} thread(s): best {n[0] / o[0]:.2f}, median "
              f"{n[len(n) // 2] / o[len(o) // 2]:.2f}")
else:
    print(f"old/new (one thread) = {times['old'][0] / times['new --threads 1'][0]:.2f}")
