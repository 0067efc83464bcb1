"""The hand-made factorisation of the reduced system S (levels or nested-dissection fronts)
against maintained sparse solvers, on the same matrices in the same run.

    .venv/bin/python bench/factorisation.py [--sizes 40,400,1600] [--methods developed,bundle,classical]
        [--reps 5] [--cap 5]

For each block (bench/adjust.py's, from its cache) and method the adjustment runs once with
runtime/solve/schur.py's PointSchur recording what its fronts are given (a subclass that wraps
its fronts' factor_placed and solve; the runtime is not changed): the values of S (the
developed method's S' from its null space where it takes one) and the right-hand side of
the last iteration. From them, S as a scipy.sparse CSC (its triplets: every pair within a
cluster's camera variables, and the camera groups' entries, duplicates summed), and then,
interleaved, medians of --reps after a warm-up:

* hand-made: fronts.factor_placed(place, vals) + fronts.solve(rhs), as the runtime does it
  (summing the values into the fronts included);
* each library: factor + solve of the same matrix (sign * S: the definite -S where the
  runtime factors -S by Cholesky), plus "CSC scatter", the same summing of the values into
  the CSC's data by a precomputed map (linalg.summed_into, as the runtime sums into its
  fronts), which any library would pay every iteration; symbolic analysis once outside the
  timing where the library separates it (qdldl, CHOLMOD), else inside (splu, cholespy,
  CasADi's Linsol.solve, which the runtime's KKT calls the same way);
* the selected inversion the cofactors take (fronts.selected_inverse() and its entries on
  every cluster's camera pairs). No candidate offers a selected inverse; the nearest a
  library does is solving for the columns of S^-1 (every variable is in some cluster's
  pairs), timed with the fastest candidate that takes a matrix right-hand side, in chunks
  of 256 columns until --cap seconds have passed, extrapolated to all n columns.

Each solution is checked: the relative residual ||S x - r|| / ||r|| and the relative
difference from the hand-made solution. A candidate whose first run takes more than --cap
seconds is run once more only. BLAS runs on one thread (the runtime's single_threaded_blas;
OPENBLAS_NUM_THREADS=1 etc. for the libraries, unless set). A benchmark that prints a
table; no test asserts a time.
"""

from __future__ import annotations

import os

for _v in ("OPENBLAS_NUM_THREADS", "OMP_NUM_THREADS", "MKL_NUM_THREADS"):
    os.environ.setdefault(_v, "1")

import argparse  # noqa: E402
import atexit  # noqa: E402
import contextlib  # noqa: E402
import ctypes  # noqa: E402
import statistics  # noqa: E402
import sys  # noqa: E402
import tempfile  # noqa: E402
import time  # noqa: E402
from pathlib import Path  # noqa: E402

import numpy as np  # noqa: E402
import scipy.sparse as sp  # noqa: E402
import scipy.sparse.linalg as spla  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
from adjust import block_dir  # noqa: E402  (the bench's own blocks)
from phototri.runtime import pipeline  # noqa: E402
from phototri.runtime.io.block import read_block  # noqa: E402
from phototri.runtime.solve import gauss_helmert, linalg, normal, schur  # noqa: E402

# the subject is the point elimination's S: the bundle's and the classical method's small
# blocks, which the runtime hands to their normal equations (runtime/solve/normal.py), too
normal.DENSE_CAMERA_VARIABLES = 0

CHUNK = 256  # columns per solve for the columns of S^-1


# -- capturing S ----------------------------------------------------------------------


