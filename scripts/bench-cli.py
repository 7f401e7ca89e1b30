#!/usr/bin/env python3
"""Whole-process time of `groundvib psd` (paper case, log axis 0.5-100 Hz), per frequency: an
old binary against a new one, alternating in one run, best of N wall-clock runs; the new one on
one thread (--threads 1) and on every core.

    python3 scripts/bench-cli.py OLD_BINARY NEW_BINARY [N=7] [POINTS=20000]

Build the old binary from the old commit (`git worktree add`, `cargo build --release --bin
groundvib`) and the new one here. Not used by the build or the tests.
"""
import subprocess
import sys
import time

if len(sys.argv) < 3:
    sys.exit(__doc__)
old, new = sys.argv[1], sys.argv[2]
N = int(sys.argv[3]) if len(sys.argv) > 3 else 7
P = int(sys.argv[4]) if len(sys.argv) > 4 else 20000
cmds = {
    "old": [old, "psd", "--points", str(P)],
    "new --threads 1": [new, "psd", "--points", str(P), "--threads", "1"],
    "new (every core)": [new, "psd", "--points", str(P)],
}
best = {k: float("inf") for k in cmds}
for _ in range(N):
    for k, c in cmds.items():
        t = time.perf_counter()
        subprocess.run(c, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, check=True)
        best[k] = min(best[k], time.perf_counter() - t)
for k, t in best.items():
    print(f"{k}: best of {N} {t * 1e3:.1f} ms for {P} points = {t / P * 1e6:.2f} us per frequency")
print(f"old/new (one thread) = {best['old'] / best['new --threads 1']:.2f}")
