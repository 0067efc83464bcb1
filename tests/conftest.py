"""Shared fixtures: the generated C compiled as C99 and as C++ (and as C99 for AVX, where
the kernels take their sines and cosines from phototri_sincos4), strict warnings; that
sine and cosine on their own; the summary of the largest errors seen."""

from __future__ import annotations

import ctypes
import subprocess
from pathlib import Path

import numpy as np
import pytest

from kernel_calls import LEDGER, has_avx
from phototri.generated import C_DIR

ROOT = Path(__file__).resolve().parents[1]
CWARN = ["-Wall", "-Wextra", "-Wpedantic", "-Werror"]


def pytest_terminal_summary(terminalreporter):
    if not LEDGER:
        return
    terminalreporter.write_sep("-", "largest errors seen")
    for check, (value, where) in sorted(LEDGER.items()):
        terminalreporter.write_line(f"{check:48s} {value:.3e}  ({where})")


def _compile(tmp: Path, compiler: list[str], name: str) -> Path:
    out = tmp / name
    cmd = compiler + CWARN + ["-O2", "-fPIC", "-shared", "-I", str(C_DIR)]
    cmd += [str(p) for p in sorted(C_DIR.glob("*.c"))] + ["-o", str(out), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, f"{' '.join(cmd)}\n{r.stderr}"
    return out


@pytest.fixture(scope="session")
def c_library(tmp_path_factory) -> Path:
    """generated/c compiled as C99 with every warning an error."""
    return _compile(tmp_path_factory.mktemp("c99"), ["gcc", "-std=c99"], "libk_c99.so")


@pytest.fixture(scope="session")
def avx_library(tmp_path_factory) -> Path:
    """generated/c compiled as C99 for AVX: the vectorised sines and cosines."""
    if not has_avx():
        pytest.skip("needs a CPU with AVX")
    return _compile(tmp_path_factory.mktemp("avx"), ["gcc", "-std=c99", "-mavx"], "libk_avx.so")


@pytest.fixture(scope="session")
def cxx_library(tmp_path_factory) -> Path:
    """generated/c compiled as C++ by g++, with every warning an error."""
    return _compile(tmp_path_factory.mktemp("cxx"), ["g++", "-x", "c++"], "libk_cxx.so")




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
    out = tmp_path_factory.mktemp("sincos") / "libsincos.so"
    cmd = ["gcc", "-std=c99", *CWARN, "-O2", "-mavx", "-fPIC", "-shared", "-I", str(C_DIR),
           str(ROOT / "tests" / "c" / "sincos_driver.c"), "-o", str(out), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, f"{' '.join(cmd)}\n{r.stderr}"
    return CSinCos(out)
