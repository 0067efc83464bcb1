"""The developed method's projection-centre conditions eliminated by their null space, so
that the reduced system of runtime/solve/schur.py is definite and four times narrower.

A camera group of runtime/solve/schur.py (a condition group without a point) that carries no
measurements (Q = 0) is a constraint on the camera unknowns alone, B_g du = r_g. When the
columns that only it involves (its own columns O: a model's three angles and its scale t,
which no other such group touches) have full row rank, every solution is

    du_O = R_g (r_g - B_X du_X) + N_g c_g,    R_g = B_O^+,  N_g a basis of null(B_O),

with du_X its other columns (the two projection centres, kept as unknowns) and c_g new
variables (for a model: its one free rotation, about its base). J maps the kept unknowns
and the c's to all camera unknowns (the identity on the kept ones). S's camera unknowns'
block is S_uu = -sum E^T D^-1 E over the point clusters (the camera groups add nothing to
it: the unknowns' block of M is zero and these groups have no Q), so

    S [u; K] = [r_u; r_K],  S = [[S_uu, B^T], [B, 0]],

is solved by

    S' z = J^T (r_u - S_uu u0),  S' = J^T S_uu J,  u = J z + u0,  u0 = R r_K on O,
    K_g = R_g^T (r_u - S_uu u)_O,

and the unknowns' block of its inverse is (S^-1)_uu = J S'^-1 J^T. Both are exact
(B J = 0, B_O R_g = I). S' is negative definite when the adjustment is regular: S has as
many positive eigenvalues as it has correlates, and each group's B_O takes its own out
with its own columns. So S' takes the Cholesky path, with 4 variables per model (the free
rotation and a projection centre) where S had 10: a level of the 20-strip block is 80
variables wide instead of 200.

R_g and N_g come from an SVD of B_O with its columns scaled to unit length (angles and the
scale have different units); any right inverse and null basis would be exact, these are
well conditioned.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .linalg import unique_rows

#: B_O counts as rank deficient when its smallest singular value, columns scaled to unit
#: length, is below this times its largest: reduce() raises LinAlgError and the iteration
#: goes to the Gauss-Helmert solve's sparse QR. A regular group's ratio is of order one,
#: far above this bound.
RANK_TOL = 1e-10


@dataclass
class Constraints:
    """Camera condition groups of one family and one pattern of own columns (the columns
    that only they involve), with the index arrays the null space is built from."""

    fi: int               # the family (schur.Family)
    gsel: np.ndarray      # the groups, in the family
    k: int                # conditions per group
    opos: np.ndarray      # positions of the own columns in a group's columns
    xpos: np.ndarray      # positions of the others
    rk: np.ndarray        # the groups' correlates in S
    own: np.ndarray       # (m, |O|) camera variables of the own columns
    x: np.ndarray         # (m, |X|) camera variables of the others
    c: np.ndarray | None = None   # (m, |O| - k) the null space's new reduced variables
    z: np.ndarray | None = None   # (m, w) J_O's columns: c, then the others' reduced variables
    w: int = 0


class NullSpace:
    """The elimination above for PointSchur's structure; None from of() when it does not
    apply (no camera groups, one with measurements, or one whose own columns are fewer
    than its conditions)."""

    @classmethod
    def of(cls, fams, cam_groups, cam_of_col: np.ndarray, n_u: int, clusters, count: np.ndarray):
        """count: per unknown column, in how many camera groups it stands (1: a group's own)."""
        if not cam_groups or any(fams[fi].has_a for fi, _, _ in cam_groups):
            return None
        batches = []
        for fi, gc, rk in cam_groups:
            cols = fams[fi].cols[gc]
            own = count[cols] == 1
            k = fams[fi].k
            pats, which = unique_rows(own)
            for p, pat in enumerate(pats):
                sel = np.flatnonzero(which == p)
                opos, xpos = np.flatnonzero(pat), np.flatnonzero(~pat)
                if len(opos) < k:
                    return None
                batches.append(Constraints(fi=fi, gsel=gc[sel], k=k, opos=opos, xpos=xpos, rk=rk[sel],
                                           own=cam_of_col[cols[sel][:, opos]], x=cam_of_col[cols[sel][:, xpos]]))
        return cls(batches, n_u, clusters)

    def __init__(self, batches, n_u: int, clusters):
        self.batches, self.n_u = batches, n_u
        is_own = np.zeros(n_u, dtype=bool)
        for b in batches:
            is_own[b.own] = True
        self.kept = np.flatnonzero(~is_own)
        red_of = np.full(n_u, -1, dtype=np.int64)
        red_of[self.kept] = np.arange(len(self.kept))
        n_red = len(self.kept)
        # Jflat (per iteration): every batch's J_O (m, |O|, w) raveled, then 1 and 0
        j_off, at = [], 0
        for b in batches:
            m, no, q = len(b.gsel), len(b.opos), len(b.opos) - b.k
            b.c = n_red + np.arange(m * q).reshape(m, q)
            n_red += m * q
            b.z = np.concatenate([b.c, red_of[b.x]], axis=1)  # (m, w): J_O's columns
            b.w = b.z.shape[1]
            j_off.append(at)
            at += m * no * b.w
        self.n_red, self.one, self.zero = n_red, at, at + 1
        # every camera unknown as a combination of at most W reduced variables (padded with
        # its first one at coefficient 0): for the inverse's entries the cofactors ask
        W = max([1] + [b.w for b in batches])
        self.e_idx = np.repeat(np.maximum(red_of, 0)[:, None], W, axis=1)
        self.e_src = np.full((n_u, W), self.zero, dtype=np.int64)
        self.e_src[self.kept, 0] = self.one
        for b, off in zip(batches, j_off):
            m, no, w = len(b.gsel), len(b.opos), b.w
            self.e_idx[b.own, :w] = b.z[:, None, :]
            self.e_idx[b.own, w:] = b.z[:, None, :1]
            self.e_src[b.own, :w] = off + (np.arange(m * no).reshape(m, no) * w)[:, :, None] + np.arange(w)
        # per cluster: its reduced variables ccr (ns, L) and where the entries of its J
        # (ns, nn, L) come from in Jflat
        self.ccr, self.j_dst, self.j_src = [], [], []
        for cl in clusters:
            ccr, dst = self._reduced(cl.cc)
            self.ccr.append(ccr)
            self.j_dst.append(dst)
            self.j_src.append(self.e_src[cl.cc].ravel())
        self.J = self.R = self.Jc = self.jflat = None

    def _reduced(self, ix: np.ndarray):
        """For rows of camera unknowns ix (m, n): each row's distinct reduced variables
        (m, L, padded with the row's first) and, for the rows' expansions e_idx[ix]
        (m, n, W), their flat places in a J of shape (m, n, L)."""
        m, n = ix.shape
        W, n_red = self.e_idx.shape[1], self.n_red
        key = (np.arange(m)[:, None, None] * n_red + self.e_idx[ix]).ravel()
        uniq, inv = np.unique(key, return_inverse=True)
        row = uniq // n_red
        first = np.searchsorted(row, np.arange(m))
        pos = np.arange(len(uniq)) - first[row]
        L = int(pos.max()) + 1
        red = np.repeat((uniq[first] % n_red)[:, None], L, axis=1)
        red[row, pos] = uniq % n_red
        p = pos[inv.ravel()].reshape(m, n, W)
        return red, ((np.arange(m)[:, None, None] * n + np.arange(n)[None, :, None]) * L + p).ravel()

    # -- per iteration --------------------------------------------------------------

    def reduce(self, fB, T) -> np.ndarray:
        """S' = J^T S_uu J, its clusters' blocks (ns, L, L) raveled in turn, at the B
        values of the camera groups (fB: per family) and the clusters' S_uu blocks T.
        Raises LinAlgError for a group whose own columns are rank deficient."""
        self.J, self.R = [], []
        for b in self.batches:
            B = fB[b.fi][b.gsel]
            BO, BX, k = B[:, :, b.opos], B[:, :, b.xpos], b.k
            norm = np.linalg.norm(BO, axis=1)
            if not np.all(norm > 0):
                raise np.linalg.LinAlgError("a constraint's own columns are zero")
            d = 1.0 / norm
            U, sv, Vt = np.linalg.svd(BO * d[:, None, :])
            if not np.all(sv[:, -1] > RANK_TOL * sv[:, 0]):  # also NaN
                raise np.linalg.LinAlgError("a constraint's own columns are rank deficient")
            V = np.swapaxes(Vt, 1, 2)
            R = d[:, :, None] * ((V[:, :, :k] / sv[:, None, :]) @ np.swapaxes(U, 1, 2))  # B_O R = I
            N = d[:, :, None] * V[:, :, k:]
            self.R.append(R)
            self.J.append(np.concatenate([N, -(R @ BX)], axis=2))
        self.jflat = np.concatenate([J.ravel() for J in self.J] + [np.array([1.0, 0.0])])
        self.Jc, out = [], []
        for ccr, dst, src, Tc in zip(self.ccr, self.j_dst, self.j_src, T):
            Jc = self._j(dst, src, Tc.shape[:2] + ccr.shape[1:])
            self.Jc.append(Jc)
            out.append((np.swapaxes(Jc, 1, 2) @ Tc @ Jc).ravel())
        return np.concatenate(out)

    def _j(self, dst: np.ndarray, src: np.ndarray, shape) -> np.ndarray:
        """J's rows (m, n, L) from the places dst of _reduced and the Jflat entries src
        (the pads add 0)."""
        return np.bincount(dst, weights=self.jflat[src.ravel()], minlength=int(np.prod(shape))).reshape(shape)

    def _s_uu(self, x: np.ndarray, clusters, T) -> np.ndarray:
        """S_uu x."""
        y = np.zeros(self.n_u)
        for cl, Tc in zip(clusters, T):
            cc = cl.cc
            y += np.bincount(cc.ravel(), weights=np.einsum("nij,nj->ni", Tc, x[cc]).ravel(), minlength=self.n_u)
        return y

    def solve(self, rc: np.ndarray, fronts, clusters, T) -> np.ndarray:
        """S^-1 rc over the camera variables (unknowns, then the groups' correlates) from the
        factorisation of S' in ``fronts``."""
        nu = self.n_u
        ru = rc[:nu]
        u0 = np.zeros(nu)
        for b, R in zip(self.batches, self.R):
            u0[b.own] = np.einsum("mok,mk->mo", R, rc[b.rk])
        w = ru - self._s_uu(u0, clusters, T)
        rhs = np.zeros(self.n_red)
        rhs[:len(self.kept)] = w[self.kept]
        for b, J in zip(self.batches, self.J):
            rhs += np.bincount(b.z.ravel(), weights=np.einsum("mow,mo->mw", J, w[b.own]).ravel(),
                               minlength=self.n_red)
        z = fronts.solve(rhs)
        u = np.empty(nu)
        u[self.kept] = z[:len(self.kept)]
        for b, J in zip(self.batches, self.J):
            u[b.own] = np.einsum("mow,mw->mo", J, z[b.z]) + u0[b.own]
        r2 = ru - self._s_uu(u, clusters, T)
        x = np.empty(len(rc))
        x[:nu] = u
        for b, R in zip(self.batches, self.R):
            x[b.rk] = np.einsum("mok,mo->mk", R, r2[b.own])
        return x

    # -- the accuracy estimate ------------------------------------------------------

    def g(self, g_red):
        """(S^-1)_uu's entries (m, na, nb) for index arrays of camera unknowns, from the
        selected inverse g_red of S' (at the J of the last reduce()); None where g_red has
        not the pairs, or for a correlate's index (not asked by the cofactors of these
        groups: they have no Q)."""

        def g(ia, ib):
            ia, ib = np.asarray(ia), np.asarray(ib)
            if (ia.size and ia.max() >= self.n_u) or (ib.size and ib.max() >= self.n_u):
                return None
            Ja, ra = self._j_of(ia)
            Jb, rb = (Ja, ra) if ib is ia or np.array_equal(ia, ib) else self._j_of(ib)
            got = g_red(ra, rb)
            return None if got is None else Ja @ got @ np.swapaxes(Jb, 1, 2)

        return g

    def _j_of(self, ix: np.ndarray):
        """J's rows for the camera unknowns ix (m, n) over their rows' reduced variables:
        (J (m, n, L), the variables (m, L))."""
        red, dst = self._reduced(ix)
        return self._j(dst, self.e_src[ix], ix.shape + red.shape[1:]), red

    def cluster_g(self, g_red, c: int, rows: slice = slice(None)):
        """(S^-1)_uu on cluster c's cc x cc (those of its points in rows): J_c S'^-1 J_c^T
        on its reduced variables."""
        ccr, Jc = self.ccr[c][rows], self.Jc[c][rows]
        got = g_red(ccr, ccr)
        return None if got is None else Jc @ got @ np.swapaxes(Jc, 1, 2)
