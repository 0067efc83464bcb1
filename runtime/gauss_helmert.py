"""The Gauss-Helmert model by correlates (eqs 1-12), for any set of condition equations.

Conditions come in batches of like groups: n groups of k conditions each, linearised as

    A_g v_g + B_g du + W_g = 0,   v_g ~ (0, S_g),

with A_g (k x m) the partials w.r.t. the group's own m measurements (None: a group
without measurements, such as a projection centre or fixed control), S_g their
covariance, B_g (k x c) the partials w.r.t. the c unknowns in ``cols``, W_g the
misclosure. Minimising sum v_g^T S_g^-1 v_g (eq 6) gives the bordered system of eq 9
with Q_g = A_g S_g A_g^T (eq 10), solved in runtime/linalg.py; then v_g = S_g A_g^T K_g
and v^T S^-1 v = sum K_g^T Q_g K_g (no inverse of S needed, so a variance 0 is allowed).

The methods (developed, classical, bundle) differ only in the batches they build.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .linalg import KKT


@dataclass
class Batch:
    cols: np.ndarray             # (n, c) unknown columns
    B: np.ndarray                # (n, k, c)
    W: np.ndarray                # (n, k)
    A: np.ndarray | None = None  # (n, k, m)
    S: np.ndarray | None = None  # (n, m, m)

    @property
    def n(self) -> int:
        return self.B.shape[0]

    @property
    def k(self) -> int:
        return self.B.shape[1]

    def Q(self) -> np.ndarray | None:
        if self.A is None:
            return None
        return np.einsum("nij,njk,nlk->nil", self.A, self.S, self.A)


class GaussHelmert:
    """The bordered system of a fixed structure of batches (the same shapes every iteration)."""

    def __init__(self, batches: list[Batch], n_unknown: int):
        self.n_unknown = n_unknown
        self.offsets = []
        row = 0
        for b in batches:
            self.offsets.append(row)
            row += b.n * b.k
        self.n_cond = row
        rows, cols = [], []
        for b, r0 in zip(batches, self.offsets):
            r = r0 + np.arange(b.n * b.k).reshape(b.n, b.k)
            if b.A is not None:  # Q block of each group
                rows.append(np.repeat(r, b.k, axis=1).ravel())
                cols.append(np.tile(r, (1, b.k)).ravel())
            rows.append(np.repeat(r[:, :, None], b.cols.shape[1], axis=2).ravel())
            cols.append((self.n_cond + np.repeat(b.cols[:, None, :], b.k, axis=1)).ravel())
        self.kkt = KKT(self.n_cond, n_unknown, np.concatenate(rows), np.concatenate(cols))
        self.redundancy = self.n_cond - n_unknown

    def solve(self, batches: list[Batch]):
        """du and the correlates K of every batch (n, k)."""
        flat, W = [], np.zeros(self.n_cond)
        for b, r0 in zip(batches, self.offsets):  # the order of the sparsity built above
            Q = b.Q()
            if Q is not None:
                flat.append(Q.ravel())
            flat.append(b.B.ravel())
            W[r0:r0 + b.n * b.k] = b.W.ravel()
        self.kkt.set(np.concatenate(flat))
        x = self.kkt.solve(np.concatenate([-W, np.zeros(self.n_unknown)]))[:, 0]
        if not np.all(np.isfinite(x)):
            raise np.linalg.LinAlgError("singular")
        K = [x[r0:r0 + b.n * b.k].reshape(b.n, b.k) for b, r0 in zip(batches, self.offsets)]
        return x[self.n_cond:], K

    @staticmethod
    def corrections(b: Batch, K: np.ndarray) -> np.ndarray | None:
        """v = S A^T K per group, (n, m)."""
        if b.A is None:
            return None
        return np.einsum("nkj,nik,ni->nj", b.S, b.A, K)

    @staticmethod
    def omega(batches: list[Batch], Ks) -> float:
        """v^T S^-1 v = sum K^T Q K."""
        total = 0.0
        for b, K in zip(batches, Ks):
            Q = b.Q()
            if Q is not None:
                total += float(np.einsum("ni,nij,nj->", K, Q, K))
        return total

    def cofactors(self, batches: list[Batch], unknown_groups: dict, want_full: bool, qvv_batches: set[int]):
        """Blocks of Q_uu for the given groups of unknown columns, the full Q_uu when asked,
        and the diagonal of Q_vv = S A^T Q_KK A S for the batches in ``qvv_batches``.

        One pass over the columns of the inverse: the unknowns' columns and the condition
        rows of the asked batches, a chunk at a time."""
        nc = self.n_cond
        owner: dict[int, list] = {}
        for key, cols in unknown_groups.items():
            for c in cols:
                owner.setdefault(int(c), []).append(key)
        blocks = {key: np.zeros((len(cols), len(cols))) for key, cols in unknown_groups.items()}
        full_q = np.zeros((self.n_unknown, self.n_unknown)) if want_full else None
        qkk = {i: np.zeros((batches[i].n, batches[i].k, batches[i].k)) for i in qvv_batches}
        row_owner = {}
        for i in qvv_batches:
            r0, b = self.offsets[i], batches[i]
            for r in range(r0, r0 + b.n * b.k):
                row_owner[r] = (i, *divmod(r - r0, b.k))
        wanted = np.concatenate([nc + np.arange(self.n_unknown), np.array(sorted(row_owner), dtype=np.int64)])
        for idx, X in self.kkt.inverse_columns(wanted):
            for j, col in enumerate(idx):
                col = int(col)
                if col >= nc:
                    c = col - nc
                    Xu = -X[nc:, j]  # column c of Q_uu
                    for key in owner.get(c, []):
                        g = list(unknown_groups[key])
                        blocks[key][:, g.index(c)] = Xu[g]
                    if full_q is not None:
                        full_q[:, c] = Xu
                else:
                    i, g, a = row_owner[col]
                    r = self.offsets[i] + batches[i].k * g
                    qkk[i][g, :, a] = X[r:r + batches[i].k, j]
        qvv = {}
        for i, q in qkk.items():
            b = batches[i]
            SA = np.einsum("nij,nkj->nik", b.S, b.A)          # S A^T (n, m, k)
            qvv[i] = np.einsum("nik,nkl,nil->ni", SA, q, SA)  # diagonal of S A^T Q_KK A S
        return blocks, full_q, qvv
