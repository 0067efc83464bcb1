"""The solve by eliminating the points (runtime/solve/schur.py) against the sparse QR of the whole
bordered matrix, for every method that uses it, on a 2-strip block; the block
elimination by levels (linalg.BlockTridiagonal) against dense numpy; a system without
datum still found singular; the Cholesky path for definite matrices, its fallbacks and
its own singularity test."""

from __future__ import annotations

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.methods import developed
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve import gauss_helmert as GH
from phototri.runtime.solve import normal, schur
from phototri.runtime.solve.linalg import BlockTridiagonal, levels_of, levels_of_cliques
from phototri.runtime.solve.normal import NormalSchur
from phototri.runtime.solve.schur import PointSchur


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    d = tmp_path_factory.mktemp("schur") / "blk"
    simulate(d, preset="paper-1", strips=2, models=3, seed=3)
    return read_block(d)


@pytest.mark.parametrize("route", ["normal", "structured", "lu"])
@pytest.mark.parametrize("method", ["developed", "classical", "bundle"])
def test_schur_solve_equals_the_dense_solve(block, method, route, monkeypatch):
    """Every route against LU of the dense bordered matrix (small block), to round-off: the
    classical system has condition 2.5e8, where the QR itself differs from the dense LU by
    1e-8 of the largest component. "normal": the observation equations of the bundle and
    the classical method by their normal equations (runtime/solve/normal.py; the developed
    method's projection-centre constraints are not covered there and take the point
    elimination); the point elimination with the clusters whose Q is regular inverted
    through Q^-1 and N (schur._regular_inverse: taken for some clusters, and others, with
    fixed control, by LU) and with every cluster by LU."""
    structured = route == "structured"
    if route != "normal":
        monkeypatch.setattr(normal, "DENSE_CAMERA_VARIABLES", 0)
    # this block's clusters are of a few points each: all that qualify take the inverse
    # through Q^-1 and N, or none does
    monkeypatch.setattr(schur, "STRUCTURED_FROM", 1 if structured else 10**9)
    taken = []
    orig_inverse = schur._regular_inverse
    monkeypatch.setattr(schur, "_regular_inverse", lambda *a: taken.append(orig_inverse(*a)) or taken[-1])
    seen = []
    orig = GH.GaussHelmert.solve

    def both(self, batches):
        # the route under test is taken
        expected = NormalSchur if route == "normal" and method != "developed" else PointSchur
        assert type(self.schur) is expected
        du, K = orig(self, batches)
        self._set_kkt(batches)
        M = np.array(self.kkt.matrix.full())
        W = np.concatenate([b.W.ravel() for b in batches])
        rhs = np.concatenate([-W, np.zeros(self.n_unknown)])
        seen.append((np.concatenate([k.ravel() for k in K] + [du]), self.kkt.solve(rhs[:, None])[:, 0],
                     np.linalg.solve(M, rhs)))
        return du, K

    monkeypatch.setattr(GH.GaussHelmert, "solve", both)
    pipeline.run(block, method=method)
    assert len(seen) >= 2
    if structured:
        assert any(t is not None for t in taken) and any(t is None for t in taken)
    elif route == "lu" or method != "developed":
        assert not taken
    for fast, qr, dense in seen:
        scale = np.abs(dense).max()
        assert np.abs(fast - dense).max() <= 1e-7 * scale
        assert np.abs(qr - dense).max() <= 1e-7 * scale


def _developed_batches(block, with_control=True):
    k = Kernels()
    models, start, _ = pipeline.prepare(block, k)
    lay = developed.layout(models, block.control(), block.options.angles)
    u = developed.unknowns_from_start(start, lay, models, block.options.angles, k)
    conditions = developed.ModelConditions(models, lay, block.camera.f_mm, block.options.angles, k)
    bs = conditions.linearise(u) + lay.control.linearise(u)
    return (bs if with_control else bs[:-1]), lay


