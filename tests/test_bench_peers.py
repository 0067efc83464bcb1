"""The bundle peers of bench/adjust.py solve phototri's bundle problem, not a neighbour of
it: on the bundled 4-model block scipy's least_squares and COLMAP's bundle adjuster land
on phototri's adjusted points. A wrong convention (COLMAP's y down, z forward, pixels; the
rotation's transpose; the principal point's sign) moves points by metres, a wrong weight
or control treatment by millimetres. Skipped without the bench extra (scipy, pycolmap)."""

from __future__ import annotations

import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT / "bench"))


@pytest.fixture(scope="module")
def block_and_problem():
    import peers
    from phototri.runtime import pipeline
    from phototri.runtime.io.block import read_block
    from phototri.runtime.kernels.evaluate import Kernels

    block = read_block(ROOT / "examples" / "paper-1")
    kernels = Kernels()
    res = pipeline.run(block, method="bundle", kernels=kernels, full_correlation=False)
    models, start, _ = pipeline.prepare(block, kernels)
    return res, peers.bundle_problem(block, models, start, kernels)


def _worst(points, res):
    assert set(points) == set(res.points)
    return max(float(np.abs(points[p] - res.points[p]).max()) for p in points)


def test_problem_starts_away_from_the_solution(block_and_problem):
    """The agreement below means something only if the peers had to move the points."""
    res, pb = block_and_problem
    start = {p: pb.xyz[i] + pb.offset for i, p in enumerate(pb.points)}
    assert _worst(start, res) > 0.01


@pytest.mark.parametrize("analytic", [False, True])
def test_scipy_least_squares_matches_bundle(block_and_problem, analytic):
    pytest.importorskip("scipy")
    import peers
    res, pb = block_and_problem
    points, info = peers.scipy_bundle(pb, analytic=analytic)
    assert info["success"]
    assert _worst(points, res) < 1e-5
    assert info["sigma0"] == pytest.approx(res.adjusted.sigma0, rel=1e-6)


def test_colmap_bundle_adjuster_matches_bundle(block_and_problem):
    pytest.importorskip("pycolmap")
    import peers
    res, pb = block_and_problem
    points, info = peers.colmap_bundle(pb)
    assert info["converged"], info["message"]
    assert _worst(points, res) < 1e-5
    assert info["sigma0"] == pytest.approx(res.adjusted.sigma0, rel=1e-6)


def test_colmap_height_only_control_matches_scipy(block_and_problem):
    """Height-only control (Z fixed, X and Y free) has no COLMAP config entry; it enters as
    a fixed virtual camera per point. With two full control points turned height-only, the
    COLMAP answer is scipy's, which takes the fixed Z exactly (X, Y as unknowns)."""
    pytest.importorskip("pycolmap")
    pytest.importorskip("scipy")
    import copy

    import peers
    _, pb = block_and_problem
    pb = copy.deepcopy(pb)
    full = np.flatnonzero(pb.fixed.all(axis=1))[:2]
    pb.fixed[full, :2] = False
    assert len(pb.height_only) == 2
    ref, _ = peers.scipy_bundle(pb, analytic=True)
    points, info = peers.colmap_bundle(pb)
    assert info["converged"], info["message"]
    for j in full:  # the heights held
        p = pb.points[j]
        assert abs(points[p][2] - (pb.xyz[j, 2] + pb.offset[2])) < 1e-4
    assert max(float(np.abs(points[p] - ref[p]).max()) for p in points) < 1e-5
