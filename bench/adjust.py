"""The adjustment as the block grows: wall time per stage and peak memory, by method, and
the peers in the same run.

    .venv/bin/python bench/adjust.py [--sizes 4,40,400,1600] [--reps 3] [--reps-large 3]
        [--ipopt-max 400] [--peers ipopt,scipy,colmap] [--json out.json] [--png docs/benchmarks_adjust.png]
    .venv/bin/python bench/adjust.py --plot out.json [--png ...]     # the figure alone

Peers (bench-only dependencies, the bench extra), each from phototri's own starting values
(the same models, relative orientation and runtime/models/start.py), on the same problem:

* ipopt -- the developed adjustment (eqs 13-15, 19: min V^T S^-1 V subject to the
  conditions) posed as an NLP in CasADi SX and solved by IPOPT; against `developed`.
* scipy -- the bundle method's least-squares problem (bench/peers.py: whitened
  collinearity of every observation, fixed control held) by scipy.optimize.least_squares,
  method 'trf' with `jac_sparsity` (finite differences grouped by the sparsity); against
  `bundle`. (`scipy-jac`, the same with the generated kernel's analytic Jacobian, on
  request.)
* colmap -- the same problem by COLMAP's Ceres bundle adjuster through pycolmap (PINHOLE,
  f and principal point constant, control points constant); against `bundle`.

Every (size, method) runs in a fresh subprocess (peak memory = its max RSS); the runs are
interleaved round by round (every size, and within a size every method, once a round),
and the tables give medians; the 400 -> 1600 growth is the median of the rounds' ratios
(with 800 in --sizes, also 800 -> 1600: the same 20 strips, twice as long). Stage times: relative orientation, model formation and starting values from the pipeline's
timings (every peer runs the same pipeline.prepare, so they are common work); "solve" is
the time in GaussHelmert.solve (a peer's: its solver call), "accuracy" in
GaussHelmert.cofactors (the full accuracy estimate: sigma of every point and orientation
element; no peer computes one), "assembly" the rest of the adjustment (linearisation and
bookkeeping; a peer's: building its problem from phototri's structures). The peer table
gives the speed-up of phototri (peer time / phototri time, > 1: phototri faster) end to
end, on the adjustment stage, and on the adjustment stage without the accuracy estimate
(the like-for-like figure: no peer estimates accuracy), and the largest coordinate
difference between the peer's adjusted points and phototri's. A failed or timed-out child
is reported and the run goes on. This is a benchmark that prints tables; no test asserts
a time.
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import math
import os
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(Path(__file__).resolve().parent))
# strips x models per strip. From 400 models on (20 x 20 and 20 x 80), the perimeter
# controlled every --control-every stations and height chains across the block (as real
# blocks are controlled); the paper's layout (control at the first, middle and last
# stations of each strip edge) leaves long strips uncontrolled in between. (40 x 40 was
# tried: see docs/benchmarks.md.) 800 (20 x 40, not in the default --sizes) is the long
# block at half its length: 800 -> 1600 is the growth at the same width.
SHAPES = {4: (1, 4), 40: (4, 10), 400: (20, 20), 800: (20, 40), 1600: (20, 80)}
PERIMETER_FROM = 400
LARGE = 400  # from here on --reps-large repetitions instead of --reps
# peer -> the phototri method that solves the same problem
AGAINST = {"ipopt": "developed", "scipy": "bundle", "scipy-jac": "bundle", "colmap": "bundle"}
PLAIN = "developed-plain"  # --methods: the developed method by the paper's plain iteration, beside the default
# the issue's targets: phototri's speed-up over the peer on the adjustment stage
TARGET = {"ipopt": 5.0, "scipy": 3.0, "scipy-jac": 3.0, "colmap": 0.5}
STAGES = ["relative_orientation", "model_formation", "starting_values", "assembly", "solve", "accuracy"]


def block_dir(n: int, cache: Path, control_every: int, height_chains: bool) -> Path:
    from phototri.runtime.sim.simulate import simulate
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
    """One run, timed by stage, in this process; writes its record to `out` and its
    adjusted points to `out`.points.json."""
    from phototri.runtime import pipeline
    from phototri.runtime.io.block import read_block
    from phototri.runtime.kernels.evaluate import Kernels
    from phototri.runtime.solve import gauss_helmert as GH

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
    # a peer's library is imported before the clock starts, as phototri's own modules are
    if method.startswith("scipy"):
        import scipy.optimize  # noqa: F401
        import scipy.sparse  # noqa: F401
    elif method == "colmap":
        import pycolmap  # noqa: F401
    block = read_block(d)
    kernels = Kernels()
    t0 = time.perf_counter()
    if method in AGAINST:
        rec = peer(method, block, kernels)
        points = rec.pop("points")
        rec["total"] = time.perf_counter() - t0
    else:
        import numpy as np
        if method == PLAIN:  # the developed method without its secant step (options.accelerate = false)
            block.options = dataclasses.replace(block.options, accelerate=False)
        res = pipeline.run(block, method=method.removesuffix("-plain"), kernels=kernels, full_correlation=False)
        total = time.perf_counter() - t0
        tm = dict(res.timings)
        rec = {"total": total, **{k: tm[k] for k in STAGES[:3]},
               "solve": spent["solve"], "accuracy": spent["accuracy"],
               "assembly": tm["adjustment"] - spent["solve"] - spent["accuracy"],
               "adjustment": tm["adjustment"], "adjustment_no_accuracy": tm["adjustment"] - spent["accuracy"],
               "n_unknown": res.adjusted.n_unknowns,
               "sigma0": res.adjusted.sigma0, "iterations": len(res.adjusted.history),
               "converged": bool(res.adjusted.converged),
               "sigma_all": bool(all(np.all(np.isfinite(c)) for c in res.adjusted.point_cov.values()))}
        points = res.points
    rec["n_points"] = len(points)
    rec["max_error_m"] = max_error(d, points)
    rec["peak_mb"] = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024
    Path(out + ".points.json").write_text(json.dumps({p: [float(x) for x in v] for p, v in points.items()}))
    Path(out).write_text(json.dumps(rec))


def peer(method: str, block, kernels) -> dict:
    """A peer from phototri's own models and starting values (pipeline.prepare, timed as
    the pipeline times it); the peer's setup is its "assembly", its solver call "solve"."""
    import peers
    from phototri.runtime import pipeline

    tm: dict[str, float] = {}
    models, start, _ = pipeline.prepare(block, kernels, timings=tm)
    if method == "ipopt":
        points, info = ipopt(block, models, start)
    else:
        t = time.perf_counter()
        pb = peers.bundle_problem(block, models, start, kernels)
        t_problem = time.perf_counter() - t
        if method == "colmap":
            points, info = peers.colmap_bundle(pb)
        else:
            points, info = peers.scipy_bundle(pb, analytic=method == "scipy-jac")
            info["converged"] = info.pop("success")
        info["setup_s"] += t_problem
    rec = {k: tm[k] for k in STAGES[:3]}
    rec.update({"assembly": info.pop("setup_s"), "solve": info.pop("solve_s"), "accuracy": 0.0})
    rec["adjustment"] = rec["adjustment_no_accuracy"] = rec["assembly"] + rec["solve"]
    rec.update(info)
    rec["points"] = points
    return rec


