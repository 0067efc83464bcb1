"""The adjustment as the block grows: wall time per stage and peak memory, by method, and
the peers in the same run (CasADi's IPOPT on the developed adjustment posed as an NLP).

    .venv/bin/python bench/adjust.py [--sizes 4,40,400,1600] [--reps 3] [--ipopt-max 400]
        [--png docs/benchmarks_adjust.png]

Every (size, method) runs in a fresh subprocess (peak memory = its max RSS); the runs of
one size are interleaved repetition by repetition, and the table gives medians. Stage
times: relative orientation, model formation and starting values from the pipeline's
timings; "solve" is the time in GaussHelmert.solve, "accuracy" in GaussHelmert.cofactors
(the full accuracy estimate: sigma of every point and orientation element), "assembly"
the rest of the adjustment (linearisation and bookkeeping). This is a benchmark that
prints a table; no test asserts a time.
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

ROOT = Path(__file__).resolve().parents[1]
# strips x models per strip. From 400 models on (20 x 20 and 20 x 80), the perimeter
# controlled every --control-every stations and height chains across the block (as real
# blocks are controlled); the paper's layout (control at the first, middle and last
# stations of each strip edge) leaves long strips uncontrolled in between. (40 x 40 was
# tried: see docs/benchmarks.md.)
SHAPES = {4: (1, 4), 40: (4, 10), 400: (20, 20), 1600: (20, 80)}
PERIMETER_FROM = 400


def block_dir(n: int, cache: Path, control_every: int, height_chains: bool) -> Path:
    from phototri.runtime.simulate import simulate
    k, m = SHAPES[n]
    if n >= PERIMETER_FROM:
        name = f"paper-1_{k}x{m}_seed1_every{control_every}{'h' if height_chains else ''}"
        kw = {"control_every": control_every, "height_chains": height_chains}
    else:
        name, kw = f"paper-1_{k}x{m}_seed1", {}
    d = cache / name
    if not d.exists():
        simulate(d, preset="paper-1", strips=k, models=m, seed=1, **kw)
    return d


def child(method: str, d: str, out: str) -> None:
    """One run, timed by stage, in this process."""
    import numpy as np
    from phototri.runtime import gauss_helmert as GH
    from phototri.runtime import pipeline
    from phototri.runtime.block import read_block
    from phototri.runtime.kernels import Kernels

    spent = {"solve": 0.0, "accuracy": 0.0}

    def timed(name, fn):
        def w(*a, **k):
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                spent[name] += time.perf_counter() - t
        return w

    GH.GaussHelmert.solve = timed("solve", GH.GaussHelmert.solve)
    GH.GaussHelmert.cofactors = timed("accuracy", GH.GaussHelmert.cofactors)
    block = read_block(d)
    kernels = Kernels()
    t0 = time.perf_counter()
    if method == "ipopt":
        res = pipeline.run(block, method="developed", kernels=kernels, full_correlation=False)
        diff, t_ipopt, ok = ipopt(block, res)
        rec = {"total": t_ipopt, "ipopt_vs_developed_max_m": diff, "success": ok,
               "developed_adjustment_s": res.timings["adjustment"]}
    else:
        res = pipeline.run(block, method=method, kernels=kernels, full_correlation=False)
        total = time.perf_counter() - t0
        tm = dict(res.timings)
        rec = {"total": total, **{k: tm[k] for k in ("relative_orientation", "model_formation", "starting_values")},
               "solve": spent["solve"], "accuracy": spent["accuracy"],
               "assembly": tm["adjustment"] - spent["solve"] - spent["accuracy"],
               "n_points": len(res.points), "n_unknown": res.adjusted.n_unknowns,
               "sigma0": res.adjusted.sigma0, "iterations": len(res.adjusted.history),
               "converged": bool(res.adjusted.converged),
               "max_error_m": max_error(d, res),
               "sigma_all": bool(all(np.all(np.isfinite(c)) for c in res.adjusted.point_cov.values()))}
        if method == "developed":
            np.save(out + ".points.npy", np.array([res.points[p] for p in sorted(res.points)]))
    rec["peak_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    Path(out).write_text(json.dumps(rec))


def max_error(d, res):
    """Largest coordinate difference of an adjusted point from the simulated truth [m]."""
    import numpy as np
    truth = json.loads((Path(d) / "truth.json").read_text())["points"]
    return float(max(np.abs(np.asarray(res.points[p]) - truth[p]).max() for p in res.points))


def ipopt(block, res):
    """The developed adjustment as min V^T S^-1 V subject to eqs 13-15 and 19, in CasADi SX
    (as in tests/test_developed.py), solved by IPOPT from the same starting values."""
    import casadi as ca
    import numpy as np
    from phototri.generated.python.rotation import angles_from_rotation_aok

    c, s = ca.cos, ca.sin

    def rot(a):
        al, w, k = a[0], a[1], a[2]
        return ca.vertcat(
            ca.horzcat(c(al) * c(k) - s(al) * s(w) * s(k), -c(al) * s(k) - s(al) * s(w) * c(k), -s(al) * c(w)),
            ca.horzcat(c(w) * s(k), c(w) * c(k), -s(w)),
            ca.horzcat(s(al) * c(k) + c(al) * s(w) * s(k), -s(al) * s(k) + c(al) * s(w) * c(k), c(al) * c(w)))

    assert block.options.angles == "aok"
    t0 = time.perf_counter()
    offset = np.mean([g.xyz for g in block.control().values()], axis=0)
    f = block.camera.f_mm
    sym, x0, obj, g = [], [], 0, []

    def var(n, init):
        v = ca.SX.sym(f"v{len(sym)}", n)
        sym.append(v)
        x0.extend(np.ravel(init))
        return v

    centre = {p: var(3, res.start.centres[p] - offset) for p in res.photos}
    point = {p: var(3, res.start.points[p] - offset) for p in res.points if p not in block.control()}
    for p, gp in block.control().items():
        if p in res.points:
            point[p] = ca.DM(np.array(gp.xyz) - offset)
    for m in res.models:
        ang = var(3, angles_from_rotation_aok(res.start.M0[m.id])[0])
        t = var(1, res.start.t[m.id])
        V = var(4 * len(m.points), np.zeros(4 * len(m.points)))
        M0, MR, b, PH = rot(ang), ca.DM(m.ro.M_right), ca.DM(m.ro.base), centre[m.left]
        for i, p in enumerate(m.points):
            v = V[4 * i:4 * i + 4]
            lam = ca.DM(m.obs[i]) + v
            obj += ca.mtimes([v.T, ca.DM(np.linalg.inv(m.cov[i])), v])
            r1 = ca.vertcat(lam[0], lam[1], -f)
            r2 = ca.mtimes(MR, ca.vertcat(lam[2], lam[3], -f))
            N = ca.norm_2(ca.cross(b, r2)) / ca.norm_2(ca.cross(r1, r2))
            g.append(N * r1 - t * ca.mtimes(M0.T, point[p] - PH))
        g.append(b - t * ca.mtimes(M0.T, centre[m.right] - PH))
    solver = ca.nlpsol("s", "ipopt", {"x": ca.vertcat(*sym), "f": obj, "g": ca.vertcat(*g)},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": 1e-12,
                        "ipopt.constr_viol_tol": 1e-10, "ipopt.max_iter": 200})
    sol = solver(x0=x0, lbg=0, ubg=0)
    elapsed = time.perf_counter() - t0  # formulation + solve (no accuracy estimate)
    xs = sol["x"].full().ravel()
    k, values = 0, {}
    for v in sym:
        values[id(v)] = xs[k:k + v.numel()]
        k += v.numel()
    worst = max(np.abs(values[id(v)] + offset - res.points[p]).max() for p, v in point.items() if isinstance(v, ca.SX))
    return float(worst), elapsed, bool(solver.stats()["success"])


def run_child(method, d, tmp, timeout):
    out = os.path.join(tmp, f"{method}_{os.getpid()}_{time.monotonic_ns()}.json")
    try:
        subprocess.run([sys.executable, __file__, "--child", method, str(d), out], check=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return {"total": float("nan"), "timeout": timeout}
    except subprocess.CalledProcessError:  # e.g. the adjustment diverges: reported, not fatal
        return {"total": float("nan"), "failed": True}
    return json.loads(Path(out).read_text())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="4,40,400,1600")
    ap.add_argument("--methods", default="developed,classical,bundle")
    ap.add_argument("--reps", type=int, default=3, help="repetitions at sizes below 400 (one above)")
    ap.add_argument("--ipopt-max", type=int, default=400, help="largest block given to IPOPT")
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "phototri-bench-blocks"))
    ap.add_argument("--png", default=str(ROOT / "docs" / "benchmarks_adjust.png"))
    ap.add_argument("--json", default=None)
    ap.add_argument("--control-every", type=int, default=4,
                    help=f"perimeter control every K stations from {PERIMETER_FROM} models on")
    ap.add_argument("--no-height-chains", action="store_true", help="perimeter control only")
    ap.add_argument("--child", nargs=3, metavar=("METHOD", "DIR", "OUT"))
    a = ap.parse_args()
    if a.child:
        return child(*a.child)
    cache = Path(a.cache)
    cache.mkdir(parents=True, exist_ok=True)
    sizes = [int(x) for x in a.sizes.split(",")]
    methods = a.methods.split(",")
    table = {}
    with tempfile.TemporaryDirectory() as tmp:
        for n in sizes:
            d = block_dir(n, cache, a.control_every, not a.no_height_chains)
            todo = methods + (["ipopt"] if n <= a.ipopt_max else [])
            reps = a.reps if n < 400 else 1
            runs = {m: [] for m in todo}
            for _ in range(reps):  # interleaved
                for m in todo:
                    runs[m].append(run_child(m, d, tmp, a.timeout))
            for m in todo:
                rec = {k: statistics.median([r[k] for r in runs[m] if k in r]) for k in runs[m][0]
                       if isinstance(runs[m][0][k], (int, float)) and not isinstance(runs[m][0][k], bool)}
                rec.update({k: v for k, v in runs[m][0].items() if isinstance(v, bool)})
                table[(n, m)] = rec
                print(f"# {n} models {m}: {json.dumps(rec)}", flush=True)
    report(table, sizes, methods, a)


def report(table, sizes, methods, a):
    stages = ["relative_orientation", "model_formation", "starting_values", "assembly", "solve", "accuracy"]
    print("\n| models | method | " + " | ".join(stages) + " | total [s] | peak [MB] | sigma0 | max error [m] |")
    print("|---:|---|" + "---:|" * (len(stages) + 4))
    for n in sizes:
        for m in methods:
            r = table.get((n, m))
            if r is None:
                continue
            cells = [f"{r.get(s, float('nan')):.3f}" for s in stages]
            print(f"| {n} | {m} | " + " | ".join(cells) + f" | {r['total']:.2f} | {r.get('peak_mb', float('nan')):.0f} | "
                  f"{r.get('sigma0', float('nan')):.3f} | {r.get('max_error_m', float('nan')):.3f} |")
    print("\n| models | developed [s] | IPOPT [s] | developed / IPOPT | max point difference [m] |")
    print("|---:|---:|---:|---:|---:|")
    for n in sizes:
        r, q = table.get((n, "developed")), table.get((n, "ipopt"))
        if r and q:
            print(f"| {n} | {r['total']:.2f} | {q['total']:.2f} | {r['total'] / q['total']:.3f} | "
                  f"{q.get('ipopt_vs_developed_max_m', float('nan')):.2e} |")
    print("\n| method | 400 -> 1600 time growth |")
    print("|---|---:|")
    for m in methods:
        r4, r16 = table.get((400, m)), table.get((1600, m))
        if r4 and r16:
            print(f"| {m} | {r16['total'] / r4['total']:.2f}x |")
    if a.json:
        Path(a.json).write_text(json.dumps({f"{n} {m}": r for (n, m), r in table.items()}, indent=1))
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(1, 2, figsize=(10, 4))
        for m in methods + ["ipopt"]:
            xs = [n for n in sizes if (n, m) in table and table[(n, m)]["total"] == table[(n, m)]["total"]]
            if xs:
                ax[0].loglog(xs, [table[(n, m)]["total"] for n in xs], "o-", label=m)
        xs = [n for n in sizes if (n, "developed") in table]
        bottom = [0.0] * len(xs)
        for s in stages:
            v = [table[(n, "developed")].get(s, 0.0) for n in xs]
            ax[1].bar([str(n) for n in xs], v, bottom=bottom, label=s)
            bottom = [b + x for b, x in zip(bottom, v)]
        ax[0].set_xlabel("models")
        ax[0].set_ylabel("wall time [s]")
        ax[0].legend()
        ax[0].grid(True, which="both", alpha=0.3)
        ax[1].set_xlabel("models (developed)")
        ax[1].set_ylabel("wall time by stage [s]")
        ax[1].legend(fontsize=7)
        fig.tight_layout()
        fig.savefig(a.png, dpi=110)
        print(f"\nfigure: {a.png}")
    except Exception as e:  # the figure is a convenience
        print(f"no figure: {e}")


if __name__ == "__main__":
    main()