def test_a_system_without_datum_is_singular(block):
    bs, lay = _developed_batches(block, with_control=False)
    gh = GH.GaussHelmert(bs, lay.n_unknown, points=list(lay.point_col.values()))
    assert gh.schur is not None
    with pytest.raises(np.linalg.LinAlgError):  # the elimination itself sees it ...
        gh.schur.factor(bs)
    with pytest.raises(np.linalg.LinAlgError):  # ... and so does the solve as a whole
        gh.solve(bs)
    full, lay = _developed_batches(block)
    gh = GH.GaussHelmert(full, lay.n_unknown, points=list(lay.point_col.values()))
    gh.schur.factor(full)  # with its control: regular


def test_without_points_the_qr_solves_and_agrees_with_the_elimination(block):
    bs, lay = _developed_batches(block)
    gh = GH.GaussHelmert(bs, lay.n_unknown)  # no points given
    assert gh.schur is None
    du, _ = gh.solve(bs)
    ref = GH.GaussHelmert(bs, lay.n_unknown, points=list(lay.point_col.values()))
    du2, _ = ref.solve(bs)
    assert ref.schur is not None
    assert np.abs(du - du2).max() <= 1e-8 * np.abs(du).max()


def test_block_tridiagonal_against_dense():
    rng = np.random.default_rng(4)
    n = 60
    band = np.abs(np.arange(n)[:, None] - np.arange(n)[None, :]) <= 4
    A = rng.normal(size=(n, n)) * band
    A = A + A.T
    A[np.arange(0, n, 7), np.arange(0, n, 7)] = 0.0  # zero diagonal entries: indefinite
    r, c = np.nonzero(band)
    sn = np.arange(n) // 3
    level = levels_of(r, c, sn, sn.max() + 1)
    assert level is not None and level.max() > 3
    bt = BlockTridiagonal(level, sn, r, c)
    bt.factor(A[r, c])
    b = rng.normal(size=n)
    assert np.abs(bt.solve(b) - np.linalg.solve(A, b)).max() <= 1e-9 * np.abs(np.linalg.solve(A, b)).max()
    G = bt.selected_inverse()
    Ainv = np.linalg.inv(A)
    near = np.abs(level[:, None] - level[None, :]) <= 1
    ia, ib = np.nonzero(near)
    got = G(ia[:, None], ib[:, None])[:, 0, 0]
    assert np.abs(got - Ainv[ia, ib]).max() <= 1e-9 * np.abs(Ainv).max()
    far = np.flatnonzero(level == 0)[:1], np.flatnonzero(level == 2)[:1]  # not neighbours: not held
    assert G(far[0][None, :], far[1][None, :]) is None


def test_point_schur_solve_is_the_inverse_applied(block):
    bs, lay = _developed_batches(block)
    gh = GH.GaussHelmert(bs, lay.n_unknown, points=list(lay.point_col.values()))
    ps = gh.schur
    assert isinstance(ps, PointSchur)
    ps.factor(bs)
    gh._set_kkt(bs)
    rng = np.random.default_rng(1)
    rhs = rng.normal(size=gh.n_cond + gh.n_unknown)
    ref = gh.kkt.solve(rhs[:, None])[:, 0]
    assert np.abs(ps.solve(rhs) - ref).max() <= 1e-8 * np.abs(ref).max()



def test_point_schur_positions_serve_other_values_and_any_column_order(block):
    """PointSchur works out once where every B and Q entry lands in the clusters' D and E;
    factored at other values of the same structure it must solve their system, and a
    structure whose groups list their columns in another order (a point's out of order,
    among the camera's) the same system again."""
    bs, lay = _developed_batches(block)
    points = list(lay.point_col.values())
    gh = GH.GaussHelmert(bs, lay.n_unknown, points=points)
    rng = np.random.default_rng(2)
    rhs = rng.normal(size=gh.n_cond + gh.n_unknown)
    gh.schur.factor(bs)
    gh.schur.solve(rhs)
    other = [GH.Batch(b.cols, b.B * rng.uniform(0.5, 1.5, b.B.shape), b.W, b.A,
                      None if b.S is None else b.S * rng.uniform(0.5, 1.5, (b.n, 1, 1))) for b in bs]
    gh.schur.factor(other)
    again = gh.schur.solve(rhs)
    fresh = GH.GaussHelmert(other, lay.n_unknown, points=points)
    fresh._set_kkt(other)
    ref = fresh.kkt.solve(rhs[:, None])[:, 0]
    scale = np.abs(ref).max()
    assert np.abs(again - ref).max() <= 1e-8 * scale
    perm = [rng.permutation(b.cols.shape[1]) for b in other]
    shuffled = [GH.Batch(b.cols[:, p], b.B[:, :, p], b.W, b.A, b.S) for b, p in zip(other, perm)]
    ps = PointSchur(shuffled, lay.n_unknown, gh.offsets, gh.n_cond, points)
    ps.factor(shuffled)
    assert np.abs(ps.solve(rhs) - ref).max() <= 1e-8 * scale


