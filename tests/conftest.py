"""Shared fixtures: the generated C compiled as C99 and as C++, strict warnings; the
summary of the largest errors seen."""

from __future__ import annotations

import subprocess
from pathlib import Path

import pytest

from kernel_calls import LEDGER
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
def cxx_library(tmp_path_factory) -> Path:
    """generated/c compiled as C++ by g++, with every warning an error."""
    return _compile(tmp_path_factory.mktemp("cxx"), ["g++", "-x", "c++"], "libk_cxx.so")


