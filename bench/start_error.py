"""Starting values against the simulated truth: how far the points and projection centres of
runtime/models/start.py's starting values are from truth.json, per block directory, next to the
previous method measured in the same run ("one similarity": the models joined into one
free frame by runtime/models/start.py's _join, then brought onto the full control points by one
similarity; reconstructed here from the same join).

    .venv/bin/python bench/start_error.py [--reps 3] DIR [DIR ...]

Time: the starting values alone (the models' relative orientation and model points are
computed once per block, outside the timing), median of --reps runs, the two methods
interleaved run by run; "ratio" is the one-similarity time over the adjustment's in the
same run. No test asserts a time.
"""

from __future__ import annotations

import argparse
import json
import statistics
import time
from pathlib import Path

import numpy as np


def one_similarity(models, T, control):
    """The starting values as runtime/models/start.py made them before the adjustment of the models."""
    from phototri.runtime.models import start as S
    coords = {m.id: S._model_coords(m, T[m.id]) for m in models}
    to_free = S._join(models, coords, [], {})
    full = {p: x for p, x in control.items() if np.all(np.isfinite(x))}
    seen: dict[str, list] = {}
    for m in models:
        for p in m.points:
            if p in full:
                seen.setdefault(p, []).append(to_free[m.id](coords[m.id][("pt", p)][None])[0])
    known = sorted(seen)
    to_ground = S.fit_similarity(np.array([np.mean(seen[p], axis=0) for p in known]),
                                 np.array([full[p] for p in known]))
    pts: dict[str, list] = {}
    cen: dict[str, list] = {}
    for m in models:
        s = to_free[m.id].then(to_ground)
        for (kind, key), x in coords[m.id].items():
            (pts if kind == "pt" else cen).setdefault(key, []).append(s(x[None])[0])
    return {k: np.mean(v, axis=0) for k, v in pts.items()}, {k: np.mean(v, axis=0) for k, v in cen.items()}


def errors(points, centres, truth):
    e = np.array([np.abs(np.asarray(points[p]) - truth["points"][p]).max() for p in points])
    c = max(np.abs(np.asarray(centres[p]) - [truth["photos"][p][k] for k in "XYZ"]).max() for p in centres)
    return float(np.median(e)), float(e.max()), float(c)


def main(argv=None):
    from phototri.runtime import pipeline
    from phototri.runtime.io.block import read_block
    from phototri.runtime.kernels.evaluate import Kernels
    from phototri.runtime.models.formation import build_models, model_points, orient_models
    from phototri.runtime.models.start import starting_values

    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("dirs", nargs="+")
    args = ap.parse_args(argv)
    kernels = Kernels()
    print("| block | models | starting values | time [s] | ratio | point error median [m] | point error max [m] "
          "| centre error max [m] |")
    print("|---|---:|---|---:|---:|---:|---:|---:|")
    for d in args.dirs:
        block = read_block(d)
        truth = json.loads((Path(d) / "truth.json").read_text())
        models, _ = build_models(block)
        orient_models(models, block, kernels)
        T = {m.id: model_points(m, m.obs, block.camera.f_mm, kernels)[0] for m in models}
        control = pipeline.start_control(block)
        times = {"one similarity": [], "adjusted models": []}
        for _ in range(args.reps):
            t = time.perf_counter()
            old = one_similarity(models, T, control)
            times["one similarity"].append(time.perf_counter() - t)
            t = time.perf_counter()
            new = starting_values(models, T, control)
            times["adjusted models"].append(time.perf_counter() - t)
        med = {k: statistics.median(v) for k, v in times.items()}
        ratio = statistics.median(a / b for a, b in zip(times["one similarity"], times["adjusted models"]))
        for label, (pts, cen) in (("one similarity", old), ("adjusted models", (new.points, new.centres))):
            m_, mx, c = errors(pts, cen, truth)
            r = f"{ratio:.2f}" if label == "one similarity" else "1"
            print(f"| {Path(d).name} | {len(models)} | {label} | {med[label]:.2f} | {r} | {m_:.2f} | {mx:.2f} | {c:.2f} |")


if __name__ == "__main__":
    main()
