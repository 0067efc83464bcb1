"""Generated C kernels against peers generated from the same SymPy definition: SymPy's own
cse + ccode, CasADi's C code generator (SX, with and without its cse option), SymForce's and
wrenfold's C++ code generation (pip install -e .[bench]; skipped with a note when missing).

    .venv/bin/python bench/kernels_c.py [--reps 31] [--evals 2000000] [--functions 1,2,3]

Function 1: model point + alpha_i (3x4) with the angles as inputs (phototri_model_point_aok).
Function 2: model point + its full Jacobian (3x13: image coordinates, both photos' angles,
base; phototri_model_point_full_aok). Function 3: absolute orientation, T and B_i (3x10,
phototri_absolute_orientation_aok). Function 4 (with function 1): phototri's per-model form:
phototri_rotation_aok twice per model, then phototri_model_point_rot_batch over the model's
points (per point figure). Every peer is compiled with the same flags (-O2; -O3
-march=native; C++ peers by g++, with Eigen from CasADi's include directory for SymForce)
and called through one function pointer per evaluation, void fn(const double **in, double
*T, double *J), over the same inputs; the outputs fold into a printed checksum, and the
values and Jacobians of every peer are compared with phototri's before timing. "hot": 4096
points that stay in cache, cycled; "stream": 10^6 distinct points. Figures: median CPU ns
(the thread's CPU clock, so that other load on the machine does not count) per evaluation over --reps repetitions, interleaved peer by peer, and the ratio to the best peer
(for function 4: to the best peer's function 1).
"""

from __future__ import annotations

import argparse
import json
import re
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


FUNCTIONS = {1: "model_point_aok", 2: "model_point_full_aok", 3: "absolute_orientation_aok"}


def definition(fn: int) -> dict:
    """Args, T and the phototri Jacobian (row-major) of function fn as plain SymPy expressions."""
    from phototri.derive.absolute_orientation import forward_kernel
    from phototri.derive.model_point import angles_kernel
    from phototri.derive.rotation import SYSTEMS
    k = (angles_kernel(SYSTEMS["aok"], "paper", full=(fn == 2)) if fn in (1, 2) else forward_kernel(SYSTEMS["aok"]))
    assert k.name == FUNCTIONS[fn]
    subs = {}
    for s_, e in k.stages:
        subs[s_] = e.xreplace(subs)
    T = [e.xreplace(subs) for e in k.outputs[0].exprs]
    cols = [s_ for w in k.jacobians[0].wrt for s_ in k.arg(w).symbols]
    Jm = sp.Matrix(T).jacobian(cols)
    J = [Jm[i, j] for i in range(Jm.rows) for j in range(Jm.cols)]
    args = [(a.name, list(a.symbols), a.per_point) for a in k.args]
    return {"name": k.name, "args": args, "T": T, "J": J}


def peer_sympy(d) -> str:
    repl, red = sp.cse(d["T"] + d["J"], optimizations="basic")
    lines = ["#include <math.h>", "void peer_sympy(const double **in, double *T, double *J) {"]
    for k, (_, syms, _) in enumerate(d["args"]):
        lines += [f"  const double {s_} = in[{k}][{i}];" for i, s_ in enumerate(syms)]
    lines += [f"  const double {s_} = {sp.ccode(e)};" for s_, e in repl]
    lines += [f"  T[{i}] = {sp.ccode(red[i])};" for i in range(3)]
    lines += [f"  J[{i}] = {sp.ccode(red[3 + i])};" for i in range(len(d["J"]))]
    return "\n".join(lines + ["}"]) + "\n"


def peer_phototri(d) -> str:
    call = ", ".join(f"in[{k}]" for k in range(len(d["args"])))
    mod = "absolute_orientation" if d["name"].startswith("absolute") else "model_point"
    return (f'#include "{mod}.h"\nvoid peer_phototri(const double **in, double *T, double *J)'
            f' {{ phototri_{d["name"]}({call}, T, J); }}\n')


