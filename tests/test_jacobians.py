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
from aerial import HARD_CASE_KERNELS, HARD_CASES, inputs, length_scale, ray_angle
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


def numeric_jacobian(name, args, of_index, wrt, method, lengths=None):
    """d(output of_index)/d(wrt) by central differences or complex step, (n, rows, cols).

    ``lengths``: per-point lengths {arg: (n,)} that replace the natural length of those
    arguments in the choice of the step."""
    cols = []
    for a, j in _variables(name, args, wrt):
        x = _component(args, a, j)
        L = lengths[a] if lengths and a in lengths else length_scale(a, x)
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


HARD_JACOBIAN_CASES = [(k, b, case) for case in HARD_CASES for k, b in JACOBIAN_CASES
                       if k.startswith(HARD_CASE_KERNELS)]

# Nearly parallel rays, finite differences of the model point. The rays are gamma = 1e-4
# to 1e-3 rad apart, and T = N r1 with N ~ |b| / (|r1| gamma): T varies appreciably
# when an image coordinate moves by f gamma (0.01 to 0.4 mm, not the 100 mm of
# aerial.LENGTH_SCALE) or an angle or a matrix element by gamma. With the usual step
# (h ~ 6e-4 mm for image coordinates) the truncation error (h / (f gamma))^2 reaches
# 4e-2, so the step is sized for these lengths instead. Then rounding bounds the
# accuracy: u = r1 x r2 is a difference of nearly equal products, so the kernel's
# relative rounding error is eps / gamma, about 1e4 eps, and a central difference over
# h ~ 1e-6 mm carries an absolute error of about 1e-8 of the dominant column. A column
# that is tiny by geometry (y', which moves the point along the left ray) is judged
# against TAU = 1e-3 of the dominant effect, where this error reads 1e-5; bound 1e-4.
# Complex step has no subtractive cancellation and keeps CS_BOUND; the coplanarity
# misclosure F = b . (r1 x r2) is not ill-conditioned (its partials are of their usual
# size) and keeps FD_BOUND with the usual step.
NEARLY_PARALLEL_FD_BOUND = 1e-4


def _hard_case_steps(kernel, args, case, method):
    """(step lengths for numeric_jacobian, bound) of a hard case."""
    if method == "cs":
        return None, CS_BOUND
    if case == "nearly_parallel" and kernel.startswith("model_point"):
        gamma = ray_angle(kernel, args)
        steps = {a: gamma for a in ("angles_left", "angles_right", "M_left", "M_right")}
        steps["obs"] = np.asarray(args["f"]) * gamma
        return steps, NEARLY_PARALLEL_FD_BOUND
    return None, FD_BOUND


@pytest.mark.parametrize("kernel,block,case", HARD_JACOBIAN_CASES)
@pytest.mark.parametrize("method", ["fd", "cs"])
def test_native_jacobian_in_hard_geometry(kernel, block, case, method):
    """Nearly parallel rays (points 10^3 to 10^4 bases away) and points in the epipolar
    plane through the base (y = y' = 0, base along X), see aerial.stereo: the same
    per-column error measure as test_native_jacobian."""
    args = inputs(kernel, N, np.random.default_rng(20261213), case=case)
    if case == "nearly_parallel":
        gamma = ray_angle(kernel, args)
        assert gamma.max() < 2e-3 and gamma.min() > 5e-5
    else:
        y = np.asarray(args["obs"])[:, [1, 3]]
        assert np.abs(y).max() < 1.0 and (y == 0).all(axis=1).mean() > 0.4
    outputs = call(kernel, args)
    i, _, of, wrt = next(c for c in native_jacobians(kernel) if c[1] == block)
    steps, bound = _hard_case_steps(kernel, args, case, method)
    D = numeric_jacobian(kernel, args, of, wrt, method, steps)
    J = outputs[i].reshape(D.shape)
    err = column_errors(J, D, column_lengths(kernel, args, wrt))
    record(f"{method} {case} {kernel}.{block}", err.max(), f"{N} points")
    assert np.isfinite(J).all()
    assert err.max() < bound, (f"{case} {kernel}.{block}: worst column error {err.max():.2e} at point "
                               f"{np.unravel_index(err.argmax(), err.shape)}")


@pytest.mark.parametrize("kernel", kernel_names())
def test_casadi_jacobian_blocks(kernel):
    """The full Jacobians behind jac_phototri_<name>_casadi, every output w.r.t. every argument.

    By complex step, except for kernels built on atan2, which numpy does not extend to
    complex arguments: those by central differences.
    """
    method, bound = ("fd", FD_BOUND) if kernel.startswith("angles_from_rotation") else ("cs", CS_BOUND)
    rng = np.random.default_rng(7)
    args = inputs(kernel, N, rng)
    _, arg_table, outs = KERNELS[kernel]
    values = [k for k, o in enumerate(outs) if o[2] is None]
    names = [a for a, _, _ in arg_table]
    blocks = call_jacobians(kernel, args)
    it = iter(blocks)
    for v in values:
        # One output against all arguments at once, so that the floor of a column is the
        # largest change any input makes (as in test_native_jacobian), not the largest
        # within one argument's block: d F / d f of a coplanarity, small by cancellation
        # at a point, is then judged against the effect of the image coordinates.
        Ds = [numeric_jacobian(kernel, args, v, (a,), method) for a in names]
        J = np.concatenate([np.asarray(next(it)).reshape(D.shape) for D in Ds], axis=-1)
        err = column_errors(J, np.concatenate(Ds, axis=-1), column_lengths(kernel, args, names))
        record(f"{method} {kernel}_jacobians", err.max(), f"{N} points")
        worst = names[[k for k, D in enumerate(Ds) for _ in range(D.shape[-1])][err.max(axis=0).argmax()]]
        assert err.max() < bound, f"{kernel}: d{outs[v][0]}/d{worst} column error {err.max():.2e}"


def test_every_kernel_is_sampled():
    """The sampler knows every kernel (a new kernel cannot slip past the checks)."""
    rng = np.random.default_rng(0)
    for k in kernel_names():
        args = inputs(k, 3, rng)
        _, arg_table, _ = KERNELS[k]
        missing = [a for a, _, _ in arg_table if a not in args]
        assert not missing, f"{k}: the sampler gives no {missing}"
