"""Raw measurements: interior orientation, distortion, comparator and stereocomparator
readings simulated with fiducials, film shrinkage and distortion (runtime/sim/simulate_raw.py)."""

from __future__ import annotations

import csv
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io import raw
from phototri.runtime.io.block import BlockError, read_block
from phototri.runtime.io.interior import Distortion, apply, fit
from phototri.runtime.sim.simulate import simulate

BIN = Path(sys.executable).parent / "phototri"
ROOT = Path(__file__).resolve().parents[1]


def _image(text_or_path) -> dict:
    text = Path(text_or_path).read_text() if isinstance(text_or_path, Path) else text_or_path
    return {(r.get("model_id", ""), r["photo_id"], r["point_id"]): np.array([float(r["x_mm"]), float(r["y_mm"])])
            for r in csv.DictReader(text.splitlines())}


@pytest.fixture(scope="module")
def blocks(tmp_path_factory):
    """paper-1 seed 3 as plain image coordinates without distortion, and as raw readings of
    the same measurements (with the preset's distortion), fiducials exact or noisy."""
    d = tmp_path_factory.mktemp("raw")
    out = {"plain": d / "plain"}
    simulate(out["plain"], "paper-1", seed=3, distortion_mm=0.0)
    for kind in ("comparator", "stereocomparator"):
        for noise in (0.0, None):
            key = f"{kind}-{'exact' if noise == 0 else 'noisy'}"
            out[key] = d / key
            simulate(out[key], "paper-1", seed=3, raw=kind, fiducial_noise_mm=noise)
    return out


def test_interior_transformations_recover_a_known_one():
    rng = np.random.default_rng(0)
    F = rng.uniform(-110, 110, (8, 2))
    for kind, p in (("similarity", [0.99, 0.02, 120.0, 80.0]), ("affine", [0.999, 0.001, 120.0, -0.002, 0.9995, 80.0]),
                    ("projective", [0.999, 0.001, 120.0, -0.002, 0.9995, 80.0, 1e-6, -2e-6])):
        # measured = inverse of the wanted transformation applied to F: fit on samples of it
        c = rng.uniform(0, 250, (8, 2))
        f = fit(kind, c, apply(kind, np.array(p), c))
        assert np.allclose(f.params, p, rtol=1e-9, atol=1e-12) and f.rms < 1e-9, kind
    assert fit("similarity", F, F).rms < 1e-12


def test_distortion_certificate_and_polynomial_correct_what_they_distort():
    k = 0.01 / 90**3
    pts = np.random.default_rng(1).uniform(-90, 90, (200, 2))
    poly = Distortion(k=(k,))
    assert np.abs(poly.correct(poly.distort(pts, 0.01, -0.01), 0.01, -0.01) - pts).max() < 1e-12
    radii = tuple(float(r) for r in range(10, 141, 10))
    table = Distortion(radii, tuple(k * r**3 for r in radii))
    # linear between 10-mm nodes of a cubic: h^2/8 * 6 k r, well below a micrometre
    assert np.abs(table.correct(poly.distort(pts, 0.01, -0.01), 0.01, -0.01) - pts).max() < 2e-4


@pytest.mark.parametrize("kind, tol_mm", [("comparator", 2e-4), ("stereocomparator", 1e-5)])
def test_prepared_image_coordinates_equal_the_simulated_ones(blocks, kind, tol_mm):
    plain = _image(blocks["plain"] / "image_points.csv")
    exact = _image(raw.prepare(blocks[f"{kind}-exact"])[0])
    assert exact.keys() == plain.keys()
    d = np.array([exact[k] - plain[k] for k in plain])
    # the simulator adds its noise after the distortion, so undoing the distortion scales the
    # noise by 1 + d(dr)/dr ~ 1 + 3e-4: some nm apart (and the certificate's linear interpolation)
    assert np.abs(d).max() < tol_mm  # the instrument, the shrinkage and the distortion are all undone
    noisy = _image(raw.prepare(blocks[f"{kind}-noisy"])[0])
    d = np.array([noisy[k] - plain[k] for k in plain])
    # fiducials read with 5 um noise: the interior orientation from 8 marks errs by a fraction of that
    assert np.sqrt(np.mean(d**2)) < 0.005


