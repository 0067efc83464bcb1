"""Every generated Jacobian against independent routes: central finite differences and
complex-step derivatives of the generated values, at 1000 realistic points per kernel.

Errors are scaled per column. For column j (variable j, natural length L_j) at one
point, with c_j = max_i |J_ij| and g = max_ik |J_ik| L_k the largest change any input
makes over its natural length,

    err_j = max_i |J_ij - D_ij| / max(c_j, TAU * g / L_j),    TAU = 1e-3,

so a column is judged relative to its own size, except one that is tiny by geometry
(the y' column of a model point, which moves along the left ray only; a twist about the
base) and is judged relative to 1/1000 of the dominant effect instead.

Finite differences: for a variable of magnitude |x| on which the kernel varies over a
length L (aerial.LENGTH_SCALE: 100 mm for image coordinates, 1 rad for angles, 100 m
for ground coordinates, ...), the step h = (eps * max(|x|, L) * L^2)^(1/3) balances the
rounding error of x +- h (eps |x| / h) against the truncation error ((h / L)^2); bound
1e-6. Complex step (step 1e-20 L, no subtractive cancellation): bound 1e-12.
"""

from __future__ import annotations

import numpy as np
import pytest

from aerial import inputs, length_scale
from kernel_calls import KERNELS, call, call_jacobians, kernel_names, record

N = 1000
FD_BOUND = 1e-6
CS_BOUND = 1e-12


def _variables(name, args, wrt):
    """(arg name, component index) of every column of a Jacobian w.r.t. ``wrt``."""
    _, arg_table, _ = KERNELS[name]
    dims = {a: d for a, d, _ in arg_table}
    return [(a, j) for a in wrt for j in range(int(np.prod(dims[a])) if dims[a] else 1)]


def _perturb(args, a, j, step):
    out = dict(args)
    x = np.array(args[a], dtype=np.result_type(args[a], step))
    flat = x.reshape(x.shape[0], -1)
    flat[:, j] = flat[:, j] + step
    out[a] = flat.reshape(x.shape)
    return out


def _component(args, a, j):
    return np.asarray(args[a]).reshape(len(args[a]), -1)[:, j]


TAU = 1e-3


def column_lengths(name, args, wrt):
    """Natural length of the variable of every column, (n, cols)."""
    return np.stack([length_scale(a, _component(args, a, j)) for a, j in _variables(name, args, wrt)], -1)


def column_errors(J, D, L):
    """Per-point, per-column scaled errors of J against D, (n, rows, cols); L (n, cols)."""
    col = np.abs(J).max(axis=1)
    dominant = (np.abs(J) * L[:, None, :]).max(axis=(1, 2))
    floor = TAU * dominant[:, None] / L
    return np.abs(J - D).max(axis=1) / np.maximum(np.maximum(col, floor), 1e-300)


def numeric_jacobian(name, args, of_index, wrt, method):
    """d(output of_index)/d(wrt) by central differences or complex step, (n, rows, cols)."""
    cols = []
    for a, j in _variables(name, args, wrt):
        x = _component(args, a, j)
        L = length_scale(a, x)
        if method == "fd":
            h = np.cbrt(np.finfo(float).eps * np.maximum(np.abs(x), L) * L**2)
            hi = call(name, _perturb(args, a, j, h))[of_index]
            lo = call(name, _perturb(args, a, j, -h))[of_index]
            d = (hi - lo) / (2 * h.reshape((-1,) + (1,) * (hi.ndim - 1)))
        else:
            h = 1e-20 * L
            v = call(name, _perturb(args, a, j, 1j * h))[of_index]
            d = v.imag / h.reshape((-1,) + (1,) * (v.ndim - 1))
        cols.append(d.reshape(len(d), -1))
    return np.stack(cols, axis=-1)


