"""OUT/covariances.json against the full dense inverse of the bordered system on a small
block: the photos' 6x6, the points' 3x3, a north-east-up block's axes, the camera's block."""

from __future__ import annotations

import csv
import json
from dataclasses import replace
from types import SimpleNamespace

import numpy as np
import pytest
from phototri.runtime import cli, pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.methods import polynomial
from phototri.runtime.methods.interface import Problem
from phototri.runtime.models.camera import idealise
from phototri.runtime.models.formation import orient_models
from phototri.runtime.quality import covariances, external
from phototri.runtime.sim.simulate import simulate

from dense import dense_inverse

SWAP = [1, 0, 2, 3, 4, 5]


@pytest.fixture(scope="module", params=["east-north-up", "north-east-up"])
def strip(tmp_path_factory, request):
    d = tmp_path_factory.mktemp("cov") / "block"
    simulate(d, preset="paper-1", seed=4, distortion_mm=0.0, smear_mm=0.0, axes=request.param)
    return d, request.param


def _json(res):
    return json.loads(json.dumps(covariances.covariances_json(res)))


def test_bundle_photos_and_points_match_the_dense_inverse(strip):
    d, axes = strip
    kernels = Kernels()
    res = pipeline.run(read_block(d), method="bundle", kernels=kernels)
    out = _json(res)
    eng = external.of(res).engine
    Minv = dense_inverse(eng.gh, eng.batches)
    nc = eng.gh.n_cond
    s2 = res.adjusted.sigma0 ** 2
    perm = SWAP if axes == "north-east-up" else list(range(6))
    assert out["photo_order"][:3] == ["X_S", "Y_S", "Z_S"] and out["axes"] == axes
    for ph, c in eng.centre_cols.items():
        cols = nc + c + np.arange(6)
        want = -s2 * Minv[np.ix_(cols, cols)]
        got = np.array(out["photos"][ph]["cov"])
        np.testing.assert_allclose(got, want[np.ix_(perm, perm)], rtol=1e-6, atol=1e-14)
        # the rebuilt engine's centre block is the adjustment's own
        np.testing.assert_allclose(got[:3, :3], out["photos"][ph]["centre_cov"], rtol=1e-4, atol=1e-12)
    for p, c in eng.point_cols.items():
        # the points' blocks are the adjustment's own, at its last linearisation: equal to the
        # rebuilt engine's to a few 1e-6 of the block's scale
        cols = nc + c + np.arange(3)
        want = -s2 * Minv[np.ix_(cols, cols)]
        np.testing.assert_allclose(np.array(out["points"][p]), want[np.ix_(perm[:3], perm[:3])], rtol=1e-5,
                                   atol=1e-5 * np.abs(want).max())


@pytest.mark.parametrize("method", ["developed", "classical"])
def test_independent_model_photo_block_propagates_the_model_angles(strip, method):
    """The photo's centre and its first model's angles are unknowns; a right photo's angles are
    those of M0 M_R with the relative orientation held exact, so the 6x6 is the dense inverse's
    block propagated by the angles' derivative (central differences here)."""
    d, axes = strip
    kernels = Kernels()
    res = pipeline.run(read_block(d), method=method, kernels=kernels)
    out = _json(res)
    adj = res.adjusted
    Minv = dense_inverse(adj.details.gh, adj.details.batches)
    nc = adj.details.gh.n_cond
    s2 = adj.sigma0 ** 2
    perm = SWAP if axes == "north-east-up" else list(range(6))
    angles = res.block.options.angles
    at = {lab: i for i, lab in enumerate(adj.labels)}
    names = out["photo_order"][3:]

    def photo_angles(a, M_R):
        (M0,) = kernels.values(f"rotation_{angles}", angles=np.asarray(a)[None])
        (x,) = kernels.values(f"angles_from_rotation_{angles}", M=(M0[0] @ M_R)[None])
        return x[0]

    rights = 0
    for ph in adj.photos:
        m = next(m for m in res.models if ph in (m.left, m.right))
        cols = np.array([at[f"photo {ph} {c}"] for c in ("X_S", "Y_S", "Z_S")]
                        + [at[f"model {m.id} {c}"] for c in names])
        Q = -Minv[np.ix_(nc + cols, nc + cols)]
        J = np.eye(6)
        if ph == m.right:  # central differences of the photo's angles in the model's
            a = adj.models[m.id].values[3:6]
            for k in range(3):
                h = np.zeros(3)
                h[k] = 1e-6
                J[3:, 3 + k] = (photo_angles(a + h, m.ro.M_right) - photo_angles(a - h, m.ro.M_right)) / 2e-6
            rights += 1
        want = s2 * J @ Q @ J.T
        np.testing.assert_allclose(np.array(out["photos"][ph]["cov"]), want[np.ix_(perm, perm)], rtol=1e-5,
                                   atol=1e-14)
        # the centre's block is the method's own
        np.testing.assert_allclose(np.array(out["photos"][ph]["cov"])[:3, :3], out["photos"][ph]["centre_cov"],
                                   rtol=1e-6, atol=1e-14)
    assert rights >= 1 and method in out["photo_source"]
    if method == "developed":
        for p, c in adj.details.layout.point_col.items():
            cols = nc + c + np.arange(3)
            want = -s2 * Minv[np.ix_(cols, cols)]
            np.testing.assert_allclose(np.array(out["points"][p]), want[np.ix_(perm[:3], perm[:3])], rtol=1e-6,
                                       atol=1e-14)


