"""A sparse symmetric matrix factored by fronts in a nested-dissection order: what the point
elimination (runtime/solve/schur.py) solves its reduced system S with in every iteration.

The level elimination (linalg.BlockTridiagonal) costs the sum of the cubes of the level
sizes, and on a square block the levels are a whole block's width across (the 400-model
bundle: eleven levels of up to 354 variables, 1.8e8). Nested dissection cuts the graph of
S in two by a small separator, each half again, and so on: the halves are eliminated
first, independently, and only the separators meet the fill, so that the dense fronts
stay a separator wide (on a 2-D block the top one about a strip of photos, the rest
smaller). Each front (its own variables V, and the variables of the separators above it
that V's subtree couples to, its boundary b) is dense:

    F = [[F_VV, F_Vb], [F_bV, F_bb]]   (S's entries in V's rows, plus the children's updates)
    M_VV = L L^T,  X = L^-1 M_Vb,  update to the parent  M_bb - X^T X        (M = sign S)

by LAPACK (potrf, trsm, syrk), or for an indefinite matrix by the LU inverse of
F_VV (W = F_VV^-1 F_Vb, update F_bb - F_Vb^T W), the same per-block algebra as the level
elimination's, with its singularity test on every pivot block. The ordering, the fronts
and where every entry of S lands are worked out once per structure (the adjustments keep
it over their iterations); factor_placed() only sums values into place and eliminates.
"""

from __future__ import annotations

import numpy as np

from .. import fast_paths
from . import linalg

#: A subgraph of at most this many variables is not cut further: one leaf front. Smaller
#: leaves save flops but add fronts, whose Python and small-BLAS overhead then dominates.
#: Factor time against the level elimination's (median of 9, interleaved) with leaves of
#: 100 / 160 / 250: 400-model bundle 0.63 / 0.58 / 0.73, 1600-model bundle 0.94 / 0.95 /
#: 0.97, 400-model developed 0.50 / 0.57 / 0.68, 1600-model developed 0.77 / 0.82 / 1.03.
LEAF = 160


def _csr(n: int, a: np.ndarray, b: np.ndarray):
    """Adjacency lists (ptr, idx) of the undirected graph with edges (a, b), no self loops."""
    keep = a != b
    a, b = np.concatenate([a[keep], b[keep]]), np.concatenate([b[keep], a[keep]])
    code = a * n + b
    code.sort()
    code = code[np.concatenate([[True], code[1:] != code[:-1]])] if len(code) else code
    a, b = code // n, code % n
    return np.searchsorted(a, np.arange(n + 1)), b


def _distinct(code: np.ndarray) -> np.ndarray:
    """The distinct values of an integer array, sorted (by sorting: np.unique hashes, slower here)."""
    code = np.sort(code)
    return code[np.concatenate([[True], code[1:] != code[:-1]])] if len(code) else code


def _mix(x: np.ndarray) -> np.ndarray:
    """splitmix64 of each x: well-spread 64-bit weights, the same every run. (Not
    numpy.random: numpy imports it on first use, which costs more than a small block's
    whole adjustment.)"""
    z = x + np.uint64(0x9E3779B97F4A7C15)
    z = (z ^ (z >> np.uint64(30))) * np.uint64(0xBF58476D1CE4E5B9)
    z = (z ^ (z >> np.uint64(27))) * np.uint64(0x94D049BB133111EB)
    return z ^ (z >> np.uint64(31))


