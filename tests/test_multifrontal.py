"""The nested-dissection multifrontal factorisation of S (runtime/solve/multifrontal.py) against
dense numpy on random sparse systems with the block structure of S (cliques of groups of
variables on a grid of photos), both definite signs and indefinite; its ordering a
permutation of whole supernodes; singular and not-definite input; and the point
elimination's adjustments through it against the level elimination (linalg.BlockTridiagonal,
which narrow blocks take), to 1e-9."""

from __future__ import annotations

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve import gauss_helmert as GH
from phototri.runtime.solve import linalg, multifrontal, normal, schur
from phototri.runtime.solve.multifrontal import Multifrontal
from threadpoolctl import threadpool_info, threadpool_limits


def _grid_system(rows=6, cols=9, per=3, seed=0, sign=1, indefinite=False):
    """A matrix with S's structure: photos on a rows x cols grid, `per` variables each; a
    "point" couples the photos of a 2 x 3 window (a clique of their variables), plus a few
    entries between neighbouring photos given as pairs. Definite: the sum of the cliques'
    outer products (sign * that); indefinite: plus a symmetric random term with zeros on
    some diagonal entries. Returns (A, cliques, rows, cols of the pairs, supernode)."""
    rng = np.random.default_rng(seed)
    photo = np.arange(rows * cols).reshape(rows, cols)
    n = rows * cols * per
    cliques = []
    for r in range(rows - 1):
        for c in range(cols - 2):
            ph = photo[r:r + 2, c:c + 3].ravel()
            cliques.append((ph[:, None] * per + np.arange(per)).ravel())
    cl = np.array(cliques)
    A = np.zeros((n, n))
    for q in cl:
        v = rng.normal(size=(len(q), 2))
        A[np.ix_(q, q)] += v @ v.T
    pr, pc = [], []
    for r in range(rows):
        for c in range(cols - 1):
            a, b = photo[r, c] * per, photo[r, c + 1] * per
            pr += [a, b]
            pc += [b, a]
    pr, pc = np.array(pr), np.array(pc)
    w = rng.normal(size=len(pr) // 2)
    A[pr[0::2], pc[0::2]] += 0.1 * w
    A[pc[0::2], pr[0::2]] += 0.1 * w
    A += 0.5 * np.eye(n)
    if indefinite:
        pattern = A != 0
        B = rng.normal(size=(n, n)) * pattern
        A = A + 3 * (B + B.T)
        zero = np.arange(0, n, 7)
        A[zero, zero] = 0.0
    sn = np.arange(n) // per  # a photo's variables: one supernode
    return sign * A, [cl], pr, pc, sn


def _factored(A, cliques, pr, pc, sn, definite, leaf=8):
    mf = Multifrontal(cliques, pr, pc, sn, int(sn.max()) + 1, definite=definite, leaf=leaf)
    place = np.concatenate([mf.places(q[:, :, None], q[:, None, :]).ravel() for q in cliques]
                           + [mf.places(pr, pc)])
    # the entries as the point elimination gives them: every clique's pairs, then the pairs;
    # repeats add up, so the values are the matrix split over its entries
    ent_r = np.concatenate([np.broadcast_to(q[:, :, None], (len(q), q.shape[1], q.shape[1])).ravel()
                            for q in cliques] + [pr])
    ent_c = np.concatenate([np.broadcast_to(q[:, None, :], (len(q), q.shape[1], q.shape[1])).ravel()
                            for q in cliques] + [pc])
    count = np.zeros_like(A)
    np.add.at(count, (ent_r, ent_c), 1.0)
    assert np.all(count[A != 0] > 0)  # the entries cover the matrix
    vals = A[ent_r, ent_c] / count[ent_r, ent_c]
    mf.factor_placed(place, vals)
    return mf, place, vals


def _check(mf, A, cliques, rng):
    b = rng.normal(size=(len(A), 3))
    ref = np.linalg.solve(A, b)
    for rhs, x in ((b, ref), (b[:, 0].copy(), ref[:, 0])):
        assert np.abs(mf.solve(rhs) - x).max() <= 1e-10 * np.abs(x).max()
    g = mf.selected_inverse()
    Ainv = np.linalg.inv(A)
    for q in cliques:
        got = g(q, q)
        assert got is not None
        assert np.abs(got - Ainv[q[:, :, None], q[:, None, :]]).max() <= 1e-10 * np.abs(Ainv).max()
    single = np.arange(len(A))[:, None]
    assert np.abs(g(single, single)[:, 0, 0] - np.diag(Ainv)).max() <= 1e-10 * np.abs(Ainv).max()


@pytest.mark.parametrize("sign", [1, -1])
@pytest.mark.parametrize("seed", [0, 1])
def test_definite_systems_by_cholesky_fronts_against_dense(sign, seed):
    A, cl, pr, pc, sn = _grid_system(seed=seed, sign=sign)
    mf, _, _ = _factored(A, cl, pr, pc, sn, definite=sign)
    assert mf.n_front > 3 and mf.R is not None  # several fronts, and the Cholesky path taken
    _check(mf, A, cl, np.random.default_rng(seed))


def test_an_indefinite_system_by_lu_fronts_against_dense():
    A, cl, pr, pc, sn = _grid_system(seed=2, indefinite=True)
    assert np.linalg.eigvalsh(A).min() < 0 < np.linalg.eigvalsh(A).max()
    mf, _, _ = _factored(A, cl, pr, pc, sn, definite=0)
    assert mf.n_front > 3 and mf.R is None and mf.Sinv is not None
    _check(mf, A, cl, np.random.default_rng(2))


def test_a_front_found_not_definite_falls_back_to_lu():
    """definite=+1 for an indefinite matrix: the Cholesky path gives up, the LU path factors
    it, with the same results as dense numpy."""
    A, cl, pr, pc, sn = _grid_system(seed=3, indefinite=True)
    mf, _, _ = _factored(A, cl, pr, pc, sn, definite=1)
    assert mf.R is None and mf.Sinv is not None
    _check(mf, A, cl, np.random.default_rng(3))


def test_the_ordering_is_a_permutation_of_whole_supernodes():
    A, cl, pr, pc, sn = _grid_system(rows=8, cols=12, seed=4)
    mf = Multifrontal(cl, pr, pc, sn, int(sn.max()) + 1, definite=1, leaf=10)
    n = len(A)
    assert np.array_equal(np.sort(mf.order), np.arange(n))
    assert np.array_equal(np.concatenate(mf.vars), mf.order)
    front_of = np.empty(n, dtype=np.int64)
    for t, v in enumerate(mf.vars):
        front_of[v] = t
    assert all(len(set(front_of[sn == s])) == 1 for s in range(sn.max() + 1))
    # a front's boundary lies in fronts above it, and every entry's column in its row's front
    for t, bv in enumerate(mf.bvars):
        assert np.all(front_of[bv] > t)
    r, c = np.nonzero(A)
    lower = front_of[r] <= front_of[c]
    assert np.all(mf.places(r, c)[lower] < mf.total)


@pytest.mark.parametrize("definite", [1, 0])
def test_a_singular_system_raises(definite):
    """A zero mode (a photo's variables free of everything: the datum defect in small)
    raises LinAlgError on the Cholesky and on the LU path."""
    A, cl, pr, pc, sn = _grid_system(seed=5)
    # remove one variable's coupling and diagonal: a zero row and column
    k = 40
    v = np.zeros(len(A))
    v[k] = 1.0
    A = A - np.outer(A[:, k], v) - np.outer(v, A[k, :]) + A[k, k] * np.outer(v, v)
    assert np.all(A[k] == 0)
    with pytest.raises(np.linalg.LinAlgError):
        _factored(A, cl, pr, pc, sn, definite=definite)


def test_a_nearly_singular_definite_system_raises():
    """T^T A T, T the identity but for variable 31 := variable 30 + h variable 31 (one
    photo's variables: the pattern stays): positive definite, condition ~ h^-2 cond(A).
    With h = 2^-30 far past the singularity limit, whatever the rounding: found singular
    (by the fronts' condition test, or by the LU path's after the Cholesky gives up); with
    h = 2^-4 regular."""
    A, cl, pr, pc, sn = _grid_system(seed=6)
    for h, singular in ((2.0**-30, True), (2.0**-4, False)):
        T = np.eye(len(A))
        T[30, 31], T[31, 31] = 1.0, h
        A2 = T.T @ A @ T
        if singular:
            with pytest.raises(np.linalg.LinAlgError):
                _factored(A2, cl, pr, pc, sn, definite=1)
        else:
            mf, _, _ = _factored(A2, cl, pr, pc, sn, definite=1)
            assert mf.R is not None


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    d = tmp_path_factory.mktemp("mf") / "blk"
    simulate(d, preset="paper-1", strips=4, models=6, seed=3)
    return read_block(d)


@pytest.mark.parametrize("method", ["bundle", "developed", "classical"])
def test_adjustments_agree_with_the_level_elimination(block, method, monkeypatch):
    """The adjusted unknowns and their cofactors through the fronts (forced, and cut small,
    so that the 4-strip block has several fronts) against the level elimination (forced:
    the developed method's S' is at most a leaf, one front), to 1e-9 relative. The point
    elimination forced for the bundle and the classical method too (on a block this size
    they take their normal equations, runtime/solve/normal.py)."""
    monkeypatch.setattr(normal, "DENSE_CAMERA_VARIABLES", 0)
    chosen = []
    orig_ps = schur.PointSchur.__init__

    def record(self, *a, **k):
        orig_ps(self, *a, **k)
        chosen.append(type(self.fronts).__name__)
    monkeypatch.setattr(schur.PointSchur, "__init__", record)
    monkeypatch.setattr(schur, "LEAF", -1)
    monkeypatch.setattr(schur, "WIDE_LEVEL", np.inf)
    old = pipeline.run(block, method=method, full_correlation=False)
    assert chosen and set(chosen) == {"BlockTridiagonal"}
    monkeypatch.setattr(schur, "LEAF", 0)
    monkeypatch.setattr(schur, "WIDE_LEVEL", 0.0)
    monkeypatch.setattr(multifrontal, "LEAF", 30)
    taken = []
    orig = GH.GaussHelmert.solve

    def spy(self, batches):
        taken.append(self.schur is not None and self._factored is None)
        out = orig(self, batches)
        taken[-1] = self._factored is batches  # the point elimination solved it
        return out
    monkeypatch.setattr(GH.GaussHelmert, "solve", spy)
    new = pipeline.run(block, method=method, full_correlation=False)
    fronts = []
    orig_init = Multifrontal.__init__

    def count(self, *a, **k):
        orig_init(self, *a, **k)
        fronts.append(self.n_front)
    monkeypatch.setattr(Multifrontal, "__init__", count)
    pipeline.run(block, method=method, full_correlation=False)
    assert taken and all(taken) and fronts and max(fronts) > 2
    a, b = new.adjusted, old.adjusted
    assert len(a.history) == len(b.history)
    for key in b.point_cov:
        assert np.abs(np.asarray(new.points[key]) - old.points[key]).max() <= 1e-9 * np.abs(old.points[key]).max()
    ca = np.array([a.point_cov[k] for k in sorted(b.point_cov)])
    cb = np.array([b.point_cov[k] for k in sorted(b.point_cov)])
    assert np.abs(ca - cb).max() <= 1e-9 * np.abs(cb).max()
    assert abs(a.sigma0 - b.sigma0) <= 1e-9 * b.sigma0


def _blas_threads() -> list[int]:
    return [d["num_threads"] for d in threadpool_info() if d["user_api"] == "blas"]


def test_blas_runs_single_threaded_in_the_eliminations_and_the_count_is_restored(monkeypatch, tmp_path):
    """single_threaded_blas limits every loaded BLAS (numpy's and scipy's OpenBLAS) to one
    thread through threadpoolctl and restores the previous counts on exit, also when the
    body raises; the eliminations' dense kernels run inside it."""
    with threadpool_limits(limits=2, user_api="blas"):  # a known count to come back to
        before = _blas_threads()
        assert before and all(n == 2 for n in before)
        with linalg.single_threaded_blas():
            assert _blas_threads() == [1] * len(before)
        assert _blas_threads() == before
        with pytest.raises(RuntimeError):
            with linalg.single_threaded_blas():
                raise RuntimeError
        assert _blas_threads() == before
        seen = []
        orig = linalg.cholesky_lower

        def spy(A):
            seen.append(_blas_threads())
            return orig(A)
        monkeypatch.setattr(linalg, "cholesky_lower", spy)
        d = tmp_path / "b"
        simulate(d, preset="paper-1", strips=2, models=3, seed=3)
        pipeline.run(read_block(d), method="bundle", full_correlation=False)
        assert seen and all(threads == [1] * len(before) for threads in seen)
        assert _blas_threads() == before