def native_jacobians(name):
    _, _, outs = KERNELS[name]
    index = {o[0]: i for i, o in enumerate(outs)}
    return [(i, o[0], index[o[2]], o[3]) for i, o in enumerate(outs) if o[2] is not None]


JACOBIAN_CASES = [(k, blk) for k in kernel_names() for blk in [b for _, b, _, _ in native_jacobians(k)]]


@pytest.mark.parametrize("kernel,block", JACOBIAN_CASES)
@pytest.mark.parametrize("method,bound", [("fd", FD_BOUND), ("cs", CS_BOUND)])
def test_native_jacobian(kernel, block, method, bound):
    rng = np.random.default_rng(20261212)
    args = inputs(kernel, N, rng)
    outputs = call(kernel, args)
    i, _, of, wrt = next(c for c in native_jacobians(kernel) if c[1] == block)
    J = outputs[i]
    D = numeric_jacobian(kernel, args, of, wrt, method)
    err = column_errors(J.reshape(D.shape), D, column_lengths(kernel, args, wrt))
    record(f"{method} {kernel}.{block}", err.max(), f"{N} points")
    assert np.isfinite(J).all()
    assert err.max() < bound, f"{kernel}.{block}: worst column error {err.max():.2e} at point {np.unravel_index(err.argmax(), err.shape)}"


ANGLE_CASES = [(k, b) for k, b in JACOBIAN_CASES
               if any(a.startswith("angles") for a, _, _ in KERNELS[k][1])]


@pytest.mark.parametrize("kernel,block", ANGLE_CASES)
def test_native_jacobian_with_kappa_near_pi(kernel, block):
    """The swing near +-pi (a strip flown the other way), against complex step."""
    args = inputs(kernel, 200, np.random.default_rng(99), kappa_near_pi=True)
    assert np.abs(np.abs(np.concatenate([np.asarray(args[a])[:, 2] for a in args if a.startswith("angles")]))
                  - np.pi).max() < 0.06
    outputs = call(kernel, args)
    i, _, of, wrt = next(c for c in native_jacobians(kernel) if c[1] == block)
    D = numeric_jacobian(kernel, args, of, wrt, "cs")
    err = column_errors(outputs[i].reshape(D.shape), D, column_lengths(kernel, args, wrt))
    record(f"cs kappa~pi {kernel}.{block}", err.max(), "200 points")
    assert err.max() < CS_BOUND


@pytest.mark.parametrize("kernel", kernel_names())
def test_casadi_jacobian_blocks(kernel):
    """The full Jacobians behind jac_phototri_<name>_casadi, every output w.r.t. every argument.

    By complex step, except for kernels built on atan2, which numpy does not extend to
    complex arguments: those by central differences.
    """
    method, bound = ("fd", FD_BOUND) if kernel.startswith("angles_from_rotation") else ("cs", CS_BOUND)
    rng = np.random.default_rng(7)
    args = inputs(kernel, 200, rng)
    _, arg_table, outs = KERNELS[kernel]
    values = [k for k, o in enumerate(outs) if o[2] is None]
    blocks = call_jacobians(kernel, args)
    it = iter(blocks)
    for v in values:
        for a, _, _ in arg_table:
            J = next(it)
            D = numeric_jacobian(kernel, args, v, (a,), method)
            err = column_errors(J.reshape(D.shape), D, column_lengths(kernel, args, (a,)))
            record(f"{method} {kernel}_jacobians", err.max(), "200 points")
            assert err.max() < bound, f"{kernel}: d{outs[v][0]}/d{a} column error {err.max():.2e}"


def test_every_kernel_is_sampled():
    """The sampler knows every kernel (a new kernel cannot slip past the checks)."""
    rng = np.random.default_rng(0)
    for k in kernel_names():
        args = inputs(k, 3, rng)
        _, arg_table, _ = KERNELS[k]
        missing = [a for a, _, _ in arg_table if a not in args]
        assert not missing, f"{k}: the sampler gives no {missing}"
