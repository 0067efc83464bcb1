"""Gross errors: redundancy numbers, the w-test and the tau-test, data snooping, the Danish method and the
relative orientation's early warning, on a simulated strip with one blunder (fixed seeds;
the Monte Carlo is bench/reliability.py, docs/reliability.md)."""

from __future__ import annotations

import csv
import json
from dataclasses import replace

import numpy as np
import pytest
from phototri.runtime import cli, pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.quality.reliability import CRITICAL_W, critical_value
from phototri.runtime.quality.reliability import tested as w_tested
from phototri.runtime.quality.stats import beta_cdf, tau_critical
from phototri.runtime.sim.simulate import simulate


@pytest.fixture(scope="module")
def strip(tmp_path_factory):
    d = tmp_path_factory.mktemp("rel") / "block"
    simulate(d, preset="paper-1", seed=2, distortion_mm=0.0, smear_mm=0.0)
    return d


def blunder(src, dst, point, photo, coord, k_sigma, sigma=0.005):
    """Copy a block with k_sigma added to one image coordinate; returns the row's line number."""
    dst.mkdir()
    for f in src.iterdir():
        (dst / f.name).write_bytes(f.read_bytes())
    lines = (dst / "image_points.csv").read_text().splitlines()
    cols = lines[0].split(",")
    for i, ln in enumerate(lines[1:], 2):
        f = ln.split(",")
        if f[cols.index("point_id")] == point and f[cols.index("photo_id")] == photo:
            c = cols.index(f"{coord}_mm")
            f[c] = repr(float(f[c]) + k_sigma * sigma)
            lines[i - 1] = ",".join(f)
            (dst / "image_points.csv").write_text("\n".join(lines) + "\n")
            return i
    raise AssertionError("no such row")


@pytest.mark.parametrize("method", ["developed", "bundle"])
def test_redundancy_numbers_add_up_to_the_redundancy(strip, method):
    res = pipeline.run(read_block(strip), method=method)
    r = sum(float(np.sum(x.r)) for x in res.adjusted.residuals)
    assert abs(r - res.adjusted.redundancy) < 0.05 * res.adjusted.redundancy ** 0.5
    assert all(np.all((x.r >= 0) & (x.r <= 1)) for x in res.adjusted.residuals)


def test_bundle_names_a_30_sigma_blunder_and_snooping_removes_it(strip, tmp_path, capsys):
    block = tmp_path / "b"
    line = blunder(strip, block, "t02", "p02", "y", 30)
    assert cli.main(["adjust", str(block), "-o", str(tmp_path / "plain"), "--method", "bundle"]) == 0
    rep = json.loads((tmp_path / "plain" / "report.json").read_text())
    worst = rep["reliability"]["w_test"]["failed"][0]
    assert (worst["photo"], worst["point"], worst["coordinate"]) == ("p02", "t02", "y")
    assert abs(worst["w"]) > 10
    rows = list(csv.DictReader(open(tmp_path / "plain" / "residuals.csv")))
    flagged = {(r["photo_id"], r["point_id"]) for r in rows if r["w_test_failed"] == "1"}
    worst_row = max(rows, key=lambda r: max(abs(float(r["w_x"] or 0)), abs(float(r["w_y"] or 0))))
    assert ("p02", "t02") in flagged and (worst_row["photo_id"], worst_row["point_id"]) == ("p02", "t02")
    assert "| p02 | t02 |" in (tmp_path / "plain" / "report.md").read_text()

    assert cli.main(["adjust", str(block), "-o", str(tmp_path / "snoop"), "--method", "bundle", "--snoop"]) == 0
    rep = json.loads((tmp_path / "snoop" / "report.json").read_text())
    removed = rep["reliability"]["snooping"]["entries"]
    assert [(e["photo"], e["point"], e["line"]) for e in removed] == [("p02", "t02", line)]
    assert rep["reliability"]["w_test"]["failed"] == []
    assert f"removed image_points.csv line {line}" in (tmp_path / "snoop" / "report.md").read_text()
    # the re-adjustment without the blunder is the adjustment of the clean block without that row
    clean = pipeline.run(read_block(strip), method="bundle")
    assert rep["sigma0"] == pytest.approx(clean.adjusted.sigma0, rel=0.1)


def test_the_danish_method_down_weights_the_blunder(strip, tmp_path):
    block = tmp_path / "b"
    blunder(strip, block, "t02", "p02", "y", 30)
    assert cli.main(["adjust", str(block), "-o", str(tmp_path / "out"), "--method", "bundle", "--robust"]) == 0
    rep = json.loads((tmp_path / "out" / "report.json").read_text())
    entries = rep["reliability"]["snooping"]["entries"]
    worst = min(entries, key=lambda e: e["weight_factor"])
    assert (worst["photo"], worst["point"], worst["coordinate"]) == ("p02", "t02", "y")
    assert worst["weight_factor"] < 1e-3
    assert all(e["weight_factor"] > 1e-2 for e in entries if e is not worst)
    clean = pipeline.run(read_block(strip), method="bundle")
    pts = list(csv.DictReader(open(tmp_path / "out" / "points.csv")))
    t02 = next(p for p in pts if p["point_id"] == "t02")
    assert np.allclose([float(t02[c]) for c in "XYZ"], clean.adjusted.points["t02"], atol=0.05)


