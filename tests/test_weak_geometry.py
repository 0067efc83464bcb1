"""Weak geometry and the gross errors the pipeline meets first: a blundered common point
when the models are chained (runtime/start.py), near-parallel rays and badly conditioned
unknowns (runtime/geometry.py). Simulated strips with fixed seeds."""

from __future__ import annotations

import numpy as np
import pytest

from phototri.runtime import pipeline
from phototri.runtime.block import read_block
from phototri.runtime.kernels import Kernels
from phototri.runtime.simulate import simulate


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