def test_batch_q_is_kept_and_the_solve_the_same_whoever_asked_first(block):
    """Batch.Q() keeps A S A^T once formed: the same product as the formula, and a solve of
    batches whose Q omega() already formed equals one of fresh batches."""
    bs, lay = _developed_batches(block)
    points = list(lay.point_col.values())
    for b in bs:
        if b.A is not None:
            q = b.Q()
            assert q is b.Q()
            ref = np.einsum("nij,njk,nlk->nil", b.A, b.S, b.A)
            assert np.abs(q - ref).max() <= 1e-14 * np.abs(ref).max()
    gh = GH.GaussHelmert(bs, lay.n_unknown, points=points)
    GH.GaussHelmert.omega(bs, [np.ones((b.n, b.k)) for b in bs])
    du, _ = gh.solve(bs)
    fresh = [GH.Batch(b.cols, b.B, b.W, b.A, b.S) for b in bs]
    du2, _ = GH.GaussHelmert(fresh, lay.n_unknown, points=points).solve(fresh)
    assert np.array_equal(du, du2)


@pytest.mark.parametrize("method", ["bundle", "classical", "developed"])
def test_a_q_given_with_the_batch_is_that_of_its_a_and_s_every_iteration(block, method, monkeypatch):
    """The bundle's image rows and the control batches come with their Q formed once for
    all iterations (Batch.q): in every iteration it is q_of of the batch's own A and S."""
    seen = []
    orig = GH.GaussHelmert.solve

    def spy(self, batches):
        seen.append([(b.q is not None, b) for b in batches if b.A is not None])
        return orig(self, batches)

    monkeypatch.setattr(GH.GaussHelmert, "solve", spy)
    pipeline.run(block, method=method)
    assert len(seen) >= 2
    given = [b for it in seen for had, b in it if had]
    assert given and (method != "bundle" or len(given) == 2 * len(seen))
    for b in given:
        assert np.array_equal(b.Q(), GH.q_of(b.A, b.S))


def test_levels_from_cliques_are_those_of_their_pairs():
    """The point elimination's levels from each point's members (levels_of_cliques) against
    levels_of on every pair of them, written out; with a few entries outside the cliques
    and supernodes of several variables."""
    rng = np.random.default_rng(7)
    n = 300
    sn = np.arange(n) // 2
    # a long chain of overlapping cliques of 3-5 variables, some far apart only linked by pairs
    cliques = [np.sort(rng.choice(np.arange(max(0, i - 8), min(n, i + 8)), size=(20, w)), axis=1)
               for i, w in ((30, 3), (120, 4), (200, 5))]
    cliques.append(np.stack([np.arange(0, n - 4, 2) + k for k in range(4)], axis=1))
    r = rng.integers(0, n - 3, 40)
    c = r + rng.integers(0, 3, 40)
    pr = np.concatenate([np.repeat(q, q.shape[1], axis=1).ravel() for q in cliques] + [r, c])
    pc = np.concatenate([np.tile(q, (1, q.shape[1])).ravel() for q in cliques] + [c, r])
    ref = levels_of(pr, pc, sn, sn.max() + 1)
    got = levels_of_cliques(cliques, np.concatenate([r, c]), np.concatenate([c, r]), sn, sn.max() + 1)
    assert ref is not None and ref.max() > 10
    assert np.array_equal(got, ref)


