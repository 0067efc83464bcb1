"""Whole adjustments with every optional fast path switched off (fast_paths.ENABLED = False,
what PHOTOTRI_FAST_PATHS=0 sets: the sparse QR instead of the point elimination, column
solves for the cofactors, LU instead of Cholesky, the numpy kernels instead of the C ones)
give the solution the fast paths give: points and sigma0 to 1e-9 relative, the cofactors
of the points and the projection centres to 1e-8 (the column solves go through the QR of
the whole bordered matrix, whose rows mix units: the classical method's came within 2e-9
on this block), the residuals' sigmas to 1e-7 (q_vv is q_ll less the part the unknowns
explain: a difference). The fast paths at their defaults, and with the point
elimination's own choices forced (FORCED)."""

from __future__ import annotations

import os
import subprocess
import sys

import numpy as np
import pytest
from phototri.runtime import fast_paths, pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve import gauss_helmert as GH
from phototri.runtime.solve import linalg, multifrontal, normal, schur

REL = 1e-9
COFACTORS = 1e-8


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    d = tmp_path_factory.mktemp("fast") / "blk"
    simulate(d, preset="paper-1", strips=3, models=4, seed=5)
    return read_block(d)


#: The point elimination's own choices forced on this small block (the defaults keep them for
#: larger ones): the bundle's and the classical method's normal equations with a dense reduced
#: camera system (runtime/solve/normal.py: on this block its work ratio takes the point
#: elimination), the null space, the clusters' structured inverses, and S by small fronts or
#: by levels.
FORCED = {
    "default": {},
    "normal": {(normal, "DENSE_WORK_RATIO"): np.inf},
    "fronts": {(normal, "DENSE_CAMERA_VARIABLES"): 0, (schur, "NULL_SPACE_FROM"): 0, (schur, "STRUCTURED_FROM"): 1, (schur, "LEAF"): 0,
               (schur, "WIDE_LEVEL"): 0.0, (multifrontal, "LEAF"): 30},
    "levels": {(normal, "DENSE_CAMERA_VARIABLES"): 0, (schur, "NULL_SPACE_FROM"): 0, (schur, "STRUCTURED_FROM"): 1, (schur, "LEAF"): -1,
               (schur, "WIDE_LEVEL"): np.inf},
}


def _routes(monkeypatch):
    """Which routes the adjustment took: the point eliminations built, the kernels' backend,
    the Cholesky factorisations."""
    seen = {"schur": [], "backend": [], "cholesky": []}
    orig_gh, orig_k, orig_chol = GH.GaussHelmert.__init__, Kernels.__init__, linalg.cholesky_lower

    def gh(self, *a, **k):
        orig_gh(self, *a, **k)
        seen["schur"].append(self.schur)

    def kernels(self, *a, **k):
        orig_k(self, *a, **k)
        seen["backend"].append(self.backend)

    def cholesky(A):
        seen["cholesky"].append(A.shape[0])
        return orig_chol(A)
    monkeypatch.setattr(GH.GaussHelmert, "__init__", gh)
    monkeypatch.setattr(Kernels, "__init__", kernels)
    monkeypatch.setattr(linalg, "cholesky_lower", cholesky)
    return seen


def _close(a, b, what, rel=REL):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    assert np.abs(a - b).max() <= rel * np.abs(b).max(), what


@pytest.mark.parametrize("forced", list(FORCED))
@pytest.mark.parametrize("method", ["developed", "classical", "bundle", "rigorous"])
def test_the_general_routes_give_the_fast_paths_solution(block, method, forced, monkeypatch):
    if forced != "default" and method == "rigorous":
        pytest.skip("the rigorous method has no point elimination")
    if forced == "normal" and method not in ("bundle", "classical"):
        pytest.skip("the normal equations take observation equations only")
    for (module, name), value in FORCED[forced].items():
        monkeypatch.setattr(module, name, value)
    seen = _routes(monkeypatch)
    assert fast_paths.ENABLED  # the suite runs with the fast paths on
    fast = pipeline.run(block, method=method)
    on = {k: list(v) for k, v in seen.items()}
    monkeypatch.setattr(fast_paths, "ENABLED", False)
    for v in seen.values():
        v.clear()
    slow = pipeline.run(block, method=method)

    assert on["backend"] == ["batch"] and seen["backend"] == ["numpy"]
    assert on["cholesky"] and not seen["cholesky"]  # (the starting values' levels, at least)
    assert seen["schur"] and all(ps is None for ps in seen["schur"])
    if method != "rigorous":
        assert on["schur"] and all(ps is not None for ps in on["schur"])
    if forced == "normal":
        assert all(type(ps).__name__ == "NormalSchur" for ps in on["schur"])
    elif forced != "default":
        kind = {"fronts": "Multifrontal", "levels": "BlockTridiagonal"}[forced]
        assert all(type(ps.fronts).__name__ == kind for ps in on["schur"])
        assert all((ps.nullspace is not None) == (method == "developed") for ps in on["schur"])
    a, b = slow.adjusted, fast.adjusted
    assert a.converged and b.converged and len(a.history) == len(b.history)
    assert abs(a.sigma0 - b.sigma0) <= REL * b.sigma0
    assert set(a.points) == set(b.points) and set(a.point_cov) == set(b.point_cov)
    for p in b.points:
        _close(a.points[p], b.points[p], p)
    _close([a.point_cov[p] for p in sorted(b.point_cov)], [b.point_cov[p] for p in sorted(b.point_cov)],
           "point cofactors", COFACTORS)
    _close([a.photos[p].centre_cov for p in sorted(b.photos)], [b.photos[p].centre_cov for p in sorted(b.photos)],
           "centre cofactors", COFACTORS)
    if b.residuals:
        _close([r.sigma_v for r in a.residuals], [r.sigma_v for r in b.residuals], "residuals' sigmas", 1e-7)


def test_the_environment_switches_them_off():
    """PHOTOTRI_FAST_PATHS=0 in the environment of a process: fast_paths.ENABLED is False
    there (any other value, or none, leaves them on)."""
    code = "from phototri.runtime import fast_paths; print(fast_paths.ENABLED)"
    for value, expected in (("0", "False"), ("1", "True"), (None, "True")):
        env = {k: v for k, v in os.environ.items() if k != "PHOTOTRI_FAST_PATHS"}
        if value is not None:
            env["PHOTOTRI_FAST_PATHS"] = value
        out = subprocess.run([sys.executable, "-c", code], env=env, capture_output=True, text=True, check=True)
        assert out.stdout.strip() == expected
