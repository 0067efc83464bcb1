"""The developed method with and without the null-space elimination of its projection-centre
conditions (runtime/solve/nullspace.py): what schur.NULL_SPACE_FROM rests on.

    .venv/bin/python bench/null_space.py [--shapes 1x4,4x10,6x10,10x10,20x20,20x80] [--reps 9]

For each block (strips x models a strip, the paper's first setting; bench/adjust.py's own
blocks where it has the shape, from its cache) the whole run (pipeline.run) with the null
space forced on and forced off, alternating in this process after a warm-up, median of
--reps; the ratio on / off, S's size, and whether the two agree. A benchmark that prints a
table; no test asserts a time.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from adjust import SHAPES, block_dir  # noqa: E402  (the bench's own blocks)
from phototri.runtime import pipeline  # noqa: E402
from phototri.runtime.io.block import read_block  # noqa: E402
from phototri.runtime.kernels.evaluate import Kernels  # noqa: E402
from phototri.runtime.sim.simulate import simulate  # noqa: E402
from phototri.runtime.solve import schur  # noqa: E402


def block_of(shape: str, cache: Path):
    k, m = map(int, shape.split("x"))
    n = k * m
    if SHAPES.get(n) == (k, m):
        return read_block(block_dir(n, cache, 4, True))
    d = cache / f"paper-1_{k}x{m}_seed1"
    if not d.exists():
        simulate(d, preset="paper-1", strips=k, models=m, seed=1)
    return read_block(d)


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--shapes", default="1x4,4x10,6x10,10x10,20x20,20x80")
    ap.add_argument("--reps", type=int, default=9)
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "phototri-bench-blocks"))
    a = ap.parse_args()
    cache = Path(a.cache)
    cache.mkdir(parents=True, exist_ok=True)
    kernels = Kernels()
    print("| strips x models | S variables | with [s] | without [s] | with / without | max point difference [m] |")
    print("|---|---:|---:|---:|---:|---:|")
    saved = schur.NULL_SPACE_FROM
    for shape in a.shapes.split(","):
        blk = block_of(shape, cache)
        sizes = []
        orig = schur.PointSchur.__init__

        def record(self, *args, **kw):
            orig(self, *args, **kw)
            sizes.append(len(self.cam_full))

        schur.PointSchur.__init__ = record
        t: dict = {True: [], False: []}
        last = {}
        try:
            for r in range(a.reps + 1):
                for on in (True, False):
                    schur.NULL_SPACE_FROM = 0 if on else 10**12
                    t0 = time.perf_counter()
                    last[on] = pipeline.run(blk, method="developed", kernels=kernels, full_correlation=False)
                    if r:  # the first round is a warm-up
                        t[on].append(time.perf_counter() - t0)
        finally:
            schur.NULL_SPACE_FROM = saved
            schur.PointSchur.__init__ = orig
        w, wo = statistics.median(t[True]), statistics.median(t[False])
        pa, pb = last[True].points, last[False].points
        diff = max(float(np.abs(np.subtract(pa[p], pb[p])).max()) for p in pb)
        print(f"| {shape.replace('x', ' x ')} | {sizes[0]} | {w:.4f} | {wo:.4f} | {w / wo:.2f} | {diff:.1e} |", flush=True)


if __name__ == "__main__":
    main()
