"""The sparse bordered (KKT) system of the Gauss-Helmert adjustment, on CasADi.

Eq 9 as one symmetric indefinite system,

    [ Q   B ] [ K  ]   [ -W ]
    [ B^T 0 ] [ du ] = [  0 ],

solved by CasADi's sparse QR ("qr": a fill-reducing column ordering, and no pivoting
trouble with the zero diagonal; on a 96-model block it solves in 0.04 s where CSparse's
LU takes 4 s and loses three digits, and MUMPS through CasADi returned wrong solutions
for this indefinite matrix). Eliminating K (B^T Q^-1 B du = -B^T Q^-1 W)
needs Q regular, and Q has zero rows: the projection centres and fixed control have no
measurements behind them. The bordered form stays regular as long as [Q B] has full row
rank and B full column rank, which is what the datum requires anyway. No dense matrix of
the problem's size is formed; cofactor blocks are obtained by solving for the columns
needed, a chunk at a time.
"""

from __future__ import annotations

import casadi as ca
import numpy as np


class KKT:
    def __init__(self, n_cond: int, n_unknown: int, rows, cols):
        """rows, cols: the positions of Q (upper-left) and B (upper-right) entries, fixed
        across iterations so that the symbolic factorisation is reused."""
        self.nc, self.nu = n_cond, n_unknown
        n = n_cond + n_unknown
        rows = np.asarray(rows, dtype=np.int64)
        cols = np.asarray(cols, dtype=np.int64)
        # B^T below the diagonal
        is_b = cols >= n_cond
        r_all = np.concatenate([rows, cols[is_b]])
        c_all = np.concatenate([cols, rows[is_b]])
        self._b_mask = is_b
        # mapping[i]: the nonzero that input entry i lands in
        self.sparsity, self._mapping = ca.Sparsity.triplet(n, n, r_all.tolist(), c_all.tolist(), True)
        self._mapping = np.asarray(self._mapping, dtype=np.int64)
        self.solver = ca.Linsol("kkt", "qr", self.sparsity)
        self.matrix = None

    def set(self, values: np.ndarray) -> None:
        v = np.concatenate([values, values[self._b_mask]])
        nz = np.zeros(self.sparsity.nnz())
        np.add.at(nz, self._mapping, v)
        self.matrix = ca.DM(self.sparsity, nz)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        """M^-1 rhs; a structurally or numerically singular M raises LinAlgError (the datum)."""
        try:
            x = self.solver.solve(self.matrix, ca.DM(rhs)).full()
        except RuntimeError as e:  # CasADi reports a failed factorisation this way
            raise np.linalg.LinAlgError(f"the bordered system is singular ({e})") from None
        return x

    def inverse_columns(self, columns: np.ndarray, chunk: int = 2000):
        """Yield (columns, M^-1[:, columns]) for the given indices, chunk by chunk."""
        n = self.nc + self.nu
        for s in range(0, len(columns), chunk):
            idx = columns[s:s + chunk]
            rhs = np.zeros((n, len(idx)))
            rhs[idx, np.arange(len(idx))] = 1.0
            yield idx, self.solve(rhs)
