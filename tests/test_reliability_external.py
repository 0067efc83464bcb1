"""Internal and external reliability (minimal detectable biases and their effect on the
unknowns) against the dense inverse of the bordered system, on a small simulated strip."""

from __future__ import annotations

import csv
import json
import shutil
from pathlib import Path

import numpy as np
import pytest
from phototri.runtime import cli, fast_paths, pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.quality import covariances
from phototri.runtime.quality import external as ext
from phototri.runtime.quality.reliability import ALPHA0, BETA0, DELTA0
from phototri.runtime.sim.simulate import simulate
from scipy.stats import norm

from dense import dense_engine


@pytest.fixture(scope="module")
def strip(tmp_path_factory):
    d = tmp_path_factory.mktemp("ext") / "block"
    simulate(d, preset="paper-1", seed=3, distortion_mm=0.0, smear_mm=0.0)
    return d


def test_delta0_is_that_of_alpha0_and_beta0():
    assert DELTA0 == pytest.approx(norm.ppf(1 - ALPHA0 / 2) + norm.ppf(BETA0), rel=1e-12)
    assert DELTA0 == pytest.approx(4.13, abs=0.005)


@pytest.mark.parametrize("method", ["developed", "bundle"])
def test_mdb_and_external_reliability_match_the_dense_inverse(strip, method):
    kernels = Kernels()
    check_dense(pipeline.run(read_block(strip), method=method, kernels=kernels), kernels)


def test_the_bundle_with_a_measured_distance(strip, tmp_path):
    """A distance couples two points (they stay out of the point elimination): the rebuilt
    engine must hold its condition too."""
    kernels = Kernels()
    clean = pipeline.run(read_block(strip), method="bundle", kernels=kernels)
    length = float(np.linalg.norm(clean.points["t01"] - clean.points["t05"])) + 0.02
    d = tmp_path / "b"
    shutil.copytree(strip, d)
    (d / "distances.csv").write_text(f"point_a,point_b,distance_m,sigma_m\nt01,t05,{length!r},0.05\n")
    res = pipeline.run(read_block(d), method="bundle", kernels=kernels)
    assert res.adjusted.redundancy == clean.adjusted.redundancy + 1
    check_dense(res, kernels)


def test_a_block_in_a_map_projection(strip, tmp_path):
    """Adjusted in a local frame, reported in the grid: the engines are rebuilt at the local
    solution (adj.local), so the shifts are those of the same block adjusted in the grid as if
    Cartesian to the frames' small difference (a 1e-3 of the strip's scale and orientation);
    covariances.json turns the photos' 6 x 6 into the grid, so they match the grid's too. In
    the grid's coordinates the rebuilt engine would not be at a solution at all."""
    kernels = Kernels()
    got = {}
    for frame in ("local", "grid"):
        d = tmp_path / frame
        shutil.copytree(strip, d)
        toml = (d / "block.toml").read_text()
        setting = f'[ground]\ncrs = "EPSG:32633"\nframe = "{frame}"\n'
        (d / "block.toml").write_text(toml.replace("[ground]\n", setting) if "[ground]" in toml
                                      else toml + "\n" + setting)
        for method in ("bundle", "developed"):
            res = pipeline.run(read_block(d), method=method, kernels=kernels)
            assert ext.local_frame(res) == (frame == "local")
            e = ext.external(res, kernels)
            assert e.available, e.note
            cov = covariances.covariances_json(res)
            got[frame, method] = (e.point_m, e.centre_m,
                                  {ph: np.array(p["cov"]) for ph, p in cov["photos"].items()})
    for method in ("bundle", "developed"):
        (pl, cl, ql), (pg, cg, qg) = got["local", method], got["grid", method]
        ok = np.isfinite(pg)
        assert ok.any() and np.array_equal(np.isfinite(pl), ok)
        assert np.allclose(pl[ok], pg[ok], rtol=0.02), method
        assert np.allclose(cl[np.isfinite(cg)], cg[np.isfinite(cg)], rtol=0.02), method
        assert sorted(ql) == sorted(qg) and ql
        for ph in qg:
            s_l, s_g = np.sqrt(np.diag(ql[ph])), np.sqrt(np.diag(qg[ph]))
            assert np.allclose(s_l, s_g, rtol=0.05), (method, ph, s_l, s_g)


