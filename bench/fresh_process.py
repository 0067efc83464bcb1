"""What a fresh process pays for its memory: one method on one of bench/adjust.py's blocks,
each run in a new process (as bench/adjust.py and a user's `phototri adjust` run it),
variants interleaved run by run, with each iteration's system time.

    .venv/bin/python bench/fresh_process.py [--models 1600] [--method bundle] [--reps 5]
        [--variant NAME=ENV=VALUE ...]

The default variants are numpy as it comes and numpy without its transparent-huge-page
advice (NUMPY_MADVISE_HUGEPAGE=0, numpy's own switch). That setting is process-wide,
so phototri does not change it; this script shows a user what it is worth on their
machine. Prints medians of wall, user and system time, peak RSS, and each iteration's
system time (GaussHelmert.solve: the factorisations' page faults fall in the first ones).
A benchmark that prints a table; no test asserts a time.
"""

from __future__ import annotations

import argparse
import json
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from adjust import SHAPES, block_dir  # noqa: E402  (the bench's own blocks)


def child(method: str, d: str) -> None:
    from phototri.runtime import pipeline
    from phototri.runtime.io.block import read_block
    from phototri.runtime.kernels.evaluate import Kernels
    from phototri.runtime.solve import gauss_helmert as GH

    solves = []
    orig = GH.GaussHelmert.solve

    def solve(*a, **k):
        s0 = resource.getrusage(resource.RUSAGE_SELF).ru_stime
        try:
            return orig(*a, **k)
        finally:
            solves.append(resource.getrusage(resource.RUSAGE_SELF).ru_stime - s0)

    GH.GaussHelmert.solve = solve
    block, kernels = read_block(d), Kernels()
    r0, t0 = resource.getrusage(resource.RUSAGE_SELF), time.perf_counter()
    res = pipeline.run(block, method=method, kernels=kernels, full_correlation=False)
    wall = time.perf_counter() - t0
    r1 = resource.getrusage(resource.RUSAGE_SELF)
    print(json.dumps({"wall": wall, "user": r1.ru_utime - r0.ru_utime, "sys": r1.ru_stime - r0.ru_stime,
                      "peak_mb": r1.ru_maxrss / 1024, "adjustment": res.timings["adjustment"],
                      "solve_sys": solves}))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--models", type=int, default=1600, choices=sorted(SHAPES))
    ap.add_argument("--method", default="bundle", choices=["developed", "classical", "bundle"])
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--variant", action="append", metavar="NAME=ENV=VALUE",
                    help="a variant's environment (repeatable); default: as is, and NUMPY_MADVISE_HUGEPAGE=0")
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "phototri-bench-blocks"))
    ap.add_argument("--child", nargs=2, metavar=("METHOD", "DIR"))
    a = ap.parse_args()
    if a.child:
        return child(*a.child)
    variants = {"numpy as it comes": {}}
    for v in a.variant or ["no huge pages=NUMPY_MADVISE_HUGEPAGE=0"]:
        parts = v.split("=", 2)
        if len(parts) != 3 or not parts[0] or not parts[1]:
            ap.error(f"--variant {v!r}: expected NAME=ENV=VALUE")
        variants[parts[0]] = {parts[1]: parts[2]}
    cache = Path(a.cache)
    cache.mkdir(parents=True, exist_ok=True)
    d = block_dir(a.models, cache, 4, True)
    runs = {name: [] for name in variants}
    for _ in range(a.reps):
        for name, env in variants.items():
            out = subprocess.run([sys.executable, __file__, "--child", a.method, str(d)], check=True,
                                 capture_output=True, text=True, env={**os.environ, **env})
            runs[name].append(json.loads(out.stdout.strip().splitlines()[-1]))
    k, m = SHAPES[a.models]
    print(f"{a.models} models ({k} x {m}), {a.method}, {a.reps} fresh processes per variant, interleaved; medians\n")
    print("| variant | wall [s] | user [s] | system [s] | adjustment [s] | peak [MB] | system per iteration [s] |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for name, rs in runs.items():
        med = {f: statistics.median(r[f] for r in rs) for f in ("wall", "user", "sys", "adjustment", "peak_mb")}
        its = [statistics.median(r["solve_sys"][i] for r in rs) for i in range(min(len(r["solve_sys"]) for r in rs))]
        print(f"| {name} | {med['wall']:.3f} | {med['user']:.3f} | {med['sys']:.3f} | {med['adjustment']:.3f} | "
              f"{med['peak_mb']:.0f} | {', '.join(f'{x:.3f}' for x in its)} |")


if __name__ == "__main__":
    main()
