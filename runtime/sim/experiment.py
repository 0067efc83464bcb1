"""The paper's experiment by Monte Carlo: its three settings, every method, R replicates.

Each replicate is one simulated strip (runtime/sim/simulate.py, the preset's degradations)
with its own seed, adjusted by every method; the table gives, per setting and method,
the mean over the replicates of the check-point RMS errors m_x, m_y, m_z, of m_z/H, of
the predicted sigmas and of the iterations, beside the paper's published values.
Replicates are independent and seeded by (setting, replicate), so the results are the
same whichever executor ran them: a process pool on this machine's cores, or a Dask
cluster (``--scheduler ADDRESS``, dask.distributed being an optional dependency).
"""

from __future__ import annotations

import json
import os
import sys
import tempfile
import time
from concurrent.futures import ProcessPoolExecutor
from pathlib import Path

import numpy as np

from .. import pipeline
from ..io.block import read_block
from ..kernels.evaluate import Kernels
from ..report.output import write as write_dir
from .simulate import simulate

SETTINGS = ("paper-1", "paper-2", "paper-3")
PAPER_METHODS = ("bundle", "developed", "classical", "polynomial")
METHODS = PAPER_METHODS + ("rigorous",)
LABELS = {"bundle": "bundle", "developed": "developed IM", "classical": "classical IM",
          "polynomial": "partially dependent", "rigorous": "rigorous IM (ours)"}
# the rigorous method (beyond the paper) runs with both of its options
OPTIONS = {"rigorous": dict(link_rotations=True, efficient_triangulation=True)}
DESCRIPTION = {"paper-1": "n=4, f=350 mm, H=1700 m, 6 control",
               "paper-2": "n=4, f=100 mm, H=200 m, 6 control",
               "paper-3": "n=4, f=100 mm, H=200 m, 4 control"}
# The paper's table (docs/paper.md, "The experiment"): m_x, m_y, m_z [m], m_z/H denominator, check points,
# sigma_x, sigma_y, sigma_z [m], iterations (None: not iterative).
PAPER = {
    "paper-1": {"bundle": (0.10, 0.16, 0.30, 6000, 9, 0.04, 0.06, 0.11, 5),
                "developed": (0.10, 0.18, 0.30, 6000, 9, 0.04, 0.07, 0.11, 6),
                "classical": (0.10, 0.27, 0.30, 6000, 9, 0.04, 0.10, 0.11, 6),
                "polynomial": (0.10, 0.15, 0.30, 6000, 9, 0.04, 0.06, 0.11, None)},
    "paper-2": {"bundle": (0.11, 0.05, 0.10, 2000, 7, 0.04, 0.01, 0.04, 5),
                "developed": (0.08, 0.11, 0.12, 1667, 7, 0.03, 0.04, 0.05, 6),
                "classical": (0.08, 0.07, 0.11, 1818, 7, 0.03, 0.03, 0.04, 6),
                "polynomial": (0.06, 0.03, 0.04, 5000, 7, 0.03, 0.01, 0.02, None)},
    "paper-3": {"bundle": (0.09, 0.05, 0.19, 1053, 9, 0.03, 0.01, 0.06, 5),
                "developed": (0.07, 0.10, 0.14, 1429, 9, 0.02, 0.03, 0.05, 6),
                "classical": (0.08, 0.07, 0.11, 1818, 9, 0.02, 0.02, 0.04, 7),
                "polynomial": (0.04, 0.04, 0.09, 2222, 9, 0.01, 0.01, 0.03, None)},
}


def seed_of(setting: str, replicate: int) -> int:
    return 1000 * (SETTINGS.index(setting) + 1) + replicate


def replicate(setting: str, index: int, methods=METHODS) -> dict:
    """One simulated strip adjusted by every method: per method the check statistics."""
    kernels = Kernels()
    with tempfile.TemporaryDirectory() as tmp:
        d = Path(tmp) / "block"
        simulate(d, preset=setting, seed=seed_of(setting, index))
        block = read_block(d)
        out = {}
        for method in methods:
            try:
                res = pipeline.run(block, method=method, kernels=kernels, full_correlation=False,
                                   **OPTIONS.get(method, {}))
            except Exception as e:  # a failed replicate is counted, not hidden
                out[method] = {"error": f"{type(e).__name__}: {e}"}
                continue
            c = res.check
            out[method] = {"m": [c.m_x, c.m_y, c.m_z], "m_z_over_H": c.m_z_over_H, "n": c.n,
                           "sigma": list(c.sigma), "iterations": len(res.adjusted.history) if method != "polynomial"
                           else None, "sigma0": res.adjusted.sigma0,
                           "points": {p: res.points[p].tolist() for p in block.check()}}
    return {"setting": setting, "replicate": index, "seed": seed_of(setting, index), "methods": out}


