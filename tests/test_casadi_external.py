"""casadi.external loads every compiled kernel; its values and its Jacobian (jac_) agree
with the numpy kernels, and CasADi's own differentiation goes through jac_.

The external's values come from a values-only program (its own common subexpressions),
so they agree with the native numpy kernel to rounding: relative to the value, or for a
misclosure that is zero up to rounding (coplanarity) relative to the size of its terms,
max_b |dF/d(arg b)| * L_b.
"""

from __future__ import annotations

import ctypes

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
    external has no expressions of its own to differentiate, and without jac_ CasADi
    raises ("Derivatives cannot be calculated") rather than falling back to finite
    differences (enable_fd is off by default)."""
    F = ca.external("phototri_model_point_aok_casadi", library)
    args = inputs("model_point_aok", 1, np.random.default_rng(6))
    obs = ca.MX.sym("obs", 4)
    rest = [np.asarray(args[a][0], dtype=float).ravel() for a in ("f", "angles_left", "angles_right", "base")]
    jac = ca.Function("j", [obs], [ca.jacobian(F(obs, *rest), obs)])
    _, alpha = call("model_point_aok", args)
    # to the last digits: the generated alpha_i, through jac_phototri_model_point_aok_casadi
    assert np.allclose(jac(args["obs"][0]).full(), alpha[0], rtol=1e-13, atol=0)


# ----------------------------------------------------------------------------------
# The NULL paths of the ABI, called directly through ctypes

_PP = ctypes.POINTER(ctypes.POINTER(ctypes.c_double))


class _Entry:
    """One CasADi entry point (phototri_<name>_casadi or jac_...) of the compiled library."""

    def __init__(self, dll, fn):
        self.f = getattr(dll, fn)
        self.f.restype = ctypes.c_int
        self.f.argtypes = [_PP, _PP, ctypes.POINTER(ctypes.c_longlong), ctypes.POINTER(ctypes.c_double),
                           ctypes.c_int]
        sizes = []
        for side in ("in", "out"):
            count = getattr(dll, f"{fn}_n_{side}")
            count.restype = ctypes.c_longlong
            sparsity = getattr(dll, f"{fn}_sparsity_{side}")
            sparsity.restype = ctypes.POINTER(ctypes.c_longlong)
            sparsity.argtypes = [ctypes.c_longlong]
            nnz = []
            for i in range(count()):
                sp = sparsity(i)
                nnz.append(sp[2 + sp[1]])  # colind[ncol]
            sizes.append(nnz)
        self.n_in, self.n_out = sizes

    def __call__(self, args, null_res=()):
        """args: one array or None (NULL) per input; the outputs, None where res[k] is NULL.
        Every output starts as NaN, so an entry left unwritten shows."""
        outs = [None if k in null_res else np.full(n, np.nan) for k, n in enumerate(self.n_out)]
        keep = [None if a is None else np.ascontiguousarray(a, dtype=np.float64) for a in args]
        arg = (ctypes.POINTER(ctypes.c_double) * len(keep))(
            *[ctypes.POINTER(ctypes.c_double)() if a is None else a.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
              for a in keep])
        res = (ctypes.POINTER(ctypes.c_double) * len(outs))(
            *[ctypes.POINTER(ctypes.c_double)() if o is None else o.ctypes.data_as(ctypes.POINTER(ctypes.c_double))
              for o in outs])
        assert self.f(arg, res, None, None, 0) == 0
        return outs


@pytest.fixture(scope="module")
def dll(c_library):
    return ctypes.CDLL(str(c_library))


@pytest.mark.parametrize("kernel", kernel_names())
@pytest.mark.parametrize("entry", ["values", "jacobian"])
def test_casadi_entry_null_arguments_read_as_zeros_and_null_results_are_skipped(kernel, entry, dll):
    """arg[k] == NULL reads as zeros (the same outputs, bit for bit, as an explicit zero
    vector); res[k] == NULL is skipped, the other outputs written as without it."""
    name = ("" if entry == "values" else "jac_") + f"phototri_{kernel}_casadi"
    F = _Entry(dll, name)
    _, arg_table, _ = KERNELS[kernel]
    args = inputs(kernel, 1, np.random.default_rng(8))
    x = [np.asarray(args[a][0], dtype=float).ravel() for a, _, _ in arg_table]
    x += [np.zeros(n) for n in F.n_in[len(x):]]  # jac_: the nominal outputs (ignored)
    assert [len(v) for v in x] == F.n_in
    ref = F(x)
    assert all(np.isfinite(o).all() for o in ref)  # every structural nonzero written
    for k in range(len(x)):
        with_null = F([None if i == k else v for i, v in enumerate(x)])
        with_zeros = F([np.zeros_like(v) if i == k else v for i, v in enumerate(x)])
        for a, b in zip(with_null, with_zeros):
            assert np.array_equal(a, b, equal_nan=True), f"{name}: NULL arg[{k}] is not zeros"
    for k in range(len(ref)):
        outs = F(x, null_res={k})
        assert outs[k] is None
        for j, (o, r) in enumerate(zip(outs, ref)):
            if j != k:
                assert np.array_equal(o, r), f"{name}: res[{j}] changed when res[{k}] is NULL"
