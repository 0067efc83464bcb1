"""Weak geometry and the gross errors the pipeline meets first: a blundered common point
when the models are chained (runtime/models/start.py), near-parallel rays and badly conditioned
unknowns (runtime/quality/geometry.py). Simulated strips with fixed seeds."""

from __future__ import annotations

import re
from pathlib import Path

import numpy as np
import pytest
from phototri.runtime import cli, pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.models.formation import build_models, model_points, orient_models
from phototri.runtime.quality import geometry
from phototri.runtime.sim.simulate import simulate

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "paper-1"


@pytest.fixture(scope="module")
def strip(tmp_path_factory):
    d = tmp_path_factory.mktemp("weak") / "block"
    simulate(d, preset="paper-1", seed=4)
    return d


def copy_block(src, dst):
    dst.mkdir()
    for f in src.iterdir():
        (dst / f.name).write_bytes(f.read_bytes())
    return dst


def shift(block, model, photo, point, coord, mm):
    p = block / "image_points.csv"
    lines = p.read_text().splitlines()
    cols = lines[0].split(",")
    for i, ln in enumerate(lines[1:], 1):
        f = ln.split(",")
        if (f[cols.index("model_id")], f[cols.index("photo_id")], f[cols.index("point_id")]) == (model, photo, point):
            c = cols.index(f"{coord}_mm")
            f[c] = repr(float(f[c]) + mm)
            lines[i] = ",".join(f)
            p.write_text("\n".join(lines) + "\n")
            return
    raise AssertionError("no such row")


def test_chaining_names_a_blundered_tie_point_and_leaves_it_out(strip, tmp_path):
    block = copy_block(strip, tmp_path / "b")
    shift(block, "p02-p03", "p03", "t03", "x", 1.0)   # 1 mm: an x-parallax, invisible to the y-parallax test
    kernels = Kernels()
    _, clean, w0 = pipeline.prepare(read_block(strip), kernels)
    assert clean.warnings == [] and not any("joining models" in w for w in w0)
    _, start, warnings = pipeline.prepare(read_block(block), kernels)
    (w,) = [w for w in warnings if "joining models" in w]
    assert w.startswith("point 't03': joining models p02-p03 to models p01-p02, its position differs by ")
    assert "left out of this join" in w and start.warnings == [w]
    # left out, the blunder does not drag model p03-p04 along: its starting centre stays where the clean one is
    assert np.linalg.norm(start.centres["p05"] - clean.centres["p05"]) < 1.0


def add_far_point(block, model, depth_m):
    """A point `depth_m` below the middle of the model's base, projected exactly into both photos."""
    import json
    import sys
    sys.path.insert(0, str(Path(__file__).parent))
    from aerial import project

    truth = json.loads((block / "truth.json").read_text())
    left, right = truth["models"][model]
    S = {p: np.array([truth["photos"][p][k] for k in "XYZ"]) for p in (left, right)}
    P = 0.5 * (S[left] + S[right]) + np.array([40.0, 25.0, -depth_m])
    rows = []
    for p in (left, right):
        xy = project("aok", P, S[p], np.array(truth["photos"][p]["angles"]), 350.0)
        rows.append(f"{model},{p},far1,{float(xy[0]) + 0.01!r},{float(xy[1]) - 0.01!r}")
    with open(block / "image_points.csv", "a") as fh:
        fh.write("\n".join(rows) + "\n")


def test_a_point_at_a_great_distance_warns_its_rays_and_its_conditioning(strip, tmp_path, capsys):
    block = copy_block(strip, tmp_path / "b")
    add_far_point(block, "p02-p03", 2e5)   # 200 km below: the rays meet at 0.03 degrees
    assert cli.main(["adjust", str(block), "-o", str(tmp_path / "out"), "--no-figures"]) == 0
    err = capsys.readouterr().err
    ray = re.search(r"warning: model 'p02-p03': point 'far1': its two rays meet at (\S+) degrees \(below 1\)", err)
    assert ray and 0.01 < float(ray.group(1)) < 0.05
    cond = re.search(r"warning: point 'far1': badly determined, .* \(ratio (\d+), above 100; weakest direction "
                     r"\([-+]0\.00, [-+]0\.00, \+1\.00\)", err)
    assert cond and int(cond.group(1)) > 100
    report = (tmp_path / "out" / "report.md").read_text()
    assert "point 'far1': its two rays meet at" in report and "point 'far1': badly determined" in report
    # only the far point is weak
    assert len(re.findall(r"rays meet at|badly determined", err)) == 2


def test_the_bundle_names_the_far_point_whether_or_not_it_converges(strip, tmp_path, capsys):
    """Today the bundle does not converge on it (its tolerance is in metres on the ground):
    then the failure repeats the weak-ray warning, since warnings are printed only after a run."""
    block = copy_block(strip, tmp_path / "b")
    add_far_point(block, "p02-p03", 2e5)
    code = cli.main(["adjust", str(block), "-o", str(tmp_path / "out"), "--method", "bundle", "--no-figures"])
    err = capsys.readouterr().err
    ray = "model 'p02-p03': point 'far1': its two rays meet at"
    if code == 1:
        assert "did not converge" in err and f"; weak geometry: {ray}" in err
        assert not (tmp_path / "out").exists()
    else:
        assert code == 0 and f"warning: {ray}" in err