def max_error(d, points):
    """Largest coordinate difference of an adjusted point from the simulated truth [m]."""
    import numpy as np
    truth = json.loads((Path(d) / "truth.json").read_text())["points"]
    return float(max(np.abs(np.asarray(points[p]) - truth[p]).max() for p in points))


def ipopt(block, models, start):
    """The developed adjustment as min V^T S^-1 V (+ the weighted control's) subject to
    eqs 13-15 and 19, in CasADi SX (as in tests/test_developed.py), solved by IPOPT from
    the same starting values; fixed control coordinates (all three, or Z alone) are
    constants. Returns the adjusted points and {setup_s: formulation, solve_s: IPOPT}.
    Most of the setup is nlpsol's creation (CasADi's symbolic derivatives, nlpsol_s), not
    the per-point Python loop: vectorising the loop over a model's points was tried and
    left the setup time unchanged (so the loop stays, the clearer of the two)."""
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
    control = block.control()
    names = sorted({p for m in models for p in m.points})
    offset = np.round(np.mean([start.points[p] for p in names], axis=0))
    f = block.camera.f_mm
    sym, x0, obj, g = [], [], 0, []

    def var(n, init):
        v = ca.SX.sym(f"v{len(sym)}", n)
        sym.append(v)
        x0.extend(np.ravel(init))
        return v

    centres = sorted({p for m in models for p in (m.left, m.right)})
    centre = {p: var(3, start.centres[p] - offset) for p in centres}
    point = {}
    for p in names:
        gp = control.get(p)
        comps = []
        for axis in range(3):
            value = None if gp is None else gp.xyz[axis]
            sigma = None if gp is None else (gp.sigma_z if axis == 2 else gp.sigma_xy)
            if value is not None and sigma == 0:
                comps.append(ca.DM(value - offset[axis]))
                continue
            x = var(1, start.points[p][axis] - offset[axis])
            if value is not None:  # weighted control: a measurement of the coordinate
                obj += ((x - (value - offset[axis])) / sigma) ** 2
            comps.append(x)
        point[p] = ca.vertcat(*comps)
    for m in models:
        ang = var(3, angles_from_rotation_aok(start.M0[m.id])[0])
        t = var(1, start.t[m.id])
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
    xs = ca.vertcat(*sym)
    t_nlp = time.perf_counter()
    solver = ca.nlpsol("s", "ipopt", {"x": xs, "f": obj, "g": ca.vertcat(*g)},
                       {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": 1e-12,
                        "ipopt.constr_viol_tol": 1e-10, "ipopt.max_iter": 200})
    t1 = time.perf_counter()
    sol = solver(x0=x0, lbg=0, ubg=0)
    t2 = time.perf_counter()
    values = ca.Function("points", [xs], [ca.horzcat(*[point[p] for p in names])])(sol["x"]).full().T
    stats = solver.stats()
    return ({p: values[i] + offset for i, p in enumerate(names)},
            {"setup_s": t1 - t0, "solve_s": t2 - t1, "converged": bool(stats["success"]), "nlpsol_s": t1 - t_nlp,
             "iterations": int(stats.get("iter_count", -1))})


