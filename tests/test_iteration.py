"""The one iteration driver (runtime/solve/iteration.py): its record in stated units for
every method, its stopping rule and its divergence detection."""

from __future__ import annotations

import dataclasses
import json

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.errors import AdjustmentError
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.methods import registry
from phototri.runtime.methods.interface import Problem
from phototri.runtime.report import output
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve.iteration import Quantity, Step, iterate

SHIFT_M = 50.0
ITERATED = [name for name, m in registry.METHODS.items() if m.iterated]


@pytest.fixture(scope="module")
def prepared(tmp_path_factory):
    d = tmp_path_factory.mktemp("iter") / "b"
    simulate(d, preset="paper-1", seed=5, noise_mm=0.0, distortion_mm=0.0, smear_mm=0.0)
    block = read_block(d)
    kernels = Kernels()
    models, start, _ = pipeline.prepare(block, kernels)
    return block, kernels, models, start


@pytest.mark.parametrize("name", ITERATED)
def test_every_method_records_the_change_of_the_ground_coordinates_in_metres(prepared, name):
    """Error-free data, one tie point's starting height 50 m off: the first iteration moves
    that point back by 50 m and the others by little, so its record's largest change in Z
    is 50 m (not 0.05, as a record in mm would read) and its RMS in Z 50 m / sqrt(points)."""
    block, kernels, models, start = prepared
    tie = next(p for p in sorted(start.points) if p not in block.control())
    shifted = dict(start.points)
    shifted[tie] = start.points[tie] + np.array([0.0, 0.0, SHIFT_M])
    adj = registry.METHODS[name].solve(Problem(block, models, dataclasses.replace(start, points=shifted), kernels))
    assert adj.converged
    first = adj.history[0].ground_change_m
    assert first.largest[2] == pytest.approx(SHIFT_M, rel=0.05)
    assert max(first.largest[:2]) < 0.1 * SHIFT_M
    assert first.rms[2] == pytest.approx(SHIFT_M / np.sqrt(len(adj.points)), rel=0.05)
    last = adj.history[-1]
    assert max(last.ground_change_m.largest) < block.options.tolerance_m
    assert last.max_correction_m < block.options.tolerance_m


@pytest.mark.parametrize("name", registry.METHODS)
def test_report_json_history_names_its_units(prepared, name):
    block, kernels, _, _ = prepared
    res = pipeline.run(block, method=name, kernels=kernels)
    hist = json.loads(output.files(res, figures=False)["report.json"])["history"]
    if not registry.METHODS[name].iterated:
        assert hist == []
        return
    assert len(hist) == len(res.adjusted.history) >= 2
    for h in hist:
        assert set(h["ground_change_m"]) == {"rms", "largest"} and len(h["ground_change_m"]["rms"]) == 3
        assert "max_correction_m" in h and "sigma0" in h
        assert not any(k in h for k in ("M_x", "M_y", "M_z"))  # the criterion only under its own name
    own = {k for h in hist for k in h if k.endswith("_mm")}
    if name in ("bundle", "rigorous"):
        assert own == {"image_correction_rms_mm"} and hist[0]["image_correction_rms_mm"]["unit"] == "mm"
    else:
        assert set(hist[0]["criterion_m"]) == {"M_x", "M_y", "M_z"}


def _steps(corrections, criteria=None, sigma0=1.0):
    it = iter(range(len(corrections)))

    def step():
        i = next(it)
        return Step(np.zeros((1, 3)) + i, corrections[i], sigma0, None if criteria is None else criteria[i],
                    {"image_correction_rms_mm": Quantity("mm", ("x", "y"), (1.0, 2.0))})
    return step


def test_the_stopping_rule_needs_a_small_correction_and_a_stable_criterion():
    # the correction is small from the second iteration, the criterion stable only from the fourth
    crit = [(1.0, 1.0, 1.0), (0.5, 0.5, 0.5), (0.4, 0.4, 0.4), (0.4, 0.4, 0.4 + 1e-6), (0.4, 0.4, 0.4)]
    out = iterate(_steps([1.0, 1e-5, 1e-5, 1e-5, 1e-5], crit), np.zeros((1, 3)), 10, 1e-4)
    assert out.converged and len(out.history) == 4
    # without a criterion the bound on the correction alone, never in the first iteration
    out = iterate(_steps([1e-6, 1e-6, 1e-6]), np.zeros((1, 3)), 10, 1e-4)
    assert out.converged and len(out.history) == 2
    # not converged within max_iterations
    out = iterate(_steps([1.0] * 3), np.zeros((1, 3)), 3, 1e-4)
    assert not out.converged and len(out.history) == 3


def test_the_ground_change_is_counted_from_the_previous_iteration():
    out = iterate(_steps([1.0, 1.0, 1e-6]), np.full((1, 3), -2.0), 10, 1e-4)
    assert [h.ground_change_m.largest for h in out.history] == [(2.0, 2.0, 2.0), (1.0, 1.0, 1.0), (1.0, 1.0, 1.0)]


@pytest.mark.parametrize("corrections", [[1.0, 10.0, 100.0, 2000.0], [1.0, float("nan")]])
def test_divergence_stops_every_method(corrections):
    with pytest.raises(AdjustmentError, match="diverges"):
        iterate(_steps(corrections), np.zeros((1, 3)), 10, 1e-4)
