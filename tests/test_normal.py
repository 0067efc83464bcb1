"""The normal-equation route of the bordered system (runtime/solve/normal.py) against dense
linear algebra of the whole bordered matrix, on the bundle's own systems: with fixed
control (constraints), weighted control, GNSS-observed centres with per-strip offsets and
a distance (camera-only observation groups), and the self-calibrating bundle's (camera
columns by index arrays); what it does not cover; a system without
datum found singular; and the weights recomputed when the covariances change."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.sim.navigation import GnssSim
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve import gauss_helmert as GH
from phototri.runtime.solve import normal
from phototri.runtime.solve.gauss_helmert import Batch
from phototri.runtime.solve.normal import NormalSchur
from phototri.runtime.solve.schur import NotCovered

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module", params=["per-model rows", "shared rows"])
def systems(tmp_path_factory, request):
    """The bundle's last system (its GaussHelmert and batches) on a 2 x 3 block with GNSS, one
    control point weighted and a distance; the developed method's. With image rows per model
    (a photo measures a point once in each of its models: N_pc summed) and shared between the
    models (once a photo: N_pc written, NormalSchur.pc_written)."""
    d = tmp_path_factory.mktemp("normal") / "blk"
    simulate(d, preset="paper-1", strips=2, models=3, seed=7, gnss=GnssSim(drift_m=0.01),
             shared_rows=request.param == "shared rows")
    lines = (d / "ground_points.csv").read_text().splitlines()
    head = lines[0].split(",")
    rows = [r.split(",") for r in lines[1:]]
    control = [r for r in rows if r[head.index("role")] == "control"]
    control[0][head.index("sigma_xy")], control[0][head.index("sigma_z")] = "0.05", "0.08"
    (d / "ground_points.csv").write_text("\n".join([lines[0]] + [",".join(r) for r in rows]) + "\n")
    a, b = [r for r in rows if r[head.index("role")] == "check"][:2]
    dist = float(np.linalg.norm([float(a[i]) - float(b[i]) for i in (1, 2, 3)]))
    (d / "distances.csv").write_text(f"point_a,point_b,distance_m,sigma_m\n{a[0]},{b[0]},{dist + 0.01:.4f},0.02\n")
    got = {"rows": request.param}
    got.update(_record(read_block(d), ("bundle", "developed")))
    return got


@pytest.fixture(scope="module")
def calibrating():
    """The self-calibrating bundle's last system on examples/paper-1-self-calibration: its
    image groups' camera columns (the photo's and its camera's calibration) are no run of
    positions, so that the route takes them by index arrays, not slices."""
    got = _record(read_block(ROOT / "examples" / "paper-1-self-calibration"), ("bundle",))
    kinds = got["bundle"][0].schur.kinds
    assert any(isinstance(kd.sc, np.ndarray) for kd in kinds)
    return got


def _record(block, methods) -> dict:
    """Each method's last GaussHelmert and batches, and the points it eliminates."""
    got = {}
    orig, orig_init = GH.GaussHelmert.solve, GH.GaussHelmert.__init__

    def keep(self, batches):
        out = orig(self, batches)
        got[method] = (self, batches)
        return out

    def init(self, batches, n_unknown, points=None):
        orig_init(self, batches, n_unknown, points)
        got.setdefault(method + " points", points)

    mp = pytest.MonkeyPatch()
    mp.setattr(GH.GaussHelmert, "solve", keep)
    mp.setattr(GH.GaussHelmert, "__init__", init)
    for method in methods:
        pipeline.run(block, method=method)
    mp.undo()
    return got


def _dense(gh, batches):
    gh._set_kkt(batches)
    return np.array(gh.kkt.matrix.full())


def test_the_bundle_takes_the_route_with_every_kind_of_group(systems):
    gh, bs = systems["bundle"]
    ns = gh.schur
    assert type(ns) is NormalSchur
    assert ns.pc_written == (systems["rows"] == "shared rows")
    assert ns.bound and len(ns.free) < ns.n_pt          # fixed control: constraints on points
    weighted = [kd for kd in ns.kinds if len(kd.ip) == 1]   # a control coordinate observed
    camera_only = [kd for kd in ns.kinds if not len(kd.ip)]  # GNSS centres, offsets, the distance
    assert weighted and camera_only


def test_solve_is_the_bordered_matrix_inverse_applied(systems, calibrating):
    _check_solve(*systems["bundle"])
    _check_solve(*calibrating["bundle"])


def _check_solve(gh, bs):
    gh.schur.factor(bs)
    M = _dense(gh, bs)
    rng = np.random.default_rng(2)
    for _ in range(3):
        rhs = rng.normal(size=M.shape[0])
        ref = np.linalg.solve(M, rhs)
        assert np.abs(gh.schur.solve(rhs) - ref).max() <= 1e-8 * np.abs(ref).max()


def test_in_bands_of_few_points(systems, monkeypatch):
    """The rank update and the points' cofactors band by band (normal._bands), here bands
    of three points, each over the camera columns its points reach: the same solve and
    cofactors as the dense inverse, where the bands do reach fewer than all columns."""
    gh, bs = systems["bundle"]
    monkeypatch.setattr(normal, "BAND_POINTS", 3)
    ns = NormalSchur(bs, gh.n_unknown, gh.offsets, gh.n_cond, gh.schur.pstart)
    assert len(ns.bands) >= ns.n_pt // 3
    assert sorted(np.concatenate([pts for pts, _, _ in ns.bands])) == list(range(ns.n_pt))
    assert min(b - a for _, a, b in ns.bands) < ns.n_cam
    monkeypatch.setattr(gh, "schur", ns)
    _check_solve(gh, bs)
    _check_cofactors(gh, bs)