def groups_of(cliques, rows, cols, supernode, n_sn):
    """Supernodes with the same cliques and the same partners in the entries (rows, cols),
    grouped: their rows of S have the same pattern, so that the ordering may take them as
    one node (a photo's six unknowns, a model's seven). Groups are unions of supernodes (a
    supernode is a block that must stay together to be regular). Returns (group of every
    variable, n_groups, the group graph's adjacency lists (ptr, idx)). The grouping only
    saves work: the graph holds every entry whatever it is."""
    rows, cols = np.asarray(rows, dtype=np.int64), np.asarray(cols, dtype=np.int64)
    inc_sn, inc_id = [], []
    n_id = 0
    for m in cliques:
        inc_sn.append(supernode[m].ravel())
        inc_id.append(np.repeat(n_id + np.arange(m.shape[0]), m.shape[1]))
        n_id += m.shape[0]
    none = [np.zeros(0, dtype=np.int64)]
    code = _distinct(np.concatenate(inc_id + none) * n_sn + np.concatenate(inc_sn + none))  # (clique, supernode) once
    q, s = code // n_sn, code % n_sn
    pair = _distinct(supernode[rows] * n_sn + supernode[cols])
    pa, pb = pair // n_sn, pair % n_sn
    pa, pb = pa[pa != pb], pb[pa != pb]
    # a hash of both, modulo 2^64: a pseudo-random weight per clique a supernode is in, and
    # per partner (equal sets, equal hashes)
    w = _mix(np.arange(n_id + n_sn, dtype=np.uint64))
    wq, ws = w[:n_id], w[n_id:]
    h = np.zeros(n_sn, dtype=np.uint64)
    np.add.at(h, s, wq[q])
    np.add.at(h, pa, ws[pb])
    _, g_of_sn = np.unique(h, return_inverse=True)
    g_of_sn = g_of_sn.ravel()
    n_g = int(g_of_sn.max()) + 1 if len(g_of_sn) else 0
    # the group graph: every pair of groups within a clique (from each clique's distinct
    # groups), and the entries'
    code = _distinct(q * n_g + g_of_sn[s])
    q, g = code // n_g, code % n_g
    qptr = np.searchsorted(q, np.arange(n_id + 1))
    a = np.concatenate([np.repeat(g, (qptr[1:] - qptr[:-1])[q]), g_of_sn[pa]])
    b = np.concatenate([linalg._gather(qptr, g, q), g_of_sn[pb]])
    return g_of_sn[supernode], n_g, _csr(n_g, a, b)


def _bfs(ptr, idx, inside: np.ndarray, start: np.ndarray) -> np.ndarray:
    """Distance from the nodes `start` within the nodes marked `inside` (-1: not reached).
    Each step costs its front's neighbours, not the graph: a dissection runs hundreds of
    searches on ever smaller parts."""
    dist = np.full(len(inside), -1, dtype=np.int64)
    dist[start] = 0
    front, d = start, 0
    while len(front):
        nb = linalg._gather(ptr, idx, front)
        nb = nb[inside[nb] & (dist[nb] < 0)]
        nb.sort()
        front = nb[np.concatenate([[True], nb[1:] != nb[:-1]])] if len(nb) else nb
        d += 1
        dist[front] = d
    return dist


def _along(ptr, idx, inside, sep):
    """The separator's nodes in breadth-first order from one end of it (pieces not reached
    last): the part of it a subtree touches is then a few runs of consecutive variables in
    the fronts, which is how the updates are added (Multifrontal._assemble)."""
    if len(sep) < 3:
        return sep
    inside[sep] = True
    d = _bfs(ptr, idx, inside, sep[:1])[sep]
    d = _bfs(ptr, idx, inside, sep[[int(np.argmax(d))]])[sep]
    inside[sep] = False
    return sep[np.argsort(np.where(d >= 0, d, len(sep)), kind="stable")]


def dissect(ptr, idx, weight: np.ndarray, leaf: int):
    """Nested dissection of a graph (adjacency lists ptr, idx; weight: variables per node):
    a list of tree nodes in postorder (children first), each (nodes, parent index or -1).
    A part is cut by the breadth-first level, grown from the far front of a
    pseudo-peripheral node (as linalg._levels), of the least weight near the middle, less
    its nodes that do not touch the far side; parts of at most `leaf` variables are leaves."""
    n = len(weight)
    out: list = []  # (nodes, parent); parents get their index once placed
    # explicit stack: (nodes, parent slot); a separator is emitted after its two sides,
    # so the list is built in reverse postorder and reversed at the end
    stack = [(np.arange(n), -1)]
    inside = np.zeros(n, dtype=bool)
    while stack:
        nodes, parent = stack.pop()
        inside[nodes] = True
        dist = _bfs(ptr, idx, inside, nodes[:1])
        reached = nodes[dist[nodes] >= 0]
        if len(reached) < len(nodes):  # a disconnected part: its pieces side by side
            rest = nodes[dist[nodes] < 0]
            inside[nodes] = False
            stack.append((rest, parent))
            nodes = reached
            inside[nodes] = True
        if weight[nodes].sum() <= leaf:
            inside[nodes] = False
            out.append((nodes, parent))
            continue
        d0 = dist[nodes]
        far = nodes[d0 == d0.max()]
        d = _bfs(ptr, idx, inside, far)[nodes]
        inside[nodes] = False
        k = int(d.max())
        if k < 2:  # everything next to everything: one dense front
            out.append((nodes, parent))
            continue
        lw = np.bincount(d, weights=weight[nodes], minlength=k + 1)
        below = np.cumsum(lw) - lw  # weight before each level
        total = lw.sum()
        cand = np.arange(1, k)
        ok = cand[(below[cand] >= 0.25 * total) & (below[cand] + lw[cand] <= 0.75 * total)]
        if not len(ok):
            ok = cand[[int(np.argmin(np.abs(below[cand] + lw[cand] / 2 - total / 2)))]]
        j = int(ok[np.argmin(lw[ok])])
        sep = nodes[d == j]
        # separator nodes with no neighbour beyond it belong to the near side
        inside[nodes[d > j]] = True
        touch = np.array([inside[idx[ptr[s]:ptr[s + 1]]].any() for s in sep], dtype=bool)
        inside[nodes[d > j]] = False
        near = np.concatenate([nodes[d < j], sep[~touch]])
        sep = _along(ptr, idx, inside, sep[touch])
        me = len(out)
        out.append((sep, parent))
        stack.append((near, me))
        stack.append((nodes[d > j], me))
    # out is in preorder (a parent before its children); reversed, children come first
    m = len(out)
    post = [(nodes, m - 1 - p if p >= 0 else -1) for nodes, p in reversed(out)]
    return post