def peer_casadi(d, cse: bool, tmp: Path) -> str:
    sx = [ca.SX.sym(n, len(syms)) for n, syms, _ in d["args"]]
    flat = [s_ for _, syms, _ in d["args"] for s_ in syms]
    env = [sx[k][i] for k, (_, syms, _) in enumerate(d["args"]) for i in range(len(syms))]
    conv = sp.lambdify(flat, [d["T"], d["J"]], modules=[{"sqrt": ca.sqrt, "sin": ca.sin, "cos": ca.cos,
                                                        "Abs": ca.fabs, "atan2": ca.atan2}, "math"])
    T, J = conv(*env)
    tag = "cse" if cse else "nocse"
    fn = ca.Function(f"cas_{tag}", sx, [ca.vertcat(*T), ca.vertcat(*J)], {"cse": cse})
    cg = ca.CodeGenerator(f"cas_{tag}.c", {"with_header": False, "casadi_real": "double"})
    cg.add(fn)
    cg.generate(str(tmp) + "/")
    nw = fn.sz_w()
    n = len(d["args"])
    return (f'typedef long long casadi_int;\nint cas_{tag}(const double **arg, double **res, casadi_int *iw, double *w, int mem);\n'
            f"static double w_{tag}[{nw + 1}];\n"
            f"void peer_casadi_{tag}(const double **in, double *T, double *J) {{\n"
            f"  const double *arg[{n}]; for (int k = 0; k < {n}; k++) arg[k] = in[k];\n"
            f"  double *res[2] = {{T, J}}; cas_{tag}(arg, res, 0, w_{tag}, 0); }}\n")


def peer_symforce(d, tmp: Path) -> str:
    import symforce
    symforce.set_symbolic_api("sympy")
    symforce.set_epsilon_to_number()
    import symforce.symbolic as sf
    from symforce import codegen
    from symforce.values import Values
    inputs = Values()
    for name, syms, _ in d["args"]:
        inputs[name] = syms[0] if len(syms) == 1 else sf.Matrix([[s_] for s_ in syms])
    outputs = Values(T=sf.Matrix([[e] for e in d["T"]]), J=sf.Matrix([[e] for e in d["J"]]))
    cg = codegen.Codegen(inputs=inputs, outputs=outputs, config=codegen.CppConfig(), name="sf_kernel")
    cg.generate_function(output_dir=str(tmp / "sf"), skip_directory_nesting=True)
    header = next((tmp / "sf").rglob("sf_kernel.h"))
    lines = [f'#include "{header}"', 'extern "C" void peer_symforce(const double **in, double *T, double *J) {']
    call = []
    for k, (name, syms, _) in enumerate(d["args"]):
        if len(syms) == 1:
            call.append(f"in[{k}][0]")
        else:
            lines.append(f"  const Eigen::Matrix<double, {len(syms)}, 1> a{k} = "
                         f"Eigen::Map<const Eigen::Matrix<double, {len(syms)}, 1>>(in[{k}]);")
            call.append(f"a{k}")
    nj = len(d["J"])
    lines += [f"  Eigen::Matrix<double, 3, 1> t; Eigen::Matrix<double, {nj}, 1> j;",
              f"  sym::SfKernel<double>({', '.join(call)}, &t, &j);",
              "  for (int i = 0; i < 3; i++) T[i] = t[i];", f"  for (int i = 0; i < {nj}; i++) J[i] = j[i];", "}"]
    return "\n".join(lines) + "\n", header.read_text()


WF_SHIM = r"""
#include <cmath>
namespace wf {
template <int R, int C> struct ispan { const double *p; double operator()(int i, int j) const { return p[i * C + j]; } };
template <int R, int C> struct ospan { double *p; double &operator()(int i, int j) const { return p[i * C + j]; } };
template <int R, int C> ispan<R, C> make_input_span(const double *x) { return {x}; }
template <int R, int C> ospan<R, C> make_output_span(double *x) { return {x}; }
}
"""