def run_child(method, d, tmp, timeout):
    out = os.path.join(tmp, f"{method}_{os.getpid()}_{time.monotonic_ns()}.json")
    err = out + ".stderr"
    try:
        with open(err, "w") as e:
            subprocess.run([sys.executable, __file__, "--child", method, str(d), out], check=True,
                           timeout=timeout, stderr=e)
    except subprocess.TimeoutExpired:
        print(f"#   {method}: timed out after {timeout:.0f} s", flush=True)
        return {"total": math.nan, "failed": f"timeout {timeout:.0f} s"}
    except subprocess.CalledProcessError as ex:  # e.g. the adjustment diverges: reported, not fatal
        lines = [x for x in Path(err).read_text().splitlines() if x.strip()]
        why = lines[-1] if lines else f"exit {ex.returncode}"
        print(f"#   {method}: failed: {why}", flush=True)
        return {"total": math.nan, "failed": why[:300]}
    rec = json.loads(Path(out).read_text())
    rec["points_file"] = out + ".points.json"
    return rec


def max_difference(a_file, b_file) -> tuple[float, int]:
    """Largest coordinate difference [m] between two runs' adjusted points, and the number
    of points that only one of them has."""
    import numpy as np
    a, b = json.loads(Path(a_file).read_text()), json.loads(Path(b_file).read_text())
    common = a.keys() & b.keys()
    worst = max((float(np.abs(np.subtract(a[p], b[p])).max()) for p in common), default=math.nan)
    return worst, len(a.keys() ^ b.keys())


