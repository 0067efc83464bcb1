"""The cofactors by elimination of the points and a selected inversion (gauss_helmert
_cofactors_schur, and the routes the adjustments take from the factorisation of the last
solve: schur.PointSchur.cofactors, normal.NormalSchur.cofactors) against the reference that solves the bordered
system for every column, for every method that yields cofactors, on a 2-strip block."""

from __future__ import annotations

import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.sim.simulate import simulate
from phototri.runtime.solve import gauss_helmert as GH
from phototri.runtime.solve import normal as normal_mod
from phototri.runtime.solve import schur as schur_mod


@pytest.fixture(scope="module")
def block(tmp_path_factory):
    d = tmp_path_factory.mktemp("cof") / "blk"
    simulate(d, preset="paper-1", strips=2, models=3, seed=3)
    return read_block(d)


@pytest.mark.parametrize("route", ["normal", "point", "point-one-at-a-time"])
@pytest.mark.parametrize("method", ["developed", "classical", "bundle"])
def test_schur_cofactors_equal_the_column_solves(block, method, route, monkeypatch):
    """route: the bundle's and the classical method's normal equations (runtime/solve/normal.py;
    the developed method takes the point elimination there too), the point elimination, and
    that with the clusters' cofactors in chunks of one point (schur.COFACTOR_ENTRIES)."""
    if route != "normal":
        monkeypatch.setattr(normal_mod, "DENSE_CAMERA_VARIABLES", 0)
    if route == "point-one-at-a-time":
        monkeypatch.setattr(schur_mod, "COFACTOR_ENTRIES", 1)
    seen = []
    orig = GH.GaussHelmert.cofactors

    def both(self, batches, groups, want_full, qvv):
        assert self.schur is not None
        fast = GH._cofactors_schur(self, batches, groups, qvv, True)
        self.schur.factor(batches)
        schur = self.schur.cofactors(batches, groups, qvv, True)
        ref = self.cofactors_by_columns(batches, groups, True, qvv)
        seen.append((fast, ref))
        seen.append((schur, ref))
        return orig(self, batches, groups, want_full, qvv)

    monkeypatch.setattr(GH.GaussHelmert, "cofactors", both)
    pipeline.run(block, method=method)
    assert len(seen) == 2
    for fast, ref in seen:
        _compare(fast, ref)


def _compare(fast, ref):
    assert fast[0] is not None and set(fast[0]) == set(ref[0])
    for k, b in ref[0].items():
        assert np.abs(fast[0][k] - b).max() <= 1e-7 * np.abs(b).max(), k
    assert set(fast[1]) == set(ref[2])
    for i, q in ref[2].items():
        assert np.abs(fast[1][i] - q).max() <= 1e-7 * np.abs(q).max(), i
    assert np.abs(fast[2] - ref[1]).max() <= 1e-7 * np.abs(ref[1]).max()  # the full Q_uu


@pytest.mark.parametrize("route", ["point", "normal"])
def test_a_group_neither_a_point_nor_camera_unknowns(block, route, monkeypatch):
    """PointSchur.cofactors takes a group that is a point's three unknowns in order, or
    camera unknowns only; any other (a point's columns out of order, a point's with a
    photo's) gets None, for the caller's column solves. NormalSchur.cofactors gives those
    too, equal to the reference's. Both give a camera group of three columns the
    reference's block."""
    if route == "point":
        monkeypatch.setattr(normal_mod, "DENSE_CAMERA_VARIABLES", 0)
    got = []
    orig = GH.GaussHelmert.cofactors

    def probe(self, batches, groups, want_full, qvv):
        assert type(self.schur) is (schur_mod.PointSchur if route == "point" else normal_mod.NormalSchur)
        pcols = list(next(v for key, v in groups.items() if key[0] == "point"))
        ccols = list(next(v for key, v in groups.items() if key[0] == "photo"))
        self.schur.factor(batches)
        odd = {"swapped": [pcols[1], pcols[0], pcols[2]], "mixed": [pcols[0], ccols[0]]}
        for key, cols in odd.items():
            got.append((self.schur.cofactors(batches, {key: cols}, set(), False),
                        self.cofactors_by_columns(batches, {key: cols}, False, set())))
        three = {"three": ccols[:3], "point": pcols}
        got.append((self.schur.cofactors(batches, three, set(), False),
                    self.cofactors_by_columns(batches, three, False, set())))
        return orig(self, batches, groups, want_full, qvv)

    monkeypatch.setattr(GH.GaussHelmert, "cofactors", probe)
    pipeline.run(block, method="bundle")
    checked = got if route == "normal" else got[2:]
    if route == "point":
        assert got[0][0] is None and got[1][0] is None
    for fast, ref in checked:
        assert fast is not None and set(fast[0]) == set(ref[0])
        for key, b in ref[0].items():
            assert np.abs(fast[0][key] - b).max() <= 1e-7 * np.abs(b).max(), key
