"""Shared fixtures: the generated C compiled as C99 and as C++ (and as C99 for AVX, where
the kernels take their sines and cosines from phototri_sincos4), strict warnings; that
sine and cosine on their own; the summary of the largest errors seen."""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
import pytest

from kernel_calls import LEDGER, compile_c, has_avx

ROOT = Path(__file__).resolve().parents[1]


def pytest_terminal_summary(terminalreporter):
    if not LEDGER:
        return
    terminalreporter.write_sep("-", "largest errors seen")
    for check, (value, where) in sorted(LEDGER.items()):
        terminalreporter.write_line(f"{check:48s} {value:.3e}  ({where})")


@pytest.fixture(scope="session")
def c_library(tmp_path_factory) -> Path:
    """generated/c compiled as C99 with every warning an error."""
    return compile_c(tmp_path_factory.mktemp("c99") / "libk_c99.so", ["gcc", "-std=c99"])


@pytest.fixture(scope="session")
def avx_library(tmp_path_factory) -> Path:
    """generated/c compiled as C99 for AVX: the vectorised sines and cosines."""
    if not has_avx():
        pytest.skip("needs a CPU with AVX")
    return compile_c(tmp_path_factory.mktemp("avx") / "libk_avx.so", ["gcc", "-std=c99"], ["-O2", "-mavx"])


@pytest.fixture(scope="session")
def cxx_library(tmp_path_factory) -> Path:
    """generated/c compiled as C++ by g++, with every warning an error."""
    return compile_c(tmp_path_factory.mktemp("cxx") / "libk_cxx.so", ["g++", "-x", "c++"])


class CSinCos:
    """phototri_sincos4 (the generated C's vectorised sines and cosines) over numpy arrays."""

    def __init__(self, path: Path):
        lib = ctypes.CDLL(str(path))
        self.vector = bool(lib.phototri_test_vector_trig())
        self._f = lib.phototri_test_sincos
        self._f.restype = None

    def __call__(self, x) -> tuple[np.ndarray, np.ndarray]:
        x = np.asarray(x, dtype=np.float64)
        flat = np.ascontiguousarray(x.ravel())
        s, c = np.empty_like(flat), np.empty_like(flat)
        p = ctypes.POINTER(ctypes.c_double)
        self._f(ctypes.c_size_t(flat.size), flat.ctypes.data_as(p), s.ctypes.data_as(p), c.ctypes.data_as(p))
        return s.reshape(x.shape), c.reshape(x.shape)


@pytest.fixture(scope="session")
def c_sincos(tmp_path_factory) -> CSinCos:
    if not has_avx():
        pytest.skip("needs a CPU with AVX")
    out = compile_c(tmp_path_factory.mktemp("sincos") / "libsincos.so", ["gcc", "-std=c99"], ["-O2", "-mavx"],
                    [ROOT / "tests" / "c" / "sincos_driver.c"])
    return CSinCos(out)
