"""The experiment command, its executors, and the statements docs/experiment.md makes
about which method beats which, asserted over a fixed set of seeds."""

from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from phototri.runtime.sim import experiment

BIN = Path(sys.executable).parent / "phototri"


def test_experiment_command_writes_the_table_and_the_figure(tmp_path):
    out = tmp_path / "exp"
    r = subprocess.run([str(BIN), "experiment", "-o", str(out), "--replicates", "1", "--workers", "2", "--quiet"],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    table = (out / "table.md").read_text().split("Mean over the replicates")[0]
    assert table.count("| bundle |") == 3 and table.count("| partially dependent |") == 3
    assert table.count("| rigorous IM (ours) |") == 3
    assert "(1:6000)" in table and "(0.27)" in table
    data = json.loads((out / "results.json").read_text())
    assert set(data["summary"]) == set(experiment.SETTINGS) and len(data["runs"]) == 3
    assert (out / "figure.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def _values(results):
    return [(r["setting"], r["replicate"], m, r["methods"][m]["m"]) for r in results for m in sorted(r["methods"])]


def test_results_do_not_depend_on_the_executor():
    """Seeded per replicate: one process, a process pool and a Dask cluster give the same numbers."""
    from distributed import LocalCluster

    kw = dict(settings=("paper-2",), methods=("developed", "bundle"), quiet=True)
    serial = experiment.run_all(3, workers=1, **kw)
    pool = experiment.run_all(3, workers=2, **kw)
    with LocalCluster(n_workers=1, threads_per_worker=2, processes=False, dashboard_address=None) as cluster:
        dask = experiment.run_all(3, scheduler=cluster.scheduler_address, **kw)
    assert _values(serial) == _values(pool) == _values(dask)


@pytest.fixture(scope="module")
def seeds20():
    """Replicates 1-20 of every setting, every method (the statements' fixed seeds)."""
    runs = experiment.run_all(20, methods=experiment.PAPER_METHODS, workers=2, quiet=True)
    by = {}
    for r in runs:
        for m, v in r["methods"].items():
            assert "error" not in v, (r["setting"], r["replicate"], m, v)
            by.setdefault((r["setting"], m), []).append(v["m"])
    return {k: np.array(v) for k, v in by.items()}


def test_on_degraded_photographs_the_developed_method_loses_and_partially_dependent_models_win(seeds20):
    """Setting 2 (distortion 0.035 mm, smear 0.05 mm, 6 control): per seed, the developed
    method's m_z is the largest of the four and the partially dependent models' the smallest."""
    z = {m: seeds20[("paper-2", m)][:, 2] for m in experiment.PAPER_METHODS}
    others = ("bundle", "classical", "polynomial")
    assert np.mean([all(z["developed"][i] > z[m][i] for m in others) for i in range(20)]) >= 0.9
    assert np.mean([all(z["polynomial"][i] < z[m][i] for m in ("bundle", "classical", "developed"))
                    for i in range(20)]) >= 0.8
    assert z["developed"].mean() > 1.3 * z["bundle"].mean()


def test_on_photographs_of_high_metric_quality_the_methods_agree(seeds20):
    """Setting 1: mean m_z of the four methods within 20 % of each other; the bundle is best
    in most seeds; the classical method's Y is not the paper's 1.7 times worse."""
    z = {m: seeds20[("paper-1", m)][:, 2].mean() for m in experiment.PAPER_METHODS}
    assert max(z.values()) < 1.2 * min(z.values())
    zb, zd = seeds20[("paper-1", "bundle")][:, 2], seeds20[("paper-1", "developed")][:, 2]
    assert np.mean(zb < zd) >= 0.6
    y = {m: seeds20[("paper-1", m)][:, 1].mean() for m in ("classical", "developed")}
    assert y["classical"] < 1.2 * y["developed"]


def test_with_four_control_points_heights_are_alike_for_all_methods(seeds20):
    """Setting 3: the heights' bending by distortion and smear, which four corner control
    points cannot remove, dominates every method alike (mean m_z within 10 %)."""
    z = {m: seeds20[("paper-3", m)][:, 2].mean() for m in experiment.PAPER_METHODS}
    assert max(z.values()) < 1.1 * min(z.values())
    assert min(z.values()) > 2 * seeds20[("paper-2", "bundle")][:, 2].mean()
