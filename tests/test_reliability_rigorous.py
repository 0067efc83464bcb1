"""The rigorous method's corrections of the image coordinates, their redundancy numbers, MDB and
external reliability (runtime/methods/rigorous.py image_corrections; docs/reliability.md).

The correction is the Gauss-Helmert one plus the relative orientation's own (the y-parallax
left at the adjusted measurements); its redundancy numbers and cofactors are checked against
the estimator itself: every measurement perturbed in turn and the block re-adjusted gives the
columns of R = -d corrections / d measurements, from which r = diag(R) and Q = R S R^T."""

from __future__ import annotations

import copy
import csv
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.generated.python import ANGLE_NAMES
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.methods import rigorous
from phototri.runtime.methods.interface import Problem
from phototri.runtime.models.camera import idealise
from phototri.runtime.quality import covariances
from phototri.runtime.quality import external as ext
from phototri.runtime.quality.reliability import DELTA0, mdb
from phototri.runtime.sim.simulate import simulate

from dense import dense_engine, dense_inverse


@pytest.fixture(scope="module")
def tiny(tmp_path_factory):
    d = tmp_path_factory.mktemp("rig") / "block"
    simulate(d, preset="paper-1", seed=3, models=2, distortion_mm=0.0, smear_mm=0.0)
    return d


def _corrections(adj) -> np.ndarray:
    """The corrections in the measurements' order (model by model, per point x, y, x', y')."""
    return np.concatenate([r.v for r in adj.residuals])


@pytest.mark.parametrize("link", [False, True])
def test_with_the_efficient_triangulation_the_redundancy_numbers_sum_to_the_redundancy(tiny, link):
    """There the model point does not see the y-parallax direction S a^T, so R is a projection:
    trace R = the Gauss-Helmert redundancy + sum (n - 5) of the relative orientations, and
    e^T S^-1 e is the adjustment's omega (v and v_ro orthogonal); to the second order of the
    y-parallaxes left."""
    res = pipeline.run(read_block(tiny), "rigorous", efficient_triangulation=True, link_rotations=link)
    adj = res.adjusted
    r = np.concatenate([x.r for x in adj.residuals])
    assert r.sum() == pytest.approx(adj.redundancy, rel=1e-4)
    e = _corrections(adj)
    assert float(e @ e) / res.block.camera.sigma_mm ** 2 == pytest.approx(adj.omega, rel=1e-5)
    # the Gauss-Helmert part alone misses the relative orientations' n - 5 each
    assert adj.redundancy - sum(len(m.points) - 5 for m in res.models) < 0.8 * adj.redundancy


_FD: dict = {}


def perturbed(tiny, efficient: bool):
    """The rigorous estimator differentiated by perturbing every image measurement in turn (h =
    1e-4 mm, 1/50 of its sigma; iterated to 1e-9 m): the result at the measurements, the
    derivatives of the corrections (-R, N x N) and of every photo's centre and angles (6 x N), the
    measurements' covariance S, and a Result-like view for runtime/quality. Computed once a setting."""
    if efficient in _FD:
        return _FD[efficient]
    kernels = Kernels()
    block = idealise(read_block(tiny), kernels)
    block = replace(block, options=replace(block.options, tolerance_m=1e-9, max_iterations=50))
    models, start, _ = pipeline.prepare(block, kernels)

    def adjust(ms):
        return rigorous.solve(Problem(block=block, models=ms, start=start, kernels=kernels,
                                      efficient_triangulation=efficient))

    def photos(adj):
        return {ph: np.concatenate([o.centre, o.angles]) for ph, o in adj.photos.items()}

    adj = adjust(models)
    e0, p0 = _corrections(adj), photos(adj)
    N = len(e0)
    h = 1e-4
    R = np.empty((N, N))
    dP = {ph: np.empty((6, N)) for ph in p0}
    j = 0
    for mi, m in enumerate(models):
        for k in range(m.obs.size):
            ms = copy.deepcopy(models)
            ms[mi].obs.reshape(-1)[k] += h
            moved = adjust(ms)
            R[:, j] = -(_corrections(moved) - e0) / h
            for ph, x in photos(moved).items():
                dP[ph][:, j] = (x - p0[ph]) / h
            j += 1
    S = np.zeros((N, N))
    o = 0
    for m in models:
        for c in m.cov:
            S[o:o + 4, o:o + 4] = c
            o += 4
    res = SimpleNamespace(method="rigorous", adjusted=adj, models=models, block=block)
    _FD[efficient] = (res, R, dP, S)
    return _FD[efficient]