def capture(blk, method: str) -> dict:
    """Adjust blk by method with a recording PointSchur; the largest one's last (vals, rhs)
    pair: the values its fronts were factored with last and the first solve after them."""
    recs: list[dict] = []
    orig = gauss_helmert.PointSchur

    class Recording(orig):
        def __init__(self, *a, **k):
            super().__init__(*a, **k)
            rec = {"schur": self, "fronts": self.fronts, "pending": None, "pair": None}
            recs.append(rec)
            factor, solve = self.fronts.factor_placed, self.fronts.solve

            def factor_placed(place, vals):
                rec["pending"] = (place, np.array(vals, copy=True))
                return factor(place, vals)

            def solve_(r):
                if rec["pending"] is not None:
                    rec["pair"] = rec["pending"] + (np.array(r, dtype=float, copy=True),)
                    rec["pending"] = None
                return solve(r)

            self.fronts.factor_placed, self.fronts.solve = factor_placed, solve_

    gauss_helmert.PointSchur = Recording
    try:
        pipeline.run(blk, method=method, full_correlation=False)
    finally:
        gauss_helmert.PointSchur = orig
    recs = [r for r in recs if r["pair"] is not None]
    rec = max(recs, key=lambda r: len(r["pair"][2]))
    ps, fronts = rec["schur"], rec["fronts"]
    del fronts.factor_placed, fronts.solve  # the instance's own methods again
    place, vals, rhs = rec["pair"]
    return {"schur": ps, "fronts": fronts, "place": place, "vals": vals, "rhs": rhs}


def triplets(ps) -> tuple[np.ndarray, np.ndarray, int]:
    """The rows and columns of the values PointSchur hands its fronts, in their order (as
    PointSchur.__init__ places them), and S's size."""
    if ps.nullspace is not None:
        ccs, extra, n = ps.nullspace.ccr, [], ps.nullspace.n_red
    else:
        ccs, extra, n = [cl.cc for cl in ps.clusters], [(ps.cam_r, ps.cam_c)], ps.n_cam
    rows = [np.broadcast_to(c[:, :, None], c.shape + c.shape[1:]).ravel() for c in ccs] + [r for r, _ in extra]
    cols = [np.broadcast_to(c[:, None, :], c.shape + c.shape[1:]).ravel() for c in ccs] + [c for _, c in extra]
    return np.concatenate(rows), np.concatenate(cols), n


