"""The bordered system of eq 9 solved by eliminating the points, with the structure built once.

M = [[Q, B], [B^T, 0]] over the correlates K and the unknowns du splits into one cluster
per ground point (its three unknowns and the correlates of the condition groups that
involve it) and the rest ("camera": the other unknowns and the correlates of the groups
without a point). With M = [[D, E], [E^T, C]], D block diagonal by point,

    S = C - E^T D^-1 E

is sparse (it couples neighbouring models and photos only), so that

    solve:      y = D^-1 r_p,  S x_c = r_c - E^T y,  x_p = y - D^-1 E x_c
    cofactors:  M^-1 = [[D^-1 + Y G Y^T, -Y G], [-G Y^T, G]],  G = S^-1,  Y = D^-1 E

need small dense inverses of the clusters (batched over the points) and a sparse
factorisation of S: by its breadth-first levels (linalg.BlockTridiagonal) where they are
all narrow (a strip, a few strips), else by dense fronts in a nested-dissection order
(runtime/solve/multifrontal.py); G only on the levels' or the fronts' pattern, which holds
every pair the cofactors ask for. The
clusters are indefinite (a zero block for the point's unknowns, and Q has zero rows for
projection centres and fixed control) and so is the developed method's S; a cluster whose
Q is regular is inverted through Q^-1 and its point's N = B^T Q^-1 B, any other with
partial pivoting (LU), which is why this does not need Q regular, unlike the normal
equations. The bundle's and the classical method's S (no camera groups)
is minus their reduced normal matrix, negative definite: its levels or fronts are factored
by Cholesky, of -S. The developed method's projection-centre conditions, the camera groups,
are taken out of S by their null space (runtime/solve/nullspace.py), which leaves a negative
definite S' of the other unknowns for the same Cholesky path. A small S (NULL_SPACE_FROM)
is factored whole, with pivoting within each block; a constraint found rank deficient in an
iteration leaves that iteration to the general sparse QR (the caller's fallback).

Everything that depends only on which unknowns the groups involve -- the clusters, the
pattern of S, its levels or fronts, where each entry lands -- is computed once per structure
(the adjustments keep the structure over their iterations); each iteration only fills
values. A structure this does not cover (a group involving two points, a point in no
group) raises NotCovered, and the caller keeps the general sparse QR (runtime/solve/linalg.py).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .linalg import BlockTridiagonal, levels_of_cliques, single_threaded_blas, unique_rows
from .multifrontal import LEAF, Multifrontal
from .nullspace import NullSpace

#: S is eliminated by nested-dissection fronts when its widest breadth-first level is
#: wider than a leaf front and holds more than this fraction of S's variables: a compact
#: block, whose levels are few and a whole block across: there the fronts need a fraction
#: of the levels' flops, on a long strip about as many. `bench/schur_choice.py` prints the
#: flops and times of both on the bench blocks. An S of at most a leaf is one dense front
#: with no ordering to find. Both are exact eliminations: the choice is only one of speed.
WIDE_LEVEL = 1 / 16


#: The projection-centre conditions are taken out of S by their null space from this many
#: variables of S on; below, its setup and per-iteration steps cost about what the smaller
#: definite elimination saves. `bench/null_space.py` times the developed method's whole run
#: with and without, alternating in one process, over the block sizes around this bound.
NULL_SPACE_FROM = 600


#: The cofactors take G's entries for this many of a cluster's (point, pair) at a time.
COFACTOR_ENTRIES = 1 << 18


@dataclass(frozen=True)
class Family:
    """Batches of one shape (k conditions, c unknown columns, with or without A) taken as
    one: the methods build a batch per model or photo, the elimination works per family."""

    k: int
    has_a: bool
    members: list[int]    # the batches' indices
    n: np.ndarray         # each member's number of groups
    start: np.ndarray     # each member's first group in the family (n's cumulative sums)
    cols: np.ndarray      # (groups, c) unknown columns of every group, members in turn
    rows: np.ndarray      # (groups, k) rows of the bordered system

    @staticmethod
    def of(batches, offsets, members: list[int]) -> "Family":
        b0 = batches[members[0]]
        n = np.array([batches[bi].n for bi in members])
        return Family(b0.k, b0.A is not None, members, n, np.concatenate([[0], np.cumsum(n)]),
                      np.concatenate([batches[bi].cols for bi in members]),
                      np.concatenate([offsets[bi] + np.arange(batches[bi].n * b0.k).reshape(-1, b0.k)
                                      for bi in members]))


@dataclass(frozen=True)
class Cluster:
    """The points of one signature (the same families of condition groups, the same pattern
    of own and camera columns), eliminated together: D (ns, sz, sz) per point, E its
    coupling to the camera variables cc."""

    pts: np.ndarray       # the points
    parts: list           # (family, group of each point, offset in the cluster's correlates, k) per condition kind
    nK: int               # correlates per point
    sz: int               # nK + 3
    ns: int               # points
    nn: int               # camera variables per point
    regular_q: bool       # every Q block of the kind k <= 3 with measurements: the structured inverse applies
    cc: np.ndarray        # (ns, nn) camera variables of each point
    fidx: np.ndarray      # (ns, sz) positions of D's entries in the filled values
    d: tuple[int, int]    # the cluster's D in the values buffer
    e: tuple[int, int]    # the cluster's E in the values buffer


def full_cofactors(Gf: np.ndarray, clusters, n_pt: int, cam_cols: np.ndarray, pcols: np.ndarray,
                   nu: int) -> np.ndarray:
    """The full Q_uu = -(M^-1)_uu from the whole G = S^-1 (dense, small problems): camera
    -G, point-camera Y G, point-point -(D^-1 + Y G Y^T). clusters: (points, D^-1, Y, camera
    variables cc, nK) each; pcols: the points' unknown columns, three a point in turn."""
    Z = np.zeros((3 * n_pt, Gf.shape[0]))
    dpp = np.zeros((n_pt, 3, 3))
    for pts, Dinv, Y, cc, nK in clusters:
        r = 3 * pts[:, None, None] + np.arange(3)[None, :, None]
        Yp = Y[:, nK:, :]
        np.add.at(Z, (np.broadcast_to(r, Yp.shape), np.broadcast_to(cc[:, None, :], Yp.shape)), Yp)
        dpp[pts] = Dinv[:, nK:, nK:]
    ZG = Z @ Gf
    ncu = len(cam_cols)
    full_q = np.zeros((nu, nu))
    full_q[np.ix_(cam_cols, cam_cols)] = -Gf[:ncu, :ncu]
    full_q[np.ix_(pcols, cam_cols)] = ZG[:, :ncu]
    full_q[np.ix_(cam_cols, pcols)] = ZG[:, :ncu].T
    Qpp = -(ZG @ Z.T)
    for p in range(n_pt):
        Qpp[3 * p:3 * p + 3, 3 * p:3 * p + 3] -= dpp[p]
    full_q[np.ix_(pcols, pcols)] = Qpp
    return full_q


