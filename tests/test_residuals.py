"""result.Residuals, the bundle's residual records made when first read: the records equal
the arrays and the observations (a model of None: the empty name) they come from, are made once (what pipeline.camera_frame turns in place
stays turned), and the length needs no records."""

from __future__ import annotations

import numpy as np
from phototri.runtime.io.block import ImageObs
from phototri.runtime.methods.result import Residual, Residuals


def test_records_are_made_once_from_the_arrays():
    rng = np.random.default_rng(0)
    v, s, r = rng.normal(size=(3, 2)), rng.uniform(size=(3, 2)), rng.uniform(size=(3, 2))
    obs = [ImageObs(ph, pt, 0.0, 0.0, 1.0, 1.0, 0.0, m, i) for i, (ph, pt, m) in
           enumerate([("a", "1", None), ("a", "2", "m1"), ("b", "1", None)])]
    rs = Residuals(obs, v, s, r)
    assert len(rs) == 3 and rs._rows is None
    assert [(x.photo, x.point, x.model) for x in rs] == [("a", "1", ""), ("a", "2", "m1"), ("b", "1", "")]
    for i, x in enumerate(rs):
        assert isinstance(x, Residual)
        assert np.array_equal(x.v, v[i]) and np.array_equal(x.sigma_v, s[i]) and np.array_equal(x.r, r[i])
        assert x.scale == 1.0 and np.allclose(x.w, v[i] / s[i])
    rs[1].v = rs[1].v[::-1]          # as camera_frame turns a residual
    assert np.array_equal(list(rs)[1].v, v[1][::-1]) and rs[1] is list(rs)[1]
    assert rs[-1].photo == "b" and [x.point for x in rs[:2]] == ["1", "2"]