def test_developed_w_test_names_a_blunder_on_a_tie_point(strip):
    b = read_block(strip)
    i = next(k for k, o in enumerate(b.observations) if o.point == "t02" and o.photo == "p02")
    obs = list(b.observations)
    obs[i] = replace(obs[i], x=obs[i].x + 40 * 0.005)
    res = pipeline.run(replace(b, observations=obs, warnings=[]), method="developed")
    worst = max(w_tested(res), key=lambda t: abs(t["w"]))
    assert res.adjusted.outlier_test == "tau"
    assert (worst["photo"], worst["point"]) == ("p02", "t02") and abs(worst["w"]) > critical_value(res.adjusted)


@pytest.mark.parametrize("f, t", [(10, 4.781), (26, 3.725), (61, 3.460)])
def test_tau_critical_value_follows_from_students_t(f, t):
    """tau = sqrt(f) t / sqrt(f - 1 + t^2) with t ~ Student(f - 1): the tabulated two-sided
    0.1 % points of t give the tau test's critical values, and large f gives the normal's."""
    assert abs(tau_critical(f, 0.001) - np.sqrt(f) * t / np.sqrt(f - 1 + t * t)) < 2e-3
    assert abs(tau_critical(10**6, 0.001) - CRITICAL_W) < 1e-3
    x = 0.3  # I_x(2, 3) in closed form
    assert abs(beta_cdf(x, 2, 3) - (1 - (1 - x) ** 4 - 4 * x * (1 - x) ** 3)) < 1e-14


def test_developed_tau_test_keeps_its_false_alarms_near_the_nominal_level(tmp_path):
    """On clean blocks the developed method's sigma0_hat is about 1.4 (the relative
    orientations are held exact), so Baarda's w-test on its a-priori sigmas flags about 2 %
    of the coordinates (20 times alpha0 = 0.1 %); Pope's tau-test, on sigma0_hat, does not.
    Ten blocks of 66 tested coordinates: about 16 false alarms expected from the w-test, below 1
    from the tau-test (docs/reliability.md has the 200-block figures)."""
    n = tau_alarms = w_alarms = 0
    for seed in range(1, 11):
        d = tmp_path / f"b{seed}"
        simulate(d, preset="paper-1", seed=seed, distortion_mm=0.0, smear_mm=0.0)
        res = pipeline.run(read_block(d), method="developed")
        rows = w_tested(res)
        n += len(rows)
        tau_alarms += sum(abs(t["w"]) > critical_value(res.adjusted) for t in rows)
        w_alarms += sum(abs(t["w"]) * res.adjusted.sigma0 > CRITICAL_W for t in rows)
    assert n > 500
    assert w_alarms >= 8
    assert tau_alarms <= 3


def test_relative_orientation_names_a_y_parallax_blunder(strip):
    b = read_block(strip)
    i = next(k for k, o in enumerate(b.observations) if o.point == "m02")
    o = b.observations[i]
    obs = list(b.observations)
    obs[i] = replace(o, y=o.y + 30 * 0.005)
    res = pipeline.run(replace(b, observations=obs, warnings=[]), method="developed")
    hits = [w for w in res.warnings if "after relative orientation" in w]
    assert len(hits) == 1 and f"model '{o.model}': point 'm02'" in hits[0]
    clean = pipeline.run(b, method="developed")
    assert not [w for w in clean.warnings if "after relative orientation" in w]


def test_a_blunder_in_the_x_parallax_of_a_two_ray_point_is_invisible(strip):
    """Why no test reaches 95 % over all random coordinates of the paper's geometry
    (docs/reliability.md): the x coordinate of a point on two rays has a redundancy number
    near 0. A 50 sigma blunder there moves the point's height by metres and leaves its own
    residual where it was: the block absorbs it, whatever the test."""
    b = read_block(strip)
    rays = {}
    for o in b.observations:
        rays.setdefault(o.point, []).append(o)
    p = next(p for p, os in sorted(rays.items()) if len(os) == 2 and p not in b.control())
    i = b.observations.index(rays[p][0])
    clean = pipeline.run(b, method="bundle")
    obs = list(b.observations)
    obs[i] = replace(obs[i], x=obs[i].x + 50 * 0.005)
    bad = pipeline.run(replace(b, observations=obs, warnings=[]), method="bundle")
    own = [next(r for r in res.adjusted.residuals if (r.photo, r.point) == (obs[i].photo, p))
           for res in (clean, bad)]
    assert own[0].r[0] < 1e-3
    assert abs(own[1].v[0] - own[0].v[0]) < 0.01 * 50 * 0.005
    assert abs(bad.adjusted.points[p][2] - clean.adjusted.points[p][2]) > 1.0
