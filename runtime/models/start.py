"""Starting values of the absolute orientation and the ground coordinates, from the models.

No approximate projection centres and no flight direction are assumed. The models are
first joined into one free frame, the first model's, one at a time through their common
points (tie points and the shared projection centre) by closed-form similarities: this
checks that the block hangs together and names gross errors in the chaining, and one
more similarity onto the full control points tells which way is up. The joined frame is
not used further: along long strips the chained similarities drift (kilometres at 80
models a strip: bench/start_error.py). Each model's seven elements come instead from an adjustment of
independent models against all the control (_adjust_models): a linear planimetric step
that needs no starting value, then the spatial similarities linearised about it. Every
point's ground coordinates are the mean over the models that contain it.

Similarity convention, that of eq 19: ground = P_H + M0 @ model / t.
"""

from __future__ import annotations

import heapq
from dataclasses import dataclass, field

import numpy as np

from ..solve.linalg import BlockTridiagonal, levels_of, single_threaded_blas
from .formation import StereoModel


class StartError(Exception):
    pass


@dataclass
class Similarity:
    """target = shift + scale * R @ source."""

    R: np.ndarray
    scale: float
    shift: np.ndarray

    def __call__(self, x: np.ndarray) -> np.ndarray:
        return self.shift + self.scale * (x @ self.R.T)

    def then(self, other: "Similarity") -> "Similarity":
        """other(self(x))."""
        return Similarity(other.R @ self.R, other.scale * self.scale, other(self.shift))


def fit_similarity(source: np.ndarray, target: np.ndarray) -> Similarity:
    """Least-squares similarity (Umeyama 1991) with a proper rotation (det R = +1)."""
    n = len(source)
    ms, mt = source.sum(0) / n, target.sum(0) / n  # .mean(0), without its checks
    a, b = source - ms, target - mt
    U, S, Vt = np.linalg.svd(b.T @ a)
    d = float(np.sign(np.linalg.det(U @ Vt)))
    R = (U * np.array([1.0, 1.0, d])) @ Vt  # U diag(1, 1, d) Vt
    var = (a * a).sum()
    scale = float((S[0] + S[1] + d * S[2]) / var)  # trace(diag(S) diag(1, 1, d))
    return Similarity(R, scale, mt - scale * R @ ms)


def _rank_below_2(x: np.ndarray, tol: float) -> bool:
    """np.linalg.matrix_rank(x, tol) < 2, x (n, 3), without matrix_rank's checks."""
    return int(np.count_nonzero(np.linalg.svd(x, compute_uv=False) > tol)) < 2


@dataclass
class Start:
    P_H: dict[str, np.ndarray]      # per model: ground position of its origin (left centre)
    M0: dict[str, np.ndarray]       # per model: rotation, ground = M0 @ model
    t: dict[str, float]             # per model: model units per metre
    points: dict[str, np.ndarray]   # ground coordinates of every model point
    centres: dict[str, np.ndarray]  # ground coordinates of every photo in a model
    warnings: list[str] = field(default_factory=list)  # common points left out of a join (gross errors?)


def _model_coords(m: StereoModel, T: np.ndarray) -> dict[str, np.ndarray]:
    """Model coordinates of the model's points and of its two projection centres."""
    coords = {("pt", p): T[i] for i, p in enumerate(m.points)}
    coords[("ph", m.left)] = np.zeros(3)
    coords[("ph", m.right)] = m.ro.base
    return coords


JOIN_RATIO = 10.0   # a common point's residual beyond this many times the RMS of the others ...
JOIN_SIGMAS = 20.0  # ... and beyond this many sigmas of a model point's height at photo scale: a gross error


def _key_name(k) -> str:
    return f"point '{k[1]}'" if k[0] == "pt" else f"the projection centre of photo '{k[1]}'"