@pytest.mark.parametrize("where", ["parallel", "along the base"])
def test_a_point_without_intersection_is_refused(where):
    block = read_block(EXAMPLE)
    kernels = Kernels()
    models, _ = build_models(block)
    orient_models(models, block, kernels)
    m, f = models[1], block.camera.f_mm
    T = {x.id: model_points(x, x.obs, f, kernels)[0] for x in models}
    assert geometry.ray_warnings(models, T, f) == []
    r = m.ro.M_right.T @ np.array([m.obs[3, 0], m.obs[3, 1], -f]) if where == "parallel" else m.ro.base
    if where == "along the base":
        m.obs[3, :2] = -f * r[:2] / r[2]
        r = m.ro.M_right.T @ r
    m.obs[3, 2:] = -f * r[:2] / r[2]
    T[m.id] = model_points(m, m.obs, f, kernels)[0]
    with pytest.raises(geometry.GeometryError) as e:
        geometry.ray_warnings(models, T, f)
    assert str(e.value).startswith(f"model '{m.id}': point '{m.points[3]}' has no intersection: its two rays are "
                                   "parallel or along the base")


def test_ray_warnings_come_model_by_model_and_weakest_first(monkeypatch):
    """Every ray pair counted weak (min_angle 90 degrees), at most 5 listed a model: each
    model's warnings in the models' order, its weakest 5 points by angle, then the count of
    the rest; each angle as computed here, by arccos, from the model's own relative
    orientation."""
    block = read_block(EXAMPLE)
    kernels = Kernels()
    models, _ = build_models(block)
    orient_models(models, block, kernels)
    f = block.camera.f_mm
    T = {m.id: model_points(m, m.obs, f, kernels)[0] for m in models}
    monkeypatch.setattr(geometry, "MAX_RAY_WARNINGS", 5)
    lines = geometry.ray_warnings(models, T, f, min_angle=90.0)
    at = 0
    assert len(models) > 1
    for m in models:
        n = len(m.points)
        assert n > 5  # so that the count line is checked too
        mine = lines[at:at + 6]
        at += len(mine)
        assert mine[-1] == f"model '{m.id}': {n - 5} more points with rays meeting at less than 90 degrees"
        got = []
        for line in mine[:-1]:
            hit = re.match(rf"model '{re.escape(m.id)}': point '([^']+)': {geometry.WEAK_RAYS} ([0-9.]+) degrees", line)
            assert hit, line
            i = m.points.index(hit.group(1))
            r1 = np.array([m.obs[i, 0], m.obs[i, 1], -f])
            r2 = m.ro.M_right @ np.array([m.obs[i, 2], m.obs[i, 3], -f])
            want = np.degrees(np.arccos(abs(r1 @ r2) / np.linalg.norm(r1) / np.linalg.norm(r2)))
            assert abs(float(hit.group(2)) - want) <= 0.006
            got.append(want)
        assert got == sorted(got)
        others = [i for i in range(n) if m.points[i] not in {ln.split("'")[3] for ln in mine[:-1]}]
        assert len(others) == n - 5
    assert at == len(lines)


def with_roles(src, dst, roles):
    copy_block(src, dst)
    p = dst / "ground_points.csv"
    lines = p.read_text().splitlines()
    for i, ln in enumerate(lines[1:], 1):
        f = ln.split(",")
        f[6] = roles.get(f[0], f[6])
        lines[i] = ",".join(f)
    p.write_text("\n".join(lines) + "\n")
    return dst


@pytest.mark.parametrize("method", ["developed", "bundle"])
def test_almost_collinear_control_is_named_as_a_badly_conditioned_system(method, tmp_path):
    """Full control c01, c03, c05 along one side of the strip and k06 55 m off their line
    over 1.4 km: the block can almost roll about that line."""
    block = with_roles(EXAMPLE, tmp_path / "b", {"c02": "check", "c04": "check", "c06": "check", "k06": "control"})
    good = pipeline.run(read_block(EXAMPLE), method=method)
    assert not [w for w in good.warnings if "badly" in w]
    assert good.geometry["system"]["condition"] < geometry.MAX_CORRELATION_CONDITION
    res = pipeline.run(read_block(block), method=method)
    (w,) = [w for w in res.warnings if "badly" in w]
    m = re.match(r"the normal system is badly conditioned: the correlation matrix of the unknowns has condition "
                 r"number (\S+) \(above 1e\+06\); its weakest combination is mostly (.*)$", w)
    assert m and float(m.group(1)) > geometry.MAX_CORRELATION_CONDITION
    assert "omega" in m.group(2).split(",")[0]   # rolling about the line along the strip
