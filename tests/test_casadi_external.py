"""casadi.external loads every compiled kernel; its values and its Jacobian (jac_) agree
with the numpy kernels, and CasADi's own differentiation goes through jac_.

The external's values come from a values-only program (its own common subexpressions),
so they agree with the native numpy kernel to rounding: relative to the value, or for a
misclosure that is zero up to rounding (coplanarity) relative to the size of its terms,
max_b |dF/d(arg b)| * L_b.
"""

from __future__ import annotations

import casadi as ca
import numpy as np
import pytest

from aerial import inputs, length_scale
from kernel_calls import KERNELS, call, call_jacobians, kernel_names, record

N = 20


@pytest.fixture(scope="module")
def library(c_library):
    return str(c_library)


@pytest.mark.parametrize("kernel", kernel_names())
def test_external_values_and_jacobian(kernel, library):
    _, arg_table, outs = KERNELS[kernel]
    F = ca.external(f"phototri_{kernel}_casadi", library)
    assert F.n_in() == len(arg_table)
    assert [F.name_in(i) for i in range(F.n_in())] == [a for a, _, _ in arg_table]
    value_index = [k for k, o in enumerate(outs) if o[2] is None]
    J = F.jacobian()
    args = inputs(kernel, N, np.random.default_rng(5))
    py_vals = call(kernel, args)
    py_jac = call_jacobians(kernel, args)
    worst = 0.0
    # natural size of each value output: the change its inputs make over their lengths
    it = iter(py_jac)
    term_size = {}
    for k in value_index:
        term_size[k] = np.zeros(N)
        for a, _, _ in arg_table:
            Jb = np.asarray(next(it)).reshape(N, -1)
            L = length_scale(a, np.ones(N))[:, None]
            term_size[k] = np.maximum(term_size[k], (np.abs(Jb) * L).max(axis=1))
    for p in range(N):
        x = [np.asarray(args[a][p], dtype=float).ravel() for a, _, _ in arg_table]
        vals = F(*x)
        vals = [vals] if F.n_out() == 1 else vals
        for v, k in zip(vals, value_index):
            ref = np.asarray(py_vals[k][p]).ravel()
            scale = max(np.abs(ref).max(), term_size[k][p], 1e-300)
            worst = max(worst, np.abs(v.full().ravel() - ref).max() / scale)
        blocks = J(*x, *[np.zeros(o.size1() * o.size2()) for o in vals])
        blocks = [blocks] if J.n_out() == 1 else blocks
        assert len(blocks) == len(py_jac)
        for b, ref in zip(blocks, py_jac):
            ref = np.asarray(ref[p]).reshape(b.shape)
            worst = max(worst, np.abs(b.full() - ref).max() / max(np.abs(ref).max(), 1e-300))
    record("casadi external vs Python", worst, kernel)
    assert worst < 1e-12


def test_casadi_differentiates_through_the_generated_jacobian(library):
    """ca.jacobian of an expression built on the external equals alpha_i of the kernel,
    and the derivative seen by CasADi is the generated one: an MX graph holding the
    external has no expressions of its own to differentiate."""
    F = ca.external("phototri_model_point_aok_casadi", library)
    args = inputs("model_point_aok", 1, np.random.default_rng(6))
    obs = ca.MX.sym("obs", 4)
    rest = [np.asarray(args[a][0], dtype=float).ravel() for a in ("f", "angles_left", "angles_right", "base")]
    jac = ca.Function("j", [obs], [ca.jacobian(F(obs, *rest), obs)])
    _, alpha = call("model_point_aok", args)
    # to the last digits: finite differences (CasADi's fallback) could not get there
    assert np.allclose(jac(args["obs"][0]).full(), alpha[0], rtol=1e-13, atol=0)