def check_dense(res, kernels):
    got = ext.external(res, kernels)
    assert got.available
    eng, Minv, names, pcols, rows_of = dense_engine(res, kernels)
    nc = eng.gh.n_cond
    # internal: r = diag(S A^T Q_KK A S) / diag(S), MDB = delta0 sigma / sqrt(r)
    checked = 0
    for i, r in enumerate(res.adjusted.residuals):
        g, b, rows = eng.group[i], eng.batches[eng.batch[i]], rows_of(i)
        Qkk = Minv[np.ix_(rows, rows)]
        SA = b.S[g] @ b.A[g].T
        qvv = np.diag(SA @ Qkk @ SA.T)
        for c in range(2):
            j = eng.component[i, c]
            rr = qvv[j] / b.S[g][j, j]
            if rr < 0.01:
                assert not np.isfinite(got.mdb_mm[i, c])
                continue
            mdb = DELTA0 * np.sqrt(b.S[g][j, j]) / np.sqrt(rr)
            assert got.mdb_mm[i, c] == pytest.approx(mdb, rel=1e-6)
            # external: du = -M^-1[u, K_g] A_g e_j mdb
            du = -Minv[nc:, rows] @ b.A[g][:, j] * mdb
            shift = np.linalg.norm(du[pcols], axis=1)
            assert got.point_m[i, c] == pytest.approx(shift.max(), rel=1e-6)
            assert got.point_id[i][c] == names[int(shift.argmax())]
            cc = eng.centre_cols[r.photo] + np.arange(3)
            assert got.centre_m[i, c] == pytest.approx(np.linalg.norm(du[cc]), rel=1e-6)
            checked += 1
    assert checked > 50


