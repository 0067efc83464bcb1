"""generated from derive/__init__.py by templates/python/_support.py.jinja; do not edit; run `make generate`.

Argument handling shared by the generated numpy kernels.
"""

import math

import numpy as np

# Points per chunk of a batched kernel: a chunk's temporaries (some tens of arrays of
# CHUNK values) stay in the L2 cache, and CHUNK is large enough that numpy's per-call
# overhead is small against the arithmetic.
CHUNK = 4096


def prepare(values, dims, names):
    """Arrays of the arguments, their broadcast leading shape and the result dtype."""
    arrays = []
    leading = []
    for v, d, n in zip(values, dims, names):
        a = np.asarray(v)
        if a.ndim < len(d) or a.shape[a.ndim - len(d):] != d:
            raise ValueError(f"argument {n}: expected shape (..., {', '.join(map(str, d))}), got {a.shape}")
        arrays.append(a)
        leading.append(a.shape[: a.ndim - len(d)])
    shape = np.broadcast_shapes(*leading)
    dtype = np.result_type(*arrays, np.float64)
    return arrays, shape, dtype


def prepare_batch(values, dims, names, per_point):
    """As prepare, for a kernel batched over points: also the number of points n and the
    slices of the chunks to evaluate.

    Per-point arguments come back flattened to (n, *dims). The shared ones (a model's
    rotation) come back as they are when none of them has leading axes, so the work that
    depends on them alone is done once, before the loop over chunks; when some do (every
    point with its own model), every argument is flattened to (n, *dims) and evaluated in
    one chunk, as the hoisted values then differ from point to point.
    """
    arrays, shape, dtype = prepare(values, dims, names)
    n = math.prod(shape)
    one_model = all(a.ndim == len(d) for a, d, pp in zip(arrays, dims, per_point) if not pp)
    flat = [np.broadcast_to(a, shape + d).reshape((n,) + d) if pp or not one_model else a
            for a, d, pp in zip(arrays, dims, per_point)]
    chunks = [slice(lo, lo + CHUNK) for lo in range(0, n, CHUNK)] if one_model else [slice(0, n)]
    return flat, shape, dtype, n, chunks
