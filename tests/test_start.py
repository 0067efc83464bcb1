"""Starting values (runtime/models/start.py): the adjustment of independent models that places
every model, its sparse reduced least squares, and the error against the simulated truth
along a long strip, where joining the models and one similarity onto the control drifted."""

from __future__ import annotations

import json

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.models import start
from phototri.runtime.sim.simulate import simulate


def test_reduced_least_squares_is_the_full_least_squares():
    """Eliminating the points changes nothing: the models' parameters equal those of the
    full least squares over parameters and free point coordinates, fixed ones given."""
    rng = np.random.default_rng(3)
    n_models, n_par, n_unknown = 6, 3, 14
    model, unknown = [], []
    for u in range(n_unknown):  # every unknown in 1 to 3 models, no model twice
        for m in rng.choice(n_models, size=rng.integers(1, 4), replace=False):
            model.append(m)
            unknown.append(u)
    for m in range(n_models):  # fixed rows: two per model
        model += [m, m]
        unknown += [-1, -1]
    model, unknown = np.array(model), np.array(unknown)
    n = len(model)
    a, c, value = rng.normal(size=(n, n_par)), rng.normal(size=n), rng.normal(size=n)
    p = start._Reduced(model, unknown, n_models, n_par).solve(a, c, value)
    # full: r = a . p_m + c - X_u (free) or - value (fixed), minimised over p and X
    J = np.zeros((n, n_models * n_par + n_unknown))
    for i in range(n):
        J[i, model[i] * n_par:(model[i] + 1) * n_par] = a[i]
        if unknown[i] >= 0:
            J[i, n_models * n_par + unknown[i]] = -1.0
    rhs = -(c - np.where(unknown < 0, value, 0.0))
    full = np.linalg.lstsq(J, rhs, rcond=None)[0][:n_models * n_par].reshape(n_models, n_par)
    assert np.abs(p - full).max() < 1e-10 * max(1.0, np.abs(full).max())


def _strip(n_models, rng, tilt):
    """Exact model coordinates of a strip: 3 points across each station, 2 between, the
    projection centres H above the stations; each model in its own frame (any kappa,
    tilts up to `tilt` rad, scale about photo scale). Returns rows and the ground truth."""
    B, W, H = 900.0, 1000.0, 1700.0
    ground: dict = {}
    for j in range(n_models + 1):
        for i, y in enumerate((-W, 0.0, W)):
            ground[("pt", f"s{j}_{i}")] = np.array([j * B + rng.normal(0, 20), y + rng.normal(0, 20), rng.normal(150, 30)])
        ground[("ph", f"c{j}")] = np.array([j * B, 0.0, H])
    rm, keys, xs, sims = [], [], [], []
    for m in range(n_models):
        for i, y in enumerate((-W / 2, W / 2)):
            ground[("pt", f"m{m}_{i}")] = np.array([(m + 0.5) * B, y, rng.normal(150, 30)])
        mk = [("ph", f"c{m}"), ("ph", f"c{m + 1}")] + [("pt", f"s{j}_{i}") for j in (m, m + 1) for i in range(3)] \
            + [("pt", f"m{m}_{i}") for i in range(2)]
        w = np.array([*rng.uniform(-tilt, tilt, 2), rng.uniform(-np.pi, np.pi)])
        R = start._rotation(w[None])[0]
        s = 1.0 / rng.uniform(4000, 6000)
        for k in mk:
            rm.append(m)
            keys.append(k)
            xs.append(s * R.T @ (ground[k] - ground[("ph", f"c{m}")]))
    return np.array(rm), keys, np.array(xs), ground


@pytest.mark.parametrize("tilt", [0.0, 0.03, 0.2, 0.4])
def test_adjusted_models_recover_exact_models_whatever_their_kappa_and_tilt(tilt, monkeypatch):
    """Error-free models of a 12-model strip, each in a frame turned by any kappa and tilted
    up to 0.4 rad (23 degrees), control at both ends (full) and heights in the middle:
    iterated to convergence every model lands on the truth; with the default stopping rule
    (second-order remainder below REMAINDER of a model's extent, here at most ~2000 m)
    within REMAINDER x 2000 m of it."""
    rng = np.random.default_rng(7)
    rm, keys, xs, ground = _strip(12, rng, tilt)
    control = {k[1]: ground[k].copy() for k in ground if k[0] == "pt" and k[1].split("_")[0] in ("s0", "s12")}
    for k in ("s6_0", "s6_2"):
        control[k] = np.array([np.nan, np.nan, ground[("pt", k)][2]])
    models = [type("Model", (), {"id": str(m)}) for m in range(12)]
    want = np.array([ground[k] for k in keys])
    for remainder, bound in ((start.REMAINDER, start.REMAINDER * 2000.0), (1e-12, 1e-6)):
        monkeypatch.setattr(start, "REMAINDER", remainder)
        R, scale, shift = start._adjust_models(models, rm, keys, xs, control, {}, 1.0)
        got = shift[rm] + scale[rm, None] * np.einsum("nij,nj->ni", R[rm], xs)
        assert np.abs(got - want).max() < bound, remainder
        assert np.allclose(np.einsum("nji,njk->nik", R, R), np.eye(3), atol=1e-12)


@pytest.fixture(scope="module")
def long_strip(tmp_path_factory):
    d = tmp_path_factory.mktemp("start") / "strip"
    simulate(d, preset="paper-1", strips=1, models=40, seed=1, control_every=4)
    return d


def test_starting_values_along_a_40_model_strip_are_within_metres_of_the_truth(long_strip):
    """paper-1 (H = 1700 m), 40 models, full control on both strip edges every 4 stations.
    Joining the models one similarity at a time and bringing the strip onto the control by
    one more similarity gave 16.4 m median and 30.2 m largest point error, 30.2 m at the
    projection centres (measured before this adjustment replaced it); the adjustment of the
    models gives 0.22 m, 1.00 m and 4.2 m."""
    _, st, _ = pipeline.prepare(read_block(long_strip), Kernels())
    truth = json.loads((long_strip / "truth.json").read_text())
    e = np.array([np.abs(st.points[p] - truth["points"][p]).max() for p in st.points])
    c = np.array([np.abs(st.centres[p] - [truth["photos"][p][k] for k in "XYZ"]).max() for p in st.centres])
    assert np.median(e) < 1.0 and e.max() < 3.0 and c.max() < 10.0


def test_a_block_with_height_chains_is_adjusted_from_the_command_line(tmp_path):
    """Height-only control (chains between the strips) passes validation, enters the
    starting values and the adjustment (the check whether the height control lies on a
    line used to fail on a point without X, Y)."""
    import subprocess
    import sys
    from pathlib import Path

    d = tmp_path / "block"
    simulate(d, preset="paper-1", strips=2, models=8, seed=2, control_every=4, height_chains=True)
    rows = (d / "ground_points.csv").read_text().splitlines()
    assert any(",,," in r and r.endswith(",control") for r in rows)  # height-only control points
    bin_ = Path(sys.executable).parent / "phototri"
    r = subprocess.run([str(bin_), "adjust", str(d), "-o", str(tmp_path / "out"), "--no-figures", "--quiet"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert json.loads((tmp_path / "out" / "report.json").read_text())["converged"]