def test_an_error_of_the_mdb_moves_the_block_as_predicted(strip, tmp_path):
    """Put the MDB into one image coordinate of a real block and re-adjust (bundle: the
    prediction is first order, the block nearly linear at this size of error)."""
    kernels = Kernels()
    res = pipeline.run(read_block(strip), method="bundle", kernels=kernels)
    got = ext.external(res, kernels)
    i = int(np.nanargmax(np.where(np.isfinite(got.point_m[:, 1]), got.point_m[:, 1], -1)))
    r = res.adjusted.residuals[i]
    d = tmp_path / "b"
    d.mkdir()
    for f in strip.iterdir():
        (d / f.name).write_bytes(f.read_bytes())
    rows = list(csv.DictReader(open(strip / "image_points.csv")))
    for row in rows:
        if row["photo_id"] == r.photo and row["point_id"] == r.point:
            row["y_mm"] = repr(float(row["y_mm"]) + float(got.mdb_mm[i, 1]))
    with open(d / "image_points.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    moved = pipeline.run(read_block(d), method="bundle", kernels=kernels)
    shift = max(np.linalg.norm(moved.points[p] - res.points[p]) for p in res.points)
    assert shift == pytest.approx(got.point_m[i, 1], rel=0.05)
    centre = np.linalg.norm(moved.photos[r.photo].centre - res.photos[r.photo].centre)
    assert centre == pytest.approx(got.centre_m[i, 1], rel=0.05)


def test_residuals_csv_and_report_carry_the_reliability(strip, tmp_path):
    assert cli.main(["adjust", str(strip), "-o", str(tmp_path / "o"), "--method", "bundle", "--no-figures",
                     "--quiet"]) == 0
    rows = list(csv.DictReader(open(tmp_path / "o" / "residuals.csv")))
    for col in ("mdb_x_mm", "mdb_y_mm", "ext_point_x_m", "ext_point_y_m", "ext_centre_x_m", "ext_centre_y_m"):
        assert col in rows[0]
    mdbs = [float(r["mdb_y_mm"]) for r in rows if r["mdb_y_mm"]]
    assert len(mdbs) > 0.5 * len(rows) and min(mdbs) >= DELTA0 * 0.005 * 0.999
    rep = json.loads((tmp_path / "o" / "report.json").read_text())
    e = rep["reliability"]["external"]
    assert e["alpha0"] == ALPHA0 and e["beta0"] == BETA0 and e["delta0"] == pytest.approx(DELTA0)
    weakest = e["weakest"]
    assert weakest and weakest[0]["ext_point_m"] == max(w["ext_point_m"] for w in weakest)
    assert max(float(r["ext_point_y_m"] or 0) for r in rows) == pytest.approx(weakest[0]["ext_point_m"], rel=1e-9) \
        or max(float(r["ext_point_x_m"] or 0) for r in rows) == pytest.approx(weakest[0]["ext_point_m"], rel=1e-9)
    md = (tmp_path / "o" / "report.md").read_text()
    assert "minimal detectable bias" in md.lower() and weakest[0]["point"] in md


def test_beyond_the_budget_only_the_weakest_are_computed(strip, monkeypatch):
    kernels = Kernels()
    res = pipeline.run(read_block(strip), method="bundle", kernels=kernels)
    full = ext.external(res, kernels)
    monkeypatch.setattr(ext, "EXTERNAL_MIN_ROWS", 20)
    monkeypatch.setattr(ext, "EXTERNAL_BUDGET", 1)
    part = ext.external(res, kernels)
    done = np.isfinite(part.point_m).any(axis=1)
    assert done.sum() == 10 and "largest MDBs only" in part.note   # 20 condition rows, 2 per image point
    worst = np.nanmax(full.mdb_mm, axis=1)
    assert worst[done].min() >= worst[~done & np.isfinite(worst)].max()
    np.testing.assert_allclose(part.point_m[done], full.point_m[done], rtol=1e-12)


def test_the_general_route_gives_the_same_reliability(strip, monkeypatch):
    """With the fast paths off the columns come from the sparse QR, not the point elimination."""
    kernels = Kernels()
    fast = ext.external(pipeline.run(read_block(strip), method="developed", kernels=kernels), kernels)
    monkeypatch.setattr(fast_paths, "ENABLED", False)
    res = pipeline.run(read_block(strip), method="developed", kernels=kernels)
    assert res.adjusted.details.gh.schur is None
    slow = ext.external(res, kernels)
    ok = np.isfinite(fast.point_m)
    assert ok.sum() > 20 and np.array_equal(ok, np.isfinite(slow.point_m))
    np.testing.assert_allclose(slow.point_m[ok], fast.point_m[ok], rtol=1e-6)
    np.testing.assert_allclose(slow.centre_m[ok], fast.centre_m[ok], rtol=1e-6, atol=1e-9)


def test_the_real_uav_block_turned_and_in_a_local_frame():
    """The DJI camera flies a quarter turn to the ideal frame and the block names its UTM zone:
    the rebuilt engine takes the local solution with kappa turned back, and is at the
    adjustment's own solution: its centres' cofactors are the adjustment's to 1e-6 (a kappa
    left in the camera's frame, or the grid's coordinates, would move them)."""
    res = pipeline.run(read_block(Path(__file__).resolve().parent / "data" / "uav-block" / "block"), "bundle")
    assert res.block.turns == 1 and ext.local_frame(res)
    e = ext.of(res)
    assert e.available and np.isfinite(e.point_m).any() and np.nanmax(e.centre_m) > 0
    blocks, source = covariances.photo_blocks(res)
    assert sorted(blocks) == sorted(res.photos) and "local frame" in source
    for ph, q in blocks.items():
        own = res.photos[ph].centre_cov
        assert np.abs(q[:3, :3] - own).max() < 1e-6 * np.abs(own).max(), ph
