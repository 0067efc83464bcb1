"""The generated C under AddressSanitizer and UndefinedBehaviorSanitizer, on the test
vectors and on adversarial inputs (all zero, huge, NaN), in a child Python that preloads
libasan (ctypes into an instrumented library). Any sanitizer report aborts the child."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import pytest
from kernel_calls import compile_c

HERE = Path(__file__).resolve().parent
CHILD = r"""
import ctypes, json, sys
import numpy as np
sys.path.insert(0, sys.argv[2])
from aerial import inputs
from kernel_calls import CKernel, kernel_names
dll = ctypes.CDLL(sys.argv[1])
report = {}
for name in kernel_names():
    # 67 points: the batch loops' pairs of points and whole chunks (64), and the points after them
    args = inputs(name, 67, np.random.default_rng(5))
    k = CKernel(dll, name)
    outs = k.call_each(args) + (k.call_batch(args) if k.batch is not None else [])
    if k.batch is not None:
        k.call_batch(args, 0)
    res = {"vectors": all(np.all(np.isfinite(o)) for o in outs)}
    for label, value in (("zero", 0.0), ("huge", 1e300), ("nan", float("nan"))):
        bad = {k: np.full(np.shape(v), value) for k, v in args.items()}
        outs = k.call_each(bad) + (k.call_batch(bad) if k.batch is not None else [])
        flat = np.concatenate([np.ravel(o) for o in outs])
        res[label] = "finite" if np.all(np.isfinite(flat)) else "nan/inf" if not np.any(np.isfinite(flat)) else "mixed"
    report[name] = res
print(json.dumps(report))
"""


def _runtime(lib: str) -> str | None:
    p = subprocess.run(["gcc", f"-print-file-name={lib}"], capture_output=True, text=True).stdout.strip()
    return p if os.path.isabs(p) and Path(p).exists() else None


def test_kernels_are_clean_under_asan_and_ubsan(tmp_path):
    asan = _runtime("libasan.so")
    if asan is None:
        pytest.skip("gcc has no AddressSanitizer runtime (libasan.so) on this machine")
    lib = compile_c(tmp_path / "libk_san.so", ["gcc", "-std=c99"],
                    ["-O0", "-g", "-fsanitize=address,undefined", "-fno-sanitize-recover=all", "-fno-omit-frame-pointer"])
    env = dict(os.environ, LD_PRELOAD=asan, ASAN_OPTIONS="detect_leaks=0:abort_on_error=1",
               UBSAN_OPTIONS="halt_on_error=1:print_stacktrace=1")
    r = subprocess.run([sys.executable, "-c", CHILD, str(lib), str(HERE)], capture_output=True, text=True, env=env)
    assert r.returncode == 0 and "runtime error" not in r.stderr and "AddressSanitizer" not in r.stderr, r.stderr[-3000:]
    report = json.loads(r.stdout)
    assert len(report) >= 25
    assert all(v["vectors"] for v in report.values())  # the test vectors give finite outputs everywhere
    # NaN in, NaN out: no kernel turns a NaN input into a finite-looking answer everywhere
    assert not [k for k, v in report.items() if v["nan"] == "finite"]
    (tmp_path / "adversarial.json").write_text(json.dumps(report, indent=1))
    print(json.dumps(report))
