"""The bordered system of eq 9 for observation equations, solved by their normal equations
with the points eliminated onto a dense reduced camera system: the bundle's and the
classical method's structure, on blocks of up to a few dozen photos.

Where every condition group either has a regular Q (an observation group, any A) or Q = 0
and involves one point only (fixed control, a constraint C_g du + W_g = 0), the
correlates of the observation groups come out of M = [[Q, B], [B^T, 0]] first,
K_g = P_g (r_g - B_g du) with P_g = Q_g^-1, which leaves

    [[-N, C^T], [C, 0]] [du; K_C] = [r_u - sum_g B_g^T P_g r_g; r_C],   N = sum_g B_g^T P_g B_g,

and each point's unknowns (with its constraints' correlates) come out of that, its block
D_p = [[-N_pp, C_p^T], [C_p, 0]] (-N_pp alone without constraints), H_p = -(D_p^-1)_uu
(N_pp^-1 without constraints). The camera unknowns (every unknown that is not an
eliminated point's) then solve the reduced camera system

    N_red = N_cc - sum_p N_cp H_p N_pc,

positive definite where the datum is fixed, dense and factored by Cholesky. Its sum is a
symmetric rank update V^T V in BLAS, V = L^T N_pc (H = L L^T) stacked by point, band by band
of points over the camera columns the band reaches (_bands): the point elimination of
runtime/solve/schur.py forms the same sum as one small (6 m x 6 m) block per point of m rays,
which on a block of many points a photo costs more than the rank update (bench/pycolmap_uav.py
and bench/normal_route.py time the bundle by both routes). The cofactors follow from the same
pieces: Q_cc = N_red^-1, Q_pc = -Z_p N_red^-1, Q_pp = H_p + Z_p N_red^-1 Z_p^T, and for an
observation group Q_KK = P - P B Q_uu B^T P. The groups' small products (B^T P B, B Q_uu B^T)
are einsums over arrays laid out (rows, columns, groups), all groups of a kind at once.

Taken (GaussHelmert) where its flops are at most DENSE_WORK_RATIO times those of the point
elimination's blocks (many points a photo, as on a UAV block: a reduced camera system dense
anyway), the camera unknowns at most DENSE_CAMERA_VARIABLES and the stacked N_pc at most
DENSE_ENTRIES entries; else the point elimination takes the block. A structure this does not
cover (a camera-only constraint, as the developed method's projection centres; a group
involving two points; k > 3 groups) raises NotCovered, and the caller takes the point
elimination. A Q block that turns out singular in an iteration raises LinAlgError (the
caller's fallback, the sparse QR, decides); so does a reduced system whose equilibrated
condition exceeds linalg.SINGULAR_CONDITION, the point elimination's own test.
"""

from __future__ import annotations

import numpy as np
from scipy.linalg import cho_factor, cho_solve

from .linalg import SINGULAR_CONDITION, rcond, unique_rows
from .schur import Elimination, NotCovered, groups_by_kind, point_columns, small_inverse

#: The dense reduced camera system is used up to this many camera unknowns (six a photo)...
DENSE_CAMERA_VARIABLES = 600
#: ... and while the stacked N_pc (3 n_points x n_camera) has at most this many entries.
DENSE_ENTRIES = 20_000_000
#: The dense route is taken while its flops (the rank update and the cofactors' products,
#: 3 n_points n_camera^2, and N_red's inverse, n_camera^3) are at most this many times those of
#: the point elimination's blocks (3 c^2 a point of c camera columns): bench/normal_route.py
#: times both routes on the real UAV block and on simulated blocks on either side of the
#: bound (docs/benchmarks.md, "The bundle's two routes").
DENSE_WORK_RATIO = 40
#: The rank update and the points' cofactors go band by band of this many points (_bands).
BAND_POINTS = 128


def _runs(code: np.ndarray):
    """The order that sorts code (stably; None where it is sorted already), the starts of its
    runs of equal values in that order, and the first index of each run."""
    order = np.argsort(code, kind="stable")
    if np.all(order[1:] > order[:-1]):
        order = None
    s = code if order is None else code[order]
    starts = np.flatnonzero(np.concatenate([[True], s[1:] != s[:-1]]))
    return order, starts, (starts if order is None else order[starts])