class NotCovered(Exception):
    pass


#: Clusters whose Q blocks are all regular are inverted through Q^-1 and the point's 3 x 3
#: normal matrix (_regular_inverse) from this many points of a cluster's shape on, the
#: others by the LU inverse of D: below, its few dozen numpy calls cost more than the LU
#: inverses they save. A larger value than any cluster: LU only.
STRUCTURED_FROM = 64
#: A 3 x 3 or smaller block counts as regular where its determinant exceeds this fraction
#: of the product of its diagonal (Hadamard's bound for a definite matrix).
REGULAR_DET = 1e-10


def small_inverse(A: np.ndarray) -> np.ndarray | None:
    """Inverses of the definite (n, k, k) blocks A for k <= 3 by their adjugates, or None
    where one is not (clearly) definite: the caller then takes the general route."""
    k = A.shape[1]
    d = np.diagonal(A, axis1=1, axis2=2)
    if k == 1:
        det, adj = A[:, 0, 0], np.ones_like(A)
    elif k == 2:
        det = A[:, 0, 0] * A[:, 1, 1] - A[:, 0, 1] * A[:, 1, 0]
        adj = np.empty_like(A)
        adj[:, 0, 0], adj[:, 1, 1] = A[:, 1, 1], A[:, 0, 0]
        adj[:, 0, 1], adj[:, 1, 0] = -A[:, 0, 1], -A[:, 1, 0]
    elif k == 3:
        # the adjugate's rows are the cross products of A's columns, taken in turn
        c0, c1, c2 = A[:, :, 0], A[:, :, 1], A[:, :, 2]
        adj = np.stack([np.cross(c1, c2), np.cross(c2, c0), np.cross(c0, c1)], axis=1)
        det = np.einsum("ni,ni->n", adj[:, 0], c0)
    else:
        return None
    if not (np.all(d > 0) and np.all(det > REGULAR_DET * np.prod(d, axis=1))):
        return None
    return adj / det[:, None, None]


