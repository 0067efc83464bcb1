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
from kernel_calls import KERNELS, CKernel, call, has_avx, kernel_names, record

N = 1000
BOUND = 1e-12


# Compiled for AVX, the C kernels take their sines and cosines from phototri_sincos4
# (derive/trig.py; within 1.5 ulp of the true values, tests/test_trig.py), elsewhere from
# libm, as numpy does. Where an output cancels (a coplanarity residual F near zero, a
# Jacobian entry that is a difference of large products), one ulp in a cosine moves it by
# far more than 1e-12 of itself. The comparison is of the arithmetic the two backends
# print, so against the AVX build the numpy kernel is called with the C's sines and cosines.
def call_with_c_trig(name: str, args: dict, c_sincos):
    module = KERNELS[name][0]
    saved = module.sin, module.cos
    module.sin, module.cos = (lambda x: c_sincos(x)[0]), (lambda x: c_sincos(x)[1])
    try:
        return call(name, args)
    finally:
        module.sin, module.cos = saved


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


@pytest.fixture(scope="module", params=["c99", "cxx", "avx"])
def lib(request):
    fixture = {"c99": "c_library", "cxx": "cxx_library", "avx": "avx_library"}[request.param]
    return request.param, ctypes.CDLL(str(request.getfixturevalue(fixture)))


def _reference(kernel, args, label, request):
    if label == "avx":
        return call_with_c_trig(kernel, args, request.getfixturevalue("c_sincos"))
    return call(kernel, args)


@pytest.mark.parametrize("kernel", kernel_names())
def test_single_point_function_matches_numpy(kernel, lib, request):
    label, dll = lib
    args = inputs(kernel, N, np.random.default_rng(3))
    _compare(kernel, CKernel(dll, kernel).call_each(args), _reference(kernel, args, label, request), label)


@pytest.mark.parametrize("kernel", [k for k in kernel_names() if any(p for _, _, p in KERNELS[k][1])])
def test_batched_function_matches_numpy(kernel, lib, request):
    """The batch takes the shared inputs (a model's rotations, a photo's orientation) once."""
    label, dll = lib
    args = inputs(kernel, N, np.random.default_rng(4))
    shared = {a: np.broadcast_to(np.asarray(args[a])[0], np.shape(args[a]))
              for a, _, per_point in KERNELS[kernel][1] if not per_point}
    args = {**args, **shared}
    _compare(kernel, CKernel(dll, kernel).call_batch(args), _reference(kernel, args, label, request),
             label + " batch")


def test_exported_symbols_are_prefixed(c_library):
    """Every exported symbol is phototri_*, or CasADi's mandatory jac_phototri_*."""
    out = subprocess.run(["nm", "-D", "--defined-only", str(c_library)], capture_output=True, text=True,
                         check=True).stdout
    names = [line.split()[-1] for line in out.splitlines() if line.split()[1] in "TDRB"]
    assert len(names) > 100
    bad = [n for n in names if not n.startswith(("phototri_", "jac_phototri_")) and n not in ("_init", "_fini")]
    assert not bad, bad


@pytest.mark.skipif(not has_avx(), reason="needs a CPU with AVX")
def test_chunked_batch_loop_is_bit_identical_to_the_plain_loop(c_library, tmp_path):
    """With AVX the batch functions that take square roots run in chunks (roots in a pass of
    their own, so the rest vectorises); the values must be those of the plain loop, bit for
    bit, over a point count that is not a multiple of the chunk (a partial last chunk)."""
    from phototri.generated import C_DIR

    lib = tmp_path / "libk_avx.so"
    # libm's sines and cosines, as in the plain build: the loops are compared, not the trig
    cmd = ["gcc", "-std=c99", "-Wall", "-Wextra", "-Wpedantic", "-Werror", "-O3", "-mavx2", "-DPHOTOTRI_LIBM_TRIG",
           "-fPIC", "-shared",
           "-I", str(C_DIR), *map(str, sorted(C_DIR.glob("*.c"))), "-o", str(lib), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    avx = ctypes.CDLL(str(lib))
    plain = ctypes.CDLL(str(c_library))
    chunked = [k for k in kernel_names() if any(p for _, _, p in KERNELS[k][1])
               and "root0[j] = sqrt" in _batch_source(k)]
    assert len(chunked) >= 4
    for kernel in chunked:
        args = inputs(kernel, 200, np.random.default_rng(6))
        shared = {a: np.broadcast_to(np.asarray(args[a])[0], np.shape(args[a]))
                  for a, _, per_point in KERNELS[kernel][1] if not per_point}
        args = {**args, **shared}
        for a, b in zip(CKernel(avx, kernel).call_batch(args), CKernel(plain, kernel).call_batch(args)):
            assert np.array_equal(a, b), kernel


def _batch_source(kernel: str) -> str:
    from phototri.generated import C_DIR

    for p in C_DIR.glob("*.c"):
        text = p.read_text()
        start = text.find(f"void phototri_{kernel}_batch(")
        if start >= 0:
            return text[start:text.find("\n}\n", start)]
    return ""
