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
import platform
import shutil
import subprocess

import numpy as np
import pytest
from aerial import inputs
from kernel_calls import KERNELS, CKernel, call, compile_c, cpu_has, kernel_names, record

N = 1000
BOUND = 1e-12


# The C kernels take their sines and cosines from phototri_sincos (derive/trig.py; within
# 1.5 ulp of the true values, tests/test_trig.py), numpy from libm. Where an output cancels
# (a coplanarity residual F near zero, a Jacobian entry that is a difference of large
# products), one ulp in a cosine moves it by far more than 1e-12 of itself. The comparison
# is of the arithmetic the two backends print, so the numpy kernel is called with the C's
# sines and cosines.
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


def _reference(kernel, args, request):
    return call_with_c_trig(kernel, args, request.getfixturevalue("c_sincos"))


@pytest.mark.parametrize("kernel", kernel_names())
def test_single_point_function_matches_numpy(kernel, lib, request):
    label, dll = lib
    args = inputs(kernel, N, np.random.default_rng(3))
    _compare(kernel, CKernel(dll, kernel).call_each(args), _reference(kernel, args, request), label)


@pytest.mark.parametrize("kernel", [k for k in kernel_names() if any(p for _, _, p in KERNELS[k][1])])
def test_batched_function_matches_numpy(kernel, lib, request):
    """The batch takes the shared inputs (a model's rotations, a photo's orientation) once."""
    label, dll = lib
    args = inputs(kernel, N, np.random.default_rng(4))
    shared = {a: np.broadcast_to(np.asarray(args[a])[0], np.shape(args[a]))
              for a, _, per_point in KERNELS[kernel][1] if not per_point}
    args = {**args, **shared}
    _compare(kernel, CKernel(dll, kernel).call_batch(args), _reference(kernel, args, request),
             label + " batch")


# Segments of a block's models: empty ones, single points, odd counts and more than a chunk.
SEGMENTS = (3, 0, 1, 67, 2, 0, 5)


@pytest.mark.parametrize("kernel", [k for k in kernel_names() if any(p for _, _, p in KERNELS[k][1])])
def test_segments_function_is_a_batch_per_segment(kernel, lib):
    """_segments over several segments, each with its own shared inputs: the bits of one
    _batch call per segment."""
    label, dll = lib
    k = CKernel(dll, kernel)
    n = sum(SEGMENTS)
    args = inputs(kernel, n, np.random.default_rng(6))
    ins = [np.ascontiguousarray(np.asarray(args[a], dtype=np.float64).reshape(n, -1)[:n if pp else len(SEGMENTS)])
           for a, _, pp in k.args]
    outs = [np.full((n, k._size(d)), np.nan) for _, d, *_ in k.outs]
    seg = getattr(dll, f"phototri_{kernel}_segments")
    seg.restype = None
    counts = np.array(SEGMENTS, dtype=np.uintp)
    seg(ctypes.c_size_t(len(SEGMENTS)), counts.ctypes.data_as(ctypes.c_void_p),
        *[x.ctypes.data_as(ctypes.c_void_p) for x in ins + outs])
    start = np.concatenate([[0], np.cumsum(SEGMENTS)])
    for s_, c in enumerate(SEGMENTS):
        one = {a: (x[start[s_]:start[s_ + 1]] if pp else np.repeat(x[s_:s_ + 1], c, axis=0))
               for (a, _, pp), x in zip(k.args, ins)}
        for got, want in zip(outs, k.call_batch(one, int(c)) if c else []):
            assert np.array_equal(got[start[s_]:start[s_ + 1]], want), f"{label} {kernel} segment {s_}"
    assert all(np.all(np.isfinite(o)) for o in outs)  # every record written


@pytest.mark.parametrize("kernel", [k for k in kernel_names() if not any(p for _, _, p in KERNELS[k][1])])
def test_rows_function_is_a_call_per_row(kernel, lib):
    label, dll = lib
    k = CKernel(dll, kernel)
    n = 37
    args = inputs(kernel, n, np.random.default_rng(7))
    ins = [np.ascontiguousarray(np.asarray(args[a], dtype=np.float64).reshape(n, -1)) for a, _, _ in k.args]
    outs = [np.full((n, k._size(d)), np.nan) for _, d, *_ in k.outs]
    rows = getattr(dll, f"phototri_{kernel}_rows")
    rows.restype = None
    rows(ctypes.c_size_t(n), *[x.ctypes.data_as(ctypes.c_void_p) for x in ins + outs])
    for got, want in zip(outs, k.call_each(args)):
        assert np.array_equal(got, want), f"{label} {kernel}"


def test_exported_symbols_are_prefixed(c_library):
    """Every exported symbol is phototri_*, or CasADi's mandatory jac_phototri_*."""
    out = subprocess.run(["nm", "-D", "--defined-only", str(c_library)], capture_output=True, text=True,
                         check=True).stdout
    names = [line.split()[-1] for line in out.splitlines() if line.split()[1] in "TDRB"]
    assert len(names) > 100
    bad = [n for n in names if not n.startswith(("phototri_", "jac_phototri_")) and n not in ("_init", "_fini")]
    assert not bad, bad


