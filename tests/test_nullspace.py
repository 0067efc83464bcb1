"""The developed method's projection-centre conditions eliminated by their null space
(runtime/solve/nullspace.py): the solve against the dense bordered matrix, the adjustment and
its cofactors against the LU path on the whole S, the reduced system definite, and a
rank-deficient constraint left to the general solver."""

from __future__ import annotations

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve import gauss_helmert as GH
from phototri.runtime.solve import nullspace, schur


@pytest.fixture(autouse=True)
def everywhere(monkeypatch):
    """The null space at any size of S (schur.NULL_SPACE_FROM is a choice of speed)."""
    monkeypatch.setattr(schur, "NULL_SPACE_FROM", 0)


@pytest.fixture(scope="module", params=["alpha-omega-kappa", "omega-phi-kappa"])
def block(tmp_path_factory, request):
    """24 models, four strips: several clusters, a first and a last model in every strip;
    in both angle systems (their axes, hence J, differ)."""
    d = tmp_path_factory.mktemp("nullspace") / "blk"
    simulate(d, preset="paper-1", strips=4, models=6, seed=4, angles=request.param)
    blk = read_block(d)
    assert blk.options.angles == {"alpha-omega-kappa": "aok", "omega-phi-kappa": "opk"}[request.param]
    return blk


def _schurs(monkeypatch):
    made = []
    orig = schur.PointSchur.__init__

    def record(self, *a, **k):
        orig(self, *a, **k)
        made.append(self)
    monkeypatch.setattr(schur.PointSchur, "__init__", record)
    return made


def test_the_solve_through_the_null_space_is_the_dense_solve(block, monkeypatch):
    made = _schurs(monkeypatch)
    seen = []
    orig = GH.GaussHelmert.solve

    def both(self, batches):
        du, K = orig(self, batches)
        assert self._factored is batches  # the point elimination solved it, not the QR
        self._set_kkt(batches)
        M = np.array(self.kkt.matrix.full())
        W = np.concatenate([b.W.ravel() for b in batches])
        rhs = np.concatenate([-W, np.zeros(self.n_unknown)])
        seen.append((np.concatenate([k.ravel() for k in K] + [du]), np.linalg.solve(M, rhs)))
        return du, K

    monkeypatch.setattr(GH.GaussHelmert, "solve", both)
    pipeline.run(block, method="developed", full_correlation=False)
    assert made and all(ps.nullspace is not None for ps in made)
    # S' is definite: the Cholesky path factored it (levels' L or fronts' R)
    assert all(getattr(ps.fronts, "L", None) is not None or getattr(ps.fronts, "R", None) is not None
               for ps in made)
    assert len(seen) >= 2
    for fast, dense in seen:
        assert np.abs(fast - dense).max() <= 1e-8 * np.abs(dense).max()


def _run(block, use_null_space: bool):
    with pytest.MonkeyPatch.context() as mp:
        made = _schurs(mp)
        if not use_null_space:
            mp.setattr(nullspace.NullSpace, "of", classmethod(lambda cls, *a, **k: None))
        res = pipeline.run(block, method="developed", full_correlation=False)
    assert made and all((ps.nullspace is not None) == use_null_space for ps in made)
    return res


def test_adjustment_and_cofactors_agree_with_the_lu_path(block):
    a = _run(block, True)
    b = _run(block, False)
    A, B = a.adjusted, b.adjusted
    assert len(A.history) == len(B.history) and abs(A.sigma0 - B.sigma0) <= 1e-9 * B.sigma0
    for p in B.points:
        assert np.abs(np.subtract(A.points[p], B.points[p])).max() <= 1e-6  # metres
    scale = max(float(np.abs(c).max()) for c in B.point_cov.values())
    assert max(float(np.abs(A.point_cov[p] - B.point_cov[p]).max()) for p in B.point_cov) <= 1e-8 * scale
    # the models' elements (the eliminated angles and scale: through J S'^-1 J^T), the
    # projection centres (kept) and the residuals' sigmas (through the clusters)
    assert set(A.models) == set(B.models) and A.models
    for k in B.models:
        sa, sb = A.models[k].sigmas, B.models[k].sigmas
        assert np.all(np.isfinite(sb)) and np.all(np.abs(sa - sb) <= 1e-7 * np.abs(sb))
    for k in B.photos:
        ca, cb = A.photos[k].centre_cov, B.photos[k].centre_cov
        assert np.abs(ca - cb).max() <= 1e-7 * np.abs(cb).max()
    va = np.concatenate([r.sigma_v for r in A.residuals])
    vb = np.concatenate([r.sigma_v for r in B.residuals])
    assert np.abs(va - vb).max() <= 1e-7 * np.abs(vb).max()


def test_cofactors_a_point_at_a_time_are_those_at_once(block, monkeypatch):
    """schur.COFACTOR_ENTRIES cuts the clusters into chunks; nullspace.cluster_g takes a
    chunk's rows of J_c."""
    a = _run(block, True).adjusted
    monkeypatch.setattr(schur, "COFACTOR_ENTRIES", 1)
    b = _run(block, True).adjusted
    assert a.point_cov and set(a.point_cov) == set(b.point_cov)
    for p in a.point_cov:
        assert np.abs(a.point_cov[p] - b.point_cov[p]).max() <= 1e-12 * np.abs(a.point_cov[p]).max()
    va = np.concatenate([r.sigma_v for r in a.residuals])
    vb = np.concatenate([r.sigma_v for r in b.residuals])
    assert np.all(np.isfinite(va)) and np.abs(va - vb).max() <= 1e-12 * np.abs(va).max()


def test_a_rank_deficient_constraint_is_left_to_the_general_solver(block, monkeypatch):
    """Every constraint's own columns taken as rank deficient (the limit above 1): the
    elimination raises LinAlgError and the Gauss-Helmert solve falls back to its sparse QR,
    with the same adjustment."""
    ref = _run(block, True).adjusted
    made = _schurs(monkeypatch)
    monkeypatch.setattr(nullspace, "RANK_TOL", 2.0)
    fell_back = []
    orig = GH.GaussHelmert.solve

    def spy(self, batches):
        out = orig(self, batches)
        fell_back.append(self._factored is None)
        return out
    monkeypatch.setattr(GH.GaussHelmert, "solve", spy)
    got = pipeline.run(block, method="developed", full_correlation=False).adjusted
    assert made and made[0].nullspace is not None and fell_back and all(fell_back)
    for p in ref.points:
        assert np.abs(np.subtract(got.points[p], ref.points[p])).max() <= 1e-6


def test_the_null_space_from_its_size_on(block, monkeypatch):
    """Below NULL_SPACE_FROM variables of S the LU path on the whole S, from it on the null
    space."""
    made = _schurs(monkeypatch)
    pipeline.run(block, method="developed", full_correlation=False)
    n = len(made[0].cam_full)  # S's variables
    used = []
    for limit in (n + 1, n, 0):
        monkeypatch.setattr(schur, "NULL_SPACE_FROM", limit)
        before = len(made)
        pipeline.run(block, method="developed", full_correlation=False)
        used.append({ps.nullspace is not None for ps in made[before:]})
    assert used == [{False}, {True}, {True}]