def median_record(runs: list[dict]) -> dict:
    ok = [r for r in runs if "failed" not in r]
    if not ok:
        return {"total": math.nan, "failed": runs[0]["failed"], "runs": len(runs)}
    rec = {}
    for k, v in ok[0].items():
        if isinstance(v, bool) or not isinstance(v, (int, float)):
            if k != "points_file":
                rec[k] = v
        else:
            rec[k] = statistics.median([r[k] for r in ok if k in r])
    if "max_diff_m" in ok[0]:  # the worst over the repetitions, not the median
        rec["max_diff_m"] = max(r["max_diff_m"] for r in ok)
    rec["runs"], rec["ok_runs"] = len(runs), len(ok)
    # each repetition's total, in round order (nan for a failed one): the growth figure pairs
    # the rounds of two sizes
    rec["round_totals"] = [r.get("total", math.nan) if "failed" not in r else math.nan for r in runs]
    return rec


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="4,40,400,1600")
    ap.add_argument("--methods", default="developed,classical,bundle",
                    help=f"comma list of developed, classical, bundle and {PLAIN} (the developed method without "
                         "its secant step, options.accelerate = false)")
    ap.add_argument("--peers", default="ipopt,scipy,colmap",
                    help="comma list of ipopt, scipy, scipy-jac, colmap (empty: none)")
    ap.add_argument("--reps", type=int, default=3, help=f"repetitions at sizes below {LARGE}")
    ap.add_argument("--reps-large", type=int, default=3,
                    help=f"repetitions from {LARGE} models on (each a minute or more with the peers; the "
                         "400 -> 1600 growth is a ratio of medians, so one run each would make it a ratio of noise)")
    ap.add_argument("--ipopt-max", type=int, default=400, help="largest block given to IPOPT")
    ap.add_argument("--scipy-max", type=int, default=1600, help="largest block given to scipy")
    ap.add_argument("--timeout", type=float, default=900)
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "phototri-bench-blocks"))
    ap.add_argument("--png", default=str(ROOT / "docs" / "benchmarks_adjust.png"))
    ap.add_argument("--json", default=None)
    ap.add_argument("--plot", metavar="JSON", help="draw the figure from a JSON this script wrote, and stop")
    ap.add_argument("--control-every", type=int, default=4,
                    help=f"perimeter control every K stations from {PERIMETER_FROM} models on")
    ap.add_argument("--no-height-chains", action="store_true", help="perimeter control only")
    ap.add_argument("--child", nargs=3, metavar=("METHOD", "DIR", "OUT"))
    a = ap.parse_args()
    if a.child:
        return child(*a.child)
    if a.plot:
        data = json.loads(Path(a.plot).read_text())
        return plot(data, a.png)
    cache = Path(a.cache)
    cache.mkdir(parents=True, exist_ok=True)
    sizes = [int(x) for x in a.sizes.split(",")]
    methods = a.methods.split(",")
    bad = [m for m in methods if m not in ("developed", "classical", "bundle", PLAIN)]
    if bad:
        ap.error(f"unknown method(s) {', '.join(bad)} (expected developed, classical, bundle, {PLAIN})")
    peer_list = [p for p in a.peers.split(",") if p]
    unknown = [p for p in peer_list if p not in AGAINST]
    if unknown:
        ap.error(f"unknown peer(s) {', '.join(unknown)} (expected {', '.join(AGAINST)})")
    limit = {"ipopt": a.ipopt_max, "scipy": a.scipy_max, "scipy-jac": a.scipy_max}
    table = {}
    with tempfile.TemporaryDirectory() as tmp:
        plan = {}
        for n in sizes:
            todo = methods + [p for p in peer_list if n <= limit.get(p, n)]
            # a peer runs only beside the phototri method it is compared with
            todo = [m for m in todo if m not in AGAINST or AGAINST[m] in methods]
            plan[n] = (block_dir(n, cache, a.control_every, not a.no_height_chains), todo,
                       a.reps if n < LARGE else a.reps_large, {m: [] for m in todo})
        # Round by round over every size (and within a size, method by method), so that a
        # slow spell of this shared machine falls on all sizes of one round alike: the
        # growth figure pairs the rounds of two sizes.
        for k in range(max(reps for _, _, reps, _ in plan.values())):
            for n, (d, todo, reps, runs) in plan.items():
                if k >= reps:
                    continue
                this = {m: run_child(m, d, tmp, a.timeout) for m in todo}
                for m, r in this.items():
                    ref = this.get(AGAINST.get(m))
                    if ref is not None and "points_file" in r and "points_file" in ref:
                        r["max_diff_m"], r["point_set_mismatch"] = max_difference(r["points_file"], ref["points_file"])
                    runs[m].append(r)
        for n, (_, todo, _, runs) in plan.items():
            for m in todo:
                table[(n, m)] = median_record(runs[m])
                print(f"# {n} models {m}: {json.dumps(table[(n, m)])}", flush=True)
    data = {"sizes": sizes, "methods": methods, "peers": peer_list, "reps": a.reps, "reps_large": a.reps_large,
            "table": {f"{n} {m}": r for (n, m), r in table.items()}}
    if a.json:
        Path(a.json).parent.mkdir(parents=True, exist_ok=True)
        Path(a.json).write_text(json.dumps(data, indent=1))
    report(data)
    plot(data, a.png)