BATCHED = [k for k in kernel_names() if any(p for _, _, p in KERNELS[k][1])]
# Point counts around the batch loops' widths: none, one, odd, a whole chunk and one short of
# it (PHOTOTRI_CHUNK = 64), whole chunks and a partial remainder.
SIZES = (0, 1, 2, 3, 63, 64, 65, 131)
# The batch loops' paths (templates/c/family.c.jinja), each compiled where the target has it:
# the default build at -O2 (gcc and clang: vectors of two doubles), the chunked path (the
# path of a compiler without GCC's vector extension, on x86-64), the plain loop, and the
# default with AVX2 at -O3 (without -mfma: no contraction, the same phototri_sincos as the
# others); the vectors also by clang and g++. Compiler and flags.
BUILDS = {
    "O2": (["gcc", "-std=c99"], ["-O2"]),
    "O2 chunks": (["gcc", "-std=c99"], ["-O2", "-DPHOTOTRI_NO_VECTORS"]),
    "O2 plain loop": (["gcc", "-std=c99"], ["-O2", "-DPHOTOTRI_NO_VECTORS", "-DPHOTOTRI_NO_CHUNKS"]),
    "O3 avx2": (["gcc", "-std=c99"], ["-O3", "-mavx2"]),
    "O3 avx2 chunks": (["gcc", "-std=c99"], ["-O3", "-mavx2", "-DPHOTOTRI_NO_VECTORS"]),
    "clang O2": (["clang", "-std=c99"], ["-O2"]),
    "g++ O2": (["g++", "-x", "c++"], ["-O2"]),
}


@pytest.fixture(scope="module")
def builds(tmp_path_factory):
    out = {}
    for label, (compiler, flags) in BUILDS.items():
        if ("avx" in label and not cpu_has("avx")) or shutil.which(compiler[0]) is None:
            continue
        lib = compile_c(tmp_path_factory.mktemp("build") / "libk.so", compiler, flags)
        out[label] = ctypes.CDLL(str(lib))
    return out


@pytest.mark.parametrize("kernel", BATCHED)
def test_every_batch_path_is_bit_identical_to_the_plain_loop(kernel, builds):
    """Every path of the batch loop (the chunks and the points after the last whole chunk)
    gives the plain loop's values bit for bit: the same expressions, and no contraction
    into fused multiply-adds at -std=c99. Against the single-point function the batch
    agrees to rounding, not bit for bit: it works the shared inputs into its per-point
    products (ir.hoist_shared) in another association; test_batched_function_matches_numpy
    checks the batch, and through this test every path, against the numpy kernels."""
    args = inputs(kernel, max(SIZES), np.random.default_rng(6))
    plain = CKernel(builds["O2 plain loop"], kernel)
    for label, dll in builds.items():
        k = CKernel(dll, kernel)
        for n in SIZES:
            for blk, a, b in zip(KERNELS[kernel][2], k.call_batch(args, n), plain.call_batch(args, n)):
                assert a.shape == b.shape == (n, a.shape[1]) and np.array_equal(a, b), \
                    f"{label}, n={n}: {kernel}.{blk[0]}"


@pytest.mark.parametrize("kernel", kernel_names())
def test_every_build_of_the_single_point_function_is_bit_identical(kernel, builds):
    """The single-point function stores its outputs two doubles at a time where GCC's vector
    extension is there (lowering._paired_stores) and one at a time under PHOTOTRI_NO_VECTORS
    (the plain C99 path, which the comparisons with numpy above do not compile): every build
    gives the plain build's values bit for bit, each entry in its place."""
    args = inputs(kernel, 64, np.random.default_rng(7))
    plain = CKernel(builds["O2 plain loop"], kernel).call_each(args)
    for label, dll in builds.items():
        for blk, a, b in zip(KERNELS[kernel][2], CKernel(dll, kernel).call_each(args), plain):
            assert np.array_equal(a, b), f"{label}: {kernel}.{blk[0]}"


def _packed_multiplies(lib: str, function: str) -> int:
    """Packed double multiplies (SSE2/AVX mulpd) in a function's machine code."""
    out = subprocess.run(["objdump", "-d", "--no-show-raw-insn", f"--disassemble={function}", lib],
                         capture_output=True, text=True, check=True).stdout
    return sum("mulpd" in line for line in out.splitlines())


@pytest.mark.skipif(platform.machine() != "x86_64", reason="reads x86-64 machine code")
def test_the_builds_run_the_paths_they_are_named_for(builds):
    """What test_every_batch_path_is_bit_identical_to_the_plain_loop checks are the paths:
    the vectors' and the chunks' batch loops multiply packed doubles, the plain loop's
    (next to) none, and the default build is not the chunks' (its code differs)."""
    libs = {label: dll._name for label, dll in builds.items()}
    fn = "phototri_model_point_rot_batch"
    counts = {label: _packed_multiplies(libs[label], fn) for label in ("O2", "O2 chunks", "O2 plain loop")}
    assert counts["O2"] >= 40 and counts["O2 chunks"] >= 40, counts
    assert counts["O2 plain loop"] < counts["O2"] / 4 and counts["O2 plain loop"] < counts["O2 chunks"] / 4, counts
    assert counts["O2"] != counts["O2 chunks"], counts