class Csc:
    """S's pattern as CSC (both triangles) and the map from the placed values to its data."""

    def __init__(self, rows, cols, n: int, sign: float):
        # the whole diagonal in the pattern, zero where S has none (a correlate's of a camera
        # group without measurements): qdldl's elimination tree needs every diagonal entry
        code = np.concatenate([cols.astype(np.int64) * n + rows, np.arange(n, dtype=np.int64) * (n + 1)])
        uniq, inv = np.unique(code, return_inverse=True)
        self.inv = inv[:len(rows)]
        self.n, self.sign = n, sign
        self.indices = (uniq % n).astype(np.int32)
        self.indptr = np.searchsorted(uniq // n, np.arange(n + 1)).astype(np.int32)
        self._buf = None
        col = np.repeat(np.arange(n), np.diff(self.indptr))
        up = self.indices <= col
        self.upper_at = np.flatnonzero(up)  # the upper triangle's entries in data, in CSC order
        self.upper_indptr = np.concatenate([[0], np.cumsum(np.bincount(col[up], minlength=n))]).astype(np.int32)

    def data(self, vals) -> np.ndarray:
        """sign * S's CSC data from the placed values (the per-iteration scatter)."""
        self._buf = linalg.summed_into(self._buf, len(self.indices), self.inv, vals)
        if self.sign != 1.0:
            np.multiply(self._buf, self.sign, out=self._buf)
        return self._buf

    def matrix(self, data) -> sp.csc_matrix:
        return sp.csc_matrix((data, self.indices, self.indptr), shape=(self.n, self.n))

    def upper(self, data) -> sp.csc_matrix:
        return sp.csc_matrix((data[self.upper_at], self.indices[self.upper_at], self.upper_indptr),
                             shape=(self.n, self.n))


# -- candidates -------------------------------------------------------------------------


@contextlib.contextmanager
def quiet():
    """fds 1 and 2 to /dev/null: MUMPS prints its banner from C on every termination, and
    CasADi's ldl a warning per zero pivot (its wrong solution shows in the residual)."""
    sys.stdout.flush()
    sys.stderr.flush()
    saved = [os.dup(1), os.dup(2)]
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.dup2(null, 2)
    try:
        yield
    finally:
        ctypes.CDLL(None).fflush(None)  # C's buffered output, into /dev/null before the fds are back
        os.dup2(saved[0], 1)
        os.dup2(saved[1], 2)
        for fd in saved + [null]:
            os.close(fd)


class Candidate:
    """setup(csc, data) once (untimed: what a library does once per structure); run(data, b)
    timed: factor at these values and solve; cols(B): solve for a matrix after run()."""
    name = ""
    definite_only = False
    matrix_rhs = True
    pinned = True  # in the bench extra (or CasADi, a runtime dependency): installs with the README's set-up

    def setup(self, csc: Csc, data) -> None:
        self.csc = csc

    def cols(self, B):
        raise NotImplementedError


class SpluCandidate(Candidate):
    def __init__(self, permc: str, symmetric: bool):
        self.permc, self.symmetric = permc, symmetric
        self.name = f"scipy splu {permc}" + (" symmetric mode" if symmetric else "")

    def run(self, data, b):
        opts = {"SymmetricMode": True} if self.symmetric else {}
        kw = {"diag_pivot_thresh": 0.0} if self.symmetric else {}
        self.lu = spla.splu(self.csc.matrix(data), permc_spec=self.permc, options=opts, **kw)
        return self.lu.solve(b)

    def cols(self, B):
        return self.lu.solve(B)


class CholespyCandidate(Candidate):
    name = "cholespy CholeskySolverD"
    definite_only = True

    def setup(self, csc, data):
        import cholespy
        self.csc, self.mod = csc, cholespy

    def run(self, data, b):
        c = self.csc
        self.s = self.mod.CholeskySolverD(c.n, c.indptr, c.indices, np.ascontiguousarray(data),
                                          self.mod.MatrixType.CSC)
        x = np.empty_like(b)
        self.s.solve(np.ascontiguousarray(b), x)
        return x

    def cols(self, B):
        B = np.ascontiguousarray(B)
        X = np.empty_like(B)
        self.s.solve(B, X)
        return X


class QdldlCandidate(Candidate):
    name = "qdldl (update: numeric only)"
    matrix_rhs = False

    def setup(self, csc, data):
        import qdldl
        self.csc = csc
        self.s = qdldl.Solver(csc.upper(data), upper=True)  # AMD and the symbolic factorisation

    def run(self, data, b):
        self.s.update(self.csc.upper(data), upper=True)
        return self.s.solve(b)


class CholmodCandidate(Candidate):
    def __init__(self, mode: str):
        self.mode = mode
        self.name = f"CHOLMOD {mode} (scikit-sparse; numeric only)"
        self.definite_only = mode == "supernodal"
        self.pinned = False  # builds only against the system's SuiteSparse (libsuitesparse-dev)

    def setup(self, csc, data):
        from sksparse.cholmod import analyze
        self.csc = csc
        self.f = analyze(csc.matrix(data), mode=self.mode)

    def run(self, data, b):
        self.f.cholesky_inplace(self.csc.matrix(data))
        return self.f(b)

    def cols(self, B):
        return self.f(B)


class CasadiCandidate(Candidate):
    def __init__(self, plugin: str):
        self.plugin = plugin
        self.name = f"CasADi Linsol {plugin}"
        self.definite_only = plugin == "csparsecholesky"

    def setup(self, csc, data):
        import casadi as ca
        self.ca, self.csc = ca, csc
        self.sparsity = ca.Sparsity(csc.n, csc.n, csc.indptr.tolist(), csc.indices.tolist())
        self.ls = ca.Linsol("bench", self.plugin, self.sparsity)

    def run(self, data, b):
        ca = self.ca
        self.A = ca.DM(self.sparsity, data)
        return self.ls.solve(self.A, ca.DM(b)).full().ravel()

    def cols(self, B):
        return self.ls.solve(self.A, self.ca.DM(B)).full()


def candidates() -> tuple[list[Candidate], list[str]]:
    """Every candidate installed here, and one line for each that is not."""
    out: list[Candidate] = [SpluCandidate("COLAMD", False), SpluCandidate("MMD_AT_PLUS_A", True)]
    missing = []
    for mod, make in (("cholespy", lambda: [CholespyCandidate()]), ("qdldl", lambda: [QdldlCandidate()]),
                      ("sksparse.cholmod", lambda: [CholmodCandidate("supernodal"), CholmodCandidate("simplicial")])):
        try:
            __import__(mod)
            out += make()
        except ImportError as e:
            missing.append(f"{mod}: not importable ({e})")
    import casadi as ca
    for plugin in ("ldl", "qr", "csparse", "csparsecholesky", "ma27", "mumps"):
        if ca.has_linsol(plugin):
            out.append(CasadiCandidate(plugin))
        else:
            missing.append(f"CasADi Linsol {plugin}: casadi.has_linsol is False")
    return out, missing


# -- timing ---------------------------------------------------------------------------


def _silence_exit() -> None:
    """MUMPS's banner from the CasADi objects freed at exit: after the tables, not into them."""
    sys.stdout.flush()
    sys.stderr.flush()
    null = os.open(os.devnull, os.O_WRONLY)
    os.dup2(null, 1)
    os.dup2(null, 2)


def _quiet(c):
    return quiet() if isinstance(c, CasadiCandidate) else contextlib.nullcontext()


def measure(cap: dict, reps: int, limit: float) -> tuple[list[dict], dict]:
    """The hand-made and every candidate on the captured system, interleaved."""
    ps, fronts, place, vals, rhs = cap["schur"], cap["fronts"], cap["place"], cap["vals"], cap["rhs"]
    rows, cols, n = triplets(ps)
    assert len(rows) == len(vals) == len(place), (len(rows), len(vals), len(place))
    sign = -1.0 if fronts.definite else 1.0
    csc = Csc(rows, cols, n, sign)
    S = csc.matrix(csc.data(vals).copy() * sign)  # S itself, for the residuals
    b = sign * rhs
    rnorm = np.linalg.norm(rhs)

    def hand():
        with linalg.single_threaded_blas():
            fronts.factor_placed(place, vals)
            return fronts.solve(rhs)

    def scatter():
        return csc.data(vals)

    x_h = hand()
    info = {"n": n, "nnz": S.nnz, "definite": bool(fronts.definite), "kind": type(fronts).__name__,
            "null_space": ps.nullspace is not None}
    cands, missing = candidates()
    info["missing"] = missing
    entries = [{"name": f"hand-made {type(fronts).__name__}", "fn": hand, "times": []},
               {"name": "CSC scatter (in every library's time)", "fn": scatter, "times": []}]
    for c in cands:
        e = {"name": c.name, "cand": c, "times": [], "x": None}
        if c.definite_only and not fronts.definite:
            e["skip"] = "needs a definite matrix (this S is indefinite)"
        else:
            try:
                with _quiet(c):
                    c.setup(csc, csc.data(vals))
            except Exception as ex:  # noqa: BLE001  (a library that cannot take this matrix)
                e["skip"] = f"setup failed: {type(ex).__name__}: {str(ex).splitlines()[0][:90]}"
        if "skip" not in e:
            def fn(c=c):
                with _quiet(c):
                    return c.run(csc.data(vals), b)
            e["fn"] = fn
        entries.append(e)
    for k in range(reps + 1):
        for e in entries:
            if "skip" in e or (k > 1 and e.get("slow")):
                continue
            t = time.perf_counter()
            try:
                x = e["fn"]()
            except Exception as ex:  # noqa: BLE001
                e["skip"] = f"failed: {type(ex).__name__}: {str(ex).splitlines()[0][:90]}"
                continue
            dt = time.perf_counter() - t
            if k == 0:
                e["slow"] = dt > limit
                if "cand" in e:
                    e["x"] = np.asarray(x, dtype=float).ravel()
            if k > 0 or (reps == 0):
                e["times"].append(dt)
    t_hand = statistics.median(entries[0]["times"])
    t_scatter = statistics.median(entries[1]["times"])
    for e in entries:
        if "skip" in e:
            continue
        e["median"] = statistics.median(e["times"])
        e["total"] = e["median"] + (t_scatter if "cand" in e else 0.0)
        e["pinned"] = e["cand"].pinned if "cand" in e else None
        x = x_h if e is entries[0] else e.get("x")
        if x is not None:
            e["residual"] = float(np.linalg.norm(S @ x - rhs) / rnorm)
            e["diff"] = float(np.linalg.norm(x - x_h) / np.linalg.norm(x_h))
            e["ratio"] = e["total"] / t_hand
            e["wrong"] = not (e["residual"] < 1e-6)  # also NaN
    info["selinv"] = selected_inversion(cap, fronts, ps, n, entries, reps, limit)
    for e in entries:
        e.pop("fn", None), e.pop("x", None)
        c = e.pop("cand", None)
        if c is not None:
            with _quiet(c):
                for attr in ("ls", "s", "f", "lu", "A"):
                    if hasattr(c, attr):
                        delattr(c, attr)
    return entries, info


def selected_inversion(cap, fronts, ps, n, entries, reps, limit) -> dict:
    """The hand-made selected inverse and its entries on the clusters' pairs, against the
    columns of S^-1 from the fastest candidate that takes a matrix right-hand side."""
    ccs = ps.nullspace.ccr if ps.nullspace is not None else [cl.cc for cl in ps.clusters]
    diag_idx = np.arange(n)[:, None]

    def hand():
        with linalg.single_threaded_blas():
            fronts.factor_placed(cap["place"], cap["vals"])
            t = time.perf_counter()
            g = fronts.selected_inverse()
            for c in ccs:
                step = max(1, schur.COFACTOR_ENTRIES // max(c.shape[1] ** 2, 1))
                for a in range(0, len(c), step):
                    g(c[a:a + step], c[a:a + step])
            dt = time.perf_counter() - t
        return dt, g(diag_idx, diag_idx)[:, 0, 0]

    times, diag = [], None
    for _ in range(max(1, min(reps, 3))):
        dt, diag = hand()
        times.append(dt)
    out = {"hand": statistics.median(times)}
    ok = [e for e in entries if "cand" in e and "median" in e and e["cand"].matrix_rhs and e["cand"].pinned
          and not e["wrong"]]
    if not ok:
        return out
    best = min(ok, key=lambda e: e["median"])
    c = best["cand"]
    sign = -1.0 if fronts.definite else 1.0
    with _quiet(c):
        c.run(c.csc.data(cap["vals"]), np.zeros(n))  # factored at these values
        scale = float(np.abs(diag).max())
        done, worst, t0 = 0, 0.0, time.perf_counter()
        while done < n and time.perf_counter() - t0 < limit:
            j = np.arange(done, min(n, done + CHUNK))
            B = np.zeros((n, len(j)))
            B[j, np.arange(len(j))] = 1.0
            X = sign * np.asarray(c.cols(B)).reshape(n, len(j))
            worst = max(worst, float(np.max(np.abs(X[j, np.arange(len(j))] - diag[j]))) / scale)
            done += len(j)
        spent = time.perf_counter() - t0
    out.update(lib=best["name"], lib_time=spent * n / done, columns=done, diag_diff=worst)
    return out


# -- report ---------------------------------------------------------------------------


def _ms(t):
    return f"{1e3 * t:.1f}"


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--sizes", default="40,400,1600")
    ap.add_argument("--methods", default="developed,bundle,classical")
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--cap", type=float, default=5.0,
                    help="a candidate whose first run takes longer is run once more only; also the time "
                         "given to the columns of S^-1 before extrapolating")
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "phototri-bench-blocks"))
    a = ap.parse_args()
    atexit.register(_silence_exit)
    cache = Path(a.cache)
    cache.mkdir(parents=True, exist_ok=True)
    results = []
    for n_models in map(int, a.sizes.split(",")):
        blk = read_block(block_dir(n_models, cache, 4, True))
        for method in a.methods.split(","):
            cap = capture(blk, method)
            entries, info = measure(cap, a.reps, a.cap)
            results.append((n_models, method, entries, info))
            del cap
            print(f"# {n_models} {method}: S {info['n']} x {info['n']}, {info['nnz']} entries, "
                  f"{info['kind']}, {'definite' if info['definite'] else 'indefinite'}"
                  f"{', null space' if info['null_space'] else ''}; hand-made "
                  f"{_ms(entries[0]['median'])} ms", file=sys.stderr, flush=True)
    missing = results[0][3]["missing"] if results else []
    print("Per block: the hand-made factor + solve of S against the fastest maintained library that "
          "installs with the README's set-up and solved it (residual < 1e-6), and CHOLMOD's best (scikit-sparse, "
          "where present); the selected inversion against the columns of S^-1 (fastest such library with a "
          "matrix right-hand side). ratio = library / hand-made (> 1.5: the hand-made wins by more than "
          "1.5x). Details below.\n")
    print("| models | method | S: n, hand-made | factor + solve [ms] hand-made | fastest library | its [ms] | "
          "ratio | CHOLMOD ratio | selected inversion [ms] hand-made | columns [ms] | ratio |")
    print("|---:|---|---|---:|---|---:|---:|---:|---:|---:|---:|")
    for n_models, method, entries, info in results:
        ok = [e for e in entries[2:] if "ratio" in e and not e["wrong"]]
        best = min([e for e in ok if e["pinned"]], key=lambda e: e["total"], default=None)
        chol = min([e for e in ok if not e["pinned"]], key=lambda e: e["total"], default=None)
        s = info["selinv"]
        lib = f"{best['name']} | {_ms(best['total'])} | {best['ratio']:.2f}" if best else "none | | "
        cm = f"{chol['ratio']:.2f}" if chol else "—"
        cols = f"{_ms(s['lib_time'])} | {s['lib_time'] / s['hand']:.1f}" if "lib" in s else " | "
        print(f"| {n_models} | {method} | {info['n']}, {info['kind']} | {_ms(entries[0]['median'])} | {lib} | "
              f"{cm} | {_ms(s['hand'])} | {cols} |")
    print()
    print(f"Factor + solve of the last iteration's reduced system S, median of {a.reps} after a warm-up "
          "[ms]; a library's time includes the CSC scatter (its own row); ratio = library / hand-made "
          "(> 1: the hand-made faster); residual ||S x - r|| / ||r||; diff ||x - x_hand|| / ||x_hand||.\n")
    print("| models | method | S (n, entries) | candidate | time [ms] | ratio | residual | diff |")
    print("|---:|---|---|---|---:|---:|---:|---:|")
    for n_models, method, entries, info in results:
        what = (f"{info['n']}, {info['nnz']}, {'definite' if info['definite'] else 'indefinite'}"
                f"{' (S′)' if info['null_space'] else ''}")
        for e in entries:
            if "skip" in e:
                print(f"| {n_models} | {method} | {what} | {e['name']} | — | — | {e['skip']} | |")
                continue
            runs = "" if len(e["times"]) >= a.reps else f" ({len(e['times'])} run)"
            ratio = f"{e['ratio']:.2f}" if "ratio" in e else ""
            if e.get("wrong"):
                ratio += " (wrong solution)"
            res = f"{e['residual']:.1e}" if "residual" in e else ""
            diff = f"{e['diff']:.1e}" if "diff" in e else ""
            print(f"| {n_models} | {method} | {what} | {e['name']} | {_ms(e['total'])}{runs} | {ratio} | "
                  f"{res} | {diff} |")
    print("\nSelected inversion (the cofactors' entries of S^-1 on every cluster's pairs): hand-made "
          "selected_inverse() + its entries, median [ms]; no candidate offers one: the columns of S^-1 by "
          f"the fastest candidate with a matrix right-hand side, {CHUNK} at a time, timed for --cap s and "
          "extrapolated to all n; diff: largest difference of the diagonal / its largest entry.\n")
    print("| models | method | hand-made [ms] | library (columns) | columns [ms] | ratio | diag diff |")
    print("|---:|---|---:|---|---:|---:|---:|")
    for n_models, method, _, info in results:
        s = info["selinv"]
        if "lib" not in s:
            print(f"| {n_models} | {method} | {_ms(s['hand'])} | none solved it | | | |")
            continue
        ext = "" if s["columns"] >= info["n"] else f" ({s['columns']} of {info['n']} columns, extrapolated)"
        print(f"| {n_models} | {method} | {_ms(s['hand'])} | {s['lib']} | {_ms(s['lib_time'])}{ext} | "
              f"{s['lib_time'] / s['hand']:.1f} | {s['diag_diff']:.1e} |")
    for m in missing:
        print(f"\nnot measured: {m}")
    blas = sorted({line.split()[-1] for line in open("/proc/self/maps") if "blas" in line.lower()})
    print(f"\nBLAS libraries loaded: {', '.join(Path(b).name if 'site-packages' in b else b for b in blas)}")


if __name__ == "__main__":
    main()