def peer_wrenfold(d) -> str:
    from wrenfold import code_generation as cg
    from wrenfold import type_annotations as ta
    from wrenfold.sympy_conversion import from_sympy
    names = [n for n, _, _ in d["args"]]
    ann = {n: ("ta.FloatScalar" if len(syms) == 1 else f"ta.Vector{len(syms)}") for n, syms, _ in d["args"]}
    T = from_sympy(sp.Matrix(d["T"]))
    J = from_sympy(sp.Matrix(d["J"]))

    def body(*vals):
        pairs = []
        for (_, syms, _), v in zip(d["args"], vals):
            pairs += [(from_sympy(s_), v if len(syms) == 1 else v[i]) for i, s_ in enumerate(syms)]
        return [cg.OutputArg(T.subs(pairs), "T"), cg.OutputArg(J.subs(pairs), "J")]

    ns = {"ta": ta, "body": body}
    exec(f"def wf_kernel({', '.join(f'{n}: {ann[n]}' for n in names)}):\n    return body({', '.join(names)})", ns)
    code = cg.generate_function(ns["wf_kernel"], cg.CppGenerator())
    call = ", ".join(f"in[{k}][0]" if len(syms) == 1 else f"in[{k}]" for k, (_, syms, _) in enumerate(d["args"]))
    return (WF_SHIM + code + '\nextern "C" void peer_wrenfold(const double **in, double *T, double *J) '
            f"{{ double *t = T, *j = J; wf_kernel<double>({call}, t, j); }}\n"), code


HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include <math.h>
#include "model_point.h"
#include "rotation.h"
typedef void (*fn_t)(const double **, double *, double *);
%(decls)s
/* CPU time of this thread: the machine is shared, and time the harness spends descheduled
 * is no one's cost (wall time made the ratios swing by 30%% between runs). */
