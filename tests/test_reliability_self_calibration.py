"""External reliability of the self-calibrating bundle and developed method: their
measurements are the cameras' own (px here), spread over one image batch per camera, while
the residuals are reported in ideal mm. The MDB is an error in the measurement's unit
(delta0 sigma / sqrt(r), the measurement's own r), reported in ideal mm; checked against the
dense inverse of the bordered system and by re-adjusting with the MDB added."""

from __future__ import annotations

import csv

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.quality import external as ext
from phototri.runtime.quality.reliability import DELTA0, MIN_REDUNDANCY, mdb
from phototri.runtime.sim.digital import PRESETS, simulate_digital
from phototri.runtime.sim.simulate import simulate

from dense import dense_engine
from test_cameras import pixel_block

PIXEL_MM = PRESETS["digital"].pixel_mm


@pytest.fixture(scope="module")
def digital(tmp_path_factory):
    d = tmp_path_factory.mktemp("selfcal") / "block"
    simulate_digital(d, seed=1, estimate=["f", "k1"], strips=2, photos=4)
    return d


@pytest.fixture(scope="module")
def film(tmp_path_factory):
    """Rows with a model_id: one row is one measurement of one model (the developed method's)."""
    d = tmp_path_factory.mktemp("selfcal-film") / "block"
    simulate(d, preset="paper-1", seed=4, estimate=["k1"], distortion_mm=0.01)
    return d


def _dense(res, kernels):
    """Per residual and coordinate: the MDB in the measurement's unit and the shifts it causes,
    from the dense inverse; the same shifts with the MDB taken in ideal mm (no unit conversion)."""
    eng, Minv, names, pcols, rows_of = dense_engine(res, kernels)
    assert eng.factor is not None
    nc = eng.gh.n_cond
    n = len(res.adjusted.residuals)
    own, point, centre, unconverted = (np.full((n, 2), np.nan) for _ in range(4))
    for i, r in enumerate(res.adjusted.residuals):
        g, b, rows = eng.group[i], eng.batches[eng.batch[i]], rows_of(i)
        SA = b.S[g] @ b.A[g].T
        qvv = np.diag(SA @ Minv[np.ix_(rows, rows)] @ SA.T)
        for c in range(2):
            j = eng.component[i, c]
            rr = qvv[j] / b.S[g][j, j]
            if rr < MIN_REDUNDANCY:
                continue
            own[i, c] = DELTA0 * np.sqrt(b.S[g][j, j] / rr)
            X = -Minv[nc:, rows] @ b.A[g][:, j]
            point[i, c] = np.linalg.norm((X * own[i, c])[pcols], axis=1).max()
            centre[i, c] = np.linalg.norm((X * own[i, c])[eng.centre_cols[r.photo] + np.arange(3)])
            unconverted[i, c] = np.linalg.norm((X * ext.of(res).mdb_mm[i, c])[pcols], axis=1).max()
    return own, point, centre, unconverted


@pytest.mark.parametrize("method", ["bundle", "developed"])
def test_self_calibration_matches_the_dense_inverse(digital, method):
    kernels = Kernels()
    res = pipeline.run(read_block(digital), method=method, kernels=kernels)
    assert res.adjusted.calibration
    got = ext.external(res, kernels)
    assert got.available, got.note
    own, point, centre, unconverted = _dense(res, kernels)
    ok = np.isfinite(own)
    assert ok.sum() > 500
    assert np.array_equal(ok, np.isfinite(got.point_m))
    # the reported MDB is in ideal mm: the residual's own conversion (sigma_v and r as the method reports
    # them) gives it too, and it is a pixel's size times the MDB in px, not the MDB in px
    rep = np.array([mdb(r) for r in res.adjusted.residuals])
    np.testing.assert_allclose(got.mdb_mm[ok], rep[ok], rtol=1e-4)
    ratio = got.mdb_mm[ok] / own[ok]
    assert np.all((ratio > 0.9 * PIXEL_MM) & (ratio < 1.1 * PIXEL_MM))
    np.testing.assert_allclose(got.point_m[ok], point[ok], rtol=1e-6)
    np.testing.assert_allclose(got.centre_m[ok], centre[ok], rtol=1e-6, atol=1e-12)
    # the MDB in ideal mm put in as if px would move the block some 400 times less
    assert np.all(unconverted[ok] < 0.01 * point[ok])


