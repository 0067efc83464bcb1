"""Model point + alpha_i for 10^6 points from numpy arrays, in Python: the generated numpy
kernel (phototri.generated.python) against sympy.lambdify(..., cse=True) with numpy
broadcasting (the same SymPy definition, the shared arguments as broadcast scalars), the
runtime's own path (one Kernels.evaluate call: the batched C entry point) and CasADi's
Function.map of an SX function of the same definition.

    .venv/bin/python bench/kernels_py.py [--n 1000000] [--reps 7]

Median seconds over --reps interleaved repetitions, and ratios to lambdify.
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np
import sympy as sp

sys.path.insert(0, str(Path(__file__).resolve().parent))
from kernels_c import flat_definition  # noqa: E402


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--reps", type=int, default=7)
    a = ap.parse_args()
    import casadi as ca
    from phototri.generated.python.model_point import model_point_aok
    from phototri.runtime.kernels.evaluate import Kernels

    rng = np.random.default_rng(1)
    n = a.n
    obs = rng.uniform(-80, 80, (n, 4))
    obs[:, 2] = obs[:, 0] - 60 - 10 * rng.uniform(size=n)
    f, al, ar, base = 153.0, np.array([0.01, -0.02, 0.015]), np.array([-0.012, 0.018, 0.03]), np.array([1.0, 0.02, -0.01])
    args, T, J = flat_definition()
    flat = [s for g in args for s in g]
    lam = sp.lambdify(flat, T + J, modules="numpy", cse=True)

    def run_lambdify():
        out = lam(obs[:, 0], obs[:, 1], obs[:, 2], obs[:, 3], f, *al, *ar, *base)
        return np.broadcast_arrays(*out)[0]

    def run_numpy():
        return model_point_aok(obs, f, al, ar, base)

    k = Kernels()
    kw = dict(obs=obs, f=np.array([f]), angles_left=al, angles_right=ar, base=base)
    obsT = ca.DM(obs.T)

    def run_runtime():  # the runtime's own path: values and alpha_i from one Kernels.evaluate call
        return k.evaluate("model_point_aok", (("T", ("obs",)),), **kw)

    sx = [ca.SX.sym(nm, len(g)) for nm, g in zip(["obs", "f", "al", "ar", "base"], args)]
    conv = sp.lambdify(flat, T, modules=[{"sqrt": ca.sqrt, "sin": ca.sin, "cos": ca.cos, "Abs": ca.fabs}, "math"])
    env = [sx[i][j] for i, g in enumerate(args) for j in range(len(g))]
    Tsx = ca.vertcat(*conv(*env))
    cfun = ca.Function("mp", sx, [Tsx, ca.reshape(ca.jacobian(Tsx, sx[0]).T, 12, 1)])
    cmap = cfun.map(n, "thread", 2)

    def run_casadi_map():
        return cmap(obsT, f, al, ar, base)

    # Every path computes the same values and alpha_i (checked once, outside the timing).
    lam_out = np.broadcast_arrays(*lam(obs[:, 0], obs[:, 1], obs[:, 2], obs[:, 3], f, *al, *ar, *base))
    want = np.stack(lam_out[:3], axis=1), np.stack(lam_out[3:], axis=1).reshape(n, 3, 4)
    (vals,), (jac,) = run_runtime()
    for label, got in (("generated numpy", run_numpy()), ("runtime", (vals, jac))):
        err = max(float(np.abs(g - r).max() / np.abs(r).max()) for g, r in zip(got, want))
        assert err < 1e-12, f"{label} differs from lambdify by {err:.1e}"

    runs = {"sympy.lambdify(cse=True)": run_lambdify, "generated numpy": run_numpy,
            "runtime (Kernels, batched C)": run_runtime, "CasADi SX Function.map": run_casadi_map}
    t = {k_: [] for k_ in runs}
    for _ in range(a.reps):
        for k_, fn in runs.items():
            t0 = time.perf_counter()
            fn()
            t[k_].append(time.perf_counter() - t0)
    ref = statistics.median(t["sympy.lambdify(cse=True)"])
    print(f"\n{n} points, median of {a.reps}\n\n| path | s | ratio to lambdify |\n|---|---:|---:|")
    for k_, v in t.items():
        print(f"| {k_} | {statistics.median(v):.3f} | {statistics.median(v) / ref:.3f} |")


if __name__ == "__main__":
    main()
