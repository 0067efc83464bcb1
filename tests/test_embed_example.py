"""examples/embed_c builds with its own Makefile and prints what the numpy kernels compute."""

from __future__ import annotations

import re
import shutil
import subprocess
from pathlib import Path

import numpy as np
from phototri.generated import C_DIR
from phototri.generated.python import model_point as MP
from phototri.generated.python import rotation as R

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "embed_c"


def _numbers(line):
    return [float(v) for v in re.findall(r"-?\d+\.\d+", line.split("=", 1)[1])]


def test_embedding_example_builds_runs_and_agrees(tmp_path):
    work = tmp_path / "embed_c"
    shutil.copytree(EXAMPLE, work)
    r = subprocess.run(["make", "-s", "-C", str(work), "run", f"PHOTOTRI_C={C_DIR}"], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    lines = r.stdout.splitlines()
    obs = np.array([12.5, -33.0, -58.25, -31.75])
    al, ar, base = np.array([0.010, -0.005, 0.020]), np.array([-0.015, 0.008, 0.012]), np.array([1.0, 0.02, -0.01])
    T, alpha = MP.model_point_aok(obs, 153.84, al, ar, base)
    assert np.allclose(_numbers(lines[0]), T, rtol=0, atol=1e-11)
    for i in range(3):
        assert np.allclose(_numbers(lines[1 + i]), alpha[i], rtol=0, atol=1e-11)
    pts = np.array([[12.5, -33.0, -58.25, -31.75], [40.0, 60.0, -30.0, 61.5]])
    Tb, _ = MP.model_point_rot(pts, 153.84, R.rotation_aok(al)[0], R.rotation_aok(ar)[0], base)
    for i in range(2):
        assert np.allclose(_numbers(lines[4 + i]), Tb[i], rtol=0, atol=1e-11)