def test_levels_from_the_far_front_are_the_columns_of_a_long_grid():
    """A 5 x 40 grid, every node coupled to its 8 neighbours: grown from a corner the levels
    widen to 9 nodes before they become the grid's columns; from the far front (the whole
    last column, from_front) every level is a column of 5."""
    rows, cols = 5, 40
    node = np.arange(rows * cols).reshape(rows, cols)
    a, b = [], []
    for dr, dc in ((0, 1), (1, 0), (1, 1), (1, -1)):
        r0, r1 = max(0, -dr), rows - max(0, dr)
        c0, c1 = max(0, -dc), cols - max(0, dc)
        a.append(node[r0:r1, c0:c1].ravel())
        b.append(node[r0 + dr:r1 + dr, c0 + dc:c1 + dc].ravel())
    a, b = np.concatenate(a), np.concatenate(b)
    r, c = np.concatenate([a, b]), np.concatenate([b, a])
    sn = np.arange(rows * cols)
    corner = np.bincount(levels_of_cliques([], r, c, sn, len(sn)))
    front = levels_of_cliques([], r, c, sn, len(sn), from_front=True)
    assert corner.max() == 9
    assert np.array_equal(np.bincount(front), np.full(cols, rows))
    assert all(len(set(front[node[:, j]])) == 1 for j in range(cols))


def _banded_definite(n=60, seed=5):
    """A positive definite banded matrix (the sum of the outer products of random band
    segments plus a little of the identity), its band's entries (r, c) and levels."""
    rng = np.random.default_rng(seed)
    band = np.abs(np.arange(n)[:, None] - np.arange(n)[None, :]) <= 4
    C = rng.normal(size=(n, n)) * (np.triu(band) & ~np.triu(band, 3))  # rows of 3 neighbours
    A = C @ C.T + 0.1 * np.eye(n)
    r, c = np.nonzero(band)
    sn = np.arange(n) // 3
    level = levels_of(r, c, sn, sn.max() + 1)
    assert level is not None and level.max() > 3 and np.all(A[~band] == 0)
    return A, r, c, sn, level


def _check_against_dense(bt, A, level, rng):
    b = rng.normal(size=(len(A), 2))
    ref = np.linalg.solve(A, b)
    for rhs, x in ((b, ref), (b[:, 0].copy(), ref[:, 0])):  # a matrix and a vector
        assert np.abs(bt.solve(rhs) - x).max() <= 1e-9 * np.abs(x).max()
    G = bt.selected_inverse()
    Ainv = np.linalg.inv(A)
    ia, ib = np.nonzero(np.abs(level[:, None] - level[None, :]) <= 1)
    assert np.abs(G(ia[:, None], ib[:, None])[:, 0, 0] - Ainv[ia, ib]).max() <= 1e-9 * np.abs(Ainv).max()
    assert np.abs(bt.solve(b) - ref).max() <= 1e-9 * np.abs(ref).max()  # and solve() after it


@pytest.mark.parametrize("sign", [1, -1])
@pytest.mark.parametrize("cholesky", [True, False])
def test_block_tridiagonal_definite_by_cholesky_or_not_told_by_lu(sign, cholesky):
    """A definite matrix (either sign) by block Cholesky; not told it is definite
    (definite=0), by the LU path, with the same results."""
    A, r, c, sn, level = _banded_definite()
    A = sign * A
    bt = BlockTridiagonal(level, sn, r, c, definite=sign if cholesky else 0)
    bt.factor(A[r, c])
    assert (bt.L is not None) == cholesky and (bt.Sinv is None) == cholesky
    _check_against_dense(bt, A, level, np.random.default_rng(2))


def test_a_level_found_not_definite_falls_back_to_lu(monkeypatch):
    """definite=+1 for a matrix whose last levels are indefinite: the Cholesky gets past
    the first level and then fails; the LU path factors the whole matrix instead."""
    A, r, c, sn, level = _banded_definite()
    last = level == level.max()
    A[last, last] -= 2 * np.abs(A).sum(axis=1).max()  # strongly negative there: no Cholesky
    assert np.linalg.eigvalsh(A).min() < 0 < np.linalg.eigvalsh(A).max()
    tried = []
    orig = BlockTridiagonal._factor_cholesky

    def spy(self, D):
        try:
            orig(self, D)
        finally:
            tried.append(len(self.L))  # levels factored before it gave up
    monkeypatch.setattr(BlockTridiagonal, "_factor_cholesky", spy)
    bt = BlockTridiagonal(level, sn, r, c, definite=1)
    bt.factor(A[r, c])
    assert tried and tried[0] >= 1 and bt.L is None and bt.Sinv is not None
    _check_against_dense(bt, A, level, np.random.default_rng(3))