def _as_slice(ix: np.ndarray):
    """ix as a slice where it is a run of consecutive positions, else itself."""
    return slice(int(ix[0]), int(ix[-1]) + 1) if len(ix) and np.all(np.diff(ix) == 1) else ix


def _bands(kinds, n_pt: int, n_cam: int):
    """The points in bands of up to BAND_POINTS, ordered by the first and last camera column
    their N_pc rows reach, each band with the run of camera columns (a, b) that holds all its
    points' nonzeros: V^T V and Z N_red^-1 band by band over those columns only. On a block of
    strips a point's rays reach a few neighbouring photos, and a band a fraction of the camera
    columns (bench/normal_route.py); where every point reaches every photo, one band of all."""
    lo, hi = np.full(n_pt, n_cam, dtype=np.int64), np.zeros(n_pt, dtype=np.int64)
    for kd in kinds:
        np.minimum.at(lo, kd.point, kd.cam.min(axis=1))
        np.maximum.at(hi, kd.point, kd.cam.max(axis=1) + 1)
    lo = np.minimum(lo, hi)   # a point without camera columns: an empty run
    order = np.lexsort((hi, lo))
    bands = [(pts, int(lo[pts].min()), int(hi[pts].max()))
             for pts in np.array_split(order, max(1, -(-n_pt // BAND_POINTS)))]
    return [(pts, a, b) for pts, a, b in bands if a < b]


def _put(Q: np.ndarray, rows, cols, X: np.ndarray) -> None:
    """Q[rows, cols] = X for slices or index arrays of positions (_Kind.block's inverse)."""
    if isinstance(rows, slice) and isinstance(cols, slice):
        Q[rows, cols] = X
    else:
        Q[np.arange(Q.shape[0])[rows][:, None], np.arange(Q.shape[1])[cols][None, :]] = X


class _Kind:
    """The observation groups of one batch with one pattern of columns: which of the c
    columns are camera unknowns (positions ic) and which a point's (positions ip, its local
    coordinates local), and where their normal matrices' blocks are summed: N_cc by the
    groups' sets of camera columns (the bundle's rows, photo by photo, are a few runs), N_pp
    by point, N_pc entry by entry."""

    def __init__(self, batch, groups, rows, cols, ic, ip, local, cam, point, n_cam, n_batch):
        self.batch, self.groups, self.rows, self.cols = batch, groups, rows, cols
        self.whole = len(groups) == n_batch   # every group of its batch, in order (groups are sorted)
        self.ic, self.ip, self.cam, self.point = ic, ip, cam, point
        # the camera and point positions as slices where they are runs (the bundle's 6 then 3):
        # views of B, not copies, in every iteration's products
        self.sc, self.sp = _as_slice(ic), _as_slice(ip)
        nc, npc = len(ic), len(ip)
        # flat positions in N_cc (n_cam x n_cam), N_pp (n_points x 3 x 3) and N_pc (n_points x 3
        # x n_cam), laid out as _factor forms the groups' normal matrices, (rows, columns,
        # groups): where their blocks are summed, and where the cofactors gather Q_uu's
        self.cc = self.cc_sum = self.pp_sum = self.pc_put = None
        if nc:
            # N_cc by the groups' sets of camera columns (the bundle's rows, photo by photo, are
            # a few runs of one set each): summed over each run first
            sets = unique_rows(cam)[1]
            self.cc = _runs(sets)
            self.cc_set = sets   # each group's set (0 .. runs - 1, as cc's runs)
            c = cam[self.cc[2]].T
            self.cc_sum = (c[:, None, :] * n_cam + c[None, :, :]).ravel()
        if npc:
            # N_pp entry by entry (the groups are in photo order, a point's scattered)
            self.pp_sum = (point[None, None, :] * 9 + local[:, None, None] * 3 + local[None, :, None]).ravel()
        if nc and npc:
            self.pc_put = ((point[None, None, :] * 3 + local[:, None, None]) * n_cam + cam.T[None, :, :]).ravel()

    @staticmethod
    def block(G: np.ndarray, rows, cols) -> np.ndarray:
        """G[rows, cols] of normal matrices laid out (c, c, groups), for slices or index
        arrays of positions."""
        if isinstance(rows, slice) and isinstance(cols, slice):
            return G[rows, cols]
        r = np.arange(G.shape[0])[rows]
        return G[r[:, None], np.arange(G.shape[1])[cols][None, :]]

    def of(self, x: np.ndarray) -> np.ndarray:
        """Its groups' rows of a batch's array (a view of the whole, else a copy)."""
        return x if self.whole else x[self.groups]


class NormalSchur(Elimination):
    def __init__(self, batches, n_unknown: int, offsets: list[int], n_cond: int, point_start):
        nu = n_unknown
        pstart, loc = point_columns(point_start, nu)
        n_pt = len(pstart)
        trip = pstart[:, None] + np.arange(3)
        cam_cols = np.flatnonzero(loc < 0)
        n_cam = len(cam_cols)
        if n_cam > DENSE_CAMERA_VARIABLES or 3 * n_pt * n_cam > DENSE_ENTRIES:
            raise NotCovered("a reduced camera system too large to be dense")
        cam_of = np.full(nu, -1, dtype=np.int64)
        cam_of[cam_cols] = np.arange(n_cam)
        lp = np.full(nu, -1, dtype=np.int64)
        lp[trip] = np.arange(3)
        self.nu, self.nc, self.n_pt, self.n_cam = nu, n_cond, n_pt, n_cam
        self.pstart, self.cam_cols, self.loc, self.cam_of = pstart, cam_cols, loc, cam_of
        self.kinds: list[_Kind] = []
        self.constraints = []   # (batch, groups, their point) of the Q = 0 groups
        covered = np.zeros(n_pt, dtype=bool)
        for bi, b in enumerate(batches):
            L = loc[b.cols]
            pmax = L.max(axis=1)
            if np.any((L >= 0) & (L != pmax[:, None])):
                raise NotCovered("a condition group involves two points")
            if b.k > 3:
                raise NotCovered("groups of more than three conditions")
            zero = np.ones(b.n, dtype=bool) if b.A is None else ~np.any(b.Q().reshape(b.n, -1), axis=1)
            con = np.flatnonzero(zero)
            if len(con):
                if np.any(L[con] < 0):
                    raise NotCovered("a constraint on camera unknowns")
                self.constraints.append((bi, con, pmax[con]))
                covered[pmax[con]] = True
            obs = np.flatnonzero(~zero)
            if not len(obs):
                continue
            covered[pmax[obs][pmax[obs] >= 0]] = True
            # the groups by their pattern: camera or point column, and the point's coordinate
            pattern = lp[b.cols[obs]]
            pats, pid = unique_rows(pattern)
            for j, pat in enumerate(pats):
                g = obs[pid == j]
                cols = b.cols[g]
                ic, ip = np.flatnonzero(pat < 0), np.flatnonzero(pat >= 0)
                rows = offsets[bi] + g[:, None] * b.k + np.arange(b.k)
                self.kinds.append(_Kind(bi, g, rows, cols, ic, ip, pat[ip], cam_of[cols[:, ic]], pmax[g], n_cam, b.n))
        if not covered.all():
            raise NotCovered("a point in no condition")
        # the dense route's flops against the point elimination's blocks (a point of c camera
        # columns: a c x c block), BLAS against many small products: where the photos share
        # few points the reduced camera system is mostly zeros, and the dense route loses
        c = np.zeros(n_pt)
        for kd in self.kinds:
            if len(kd.ip):
                c += len(kd.ic) * np.bincount(kd.point, minlength=n_pt)
        self.work_ratio = (3 * n_pt * n_cam ** 2 + n_cam ** 3) / max(3 * float(c @ c), 1.0)
        if self.work_ratio > DENSE_WORK_RATIO:
            raise NotCovered("a sparse reduced camera system: the point elimination is cheaper")
        # N_pc is written, not summed, where no two groups share a (point, camera column)
        # entry (a photo measuring a point once); the zeros between stay
        pc = [kd.pc_put for kd in self.kinds if kd.pc_put is not None]
        self.pc_written = len(pc) == 1 and np.bincount(pc[0], minlength=n_pt * 3 * n_cam).max() <= 1
        self._npc = None
        self.bands = _bands([kd for kd in self.kinds if kd.pc_put is not None], n_pt, n_cam)
        # the points with constraints, by their number of constraint rows (one batched inverse each)
        kc = np.zeros(n_pt, dtype=np.int64)
        for bi, g, p in self.constraints:
            np.add.at(kc, p, batches[bi].k)
        self.free, self.fixed = np.flatnonzero(kc == 0), np.flatnonzero(kc > 0)
        self.bound = []   # (kc, points, per point and constraint row: (point, batch, group, row in group, system row))
        if self.constraints:
            R = np.concatenate([np.stack([p, np.full(len(g), bi), g, np.full(len(g), r), offsets[bi] + g * batches[bi].k + r],
                                         axis=1)
                                for bi, g, p in self.constraints for r in range(batches[bi].k)])
            R = R[np.lexsort((R[:, 4], R[:, 0]))]
            for n in np.unique(kc[kc > 0]):
                pts = np.flatnonzero(kc == n)
                self.bound.append((int(n), pts, R[np.isin(R[:, 0], pts)].reshape(len(pts), n, 5)))
        self._q_of, self._p = None, None

    # -- per iteration --------------------------------------------------------------

    def _weights(self, batches) -> list[np.ndarray]:
        """P = Q^-1 of every kind, kept while the batches' Q arrays are the same objects (the
        bundle's image rows and control: one Q for every iteration); LinAlgError where a Q
        block is not definite or a constraint's Q is no longer zero."""
        qs = [batches[kd.batch].Q() for kd in self.kinds]
        if self._q_of is not None and all(a is b for a, b in zip(qs, self._q_of)):
            return self._p
        Ps = []
        for kd, Q in zip(self.kinds, qs):
            P = small_inverse(kd.of(Q))
            if P is None:
                raise np.linalg.LinAlgError("a singular covariance of the observations")
            Ps.append(P)
        # P laid out (k, k, groups) for _factor's products
        self._p_by_entry = [np.ascontiguousarray(P.transpose(1, 2, 0)) for P in Ps]
        for bi, g, _ in self.constraints:
            b = batches[bi]
            if b.A is not None and np.any(b.Q()[g]):
                raise np.linalg.LinAlgError("a constraint became an observation")
        self._q_of, self._p = qs, Ps
        return Ps

    def _factor(self, batches) -> None:
        Ps = self._weights(batches)
        n_pt, n_cam = self.n_pt, self.n_cam
        Ncc = np.zeros(n_cam * n_cam)
        if self.pc_written:
            if self._npc is None:
                self._npc = np.zeros(n_pt * 3 * n_cam)
            Npc = self._npc
        else:
            Npc = np.zeros(n_pt * 3 * n_cam)
        Npp = np.zeros((n_pt, 3, 3))
        Bs = []
        for kd, P in zip(self.kinds, self._p_by_entry):
            B = kd.of(batches[kd.batch].B)
            Bs.append(B)
            # each group's normal matrix B^T P B entry by entry over all groups at once, laid
            # out (c, c, groups): numpy's stacked products of many tiny matrices cost several
            # times as much
            Bt = np.ascontiguousarray(B.transpose(1, 2, 0))
            G = np.einsum("kin,kjn->ijn", Bt, np.einsum("kln,lcn->kcn", P, Bt))
            if kd.cc is not None:
                order, starts, _ = kd.cc
                C = kd.block(G, kd.sc, kd.sc)
                runs = np.add.reduceat(C if order is None else C[:, :, order], starts, axis=2)
                Ncc += np.bincount(kd.cc_sum, runs.ravel(), minlength=n_cam * n_cam)
            if kd.pp_sum is not None:
                Npp.reshape(-1)[:] += np.bincount(kd.pp_sum, kd.block(G, kd.sp, kd.sp).ravel(), minlength=9 * n_pt)
                if kd.cc is not None:
                    X = kd.block(G, kd.sp, kd.sc).ravel()
                    if self.pc_written:
                        Npc[kd.pc_put] = X
                    else:
                        Npc += np.bincount(kd.pc_put, X, minlength=len(Npc))
        Ncc = Ncc.reshape(n_cam, n_cam)
        Npc = Npc.reshape(n_pt, 3, n_cam)
        H = np.empty((n_pt, 3, 3))
        free = self.free
        if len(free):
            Hf = small_inverse(Npp[free])
            if Hf is None:   # a point of nearly parallel rays: its inverse by LU
                Hf = np.linalg.inv(Npp[free])
            H[free] = Hf
        self.Dinv = []
        for n, pts, sel in self.bound:
            D = np.zeros((len(pts), 3 + n, 3 + n))
            D[:, :3, :3] = -Npp[pts]
            for j in range(n):
                for i, (bi, g, r) in enumerate(sel[:, j, 1:4].tolist()):
                    b = batches[bi]
                    np.add.at(D[i, 3 + j], b.cols[g] - self.pstart[pts[i]], b.B[g, r])
                D[:, :3, 3 + j] = D[:, 3 + j, :3]
            Di = np.linalg.inv(D)
            if n == 3:   # C regular: the point is fixed, its block of the inverse exactly zero
                Di[:, :3, :3] = 0.0
            H[pts] = -Di[:, :3, :3]
            self.Dinv.append(Di)
        # N_red = N_cc - sum N_cp H N_pc: the free points' part as V^T V, V = L^T N_pc with
        # H = L L^T (one symmetric rank update, half the product's flops), the others' directly
        Nred = Ncc.copy()
        rest = np.arange(n_pt)
        if len(free):
            try:
                L = np.zeros((n_pt, 3, 3))   # zero for the points with constraints (below)
                L[free] = np.linalg.cholesky(H[free])
            except np.linalg.LinAlgError:
                L = None
            if L is not None:
                Lt = np.swapaxes(L, 1, 2)
                for pts, a, b in self.bands:
                    V = (Lt[pts] @ Npc[pts, :, a:b]).reshape(-1, b - a)
                    Nred[a:b, a:b] -= V.T @ V   # numpy's syrk: exactly symmetric
                rest = self.fixed
        if len(rest):
            Nred -= Npc[rest].reshape(-1, n_cam).T @ (H[rest] @ Npc[rest]).reshape(-1, n_cam)
            Nred = 0.5 * (Nred + Nred.T)
        d = np.diagonal(Nred)
        if not np.all(d > 0):
            raise np.linalg.LinAlgError("the reduced camera system is not definite")
        s = 1.0 / np.sqrt(d)
        scaled = s[:, None] * Nred * s
        try:
            cho = cho_factor(scaled, lower=True, check_finite=False)
        except np.linalg.LinAlgError:
            raise np.linalg.LinAlgError("the reduced camera system is singular") from None
        anorm = float(np.abs(scaled).sum(axis=0).max())
        if not rcond(np.tril(cho[0]), anorm) * SINGULAR_CONDITION >= 1.0:
            raise np.linalg.LinAlgError("the reduced camera system is singular")
        self.Ps, self.Bs, self.H, self.Npc = Ps, Bs, H, Npc
        self.cho, self.s = cho, s

    def _red_solve(self, b: np.ndarray) -> np.ndarray:
        """N_red^-1 b (b of one or more columns)."""
        s = self.s if b.ndim == 1 else self.s[:, None]
        return s * cho_solve(self.cho, s * b, check_finite=False)

    def _solve(self, rhs: np.ndarray) -> np.ndarray:
        """M^-1 rhs for a full-length rhs (conditions then unknowns)."""
        nc, n_pt, n_cam = self.nc, self.n_pt, self.n_cam
        ru = rhs[nc:].copy()
        rs = []
        for kd, P, B in zip(self.kinds, self.Ps, self.Bs):
            r = rhs[kd.rows]
            rs.append(r)
            ru -= np.bincount(kd.cols.ravel(), np.einsum("nkc,nk->nc", B, np.einsum("nij,nj->ni", P, r)).ravel(),
                              minlength=self.nu)
        pc = self.pstart[:, None] + np.arange(3)
        rp = ru[pc]
        rC = [rhs[sel[:, :, 4]] for _, _, sel in self.bound]
        free, H = self.free, self.H
        y = np.empty((n_pt, 3))
        y[free] = -np.einsum("nij,nj->ni", H[free], rp[free])
        for (n, pts, _), Di, r in zip(self.bound, self.Dinv, rC):
            y[pts] = np.einsum("nij,nj->ni", Di[:, :3], np.concatenate([rp[pts], r], axis=1))
        Npc = self.Npc.reshape(-1, n_cam)
        duc = -self._red_solve(ru[self.cam_cols] + Npc.T @ y.ravel())
        t = rp + (Npc @ duc).reshape(n_pt, 3)
        x = np.zeros_like(rhs)
        du = np.empty(self.nu)
        du[self.cam_cols] = duc
        dup = np.empty((n_pt, 3))
        dup[free] = -np.einsum("nij,nj->ni", H[free], t[free])
        for (n, pts, sel), Di, r in zip(self.bound, self.Dinv, rC):
            xp = np.einsum("nij,nj->ni", Di, np.concatenate([t[pts], r], axis=1))
            dup[pts] = xp[:, :3]
            x[sel[:, :, 4]] = xp[:, 3:]
        du[pc] = dup
        x[nc:] = du
        for kd, r, P, B in zip(self.kinds, rs, self.Ps, self.Bs):
            x[kd.rows] = np.einsum("nij,nj->ni", P, r - np.einsum("nkc,nc->nk", B, du[kd.cols]))
        return x

    # -- the accuracy estimate ------------------------------------------------------

    def _q(self, a: np.ndarray, b: np.ndarray, Gi: np.ndarray, ZG: np.ndarray, Qpp: np.ndarray) -> np.ndarray:
        """Q_uu[a, b] for index arrays a, b that broadcast, where a point's column pairs only
        with the columns of the same point or the cameras'."""
        la, lb = self.loc[a], self.loc[b]
        ca, cb = np.maximum(self.cam_of[a], 0), np.maximum(self.cam_of[b], 0)
        pa, pb = np.maximum(la, 0), np.maximum(lb, 0)
        ia, ib = np.where(la >= 0, a - self.pstart[pa], 0), np.where(lb >= 0, b - self.pstart[pb], 0)
        return np.where(la < 0, np.where(lb < 0, Gi[ca, cb], -ZG[pb, ib, ca]),
                        np.where(lb < 0, -ZG[pa, ia, cb], Qpp[pa, ia, ib]))

    def _point_cofactors(self, Gi: np.ndarray, full: bool):
        """Z N_red^-1 (n_points, 3, n_camera), Z = H N_pc, and Q_pp = H + Z N_red^-1 Z^T. Not
        full: Z N_red^-1 over each band's own camera columns only and zero beyond them, which
        is all that Q_pp and q_vv read (a point's N_pc and Z lie in its band's columns)."""
        n_pt, n_cam, H, Npc = self.n_pt, self.n_cam, self.H, self.Npc
        ZG, Qpp = np.zeros((n_pt, 3, n_cam)), H.copy()
        for pts, a, b in self.bands:
            Z = H[pts] @ Npc[pts, :, a:b]
            if full:
                ZG[pts] = (Z.reshape(-1, b - a) @ Gi[a:b]).reshape(len(pts), 3, n_cam)
                inner = ZG[pts, :, a:b]
            else:
                inner = (Z.reshape(-1, b - a) @ Gi[a:b, a:b]).reshape(len(pts), 3, b - a)
                ZG[pts, :, a:b] = inner
            Qpp[pts] += np.einsum("pic,pjc->pij", inner, Z)
        return ZG, Qpp

    def _cofactors(self, batches, unknown_groups: dict, qvv_batches: set[int], want_full: bool):
        """(blocks, qvv, full Q_uu or None), as PointSchur.cofactors; None for a group of
        unknowns that mixes two points."""
        n_pt, n_cam = self.n_pt, self.n_cam
        Gi = self._red_solve(np.eye(n_cam))
        Gi = 0.5 * (Gi + Gi.T)
        asked = list(groups_by_kind(unknown_groups, self.loc, self.pstart))
        # a group of a point's and camera unknowns, and the full Q_uu, read Z N_red^-1 anywhere
        mixed = any(np.any(~cam & ~pt) for _, _, _, cam, pt in asked)
        ZG, Qpp = self._point_cofactors(Gi, want_full or mixed)
        blocks = {}
        for keys, C, L, cam, pt in asked:
            ci = self.cam_of[C[cam]]
            for key, q in zip([keys[i] for i in np.flatnonzero(cam)], Gi[ci[:, :, None], ci[:, None, :]]):
                blocks[key] = q
            for key, q in zip([keys[i] for i in np.flatnonzero(pt)], Qpp[L[pt, 0]]):
                blocks[key] = q
            for i in np.flatnonzero(~cam & ~pt):
                pts = L[i][L[i] >= 0]
                if np.any(pts != pts[0]):
                    return None
                blocks[keys[i]] = self._q(C[i][:, None], C[i][None, :], Gi, ZG, Qpp)
        qvv = {}
        for i in qvv_batches:
            b = batches[i]
            out = np.zeros((b.n, b.S.shape[1]))   # a constraint's v is zero
            for kd, P in zip(self.kinds, self._p_by_entry):
                if kd.batch != i:
                    continue
                # each group's Q_uu over its columns from its camera and point blocks, and
                # B Q_uu B^T, laid out (rows, columns, groups) as in _factor
                Bt = np.ascontiguousarray(kd.of(b.B).transpose(1, 2, 0))
                c = Bt.shape[1]
                Q = np.empty((c, c, len(kd.groups)))
                nc, npc, n = len(kd.ic), len(kd.ip), len(kd.groups)
                if nc:
                    _put(Q, kd.sc, kd.sc, np.take(Gi, kd.cc_sum).reshape(nc, nc, -1)[:, :, kd.cc_set])
                if npc:
                    _put(Q, kd.sp, kd.sp, np.take(Qpp, kd.pp_sum).reshape(npc, npc, n))
                    if nc:
                        X = np.take(ZG, kd.pc_put).reshape(npc, nc, n)
                        _put(Q, kd.sp, kd.sc, -X)
                        _put(Q, kd.sc, kd.sp, -X.transpose(1, 0, 2))
                BQB = np.einsum("kjn,ljn->kln", np.einsum("kin,ijn->kjn", Bt, Q), Bt)
                PBQBP = np.einsum("kjn,jln->kln", np.einsum("kin,ijn->kjn", P, BQB), P)
                Qkk = (P - PBQBP).transpose(2, 0, 1)
                SA = kd.of(b.S) @ np.swapaxes(kd.of(b.A), 1, 2)
                out[kd.groups] = np.einsum("nij,njk,nik->ni", SA, Qkk, SA)
            qvv[i] = out
        full_q = None
        if want_full:
            every = np.arange(self.nu)
            full_q = self._q(every[:, None], every[None, :], Gi, ZG, Qpp)
            # two different points: Z_p N_red^-1 Z_q^T (_q holds a point's pairs with itself only)
            pc = (self.pstart[:, None] + np.arange(3)).ravel()
            Qp = ZG.reshape(-1, n_cam) @ (self.H @ self.Npc).reshape(-1, n_cam).T
            for p in range(n_pt):
                Qp[3 * p:3 * p + 3, 3 * p:3 * p + 3] += self.H[p]
            full_q[np.ix_(pc, pc)] = Qp
        return blocks, qvv, full_q