static double now(void) { struct timespec t; clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
static int cmp(const void *a, const void *b) { double x = *(const double *)a, y = *(const double *)b; return (x > y) - (x < y); }
enum { NARG = %(narg)d, PP = %(pp)d, NT = 3, NJ = %(nj)d, NPEER = %(npeer)d, PERMODEL = %(permodel)d };
static const int size[NARG] = {%(sizes)s};
int main(int argc, char **argv) {
  size_t n = (size_t)atol(argv[1]); int reps = atoi(argv[2]); size_t evals = (size_t)atol(argv[3]);
  FILE *fin = fopen(argv[4], "rb"); size_t n_in; if (fread(&n_in, sizeof n_in, 1, fin) != 1) return 1;
  double *shared[NARG], *X = malloc(sizeof(double) * size[PP] * n);
  for (int k = 0; k < NARG; k++) { shared[k] = malloc(sizeof(double) * size[k]);
    if (k != PP && fread(shared[k], sizeof(double), size[k], fin) != (size_t)size[k]) return 1; }
  double *src = malloc(sizeof(double) * size[PP] * n_in);
  if (fread(src, sizeof(double), size[PP] * n_in, fin) != size[PP] * n_in) return 1;
  for (size_t i = 0; i < n; i++) for (int c = 0; c < size[PP]; c++) X[size[PP] * i + c] = src[size[PP] * (i %% n_in) + c];
  double *T = malloc(sizeof(double) * NT * n), *J = malloc(sizeof(double) * NJ * n);
  fn_t fns[NPEER] = {%(fns)s};
  const char *names[NPEER + 1] = {%(names)s, "phototri per-model"};
  const double *in[NARG]; for (int k = 0; k < NARG; k++) in[k] = shared[k];
  for (int k = 1; k < NPEER; k++) {
    double worst = 0; for (size_t i = 0; i < 1000 && i < n; i++) {
      double T0[NT], J0[NJ], T1[NT], J1[NJ]; in[PP] = X + size[PP] * i;
      fns[0](in, T0, J0); fns[k](in, T1, J1);
      for (int j = 0; j < NT; j++) { double e = fabs(T1[j] - T0[j]) / (fabs(T0[j]) + 1e-300); if (e > worst) worst = e; }
      for (int j = 0; j < NJ; j++) { double e = fabs(J1[j] - J0[j]) / (fabs(J0[j]) + 1e-12); if (e > worst) worst = e; }
    }
    printf("agree %%s %%.3e\n", names[k], worst);
  }
  int ntimed = NPEER + PERMODEL;
  double *t = malloc(sizeof(double) * ntimed * reps), sum = 0;
  for (int k = 0; k < NPEER; k++)  /* warm-up: every peer once over all points (first touch of T, J) */
    for (size_t i = 0; i < n; i++) { in[PP] = X + size[PP] * i; fns[k](in, T + NT * i, J + NJ * i); }
  for (int r = 0; r < reps; r++) {
    for (int k = 0; k < ntimed; k++) {
      double t0 = now(); size_t done = 0;
      for (size_t e = 0; e < evals; e += n) {
        if (k < NPEER) { fn_t fn = fns[k]; for (size_t i = 0; i < n; i++) { in[PP] = X + size[PP] * i; fn(in, T + NT * i, J + NJ * i); } }
        else { %(permodel_code)s }
        sum += T[0] + J[5]; done += n;
      }
      t[k * reps + r] = (now() - t0) / (double)done * 1e9;
    }
  }
  for (int k = 0; k < ntimed; k++) { qsort(t + k * reps, reps, sizeof(double), cmp); printf("time %%s %%.3f\n", names[k], t[k * reps + reps / 2]); }
  printf("checksum %%.17g\n", sum);
  return 0;
}
"""

PERMODEL = ("double ML[9], MR[9], dML[27], dMR[27]; phototri_rotation_aok(shared[2], ML, dML); "
            "phototri_rotation_aok(shared[3], MR, dMR); phototri_model_point_rot_batch(n, X, shared[1], ML, MR, shared[4], T, J);")


def inputs(fn: int, n: int) -> tuple[dict, np.ndarray]:
    """Shared inputs and n per-point records: realistic magnitudes."""
    rng = np.random.default_rng(fn)
    if fn in (1, 2):
        obs = rng.uniform(-80, 80, (n, 4))
        obs[:, 2] = obs[:, 0] - 60 - 10 * rng.uniform(size=n)
        return {"f": [153.0], "angles_left": [0.01, -0.02, 0.015], "angles_right": [-0.012, 0.018, 0.03],
                "base": [1.0, 0.02, -0.01]}, obs
    pg = np.column_stack([rng.uniform(-800, 800, n), rng.uniform(-800, 800, n), rng.uniform(-1800, -1600, n)])
    return {"P_H": [0.0, 0.0, 0.0], "angles": [0.012, -0.008, 1.2], "t": [1 / 1700.0]}, pg


def ops_comment(code: str) -> str:
    m = re.search(r"Total ops: (\d+)", code) or re.search(r"// total: (\d+)", code)
    return m.group(1) if m else "?"


def build(fn: int, tmp: Path, notes: list) -> tuple[list[str], list[Path], list[Path], dict]:
    d = definition(fn)
    w = tmp / f"f{fn}"
    w.mkdir()
    peers, csrc, cxxsrc, ops = ["phototri", "sympy cse+ccode", "casadi SX cse", "casadi SX"], [], [], {}
    (w / "p_phototri.c").write_text(peer_phototri(d))
    (w / "p_sympy.c").write_text(peer_sympy(d))
    (w / "p_cse.c").write_text(peer_casadi(d, True, w))
    (w / "p_nocse.c").write_text(peer_casadi(d, False, w))
    csrc += [w / "p_phototri.c", w / "p_sympy.c", w / "p_cse.c", w / "p_nocse.c", w / "cas_cse.c", w / "cas_nocse.c"]
    syms = ["peer_phototri", "peer_sympy", "peer_casadi_cse", "peer_casadi_nocse"]
    try:
        wrap, code = peer_symforce(d, w)
        (w / "p_symforce.cc").write_text(wrap)
        cxxsrc.append(w / "p_symforce.cc")
        peers.append("symforce")
        syms.append("peer_symforce")
        ops["symforce"] = ops_comment(code)
    except ImportError as e:
        notes.append(f"symforce skipped: {e}")
    try:
        code, raw = peer_wrenfold(d)
        (w / "p_wrenfold.cc").write_text(code)
        cxxsrc.append(w / "p_wrenfold.cc")
        peers.append("wrenfold")
        syms.append("peer_wrenfold")
        ops["wrenfold"] = ops_comment(raw)
    except ImportError as e:
        notes.append(f"wrenfold skipped: {e}")
    shared, X = inputs(fn, 4096)
    pp = next(k for k, (_, _, per) in enumerate(d["args"]) if per)
    sizes = [len(s_) for _, s_, _ in d["args"]]
    with open(w / "inputs.bin", "wb") as fh:
        fh.write(np.array([len(X)], dtype=np.uint64).tobytes())
        for k, (name, _, per) in enumerate(d["args"]):
            if not per:
                fh.write(np.array(shared[name], dtype=np.float64).tobytes())
        fh.write(np.ascontiguousarray(X, dtype=np.float64).tobytes())
    decls = "\n".join(f"void {s_}(const double **, double *, double *);" for s_ in syms)
    (w / "harness.c").write_text(HARNESS % {
        "decls": decls, "narg": len(sizes), "pp": pp, "nj": len(d["J"]), "npeer": len(syms),
        "permodel": int(fn == 1), "sizes": ", ".join(map(str, sizes)), "fns": ", ".join(syms),
        "names": ", ".join(f'"{p}"' for p in peers), "permodel_code": PERMODEL if fn == 1 else ""})
    csrc.append(w / "harness.c")
    return d, csrc, cxxsrc, ops


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--reps", type=int, default=31)
    ap.add_argument("--evals", type=int, default=2_000_000)
    ap.add_argument("--functions", default="1,2,3")
    a = ap.parse_args()
    from phototri.generated import C_DIR
    manifest = json.loads((ROOT / "generated" / "manifest.json").read_text())["kernels"]
    eigen = Path(ca.__file__).parent / "include" / "eigen3"
    results, notes, peer_ops = {}, [], {}
    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        for fn in map(int, a.functions.split(",")):
            d, csrc, cxxsrc, ops = build(fn, tmp, notes)
            peer_ops[fn] = ops
            w = tmp / f"f{fn}"
            for flags in (["-O2"], ["-O3", "-march=native"]):
                objs = []
                for src in [C_DIR / "model_point.c", C_DIR / "rotation.c", C_DIR / "absolute_orientation.c", *csrc]:
                    o = w / (src.stem + ".o")
                    subprocess.run(["gcc", "-std=gnu99", *flags, "-I", str(C_DIR), "-c", str(src), "-o", str(o)], check=True)
                    objs.append(o)
                for src in cxxsrc:
                    o = w / (src.stem + ".o")
                    subprocess.run(["g++", "-std=c++17", *flags, "-I", str(eigen), "-c", str(src), "-o", str(o)], check=True)
                    objs.append(o)
                exe = w / "h"
                subprocess.run(["g++", *map(str, objs), "-o", str(exe), "-lm"], check=True)
                for mode, n in (("hot", 4096), ("stream", 1_000_000)):
                    out = subprocess.run([str(exe), str(n), str(a.reps if mode == "hot" else max(5, a.reps // 4)),
                                          str(max(a.evals, n)), str(w / "inputs.bin")],
                                         capture_output=True, text=True, check=True).stdout
                    rec = {}
                    for line in out.splitlines():
                        if line.startswith("checksum"):
                            continue
                        kind, rest = line.split(" ", 1)
                        name, val = rest.rsplit(" ", 1)
                        rec.setdefault(kind, {})[name] = float(val)
                    results[(fn, " ".join(flags), mode)] = rec
                    print(f"# f{fn} {' '.join(flags)} {mode}: {rec}", flush=True)
    for note in notes:
        print("# " + note)
    print("\nOperation counts: phototri from generated/manifest.json; SymForce and wrenfold as their "
          "generated code reports (total operations)")
    for fn, name in FUNCTIONS.items():
        if fn in peer_ops:
            print(f"* function {fn} phototri_{name}: {manifest['phototri_' + name]['ops_text']}; "
                  + ", ".join(f"{k} {v} ops" for k, v in peer_ops[fn].items()))
    if 1 in peer_ops:
        print(f"* function 4 phototri_model_point_rot (per point): {manifest['phototri_model_point_rot']['ops_text']}")
    print("\n| function | flags | mode | peer | ns/eval | ratio to best peer | agreement (max rel.) |")
    print("|---|---|---|---|---:|---:|---:|")
    for (fn, flags, mode), rec in results.items():
        tm = rec["time"]
        best = min(v for k, v in tm.items() if not k.startswith("phototri"))
        for k, v in tm.items():
            f = 4 if k == "phototri per-model" else fn
            print(f"| {f} | {flags} | {mode} | {k} | {v:.1f} | {v / best:.2f} | {rec['agree'].get(k, 0.0):.1e} |")
    print("\nTargets: functions 1-3 phototri <= 0.9x the best peer; function 4 <= 0.25x the best peer's function 1.")


if __name__ == "__main__":
    main()
