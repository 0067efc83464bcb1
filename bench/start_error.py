"""Starting values against the simulated truth: how far the points and projection centres of
runtime/start.py's starting values are from truth.json, per block directory.

    .venv/bin/python bench/start_error.py DIR [DIR ...]
"""

from __future__ import annotations

import json
import sys
import time
from pathlib import Path

import numpy as np


def main(dirs):
    from phototri.runtime import pipeline
    from phototri.runtime.block import read_block
    from phototri.runtime.kernels import Kernels
    print("| block | prepare [s] | point error median [m] | point error max [m] | centre error max [m] |")
    print("|---|---:|---:|---:|---:|")
    for d in dirs:
        truth = json.loads((Path(d) / "truth.json").read_text())
        t = time.perf_counter()
        _, start, _ = pipeline.prepare(read_block(d), Kernels(), None, {})
        t = time.perf_counter() - t
        e = np.array([np.abs(np.asarray(start.points[p]) - truth["points"][p]).max() for p in start.points])
        c = max(np.abs(np.asarray(start.centres[p]) - [truth["photos"][p][k] for k in "XYZ"]).max() for p in start.centres)
        print(f"| {Path(d).name} | {t:.1f} | {np.median(e):.1f} | {e.max():.1f} | {c:.1f} |")


if __name__ == "__main__":
    main(sys.argv[1:])
