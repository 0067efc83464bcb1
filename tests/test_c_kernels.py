"""The generated C against the generated numpy kernels, compiled as C99 and as C++.

Both libraries are built by the fixtures with -Wall -Wextra -Wpedantic -Werror, so a
warning in the generated C fails here too. Agreement: |c - py| <= 1e-12 * max(|py|, s)
entry by entry, s the largest magnitude at that point of the entry's column: of the
whole value for a value output, of the column for a Jacobian block (as
test_jacobians.py scales its errors), so a block that mixes units (B of
absolute_orientation: X_H columns ~1e-3, a t column ~1e3) is checked at 1e-12 relative
in each column, and entries that are zero up to rounding do not blow the bound up.
"""

from __future__ import annotations

import ctypes
import subprocess

import numpy as np
import pytest

from aerial import inputs
from kernel_calls import KERNELS, CKernel, call, kernel_names, record

N = 1000
BOUND = 1e-12


def _compare(name, c_out, py_out, label):
    worst = 0.0
    for (blk, dims, of, _), c, p in zip(KERNELS[name][2], c_out, py_out):
        # (n, rows, cols): a value output is one column, a Jacobian block its columns
        shape = (len(c), -1, 1) if of is None else (len(c),) + tuple(dims)
        p = np.asarray(p).reshape(shape)
        c = np.asarray(c).reshape(p.shape)
        scale = np.maximum(np.abs(p), np.abs(p).max(axis=1, keepdims=True))
        err = (np.abs(c - p) / np.maximum(scale, 1e-300)).max()
        worst = max(worst, err)
        assert err <= BOUND, f"{label} {name}.{blk}: relative difference {err:.2e}"
    record(f"C vs Python ({label})", worst, name)


@pytest.fixture(scope="module", params=["c99", "cxx"])
def lib(request, c_library, cxx_library):
    return request.param, ctypes.CDLL(str(c_library if request.param == "c99" else cxx_library))


@pytest.mark.parametrize("kernel", kernel_names())
def test_single_point_function_matches_numpy(kernel, lib):
    label, dll = lib
    args = inputs(kernel, N, np.random.default_rng(3))
    _compare(kernel, CKernel(dll, kernel).call_each(args), call(kernel, args), label)


@pytest.mark.parametrize("kernel", [k for k in kernel_names() if any(p for _, _, p in KERNELS[k][1])])
def test_batched_function_matches_numpy(kernel, lib):
    """The batch takes the shared inputs (a model's rotations, a photo's orientation) once."""
    label, dll = lib
    args = inputs(kernel, N, np.random.default_rng(4))
    shared = {a: np.broadcast_to(np.asarray(args[a])[0], np.shape(args[a]))
              for a, _, per_point in KERNELS[kernel][1] if not per_point}
    args = {**args, **shared}
    _compare(kernel, CKernel(dll, kernel).call_batch(args), call(kernel, args), label + " batch")


def test_exported_symbols_are_prefixed(c_library):
    """Every exported symbol is phototri_*, or CasADi's mandatory jac_phototri_*."""
    out = subprocess.run(["nm", "-D", "--defined-only", str(c_library)], capture_output=True, text=True,
                         check=True).stdout
    names = [line.split()[-1] for line in out.splitlines() if line.split()[1] in "TDRB"]
    assert len(names) > 100
    bad = [n for n in names if not n.startswith(("phototri_", "jac_phototri_")) and n not in ("_init", "_fini")]
    assert not bad, bad