def test_a_similarity_cannot_take_up_film_shrinkage(blocks, tmp_path):
    d = tmp_path / "b"
    import shutil

    shutil.copytree(blocks["stereocomparator-exact"], d)
    t = (d / "block.toml").read_text().replace('transformation = "affine"', 'transformation = "similarity"')
    (d / "block.toml").write_text(t)
    plain = _image(blocks["plain"] / "image_points.csv")
    sim = _image(raw.prepare(d)[0])
    assert np.abs(np.array([sim[k] - plain[k] for k in plain])).max() > 0.01  # tens of um left over
    _, report = raw.prepare(d)[:2]
    assert all(r["transformation"] == "similarity" for r in report.values())
    assert max(r["rms_mm"] for r in report.values()) > 0.005  # and the fiducial residuals show it


def test_adjustment_from_raw_readings_equals_the_one_from_image_coordinates(blocks):
    a = pipeline.run(read_block(blocks["plain"]))
    b = pipeline.run(raw.load(blocks["stereocomparator-exact"]))
    diff = max(np.abs(a.points[p] - b.points[p]).max() for p in a.points)
    assert b.points.keys() == a.points.keys() and diff < 5e-4  # m: the nm above, times the photo scale 1:4900; sigmas are cm
    assert abs(a.adjusted.sigma0 - b.adjusted.sigma0) < 1e-3
    assert set(b.block.interior) == {f"{m}/{p}" for m, (l, r) in
                                     ((m.id, (m.left, m.right)) for m in b.block.models) for p in (l, r)}


def test_prepare_on_the_command_line_and_adjust_of_the_prepared_block(blocks, tmp_path):
    src = blocks["comparator-noisy"]
    before = sorted(p.name for p in src.iterdir())
    r = subprocess.run([str(BIN), "prepare", str(src), "-o", str(tmp_path / "prep")], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "interior orientations (affine)" in r.stdout
    prep = tmp_path / "prep"
    assert {"block.toml", "image_points.csv", "interior_orientation.csv", "photos.csv", "models.csv",
            "ground_points.csv"} <= {p.name for p in prep.iterdir()} and not (prep / "comparator.csv").exists()
    assert sorted(p.name for p in src.iterdir()) == before
    a = pipeline.run(read_block(prep))
    b = pipeline.run(raw.load(src))
    assert max(np.abs(a.points[p] - b.points[p]).max() for p in a.points) < 1e-9
    r = subprocess.run([str(BIN), "adjust", str(src), "-o", str(tmp_path / "out"), "--no-figures"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "Interior orientation" in (tmp_path / "out" / "report.html").read_text()


def _broken(blocks, tmp_path, edit):
    import shutil

    d = tmp_path / "bad"
    shutil.copytree(blocks["comparator-noisy"], d)
    p = d / "comparator.csv"
    lines = p.read_text().splitlines()
    p.write_text("\n".join(edit(lines)) + "\n")
    return d


def test_bad_raw_readings_give_one_line_each_and_write_nothing(blocks, tmp_path):
    def edit(lines):
        lines[2] = lines[2].replace(",F2,", ",F2,")
        parts = lines[3].split(",")
        parts[3] = "12x"          # line 4, column x
        lines[3] = ",".join(parts)
        parts = lines[12].split(",")
        parts[1] = "p99"          # line 13, a photo not in photos.csv
        lines[12] = ",".join(parts)
        return lines

    d = _broken(blocks, tmp_path, edit)
    r = subprocess.run([str(BIN), "adjust", str(d), "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert r.returncode == 2
    err = r.stderr.splitlines()
    assert "phototri: comparator.csv:4:x: '12x' is not a number" in err
    assert any(e.startswith("phototri: comparator.csv:13:photo_id: photo 'p99'") for e in err)
    assert not (tmp_path / "out").exists()


def test_too_few_fiducials_and_a_bad_transformation_are_named(blocks, tmp_path):
    # keep 2 of photo p01's 8 fiducial rows: an affine needs 3
    d = _broken(blocks, tmp_path, lambda ls: [ls[0]] + [l for l in ls[1:] if not (l.startswith(",p01,F") and
                                                                                  l.split(",")[2] not in ("F1", "F2"))])
    with pytest.raises(BlockError) as e:
        raw.prepare(d)
    assert any("photo 'p01': 2 fiducial marks measured; a affine interior orientation needs at least 3" in p
               for p in e.value.problems)
    t = d / "block.toml"
    t.write_text(t.read_text().replace('"affine"', '"conformal"'))
    with pytest.raises(BlockError) as e:
        raw.prepare(d)
    assert any(p.startswith("block.toml:interior.transformation: 'conformal'") for p in e.value.problems)


def test_the_raw_example_prepares(tmp_path):
    ex = ROOT / "examples" / "paper-1-stereocomparator"
    image, report, summary = raw.prepare(ex)
    assert len(report) == 8 and "stereocomparator.csv" in summary
    assert all(r["rms_mm"] < 0.02 for r in report.values())