def _medians(values: list[np.ndarray]) -> np.ndarray:
    """np.median of each of the (non-empty) arrays, in one sort."""
    if not values:
        return np.zeros(0)
    n = np.array([len(v) for v in values])
    flat = np.concatenate(values)
    v = flat[np.lexsort((flat, np.repeat(np.arange(len(values)), n)))]
    first = np.cumsum(n) - n
    return 0.5 * (v[first + (n - 1) // 2] + v[first + n // 2])


def _model_sigma(models, coords) -> float:
    """The sigma of a model point's height at photo scale [model units ~ mm]: the x-parallax's
    sigma sqrt(2) sigma_mm magnified by f / b (f from the model points' depth)."""
    sig = list(_medians([np.sqrt(np.abs(np.diagonal(m.cov, axis1=1, axis2=2))).ravel() for m in models if len(m.cov)]))
    depth, base = [], []
    for m in models:
        b = float(np.linalg.norm(m.ro.base)) if m.ro is not None else 0.0
        if b > 0 and any(k[0] == "pt" for k in coords[m.id]):
            depth.append(np.array([-x[2] for k, x in coords[m.id].items() if k[0] == "pt"]))
            base.append(b)
    ratio = list(_medians(depth) / np.array(base)) if depth else []
    if not sig or not ratio:
        return float("inf")
    return float(np.sqrt(2) * np.median(sig) * max(np.median(ratio), 1.0))


def _check_join(s, keys, src, dst, limit):
    """The common point whose residual after the similarity s is far above the others' (a
    gross error in one model): refit without it. Returns (similarity, index or None, residual,
    RMS of the others). Without such a point s is returned untouched."""
    if len(keys) < 4:
        return s, None, 0.0, 0.0
    r = np.linalg.norm(s(src) - dst, axis=1)
    i = int(np.argmax(r))
    if not np.isfinite(r[i]) or r[i] <= limit:
        return s, None, 0.0, 0.0
    keep = np.arange(len(keys)) != i
    rest = src[keep]
    if _rank_below_2(rest - rest.sum(0) / len(rest), 1e-9 * np.abs(rest).max()):
        return s, None, 0.0, 0.0
    s2 = fit_similarity(rest, dst[keep])
    r2 = np.linalg.norm(s2(src) - dst, axis=1)
    rms = float(np.sqrt(np.mean(r2[keep] ** 2)))
    if r2[i] > limit and r2[i] > JOIN_RATIO * rms:
        return s2, i, float(r2[i]), rms
    return s, None, 0.0, 0.0


def _join(models, coords, warnings=None, left_out=None):
    """Join all models into one frame: repeatedly merge the two groups of models that share
    the most points (at least 3, not on a line), so that a strip is joined through its tie
    points and projection centres first, and strips to each other through the points of
    their side overlap. Returns each model's similarity into the frame (the first model's).
    A common point left out of a join as a gross error is entered in left_out[model][key]
    for the models on the joined side, with the first of them as the side's name.

    The counts of shared points are kept up to date as groups merge (a heap of candidate
    pairs) instead of being recounted between all groups every round, and so is the sum of
    every point's positions in its group's frame (a merge transforms the merged group's sums:
    the similarity is affine)."""
    identity = Similarity(np.eye(3), 1.0, np.zeros(3))
    n = len(models)
    ids = [m.id for m in models]
    sims = [{ids[i]: identity} for i in range(n)]          # per group: model -> similarity
    members: list[dict] = [{k: [ids[i]] for k in coords[ids[i]]} for i in range(n)]  # key -> models
    sums: list[dict] = [dict(coords[ids[i]]) for i in range(n)]  # key -> sum of its positions in the group's frame
    where: dict[tuple, set[int]] = {}
    for gi in range(n):
        for k in members[gi]:
            where.setdefault(k, set()).add(gi)
    rank = {k: i for i, k in enumerate(where)}  # keys in order of first appearance
    shared: dict[tuple[int, int], set] = {}
    for k, gs in where.items():
        gs = sorted(gs)
        for x in range(len(gs)):
            for y in range(x + 1, len(gs)):
                shared.setdefault((gs[x], gs[y]), set()).add(k)
    limit = JOIN_SIGMAS * _model_sigma(models, coords)
    heap = [(-len(v), a, b) for (a, b), v in shared.items()]
    heapq.heapify(heap)
    alive = n

    def positions(g, keys):
        return np.array([sums[g][k] for k in keys]) / np.array([len(members[g][k]) for k in keys])[:, None]

    while alive > 1:
        best, rejected = None, []
        while heap:
            negc, a, b = heapq.heappop(heap)
            keys = shared.get((a, b))
            if keys is None or len(keys) != -negc:
                continue  # stale
            if -negc < 3:
                heapq.heappush(heap, (negc, a, b))
                break
            keys = sorted(keys, key=rank.__getitem__)
            src = positions(b, keys)
            if not _rank_below_2(src - src.sum(0) / len(src), 1e-9 * np.abs(src).max()):
                best = (a, b, keys, src)
                break
            rejected.append((negc, a, b))
        for e in rejected:
            heapq.heappush(heap, e)
        if best is None:
            parts = [sorted(g) for g in sims if g]
            raise StartError("the block falls apart into parts that share fewer than 3 points (tie points or "
                             "projection centres): " + " | ".join(", ".join(p) for p in parts))
        a, b, keys, src = best
        dst = positions(a, keys)
        s = fit_similarity(src, dst)
        s, bad, r_bad, rms = _check_join(s, keys, src, dst, limit)
        if bad is not None and warnings is not None:
            k = keys[bad]
            warnings.append(
                f"{_key_name(k)}: joining models {', '.join(members[b][k])} to models {', '.join(members[a][k])}, its "
                f"position differs by {r_bad:.3f} mm at photo scale after the similarity, against "
                f"{rms:.3f} mm RMS of the other {len(keys) - 1} common points (limit {limit:.3f} mm, "
                f"{JOIN_SIGMAS:g} sigmas of a model point's height): a gross error in its image coordinates in one "
                "of these models? left out of this join")
        if bad is not None and left_out is not None:
            side = members[b][keys[bad]]
            for mid in side:
                left_out.setdefault(mid, {})[keys[bad]] = side[0]
        for mid, sim in sims[b].items():
            sims[a][mid] = sim.then(s)
        sims[b] = {}
        del shared[(a, b)]
        kb = list(sums[b])
        count = np.array([len(members[b][k]) for k in kb], dtype=float)
        moved = count[:, None] * s.shift + s.scale * (np.array([sums[b][k] for k in kb]) @ s.R.T)
        sa = sums[a]
        for k, x in zip(kb, moved):
            sa[k] = sa[k] + x if k in sa else x
        sums[b] = {}
        # a pair's count only grows in a merge: one heap entry per pair touched, at its new count
        # (the entries for the counts on the way would be stale by the end of the merge)
        touched = set()
        ma = members[a]
        for k, ms in members[b].items():
            if k in ma:
                ma[k].extend(ms)
            else:
                ma[k] = ms
            gs = where[k]
            gs.discard(b)
            for h in gs:
                if h == a:
                    continue
                hb = (h, b) if h < b else (b, h)
                old = shared.get(hb)
                if old is not None:
                    old.discard(k)
                    if not old:
                        del shared[hb]
                pair = (h, a) if h < a else (a, h)
                sh = shared.get(pair)
                if sh is None:
                    shared[pair] = {k}
                else:
                    sh.add(k)
                touched.add(pair)
            gs.add(a)
        for pair in touched:
            heapq.heappush(heap, (-len(shared[pair]), *pair))
        members[b] = {}
        alive -= 1
    return sims[0]


def _rotation(w: np.ndarray) -> np.ndarray:
    """Rotation matrices (n, 3, 3) of rotation vectors w (n, 3) (Rodrigues)."""
    th = np.linalg.norm(w, axis=1)
    k = w / np.where(th > 0, th, 1.0)[:, None]
    K = np.zeros((len(w), 3, 3))
    K[:, 0, 1], K[:, 0, 2], K[:, 1, 2] = -k[:, 2], k[:, 1], -k[:, 0]
    K[:, 1, 0], K[:, 2, 0], K[:, 2, 1] = k[:, 2], -k[:, 1], k[:, 0]
    return np.eye(3) + np.sin(th)[:, None, None] * K + (1 - np.cos(th))[:, None, None] * (K @ K)


def _kappa(a: np.ndarray, b: np.ndarray) -> np.ndarray:
    """Rotations (n, 3, 3) about the vertical by atan2(b, a)."""
    r = np.hypot(a, b)
    R = np.zeros((len(a), 3, 3))
    R[:, 0, 0] = R[:, 1, 1] = a / r
    R[:, 1, 0], R[:, 0, 1] = b / r, -b / r
    R[:, 2, 2] = 1.0
    return R


class _Reduced:
    """Least squares of independent models with the points eliminated.

    Scalar observation rows r = a . p_m + c - X_u, one per model and coordinate of each of
    its points (tie points and projection centres): p_m the model's n_par parameters, X_u
    a point's unknown ground coordinate, or a given one (control, held fixed). With equal
    weights each X_u is the mean of its rows' a . p_m + c, so eliminating them leaves the
    models' parameters alone: S p = g with S = sum a a^T - sum_u (sum_{i in u} a_i)
    (sum_{j in u} a_j)^T / n_u, sparse and positive definite, a block for every pair of
    models that share a point (a few thousand unknowns for a thousand models, where
    the points would add tens of thousands). The rows' structure is the same at every
    iteration, so the pattern, its levels and where each entry lands are made once."""

    def __init__(self, model: np.ndarray, unknown: np.ndarray, n_models: int, n_par: int):
        self.model, self.unknown, self.n_models, self.n_par = model, unknown, n_models, n_par
        free = np.flatnonzero(unknown >= 0)
        u = unknown[free]
        self.n_u = int(u.max()) + 1 if len(u) else 1  # one unused slot keeps the indexing simple
        self.count = np.bincount(u, minlength=self.n_u)
        order = free[np.argsort(u, kind="stable")]
        start = np.concatenate([[0], np.cumsum(self.count)])
        rep = self.count[unknown[order]]
        # every pair i < j of free rows of one unknown (weight -1/n_u), oriented so that i's
        # model comes first: an upper block, its mirror the lower one. An unknown has one row
        # per model, so no pair falls on the diagonal.
        i = np.repeat(order, rep)
        j = order[start[unknown[i]] + np.arange(len(i)) - np.repeat(np.cumsum(rep) - rep, rep)]
        i, j = i[i < j], j[i < j]
        swap = model[i] > model[j]
        self.i, self.j = np.where(swap, j, i), np.where(swap, i, j)
        self.w = -1.0 / self.count[unknown[self.i]]
        # each row with itself: weight 1 - 1/n_u (free) or 1 (fixed)
        self.w_diag = np.where(unknown >= 0, 1.0 - 1.0 / np.maximum(self.count, 1)[np.maximum(unknown, 0)], 1.0)
        M = n_models
        upper, self.upper = np.unique(model[self.i] * M + model[self.j], return_inverse=True)  # row * M + col
        diag, self.diag = np.unique(model, return_inverse=True)
        um, un = upper // M, upper % M
        self.n_upper, self.n_diag = len(upper), len(diag)
        # the entries of every block (r, c), in _sum's order: the upper blocks, their mirrors,
        # the diagonal blocks; eliminated level by level (linalg.BlockTridiagonal, the
        # levels of the models' graph: a few strips of models wide, so that the cost grows
        # with the block, where CasADi's sparse LDL with its AMD ordering grew 8x from 400
        # to 1600 models)
        r_, c_ = np.divmod(np.arange(n_par * n_par), n_par)
        rows_u, cols_u = um[:, None] * n_par + r_, un[:, None] * n_par + c_
        rows_d, cols_d = diag[:, None] * n_par + r_, diag[:, None] * n_par + c_
        rows = np.concatenate([rows_u.ravel(), cols_u.ravel(), rows_d.ravel()])
        cols = np.concatenate([cols_u.ravel(), rows_u.ravel(), cols_d.ravel()])
        lev = levels_of(np.concatenate([um, un]), np.concatenate([un, um]), np.arange(M), M)
        sn = np.repeat(np.arange(M), n_par)
        self.bt = BlockTridiagonal(np.repeat(lev, n_par), sn, rows, cols, definite=1)

    def _sum(self, w, x, y, block, n_blocks):
        """sum of w x y^T per block."""
        nn = self.n_par * self.n_par
        prod = (w[:, None] * x)[:, :, None] * y[:, None, :]
        return np.bincount((block[:, None] * nn + np.arange(nn)).ravel(), weights=prod.ravel(),
                           minlength=n_blocks * nn)

    def solve(self, a: np.ndarray, c: np.ndarray, value: np.ndarray):
        """a (rows, n_par), c (rows,), value (rows,): the given coordinate of a fixed row.
        Returns the parameters (n_models, n_par)."""
        n_par, unknown = self.n_par, self.unknown
        U = self._sum(self.w, a[self.i], a[self.j], self.upper, self.n_upper)
        vals = np.concatenate([U, U, self._sum(self.w_diag, a, a, self.diag, self.n_diag)])
        free = unknown >= 0
        uf = np.where(free, unknown, 0)
        mean_c = np.bincount(unknown[free], weights=c[free], minlength=self.n_u) / np.maximum(self.count, 1)
        resid = np.where(free, c - mean_c[uf], c - value)
        g = np.stack([np.bincount(self.model, weights=-a[:, k] * resid, minlength=self.n_models)
                      for k in range(n_par)], 1)
        try:
            with single_threaded_blas():
                self.bt.factor(vals)
                p = self.bt.solve(g.ravel()).reshape(self.n_models, n_par)
        except np.linalg.LinAlgError as e:
            raise StartError(f"the adjustment of the models for the starting values is singular ({e})") from None
        if not np.all(np.isfinite(p)):
            raise StartError("the adjustment of the models for the starting values is singular")
        return p


ITERATIONS = 5          # of the spatial adjustment, at most, ...
REMAINDER = 1e-3        # ... until the last correction's second-order terms move no point of a model by more than
                        # this fraction of the model's extent (about 1 m at H = 1700 m: well inside the methods' reach)


def _adjust_models(models, rm, keys, xs, control, left_out, up: float):
    """Each model's similarity (R, s, shift: ground = shift + s R x, arrays over the models)
    from an adjustment of independent models against all the control. rm, keys, xs: per
    point of a model (its projection centres included) the model's index, the point's key
    and its model coordinates.

    1. planimetry: X = a x - b y + c, Y = b x + a y + d per model on the model coordinates
       as the photos level them (the model frame is the left photo's camera frame, near
       vertical), the points' X, Y unknown, planimetric control fixed. Linear for any
       kappa and scale, so it needs no starting value and nothing accumulates along a strip.
    2. space: the seven elements of every model linearised about the current ones (a small
       rotation, scale and shift), the points' X, Y, Z unknown, every given control
       coordinate fixed (height-only and planimetric-only control too), iterated
       (Gauss-Newton). Only the photos' tilts are left to linearise: for near-vertical
       photos one iteration. Height and planimetry in one system because along a strip
       the tilt is carried by the shared projection centre's planimetric position: the
       models of a strip share 3 tie points on a line across the strip and that centre above
       them, so a height-only step (the classical alternation with planimetry) sees no tilt
       there; alternated, the corrections shrink only slowly from round to round, where the
       joint system needs one iteration.

    up = -1 turns every model upside down first: the control is mirrored against the
    models (wrong ground axes), and the adjustment then finds the mirrored solution, which
    the pipeline names after adjusting (projection centres below the terrain)."""
    key_index: dict = {}
    ids = [m.id for m in models]
    # a common point the join left out (a gross error?) is two points here: one per side of that join
    rk = np.array([key_index.setdefault((k, left_out[ids[mi]][k]) if k in left_out.get(ids[mi], ()) else k,
                                        len(key_index)) for mi, k in zip(rm.tolist(), keys)])
    n_keys, n_models = len(key_index), len(models)
    given = np.full((n_keys, 3), np.nan)
    for kk, i in key_index.items():
        k = kk[0] if isinstance(kk[0], tuple) else kk
        if k[0] == "pt" and k[1] in control:
            given[i] = control[k[1]]
    ref = np.nanmean(given, axis=0)  # numbers of the size of the block, not of the coordinate system
    given -= ref
    # a point of one model only and no control tells nothing: left out
    keep = (np.bincount(rk, minlength=n_keys) > 1)[rk] | np.isfinite(given[rk]).any(1)
    n_rows = np.bincount(rm, minlength=n_models)
    centroid = np.stack([np.bincount(rm, weights=xs[:, k], minlength=n_models) for k in range(3)], 1) / n_rows[:, None]
    rm, rk, dx = rm[keep], rk[keep], (xs - centroid[rm])[keep]
    counts = np.bincount(rm, minlength=n_models)

    def rows(axes):
        """Per row and axis the unknown's index (-1: a given coordinate) and the given value."""
        g = given[rk][:, axes]
        fixed = np.isfinite(g)
        code = np.where(fixed, -1, rk[:, None] * 3 + np.asarray(axes))
        _, inv = np.unique(code, return_inverse=True)
        inv = inv.reshape(code.shape) - int(fixed.any())
        return np.where(fixed, -1, inv).ravel(), np.where(fixed, g, 0.0).ravel()

    def extent(d):
        return np.sqrt(np.bincount(rm, weights=(d ** 2).sum(1), minlength=n_models) / counts)

    # 1. planimetry
    level = np.diag([1.0, up, up])
    d = dx @ level.T
    h = extent(d[:, :2])
    u, v = d[:, 0] / h[rm], d[:, 1] / h[rm]
    one, zero = np.ones_like(u), np.zeros_like(u)
    a = np.stack([np.stack([u, -v, one, zero], 1), np.stack([v, u, zero, one], 1)], 1).reshape(-1, 4)
    unknown, value = rows([0, 1])
    p = _Reduced(np.repeat(rm, 2), unknown, n_models, 4).solve(a, np.zeros(len(a)), value)
    R = _kappa(p[:, 0], p[:, 1]) @ level
    scale = np.hypot(p[:, 0], p[:, 1]) / h
    t = np.column_stack([p[:, 2], p[:, 3], np.zeros(n_models)])

    # 2. space
    unknown, value = rows([0, 1, 2])
    red = _Reduced(np.repeat(rm, 3), unknown, n_models, 7)
    for _ in range(ITERATIONS):
        d = scale[rm, None] * np.einsum("nij,nj->ni", R[rm], dx)
        h = extent(d)
        e = d / h[rm, None]
        a = np.zeros((len(rm), 3, 7))
        # rows X, Y, Z of  w x e + ds e + dt,  w and ds scaled by the model's extent h
        a[:, 0, 1], a[:, 0, 2] = e[:, 2], -e[:, 1]
        a[:, 1, 0], a[:, 1, 2] = -e[:, 2], e[:, 0]
        a[:, 2, 0], a[:, 2, 1] = e[:, 1], -e[:, 0]
        a[:, :, 3] = e
        a[:, :, 4:] = np.eye(3)
        p = red.solve(a.reshape(-1, 7), (t[rm] + d).ravel(), value)
        w, ds = p[:, :3] / h[:, None], p[:, 3] / h
        R = _rotation(w) @ R
        scale = scale * (1 + ds)
        t = t + p[:, 4:]
        # what the linearisation left out: second order in the rotation and the scale
        w2 = np.linalg.norm(w, axis=1)
        if np.max(0.5 * w2 ** 2 + w2 * np.abs(ds) + 0.5 * ds ** 2) < REMAINDER:
            break
    return R, scale, t + ref - scale[:, None] * np.einsum("nij,nj->ni", R, centroid)


def starting_values(models: list[StereoModel], T: dict[str, np.ndarray],
                    control: dict[str, np.ndarray]) -> Start:
    """T: model coordinates per model; control: control points, internal frame, (X, Y, Z)
    with NaN for a coordinate not given (height-only or planimetric-only control)."""
    coords = {m.id: _model_coords(m, T[m.id]) for m in models}
    warnings: list[str] = []
    left_out: dict[str, dict] = {}
    to_free = _join(models, coords, warnings, left_out)

    seen: dict[str, list] = {}
    for m in models:
        for p in m.points:
            if p in control and np.all(np.isfinite(control[p])):
                seen.setdefault(p, []).append(to_free[m.id](coords[m.id][("pt", p)][None])[0])
    known = [p for p in control if p in seen]
    if len(known) < 3:
        raise StartError(f"too little control for the datum: {len(known)} point(s) with X, Y and Z are measured "
                         "in the models; the starting values need at least 3 not on a line")
    src = np.array([np.mean(seen[p], axis=0) for p in known])
    dst = np.array([control[p] for p in known])
    if np.linalg.matrix_rank(dst - dst.mean(0), tol=1e-6 * np.abs(dst - dst.mean(0)).max()) < 2:
        raise StartError("too little control for the datum: the control points lie on a line")
    to_ground = fit_similarity(src, dst)
    # The joined block only tells which way is up (mirrored ground axes turn it over): its
    # similarities drift along long strips (kilometres at 80 models a strip, H = 1700 m: bench/start_error.py) and
    # the models are placed by the adjustment instead.
    up = 1.0 if np.median([(to_ground.R @ to_free[m.id].R)[2, 2] for m in models]) > 0 else -1.0
    keys = [k for m in models for k in coords[m.id]]
    rm = np.repeat(np.arange(len(models)), [len(coords[m.id]) for m in models])
    xs = np.array([x for m in models for x in coords[m.id].values()])
    R, scale, shift = _adjust_models(models, rm, keys, xs, control, left_out, up)

    start = Start({}, {}, {}, {}, {}, warnings)
    for i, m in enumerate(models):
        start.P_H[m.id] = shift[i]
        start.M0[m.id] = R[i]
        start.t[m.id] = 1.0 / float(scale[i])
    # every point's position: the mean over the models that have it
    ground = shift[rm] + scale[rm, None] * np.einsum("nij,nj->ni", R[rm], xs)
    index: dict = {}
    ki = np.array([index.setdefault(k, len(index)) for k in keys])
    n = np.bincount(ki, minlength=len(index))
    mean = np.stack([np.bincount(ki, weights=ground[:, c], minlength=len(index)) for c in range(3)], 1) / n[:, None]
    for (kind, key), i in index.items():
        (start.points if kind == "pt" else start.centres)[key] = mean[i]
    return start