@pytest.mark.parametrize("efficient", [False, True])
def test_redundancy_numbers_and_cofactors_are_those_of_the_estimator(tiny, efficient):
    res, R, _, S = perturbed(tiny, efficient)
    adj = res.adjusted
    r = np.concatenate([x.r for x in adj.residuals])
    sv = np.concatenate([x.sigma_v for x in adj.residuals])
    np.testing.assert_allclose(r, np.clip(np.diag(R), 0, 1), atol=2e-3)
    np.testing.assert_allclose(sv, np.sqrt(np.diag(R @ S @ R.T)), rtol=5e-3, atol=1e-5)
    # the Gauss-Helmert corrections alone would have other numbers: the y-parallax share is missing
    s = adj.solved
    Minv = dense_inverse(s.gh, s.batches)
    r_gh = []
    for i in range(len(res.models)):
        b, rows = s.batches[i], s.gh.offsets[i] + np.arange(s.batches[i].k)
        r_gh.append(np.diag(b.S[0] @ b.A[0].T @ Minv[np.ix_(rows, rows)] @ b.A[0]))
    assert np.abs(np.concatenate(r_gh) - np.diag(R)).max() > 0.2


@pytest.mark.parametrize("efficient", [False, True])
def test_the_photos_6x6_is_the_propagation_through_the_estimator(tiny, efficient):
    """covariances.json's photos: the centre and its first model's angles are unknowns, a right
    photo's angles those of M0 M_R(rho) with rho re-solved from the adjusted measurements; their
    6x6 is J S J^T of the estimator's own derivatives (the control is fixed), times sigma0^2: to
    0.5 % here (the relative orientations' weights, computed from the measurements once, are
    held fixed in the method's derivative, and the differences are first order)."""
    res, _, dP, S = perturbed(tiny, efficient)
    blocks, source = covariances.photo_blocks(res)
    assert sorted(blocks) == sorted(dP) and "rigorous" in source
    s2 = res.adjusted.sigma0 ** 2
    rights = 0
    for ph, q in blocks.items():
        want = s2 * dP[ph] @ S @ dP[ph].T
        scale = np.sqrt(np.outer(np.diag(want), np.diag(want)))
        assert np.abs(q - want).max() / scale.max() < 1e-2
        np.testing.assert_allclose(np.sqrt(np.diag(q)), np.sqrt(np.diag(want)), rtol=1e-2)
        rights += all(m.left != ph for m in res.models)
    assert rights >= 1
    # the relative orientation's part matters: the last photo's angles with M_R held fixed (the
    # model's angles' cofactors alone) would have other sigmas
    adj, m = res.adjusted, res.models[-1]
    at = {lab: i for i, lab in enumerate(adj.labels)}
    cols = np.array([at[f"model {m.id} {c}"] for c in ANGLE_NAMES[res.block.options.angles]])
    Minv = dense_inverse(adj.solved.gh, adj.solved.batches)
    nc = adj.solved.gh.n_cond
    J, _ = covariances.product_angles_jacobians(res.block.options.angles, adj.models[m.id].values[3:6],
                                                adj.details.rho[m.id][2:])
    held = -s2 * J @ Minv[np.ix_(nc + cols, nc + cols)] @ J.T
    ratio = np.sqrt(np.diag(held) / np.diag(blocks[m.right])[3:])
    assert np.abs(ratio - 1).max() > 0.05


def test_mdb_and_external_reliability_match_the_dense_inverse(tiny):
    kernels = Kernels()
    res = pipeline.run(read_block(tiny), "rigorous", kernels=kernels)
    got = ext.external(res, kernels)
    assert got.available, got.note
    eng, Minv, names, pcols, rows_of = dense_engine(res, kernels)
    nc = eng.gh.n_cond
    checked = 0
    for i, r in enumerate(res.adjusted.residuals):
        b, rows = eng.batches[eng.batch[i]], rows_of(i)
        want = mdb(r)
        for c in range(2):
            if not np.isfinite(want[c]):
                assert not np.isfinite(got.point_m[i, c])
                continue
            assert got.mdb_mm[i, c] == pytest.approx(DELTA0 * r.sigma_v[c] / r.r[c], rel=1e-12)
            du = -Minv[nc:, rows] @ b.A[0][:, eng.component[i, c]] * want[c]
            shift = np.linalg.norm(du[pcols], axis=1)
            assert got.point_m[i, c] == pytest.approx(shift.max(), rel=1e-6)
            assert got.point_id[i][c] == names[int(shift.argmax())]
            assert got.centre_m[i, c] == pytest.approx(np.linalg.norm(du[eng.centre_cols[r.photo] + np.arange(3)]),
                                                       rel=1e-6)
            checked += 1
    assert checked > 40