def test_the_file_is_written_and_a_calibrated_camera_has_its_block(tmp_path):
    d = tmp_path / "sc"
    simulate(d, preset="paper-1", seed=4, estimate=["k1"], distortion_mm=0.01)
    assert cli.main(["adjust", str(d), "-o", str(tmp_path / "o"), "--method", "bundle", "--no-figures",
                     "--quiet"]) == 0
    out = json.loads((tmp_path / "o" / "covariances.json").read_text())
    cam = next(iter(out["cameras"].values()))
    assert cam["parameters"] == ["k1"] and cam["cov"] is not None
    assert cam["cov"][0][0] == pytest.approx(cam["sigmas"][0] ** 2, rel=1e-9)
    rows = {r["parameter"]: r for r in csv.DictReader(open(tmp_path / "o" / "cameras.csv"))}
    assert float(rows["k1"]["sigma"]) == pytest.approx(cam["sigmas"][0], rel=1e-9)
    # the photos' 6x6 from the full correlation matrix: its centre block is the adjustment's
    for ph in out["photos"].values():
        np.testing.assert_allclose(np.array(ph["cov"])[:3, :3], ph["centre_cov"], rtol=1e-7, atol=1e-15)
        assert np.all(np.linalg.eigvalsh(np.array(ph["cov"])) > 0)


def test_polynomial_photo_block_is_the_spread_of_the_method_over_noisy_measurements(tmp_path):
    """The polynomial method has no stochastic model: its photos' 6x6 propagate the image
    coordinates' covariances through the whole method by differences. Against a Monte Carlo of
    the method itself (relative orientation, similarities and polynomials redone for 300 noisy
    copies of a two-model strip's measurements; fixed seed): the sigmas within 15 %, the
    correlations within 0.15 (with the relative orientation held in the differences the sigmas
    come out at half the spread)."""
    d = tmp_path / "b"
    simulate(d, preset="paper-1", seed=3, models=2, distortion_mm=0.0, smear_mm=0.0)
    kernels = Kernels()
    block = idealise(read_block(d), kernels)
    models, start, _ = pipeline.prepare(block, kernels)
    adj = polynomial.solve(Problem(block=block, models=models, start=start, kernels=kernels))
    res = SimpleNamespace(method="polynomial", adjusted=adj, models=models, block=block)
    blocks, source = covariances.photo_blocks(res)
    assert sorted(blocks) == sorted(adj.photos) and "a priori" in source
    rng = np.random.default_rng(7)
    L = [np.linalg.cholesky(m.cov) for m in models]
    draws = {ph: [] for ph in adj.photos}
    for _ in range(300):
        noisy = [replace(m, obs=m.obs + np.einsum("nij,nj->ni", c, rng.standard_normal(m.obs.shape)))
                 for m, c in zip(models, L)]
        orient_models(noisy, block, kernels)
        for ph, o in polynomial.solve(Problem(block=block, models=noisy, start=start, kernels=kernels)).photos.items():
            draws[ph].append(np.concatenate([o.centre, o.angles]))
    for ph, q in blocks.items():
        x = np.array(draws[ph])
        x[:, 3:] = np.angle(np.exp(1j * (x[:, 3:] - x[0, 3:])))
        emp = np.cov(x.T)
        s, se = np.sqrt(np.diag(q)), np.sqrt(np.diag(emp))
        np.testing.assert_allclose(s, se, rtol=0.15)
        assert np.abs(q / np.outer(s, s) - emp / np.outer(se, se)).max() < 0.15
    out = json.loads(json.dumps(covariances.covariances_json(res), allow_nan=False))
    for ph, p in out["photos"].items():
        np.testing.assert_allclose(np.array(p["cov"])[:3, :3], p["centre_cov"], rtol=1e-12)