def test_a_singular_definite_matrix_is_found_by_the_cholesky_path(monkeypatch):
    """A positive definite matrix of equilibrated condition ~1e16 (two variables k - 1, k
    whose rows of the factor K, A = K K^T, are e_{k-1} and e_{k-1} + 2^-26 e_k: the pivot
    2^-52 exactly, every entry and step exact in binary, so that Cholesky succeeds) raises
    LinAlgError from the Cholesky path's own condition test, without the LU path being
    asked; with the pivot 1 it is regular."""
    n = 60
    rng = np.random.default_rng(6)
    K = np.eye(n)
    for i in range(1, n):  # off-diagonal row sums <= 0.75: the rest well conditioned
        j = rng.choice(np.arange(max(0, i - 3), i), size=min(i, 3), replace=False)
        K[i, j] = 0.25 * rng.choice([-1, 0, 1], size=len(j))
    k = 31
    K[k - 1, :k - 1] = 0.0
    K[k, :k] = 0.0
    K[k, k - 1] = 1.0
    band = np.abs(np.arange(n)[:, None] - np.arange(n)[None, :]) <= 4
    r, c = np.nonzero(band)
    sn = np.arange(n) // 3
    level = levels_of(r, c, sn, sn.max() + 1)

    def no_lu(self, D):
        raise AssertionError("the LU path was asked")
    monkeypatch.setattr(BlockTridiagonal, "_factor_lu", no_lu)
    bt = BlockTridiagonal(level, sn, r, c, definite=1)
    for pivot, singular in ((2.0**-26, True), (1.0, False)):
        K[k, k] = pivot
        A = K @ K.T
        assert np.all(A[~band] == 0)
        if singular:
            with pytest.raises(np.linalg.LinAlgError):
                bt.factor(A[r, c])
        else:
            bt.factor(A[r, c])
            _check_against_dense(bt, A, level, rng)


def _cluster(rng, ks, ns=50):
    """Clusters D = [[Q, B], [B^T, 0]] with definite k x k blocks of Q, and their parts."""
    nK = sum(ks)
    D = np.zeros((ns, nK + 3, nK + 3))
    parts, o = [], 0
    for k in ks:
        G = rng.normal(size=(ns, k, k))
        D[:, o:o + k, o:o + k] = G @ np.swapaxes(G, 1, 2) + 0.1 * np.eye(k)
        parts.append((0, None, o, k))
        o += k
    B = rng.normal(size=(ns, nK, 3))
    D[:, :nK, nK:], D[:, nK:, :nK] = B, np.swapaxes(B, 1, 2)
    return D, nK, parts


@pytest.mark.parametrize("ks", [[2, 2], [3, 3, 3], [2, 2, 2, 1, 1, 1], [1, 1, 1, 2]])
def test_regular_clusters_inverted_through_q_and_n_as_by_lu(ks):
    rng = np.random.default_rng(len(ks))
    D, nK, parts = _cluster(rng, ks)
    ref = np.linalg.inv(D)
    got = schur._regular_inverse(D, nK, parts)
    assert got is not None
    assert np.abs(got - ref).max() <= 1e-10 * np.abs(ref).max()
    assert np.abs(np.einsum("nij,njk->nik", D, got) - np.eye(nK + 3)).max() < 1e-9


def test_a_cluster_with_fixed_control_or_an_undetermined_point_is_left_to_lu():
    rng = np.random.default_rng(7)
    D, nK, parts = _cluster(rng, [2, 2, 1])
    fixed = D.copy()
    fixed[3, 4, 4] = 0.0  # one point's control coordinate held fixed: variance 0
    assert schur._regular_inverse(fixed, nK, parts) is None
    flat = D.copy()
    flat[5, :nK, nK + 2] = flat[5, :nK, nK] + flat[5, :nK, nK + 1]  # B of rank 2: N singular
    flat[5, nK + 2, :nK] = flat[5, :nK, nK + 2]
    assert schur._regular_inverse(flat, nK, parts) is None
    assert schur._regular_inverse(D, nK, parts) is not None
