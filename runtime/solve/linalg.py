"""The sparse bordered (KKT) system of the Gauss-Helmert adjustment: the general route on
CasADi's sparse QR (below); the dense block elimination by levels (BlockTridiagonal),
which the starting values' reduced system of the independent models (runtime/models/start.py)
is factored with; and the dense Cholesky kernels (scipy.linalg's BLAS/LAPACK) both it and
the nested-dissection fronts of the points' elimination (runtime/solve/multifrontal.py,
runtime/solve/schur.py: what the developed, classical and bundle adjustments take) build on.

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

from functools import lru_cache

import casadi as ca
import numpy as np
from scipy.linalg.blas import dsyrk, dtrsm
from scipy.linalg.lapack import dpocon, dpotrf, dpotri
from threadpoolctl import ThreadpoolController

from .. import fast_paths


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


def _gather(ptr: np.ndarray, val: np.ndarray, idx: np.ndarray) -> np.ndarray:
    """val[ptr[i]:ptr[i + 1]] for every i in idx, concatenated (CSR rows)."""
    lo, cnt = ptr[idx], ptr[idx + 1] - ptr[idx]
    ends = np.cumsum(cnt)
    return val[np.arange(int(ends[-1]) if len(ends) else 0) - np.repeat(ends - cnt - lo, cnt)]


def _levels(n_sn: int, node: np.ndarray, edge: np.ndarray, from_front: bool = False) -> np.ndarray:
    """Breadth-first levels of a graph on n_sn nodes whose edges are cliques ("hyperedges":
    incidences node i in edge[i]; an ordinary edge is a clique of two), from a
    pseudo-peripheral node of each connected part (from_front: from the whole far front,
    the last level of a search from the part's first node), the parts one after another:
    every clique's nodes lie in the same or in neighbouring levels. Cliques, because a
    point couples all of its photos' variables: its tens of members stand for the hundreds
    of pairs between them."""
    n_edge = int(edge.max()) + 1 if len(edge) else 0
    order = np.argsort(node, kind="stable")
    edges_of, nptr = edge[order], np.searchsorted(node[order], np.arange(n_sn + 1))
    order = np.argsort(edge, kind="stable")
    nodes_of, eptr = node[order], np.searchsorted(edge[order], np.arange(n_edge + 1))

    def bfs(start):
        """The distance of every node reached from start (-1: not reached) and the last front,
        a whole front at a time; each clique is expanded once, by the first front to meet it."""
        dist = np.full(n_sn, -1, dtype=np.int64)
        dist[start] = 0
        done = np.zeros(n_edge, dtype=bool)
        front = np.atleast_1d(np.asarray(start, dtype=np.int64))
        d = 0
        while True:
            met = np.zeros(n_edge, dtype=bool)
            met[_gather(nptr, edges_of, front)] = True
            met &= ~done
            done |= met
            new = np.zeros(n_sn, dtype=bool)
            new[_gather(eptr, nodes_of, np.flatnonzero(met))] = True
            new &= dist < 0
            w = np.flatnonzero(new)
            if not len(w):
                return dist, front
            d += 1
            dist[w] = d
            front = w

    lev = np.full(n_sn, -1, dtype=np.int64)
    base = 0
    for s in range(n_sn):
        if lev[s] >= 0:
            continue
        _, last = bfs(s)
        dist, _ = bfs(last if from_front else int(last.min()))  # from far: fewer, wider-balanced levels
        idx = np.flatnonzero(dist >= 0)
        val = dist[idx]
        lev[idx] = base + val
        base += int(val.max()) + 1
    return lev


def selected_inverse_blocktridiagonal(rows, cols, vals, supernode, n_sn):
    """Blocks of the inverse G of a sparse symmetric (possibly indefinite) matrix given by
    triplets (duplicates add up): the entries of G between variables of the same or of
    neighbouring breadth-first levels of the supernode graph (levels_of, BlockTridiagonal).
    Returns a function g(a, b) of index arrays (m, na), (m, nb) giving the (m, na, nb)
    entries, or None if the levels do not make the matrix block tridiagonal or a level is
    singular."""
    level = levels_of(rows, cols, supernode, n_sn)
    if level is None:
        return None
    bt = BlockTridiagonal(level, supernode, rows, cols)
    try:
        bt.factor(vals)
    except np.linalg.LinAlgError:
        return None
    return bt.selected_inverse()


def levels_of(rows, cols, supernode, n_sn):
    """The breadth-first level (_levels) of every variable of a sparse symmetric matrix
    given by its entries' rows and cols, the variables grouped into supernodes (a
    supernode's variables share a level); None if an entry joins levels that are not
    neighbours (cannot happen for levels of this graph, kept as a guard)."""
    return levels_of_cliques([], rows, cols, supernode, n_sn)


def unique_rows(a: np.ndarray):
    """np.unique(a, axis=0, return_inverse=True) for a 2-d integer or boolean array: the
    same rows in the same (lexicographic) order, by one lexsort (np.unique with an axis
    sorts a structured view, slower on the setup's small arrays)."""
    order = np.lexsort(a.T[::-1])
    s = a[order]
    new = np.empty(len(s), dtype=bool)
    new[:1] = True
    np.any(s[1:] != s[:-1], axis=1, out=new[1:])
    inv = np.empty(len(s), dtype=np.int64)
    inv[order] = np.cumsum(new) - 1
    return s[new], inv


def levels_of_cliques(cliques, rows, cols, supernode, n_sn, from_front: bool = False):
    """levels_of for a matrix whose entries are, besides rows and cols, every pair of
    variables within a row of each of the cliques ((m, c) arrays of variables): the
    same levels, found from the cliques' m c members instead of their m c^2 entries.

    from_front: the levels grown from the whole far front of each part instead of from
    one node of it. A block's far end is a row of photos across its strips; grown from a
    corner the levels sweep the block diagonally, wider in the middle (the 400-model
    bundle: largest level 444 variables, the sum of the cubes of the level sizes -- the
    elimination's cost -- 2.6e8; from the front 354 and 1.8e8, at 1600 models 7.0e8 and
    5.6e8). Only for a definite matrix, whose leading blocks are all regular: in an
    indefinite one a leading level of many supernodes can be singular where a single
    supernode is not (seen: gauss_helmert._cofactors_schur's matrix of a 6-model classical
    block, its first level's eigenvalues +-0.21), and the elimination does not pivot
    across levels."""
    rows, cols = np.asarray(rows), np.asarray(cols)
    code = supernode[rows] * n_sn
    code += supernode[cols]
    code.sort()  # sort and drop repeats: np.unique hashes, slower here
    code = code[np.concatenate([[True], code[1:] != code[:-1]])] if len(code) else code
    a, b = code // n_sn, code % n_sn
    keep = a != b  # the edges between supernodes (dropped after the repeats: fewer to look at)
    a, b = a[keep], b[keep]
    node, edge = [a, b], [np.arange(len(a))] * 2
    n_edge = len(a)
    members = [supernode[c] for c in cliques]
    for m in members:
        node.append(m.ravel())
        edge.append(np.repeat(n_edge + np.arange(m.shape[0]), m.shape[1]))
        n_edge += m.shape[0]
    lev_sn = _levels(n_sn, np.concatenate(node), np.concatenate(edge), from_front)
    if np.any(np.abs(lev_sn[a] - lev_sn[b]) > 1):
        return None
    for m in members:
        lm = lev_sn[m]
        if np.any(lm.max(axis=1) - lm.min(axis=1) > 1):
            return None
    return lev_sn[supernode]


#: A level whose equilibrated 1-norm condition exceeds this counts as singular. The
#: blocks mix units (metres, radians, correlates per mm^2), hence the scaling. The limit
#: leaves orders of magnitude on both sides: regular 400-model blocks of all three methods
#: stay many orders below it, a block without datum far above (tests/test_schur.py).
SINGULAR_CONDITION = 1e15


def _equilibration(S: np.ndarray):
    """s = R^-1/2, R the rows' largest magnitudes (S symmetric), and ||s S s||_1. The
    column sums of |s S s| as s_j (s^T |S|)_j: one |S| and a product, no scaled copies."""
    A = np.abs(S)
    r = A.max(axis=1)
    s = 1.0 / np.sqrt(np.where(r > 0, r, 1.0))
    return s, float(((s @ A) * s).max())


def summed_into(buf: np.ndarray | None, n: int, place: np.ndarray, vals: np.ndarray) -> np.ndarray:
    """The n sums of vals by their places (flat, of one length), in buf when it is given
    (and of length n), else in a new array. Each iteration's factor() sums millions of
    values into the same slots: np.add.at into a kept buffer, where np.bincount would make
    a new array each time and, in a fresh process, pay its page faults."""
    if buf is None or len(buf) != n:
        buf = np.zeros(n)
    else:
        buf.fill(0.0)
    np.add.at(buf, place.ravel(), vals)
    return buf


def symmetric_from_lower(A: np.ndarray) -> np.ndarray:
    """The symmetric matrix whose lower triangle A holds (of a C upper triangle: pass A.T)."""
    L = np.tril(A)
    return L + np.tril(L, -1).T


def _scaled_condition(S: np.ndarray, Sinv: np.ndarray) -> float:
    """cond_1 of R^-1/2 S R^-1/2 (_equilibration), from the inverse already at hand: O(n^2)."""
    s, a = _equilibration(S)
    b = (((1.0 / s) @ np.abs(Sinv)) / s).max()  # ||s^-1 S^-1 s^-1||_1, the same way
    return float(a * b)


class _NotDefinite(Exception):
    pass


class BlockTridiagonal:
    """A sparse symmetric (possibly indefinite) matrix, block tridiagonal in the given
    levels, with a fixed pattern (entries' rows and cols; duplicates add up): where each
    entry lands in the dense level blocks is worked out once, each factor() only sums the
    values into place (the pattern of an adjustment is the same in every iteration).

    factor() runs the forward elimination Sigma_i = D_i - U_{i-1}^T Sigma_{i-1}^-1 U_{i-1}
    (dense LU with partial pivoting for each level: indefinite levels are fine);
    solve() the block forward and back substitution; selected_inverse() the backward
    recursion G_{i,i+1} = -Sigma_i^-1 U_i G_{i+1,i+1}, G_ii = Sigma_i^-1 - G_{i,i+1} U_i^T
    Sigma_i^-1 for the entries of the inverse between the same or neighbouring levels.
    Cost: the sum of the cubes of the level sizes.

    A matrix known to be definite (definite = +1 or -1: sign * matrix positive definite)
    is factored by block Cholesky instead, of M = sign * matrix: M_i = L_i L_i^T,
    V_i = L_i^-1 sign U_i, M_{i+1} = sign D_{i+1} - V_i^T V_i -- n^3/3 + n^2 m + n m^2 / 2
    per level (potrf, trsm, syrk) where the explicit inverse, W and U^T W take
    2 n^3 + 2 n^2 m + 2 n m^2 -- and Sigma_i^-1 (potri) and W_i are formed only when
    selected_inverse() asks (once per adjustment, for its accuracy estimate: there they
    cost more than reusing the LU path's, less than the LU path's factorisations of the
    iterations save). A level that turns out not definite (a rounding-level singular
    matrix) sends the whole matrix to the LU path above."""

    def __init__(self, level, supernode, rows=None, cols=None, definite: int = 0):
        """rows, cols: the pattern; without them the caller places its entries itself
        (places) and passes them placed (factor_placed). definite: +1 or -1 for a matrix
        known to be positive or negative definite, 0 otherwise."""
        n = len(level)
        self.level = level
        order = np.lexsort((np.arange(n), supernode, level))
        n_lev = int(level.max()) + 1
        size = np.bincount(level, minlength=n_lev)
        first = np.concatenate([[0], np.cumsum(size)])
        pos = np.empty(n, dtype=np.int64)
        pos[order] = np.arange(n) - first[level[order]]
        self.n_lev, self.size, self.pos = n_lev, size, pos
        self.members = [order[first[i]:first[i + 1]] for i in range(n_lev)]
        nxt = np.concatenate([size[1:], [0]])
        d_off = np.concatenate([[0], np.cumsum(size * size + size * nxt)])[:-1]
        u_off = d_off + size * size
        self.d_off, self.u_off, self.total = d_off, u_off, int((size * size + size * nxt).sum())
        # a variable's start of row in its level's D and U block
        self.row_d, self.row_u = d_off[level] + pos * size[level], u_off[level] + pos * nxt[level]
        if rows is not None:
            self.place = self.places(np.asarray(rows), np.asarray(cols))
        self.definite = definite
        self.Sinv = self.L = None
        self._buf = None  # the summed values, kept from one factor to the next

    def places(self, rows, cols):
        """Where in the level blocks each entry (rows, cols) lands -- index arrays that
        broadcast against each other, e.g. (m, c, 1) and (m, 1, c) for all pairs within
        each row of an (m, c) array, without writing the pairs out. An entry below the
        block diagonal (the mirror of one in a U block) is not read: it goes to the slot
        self.total, past the blocks (cheaper than selecting the others every iteration)."""
        lr, lc = self.level[rows], self.level[cols]
        place = np.where(lc == lr, self.row_d[rows], self.row_u[rows]) + self.pos[cols]
        return np.where(lc >= lr, place, self.total)

    def factor(self, vals) -> None:
        """Raises LinAlgError for a singular level (a singular matrix, or an ordering that
        meets a singular leading block: the caller falls back to a pivoting sparse solver)."""
        self.factor_placed(self.place, np.asarray(vals))

    def factor_placed(self, place, vals) -> None:
        """factor() from values placed by places() (flat, of one length)."""
        self._buf = buf = summed_into(self._buf, self.total + 1, place, vals)
        size = self.size
        self.U = [buf[self.u_off[i]:self.u_off[i] + size[i] * size[i + 1]].reshape(size[i], size[i + 1])
                  for i in range(self.n_lev - 1)]
        D = [buf[self.d_off[i]:self.d_off[i] + size[i] * size[i]].reshape(size[i], size[i])
             for i in range(self.n_lev)]
        self.Sinv = self.W = self.L = self.V = None
        if self.definite and fast_paths.ENABLED:
            try:
                self._factor_cholesky(D)
                self.U = None  # selected_inverse() has W from V
                return
            except _NotDefinite:
                self.L = self.V = None
        self._factor_lu(D)

    def _factor_cholesky(self, D) -> None:
        """Raises _NotDefinite for a level that is not (numerically) definite, LinAlgError
        for a definite but singular one."""
        sign = float(self.definite)
        self.L, self.V = [], []
        for i in range(self.n_lev):
            # M_i in a fresh array (D stays for the LU path if this one gives up): its lower
            # triangle gets the update and then the factor in place, the upper keeps sign D_i
            Li = sign * D[i]
            if i:
                syrk_lower(Li, self.V[i - 1])
            # the same singularity test as the LU path's, cond_1 of the equilibrated level,
            # by LAPACK's estimate from the factor of s M s, whose factor is s L
            s, anorm = _equilibration(symmetric_from_lower(Li))
            if cholesky_lower(Li) != 0:
                raise _NotDefinite
            if not rcond(s[:, None] * Li, anorm) * SINGULAR_CONDITION >= 1.0:
                raise np.linalg.LinAlgError("singular level")  # also a NaN estimate
            self.L.append(Li)
            if i + 1 < self.n_lev:
                Vi = sign * self.U[i]
                solve_lower(Li, Vi)
                self.V.append(Vi)

    def _factor_lu(self, D) -> None:
        self.Sinv, self.W = [], []  # W_i = Sigma_i^-1 U_i
        for i in range(self.n_lev):
            Di = D[i]
            Si = Di if i == 0 else Di - self.U[i - 1].T @ self.W[i - 1]
            Sinv = np.linalg.inv(Si)
            if not np.all(np.isfinite(Sinv)) or _scaled_condition(Si, Sinv) > SINGULAR_CONDITION:
                raise np.linalg.LinAlgError("singular level")
            self.Sinv.append(Sinv)
            if i + 1 < self.n_lev:
                self.W.append(Sinv @ self.U[i])

    def solve(self, r: np.ndarray) -> np.ndarray:
        if self.L is not None:
            return self._solve_cholesky(r)
        z = []
        for i in range(self.n_lev):
            ri = r[self.members[i]]
            z.append(ri if i == 0 else ri - self.W[i - 1].T @ z[i - 1])
        x = np.empty_like(r)
        xn = None
        for i in range(self.n_lev - 1, -1, -1):
            xi = self.Sinv[i] @ z[i]
            if xn is not None:
                xi = xi - self.W[i] @ xn
            x[self.members[i]] = xi
            xn = xi
        return x

    def _solve_cholesky(self, r: np.ndarray) -> np.ndarray:
        """M x = sign r by the block forward (L_i z_i = sign r_i - V_{i-1}^T z_{i-1}) and
        back (L_i^T x_i = z_i - V_i x_{i+1}) substitution."""
        sign = float(self.definite)
        z = []
        for i in range(self.n_lev):
            zi = sign * r[self.members[i]]
            if i:
                zi -= self.V[i - 1].T @ z[i - 1]
            solve_lower(self.L[i], zi)
            z.append(zi)
        x = np.empty_like(r)
        for i in range(self.n_lev - 1, -1, -1):
            xi = z[i]
            if i + 1 < self.n_lev:
                xi -= self.V[i] @ xn
            solve_lower(self.L[i], xi, transpose=True)
            x[self.members[i]] = xi
            xn = xi
        return x

    def selected_inverse(self):
        """g(a, b): entries (m, na, nb) of the inverse for index arrays (m, na), (m, nb)
        whose variables lie in the same or neighbouring levels; None if any pair does not."""
        n_lev, size, level, pos = self.n_lev, self.size, self.level, self.pos
        if self.L is not None:  # after a Cholesky factor(): Sigma_i^-1 = sign M_i^-1, W_i = Sigma_i^-1 U_i
            sign = float(self.definite)
            self.Sinv = [sign * cholesky_inverse(Li) for Li in self.L]
            # W_i = Sigma_i^-1 U_i = sign L_i^-T L_i^-1 U_i = L_i^-T V_i
            self.W = self.V
            for Li, Wi in zip(self.L, self.W):
                solve_lower(Li, Wi, transpose=True)
            self.L = self.V = None  # what the LU path's solve() needs is at hand: the memory back
        # level i's rows of the inverse, [G_ii | G_i,i+1], one after the other in flat, each
        # block computed in its place (no lists of blocks to join: 40 MB at 1600 models)
        width = size + np.concatenate([size[1:], [0]])
        off = np.concatenate([[0], np.cumsum(size * width)])
        flat = np.empty(int(off[-1]))
        rows = [flat[off[i]:off[i + 1]].reshape(size[i], width[i]) for i in range(n_lev)]
        rows[-1][:] = self.Sinv[-1]
        for i in range(n_lev - 2, -1, -1):
            Gd, Go = rows[i][:, :size[i]], rows[i][:, size[i]:]
            np.matmul(self.W[i], rows[i + 1][:, :size[i + 1]], out=Go)
            np.negative(Go, out=Go)
            np.matmul(Go, self.W[i].T, out=Gd)
            np.subtract(self.Sinv[i], Gd, out=Gd)

        # an entry (x, y) with level[x] <= level[y] is at row_of[x] + pos[y] in flat, plus
        # size[level[x]] when y is in the next level; per variable once, so that g does only
        # a few operations on its (m, na, nb) entries (millions, for the clusters' blocks)
        row_of = off[level] + pos * width[level]
        row_next = row_of + size[level]

        def g(ia, ib):
            ia, ib = np.asarray(ia), np.asarray(ib)
            la, lb = level[ia][:, :, None], level[ib][:, None, :]
            if la.size and lb.size and (np.abs(la - lb) > 1).any():
                return None
            pa, pb = pos[ia][:, :, None], pos[ib][:, None, :]
            a_first = np.where(la == lb, row_of[ia][:, :, None] + pb, row_next[ia][:, :, None] + pb)
            return flat[np.where(la <= lb, a_first, row_next[ib][:, None, :] + pa)]

        return g


def cholesky_lower(A: np.ndarray) -> int:
    """A's lower triangle <- its Cholesky factor L (A = L L^T), in place; the upper triangle
    is neither read nor written. A C- or Fortran-contiguous (LAPACK then works on it, or on
    its transpose's upper triangle, without a copy). LAPACK's info: 0, or > 0 where A is
    not positive definite."""
    if A.flags.f_contiguous:
        _, info = dpotrf(A, lower=1, clean=0, overwrite_a=1)
    else:
        assert A.flags.c_contiguous
        _, info = dpotrf(A.T, lower=0, clean=0, overwrite_a=1)
    return info


def _triangle(L: np.ndarray):
    """L (whose lower triangle is read) as LAPACK takes it without a copy: L itself and
    'lower' when Fortran-ordered, else its transpose and 'upper'."""
    return (L, True) if L.flags.f_contiguous else (L.T, False)


def solve_lower(L: np.ndarray, B: np.ndarray, transpose: bool = False) -> None:
    """B <- L^-1 B (L^-T B with transpose), in place; L lower triangular (n, n), C- or
    Fortran-ordered, B (n,) or (n, k) C-contiguous: the right-hand-side form on B^T,
    B^T <- B^T L^-T, whose Fortran-ordered B^T is B's own storage."""
    assert B.flags.c_contiguous and B.dtype == np.float64
    if B.size == 0:
        return
    a, lower = _triangle(L)
    # op(a) must be L^T (L^-1 B) or L (L^-T B); a is L or L^T
    dtrsm(1.0, a, B.reshape(1, -1) if B.ndim == 1 else B.T, side=1, lower=lower,
          trans_a=int(lower != transpose), overwrite_b=1)


def syrk_lower(C: np.ndarray, V: np.ndarray) -> None:
    """C's lower triangle <- that of C - V^T V, in place (V (k, n) C-contiguous, C (n, n)
    C- or Fortran-contiguous)."""
    assert V.flags.c_contiguous and V.shape[1] == C.shape[0]
    if C.size == 0 or V.shape[0] == 0:
        return
    assert C.flags.f_contiguous or C.flags.c_contiguous
    c, lower = (C, True) if C.flags.f_contiguous else (C.T, False)
    dsyrk(-1.0, V.T, beta=1.0, c=c, trans=0, lower=lower, overwrite_c=1)


def rcond(L: np.ndarray, anorm: float) -> float:
    """LAPACK's estimate of 1 / cond_1 of L L^T from its Cholesky factor L (lower triangle,
    C- or Fortran-ordered), ||L L^T||_1 = anorm given: O(n^2). NaN if LAPACK fails."""
    a, lower = _triangle(L)
    rc, info = dpocon(a, anorm, uplo="L" if lower else "U")
    return rc if info == 0 else float("nan")


def cholesky_inverse(L: np.ndarray) -> np.ndarray:
    """(L L^T)^-1 from its Cholesky factor L (lower triangle, C- or Fortran-ordered)."""
    a, lower = _triangle(L)
    inv, info = dpotri(a, lower=lower)
    if info != 0:
        raise np.linalg.LinAlgError("singular Cholesky factor")
    # the triangle LAPACK wrote; the other one is the factor's leftover
    return symmetric_from_lower(inv if lower else inv.T)


@lru_cache(maxsize=None)
def _thread_pools() -> ThreadpoolController:
    """The loaded BLAS libraries' thread pools (numpy's and scipy's OpenBLAS), found once:
    a controller per use inspects every loaded library again, and single_threaded_blas()
    is entered in every iteration's factor, solve and cofactors."""
    return ThreadpoolController()


def single_threaded_blas():
    """A context manager: BLAS on one thread for the block eliminations, the previous
    counts restored on exit. Their dense blocks are a few hundred wide, where threads gain
    little, and on a busy machine OpenBLAS's spinning threads slow the elimination by
    an order of magnitude."""
    return _thread_pools().limit(limits=1, user_api="blas")