def _progress(done: int, total: int, t0: float) -> None:
    if not sys.stderr.isatty():
        return
    el = time.time() - t0
    left = el / done * (total - done) if done else 0
    bar = "#" * int(30 * done / total)
    sys.stderr.write(f"\r[{bar:<30}] {done}/{total} replicates, {el:.0f} s, ~{left:.0f} s left")
    if done == total:
        sys.stderr.write("\n")
    sys.stderr.flush()


def run_all(replicates: int, settings=SETTINGS, methods=METHODS, workers: int | None = None,
            scheduler: str | None = None, quiet: bool = False) -> list[dict]:
    tasks = [(s, r) for s in settings for r in range(1, replicates + 1)]
    t0 = time.time()
    results = []
    if scheduler:
        from distributed import Client, as_completed

        with Client(scheduler) as client:
            futures = [client.submit(replicate, s, r, methods, pure=False) for s, r in tasks]
            for fut in as_completed(futures):
                results.append(fut.result())
                if not quiet:
                    _progress(len(results), len(tasks), t0)
    else:
        workers = workers or os.cpu_count() or 1
        if workers == 1:
            for s, r in tasks:
                results.append(replicate(s, r, methods))
                if not quiet:
                    _progress(len(results), len(tasks), t0)
        else:
            with ProcessPoolExecutor(workers) as pool:
                futs = [pool.submit(replicate, s, r, methods) for s, r in tasks]
                for f in futs:
                    results.append(f.result())
                    if not quiet:
                        _progress(len(results), len(tasks), t0)
    return sorted(results, key=lambda x: (SETTINGS.index(x["setting"]), x["replicate"]))


def summarize(results: list[dict]) -> dict:
    methods = [m for m in METHODS if results and m in results[0]["methods"]]
    table = {}
    for s in SETTINGS:
        rows = [r for r in results if r["setting"] == s]
        if not rows:
            continue
        table[s] = {}
        for m in methods:
            ok = [r["methods"][m] for r in rows if "error" not in r["methods"][m]]
            if not ok:
                table[s][m] = {"failed": len(rows)}
                continue
            M = np.array([o["m"] for o in ok])
            sig = np.array([[np.nan if v is None else v for v in o["sigma"]] for o in ok], dtype=float)
            it = [o["iterations"] for o in ok if o["iterations"] is not None]
            dist = None
            if m != "bundle" and "bundle" in methods:
                pairs = [(r["methods"][m], r["methods"]["bundle"]) for r in rows
                         if "error" not in r["methods"][m] and "error" not in r["methods"]["bundle"]]
                # per seed, the RMS over the check points of the distance to the bundle's coordinates
                dist = np.mean([np.sqrt(np.mean([(np.array(a["points"][p]) - b["points"][p]) ** 2
                                                 for p in a["points"]], axis=0)) for a, b in pairs], axis=0).tolist()
            table[s][m] = {"m": M.mean(0).tolist(), "m_sd": M.std(0).tolist(), "distance_to_bundle": dist,
                           "m_z_over_H": float(np.mean([o["m_z_over_H"] for o in ok])),
                           "n": ok[0]["n"], "sigma": np.nanmean(sig, 0).tolist() if np.isfinite(sig).any() else None,
                           "iterations": float(np.mean(it)) if it else None,
                           "sigma0": float(np.mean([o["sigma0"] for o in ok])),
                           "replicates": len(ok), "failed": len(rows) - len(ok)}
    return table


def _f(v, fmt="{:.2f}"):
    return "—" if v is None or (isinstance(v, float) and not np.isfinite(v)) else fmt.format(v)


