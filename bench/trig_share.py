"""How much of functions 1 and 3 is their trigonometry: each kernel compiled three ways.

    .venv/bin/python bench/trig_share.py [--rounds 31]

* ``libm``     -- the generated file with PHOTOTRI_LIBM_TRIG: libm's sin and cos (what
                  every peer's code calls, and -ffast-math builds of the kernels);
* ``own``      -- the generated file as it is: phototri_sincos, inlined (derive/trig.py);
* ``no trig``  -- sin and cos replaced by one multiply-add each (the arithmetic alone:
                  the cost of everything but the trigonometry, for the issue's "how far
                  from the cost of the arithmetic").

Each variant is its own executable over the same 4096 cases (hot, in cache); the
executables run alternately, ``--rounds`` times, and the table gives each one's fastest
round (thread CPU time): on a shared machine the minimum is the steadiest figure. Flags:
-O2, and -O3 -march=native, as bench/kernels_c.py. This is a benchmark that prints a
table; no test asserts a time.
"""

from __future__ import annotations

import argparse
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
C_DIR = ROOT / "generated" / "c"

# Stand-ins that keep the data dependence on the angle (so nothing folds away) at the
# price of one multiply-add; math.h is included first, so its declarations are untouched.
NO_TRIG = """#include <math.h>
#define PHOTOTRI_SINCOS_DEFINED
#define PHOTOTRI_TRIG(lanes, k, call) (call)
#define sin(x) (0.999 * (x) + 1e-3)
#define cos(x) (1.0 - 0.5 * (x))
"""

HARNESS = r"""
#include <stdio.h>
#include <stdlib.h>
#include <time.h>
#include "model_point.h"
#include "absolute_orientation.h"
static double now(void) { struct timespec t; clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t); return t.tv_sec + 1e-9 * t.tv_nsec; }
int main(int argc, char **argv) {
  const int n = 4096, reps = 100;
  double *obs = malloc(sizeof(double) * 4 * n), *ang = malloc(sizeof(double) * 6 * n);
  double *pg = malloc(sizeof(double) * 3 * n), out[33], acc = 0.0, f = 150.0, base[3] = {1.0, 0.01, 0.02};
  double ph[3] = {100.0, 200.0, 1700.0}, t = 1.0e-3, t0, f1, f3;
  int i, r;
  (void)argc; (void)argv;
  srand(2);
  for (i = 0; i < 4 * n; ++i) obs[i] = (rand() / (double)RAND_MAX - 0.5) * 100.0;
  for (i = 0; i < 6 * n; ++i) ang[i] = (rand() / (double)RAND_MAX - 0.5) * 0.1;
  for (i = 0; i < 3 * n; ++i) pg[i] = rand() / (double)RAND_MAX * 1000.0;
  t0 = now();
  for (r = 0; r < reps; ++r)
    for (i = 0; i < n; ++i) { phototri_model_point_aok(obs + 4 * i, &f, ang + 6 * i, ang + 6 * i + 3, base, out, out + 3); acc += out[0]; }
  f1 = (now() - t0) / ((double)reps * n) * 1e9;
  t0 = now();
  for (r = 0; r < reps; ++r)
    for (i = 0; i < n; ++i) { phototri_absolute_orientation_aok(ph, ang + 3 * i, &t, pg + 3 * i, out, out + 3); acc += out[4]; }
  f3 = (now() - t0) / ((double)reps * n) * 1e9;
  printf("%.3f %.3f %d\n", f1, f3, acc == 42.0);
  return 0;
}
"""

VARIANTS = {"libm": ["-DPHOTOTRI_LIBM_TRIG"], "own": [], "no trig": ["-include", "notrig.h"]}


def main() -> None:
    ap = argparse.ArgumentParser()
    ap.add_argument("--rounds", type=int, default=31)
    a = ap.parse_args()
    rows = []
    with tempfile.TemporaryDirectory() as tmp:
        w = Path(tmp)
        (w / "notrig.h").write_text(NO_TRIG)
        (w / "harness.c").write_text(HARNESS)
        for flags in (["-O2"], ["-O3", "-march=native"]):
            exes = {}
            for name, extra in VARIANTS.items():
                exe = w / f"h_{name.replace(' ', '_')}_{flags[0][1:]}"
                objs = []
                for src in ("model_point.c", "absolute_orientation.c"):
                    o = w / f"{exe.name}_{src}.o"
                    subprocess.run(["gcc", "-std=gnu99", *flags, *extra, "-I", str(C_DIR), "-I", str(w),
                                    "-c", str(C_DIR / src), "-o", str(o)], check=True, cwd=w)
                    objs.append(str(o))
                subprocess.run(["gcc", "-std=gnu99", *flags, "-I", str(C_DIR), str(w / "harness.c"), *objs,
                                "-o", str(exe), "-lm"], check=True)
                exes[name] = exe
            best = {name: [float("inf"), float("inf")] for name in exes}
            for _ in range(a.rounds):
                for name, exe in exes.items():
                    f1, f3, _ = subprocess.run([str(exe)], capture_output=True, text=True, check=True).stdout.split()
                    best[name] = [min(best[name][0], float(f1)), min(best[name][1], float(f3))]
            rows.append((" ".join(flags), best))
            print(f"# {' '.join(flags)}: {best}", file=sys.stderr, flush=True)
    print(f"fastest of {a.rounds} rounds, ns per evaluation (4096 cases in cache)\n")
    print("| flags | function | libm | own (phototri_sincos) | no trig (arithmetic alone) | trig share with libm "
          "| own / libm | trig share with own |")
    print("|---|---|---:|---:|---:|---:|---:|---:|")
    for flags, best in rows:
        for k, fn in ((0, "1 model_point_aok (6 angles)"), (1, "3 absolute_orientation_aok (3 angles)")):
            lib, own, none = best["libm"][k], best["own"][k], best["no trig"][k]
            print(f"| {flags} | {fn} | {lib:.1f} | {own:.1f} | {none:.1f} | {(lib - none) / lib:.0%} | "
                  f"{own / lib:.2f} | {(own - none) / own:.0%} |")


if __name__ == "__main__":
    main()
