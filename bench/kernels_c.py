"""Generated C kernels against peers generated from the same SymPy definition: SymPy's own
cse + ccode and CasADi's C code generator (SX, with and without its cse option).

    .venv/bin/python bench/kernels_c.py [--reps 31] [--n 4096]

Function 1: model point + alpha_i (3x4) with the angles as inputs (phototri_model_point_aok).
Function 4: phototri's per-model form: phototri_rotation_aok twice per model, then
phototri_model_point_rot_batch over the model's points (per point figure).
Each peer is compiled with the same flags (-O2; -O3 -march=native) into one harness that
calls it through a function pointer (not inlined) over the same inputs; the outputs fold
into a printed checksum, and the values and Jacobians of every peer are compared with
phototri's before timing. "hot": 4096 points that stay in cache, cycled; "stream": 10^6
distinct points. Figures: median ns per evaluation over --reps repetitions, interleaved
peer by peer, and the ratio to the best peer.
"""

from __future__ import annotations

import argparse
import json
import subprocess
import sys
import tempfile
from pathlib import Path

import casadi as ca
import numpy as np
import sympy as sp

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT.parent))


def flat_definition():
    """T(obs, f, angles_left, angles_right, base) and dT/dobs as plain SymPy expressions,
    from the kernel's own stages (derive/model_point.py)."""
    from phototri.derive.model_point import angles_kernel
    from phototri.derive.rotation import SYSTEMS
    k = angles_kernel(SYSTEMS["aok"], "paper", full=False)
    subs = {}
    for s_, e in k.stages:
        subs[s_] = e.xreplace(subs)
    T = [e.xreplace(subs) for e in k.outputs[0].exprs]
    args = [list(a.symbols) for a in k.args]
    J = sp.Matrix(T).jacobian(args[0])
    return args, T, [J[i, j] for i in range(3) for j in range(4)]


def sympy_c(args, T, J) -> str:
    flat = [s for a in args for s in a]
    repl, red = sp.cse(T + J, optimizations="basic")
    names = ["in_obs", "in_f", "in_al", "in_ar", "in_base"]
    lines = ["#include <math.h>", "void sympy_model_point(const double *in_obs, const double *in_f, const double *in_al, "
             "const double *in_ar, const double *in_base, double *T, double *J) {"]
    for a, nm in zip(args, names):
        for i, s_ in enumerate(a):
            lines.append(f"  const double {s_} = {nm}[{i}];")
    for s_, e in repl:
        lines.append(f"  const double {s_} = {sp.ccode(e)};")
    for i in range(3):
        lines.append(f"  T[{i}] = {sp.ccode(red[i])};")
    for i in range(12):
        lines.append(f"  J[{i}] = {sp.ccode(red[3 + i])};")
    lines.append("}")
    del flat
    return "\n".join(lines) + "\n"


def casadi_c(args, T, J, cse: bool, tmp: Path) -> Path:
    sx = [ca.SX.sym(n, len(a)) for n, a in zip(["obs", "f", "al", "ar", "base"], args)]
    env = {s_: sx[i][j] for i, a in enumerate(args) for j, s_ in enumerate(a)}
    conv = sp.lambdify([s_ for a in args for s_ in a], T, modules=[{"sqrt": ca.sqrt, "sin": ca.sin, "cos": ca.cos,
                                                                    "Abs": ca.fabs}, "math"])
    Tsx = ca.vertcat(*conv(*[env[s_] for a in args for s_ in a]))
    Jsx = ca.reshape(ca.jacobian(Tsx, sx[0]).T, 12, 1)  # row-major 3x4
    name = f"casadi_mp_{'cse' if cse else 'nocse'}"
    fn = ca.Function(name, sx, [Tsx, Jsx], {"cse": cse})  # CasADi's cse option (SX Function)
    cg = ca.CodeGenerator(f"{name}.c", {"with_header": False, "casadi_real": "double"})
    cg.add(fn)
    cg.generate(str(tmp) + "/")
    return tmp / f"{name}.c"


HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <math.h>
#include "model_point.h"
#include "rotation.h"
typedef long long casadi_int;
void sympy_model_point(const double *, const double *, const double *, const double *, const double *, double *, double *);
int casadi_mp_cse(const double **arg, double **res, casadi_int *iw, double *w, int mem);
int casadi_mp_nocse(const double **arg, double **res, casadi_int *iw, double *w, int mem);
typedef void (*fn_t)(const double *, const double *, const double *, const double *, const double *, double *, double *);
static double w_cse[4096], w_nocse[4096];
__attribute__((noinline)) static void call_cse(const double *o, const double *f, const double *a, const double *b, const double *c, double *T, double *J)
{ const double *arg[5] = {o, f, a, b, c}; double *res[2] = {T, J}; casadi_mp_cse(arg, res, 0, w_cse, 0); }
__attribute__((noinline)) static void call_nocse(const double *o, const double *f, const double *a, const double *b, const double *c, double *T, double *J)
{ const double *arg[5] = {o, f, a, b, c}; double *res[2] = {T, J}; casadi_mp_nocse(arg, res, 0, w_nocse, 0); }
static double now(void) { struct timespec t; clock_gettime(CLOCK_MONOTONIC, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
static int cmp(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return (x > y) - (x < y); }
int main(int argc, char **argv) {
  size_t n = (size_t)atol(argv[1]); int reps = atoi(argv[2]); size_t evals = (size_t)atol(argv[3]);
  double *obs = malloc(sizeof(double) * 4 * n), *T = malloc(sizeof(double) * 3 * n), *J = malloc(sizeof(double) * 12 * n);
  double f = 153.0, al[3] = {0.01, -0.02, 0.015}, ar[3] = {-0.012, 0.018, 0.03}, base[3] = {1.0, 0.02, -0.01};
  srand(1);
  for (size_t i = 0; i < 4 * n; i++) obs[i] = 80.0 * (2.0 * rand() / RAND_MAX - 1.0);
  for (size_t i = 0; i < n; i++) obs[4 * i + 2] = obs[4 * i] - 60.0 - 10.0 * rand() / RAND_MAX;
  fn_t fns[4] = {phototri_model_point_aok, sympy_model_point, call_cse, call_nocse};
  const char *names[5] = {"phototri", "sympy cse+ccode", "casadi SX cse", "casadi SX", "phototri per-model"};
  /* agreement with phototri, values and Jacobian */
  for (int k = 1; k < 4; k++) {
    double worst = 0; for (size_t i = 0; i < 1000 && i < n; i++) {
      double T0[3], J0[12], T1[3], J1[12];
      phototri_model_point_aok(obs + 4 * i, &f, al, ar, base, T0, J0); fns[k](obs + 4 * i, &f, al, ar, base, T1, J1);
      for (int j = 0; j < 3; j++) { double e = fabs(T1[j] - T0[j]) / (fabs(T0[j]) + 1e-300); if (e > worst) worst = e; }
      for (int j = 0; j < 12; j++) { double e = fabs(J1[j] - J0[j]) / (fabs(J0[j]) + 1e-12); if (e > worst) worst = e; }
    }
    printf("agree %s %.3e\n", names[k], worst);
  }
  double *t = malloc(sizeof(double) * 5 * reps), sum = 0;
  for (int r = 0; r < reps; r++) {
    for (int k = 0; k < 5; k++) {
      double t0 = now();
      for (size_t e = 0; e < evals; e += n) {
        if (k < 4) { for (size_t i = 0; i < n; i++) fns[k](obs + 4 * i, &f, al, ar, base, T + 3 * i, J + 12 * i); }
        else { double ML[9], MR[9], dML[27], dMR[27]; phototri_rotation_aok(al, ML, dML); phototri_rotation_aok(ar, MR, dMR);
               phototri_model_point_rot_batch(n, obs, &f, ML, MR, base, T, J); }
        sum += T[0] + J[5];
      }
      t[k * reps + r] = (now() - t0) / (double)((evals + n - 1) / n * n) * 1e9;
    }
  }
  for (int k = 0; k < 5; k++) { qsort(t + k * reps, reps, sizeof(double), cmp); printf("time %s %.3f\n", names[k], t[k * reps + reps / 2]); }
  printf("checksum %.17g\n", sum);
  return 0;
}
"""


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=31)
    ap.add_argument("--evals", type=int, default=2_000_000)
    a = ap.parse_args()
    args, T, J = flat_definition()
    from phototri.generated import C_DIR
    manifest = json.loads((ROOT / "generated" / "manifest.json").read_text())["kernels"]
    results = {}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        (tmp / "sympy_mp.c").write_text(sympy_c(args, T, J))
        srcs = [C_DIR / "model_point.c", C_DIR / "rotation.c", tmp / "sympy_mp.c",
                casadi_c(args, T, J, True, tmp), casadi_c(args, T, J, False, tmp)]
        (tmp / "harness.c").write_text(HARNESS)
        for flags in (["-O2"], ["-O3", "-march=native"]):
            exe = tmp / "h"
            subprocess.run(["gcc", "-std=gnu99", *flags, "-I", str(C_DIR), str(tmp / "harness.c"), *map(str, srcs),
                            "-o", str(exe), "-lm"], check=True)
            for mode, n in (("hot", 4096), ("stream", 1_000_000)):
                out = subprocess.run([str(exe), str(n), str(a.reps if mode == "hot" else max(5, a.reps // 4)),
                                      str(a.evals)], capture_output=True, text=True, check=True).stdout
                rec = {}
                for line in out.splitlines():
                    if line.startswith("checksum"):
                        print("# " + line)
                        continue
                    kind, rest = line.split(" ", 1)
                    name, val = rest.rsplit(" ", 1)
                    rec.setdefault(kind, {})[name] = float(val)
                results[(" ".join(flags), mode)] = rec
                print(f"# {' '.join(flags)} {mode}: {rec}", flush=True)
    ops = manifest["phototri_model_point_aok"]["ops_text"]
    ops_rot = manifest["phototri_model_point_rot"]["ops_text"]
    print(f"\nphototri_model_point_aok: {ops}; phototri_model_point_rot (per point): {ops_rot}")
    print("\n| flags | mode | peer | ns/eval | ratio to best peer | agreement (max rel.) |")
    print("|---|---|---|---:|---:|---:|")
    for (flags, mode), rec in results.items():
        tm = rec["time"]
        best = min(v for k, v in tm.items() if not k.startswith("phototri"))
        for k, v in tm.items():
            print(f"| {flags} | {mode} | {k} | {v:.1f} | {v / best:.2f} | {rec['agree'].get(k, 0.0):.1e} |")


if __name__ == "__main__":
    main()
