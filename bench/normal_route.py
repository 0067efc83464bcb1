"""The bundle's two routes through the bordered system, on the real UAV block and on simulated
strips and blocks: the normal equations with a dense reduced camera system
(runtime/solve/normal.py) against the point elimination (runtime/solve/schur.py), and the
work ratio that chooses between them (normal.DENSE_WORK_RATIO).

    .venv/bin/python bench/normal_route.py [--reps 5]

For each block: the camera unknowns, the points, the work ratio (the dense route's flops over
the point elimination's blocks', NormalSchur's own estimate), the route the runtime takes,
and the bundle's adjustment stage (pipeline.run timings["adjustment"]) by each route forced,
alternating in this process after a warm-up, medians of --reps; ratio = point elimination /
normal equations (> 1: the normal equations faster). The UAV block as tests/data/uav-block/block
gives it (calibration fixed, its local frame). A benchmark that prints a table; no test
asserts a time.
"""

from __future__ import annotations

import argparse
import statistics
import tempfile
from pathlib import Path

import numpy as np

from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve import gauss_helmert as GH
from phototri.runtime.solve import normal

ROOT = Path(__file__).resolve().parents[1]
SIMULATED = [(1, 4), (3, 8), (4, 8), (2, 16), (3, 12), (4, 12), (8, 12)]   # strips x models, paper-1 preset


def work_ratio(block, kernels) -> tuple[float, int, int, str]:
    """NormalSchur's own estimate on the block's bundle system (the dense route forced to be
    built), its camera unknowns and points, and the route the runtime takes."""
    seen = []
    orig = GH.GaussHelmert.__init__

    def init(self, batches, n_unknown, points=None):
        orig(self, batches, n_unknown, points)
        seen.append((batches, n_unknown, list(self.offsets), self.n_cond, points, type(self.schur).__name__))

    GH.GaussHelmert.__init__ = init
    try:
        pipeline.run(block, method="bundle", kernels=kernels, full_correlation=False)
    finally:
        GH.GaussHelmert.__init__ = orig
    batches, nu, offsets, nc, points, taken = seen[0]
    saved = normal.DENSE_WORK_RATIO, normal.DENSE_CAMERA_VARIABLES
    normal.DENSE_WORK_RATIO, normal.DENSE_CAMERA_VARIABLES = np.inf, 10**9
    try:
        ns = normal.NormalSchur(batches, nu, offsets, nc, points)
    finally:
        normal.DENSE_WORK_RATIO, normal.DENSE_CAMERA_VARIABLES = saved
    return ns.work_ratio, ns.n_cam, ns.n_pt, taken


def timed(block, kernels, reps: int) -> dict[str, float]:
    """The adjustment stage by each route forced, alternating; medians."""
    routes = {"normal equations": (np.inf, 10**9), "point elimination": (0, 0)}
    saved = normal.DENSE_WORK_RATIO, normal.DENSE_CAMERA_VARIABLES
    times = {k: [] for k in routes}
    try:
        for rep in range(reps + 1):
            for name, (ratio, limit) in routes.items():
                normal.DENSE_WORK_RATIO, normal.DENSE_CAMERA_VARIABLES = ratio, limit
                t = pipeline.run(block, method="bundle", kernels=kernels, full_correlation=False).timings["adjustment"]
                if rep:   # the first round warms up
                    times[name].append(t)
    finally:
        normal.DENSE_WORK_RATIO, normal.DENSE_CAMERA_VARIABLES = saved
    return {k: statistics.median(v) for k, v in times.items()}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=5)
    a = ap.parse_args()
    kernels = Kernels()
    blocks = [("UAV block (tests/data/uav-block)", read_block(ROOT / "tests" / "data" / "uav-block" / "block"))]
    with tempfile.TemporaryDirectory() as tmp:
        for strips, models in SIMULATED:
            d = Path(tmp) / f"s{strips}m{models}"
            simulate(d, preset="paper-1", strips=strips, models=models, seed=1)
            blocks.append((f"simulated paper-1, {strips} x {models} models", read_block(d)))
        print(f"The bundle's adjustment stage by each route, medians of {a.reps} after a warm-up; "
              f"the runtime takes the normal equations up to a work ratio of {normal.DENSE_WORK_RATIO:g}.\n")
        print("| block | camera unknowns | points | work ratio | runtime's route | normal equations [s] | "
              "point elimination [s] | ratio |")
        print("|---|---:|---:|---:|---|---:|---:|---:|")
        for name, block in blocks:
            ratio, n_cam, n_pt, taken = work_ratio(block, kernels)
            t = timed(block, kernels, a.reps)
            print(f"| {name} | {n_cam} | {n_pt} | {ratio:.0f} | {taken} | {t['normal equations']:.3f} | "
                  f"{t['point elimination']:.3f} | {t['point elimination'] / t['normal equations']:.2f} |")


if __name__ == "__main__":
    main()
