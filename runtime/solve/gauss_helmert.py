"""The Gauss-Helmert model by correlates (eqs 1-12), for any set of condition equations.

Conditions come in batches of like groups: n groups of k conditions each, linearised as

    A_g v_g + B_g du + W_g = 0,   v_g ~ (0, S_g),

with A_g (k x m) the partials w.r.t. the group's own m measurements (None: a group
without measurements, such as a projection centre or fixed control), S_g their
covariance, B_g (k x c) the partials w.r.t. the c unknowns in ``cols``, W_g the
misclosure. Minimising sum v_g^T S_g^-1 v_g (eq 6) gives the bordered system of eq 9
with Q_g = A_g S_g A_g^T (eq 10), solved by eliminating the points where the structure
allows (observation equations on a block of few photos by their normal equations,
runtime/solve/normal.py; any other structure in the bordered system, runtime/solve/schur.py),
else by sparse QR (runtime/solve/linalg.py); then v_g = S_g A_g^T K_g
and v^T S^-1 v = sum K_g^T Q_g K_g (no inverse of S needed, so a variance 0 is allowed).

The methods (developed, classical, bundle) differ only in the batches they build.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .. import fast_paths
from ..errors import AdjustmentError
from .linalg import KKT, selected_inverse_blocktridiagonal
from .normal import NormalSchur
from .schur import NotCovered, PointSchur, full_cofactors


def q_of(A: np.ndarray, S: np.ndarray) -> np.ndarray:
    """Q = A S A^T per group, (n, k, k)."""
    # (A S) A^T as two batched products: einsum of three operands sums the triple
    # products in one loop, several times slower on many small groups
    return (A @ S) @ np.swapaxes(A, 1, 2)


@dataclass
class Batch:
    """One iteration's linearisation of like groups; not modified once built (Q() keeps
    its product: the solve, omega() and the accuracy estimate each ask for it). q: Q
    given by the caller, q_of(A, S) of these A and S, for batches whose A and S stay the
    same over the iterations (the bundle's image rows, control), so that it is formed once."""
    cols: np.ndarray             # (n, c) unknown columns
    B: np.ndarray                # (n, k, c)
    W: np.ndarray                # (n, k)
    A: np.ndarray | None = None  # (n, k, m)
    S: np.ndarray | None = None  # (n, m, m)
    q: np.ndarray | None = field(default=None, repr=False, compare=False)

    @property
    def n(self) -> int:
        return self.B.shape[0]

    @property
    def k(self) -> int:
        return self.B.shape[1]

    def Q(self) -> np.ndarray | None:
        if self.A is None:
            return None
        if self.q is None:
            self.q = q_of(self.A, self.S)
        return self.q


#: Up to this many unknowns the full correlation matrix is formed by default (it is dense).
FULL_CORRELATION_LIMIT = 1500


def wants_full(n_unknown: int, requested: bool | None) -> bool:
    """Whether to form the full cofactor matrix: as requested, else only for small problems."""
    return n_unknown <= FULL_CORRELATION_LIMIT if requested is None else requested


def correlation(full_q: np.ndarray | None) -> np.ndarray | None:
    """The normalized correlation matrix of a full cofactor matrix (None stays None)."""
    if full_q is None:
        return None
    d = np.sqrt(np.maximum(np.diag(full_q), 1e-300))
    return full_q / np.outer(d, d)


def corrections_of(S: np.ndarray, A: np.ndarray, K: np.ndarray) -> np.ndarray:
    """v = S A^T K per group, (n, m), for S (n, m, m), A (n, k, m), K (n, k)."""
    # S^T (A^T K) by two einsums: numpy's stacked products of tiny matrices, and an einsum of
    # three operands, are slower
    return np.einsum("nji,nj->ni", S, np.einsum("nji,nj->ni", A, K))


class GaussHelmert:
    """The bordered system of a fixed structure of batches (the same shapes every iteration)."""

    def __init__(self, batches: list[Batch], n_unknown: int, points=None):
        """points: the first column of every ground point's three unknowns (the clusters
        the Schur route eliminates); without them, for a structure it does not cover, or
        with the fast paths off (fast_paths.ENABLED), the sparse QR."""
        self.n_unknown = n_unknown
        self.offsets = []
        row = 0
        for b in batches:
            self.offsets.append(row)
            row += b.n * b.k
        self.n_cond = row
        self.redundancy = self.n_cond - n_unknown
        self._cols = [b.cols for b in batches]
        self._shapes = [(b.n, b.k, b.A is not None) for b in batches]
        self._kkt = None
        self.schur = None
        if points is not None and len(points) and fast_paths.ENABLED:
            # observation equations on a block of few photos by their normal equations and a
            # dense reduced camera system, else the point elimination of the bordered system
            for route in (NormalSchur, PointSchur):
                try:
                    self.schur = route(batches, n_unknown, self.offsets, self.n_cond, points)
                    break
                except NotCovered:
                    self.schur = None
        self._factored = None  # the batches the Schur factorisation belongs to

    @property
    def kkt(self) -> KKT:
        """The sparse QR of the whole bordered matrix, built when first needed."""
        if self._kkt is None:
            rows, cols = [], []
            for (n, k, has_a), bc, r0 in zip(self._shapes, self._cols, self.offsets):
                r = r0 + np.arange(n * k).reshape(n, k)
                if has_a:  # Q block of each group
                    rows.append(np.repeat(r, k, axis=1).ravel())
                    cols.append(np.tile(r, (1, k)).ravel())
                rows.append(np.repeat(r[:, :, None], bc.shape[1], axis=2).ravel())
                cols.append((self.n_cond + np.repeat(bc[:, None, :], k, axis=1)).ravel())
            self._kkt = KKT(self.n_cond, self.n_unknown, np.concatenate(rows), np.concatenate(cols))
        return self._kkt

    def _set_kkt(self, batches: list[Batch]) -> None:
        flat = []
        for b in batches:  # the order of the sparsity built in kkt
            Q = b.Q()
            if Q is not None:
                flat.append(Q.ravel())
            flat.append(b.B.ravel())
        self.kkt.set(np.concatenate(flat))

    def solve(self, batches: list[Batch]):
        """du and the correlates K of every batch (n, k)."""
        rhs = np.zeros(self.n_cond + self.n_unknown)  # (-W, 0); the batches' rows cover the conditions
        for b, r0 in zip(batches, self.offsets):
            np.negative(b.W.ravel(), out=rhs[r0:r0 + b.n * b.k])
        x = None
        if self.schur is not None:
            try:
                self.schur.factor(batches)
                self._factored = batches
                x = self.schur.solve(rhs)
            except np.linalg.LinAlgError:
                # a singular cluster or level: a singular system, or an ordering the
                # elimination without pivoting across levels cannot take; the QR decides
                self._factored = None
                x = None
        if x is None or not np.isfinite(x).all():
            self._factored = None  # the cofactors must not reuse a factorisation the solve did not trust
            self._set_kkt(batches)
            x = self.kkt.solve(rhs[:, None])[:, 0]
            if not np.isfinite(x).all():
                raise np.linalg.LinAlgError("singular")
        K = [x[r0:r0 + b.n * b.k].reshape(b.n, b.k) for b, r0 in zip(batches, self.offsets)]
        return x[self.n_cond:], K

    def step(self, batches: list[Batch]) -> tuple[np.ndarray, list[np.ndarray], float]:
        """One solve of an iteration: du, the correlates of every batch and omega =
        v^T S^-1 v; a singular system stops the adjustment with the datum named."""
        try:
            du, Ks = self.solve(batches)
        except np.linalg.LinAlgError:
            raise AdjustmentError("the normal equations are singular: the datum is not fixed (too little control, "
                                  "or a part of the block not connected to it)") from None
        return du, Ks, self.omega(batches, Ks)

    @staticmethod
    def corrections(b: Batch, K: np.ndarray) -> np.ndarray | None:
        """v = S A^T K per group, (n, m)."""
        return None if b.A is None else corrections_of(b.S, b.A, K)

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

        The blocks come from the solve's own point elimination (runtime/solve/schur.py,
        PointSchur.cofactors), or where that does not apply from a selected inversion of the
        bordered matrix (_cofactors_schur below); both cost linear in the points. The full
        Q_uu, when asked (small problems), from solving for the unknowns' columns. With the
        fast paths off (fast_paths.ENABLED) every block by solving for its columns."""
        if not fast_paths.ENABLED:
            return self.cofactors_by_columns(batches, unknown_groups, want_full, qvv_batches)
        blocks = None
        if self.schur is not None:
            try:
                if self._factored is not batches:
                    self.schur.factor(batches)
                    self._factored = batches
                got = self.schur.cofactors(batches, unknown_groups, qvv_batches, want_full)
            except np.linalg.LinAlgError:
                got = None
            if got is not None:
                blocks, qvv, full_q = got
        if blocks is None:
            blocks, qvv, full_q = _cofactors_schur(self, batches, unknown_groups, qvv_batches, want_full)
        if blocks is None:  # a structure the elimination does not cover: every column solved for
            return self.cofactors_by_columns(batches, unknown_groups, want_full, qvv_batches)
        return blocks, full_q, qvv

    def cofactors_by_columns(self, batches: list[Batch], unknown_groups: dict, want_full: bool,
                             qvv_batches: set[int]):
        """cofactors() by solving the bordered system for every column asked (quadratic in
        the block: kept as the reference for the tests and for other structures).
        One pass over the columns of the inverse: the unknowns' columns and the condition
        rows of the asked batches, a chunk at a time."""
        self._set_kkt(batches)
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


def _cofactors_schur(gh: GaussHelmert, batches: list[Batch], unknown_groups: dict, qvv_batches: set[int],
                     want_full: bool = False):
    """The blocks of the inverse of the bordered matrix M = [[Q, B], [B^T, 0]] that
    cofactors() needs, without solving for its columns.

    The variables of M (correlates K and unknowns du) split into one cluster per point
    (its three unknowns and the correlates of the condition groups that involve it) and the
    rest ("camera": the other unknowns and the correlates of groups without a point). With
    M = [[D, E], [E^T, C]], D block diagonal by point, the Schur complement
    S = C - E^T D^-1 E is sparse (it couples neighbouring models and photos only) and
    M^-1 = [[D^-1 + Y G Y^T, -Y G], [-G Y^T, G]] with G = S^-1, Y = D^-1 E. Only the
    blocks of G between neighbours are needed; S is block tridiagonal in the levels of a
    breadth-first search over its graph, and those blocks come from a selected inversion
    (runtime/solve/linalg.py). With want_full (small problems) the whole G is formed, densely,
    and with it the full Q_uu. Returns Nones for a structure it does not cover (a
    condition group involving two points, or no points at all)."""
    nu = gh.n_unknown
    loc = np.full(nu, -1, dtype=np.int64)       # point of each unknown column, -1: camera
    pstart = []
    point_keys = [key for key in unknown_groups if key[0] == "point"]
    for i, key in enumerate(point_keys):
        cols = np.asarray(unknown_groups[key], dtype=np.int64)
        if len(cols) != 3 or np.any(np.diff(cols) != 1) or np.any(loc[cols] >= 0):
            return None, None, None
        loc[cols] = i
        pstart.append(cols[0])
    if not point_keys:
        return None, None, None
    pstart = np.array(pstart, dtype=np.int64)
    n_pt = len(point_keys)
    cam_cols = np.flatnonzero(loc < 0)
    cam_of_col = np.full(nu, -1, dtype=np.int64)
    cam_of_col[cam_cols] = np.arange(len(cam_cols))
    n_cam = len(cam_cols)

    # classify every condition group: the point it involves, or a camera group
    per_point = []   # (point, batch, group, mask pattern)
    cam_groups = []  # (batch, group indices)
    patterns = []
    for bi, b in enumerate(batches):
        L = loc[b.cols]
        pmax = L.max(axis=1)
        pmin = np.where(L >= 0, L, np.iinfo(np.int64).max).min(axis=1)
        if np.any((pmax >= 0) & (pmin != pmax)):
            return None, None, None
        pat, pat_id = np.unique(L >= 0, axis=0, return_inverse=True)
        patterns.append(pat)
        g = np.flatnonzero(pmax >= 0)
        per_point.append(np.stack([pmax[g], np.full(len(g), bi), g, pat_id.ravel()[g]], axis=1))
        gc = np.flatnonzero(pmax < 0)
        if len(gc):
            cam_groups.append((bi, gc))
    # camera indices of the correlates of camera groups
    cam_row = {}
    for bi, gc in cam_groups:
        k = batches[bi].k
        cam_row[bi] = (gc, n_cam + np.arange(len(gc) * k).reshape(len(gc), k))
        n_cam += len(gc) * k

    entries = np.concatenate(per_point) if per_point else np.zeros((0, 4), dtype=np.int64)
    entries = entries[np.lexsort((entries[:, 2], entries[:, 1], entries[:, 0]))]
    starts = np.searchsorted(entries[:, 0], np.arange(n_pt + 1))
    if np.any(np.diff(starts) == 0):
        return None, None, None  # a point in no condition
    sigs: dict[tuple, list[int]] = {}
    for p in range(n_pt):
        e = entries[starts[p]:starts[p + 1]]
        sigs.setdefault(tuple(e[:, 1].tolist()) + tuple(e[:, 3].tolist()), []).append(p)

    S_r, S_c, S_v = [], [], []
    clusters = []
    for sig, pts in sigs.items():
        pts = np.array(pts)
        m = len(sig) // 2
        kinds = [(sig[j], sig[m + j]) for j in range(m)]
        e = np.stack([entries[starts[pts] + j] for j in range(m)], axis=1)  # (n_s, m, 4)
        ks = [batches[bi].k for bi, _ in kinds]
        nK = sum(ks)
        sz = nK + 3
        ns = len(pts)
        D = np.zeros((ns, sz, sz))
        Es, ccs, krow = [], [], []
        off = 0
        for j, (bi, pid) in enumerate(kinds):
            b, g, k = batches[bi], e[:, j, 2], ks[j]
            mask = patterns[bi][pid]
            if b.A is not None:
                D[:, off:off + k, off:off + k] = b.Q()[g] if b.n == len(g) else np.einsum(
                    "nij,njk,nlk->nil", b.A[g], b.S[g], b.A[g])
            Bg = b.B[g]                                     # (n_s, k, c)
            lcols = b.cols[g][:, mask] - pstart[pts][:, None]  # (n_s, nl) in 0..2
            for q in range(lcols.shape[1]):
                rows = np.arange(k)
                np.add.at(D, (np.arange(ns)[:, None], off + rows[None, :], nK + lcols[:, q:q + 1]),
                          Bg[:, :, np.flatnonzero(mask)[q]])
            E = np.zeros((ns, sz, int((~mask).sum())))
            E[:, off:off + k, :] = Bg[:, :, ~mask]
            Es.append(E)
            ccs.append(cam_of_col[b.cols[g][:, ~mask]])
            krow.append((bi, g, off, k))
            off += k
        D[:, nK:, :nK] = np.swapaxes(D[:, :nK, nK:], 1, 2)
        E = np.concatenate(Es, axis=2)
        cc = np.concatenate(ccs, axis=1)
        Dinv = np.linalg.inv(D)
        Y = Dinv @ E
        T = -np.swapaxes(E, 1, 2) @ Y
        nn = cc.shape[1]
        S_r.append(np.repeat(cc, nn, axis=1).ravel())
        S_c.append(np.tile(cc, (1, nn)).ravel())
        S_v.append(T.ravel())
        clusters.append((pts, Dinv, Y, cc, krow, nK))
    for bi, gc in cam_groups:
        b = batches[bi]
        gc, rk = cam_row[bi]
        cc = cam_of_col[b.cols[gc]]
        k, c = b.k, b.cols.shape[1]
        r = np.repeat(rk[:, :, None], c, axis=2)
        cl = np.repeat(cc[:, None, :], k, axis=1)
        S_r += [r.ravel(), cl.ravel()]
        S_c += [cl.ravel(), r.ravel()]
        S_v += [b.B[gc].ravel(), b.B[gc].ravel()]
        if b.A is not None:
            S_r.append(np.repeat(rk, k, axis=1).ravel())
            S_c.append(np.tile(rk, (1, k)).ravel())
            S_v.append(b.Q()[gc].ravel())
    S_r, S_c, S_v = np.concatenate(S_r), np.concatenate(S_c), np.concatenate(S_v)

    # supernodes: a camera group's correlates with the columns only it involves; other
    # camera columns by their unknown group
    sn = np.full(n_cam, -1, dtype=np.int64)
    n_sn = 0
    count = np.zeros(nu, dtype=np.int64)
    for bi, _ in cam_groups:
        gc, _ = cam_row[bi]
        np.add.at(count, batches[bi].cols[gc].ravel(), 1)
    for bi, _ in cam_groups:
        gc, rk = cam_row[bi]
        cols = batches[bi].cols[gc]
        for j in range(len(gc)):
            sn[rk[j]] = n_sn
            own = cam_of_col[cols[j][count[cols[j]] == 1]]
            sn[own[sn[own] < 0]] = n_sn
            n_sn += 1
    for key, cols in unknown_groups.items():
        if key[0] == "point":
            continue
        ci = cam_of_col[np.asarray(cols, dtype=np.int64)]
        ci = ci[(ci >= 0)]
        ci = ci[sn[ci] < 0]
        if len(ci):
            sn[ci] = n_sn
            n_sn += 1
    free = np.flatnonzero(sn < 0)
    sn[free] = n_sn + np.arange(len(free))
    n_sn += len(free)

    G = selected_inverse_blocktridiagonal(S_r, S_c, S_v, sn, n_sn)
    if G is None:
        return None, None, None

    blocks = {}
    for key, cols in unknown_groups.items():
        if key[0] == "point":
            continue
        ci = cam_of_col[np.asarray(cols, dtype=np.int64)]
        got = G(ci[None, :], ci[None, :])
        if got is None:  # a group across levels that are not neighbours
            return None, None, None
        blocks[key] = -got[0]
    qkk = {i: np.zeros((batches[i].n, batches[i].k, batches[i].k)) for i in qvv_batches}
    for pts, Dinv, Y, cc, krow, nK in clusters:
        X = Dinv + Y @ G(cc, cc) @ np.swapaxes(Y, 1, 2)
        Xu = -X[:, nK:, nK:]
        for p, x in zip(pts, Xu):
            blocks[point_keys[p]] = x
        for bi, g, off, k in krow:
            if bi in qkk:
                qkk[bi][g] = X[:, off:off + k, off:off + k]
    for bi, _ in cam_groups:
        if bi in qkk:
            gc, rk = cam_row[bi]
            qkk[bi][gc] = G(rk, rk)
    qvv = {}
    for i, q in qkk.items():
        b = batches[i]
        SA = np.einsum("nij,nkj->nik", b.S, b.A)
        qvv[i] = np.einsum("nik,nkl,nil->ni", SA, q, SA)
    full_q = None
    if want_full:
        Sd = np.zeros((n_cam, n_cam))
        np.add.at(Sd, (S_r, S_c), S_v)
        pcols = np.concatenate([np.asarray(unknown_groups[k], dtype=np.int64) for k in point_keys])
        full_q = full_cofactors(np.linalg.inv(Sd), [(pts, Dinv, Y, cc, nK) for pts, Dinv, Y, cc, _, nK in clusters],
                                n_pt, cam_cols, pcols, nu)
    return blocks, qvv, full_q


def inverse_columns(gh: GaussHelmert, batches: list[Batch], rows: np.ndarray, chunk: int = 32):
    """Yield (start, M^-1[:, rows[start:start + chunk]]) of the bordered matrix M of ``batches``:
    one solve per column with the solve's own factorisation (the point elimination, linear in
    the block) where it is at hand for these batches, else with the sparse QR. Only the
    columns asked for, never the whole inverse; a chunk at a time, so that the dense columns
    stay small beside the system."""
    n = gh.n_cond + gh.n_unknown
    schur = gh.schur if gh.schur is not None and gh._factored is batches else None
    if schur is None:
        gh._set_kkt(batches)
    for s in range(0, len(rows), chunk):
        idx = rows[s:s + chunk]
        if schur is not None:
            X = np.empty((n, len(idx)))
            e = np.zeros(n)
            for j, r in enumerate(idx):
                e[r] = 1.0
                X[:, j] = schur.solve(e)
                e[r] = 0.0
            yield s, X
        else:
            rhs = np.zeros((n, len(idx)))
            rhs[idx, np.arange(len(idx))] = 1.0
            yield s, gh.kkt.solve(rhs)


def influence(gh: GaussHelmert, batches: list[Batch], batch: int, groups: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """-(M^-1)[unknowns cols, correlates of the groups]: (len(groups), k, len(cols)).

    A change dW of group g's misclosure moves the unknowns by X_g dW (X_g this function's
    block of g); an error e in the group's measurements changes W by A_g e (to first order),
    so X_g A_g e is its effect on the unknowns (Q_uu B^T Q^-1 A e, the Gauss-Markov
    Q_xx A^T P e of a Gauss-Helmert model). Only the columns of the groups asked for."""
    b, r0, nc = batches[batch], gh.offsets[batch], gh.n_cond
    groups = np.asarray(groups, dtype=np.int64)
    cols = np.asarray(cols, dtype=np.int64)
    rows = (r0 + groups[:, None] * b.k + np.arange(b.k)).ravel()
    out = np.empty((len(rows), len(cols)))
    for s, X in inverse_columns(gh, batches, rows):
        out[s:s + X.shape[1]] = -X[nc + cols].T
    return out.reshape(len(groups), b.k, len(cols))


def cofactor_block(gh: GaussHelmert, batches: list[Batch], cols) -> np.ndarray:
    """Q_uu[cols, cols], the cofactors of some unknowns jointly (-M^-1 of their columns), by
    solving for those columns only: for blocks the accuracy estimate did not ask for."""
    cols = np.asarray(cols, dtype=np.int64)
    nc = gh.n_cond
    out = np.empty((len(cols), len(cols)))
    for s, X in inverse_columns(gh, batches, nc + cols):
        out[:, s:s + X.shape[1]] = -X[nc + cols]
    return 0.5 * (out + out.T)



def correlate_blocks(gh: GaussHelmert, batches: list[Batch], keys, entries: int = 20_000_000) -> list[np.ndarray]:
    """Q_KK of each condition group (batch, group) in keys: (M^-1)[its correlates, its correlates],
    k x k jointly (the cofactors of the group's corrections are S A^T Q_KK A S, all of them, not
    only their diagonal as cofactors() keeps), by solving for those rows only, as many a solve as
    ``entries`` of the inverse's columns allow (the sparse QR factors once a solve)."""
    rows = [gh.offsets[bi] + int(g) * batches[bi].k + np.arange(batches[bi].k) for bi, g in keys]
    if not rows:
        return []
    chunk = max(32, entries // (gh.n_cond + gh.n_unknown))
    flat = np.concatenate(rows)
    owner = np.repeat(np.arange(len(rows)), [len(r) for r in rows])
    start = np.concatenate([[0], np.cumsum([len(r) for r in rows])[:-1]])
    out = [np.empty((len(r), len(r))) for r in rows]
    for s, X in inverse_columns(gh, batches, flat, chunk):
        for j in range(X.shape[1]):
            key = owner[s + j]
            out[key][:, s + j - start[key]] = X[rows[key], j]
    return [0.5 * (q + q.T) for q in out]
