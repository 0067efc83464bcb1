"""generated from derive/__init__.py by templates/python/_support.py.jinja; do not edit; run `make generate`.

Argument handling shared by the generated numpy kernels.
"""

import numpy as np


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
