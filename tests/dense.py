"""The bordered matrix of a Gauss-Helmert engine assembled densely, for tests that check the
engine's sparse cofactors against the plain inverse."""

from __future__ import annotations

import numpy as np
from phototri.runtime.quality.external import engine_of


def dense_inverse(gh, batches):
    """The bordered matrix [[Q, B], [B^T, 0]] assembled entry by entry and inverted densely."""
    nc, nu = gh.n_cond, gh.n_unknown
    M = np.zeros((nc + nu, nc + nu))
    for b, r0 in zip(batches, gh.offsets):
        Q = None if b.A is None else np.einsum("nij,njk,nlk->nil", b.A, b.S, b.A)
        for g in range(b.n):
            rows = r0 + g * b.k + np.arange(b.k)
            if Q is not None:
                M[np.ix_(rows, rows)] += Q[g]
            for j, c in enumerate(b.cols[g]):
                M[rows, nc + c] += b.B[g][:, j]
                M[nc + c, rows] += b.B[g][:, j]
    return np.linalg.inv(M)


def dense_engine(res, kernels):
    """For a result's external reliability: its engine, the dense inverse of the engine's bordered
    matrix, the point names in order with their unknowns' columns (n, 3), and per residual the
    rows of its condition group in that matrix (a function of the residual's index)."""
    eng = engine_of(res, kernels)
    names = sorted(eng.point_cols)
    pcols = np.array([[eng.point_cols[p] + k for k in range(3)] for p in names])

    def rows(i):
        b = eng.batches[eng.batch[i]]
        return eng.gh.offsets[eng.batch[i]] + eng.group[i] * b.k + np.arange(b.k)

    return eng, dense_inverse(eng.gh, eng.batches), names, pcols, rows