def markdown(table: dict, replicates: int) -> str:
    L = [f"Measured: mean over {replicates} replicates (simulated strips); paper: the published value.", "",
         "| strip | method | m_x | m_y | m_z | m_z/H | check pts | σ_x | σ_y | σ_z | iter |",
         "|---|---|---|---|---|---|---|---|---|---|---|"]
    for s, rows in table.items():
        first = True
        for m, t in rows.items():
            p = PAPER[s].get(m, (None,) * 9)
            label = DESCRIPTION[s] if first else ""
            first = False
            if "m" not in t:
                L.append(f"| {label} | {LABELS[m]} | failed in {t['failed']} replicates |||||||||")
                continue
            sig = t["sigma"] or [None] * 3
            ratio = "—" if p[3] is None else f"1:{p[3]}"
            L.append(f"| {label} | {LABELS[m]} | {_f(t['m'][0])} ({_f(p[0])}) | {_f(t['m'][1])} ({_f(p[1])}) | "
                     f"{_f(t['m'][2])} ({_f(p[2])}) | 1:{1 / t['m_z_over_H']:.0f} ({ratio}) | {t['n']} "
                     f"({_f(p[4], '{}')}) | {_f(sig[0])} ({_f(p[5])}) | {_f(sig[1])} ({_f(p[6])}) | "
                     f"{_f(sig[2])} ({_f(p[7])}) | {_f(t['iterations'], '{:.1f}')} ({_f(p[8], '{}')}) |")
    L += ["", "Each cell: measured (paper). m: RMS error at the check points [m]; σ: predicted standard deviation "
          "(RMS over the check points, a posteriori) [m]; iter: iterations to convergence. The rigorous method "
          "(beyond the paper) runs with --link-rotations --efficient-triangulation.", "",
          "Mean over the replicates of the per-replicate RMS distance of the check points to the bundle's "
          "coordinates [m], and sigma0:", "",
          "| strip | method | dX | dY | dZ | sigma0 |", "|---|---|---|---|---|---|"]
    for s, rows in table.items():
        for m, t in rows.items():
            if t.get("distance_to_bundle") is not None or m == "bundle":
                d = t.get("distance_to_bundle") or [0.0, 0.0, 0.0]
                L.append(f"| {DESCRIPTION[s]} | {LABELS[m]} | {d[0]:.4f} | {d[1]:.4f} | {d[2]:.4f} | "
                         f"{t['sigma0']:.2f} |")
    return "\n".join(L) + "\n"


def figure(table: dict, path: Path) -> None:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    settings = list(table)
    fig, axes = plt.subplots(1, len(settings), figsize=(5 * len(settings), 4), squeeze=False)
    for ax, s in zip(axes[0], settings):
        methods = [m for m in table[s] if "m" in table[s][m]]
        x = np.arange(3)
        w = 0.8 / max(len(methods), 1)
        for i, m in enumerate(methods):
            t = table[s][m]
            ax.bar(x + i * w, t["m"], w, yerr=t["m_sd"], capsize=2, label=f"{LABELS[m]} (measured)")
            if m in PAPER[s]:
                ax.plot(x + i * w, PAPER[s][m][:3], "k_", markersize=12, mew=2)
        ax.set_xticks(x + w * (len(methods) - 1) / 2, ["m_x", "m_y", "m_z"])
        ax.set_title(DESCRIPTION[s], fontsize=9)
        ax.set_ylabel("RMS error at check points [m]")
    axes[0][0].plot([], [], "k_", markersize=12, mew=2, label="paper")
    axes[0][0].legend(fontsize=7)
    fig.suptitle("The paper's experiment: measured mean (bars, spread over replicates) against the paper (black)")
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def write(out: Path, results: list[dict], replicates: int) -> dict:
    """Write table.md, results.json and figure.png into out (whole: built aside, renamed)."""
    table = summarize(results)
    files = {"table.md": markdown(table, replicates),
             "results.json": json.dumps({"replicates": replicates, "summary": table, "paper": PAPER,
                                         "runs": results}, indent=1) + "\n"}
    with tempfile.TemporaryDirectory() as tmp:
        figure(table, Path(tmp) / "figure.png")
        files["figure.png"] = (Path(tmp) / "figure.png").read_bytes()
    write_dir(out, files)
    return table


def add_arguments(p) -> None:
    p.add_argument("-o", "--out", required=True, help="output directory (table.md, results.json, figure.png)")
    p.add_argument("--replicates", type=int, default=50, help="replicates per setting (default 50)")
    p.add_argument("--workers", type=int, default=None, help="processes (default: the machine's cores)")
    p.add_argument("--scheduler", default=None, help="address of a Dask scheduler to run the replicates on")
    p.add_argument("--quiet", action="store_true")


def run(args) -> int:
    if args.replicates < 1:
        print("phototri experiment: --replicates must be >= 1", file=sys.stderr)
        return 2
    results = run_all(args.replicates, workers=args.workers, scheduler=args.scheduler, quiet=args.quiet)
    table = write(Path(args.out), results, args.replicates)
    if not args.quiet:
        print(markdown(table, args.replicates))
    return 0