def _regular_inverse(D: np.ndarray, nK: int, parts) -> np.ndarray | None:
    """D^-1 of clusters D = [[Q, B], [B^T, 0]] (ns, sz, sz) whose Q is block diagonal by
    parts (k <= 3) with every block definite, or None where a block or a point's
    N = B^T Q^-1 B is not clearly definite (a fixed control coordinate: Q = 0). With
    X = Q^-1 B N^-1,

        D^-1 = [[Q^-1 - X B^T Q^-1, X], [X^T, -N^-1]]:

    k x k and 3 x 3 inverses by their adjugates and products with an inner size of 3, where
    the LU inverse costs (nK + 3)^3 per point and a LAPACK call each."""
    ns, sz, _ = D.shape
    Bp = D[:, :nK, nK:]
    Qi = np.zeros((ns, nK, nK))
    for _, _, o, k, *_ in parts:
        qi = small_inverse(D[:, o:o + k, o:o + k])
        if qi is None:
            return None
        Qi[:, o:o + k, o:o + k] = qi
    QiB = Qi @ Bp
    Ni = small_inverse(np.swapaxes(Bp, 1, 2) @ QiB)
    if Ni is None:
        return None
    X = QiB @ Ni
    Dinv = np.empty((ns, sz, sz))
    Dinv[:, :nK, :nK] = Qi - X @ np.swapaxes(QiB, 1, 2)
    Dinv[:, :nK, nK:] = X
    Dinv[:, nK:, :nK] = np.swapaxes(X, 1, 2)
    Dinv[:, nK:, nK:] = -Ni
    return Dinv


def _eliminator(cliques, rows, cols, sn, n_sn: int, definite: int):
    """S's elimination by levels or by fronts (WIDE_LEVEL says which). Levels grown from a
    whole front only for a definite S (linalg.levels_of_cliques)."""
    # an S of at most a leaf is one front whatever its levels: they are not searched for
    # (on a small block the search would be a large share of PointSchur's setup)
    level = None if len(sn) <= LEAF else levels_of_cliques(cliques, rows, cols, sn, n_sn, from_front=definite != 0)
    widest = np.bincount(level).max() if level is not None else 0
    if level is None or (widest > LEAF and widest > WIDE_LEVEL * len(sn)):
        return Multifrontal(cliques, rows, cols, sn, n_sn, definite=definite)
    return BlockTridiagonal(level, sn, definite=definite)


def _unique_codes(code: np.ndarray):
    """The index of each distinct value's first occurrence, in increasing order of the
    values, and each element's rank among them: np.unique(code, return_index=True,
    return_inverse=True)'s last two, by one stable argsort (np.unique's own wrapping costs
    more than the sort on a small block)."""
    order = np.argsort(code, kind="stable")
    s = code[order]
    new = np.empty(len(s), dtype=bool)
    new[:1] = True
    np.not_equal(s[1:], s[:-1], out=new[1:])
    inv = np.empty(len(s), dtype=np.int64)
    inv[order] = np.cumsum(new) - 1
    return order[new], inv


def _flat(xs) -> np.ndarray:
    return np.concatenate([x.ravel() for x in xs])


def point_columns(point_start, n_unknown: int) -> tuple[np.ndarray, np.ndarray]:
    """The points' first columns and each unknown column's point (-1: not a point's), or
    NotCovered for no points or overlapping ones."""
    pstart = np.asarray(point_start, dtype=np.int64)
    if len(pstart) == 0:
        raise NotCovered("no points")
    loc = np.full(n_unknown, -1, dtype=np.int64)
    trip = pstart[:, None] + np.arange(3)
    t = np.sort(trip.ravel())
    if t[-1] >= n_unknown or np.any(t[1:] == t[:-1]):
        raise NotCovered("point columns overlap")
    loc[trip] = np.arange(len(pstart))[:, None]
    return pstart, loc


def groups_by_kind(unknown_groups: dict, loc: np.ndarray, pstart: np.ndarray):
    """The groups of unknowns asked for, those of one length at a time (a few numpy calls for
    all, not for each): (keys, their columns C (n, length), the point of each column L, which
    groups are camera unknowns only, which are exactly a point's three unknowns in order)."""
    by_len: dict[int, list] = {}
    for key, cols in unknown_groups.items():
        by_len.setdefault(len(cols), []).append(key)
    for n, keys in by_len.items():
        C = np.array([unknown_groups[key] for key in keys], dtype=np.int64).reshape(len(keys), n)
        L = loc[C]
        cam = np.all(L < 0, axis=1)
        pt = np.zeros(len(keys), dtype=bool)
        if n == 3:
            p = L[:, 0]
            pt = (p >= 0) & np.all(L == p[:, None], axis=1) \
                & np.all(C == pstart[np.maximum(p, 0)][:, None] + np.arange(3), axis=1)
        yield keys, C, L, cam, pt


