"""Calling the generated kernels by name, from numpy and from C (ctypes), and the ledger
of the largest errors each check saw (printed at the end of the run)."""

from __future__ import annotations

import ctypes
import subprocess
from pathlib import Path

import numpy as np
from phototri.generated import C_DIR
from phototri.generated.python import KERNELS

CWARN = ["-Wall", "-Wextra", "-Wpedantic", "-Werror"]

LEDGER: dict[str, tuple[float, str]] = {}


def record(check: str, value: float, where: str) -> None:
    """Keep the largest error per check."""
    if check not in LEDGER or value > LEDGER[check][0]:
        LEDGER[check] = (float(value), where)


def compile_c(out: Path, compiler: list[str], flags=("-O2",), sources=None) -> Path:
    """A shared library of the generated C (or of the given sources, which may include it),
    every warning an error."""
    sources = sorted(C_DIR.glob("*.c")) if sources is None else sources
    cmd = [*compiler, *CWARN, *flags, "-fPIC", "-shared", "-I", str(C_DIR), *map(str, sources),
           "-o", str(out), "-lm"]
    r = subprocess.run(cmd, capture_output=True, text=True)
    assert r.returncode == 0, f"{' '.join(cmd)}\n{r.stderr}"
    return out


def cpu_has(flag: str) -> bool:
    """Whether this CPU has the instruction-set extension (a /proc/cpuinfo flag: avx, fma)."""
    try:
        return f" {flag} " in " " + open("/proc/cpuinfo").read().replace("\n", " ") + " "
    except OSError:
        return False


def kernel_names():
    return sorted(KERNELS)


def call(name: str, args: dict):
    """Call the generated numpy kernel by name with arguments by name."""
    module, arg_table, _ = KERNELS[name]
    return getattr(module, name)(*(args[a] for a, _, _ in arg_table))


def call_jacobians(name: str, args: dict):
    module, arg_table, _ = KERNELS[name]
    return getattr(module, name + "_jacobians")(*(args[a] for a, _, _ in arg_table))


def flat(a: np.ndarray, dims: tuple) -> np.ndarray:
    """(n, *dims) -> (n, prod(dims)), row-major."""
    return np.ascontiguousarray(a, dtype=np.float64).reshape(a.shape[0] if a.ndim > len(dims) else 1, -1)


class CKernel:
    """ctypes access to phototri_<name> and phototri_<name>_batch."""

    def __init__(self, lib: ctypes.CDLL, name: str):
        self.name = name
        _, self.args, self.outs = KERNELS[name]
        self.single = getattr(lib, "phototri_" + name)
        self.single.restype = None
        self.batch = getattr(lib, "phototri_" + name + "_batch", None)
        if self.batch is not None:
            self.batch.restype = None

    @staticmethod
    def _size(dims):
        return int(np.prod(dims)) if dims else 1

    def call_each(self, args: dict) -> list[np.ndarray]:
        """The single-point function once per case: outputs (n, size) per block."""
        n = len(next(iter(args.values())))
        ins = [np.ascontiguousarray(np.asarray(args[a], dtype=np.float64).reshape(n, -1)) for a, _, _ in self.args]
        outs = [np.zeros((n, self._size(d))) for _, d, *_ in self.outs]
        for i in range(n):
            ptrs = [x[i].ctypes.data_as(ctypes.c_void_p) for x in ins]
            ptrs += [o[i].ctypes.data_as(ctypes.c_void_p) for o in outs]
            self.single(*ptrs)
        return outs

    def call_batch(self, args: dict, n: int | None = None) -> list[np.ndarray]:
        """The batched function: per-point arrays of n records (the first n, n=0 allowed, if
        given), shared inputs from case 0."""
        cases = len(next(iter(args.values())))
        n = cases if n is None else n
        ins = []
        for a, _, per_point in self.args:
            x = np.asarray(args[a], dtype=np.float64).reshape(cases, -1)
            ins.append(np.ascontiguousarray(x[:n] if per_point else x[0]))
        outs = [np.zeros((n, self._size(d))) for _, d, *_ in self.outs]
        ptrs = [x.ctypes.data_as(ctypes.c_void_p) for x in ins + outs]
        self.batch(ctypes.c_size_t(n), *ptrs)
        return outs