class Multifrontal:
    """S (symmetric, fixed pattern: the entries (rows, cols), both triangles, and every pair
    within a row of each clique array) factored by fronts in nested-dissection order.
    places()/factor_placed()/solve() as linalg.BlockTridiagonal's. definite: +1 or -1 for
    a matrix known to be positive or negative definite (Cholesky fronts of sign * S), 0
    otherwise (LU inverses of the pivot blocks), the LU path also for a front found not
    definite. Variables are eliminated front by front (self.order), each front's own
    variables in one block, so a front must hold whole supernodes (groups_of keeps them)."""

    def __init__(self, cliques, rows, cols, supernode, n_sn, definite: int = 0, leaf: int | None = None):
        n = len(supernode)
        leaf = LEAF if leaf is None else leaf
        if n <= leaf:  # one front, all of S: no ordering to find (and no Python for it)
            grp, n_g = np.asarray(supernode), int(n_sn)
            ptr, idx = np.zeros(n_g + 1, dtype=np.int64), np.zeros(0, dtype=np.int64)
            gsize = np.bincount(grp, minlength=n_g)
            tree = [(np.arange(n_g), -1)]
        else:
            grp, n_g, (ptr, idx) = groups_of(cliques, rows, cols, supernode, n_sn)
            gsize = np.bincount(grp, minlength=n_g)
            tree = dissect(ptr, idx, gsize, leaf)
        n_t = len(tree)
        tn_g = np.empty(n_g, dtype=np.int64)
        for t, (nodes, _) in enumerate(tree):
            tn_g[nodes] = t
        parent = np.array([p for _, p in tree], dtype=np.int64)
        kids: list[list[int]] = [[] for _ in range(n_t)]
        for t in range(n_t):
            if parent[t] >= 0:
                kids[parent[t]].append(t)
        gorder = np.argsort(grp, kind="stable")  # each group's variables, in variable order
        gstart = np.concatenate([[0], np.cumsum(gsize)])
        sub = np.empty(n, dtype=np.int64)
        sub[gorder] = np.arange(n) - gstart[grp[gorder]]
        # the elimination order: front by front, a front's groups in the order dissect gave
        own = [gorder[linalg._gather(gstart, np.arange(n), nodes)] for nodes, _ in tree]
        order = np.concatenate(own) if own else np.zeros(0, dtype=np.int64)
        gpos = np.empty(n, dtype=np.int64)
        gpos[order] = np.arange(n)
        gfirst = gpos[gorder[gstart[:-1]]]  # each group's first variable's place in the order
        # boundaries, children first: the groups above t that its own groups or its children's
        # boundaries touch (the neighbours of a subtree lie on the path to the root); sorted in
        # the elimination order, so that a child's update lands in its parent's front in
        # order, its upper triangle on the parent's upper triangle
        bnd = [None] * n_t
        bmap = np.full((n_t, n_g), -1, dtype=np.int64)  # where group g's first variable sits in front t
        self.vars, self.bvars = own, []
        self.nv = np.array([len(v) for v in own], dtype=np.int64)
        self.fsize = np.empty(n_t, dtype=np.int64)
        for t, (nodes, _) in enumerate(tree):
            cand = _distinct(np.concatenate([linalg._gather(ptr, idx, nodes)] + [bnd[c] for c in kids[t]]))
            b = cand[tn_g[cand] > t]
            b = b[np.argsort(gfirst[b])]
            bnd[t] = b
            gs = np.concatenate([nodes, b])
            sizes = gsize[gs]
            bmap[t, gs] = np.cumsum(sizes) - sizes
            bv = gorder[linalg._gather(gstart, np.arange(n), b)]
            self.bvars.append(bv)
            self.fsize[t] = self.nv[t] + len(bv)
        # a child's update lands in its parent's front in runs of consecutive positions (its
        # groups, and whole stretches of a separator): added run pair by run pair, slices
        # instead of a scatter of every entry, and only the pairs on or above the diagonal
        # (the upper triangle is what is read). A run is cut where the parent's own
        # variables end: rows up to there go to its own rows, the others to its update.
        self.runs = [None] * n_t
        for t in range(n_t):
            p = parent[t]
            if p >= 0:
                bv = self.bvars[t]
                at = bmap[p, grp[bv]] + sub[bv]
                cut = np.flatnonzero((np.diff(at) != 1) | (at[1:] == self.nv[p])) + 1
                lo = np.concatenate([[0], cut])
                hi = np.concatenate([cut, [len(at)]])
                self.runs[t] = [(int(a), int(b), int(at[a]), int(at[a]) + b - a) for a, b in zip(lo, hi)]
        self.kids, self.parent, self.order = kids, parent, order
        self.n, self.n_front = n, n_t
        off = np.concatenate([[0], np.cumsum(self.nv * self.fsize)])
        self.off, self.total = off, int(off[-1])
        tn = tn_g[grp]
        self._tn, self._gpos, self._grp, self._sub, self._gsize = tn, gpos, grp, sub, gsize
        # a front's rows are stored as two C-ordered blocks, [M_VV] (nv, nv) then [M_Vb]
        # (nv, fs - nv): each a whole array to LAPACK (Fortran reads its transpose), so that
        # potrf, trsm and syrk work on them in place. A variable's row starts in both blocks,
        # the second one's less nv (a column at >= nv lands at _row_b + at). The inverse
        # (selected_inverse) keeps whole (nv, fs) rows: _row.
        own_row, nv_t = bmap[tn, grp] + sub, self.nv[tn]
        self._nv_at = nv_t
        self._row_v = off[tn] + own_row * nv_t
        self._row_b = off[tn] + nv_t * nv_t + own_row * (self.fsize[tn] - nv_t) - nv_t
        self._row = off[tn] + own_row * self.fsize[tn]
        # _col[v * n_front + t]: variable v's column in front t (-1: not in it), flat
        at = np.ascontiguousarray(bmap.T.astype(np.int32))[grp]
        self._col = np.where(at >= 0, at + sub[:, None].astype(np.int32), np.int32(-1)).reshape(-1)
        self.definite = definite
        self.R = self.Sinv = self.W = None
        self._buf = None  # the summed values, kept from one factor to the next

    def places(self, rows, cols):
        """As BlockTridiagonal.places: the flat slot of each entry (rows, cols) in the stored
        rows of its row's front, index arrays that broadcast against each other. An entry
        whose column lies in a front below its row's (the mirror of one stored) is not read:
        it goes to the slot self.total."""
        at = self._col[cols * self.n_front + self._tn[rows]]
        place = np.where(at < self._nv_at[rows], self._row_v[rows], self._row_b[rows]) + at
        return np.where(at >= 0, place, self.total)

    def factor_placed(self, place, vals) -> None:
        """Raises LinAlgError for a singular pivot block (a singular matrix; for an
        indefinite one possibly also a leading block singular where the matrix is not)."""
        if self.definite and fast_paths.ENABLED:
            self._buf = buf = linalg.summed_into(self._buf, self.total + 1, place, vals)
            if self.definite < 0:
                np.negative(buf, out=buf)
            try:
                self._factor_cholesky(buf)  # in place: R's fronts are views of buf
                return
            except linalg._NotDefinite:
                self.R = None
        self._buf = linalg.summed_into(self._buf, self.total + 1, place, vals)
        self._factor_lu(self._buf)

    def _assemble(self, buf, t, upd):
        """Front t's own rows, the blocks V (nv, nv) and b (nv, fs - nv) (views of buf), and
        its update block, the children's updates added. The upper triangle of V is read."""
        nv, fs, o = self.nv[t], self.fsize[t], self.off[t]
        V = buf[o:o + nv * nv].reshape(nv, nv)
        b = buf[o + nv * nv:o + nv * fs].reshape(nv, fs - nv)
        C = np.zeros((fs - nv, fs - nv))
        for c in self.kids[t]:
            U = upd[c]
            upd[c] = None
            runs = self.runs[c]
            for i, (u0, u1, p0, p1) in enumerate(runs):
                if p0 < nv:  # rows of the parent's own variables: its stored rows, any column
                    for v0, v1, q0, q1 in runs[i:]:  # (a run ends where the own variables do)
                        if q0 < nv:
                            V[p0:p1, q0:q1] += U[u0:u1, v0:v1]
                        else:
                            b[p0:p1, q0 - nv:q1 - nv] += U[u0:u1, v0:v1]
                else:
                    for v0, v1, q0, q1 in runs[i:]:
                        C[p0 - nv:p1 - nv, q0 - nv:q1 - nv] += U[u0:u1, v0:v1]
        return V, b, C

    def _factor_cholesky(self, buf) -> None:
        """Raises _NotDefinite for a pivot block that is not (numerically) definite,
        LinAlgError for a definite but singular one (linalg's test, cond_1 of the
        equilibrated block by LAPACK's estimate). Each front in place: V^T's lower triangle
        (V's upper) <- L, b <- X = L^-1 M_Vb, and the update C <- C - X^T X (its upper)."""
        upd = [None] * self.n_front
        self.R, self.Sinv, self.W = [None] * self.n_front, None, None
        for t in range(self.n_front):
            V, b, C = self._assemble(buf, t, upd)
            L = V.T
            s, anorm = linalg._equilibration(linalg.symmetric_from_lower(L))
            if linalg.cholesky_lower(L) != 0:
                self.R = None
                raise linalg._NotDefinite
            if not linalg.rcond(s[:, None] * L, anorm) * linalg.SINGULAR_CONDITION >= 1.0:
                self.R = None
                raise np.linalg.LinAlgError("singular pivot block")  # also a NaN estimate
            if len(C):
                linalg.solve_lower(L, b)
                linalg.syrk_lower(C.T, b)
                upd[t] = C
            self.R[t] = (L, b)

    def _factor_lu(self, buf) -> None:
        upd = [None] * self.n_front
        self.R = None
        self.Sinv, self.W = [None] * self.n_front, [None] * self.n_front
        for t in range(self.n_front):
            V, B, C = self._assemble(buf, t, upd)
            Si = linalg.symmetric_from_lower(V.T)
            Sinv = np.linalg.inv(Si)
            if not np.all(np.isfinite(Sinv)) or linalg._scaled_condition(Si, Sinv) > linalg.SINGULAR_CONDITION:
                self.Sinv = self.W = None
                raise np.linalg.LinAlgError("singular pivot block")
            self.Sinv[t] = Sinv
            if len(C):
                W = Sinv @ B
                C -= B.T @ W
                self.W[t] = W
                upd[t] = C

    def solve(self, r: np.ndarray) -> np.ndarray:
        """S^-1 r for r (n,) or (n, k), after factor_placed()."""
        n_t = self.n_front
        if self.R is not None:
            sign = float(self.definite)
            w = sign * np.asarray(r, dtype=float)
            z = [None] * n_t
            for t in range(n_t):
                L, X = self.R[t]
                zt = w[self.vars[t]]
                linalg.solve_lower(L, zt)
                if X.shape[1]:
                    w[self.bvars[t]] -= X.T @ zt
                z[t] = zt
            x = np.empty_like(w)
            for t in range(n_t - 1, -1, -1):
                L, X = self.R[t]
                xt = z[t]
                if X.shape[1]:
                    xt -= X @ x[self.bvars[t]]
                linalg.solve_lower(L, xt, transpose=True)
                x[self.vars[t]] = xt
            return x
        w = np.array(r, dtype=float)
        y = [None] * n_t
        for t in range(n_t):
            zt = w[self.vars[t]]
            if self.W[t] is not None:
                w[self.bvars[t]] -= self.W[t].T @ zt
            y[t] = self.Sinv[t] @ zt
        x = np.empty_like(w)
        for t in range(n_t - 1, -1, -1):
            xt = y[t]
            if self.W[t] is not None:
                xt = xt - self.W[t] @ x[self.bvars[t]]
            x[self.vars[t]] = xt
        return x

    def selected_inverse(self):
        """g(a, b): entries (m, na, nb) of S^-1 for index arrays (m, na), (m, nb) of
        variables that are neighbours in S or share a front (every pair within each row);
        None if a pair asked is not among them. The inverse on the fronts' pattern, front by
        front from the root (Takahashi's recursion, as BlockTridiagonal.selected_inverse by
        levels): with Z = M_VV^-1 M_Vb and G_bb the inverse among the front's boundary
        (stored with the fronts above),

            G_Vb = -Z G_bb,   G_VV = M_VV^-1 + Z G_bb Z^T."""
        G = np.empty(self.total + 1)
        chol = self.R is not None
        # each front's whole inverse, [[G_VV, G_Vb], [G_bV, G_bb]], kept until its children
        # have taken their G_bb from it (by the runs their updates were added by)
        whole = [None] * self.n_front
        for t in range(self.n_front - 1, -1, -1):
            nv, fs = self.nv[t], self.fsize[t]
            if chol:
                L, X = self.R[t]
                Ainv = linalg.cholesky_inverse(L)
                Z = X.copy()
                linalg.solve_lower(L, Z, transpose=True)  # L^-T (L^-1 M_Vb)
            else:
                Ainv, Z = self.Sinv[t], self.W[t]
            Gt = G[self.off[t]:self.off[t] + nv * fs].reshape(nv, fs)
            if fs > nv:
                p = self.parent[t]
                Gbb = np.empty((fs - nv, fs - nv))
                for u0, u1, p0, p1 in self.runs[t]:
                    for v0, v1, q0, q1 in self.runs[t]:
                        Gbb[u0:u1, v0:v1] = whole[p][p0:p1, q0:q1]
                if t == self.kids[p][0]:  # the parent's last child (they come in falling order)
                    whole[p] = None
                Gvb = -(Z @ Gbb)
                Gt[:, nv:] = Gvb
                Gt[:, :nv] = Ainv - Gvb @ Z.T
                if self.kids[t]:
                    whole[t] = np.block([[Gt[:, :nv], Gvb], [Gvb.T, Gbb]])
            else:
                Gt[:, :nv] = Ainv
                if self.kids[t]:
                    whole[t] = Gt.copy()
        sign = float(self.definite) if chol else 1.0
        if sign != 1.0:
            G *= sign

        fsize = self.fsize

        def g(ia, ib):
            # by chunks: runs of a whole group's variables (a photo's six) sit side by side
            # in every front, so that one look-up per pair of chunks and a stride pattern
            # give all their entries (at 1600 models 6e6 entries: 4x fewer operations)
            ia, ib = np.asarray(ia), np.asarray(ib)
            m, na, nb = ia.shape[0], ia.shape[1], ib.shape[1]
            sa, sb = self._chunk(ia), self._chunk(ib)
            x, y = ia[:, ::sa][:, :, None], ib[:, ::sb][:, None, :]
            x_first = self._gpos[x] <= self._gpos[y]
            first, other = np.where(x_first, x, y), np.where(x_first, y, x)
            t = self._tn[first]
            at = self._col[other * self.n_front + t]
            if np.any(at < 0):
                return None
            base = (self._row[first] + at)[..., None, None]
            fs = fsize[t][..., None, None]
            xf = x_first[..., None, None]
            i, j = np.arange(sa)[:, None], np.arange(sb)[None, :]
            idx = base + np.where(xf, fs * i + j, fs * j + i)
            return G[idx].transpose(0, 1, 3, 2, 4).reshape(m, na, nb)

        return g

    def _chunk(self, ix: np.ndarray) -> int:
        """The length s of the runs ix's rows are made of, each run a whole group's variables
        in their order (1 if they are not)."""
        s = int(self._gsize[self._grp[ix.flat[0]]]) if ix.size else 1
        if s == 1 or ix.shape[1] % s:
            return 1
        c = ix.reshape(ix.shape[0], -1, s)
        ok = np.all(self._grp[c] == self._grp[c[:, :, :1]]) and np.all(self._sub[c] == np.arange(s))
        return s if ok else 1
