"""The installed command line and the runtime's kernel library."""

from __future__ import annotations

import json
import os
import subprocess
import sys
from pathlib import Path

import numpy as np
from phototri.generated import C_DIR
from phototri.runtime.kernels import native

BIN = Path(sys.executable).parent / "phototri"


def test_phototri_kernels_lists_every_kernel_with_its_operation_count():
    out = subprocess.run([str(BIN), "kernels"], capture_output=True, text=True, check=True).stdout
    manifest = json.loads((C_DIR.parent / "manifest.json").read_text())
    assert len(out.splitlines()) == len(manifest["kernels"]) >= 25
    assert "phototri_model_point_aok (+ _batch, _segments): " in out and "sqrt" in out
    assert "phototri_rotation_aok (+ _rows): " in out


def test_phototri_build_compiles_once_and_casadi_loads_it(tmp_path):
    env = dict(os.environ, PHOTOTRI_BUILD_DIR=str(tmp_path))
    first = subprocess.run([str(BIN), "build"], capture_output=True, text=True, env=env, check=True).stdout.strip()
    lib = Path(first)
    assert lib.parent == tmp_path and lib.exists()
    mtime = lib.stat().st_mtime_ns
    again = subprocess.run([str(BIN), "build"], capture_output=True, text=True, env=env, check=True).stdout.strip()
    assert again == first and lib.stat().st_mtime_ns == mtime  # cached by content
    assert [p.name for p in tmp_path.iterdir()] == [lib.name]  # no temporary left behind
    F = native.casadi_function("collinearity_opk", lib)
    xy = F([100.0, 200.0, 0.0], [100.0, 200.0, 1000.0], [0.0, 0.0, 0.0], [150.0, 0.01, -0.02]).full().ravel()
    assert np.allclose(xy, [0.01, -0.02])  # the nadir point images at the principal point


def test_build_without_a_compiler_says_so(tmp_path, monkeypatch):
    monkeypatch.setenv("PHOTOTRI_BUILD_DIR", str(tmp_path))
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.delenv("CC", raising=False)
    try:
        native.library_path()
    except native.BuildError as e:
        assert "no C compiler" in str(e)
    else:
        raise AssertionError("expected BuildError")