def _add_error(src, dst, photo, point, model, coord, amount):
    dst.mkdir()
    for f in src.iterdir():
        (dst / f.name).write_bytes(f.read_bytes())
    rows = list(csv.DictReader(open(src / "image_points.csv")))
    col = next(c for c in rows[0] if c.startswith(coord + "_"))
    hit = 0
    for row in rows:
        if row["photo_id"] == photo and row["point_id"] == point and row.get("model_id", model) == model:
            row[col] = repr(float(row[col]) + amount)
            hit += 1
    assert hit == 1
    with open(dst / "image_points.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


@pytest.mark.parametrize("method, block", [("bundle", "digital"), ("developed", "film")])
def test_an_error_of_the_mdb_moves_the_self_calibrated_block_as_predicted(method, block, request, tmp_path):
    """The MDB in the measurement's unit added to the weakest coordinate and the block re-adjusted:
    the shifts are first order, so equal to the prediction to a few per cent. The developed method
    re-solves its relative orientations from the measurements and holds them exact: an error acts
    through them too, which its engine leaves out (docs/reliability.md), and a y coordinate's
    y-parallax moves them most; so there the weakest x coordinate, and the points only."""
    src = request.getfixturevalue(block)
    kernels = Kernels()
    res = pipeline.run(read_block(src), method=method, kernels=kernels)
    got = ext.external(res, kernels)
    own, _ = got.engine.mdb()
    shifts = got.point_m if method == "bundle" else np.where(np.arange(2) == 0, got.point_m, np.nan)
    i, c = np.unravel_index(int(np.nanargmax(shifts)), shifts.shape)
    r = res.adjusted.residuals[i]
    _add_error(src, tmp_path / "b", r.photo, r.point, r.model, "xy"[c], float(own[i, c]))
    moved = pipeline.run(read_block(tmp_path / "b"), method=method, kernels=kernels)
    shift = max(np.linalg.norm(moved.points[p] - res.points[p]) for p in res.points)
    assert shift == pytest.approx(got.point_m[i, c], rel=0.05)
    if method == "bundle":
        dc = np.linalg.norm(moved.photos[r.photo].centre - res.photos[r.photo].centre)
        assert dc == pytest.approx(got.centre_m[i, c], rel=0.05)


def test_redundancy_numbers_of_a_turned_self_calibrating_camera_are_the_reported_axes(tmp_path):
    """The self-calibrating bundle reports its residuals in the ideal frame and
    pipeline.camera_frame turns them, with their redundancy numbers, into the camera's axes; so
    the redundancy numbers must be the ideal coordinates' too, as the fixed calibration's are.
    On cameras mounted a quarter turn, with one weak parameter (k2) estimated, they stay within
    a few hundredths of the fixed calibration's, where those measured in the camera's own axes
    (x and y swapped) are tenths apart."""
    d = pixel_block(tmp_path / "b", quarter_turns=1)
    fixed = pipeline.run(read_block(d), method="bundle").adjusted.residuals
    t = (d / "block.toml").read_text().replace("sigma_px = 0.5\n", 'sigma_px = 0.5\nestimate = ["k2"]\n', 1)
    (d / "block.toml").write_text(t)
    calibrated = pipeline.run(read_block(d), method="bundle").adjusted.residuals
    a = np.array([r.r for r in fixed])
    b = np.array([r.r for r in calibrated])
    assert np.abs(a[:, 0] - a[:, 1]).max() > 0.2        # x and y differ: a swap would show
    assert np.median(np.abs(b - a)) < 0.02 and np.abs(b - a).max() < 0.1