def _table(data):
    return {(int(k.split()[0]), k.split()[1]): v for k, v in data["table"].items()}


def _f(x, fmt):
    return "—" if x is None or (isinstance(x, float) and math.isnan(x)) else format(x, fmt)


def report(data):
    table, sizes = _table(data), data["sizes"]
    everyone = data["methods"] + data["peers"]
    print("\n| models | method | " + " | ".join(STAGES) + " | adjustment [s] | total [s] | peak [MB] | sigma0 | "
          "max error [m] | converged |")
    print("|---:|---|" + "---:|" * (len(STAGES) + 6) + "---|")
    for n in sizes:
        for m in everyone:
            r = table.get((n, m))
            if r is None:
                continue
            if "failed" in r and "ok_runs" not in r:
                print(f"| {n} | {m} | failed: {r['failed'][:120]} |" + " |" * (len(STAGES) + 5))
                continue
            cells = [_f(r.get(s), ".3f") for s in STAGES]
            print(f"| {n} | {m} | " + " | ".join(cells) + f" | {_f(r.get('adjustment'), '.3f')} | "
                  f"{_f(r['total'], '.2f')} | {_f(r.get('peak_mb'), '.0f')} | {_f(r.get('sigma0'), '.3f')} | "
                  f"{_f(r.get('max_error_m'), '.3f')} | {r.get('converged', '—')} |")
    if not data["peers"]:
        return
    print("\nphototri's speed-up over each peer (peer time / phototri time; > 1: phototri faster), same run, "
          "interleaved; \"w/o acc.\": phototri's adjustment stage without its accuracy estimate (no peer computes one)")
    print("\n| models | phototri | peer | end to end [s] phototri / peer | speed-up end to end | adjustment [s] "
          "phototri / peer | speed-up adjustment | speed-up adj. w/o acc. | target | peak [MB] phototri / peer | "
          "max point difference [m] | peer converged |")
    print("|---:|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---|")
    for n in sizes:
        for p in data["peers"]:
            q, r = table.get((n, p)), table.get((n, AGAINST[p]))
            if q is None or r is None:
                continue
            if "ok_runs" not in q or "ok_runs" not in r:
                who, why = (p, q["failed"]) if "ok_runs" not in q else (AGAINST[p], r["failed"])
                print(f"| {n} | {AGAINST[p]} | {p} | {who} failed: {why[:120]} |" + " |" * 8)
                continue
            print(f"| {n} | {AGAINST[p]} | {p} | {r['total']:.3f} / {q['total']:.3f} | {q['total'] / r['total']:.2f} | "
                  f"{r['adjustment']:.3f} / {q['adjustment']:.3f} | {q['adjustment'] / r['adjustment']:.2f} | "
                  f"{q['adjustment'] / r['adjustment_no_accuracy']:.2f} | ≥ {TARGET[p]:g} | "
                  f"{r['peak_mb']:.0f} / {q['peak_mb']:.0f} | {_f(q.get('max_diff_m'), '.1e')} | "
                  f"{q.get('converged', '—')} |")
    growth_table(table, everyone, 400, 1600)
    if any(n == 800 for n, _ in table):
        growth_table(table, everyone, 800, 1600)


