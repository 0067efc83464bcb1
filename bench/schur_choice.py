"""The two eliminations of the reduced system S on the bench blocks: what runtime/solve/schur.py's
choice (WIDE_LEVEL) rests on.

    .venv/bin/python bench/schur_choice.py [--sizes 4,40,400,1600] [--reps 3] [--methods bundle,developed]

For each block (bench/adjust.py's, from its cache) and method: the widest breadth-first
level's share of S, the flops of the level elimination and of the nested-dissection
fronts, and the adjustment stage's time by each (in this process, the two alternating,
median of --reps; the first run of each is a warm-up), and which one PointSchur takes. A
benchmark that prints a table; no test asserts a time.
"""

from __future__ import annotations

import argparse
import os
import statistics
import sys
import tempfile
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from adjust import block_dir  # noqa: E402  (the bench's own blocks)
from phototri.runtime import pipeline  # noqa: E402
from phototri.runtime.io.block import read_block  # noqa: E402
from phototri.runtime.solve import multifrontal, normal, schur  # noqa: E402

# the subject is the point elimination's S: the bundle's small blocks, which the runtime hands
# to its normal equations (runtime/solve/normal.py), too
normal.DENSE_CAMERA_VARIABLES = 0


def _level_flops(level: np.ndarray) -> float:
    """Per level its Cholesky, the solve with the next level's coupling, the update of it."""
    c = np.bincount(level).astype(float)
    nxt = np.concatenate([c[1:], [0.0]])
    return float((c**3 / 3 + c**2 * nxt + c * nxt**2).sum())


def _front_flops(mf: multifrontal.Multifrontal) -> float:
    """Per front the Cholesky of its own variables, the solve for its boundary, its update."""
    nv = mf.nv.astype(float)
    nb = mf.fsize - nv
    return float((nv**3 / 3 + nv**2 * nb + nv * nb**2).sum())


def structure(blk, method: str) -> dict:
    """The first PointSchur's S: its levels and its fronts, built aside from the arguments
    PointSchur finds its levels with (in a run where every S counts as wider than a leaf:
    PointSchur does not look for the levels of one that is not), and the elimination a
    run as it is takes."""
    seen: dict = {}
    orig_levels, orig_init = schur.levels_of_cliques, schur.PointSchur.__init__
    saved = schur.LEAF

    def levels(cliques, rows, cols, sn, n_sn, from_front=False):
        level = orig_levels(cliques, rows, cols, sn, n_sn, from_front=from_front)
        if not seen:
            mf = multifrontal.Multifrontal(cliques, rows, cols, sn, n_sn, definite=-1 if from_front else 0)
            c = np.bincount(level)
            seen.update(n=len(sn), widest=int(c.max()), levels=len(c), lev_flops=_level_flops(level),
                        front_flops=_front_flops(mf), fronts=mf.n_front)
        return level

    def init(self, *a, **k):
        orig_init(self, *a, **k)
        seen.setdefault("chosen", type(self.fronts).__name__)

    try:
        schur.levels_of_cliques, schur.LEAF = levels, 0
        pipeline.run(blk, method=method)
        schur.levels_of_cliques, schur.LEAF, schur.PointSchur.__init__ = orig_levels, saved, init
        pipeline.run(blk, method=method)
    finally:
        schur.levels_of_cliques, schur.LEAF, schur.PointSchur.__init__ = orig_levels, saved, orig_init
    return seen


def timed(blk, method: str, solver: str) -> float:
    """The adjustment stage's time with S eliminated by `solver`, forced."""
    saved = schur.LEAF, schur.WIDE_LEVEL
    # levels: no S is "at most a leaf" and no level "wide"; fronts: every S is
    schur.LEAF, schur.WIDE_LEVEL = (0, 1.0) if solver == "levels" else (0, 0.0)
    try:
        return pipeline.run(blk, method=method).timings["adjustment"]
    finally:
        schur.LEAF, schur.WIDE_LEVEL = saved


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="4,40,400,1600")
    ap.add_argument("--methods", default="bundle,developed")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "phototri-bench-blocks"))
    a = ap.parse_args()
    cache = Path(a.cache)
    cache.mkdir(parents=True, exist_ok=True)
    print("| models | method | S variables | widest level / S | levels | fronts | flops fronts / levels "
          "| adjustment [s] levels | fronts | fronts / levels | chosen |")
    print("|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for n in map(int, a.sizes.split(",")):
        blk = read_block(block_dir(n, cache, 4, True))
        for method in a.methods.split(","):
            st = structure(blk, method)
            t: dict = {"levels": [], "fronts": []}
            for _ in range(a.reps + 1):
                for solver in t:
                    t[solver].append(timed(blk, method, solver))
            lv, fr = (statistics.median(t[s][1:]) for s in ("levels", "fronts"))
            print(f"| {n} | {method} | {st['n']} | {st['widest'] / st['n']:.3f} | {st['levels']} | {st['fronts']} "
                  f"| {st['front_flops'] / st['lev_flops']:.2f} | {lv:.4f} | {fr:.4f} | {fr / lv:.2f} "
                  f"| {st['chosen']} |", flush=True)


if __name__ == "__main__":
    main()