def test_self_calibrating_developed_photo_block_moves_with_the_calibration(tmp_path):
    """The self-calibrating developed method re-solves each relative orientation from the
    measurements at the estimated calibration c: a right photo's angles are those of
    M0(a0) M_R(rho(c)). Its 6x6 is the dense inverse's joint block of the centre, a0 and c
    propagated by the angles' derivatives in a0 and c (central differences, rho re-solved at
    c +- h); leaving c out (the held relative orientation's 6x6) would miss it."""
    d = tmp_path / "sc"
    simulate(d, preset="paper-1", seed=4, estimate=["k1"], distortion_mm=0.01)
    kernels = Kernels()
    res = pipeline.run(read_block(d), method="developed", kernels=kernels)
    out = _json(res)
    adj = res.adjusted
    sol = adj.details
    assert sol.cams and "re-solved at the estimated calibration" in out["photo_source"]
    Minv = dense_inverse(sol.gh, sol.batches)
    nc = sol.gh.n_cond
    s2 = adj.sigma0 ** 2
    angles = res.block.options.angles
    at = {lab: i for i, lab in enumerate(adj.labels)}
    names = out["photo_order"][3:]
    cond = sol.conditions
    ccols = np.asarray(cond.ideal.cols)
    u = np.asarray(sol.u)

    def photo_angles(a, rho_angles):
        (M0,) = kernels.values(f"rotation_{angles}", angles=np.asarray(a)[None])
        (MR,) = kernels.values(f"rotation_{angles}", angles=np.asarray(rho_angles)[None])
        (x,) = kernels.values(f"angles_from_rotation_{angles}", M=(M0[0] @ MR[0])[None])
        return x[0]

    def rho_at(uc):
        cond.orientations(uc)
        return cond.rho.copy()

    kept = cond.rho.copy()
    rho0 = rho_at(u)
    moved = 0
    for j, m in enumerate(res.models):
        ph = m.right
        if next(mm for mm in res.models if ph in (mm.left, mm.right)) is not m:
            continue   # the photo's attitude comes from its first model
        cols = np.concatenate([[at[f"photo {ph} {c}"] for c in ("X_S", "Y_S", "Z_S")],
                               [at[f"model {m.id} {c}"] for c in names], ccols]).astype(np.int64)
        Q = -Minv[np.ix_(nc + cols, nc + cols)]
        J = np.zeros((6, len(cols)))
        J[:3, :3] = np.eye(3)
        a = adj.models[m.id].values[3:6]
        for k in range(3):
            h = np.zeros(3)
            h[k] = 1e-6
            J[3:, 3 + k] = (photo_angles(a + h, rho0[j, 2:]) - photo_angles(a - h, rho0[j, 2:])) / 2e-6
        for k, c in enumerate(ccols):
            step = 1e-4 * max(abs(u[c]), 1e-9)
            up, dn = u.copy(), u.copy()
            up[c] += step
            dn[c] -= step
            J[3:, 6 + k] = (photo_angles(a, rho_at(up)[j, 2:]) - photo_angles(a, rho_at(dn)[j, 2:])) / (2 * step)
        want = s2 * J @ Q @ J.T
        got = np.array(out["photos"][ph]["cov"])
        np.testing.assert_allclose(got, want, rtol=2e-4, atol=1e-16)
        held = s2 * J[:, :6] @ Q[:6, :6] @ J[:, :6].T
        moved += np.abs(np.diag(got)[3:] / np.diag(held)[3:] - 1).max() > 1e-3
    cond.rho[:] = kept
    assert moved >= 1