@pytest.mark.parametrize("c", [0, 1])
def test_an_error_of_the_mdb_moves_the_block_as_predicted(tiny, tmp_path, c):
    """A twentieth of the MDB added to the weakest x (and y) coordinate and the block re-adjusted,
    relative orientations and all: the rigorous engine carries the error's path through them,
    so the shifts are the predicted ones to first order (a twentieth: at the whole MDB the centre,
    which moves a tenth of the point, is 15 % off by the second order; 1 % in the limit)."""
    kernels = Kernels()
    tight = tmp_path / "a"
    _copy(tiny, tight, lambda rows: None)
    res = pipeline.run(read_block(tight), "rigorous", kernels=kernels)
    got = ext.external(res, kernels)
    i = int(np.nanargmax(np.where(np.isfinite(got.point_m[:, c]), got.point_m[:, c], -1)))
    r = res.adjusted.residuals[i]
    share = 0.05

    def err(rows):
        hit = 0
        for row in rows:
            if (row["photo_id"], row["point_id"], row["model_id"]) == (r.photo, r.point, r.model):
                row["xy"[c] + "_mm"] = repr(float(row["xy"[c] + "_mm"]) + share * float(got.mdb_mm[i, c]))
                hit += 1
        assert hit == 1

    _copy(tiny, tmp_path / "b", err)
    moved = pipeline.run(read_block(tmp_path / "b"), "rigorous", kernels=kernels)
    shift = max(np.linalg.norm(moved.points[p] - res.points[p]) for p in res.points)
    assert shift / share == pytest.approx(got.point_m[i, c], rel=0.03)
    dc = np.linalg.norm(moved.photos[r.photo].centre - res.photos[r.photo].centre)
    assert dc / share == pytest.approx(got.centre_m[i, c], rel=0.03)


