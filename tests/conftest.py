"""Shared fixtures: the generated C compiled as C99, as C++ and as C99 for AVX, strict
warnings; its sine and cosine (phototri_sincos) on their own; the summary of the largest
errors seen."""

from __future__ import annotations

import ctypes
from pathlib import Path

import numpy as np
import pytest
from kernel_calls import LEDGER, compile_c, cpu_has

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
    """generated/c compiled as C99 for AVX (VEX code, the batch loops' vectors)."""
    if not cpu_has("avx"):
        pytest.skip("needs a CPU with AVX")
    return compile_c(tmp_path_factory.mktemp("avx") / "libk_avx.so", ["gcc", "-std=c99"], ["-O2", "-mavx"])


@pytest.fixture(scope="session")
def cxx_library(tmp_path_factory) -> Path:
    """generated/c compiled as C++ by g++, with every warning an error."""
    return compile_c(tmp_path_factory.mktemp("cxx") / "libk_cxx.so", ["g++", "-x", "c++"])


class CSinCos:
    """phototri_sincos (the generated C's sines and cosines) over numpy arrays."""

    def __init__(self, path: Path):
        lib = ctypes.CDLL(str(path))
        self.own = bool(lib.phototri_test_own_trig())
        self._f = lib.phototri_test_sincos
        self._f.restype = None

    def __call__(self, x) -> tuple[np.ndarray, np.ndarray]:
        x = np.asarray(x, dtype=np.float64)
        flat = np.ascontiguousarray(x.ravel())
        s, c = np.empty_like(flat), np.empty_like(flat)
        p = ctypes.POINTER(ctypes.c_double)
        self._f(ctypes.c_size_t(flat.size), flat.ctypes.data_as(p), s.ctypes.data_as(p), c.ctypes.data_as(p))
        return s.reshape(x.shape), c.reshape(x.shape)


def _sincos_library(tmp_path_factory, label: str, flags: list[str]) -> CSinCos:
    out = compile_c(tmp_path_factory.mktemp(f"sincos_{label}") / "libsincos.so", ["gcc", "-std=c99"], flags,
                    [ROOT / "tests" / "c" / "sincos_driver.c"])
    return CSinCos(out)


@pytest.fixture(scope="session")
def c_sincos(tmp_path_factory) -> CSinCos:
    """As the kernels' libraries (tests' and runtime's) are built: -O2, no contraction."""
    return _sincos_library(tmp_path_factory, "O2", ["-O2"])


@pytest.fixture(scope="session", params=["O2", "O3 fma"])
def c_sincos_builds(request, tmp_path_factory) -> CSinCos:
    """Also with fused multiply-adds (-O3 -mfma: gcc contracts a*b + c by default in GNU C
    mode), as a user's -march=native build of the kernels does."""
    if request.param == "O2":
        return request.getfixturevalue("c_sincos")
    if not cpu_has("fma"):
        pytest.skip("needs a CPU with FMA")
    return _sincos_library(tmp_path_factory, "fma", ["-O3", "-mfma", "-ffp-contract=fast"])