class Elimination:
    """What GaussHelmert asks of an elimination of the points (PointSchur here, NormalSchur in
    runtime/solve/normal.py): factor() at a linearisation's values, solve() for a full-length
    right-hand side, cofactors() from the last factorisation, each on one BLAS thread
    (linalg.single_threaded_blas: the blocks are small, and threads would spin between them)."""

    def factor(self, batches) -> None:
        with single_threaded_blas():
            self._factor(batches)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        with single_threaded_blas():
            return self._solve(rhs)

    def cofactors(self, batches, unknown_groups: dict, qvv_batches: set[int], want_full: bool):
        with single_threaded_blas():
            return self._cofactors(batches, unknown_groups, qvv_batches, want_full)


class PointSchur(Elimination):
    def __init__(self, batches, n_unknown: int, offsets: list[int], n_cond: int, point_start):
        nu = n_unknown
        self.nu, self.nc = nu, n_cond
        pstart, loc = point_columns(point_start, nu)
        n_pt = len(pstart)
        self.loc, self.pstart, self.n_pt = loc, pstart, n_pt
        cam_cols = np.flatnonzero(loc < 0)
        cam_of_col = np.full(nu, -1, dtype=np.int64)
        cam_of_col[cam_cols] = np.arange(len(cam_cols))
        n_cam = len(cam_cols)
        self.cam_cols, self.cam_of_col = cam_cols, cam_of_col

        # families: the batches of one shape (k, c, with or without A), taken as one
        # (the methods build a batch per model or photo; the elimination works per family)
        members: dict[tuple, list[int]] = {}
        for bi, b in enumerate(batches):
            members.setdefault((b.k, b.cols.shape[1], None if b.A is None else b.A.shape[2]), []).append(bi)
        fams = [Family.of(batches, offsets, bis) for bis in members.values()]
        self.fams = fams

        per_point, cam_groups, patterns = [], [], []
        kind_cols = {}  # (family, pattern): the group's columns on its point and the others
        for fi, f in enumerate(fams):
            L = loc[f.cols]
            pmax = L.max(axis=1)
            mask = L >= 0
            if np.any(mask & (L != pmax[:, None])):
                raise NotCovered("a condition group involves two points")
            c = mask.shape[1]
            if c < 63:  # a pattern as the bits of one integer, the first column the highest: the rows' order
                code = mask @ (np.int64(1) << np.arange(c - 1, -1, -1, dtype=np.int64))
                first, pat_id = _unique_codes(code)
                pat = mask[first]
            else:
                pat, pat_id = unique_rows(mask)
            patterns.append(pat)
            for pid, row in enumerate(pat):
                kind_cols[fi, pid] = np.flatnonzero(row), np.flatnonzero(~row)
            g = np.flatnonzero(pmax >= 0)
            e = np.empty((len(g), 4), dtype=np.int64)  # (point, family, group, pattern)
            e[:, 0], e[:, 1], e[:, 2], e[:, 3] = pmax[g], fi, g, pat_id[g]
            per_point.append(e)
            gc = np.flatnonzero(pmax < 0)
            if len(gc):
                cam_groups.append((fi, gc))
        # camera variables: the unknowns, then the correlates of the camera groups
        cam_full = [n_cond + cam_cols]
        self.cam_groups = []
        for fi, gc in cam_groups:
            k = fams[fi].k
            rk = n_cam + np.arange(len(gc) * k).reshape(len(gc), k)
            self.cam_groups.append((fi, gc, rk))
            cam_full.append(fams[fi].rows[gc].ravel())
            n_cam += len(gc) * k
        self.n_cam = n_cam
        self.cam_full = np.concatenate(cam_full)  # index in the full vector of each camera variable

        entries = np.concatenate(per_point)  # by family, then group: a stable sort by point keeps that order within a point
        entries = entries[np.argsort(entries[:, 0], kind="stable")]
        starts = np.searchsorted(entries[:, 0], np.arange(n_pt + 1))
        if np.any(np.diff(starts) == 0):
            raise NotCovered("a point in no condition")
        # points with the same kinds of groups (family and pattern, in order) share a cluster shape
        # (in one pass: each point's row is its count of groups, then their families and
        # patterns padded to the longest; sorted as rows, that orders the shapes by count
        # first, then by families and patterns, as one sort per count did)
        count = np.diff(starts)
        m_max = int(count.max())
        jpos = np.arange(len(entries)) - starts[entries[:, 0]]
        code = np.full((n_pt, 1 + 2 * m_max), -1, dtype=np.int64)
        code[:, 0] = count
        code[entries[:, 0], 1 + jpos] = entries[:, 1]
        code[entries[:, 0], 1 + m_max + jpos] = entries[:, 3]
        uniq, inv = unique_rows(code)
        by_sig = np.argsort(inv, kind="stable")
        bounds = np.searchsorted(inv[by_sig], np.arange(len(uniq) + 1))
        ns_c = np.diff(bounds)
        kinds_c = []  # each cluster's (family, pattern) of its groups, in order
        for row in uniq.tolist():
            m = row[0]
            kinds_c.append(list(zip(row[1:1 + m], row[1 + m_max:1 + m_max + m])))
        famk = [f.k for f in fams]
        nK_c = np.array([sum(famk[fi] for fi, _ in kinds) for kinds in kinds_c], dtype=np.int64)
        nn_c = np.array([sum(len(kind_cols[kd][1]) for kd in kinds) for kinds in kinds_c], dtype=np.int64)
        sz_c = nK_c + 3

        # _factor's values of D and E come out of one flat vector per iteration: every family's
        # B, then the Q of those with measurements; b_off, q_off where each family's begin
        b_off, q_off, at = [], {}, 0
        for f in fams:
            b_off.append(at)
            at += f.cols.size * f.k
        for fi, f in enumerate(fams):
            if f.has_a:
                q_off[fi] = at
                at += len(f.rows) * f.k ** 2

        # Every group (entry) of every cluster at once, a kind (family, pattern) at a time:
        # where its B and Q entries land in its cluster's D (ns, sz, sz) and E (ns, sz, nn),
        # and its columns of cc (ns, nn) and rows of fidx (ns, sz). An entry's place: its
        # point's rank in the cluster, and the rows (off) and E columns (ecol) of the
        # point's groups before it.
        ep, efi, eg, epid = entries.T
        ec = inv[ep]
        rank = np.empty(n_pt, dtype=np.int64)
        rank[by_sig] = np.arange(n_pt) - np.repeat(bounds[:-1], ns_c)
        ei = rank[ep]
        kind_list = sorted(kind_cols)
        kind_id = {kd: j for j, kd in enumerate(kind_list)}
        n_pat = max(len(pat) for pat in patterns)
        table = np.zeros((len(fams), n_pat, 3), dtype=np.int64)  # kind id, k, number of other columns
        for kd, j in kind_id.items():
            table[kd] = j, famk[kd[0]], len(kind_cols[kd][1])
        ekind, ek, eno = table[efi, epid].T
        cs = np.cumsum(ek) - ek
        off = cs - cs[starts[ep]]
        cs = np.cumsum(eno) - eno
        ecol = cs - cs[starts[ep]]
        esz, enn = sz_c[ec], nn_c[ec]
        # every cluster's D and E lie in one flat array each, cluster after cluster: one
        # scatter of each per iteration, not one per cluster
        d_start = np.concatenate([[0], np.cumsum(ns_c * sz_c * sz_c)])
        e_start = np.concatenate([[0], np.cumsum(ns_c * sz_c * nn_c)])
        cc_start = np.concatenate([[0], np.cumsum(ns_c * nn_c)])
        f_start = np.concatenate([[0], np.cumsum(ns_c * sz_c)])
        cc_all = np.empty(int(cc_start[-1]), dtype=np.int64)
        fidx_all = np.empty(int(f_start[-1]), dtype=np.int64)
        p_at = f_start[inv] + rank * sz_c[inv] + nK_c[inv]  # the point's own three rows, after its groups'
        fidx_all[p_at[:, None] + np.arange(3)] = n_cond + pstart[:, None] + np.arange(3)
        by_cluster = np.argsort(ec, kind="stable")
        d_dst, d_src, e_dst, e_src = [], [], [], []
        for kd in kind_list:
            fi, _ = kd
            own, other = kind_cols[kd]
            f, k = fams[fi], famk[fi]
            sel = by_cluster[ekind[by_cluster] == kind_id[kd]]
            if not len(sel):
                continue
            g, sz, nn = eg[sel], esz[sel][:, None, None], enn[sel][:, None, None]
            fcols = f.cols[g]
            r = np.arange(k)
            rows = (off[sel][:, None] + r)[:, :, None]  # (n, k, 1) in D and E
            lc = (nK_c[ec[sel]][:, None] + fcols[:, own] - pstart[ep[sel]][:, None])[:, None, :]  # (n, 1, nl)
            d0 = (d_start[ec[sel]] + ei[sel] * esz[sel] ** 2)[:, None, None]
            gk = g[:, None] * k + r  # (n, k): the groups' rows in the family
            b_row = (b_off[fi] + gk * fcols.shape[1])[:, :, None]
            src = b_row + own
            d_dst += [d0 + rows * sz + lc, d0 + lc * sz + rows]
            d_src += [src, src]
            if f.has_a:
                d_dst.append(d0 + rows * sz + rows.reshape(-1, 1, k))
                d_src.append(q_off[fi] + gk[:, :, None] * k + r)
            e0 = (e_start[ec[sel]] + ei[sel] * esz[sel] * enn[sel] + ecol[sel])[:, None, None]
            e_dst.append(e0 + rows * nn + np.arange(len(other)))
            e_src.append(b_row + other)
            cc_all[(cc_start[ec[sel]] + ei[sel] * enn[sel] + ecol[sel])[:, None] + np.arange(len(other))] = \
                cam_of_col[fcols[:, other]]
            fidx_all[(f_start[ec[sel]] + ei[sel] * esz[sel] + off[sel])[:, None] + r] = f.rows[g]

        self.d_dst, self.d_src, self.e_dst, self.e_src = _flat(d_dst), _flat(d_src), _flat(e_dst), _flat(e_src)
        self.cc_all = cc_all  # every cluster's cc (below), one after the other
        self.d_size, self.e_size = int(d_start[-1]), int(e_start[-1])
        self.clusters = []
        for c, kinds in enumerate(kinds_c):
            pts = by_sig[bounds[c]:bounds[c + 1]]
            ns, nK, nn, sz, m = int(ns_c[c]), int(nK_c[c]), int(nn_c[c]), int(sz_c[c]), len(kinds)
            e = entries[starts[pts][:, None] + np.arange(m)]  # (n_s, m, 4)
            parts, o = [], 0
            for j, (fi, _) in enumerate(kinds):
                parts.append((fi, e[:, j, 2], o, famk[fi]))
                o += famk[fi]
            self.clusters.append(Cluster(pts=pts, parts=parts, nK=nK, sz=sz, ns=ns, nn=nn,
                                      regular_q=all(fams[fi].has_a and famk[fi] <= 3 for fi, _ in kinds),
                                      cc=cc_all[cc_start[c]:cc_start[c + 1]].reshape(ns, nn),
                                      fidx=fidx_all[f_start[c]:f_start[c + 1]].reshape(ns, sz),
                                      d=(int(d_start[c]), int(d_start[c + 1])), e=(int(e_start[c]), int(e_start[c + 1]))))
        # the entries of S: every pair within a cluster's cc (not written out: millions), and
        # those of the camera groups
        S_r, S_c = [], []
        for fi, gc, rk in self.cam_groups:
            f = fams[fi]
            cc = cam_of_col[f.cols[gc]]
            k, c = f.k, f.cols.shape[1]
            r = np.repeat(rk[:, :, None], c, axis=2)
            cl = np.repeat(cc[:, None, :], k, axis=1)
            S_r += [r.ravel(), cl.ravel()]
            S_c += [cl.ravel(), r.ravel()]
            if f.has_a:
                S_r.append(np.repeat(rk, k, axis=1).ravel())
                S_c.append(np.tile(rk, (1, k)).ravel())
        none = [np.zeros(0, dtype=np.int64)]
        self.cam_r, self.cam_c = np.concatenate(S_r + none), np.concatenate(S_c + none)

        # per unknown column, in how many camera groups it stands (1: the group's own)
        count = np.zeros(nu, dtype=np.int64)
        for fi, gc, _ in self.cam_groups:
            np.add.at(count, fams[fi].cols[gc].ravel(), 1)
        # without camera groups (the bundle, the classical method) S is minus the reduced
        # normal matrix, negative definite: factored by Cholesky, of -S. The developed
        # method's projection-centre conditions make it indefinite; where their null space
        # can take them out (runtime/solve/nullspace.py), what is factored is the definite S' of
        # the remaining unknowns, else S by the LU path (NULL_SPACE_FROM says where).
        self.nullspace = None if n_cam < NULL_SPACE_FROM else \
            NullSpace.of(fams, self.cam_groups, cam_of_col, len(cam_cols), self.clusters, count)
        if self.nullspace is not None:
            ns_ = self.nullspace
            none = np.zeros(0, dtype=np.int64)
            self.fronts = _eliminator(ns_.ccr, none, none, np.arange(ns_.n_red), ns_.n_red, definite=-1)
            self.place = np.concatenate([self.fronts.places(c[:, :, None], c[:, None, :]).ravel() for c in ns_.ccr])
        else:
            sn, n_sn = self._supernodes(count)
            cliques = [cl.cc for cl in self.clusters]
            self.fronts = _eliminator(cliques, self.cam_r, self.cam_c, sn, n_sn, definite=0 if self.cam_groups else -1)
            # where each cluster's entries (T of _factor, (ns, nn, nn)) and the camera groups'
            # land in the fronts, in the order _factor writes their values
            self.place = np.concatenate([self.fronts.places(cl.cc[:, :, None], cl.cc[:, None, :]).ravel()
                                         for cl in self.clusters] + [self.fronts.places(self.cam_r, self.cam_c)])
        self.ready = False

    def _supernodes(self, count: np.ndarray):
        """S's supernodes and their number: a camera group's correlates with the columns only
        it involves (a projection centre's conditions and the centre they alone fix:
        together a regular block, where either alone has a zero diagonal); every other
        variable on its own."""
        sn = np.full(self.n_cam, -1, dtype=np.int64)
        n_sn = 0
        for fi, gc, rk in self.cam_groups:
            cols = self.fams[fi].cols[gc]
            for j in range(len(gc)):
                sn[rk[j]] = n_sn
                own = self.cam_of_col[cols[j][count[cols[j]] == 1]]
                own = own[own >= 0]
                sn[own[sn[own] < 0]] = n_sn
                n_sn += 1
        free = np.flatnonzero(sn < 0)
        sn[free] = n_sn + np.arange(len(free))
        return sn, n_sn + len(free)

    # -- per iteration --------------------------------------------------------------

    def _factor(self, batches) -> None:
        """Eliminate the clusters and factor S at the values of ``batches``; raises
        LinAlgError when a cluster or a pivot block of S is singular."""
        fB, fQ = [], []
        for f in self.fams:
            bs = [batches[bi] for bi in f.members]
            fB.append(bs[0].B if len(bs) == 1 else np.concatenate([b.B for b in bs]))
            if f.has_a:  # each batch's Q() is kept for omega() and the accuracy estimate
                fQ.append(bs[0].Q() if len(bs) == 1 else np.concatenate([b.Q() for b in bs]))
            else:
                fQ.append(None)
        vals = np.empty(len(self.place)) if self.nullspace is None else None
        at = 0
        self.Dinv, self.Y, T_all = [], [], []
        # D and E of every cluster by one scatter each, to the positions __init__ worked out
        src = np.concatenate([b.ravel() for b in fB] + [q.ravel() for q in fQ if q is not None])
        D_all = np.zeros(self.d_size)
        D_all[self.d_dst] = src[self.d_src]
        E_all = np.zeros(self.e_size)
        E_all[self.e_dst] = src[self.e_src]
        for cl in self.clusters:
            ns, sz, nn = cl.ns, cl.sz, cl.nn
            D = D_all[cl.d[0]:cl.d[1]].reshape(ns, sz, sz)
            E = E_all[cl.e[0]:cl.e[1]].reshape(ns, sz, nn)
            Dinv = _regular_inverse(D, cl.nK, cl.parts) \
                if cl.regular_q and ns >= STRUCTURED_FROM else None
            if Dinv is None:
                Dinv = np.linalg.inv(D)
            Y = Dinv @ E
            # T = -E^T Y written in place into vals: no copy of its millions of entries
            # (kept aside where S' = J^T S_uu J is what is factored)
            T = vals[at:at + ns * nn * nn].reshape(ns, nn, nn) if self.nullspace is None else np.empty((ns, nn, nn))
            np.matmul(np.swapaxes(E, 1, 2), Y, out=T)
            np.negative(T, out=T)
            at += T.size
            self.Dinv.append(Dinv)
            self.Y.append(Y)
            T_all.append(T)
        cam_v = []
        for fi, gc, rk in self.cam_groups:
            Bc = fB[fi][gc].ravel()
            cam_v += [Bc, Bc]
            if fQ[fi] is not None:
                cam_v.append(fQ[fi][gc].ravel())
        self.cam_v = np.concatenate(cam_v) if cam_v else np.zeros(0)
        if self.nullspace is None:
            vals[at:] = self.cam_v
        else:
            vals = self.nullspace.reduce(fB, T_all)
        # the T blocks are kept only where the null space's solve needs them (S_uu x); the
        # bundle's at 1600 models are 46 MB (_full makes its own)
        self.T = T_all if self.nullspace is not None else None
        del D_all, E_all, D, E, T_all  # not held through the factorisation of S (30 MB at 1600 models)
        self.fronts.factor_placed(self.place, vals)
        self.ready = True

    def _solve(self, rhs: np.ndarray) -> np.ndarray:
        """M^-1 rhs for a full-length rhs (conditions then unknowns)."""
        x = np.zeros_like(rhs)
        rc = rhs[self.cam_full]
        ys, yr = [], []
        for cl, Dinv, Y in zip(self.clusters, self.Dinv, self.Y):
            rp = rhs[cl.fidx]
            ys.append(np.einsum("nij,nj->ni", Dinv, rp))
            yr.append(np.einsum("nij,ni->nj", Y, rp).ravel())
        # r_c - E^T D^-1 r_p = r_c - Y^T r_p (D symmetric): one subtract.at over the clusters'
        # cc (cc_all), subtracting in the order a call per cluster did
        np.subtract.at(rc, self.cc_all, np.concatenate(yr))
        if self.nullspace is None:
            xc = self.fronts.solve(rc)
        else:
            xc = self.nullspace.solve(rc, self.fronts, self.clusters, self.T)
        x[self.cam_full] = xc
        for cl, Y, y in zip(self.clusters, self.Y, ys):
            x[cl.fidx] = y - np.einsum("nij,nj->ni", Y, xc[cl.cc])
        return x

    # -- the accuracy estimate ------------------------------------------------------

    def _cofactors(self, batches, unknown_groups: dict, qvv_batches: set[int], want_full: bool):
        """As gauss_helmert._cofactors_schur, from the factorisation of the last factor():
        (blocks, qvv, full Q_uu or None), or None when a group asked for has unknowns
        that share no front of S (then the caller solves for the columns)."""
        # each group a point's three unknowns in order, or camera unknowns only; the groups
        # of one length at once, not a few numpy calls per group
        point_of = {}
        cam_sets = []  # (keys, their camera indices (n, length)): one call of G per length
        for keys, C, L, cam, pt in groups_by_kind(unknown_groups, self.loc, self.pstart):
            point_of.update(zip([keys[i] for i in np.flatnonzero(pt)], L[pt, 0].tolist()))
            if not np.all(cam | pt):
                return None
            if cam.any():
                cam_sets.append(([keys[i] for i in np.flatnonzero(cam)], self.cam_of_col[C[cam]]))
        G = self.fronts.selected_inverse()
        if self.nullspace is not None:
            G_red, G = G, self.nullspace.g(G)
        blocks = {}
        for keys, ci in cam_sets:
            got = G(ci, ci)
            if got is None:  # a group whose unknowns share no front
                return None
            for key, b in zip(keys, -got):
                blocks[key] = b
        fam_of = {bi: (fi, j) for fi, f in enumerate(self.fams) for j, bi in enumerate(f.members)}
        qfams = {fam_of[i][0] for i in qvv_batches}
        qkk = {fi: np.zeros((len(self.fams[fi].rows), self.fams[fi].k, self.fams[fi].k)) for fi in qfams}
        key_of_point = {p: key for key, p in point_of.items()}
        for c, (cl, Dinv, Y) in enumerate(zip(self.clusters, self.Dinv, self.Y)):
            nK, nn = cl.nK, cl.nn
            # a few hundred thousand of G's entries at a time: its index arrays are
            # temporaries of the same size, and the clusters' cc x cc millions
            step = max(1, COFACTOR_ENTRIES // max(nn * nn, 1))
            for a in range(0, cl.ns, step):
                sl = slice(a, a + step)
                Gc = G(cl.cc[sl], cl.cc[sl]) if self.nullspace is None else \
                    self.nullspace.cluster_g(G_red, c, sl)
                if Gc is None:
                    return None
                X = Dinv[sl] + Y[sl] @ Gc @ np.swapaxes(Y[sl], 1, 2)
                Xu = -X[:, nK:, nK:]
                for p, x in zip(cl.pts[sl].tolist(), Xu):
                    if p in key_of_point:
                        blocks[key_of_point[p]] = x
                for fi, g, off, k, *_ in cl.parts:
                    if fi in qkk:
                        qkk[fi][g[sl]] = X[:, off:off + k, off:off + k]
        for fi, gc, rk in self.cam_groups:
            if fi in qkk:
                Gk = G(rk, rk)
                if Gk is None:
                    return None
                qkk[fi][gc] = Gk
        qvv = {}
        for i in qvv_batches:
            fi, j = fam_of[i]
            st = self.fams[fi].start
            b, q = batches[i], qkk[fi][st[j]:st[j + 1]]
            SA = np.einsum("nij,nkj->nik", b.S, b.A)
            qvv[i] = np.einsum("nik,nkl,nil->ni", SA, q, SA)
        full_q = self._full(unknown_groups, point_of) if want_full else None
        return blocks, qvv, full_q

    def _full(self, unknown_groups, point_of):
        """The whole Q_uu, densely (small problems only)."""
        nu, n_cam, n_pt = self.nu, self.n_cam, self.n_pt
        Sd = np.zeros((n_cam, n_cam))
        np.add.at(Sd, (self.cam_r, self.cam_c), self.cam_v)
        for cl, Dinv, Y in zip(self.clusters, self.Dinv, self.Y):
            # T = -E^T D^-1 E = -(D Y)^T Y, E = D Y from what the solve keeps
            T = -np.swapaxes(np.linalg.solve(Dinv, Y), 1, 2) @ Y
            np.add.at(Sd, (cl.cc[:, :, None], cl.cc[:, None, :]), T)
        return full_cofactors(np.linalg.inv(Sd), [(cl.pts, Dinv, Y, cl.cc, cl.nK)
                                                  for cl, Dinv, Y in zip(self.clusters, self.Dinv, self.Y)],
                              n_pt, self.cam_cols, (self.pstart[:, None] + np.arange(3)).ravel(), nu)