def _copy(src, dst, edit):
    """The block with its rows edited, iterated to 1e-8 m (the shifts compared are a few cm)."""
    dst.mkdir()
    for f in src.iterdir():
        (dst / f.name).write_bytes(f.read_bytes())
    toml = (dst / "block.toml").read_text()
    (dst / "block.toml").write_text(toml.replace("[options]\n", "[options]\ntolerance_m = 1e-8\nmax_iterations = 50\n"))
    rows = list(csv.DictReader(open(src / "image_points.csv")))
    edit(rows)
    with open(dst / "image_points.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


@pytest.fixture(scope="module")
def tiny_k1(tmp_path_factory):
    d = tmp_path_factory.mktemp("rig-k1") / "block"
    simulate(d, preset="paper-1", seed=3, models=2, estimate=["k1"], distortion_mm=0.01, smear_mm=0.0)
    return d


def test_the_self_calibrating_rigorous_method_has_them_too(tiny_k1):
    """With k1 estimated the measurements are the camera's own and the relative orientation takes
    their ideal coordinates at the estimated calibration, which the errors move as well: the sum
    of r is still the redundancy (efficient triangulation), r is the estimator's own (a measurement
    of each kind perturbed in turn, the block re-adjusted), and the external reliability is the
    dense inverse's with the MDB in the measurement's unit."""
    kernels = Kernels()
    res = pipeline.run(read_block(tiny_k1), "rigorous", kernels=kernels, efficient_triangulation=True)
    assert res.adjusted.calibration
    assert sum(float(np.sum(x.r)) for x in res.adjusted.residuals) == pytest.approx(res.adjusted.redundancy,
                                                                                   rel=1e-4)
    block = idealise(read_block(tiny_k1), kernels)
    block = replace(block, options=replace(block.options, tolerance_m=1e-9, max_iterations=50))
    models, start, _ = pipeline.prepare(block, kernels)

    def adjust(b):
        return rigorous.solve(Problem(block=b, models=models, start=start, kernels=kernels))

    adj = adjust(block)
    e0, r = _corrections(adj), np.concatenate([x.r for x in adj.residuals])
    coords = [(line, c) for m in models for li, ri in m.rows for line in (li, ri) for c in range(2)]
    measured = list(block.measured)
    at = {o.line: i for i, o in enumerate(measured)}
    h = 1e-4
    for j in (0, 1, 2, 3, 10, 11, 30, 31):
        line, c = coords[j]
        i = at[line]
        o = measured[i]
        moved = list(measured)
        moved[i] = replace(o, x=o.x + h) if c == 0 else replace(o, y=o.y + h)
        e1 = _corrections(adjust(replace(block, measured=moved)))
        assert r[j] == pytest.approx(-(e1[j] - e0[j]) / h, abs=2e-3), j

    got = ext.external(res, kernels)
    assert got.available, got.note
    eng, Minv, names, pcols, rows_of = dense_engine(res, kernels)
    assert eng.factor is not None
    own, reported = eng.mdb()
    ok = np.isfinite(own)
    assert ok.sum() > 40 and np.array_equal(ok, np.isfinite(got.point_m))
    np.testing.assert_allclose(got.mdb_mm[ok], reported[ok], rtol=1e-12)
    np.testing.assert_allclose(got.mdb_mm[ok], np.array([mdb(x) for x in res.adjusted.residuals])[ok], rtol=1e-4)
    nc = eng.gh.n_cond
    for i in np.flatnonzero(ok.any(axis=1)):
        b = eng.batches[eng.batch[i]]
        for c in np.flatnonzero(ok[i]):
            du = -Minv[nc:, rows_of(i)] @ b.A[0][:, eng.component[i, c]] * own[i, c]
            assert got.point_m[i, c] == pytest.approx(np.linalg.norm(du[pcols], axis=1).max(), rel=1e-6)


def test_the_self_calibrating_photos_6x6_is_the_propagation_through_the_estimator(tiny_k1):
    """With k1 estimated a right photo's M_R(rho) takes the ideal coordinates at the estimated
    calibration: covariances.json's 6x6 is J S J^T of the estimator's own derivatives (every
    measurement perturbed in turn, the block re-adjusted, calibration and all), times sigma0^2,
    to 1 % as without self-calibration; the calibration's share shows (leaving it out, the
    right photos' angle sigmas differ)."""
    kernels = Kernels()
    block = idealise(read_block(tiny_k1), kernels)
    block = replace(block, options=replace(block.options, tolerance_m=1e-9, max_iterations=50))
    models, start, _ = pipeline.prepare(block, kernels)

    def adjust(b):
        return rigorous.solve(Problem(block=b, models=models, start=start, kernels=kernels))

    def photos(adj):
        return {ph: np.concatenate([o.centre, o.angles]) for ph, o in adj.photos.items()}

    adj = adjust(block)
    p0 = photos(adj)
    measured = list(block.measured)
    at = {o.line: i for i, o in enumerate(measured)}
    lines = [line for m in models for li, ri in m.rows for line in (li, ri)]
    h = 1e-4
    dP = {ph: [] for ph in p0}
    sig = []
    for line in dict.fromkeys(lines):   # each measured row once (a row may serve two models)
        o = measured[at[line]]
        for c in range(2):
            moved = list(measured)
            moved[at[line]] = replace(o, x=o.x + h) if c == 0 else replace(o, y=o.y + h)
            for ph, x in photos(adjust(replace(block, measured=moved))).items():
                dP[ph].append((x - p0[ph]) / h)
        sig.append(np.array([[o.sx ** 2, o.rho * o.sx * o.sy], [o.rho * o.sx * o.sy, o.sy ** 2]]))
    S = np.zeros((2 * len(sig), 2 * len(sig)))
    for i, c in enumerate(sig):
        S[2 * i:2 * i + 2, 2 * i:2 * i + 2] = c
    res = SimpleNamespace(method="rigorous", adjusted=adj, models=models, block=block)
    blocks, source = covariances.photo_blocks(res)
    assert sorted(blocks) == sorted(dP) and "at the estimated calibration" in source
    s2 = adj.sigma0 ** 2
    for ph, q in blocks.items():
        J = np.array(dP[ph]).T
        want = s2 * J @ S @ J.T
        scale = np.sqrt(np.outer(np.diag(want), np.diag(want)))
        assert np.abs(q - want).max() / scale.max() < 1e-2, ph
        np.testing.assert_allclose(np.sqrt(np.diag(q)), np.sqrt(np.diag(want)), rtol=1e-2)
    # without the calibration's share (the cameras' unknowns' cofactors set to zero) the right
    # photos' angle sigmas would differ
    right = [m.right for m in models if all(mm.left != m.right for mm in models)]
    without = replace(adj, details=replace(adj.details, ideal=None))
    plain, _ = covariances.photo_blocks(SimpleNamespace(method="rigorous", adjusted=without, models=models, block=block))
    gap = max(np.abs(np.sqrt(np.diag(plain[ph])[3:] / np.diag(blocks[ph])[3:]) - 1).max() for ph in right)
    assert gap > 0.02   # twice the tolerance above
