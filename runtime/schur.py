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
factorisation of S by dense fronts in a nested-dissection order (runtime/multifrontal.py;
G only on the fronts' pattern, which holds every pair the cofactors ask for). The
clusters are indefinite (a zero block for the point's unknowns, and Q has zero rows for
projection centres and fixed control) and so is the developed method's S; both are
factored with partial pivoting (LU) within each block, which is why this does not need Q
regular, unlike the normal equations B^T Q^-1 B. The bundle's and the classical method's
S (no camera groups) is minus their reduced normal matrix, negative definite: its fronts
are factored by Cholesky, of -S.

Everything that depends only on which unknowns the groups involve -- the clusters, the
pattern of S, its ordering and fronts, where each entry lands -- is computed once per structure
(the adjustments keep the structure over their iterations); each iteration only fills
values. A structure this does not cover (a group involving two points, a point in no
group) raises NotCovered, and the caller keeps the general sparse QR (runtime/linalg.py).
"""

from __future__ import annotations

import numpy as np

from .linalg import single_threaded_blas
from .multifrontal import Multifrontal


class NotCovered(Exception):
    pass


class PointSchur:
    def __init__(self, batches, n_unknown: int, offsets: list[int], n_cond: int, point_start):
        nu = n_unknown
        self.nu, self.nc = nu, n_cond
        pstart = np.asarray(point_start, dtype=np.int64)
        if len(pstart) == 0:
            raise NotCovered("no points")
        loc = np.full(nu, -1, dtype=np.int64)
        trip = pstart[:, None] + np.arange(3)
        if trip.max() >= nu or len(np.unique(trip)) != trip.size:
            raise NotCovered("point columns overlap")
        loc[trip] = np.arange(len(pstart))[:, None]
        n_pt = len(pstart)
        self.loc, self.pstart, self.n_pt = loc, pstart, n_pt
        cam_cols = np.flatnonzero(loc < 0)
        cam_of_col = np.full(nu, -1, dtype=np.int64)
        cam_of_col[cam_cols] = np.arange(len(cam_cols))
        n_cam = len(cam_cols)
        self.cam_cols, self.cam_of_col = cam_cols, cam_of_col

        # families: the batches of one shape (k, c, with or without A), taken as one
        # (the methods build a batch per model or photo; the elimination works per family)
        fam_key: dict[tuple, int] = {}
        fams = []
        for bi, b in enumerate(batches):
            key = (b.k, b.cols.shape[1], None if b.A is None else b.A.shape[2])
            if key not in fam_key:
                fam_key[key] = len(fams)
                fams.append({"k": b.k, "has_a": b.A is not None, "members": []})
            fams[fam_key[key]]["members"].append(bi)
        for f in fams:
            f["n"] = np.array([batches[bi].n for bi in f["members"]])
            f["start"] = np.concatenate([[0], np.cumsum(f["n"])])
            f["cols"] = np.concatenate([batches[bi].cols for bi in f["members"]])
            k = f["k"]
            f["rows"] = np.concatenate([offsets[bi] + np.arange(batches[bi].n * k).reshape(-1, k)
                                        for bi in f["members"]])
        self.fams = fams

        per_point, cam_groups, patterns = [], [], []
        for fi, f in enumerate(fams):
            L = loc[f["cols"]]
            pmax = L.max(axis=1)
            pmin = np.where(L >= 0, L, np.iinfo(np.int64).max).min(axis=1)
            if np.any((pmax >= 0) & (pmin != pmax)):
                raise NotCovered("a condition group involves two points")
            pat, pat_id = np.unique(L >= 0, axis=0, return_inverse=True)
            patterns.append(pat)
            g = np.flatnonzero(pmax >= 0)
            per_point.append(np.stack([pmax[g], np.full(len(g), fi), g, pat_id.ravel()[g]], axis=1))
            gc = np.flatnonzero(pmax < 0)
            if len(gc):
                cam_groups.append((fi, gc))
        # camera variables: the unknowns, then the correlates of the camera groups
        cam_full = [n_cond + cam_cols]
        self.cam_groups = []
        for fi, gc in cam_groups:
            k = fams[fi]["k"]
            rk = n_cam + np.arange(len(gc) * k).reshape(len(gc), k)
            self.cam_groups.append((fi, gc, rk))
            cam_full.append(fams[fi]["rows"][gc].ravel())
            n_cam += len(gc) * k
        self.n_cam = n_cam
        self.cam_full = np.concatenate(cam_full)  # index in the full vector of each camera variable

        entries = np.concatenate(per_point)
        entries = entries[np.lexsort((entries[:, 2], entries[:, 1], entries[:, 0]))]
        starts = np.searchsorted(entries[:, 0], np.arange(n_pt + 1))
        if np.any(np.diff(starts) == 0):
            raise NotCovered("a point in no condition")
        # points with the same kinds of groups (family and pattern, in order) share a cluster shape
        count = np.diff(starts)
        sigs: dict[tuple, np.ndarray] = {}
        for m in np.unique(count):
            pts_m = np.flatnonzero(count == m)
            e = np.stack([entries[starts[pts_m] + j] for j in range(m)], axis=1)  # (n, m, 4)
            code = np.concatenate([e[:, :, 1], e[:, :, 3]], axis=1)
            uniq, inv = np.unique(code, axis=0, return_inverse=True)
            for u_i, row in enumerate(uniq):
                sigs[tuple(row.tolist())] = pts_m[inv.ravel() == u_i]

        self.clusters = []
        for sig, pts in sigs.items():
            m = len(sig) // 2
            kinds = [(sig[j], sig[m + j]) for j in range(m)]
            e = np.stack([entries[starts[pts] + j] for j in range(m)], axis=1)  # (n_s, m, 4)
            ks = [fams[fi]["k"] for fi, _ in kinds]
            nK = sum(ks)
            sz = nK + 3
            ns = len(pts)
            parts, ccs, fidx = [], [], []
            off, ecol = 0, 0
            for j, (fi, pid) in enumerate(kinds):
                f, g, k = fams[fi], e[:, j, 2], ks[j]
                mask = patterns[fi][pid]
                own = np.flatnonzero(mask)
                other = np.flatnonzero(~mask)
                fcols = f["cols"][g]
                lcols = fcols[:, own] - pstart[pts][:, None]  # (n_s, nl) in 0..2
                # flat positions in D (ns, sz, sz) of this group's B entries on the point's columns
                rows = off + np.arange(k)
                d_pos = (np.arange(ns)[:, None, None] * sz * sz + rows[None, :, None] * sz
                         + nK + lcols[:, None, :])  # (n_s, k, nl)
                q_pos = None
                if f["has_a"]:
                    q_pos = (np.arange(ns)[:, None, None] * sz * sz + rows[None, :, None] * sz + rows[None, None, :])
                parts.append((fi, g, off, k, own, other, d_pos.ravel(), None if q_pos is None else q_pos.ravel(),
                              ecol))
                ccs.append(cam_of_col[fcols[:, other]])
                fidx.append(f["rows"][g])
                off += k
                ecol += len(other)
            fidx.append(n_cond + pstart[pts][:, None] + np.arange(3))
            cc = np.concatenate(ccs, axis=1)
            nn = cc.shape[1]
            self.clusters.append(dict(pts=pts, parts=parts, nK=nK, sz=sz, ns=ns, nn=nn, cc=cc,
                                      fidx=np.concatenate(fidx, axis=1)))
        # the entries of S: every pair within a cluster's cc (not written out: millions), and
        # those of the camera groups
        S_r, S_c = [], []
        for fi, gc, rk in self.cam_groups:
            f = fams[fi]
            cc = cam_of_col[f["cols"][gc]]
            k, c = f["k"], f["cols"].shape[1]
            r = np.repeat(rk[:, :, None], c, axis=2)
            cl = np.repeat(cc[:, None, :], k, axis=1)
            S_r += [r.ravel(), cl.ravel()]
            S_c += [cl.ravel(), r.ravel()]
            if f["has_a"]:
                S_r.append(np.repeat(rk, k, axis=1).ravel())
                S_c.append(np.tile(rk, (1, k)).ravel())
        none = [np.zeros(0, dtype=np.int64)]
        self.cam_r, self.cam_c = np.concatenate(S_r + none), np.concatenate(S_c + none)

        # supernodes: a camera group's correlates with the columns only it involves (a
        # projection centre's conditions and the centre they alone fix: together a regular
        # block, where either alone has a zero diagonal); every other variable on its own
        sn = np.full(n_cam, -1, dtype=np.int64)
        n_sn = 0
        count = np.zeros(nu, dtype=np.int64)
        for fi, gc, _ in self.cam_groups:
            np.add.at(count, fams[fi]["cols"][gc].ravel(), 1)
        for fi, gc, rk in self.cam_groups:
            cols = fams[fi]["cols"][gc]
            for j in range(len(gc)):
                sn[rk[j]] = n_sn
                own = cam_of_col[cols[j][count[cols[j]] == 1]]
                own = own[own >= 0]
                sn[own[sn[own] < 0]] = n_sn
                n_sn += 1
        free = np.flatnonzero(sn < 0)
        sn[free] = n_sn + np.arange(len(free))
        n_sn += len(free)
        # without camera groups (the bundle, the classical method) S is minus the reduced
        # normal matrix, negative definite: factored by Cholesky, of -S; the developed
        # method's projection-centre conditions make it indefinite
        self.fronts = Multifrontal([cl["cc"] for cl in self.clusters], self.cam_r, self.cam_c, sn, n_sn,
                                   definite=0 if self.cam_groups else -1)
        # where each cluster's entries (T of _factor, (ns, nn, nn)) and the camera groups' land
        # in the fronts, in the order _factor writes their values
        self.place = np.concatenate([self.fronts.places(cl["cc"][:, :, None], cl["cc"][:, None, :]).ravel()
                                     for cl in self.clusters] + [self.fronts.places(self.cam_r, self.cam_c)])
        self.ready = False

    # -- per iteration --------------------------------------------------------------

    def _factor(self, batches) -> None:
        """Eliminate the clusters and factor S at the values of ``batches``; raises
        LinAlgError when a cluster or a pivot block of S is singular."""
        fB, fQ = [], []
        for f in self.fams:
            bs = [batches[bi] for bi in f["members"]]
            fB.append(bs[0].B if len(bs) == 1 else np.concatenate([b.B for b in bs]))
            if f["has_a"]:
                A = bs[0].A if len(bs) == 1 else np.concatenate([b.A for b in bs])
                Sg = bs[0].S if len(bs) == 1 else np.concatenate([b.S for b in bs])
                fQ.append(np.einsum("nij,njk,nlk->nil", A, Sg, A))
            else:
                fQ.append(None)
        vals = np.empty(len(self.place))
        at = 0
        self.Dinv, self.Y, self.T = [], [], []
        for cl in self.clusters:
            ns, sz, nK = cl["ns"], cl["sz"], cl["nK"]
            D = np.zeros(ns * sz * sz)
            E = np.zeros((ns, sz, cl["nn"]))
            for fi, g, off, k, own, other, d_pos, q_pos, ecol in cl["parts"]:
                Bg = fB[fi][g]
                if q_pos is not None:
                    D[q_pos] += fQ[fi][g].ravel()
                D[d_pos] += Bg[:, :, own].ravel()
                E[:, off:off + k, ecol:ecol + len(other)] = Bg[:, :, other]
            D = D.reshape(ns, sz, sz)
            D[:, nK:, :nK] = np.swapaxes(D[:, :nK, nK:], 1, 2)
            Dinv = np.linalg.inv(D)
            Y = Dinv @ E
            # T = -E^T Y written in place into vals: no copy of its millions of entries
            nn = cl["nn"]
            T = vals[at:at + ns * nn * nn].reshape(ns, nn, nn)
            np.matmul(np.swapaxes(E, 1, 2), Y, out=T)
            np.negative(T, out=T)
            at += T.size
            self.Dinv.append(Dinv)
            self.Y.append(Y)
            self.T.append(T)
        cam_v = []
        for fi, gc, rk in self.cam_groups:
            Bc = fB[fi][gc].ravel()
            cam_v += [Bc, Bc]
            if fQ[fi] is not None:
                cam_v.append(fQ[fi][gc].ravel())
        self.cam_v = np.concatenate(cam_v) if cam_v else np.zeros(0)
        vals[at:] = self.cam_v
        self.fronts.factor_placed(self.place, vals)
        self.ready = True

    def _solve(self, rhs: np.ndarray) -> np.ndarray:
        """M^-1 rhs for a full-length rhs (conditions then unknowns)."""
        x = np.zeros_like(rhs)
        rc = rhs[self.cam_full].copy()
        ys = []
        for cl, Dinv, Y in zip(self.clusters, self.Dinv, self.Y):
            rp = rhs[cl["fidx"]]
            ys.append(np.einsum("nij,nj->ni", Dinv, rp))
            # r_c - E^T D^-1 r_p = r_c - Y^T r_p (D symmetric)
            np.add.at(rc, cl["cc"].ravel(), -np.einsum("nij,ni->nj", Y, rp).ravel())
        xc = self.fronts.solve(rc)
        x[self.cam_full] = xc
        for cl, Y, y in zip(self.clusters, self.Y, ys):
            x[cl["fidx"]] = y - np.einsum("nij,nj->ni", Y, xc[cl["cc"]])
        return x

    # -- the accuracy estimate ------------------------------------------------------

    def _cofactors(self, batches, unknown_groups: dict, qvv_batches: set[int], want_full: bool):
        """As gauss_helmert._cofactors_schur, from the factorisation of the last factor():
        (blocks, qvv, full Q_uu or None), or None when a group asked for has unknowns
        that share no front of S (then the caller solves for the columns)."""
        point_of = {}
        cam_idx = {}
        for key, cols in unknown_groups.items():
            cols = np.asarray(cols, dtype=np.int64)
            L = self.loc[cols]
            if np.all(L >= 0) and len(cols) == 3 and len(set(L.tolist())) == 1 \
                    and np.array_equal(cols, self.pstart[L[0]] + np.arange(3)):
                point_of[key] = int(L[0])
            elif np.all(L < 0):
                cam_idx[key] = self.cam_of_col[cols]
            else:
                return None
        G = self.fronts.selected_inverse()
        blocks = {}
        by_len: dict[int, list] = {}  # one call of G for all groups of a length (a photo's 6, a model's 7)
        for key, ci in cam_idx.items():
            by_len.setdefault(len(ci), []).append(key)
        for keys in by_len.values():
            ci = np.stack([cam_idx[key] for key in keys])
            got = G(ci, ci)
            if got is None:  # a group whose unknowns share no front
                return None
            for key, b in zip(keys, -got):
                blocks[key] = b
        fam_of = {bi: (fi, j) for fi, f in enumerate(self.fams) for j, bi in enumerate(f["members"])}
        qfams = {fam_of[i][0] for i in qvv_batches}
        qkk = {fi: np.zeros((len(self.fams[fi]["rows"]), self.fams[fi]["k"], self.fams[fi]["k"])) for fi in qfams}
        key_of_point = {p: key for key, p in point_of.items()}
        for cl, Dinv, Y in zip(self.clusters, self.Dinv, self.Y):
            nK = cl["nK"]
            Gc = G(cl["cc"], cl["cc"])
            if Gc is None:
                return None
            X = Dinv + Y @ Gc @ np.swapaxes(Y, 1, 2)
            Xu = -X[:, nK:, nK:]
            for p, x in zip(cl["pts"].tolist(), Xu):
                if p in key_of_point:
                    blocks[key_of_point[p]] = x
            for fi, g, off, k, *_ in cl["parts"]:
                if fi in qkk:
                    qkk[fi][g] = X[:, off:off + k, off:off + k]
        for fi, gc, rk in self.cam_groups:
            if fi in qkk:
                Gk = G(rk, rk)
                if Gk is None:
                    return None
                qkk[fi][gc] = Gk
        qvv = {}
        for i in qvv_batches:
            fi, j = fam_of[i]
            st = self.fams[fi]["start"]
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
        for cl, T in zip(self.clusters, self.T):
            np.add.at(Sd, (cl["cc"][:, :, None], cl["cc"][:, None, :]), T)
        Gf = np.linalg.inv(Sd)
        ncu = len(self.cam_cols)
        # Q_uu = -(M^-1)_uu: camera -G, point-camera Y G, point-point -(D^-1 + Y G Y^T)
        Z = np.zeros((3 * n_pt, n_cam))
        dpp = np.zeros((n_pt, 3, 3))
        for cl, Dinv, Y in zip(self.clusters, self.Dinv, self.Y):
            pts, nK, cc = cl["pts"], cl["nK"], cl["cc"]
            r = 3 * pts[:, None, None] + np.arange(3)[None, :, None]
            Yp = Y[:, nK:, :]
            np.add.at(Z, (np.broadcast_to(r, Yp.shape), np.broadcast_to(cc[:, None, :], Yp.shape)), Yp)
            dpp[pts] = Dinv[:, nK:, nK:]
        ZG = Z @ Gf
        pcols = (self.pstart[:, None] + np.arange(3)).ravel()
        full_q = np.zeros((nu, nu))
        cam = self.cam_cols
        full_q[np.ix_(cam, cam)] = -Gf[:ncu, :ncu]
        full_q[np.ix_(pcols, cam)] = ZG[:, :ncu]
        full_q[np.ix_(cam, pcols)] = ZG[:, :ncu].T
        Qpp = -(ZG @ Z.T)
        for p in range(n_pt):
            Qpp[3 * p:3 * p + 3, 3 * p:3 * p + 3] -= dpp[p]
        full_q[np.ix_(pcols, pcols)] = Qpp
        return full_q

    def factor(self, batches) -> None:
        with single_threaded_blas():
            self._factor(batches)

    def solve(self, rhs: np.ndarray) -> np.ndarray:
        with single_threaded_blas():
            return self._solve(rhs)

    def cofactors(self, batches, unknown_groups: dict, qvv_batches: set[int], want_full: bool):
        with single_threaded_blas():
            return self._cofactors(batches, unknown_groups, qvv_batches, want_full)