def test_cofactors_are_the_dense_inverse(systems, calibrating):
    """Photo, point and mixed blocks, q_vv of every observation batch and the full Q_uu
    against -M^-1 and S A^T (M^-1)_KK A S of the dense bordered matrix."""
    _check_cofactors(*systems["bundle"])
    _check_cofactors(*calibrating["bundle"])


def _check_cofactors(gh, bs):
    ns = gh.schur
    ns.factor(bs)
    Minv = np.linalg.inv(_dense(gh, bs))
    nc = gh.n_cond
    Quu = -Minv[nc:, nc:]
    p0 = int(ns.pstart[0])
    cam = [int(c) for c in ns.cam_cols[:6]]
    groups = {"photo": cam, "point": [p0, p0 + 1, p0 + 2], "mixed": [p0 + 2, cam[0], p0]}
    qvv_batches = {i for i, b in enumerate(bs) if b.A is not None}
    blocks, qvv, full_q = ns.cofactors(bs, groups, qvv_batches, True)
    for key, cols in groups.items():
        ref = Quu[np.ix_(cols, cols)]
        assert np.abs(blocks[key] - ref).max() <= 1e-8 * np.abs(ref).max(), key
    assert np.abs(full_q - Quu).max() <= 1e-8 * np.abs(Quu).max()
    # without the full Q_uu and the mixed group: Z N_red^-1 over the bands' columns only
    alone = {k: v for k, v in groups.items() if k != "mixed"}
    blocks, qvv_alone, full_q = ns.cofactors(bs, alone, qvv_batches, False)
    assert full_q is None
    for key, cols in alone.items():
        ref = Quu[np.ix_(cols, cols)]
        assert np.abs(blocks[key] - ref).max() <= 1e-8 * np.abs(ref).max(), key
    for i in qvv_batches:
        assert np.abs(qvv_alone[i] - qvv[i]).max() <= 1e-10 * max(np.abs(qvv[i]).max(), 1e-300), i
    for i in qvv_batches:
        b, r0 = bs[i], gh.offsets[i]
        K = Minv[r0:r0 + b.n * b.k, r0:r0 + b.n * b.k]
        Qkk = np.stack([K[g * b.k:(g + 1) * b.k, g * b.k:(g + 1) * b.k] for g in range(b.n)])
        SA = b.S @ np.swapaxes(b.A, 1, 2)
        ref = np.einsum("nik,nkl,nil->ni", SA, Qkk, SA)
        assert np.abs(qvv[i] - ref).max() <= 1e-8 * max(np.abs(ref).max(), 1e-300), i


def test_changed_covariances_are_weighed_anew(systems):
    """The weights are kept while the batches' Q arrays are the same objects; new ones (here
    every observation's covariance four times larger) are inverted again."""
    gh, bs = systems["bundle"]
    ns = gh.schur
    ns.factor(bs)
    rhs = np.random.default_rng(3).normal(size=gh.n_cond + gh.n_unknown)
    before = ns.solve(rhs)
    scaled = [b if b.A is None else Batch(b.cols, b.B, b.W, b.A, 4.0 * b.S) for b in bs]
    ns.factor(scaled)
    ref = np.linalg.solve(_dense(gh, scaled), rhs)
    after = ns.solve(rhs)
    assert np.abs(after - ref).max() <= 1e-8 * np.abs(ref).max()
    assert np.abs(after - before).max() > 1e-3 * np.abs(ref).max()


def test_without_datum_the_system_is_singular(systems):
    """The bundle's system without its control (fixed and weighted) has a seven-parameter
    datum defect, which the reduced camera system's condition test finds."""
    gh, bs = systems["bundle"]
    ns = gh.schur
    ctrl = [i for i, b in enumerate(bs) if b.k == 1 and any(len(kd.ip) == 1 and kd.batch == i for kd in ns.kinds)]
    assert len(ctrl) == 1
    keep = [b for i, b in enumerate(bs) if i != ctrl[0]]
    offsets = list(np.cumsum([0] + [b.n * b.k for b in keep])[:-1])
    free = NormalSchur(keep, gh.n_unknown, offsets, sum(b.n * b.k for b in keep), ns.pstart)
    with pytest.raises(np.linalg.LinAlgError):
        free.factor(keep)


def test_what_it_does_not_cover(systems, monkeypatch):
    """The developed method's projection-centre constraints (camera unknowns only), a reduced
    camera system beyond DENSE_CAMERA_VARIABLES and one whose dense route would cost more than
    DENSE_WORK_RATIO times the point elimination's blocks go to the point elimination."""
    gh, bs = systems["developed"]
    with pytest.raises(NotCovered, match="constraint on camera"):
        NormalSchur(bs, gh.n_unknown, gh.offsets, gh.n_cond, systems["developed points"])
    gh, bs = systems["bundle"]
    args = (bs, gh.n_unknown, gh.offsets, gh.n_cond, gh.schur.pstart)
    monkeypatch.setattr(normal, "DENSE_CAMERA_VARIABLES", len(gh.schur.cam_cols) - 1)
    with pytest.raises(NotCovered, match="too large"):
        NormalSchur(*args)
    monkeypatch.setattr(normal, "DENSE_CAMERA_VARIABLES", len(gh.schur.cam_cols))
    NormalSchur(*args)
    # the work ratio: this block's dense route is some times the point elimination's blocks
    ratio = gh.schur.work_ratio
    assert 1 < ratio < normal.DENSE_WORK_RATIO
    monkeypatch.setattr(normal, "DENSE_WORK_RATIO", 0.99 * ratio)
    with pytest.raises(NotCovered, match="sparse reduced camera system"):
        NormalSchur(*args)
