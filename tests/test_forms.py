"""A stage's Form (derive/ir.py) is its definition written another way: the evaluated value
equals the definition and the partials are those of the definition, complete (the stage
depends on nothing but the listed symbols), at random realistic points."""

from __future__ import annotations

import numpy as np
import pytest
import sympy as sp
from phototri import derive
from scipy.spatial.transform import Rotation

KERNELS = [k for m in derive.FAMILIES.values() for k in m.kernels() if k.forms]


def _rotation(v):
    """The rotation by |v| about v."""
    return Rotation.from_rotvec(v).as_matrix()


def _point(kernel, rng):
    """Numbers for every argument: image coordinates in mm, small angles, a base along X."""
    vals = {}
    for a in kernel.args:
        if a.name == "obs":
            x, y = rng.uniform(-90, 90, 2)
            vals.update(zip(a.symbols, (x, y, x - 70 + rng.normal(0, 5), y + rng.normal(0, 0.05))))
        elif a.name == "f":
            vals[a.symbols[0]] = 150.0
        elif a.name == "base":
            vals.update(zip(a.symbols, (100.0, rng.normal(0, 3), rng.normal(0, 3))))
        elif a.shape == (3, 3):
            m = _rotation(rng.normal(0, 0.05, 3))
            vals.update(zip(a.symbols, m.ravel()))
        else:
            vals.update(zip(a.symbols, rng.normal(0, 0.05, a.size)))
    return {s: sp.Float(v, 30) for s, v in vals.items()}


@pytest.mark.parametrize("kernel", KERNELS, ids=[k.name for k in KERNELS])
def test_forms_agree_with_definitions(kernel):
    rng = np.random.default_rng(7)
    defs = dict(kernel.stages)
    for _ in range(3):
        num = _point(kernel, rng)
        for s, e in kernel.stages:
            num[s] = e.xreplace(num).evalf(30)
        for s, form in kernel.forms.items():
            # The definition in terms of the form's keys: inline every other stage.
            flat = defs[s]
            while True:
                nxt = flat.xreplace({t: defs[t] for t in flat.free_symbols if t in defs and t not in form.partials})
                if nxt == flat:
                    break
                flat = nxt
            assert flat.free_symbols <= set(form.partials), (s, flat.free_symbols - set(form.partials))
            local = dict(num)
            for h, he in form.helpers:
                local[h] = he.xreplace(local).evalf(30)
            if form.value is not None:
                assert abs(form.value.xreplace(local).evalf(30) - num[s]) <= 1e-20 * abs(num[s])
            for h, he in form.partial_helpers:
                local[h] = he.xreplace(local).evalf(30)
            for k, pk in form.partials.items():
                want = sp.diff(flat, k).xreplace(num).evalf(30)
                got = pk.xreplace(local).evalf(30)
                assert abs(got - want) <= 1e-20 * (abs(want) + 1e-22), (s, k, got, want)
