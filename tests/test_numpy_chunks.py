"""The generated numpy kernels' batched path: with the shared arguments given once (one
model, as the runtime's numpy backend passes them), a batched kernel hoists the work on
them and evaluates the points in chunks of _support.CHUNK. That path against the C batch
(which hoists its shared work by its own rule, ir.hoist_shared), against the numpy kernel evaluated in one piece (every
argument per point), and with several leading axes.

The other tests mostly give every argument a leading axis, which takes the one-chunk path.
"""

from __future__ import annotations

import ctypes

import numpy as np
import pytest
from aerial import inputs
from kernel_calls import KERNELS, CKernel, call, call_jacobians, kernel_names, record
from phototri.generated.python import _support

BATCHED = [k for k in kernel_names() if any(p for _, _, p in KERNELS[k][1])]
N = 2 * _support.CHUNK + 5  # two full chunks and a short one
BOUND = 1e-12  # as tests/test_c_kernels.py
SAME = 4 * np.finfo(float).eps  # the same arithmetic, on scalars or on arrays


def _one_model(kernel, args):
    """The shared arguments of case 0, without a leading axis."""
    return {a: (np.asarray(args[a])[0] if not per_point else args[a]) for a, _, per_point in KERNELS[kernel][1]}


def _worst(a, b):
    """Largest |a - b| relative to the largest magnitude of its column (value: of the whole
    output), the scale tests/test_c_kernels.py uses."""
    a, b = np.asarray(a), np.asarray(b)
    shape = (len(a), -1, a.shape[-1] if a.ndim > 2 else 1)  # (n, rows, cols)
    a, b = a.reshape(shape), b.reshape(shape)
    scale = np.maximum(np.abs(a), np.abs(a).max(axis=1, keepdims=True))
    return float((np.abs(a - b) / np.maximum(scale, 1e-300)).max())


@pytest.mark.parametrize("kernel", BATCHED)
def test_one_model_is_chunked(kernel):
    module, table, _ = KERNELS[kernel]
    args = _one_model(kernel, inputs(kernel, N, np.random.default_rng(5)))
    *_, n, chunks = _support.prepare_batch(tuple(args[a] for a, _, _ in table), tuple(d for _, d, _ in table),
                                           [a for a, _, _ in table], [p for _, _, p in table])
    assert n == N and len(chunks) == 3


@pytest.mark.parametrize("kernel", BATCHED)
def test_chunks_match_c_batch(kernel, c_library):
    args = inputs(kernel, N, np.random.default_rng(6))
    c_out = CKernel(ctypes.CDLL(str(c_library)), kernel).call_batch(args)
    py_out = call(kernel, _one_model(kernel, args))
    worst = 0.0
    for (blk, dims, _, _), c, p in zip(KERNELS[kernel][2], c_out, py_out):
        assert p.shape == (N,) + tuple(dims)
        err = _worst(p, np.asarray(c).reshape(p.shape))
        assert err <= BOUND, f"{kernel}.{blk}: relative difference {err:.2e}"
        worst = max(worst, err)
    record("C batch vs Python chunks", worst, kernel)


@pytest.mark.parametrize("jacobians", [False, True], ids=["native", "jacobians"])
@pytest.mark.parametrize("kernel", BATCHED)
def test_chunks_match_one_piece(kernel, jacobians):
    args = inputs(kernel, N, np.random.default_rng(7))
    one = _one_model(kernel, args)
    every = {a: np.broadcast_to(one[a], np.shape(args[a])) for a in one}  # shared per point: one chunk
    fn = call_jacobians if jacobians else call
    chunked, whole = fn(kernel, one), fn(kernel, every)
    assert len(chunked) == len(whole)
    worst = 0.0
    for c, w in zip(chunked, whole):
        assert c.shape == w.shape
        worst = max(worst, _worst(c, w))
    assert worst <= SAME, f"{kernel}: chunked and one-piece evaluation differ by {worst:.2e}"
    record("Python chunks vs one piece", worst, kernel)


@pytest.mark.parametrize("kernel", ["model_point_aok", "collinearity_aok"])
def test_leading_axes(kernel):
    """Per-point arguments (3, m, ...): outputs (3, m, ...), the same as flat."""
    table = KERNELS[kernel][1]
    args = _one_model(kernel, inputs(kernel, 3 * 2000, np.random.default_rng(8)))
    shaped = {a: (np.reshape(args[a], (3, 2000) + np.shape(args[a])[1:]) if pp else args[a]) for a, _, pp in table}
    for flat, nd in zip(call(kernel, args), call(kernel, shaped)):
        assert nd.shape == (3, 2000) + flat.shape[1:]
        np.testing.assert_array_equal(nd.reshape(flat.shape), flat)