def growth_table(table, everyone, small: int, large: int) -> None:
    """The time growth from `small` to `large` models, per method: the median over the
    rounds of the ratio of their totals (the rounds of both sizes ran side by side)."""
    # The iterations a method needs can grow with the block (the developed method's
    # accumulated distortion); the per-iteration column separates that from the cost of
    # one iteration, which is what linear-in-the-block is about.
    print(f"\n| method | {small} -> {large} time growth (median of the rounds' ratios) | per round | "
          f"iterations {small} / {large} | adjustment per iteration growth |")
    print("|---|---:|---|---:|---:|")
    for m in everyone:
        r4, r16 = table.get((small, m)), table.get((large, m))
        if r4 and r16 and r4["total"] == r4["total"] and r16["total"] == r16["total"]:
            pairs = [b / c for b, c in zip(r16.get("round_totals", []), r4.get("round_totals", []))
                     if b == b and c == c]
            growth = statistics.median(pairs) if pairs else r16["total"] / r4["total"]
            it4, it16 = r4.get("iterations"), r16.get("iterations")
            per = (f"{(r16['adjustment'] / it16) / (r4['adjustment'] / it4):.2f}x"
                   if it4 and it16 and it4 == it4 and it16 == it16 else "—")
            its = f"{it4:g} / {it16:g}" if it4 and it16 else "—"
            print(f"| {m} | {growth:.2f}x | {', '.join(f'{x:.2f}' for x in pairs)} | {its} | {per} |")


def plot(data, png):
    """Wall time end to end and of the adjustment stage, and peak memory, against the
    block size (log-log), per method and peer; from the JSON main() writes."""
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except Exception as e:  # the figure is a convenience
        print(f"no figure: {e}")
        return
    table = _table(data)
    sizes = data["sizes"]
    fig, axes = plt.subplots(1, 3, figsize=(14, 4.2))
    panels = (("total", "wall time end to end [s]"), ("adjustment", "wall time, adjustment stage [s]"),
              ("peak_mb", "peak memory (max RSS) [MB]"))
    for ax, (key, label) in zip(axes, panels):
        for m in data["methods"] + data["peers"]:
            xs = [n for n in sizes if (n, m) in table and isinstance(table[(n, m)].get(key), (int, float))
                  and table[(n, m)][key] == table[(n, m)][key]]
            if xs:
                peer = m in AGAINST
                ax.loglog(xs, [table[(n, m)][key] for n in xs], "s--" if peer else "o-",
                          label=f"{m} (peer of {AGAINST[m]})" if peer else f"phototri {m}", alpha=0.9)
            failed = [n for n in sizes if (n, m) in table and "ok_runs" not in table[(n, m)]]
            for n in failed:
                ax.annotate(f"{m} failed", (n, ax.get_ylim()[0]), fontsize=6, rotation=90, va="bottom")
        ax.set_xlabel("models in the block")
        ax.set_ylabel(label)
        ax.set_xticks(sizes, [str(n) for n in sizes])
        ax.grid(True, which="both", alpha=0.3)
    if axes[0].get_legend_handles_labels()[0]:
        axes[0].legend(fontsize=7)
    fig.suptitle("phototri adjustment cost against block size (paper-1 geometry; medians; peers from the same start)",
                 fontsize=9)
    fig.tight_layout()
    fig.savefig(png, dpi=110)
    plt.close(fig)
    print(f"\nfigure: {png}")


if __name__ == "__main__":
    main()
