"""sigma0 over seeds, for the figures quoted in docs/experiment.md and tests/test_*.py.

    .venv/bin/python bench/sigma0.py [--seeds 50]

paper-1 with image noise only (no distortion, no smear): the developed method's sigma0
(its relative orientation held exact), and the rigorous method's (both options) with every
model measured on its own and with one row per photo copied into both of its models.
"""

from __future__ import annotations

import argparse
import tempfile
from pathlib import Path

import numpy as np
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.sim.simulate import simulate


def sigma0s(method: str, seeds: int, shared_rows: bool, **options) -> np.ndarray:
    k = Kernels()
    out = []
    with tempfile.TemporaryDirectory() as tmp:
        for seed in range(1, seeds + 1):
            d = Path(tmp) / f"{seed}"
            simulate(d, preset="paper-1", seed=seed, distortion_mm=0.0, smear_mm=0.0, shared_rows=shared_rows)
            out.append(pipeline.run(read_block(d), method=method, kernels=k, **options).adjusted.sigma0)
    return np.array(out)


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--seeds", type=int, default=50)
    a = ap.parse_args()
    both = dict(link_rotations=True, efficient_triangulation=True)
    rows = [("developed, per-model rows", sigma0s("developed", a.seeds, False)),
            ("rigorous (both options), per-model rows", sigma0s("rigorous", a.seeds, False, **both)),
            ("rigorous (both options), rows copied per model", sigma0s("rigorous", a.seeds, True, **both))]
    print(f"paper-1, image noise only, seeds 1-{a.seeds}\n\n| method | mean | sd | min | max |\n|---|---:|---:|---:|---:|")
    for name, s in rows:
        print(f"| {name} | {s.mean():.3f} | {s.std():.3f} | {s.min():.3f} | {s.max():.3f} |")


if __name__ == "__main__":
    main()
