"""Starting values of the absolute orientation and the ground coordinates, from the models.

No approximate projection centres and no flight direction are assumed. The models are
first joined into one free frame, the first model's, one at a time through their common
points (tie points and the shared projection centre) by closed-form similarities; the
joined block is then brought onto the control points by one more similarity. Each
model's seven elements follow from the two similarities; every point's ground
coordinates are the mean over the models that contain it.

Similarity convention, that of eq 19: ground = P_H + M0 @ model / t.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import heapq

import numpy as np

from .models import StereoModel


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
    ms, mt = source.mean(0), target.mean(0)
    a, b = source - ms, target - mt
    U, S, Vt = np.linalg.svd(b.T @ a)
    d = np.sign(np.linalg.det(U @ Vt))
    D = np.diag([1.0, 1.0, d])
    R = U @ D @ Vt
    var = (a * a).sum()
    scale = float(np.trace(np.diag(S) @ D) / var)
    return Similarity(R, scale, mt - scale * R @ ms)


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


def _model_sigma(models, coords) -> float:
    """The sigma of a model point's height at photo scale [model units ~ mm]: the x-parallax's
    sigma sqrt(2) sigma_mm magnified by f / b (f from the model points' depth)."""
    sig, ratio = [], []
    for m in models:
        if len(m.cov):
            sig.append(float(np.median(np.sqrt(np.abs(np.diagonal(m.cov, axis1=1, axis2=2))))))
        depth = [-x[2] for k, x in coords[m.id].items() if k[0] == "pt"]
        b = float(np.linalg.norm(m.ro.base)) if m.ro is not None else 0.0
        if depth and b > 0:
            ratio.append(float(np.median(depth)) / b)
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
    keep = [j for j in range(len(keys)) if j != i]
    rest = src[keep]
    if np.linalg.matrix_rank(rest - rest.mean(0), tol=1e-9 * np.abs(rest).max()) < 2:
        return s, None, 0.0, 0.0
    s2 = fit_similarity(rest, dst[keep])
    r2 = np.linalg.norm(s2(src) - dst, axis=1)
    rms = float(np.sqrt(np.mean(r2[keep] ** 2)))
    if r2[i] > limit and r2[i] > JOIN_RATIO * rms:
        return s2, i, float(r2[i]), rms
    return s, None, 0.0, 0.0


def _join(models, coords, warnings=None):
    """Join all models into one frame: repeatedly merge the two groups of models that share
    the most points (at least 3, not on a line), so that a strip is joined through its tie
    points and projection centres first, and strips to each other through the points of
    their side overlap. Returns each model's similarity into the frame (the first model's),
    and the positions of every point in it (one per model that has it).

    The counts of shared points are kept up to date as groups merge (a heap of candidate
    pairs) instead of being recounted between all groups every round, and positions are
    kept in model coordinates (a merge updates the merged models' similarities only)."""
    identity = Similarity(np.eye(3), 1.0, np.zeros(3))
    n = len(models)
    ids = [m.id for m in models]
    sims = [{ids[i]: identity} for i in range(n)]          # per group: model -> similarity
    members: list[dict] = [{k: [ids[i]] for k in coords[ids[i]]} for i in range(n)]  # key -> models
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

    def position(g, k):
        return np.mean([sims[g][mid](coords[mid][k][None])[0] for mid in members[g][k]], axis=0)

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
            src = np.array([position(b, k) for k in keys])
            if np.linalg.matrix_rank(src - src.mean(0), tol=1e-9 * np.abs(src).max()) >= 2:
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
        dst = np.array([position(a, k) for k in keys])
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
        for mid, sim in sims[b].items():
            sims[a][mid] = sim.then(s)
        sims[b] = {}
        del shared[(a, b)]
        for k, ms in members[b].items():
            members[a].setdefault(k, []).extend(ms)
            gs = where[k]
            gs.discard(b)
            for h in gs:
                if h == a:
                    continue
                old = shared.get((min(h, b), max(h, b)))
                if old is not None:
                    old.discard(k)
                    if not old:
                        del shared[(min(h, b), max(h, b))]
                pair = (min(h, a), max(h, a))
                sh = shared.setdefault(pair, set())
                sh.add(k)
                heapq.heappush(heap, (-len(sh), *pair))
            gs.add(a)
        members[b] = {}
        alive -= 1
    out = sims[0]
    pos: dict[tuple, list] = {}
    for mid in ids:
        for k, x in coords[mid].items():
            pos.setdefault(k, []).append(out[mid](x[None])[0])
    return out, pos


def starting_values(models: list[StereoModel], T: dict[str, np.ndarray],
                    control: dict[str, np.ndarray]) -> Start:
    """T: model coordinates per model; control: full (X, Y, Z) control points, internal frame."""
    coords = {m.id: _model_coords(m, T[m.id]) for m in models}
    warnings: list[str] = []
    to_free, free = _join(models, coords, warnings)

    known = [p for p in control if ("pt", p) in free]
    if len(known) < 3:
        raise StartError(f"too little control for the datum: {len(known)} point(s) with X, Y and Z are measured "
                         "in the models; the starting values need at least 3 not on a line")
    src = np.array([np.mean(free[("pt", p)], axis=0) for p in known])
    dst = np.array([control[p] for p in known])
    if np.linalg.matrix_rank(dst - dst.mean(0), tol=1e-6 * np.abs(dst - dst.mean(0)).max()) < 2:
        raise StartError("too little control for the datum: the control points lie on a line")
    to_ground = fit_similarity(src, dst)

    start = Start({}, {}, {}, {}, {}, warnings)
    acc_pt: dict[str, list] = {}
    acc_ph: dict[str, list] = {}
    for m in models:
        s = to_free[m.id].then(to_ground)
        start.P_H[m.id] = s.shift.copy()
        start.M0[m.id] = s.R.copy()
        start.t[m.id] = 1.0 / s.scale
        for (kind, key), x in coords[m.id].items():
            (acc_pt if kind == "pt" else acc_ph).setdefault(key, []).append(s(x[None])[0])
    start.points = {k: np.mean(v, axis=0) for k, v in acc_pt.items()}
    start.centres = {k: np.mean(v, axis=0) for k, v in acc_ph.items()}
    return start
