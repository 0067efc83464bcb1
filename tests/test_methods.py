"""The paper's four methods on the same blocks: the truth at zero noise, a published
bundle result reproduced to the digits it prints, and the command line."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block, to_input_axes
from phototri.runtime.sim.simulate import simulate

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent / "phototri"
METHODS = ["developed", "classical", "bundle", "polynomial"]


def _max_error(res, truth):
    axes = res.block.options.axes
    return max(np.abs(np.array(to_input_axes(axes, res.points[p])) - truth["points"][p]).max() for p in res.points)


@pytest.mark.parametrize("method", METHODS)
@pytest.mark.parametrize("kw", [dict(preset="paper-1"),
                                dict(preset="paper-3", strips=3, models=4, axes="north-east-up",
                                     angles="omega-phi-kappa")])
def test_every_method_recovers_the_truth_without_noise(tmp_path, method, kw):
    d = tmp_path / "b"
    truth = simulate(d, seed=71, noise_mm=0.0, distortion_mm=0.0, smear_mm=0.0, **kw)
    res = pipeline.run(read_block(d), method=method)
    assert res.adjusted.converged
    assert set(res.points) == set(truth["points"])  # every point adjusted
    assert _max_error(res, truth) < 1e-6
    for p, ph in res.photos.items():
        assert np.abs(np.array(to_input_axes(res.block.options.axes, ph.centre))
                      - [truth["photos"][p][c] for c in "XYZ"]).max() < 1e-6


def test_bundle_reproduces_a_published_result_to_the_printed_digits():
    """pyBundleBlock's two-photo block (tests/data/pybundleblock/SOURCE.md): exterior
    orientation to 0.001 m and 1e-6 degree, their precisions to 0.001 m and 1 arc-second,
    the tie points and their precisions to 0.001 m, every residual to 0.0001 mm, redundancy 18."""
    d = ROOT / "tests" / "data" / "pybundleblock"
    exp = json.loads((d / "expected.json").read_text())
    res = pipeline.run(read_block(d), method="bundle")
    adj = res.adjusted
    assert adj.redundancy == exp["redundancy"]
    for p, e in exp["photos"].items():
        ph = adj.photos[p]
        for k, c in enumerate("XYZ"):
            assert round(ph.centre[k], 3) == pytest.approx(e[c][0], abs=1e-9)
            assert round(float(np.sqrt(ph.centre_cov[k, k])), 3) == pytest.approx(e[c][1], abs=1e-9)
        for k, a in enumerate(("omega_deg", "phi_deg", "kappa_deg")):
            assert round(float(np.degrees(ph.angles[k])), 6) == pytest.approx(e[a][0], abs=1e-12)
            assert round(float(np.degrees(ph.angles_sigma[k]) * 3600)) == e[a][1]
    for p, e in exp["points"].items():
        for k in range(3):
            assert round(adj.points[p][k], 3) == pytest.approx(e[k][0], abs=1e-9)
            assert round(float(np.sqrt(adj.point_cov[p][k, k])), 3) == pytest.approx(e[k][1], abs=1e-9)
    got = {(r.photo, r.point): r.v for r in adj.residuals}
    for ph, pts in exp["residuals_mm"].items():
        for p, v in pts.items():
            assert np.round(got[(ph, p)], 4) + 0.0 == pytest.approx(np.array(v) + 0.0, abs=1e-12), (ph, p)


def test_the_bundle_takes_a_photo_in_no_model_from_a_resection(tmp_path):
    """A photo in no model that sees enough points with starting values enters the bundle
    from a space resection (bundle.starts): here p06 measures what p05 does (rows without a
    model), so it comes out where p05 does."""
    import shutil

    d = tmp_path / "blk"
    shutil.copytree(ROOT / "examples" / "paper-1", d)
    (d / "photos.csv").write_text((d / "photos.csv").read_text() + "p06,1\n")
    rows = (d / "image_points.csv").read_text().splitlines()
    copied = ["," + ",".join(["p06"] + r.split(",")[2:]) for r in rows[1:] if r.split(",")[1] == "p05"]
    assert len(copied) >= 4
    (d / "image_points.csv").write_text("\n".join(rows + copied) + "\n")
    res = pipeline.run(read_block(d), method="bundle")
    assert not any("left out of the bundle" in w for w in res.warnings)
    p05, p06 = res.photos["p05"], res.photos["p06"]
    assert np.abs(p06.centre - p05.centre).max() < 1e-6
    assert np.abs(p06.angles - p05.angles).max() < 1e-9


@pytest.mark.parametrize("method", METHODS)
def test_every_method_runs_from_the_command_line_with_the_same_outputs(tmp_path, method):
    out = tmp_path / method
    r = subprocess.run([str(BIN), "adjust", str(ROOT / "examples" / "paper-1"), "-o", str(out), "--method", method],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    rep = json.loads((out / "report.json").read_text())
    assert rep["method"] == method and rep["check"]["n"] == 9
    for key in ("m_x", "m_y", "m_z", "m_z_over_H"):
        assert 0 < rep["check"][key] < 1
    assert {"points.csv", "photos.csv", "residuals.csv", "report.json", "report.md"} <= {p.name for p in out.iterdir()}
