"""Partially dependent models: a strip built by successive model connection, brought onto
the control by a similarity, its deformation removed by second-degree polynomials
(derive/strip_polynomial.py).

1. Per strip, the models are joined one by one, in flight order, into the first model's
   frame by a similarity through their common points (the 3 tie points and the common
   projection centre).
2. The strips of a block are joined to each other the same way, through the points of
   their side overlap.
3. One similarity brings the block onto the control points (X, Y, Z known).
4. Per strip, in a strip-aligned frame (x along the flight line from the first to the
   last projection centre, centred, scaled by half the strip length), the polynomial
   coefficients are fitted by least squares to the control in the strip and, in a block,
   to the points it shares with strips already corrected; terms are taken as the control
   determines them (see _select: in order of preference, each while it raises the rank).

There is no stochastic model: sigma estimates are not given; the reported sigma0 is the
RMS of the control residuals after the polynomial, in metres.
"""

from __future__ import annotations

from dataclasses import replace

import numpy as np

from ..models.formation import model_points
from ..models.relative_orientation import orient
from ..models.start import Similarity, StartError, fit_similarity
from .exterior import exterior_from_models
from .interface import Method, Problem
from .result import Adjusted


def _join(items: list[str], coords: dict[str, dict], label: str) -> tuple[dict[str, Similarity], dict]:
    """Join units one by one into the first's frame; returns their similarities and the
    mean position of every key."""
    sims = {items[0]: Similarity(np.eye(3), 1.0, np.zeros(3))}
    pos: dict = {k: [x] for k, x in coords[items[0]].items()}
    pending = list(items[1:])
    while pending:
        best = max(pending, key=lambda it: sum(k in pos for k in coords[it]))
        keys = [k for k in coords[best] if k in pos]
        if len(keys) < 3:
            raise StartError(f"{label} '{best}' shares fewer than 3 points with the rest")
        src = np.array([coords[best][k] for k in keys])
        dst = np.array([np.mean(pos[k], axis=0) for k in keys])
        sims[best] = fit_similarity(src, dst)
        for k, x in coords[best].items():
            pos.setdefault(k, []).append(sims[best](x[None])[0])
        pending.remove(best)
    return sims, {k: np.mean(v, axis=0) for k, v in pos.items()}


# Preference order of the terms: planimetry a0 b0 (shift), a1 a2 (scale, rotation), then
# a3 a4 (bending); heights c0 (shift), c1 c2 (tilts), c3 (curvature x^2), c4 (twist xy).
PLANIMETRIC_TERMS = ((0, 1), (2, 3), (4, 5))
HEIGHT_TERMS = ((6,), (7,), (8,), (9,), (10,))


def _stations(x: np.ndarray, gap: float = 0.2) -> int:
    """Number of distinct positions along the strip (reduced x, clusters farther apart than gap)."""
    xs = np.sort(x)
    return int(1 + np.sum(np.diff(xs) > gap)) if len(xs) else 0


def _select(J: np.ndarray, x: np.ndarray, groups, tol: float = 0.1) -> list[int]:
    """Terms, in order of preference, that the control determines. A quadratic term along
    the strip (a3, a4 of the planimetry, the curvature c3) needs control at three or more
    stations along it: on two stations x^2 is an affine function of x, so four control
    points at the corners of a strip give the twist xy instead. Every group must raise the
    rank of the column-normalised design and leave it well conditioned (smallest singular
    value at least tol of the largest)."""
    chosen: list[int] = []
    for g in groups:
        if set(g) & {4, 5, 9} and _stations(x) < 3:
            continue
        trial = chosen + list(g)
        A = J[:, trial]
        norms = np.linalg.norm(A, axis=0)
        if A.shape[0] < len(trial) or np.any(norms == 0):
            continue
        sv = np.linalg.svd(A / norms, compute_uv=False)
        if sv[-1] > tol * sv[0]:
            chosen = trial
    return chosen


class Details:
    """What covariances.json asks of the polynomial method: its photos' exterior orientation
    propagated from the measurements (photo_covariances), computed when first asked."""

    def __init__(self, block, models, kernels):
        self.block, self.models, self.kernels = block, models, kernels
        self.cov: dict[str, np.ndarray] | None = None

    def photo_covariances(self) -> dict[str, np.ndarray] | None:
        """Per photo the 6x6 a-priori covariance of (X_S, Y_S, Z_S, angles), internal frame: the image
        coordinates' covariances (and the weighted control's sigmas) through the whole method, the
        relative orientation re-solved, the model formation, the similarities and the polynomials,
        by forward differences of the method itself (one run per coordinate, h = 1e-3 of its sigma;
        it is closed form and has no stochastic model of its own). None beyond PROPAGATION_LIMIT."""
        if self.cov is None:
            self.cov = propagate(self.block, self.models, self.kernels)
        return self.cov or None


#: The propagation runs the method once per image and weighted control coordinate: up to this many.
PROPAGATION_LIMIT = 2000
STEP = 1e-3   # of a coordinate's sigma


def _exterior(block, models, kernels) -> dict[str, np.ndarray]:
    return {ph: np.concatenate([o.centre, o.angles]) for ph, o in _solve(block, models, kernels).photos.items()}


def propagate(block, models, kernels) -> dict[str, np.ndarray]:
    """Photo_covariances' propagation ({} beyond PROPAGATION_LIMIT)."""
    f, angles = block.camera.f_mm, block.options.angles
    weighted = [(p, k, g.sigma_xy if k < 2 else g.sigma_z) for p, g in block.control().items() for k in range(3)
                if g.xyz[k] is not None and (g.sigma_xy if k < 2 else g.sigma_z) > 0]
    if sum(m.obs.size for m in models) + len(weighted) > PROPAGATION_LIMIT:
        return {}
    base = _exterior(block, models, kernels)
    cov = {ph: np.zeros((6, 6)) for ph in base}

    def column(moved, h):
        d = {ph: (x - base[ph]) / h for ph, x in moved.items()}
        for x in d.values():
            x[3:] = np.angle(np.exp(1j * x[3:] * h)) / h   # an angle's change, not its wrap
        return d

    for j, m in enumerate(models):
        sig = np.sqrt(np.diagonal(m.cov, axis1=1, axis2=2))
        for i in range(len(m.points)):
            J = {ph: np.zeros((6, 4)) for ph in base}
            for c in range(4):
                obs = m.obs.copy()
                h = STEP * sig[i, c]
                obs[i, c] += h
                moved = replace(m, obs=obs, ro=orient(m.id, obs, m.cov, f, angles, kernels))
                for ph, x in column(_exterior(block, models[:j] + [moved] + models[j + 1:], kernels), h).items():
                    J[ph][:, c] = x
            for ph in base:
                cov[ph] += J[ph] @ m.cov[i] @ J[ph].T
    for p, k, sigma in weighted:
        g = block.ground[p]
        xyz = list(g.xyz)
        xyz[k] += STEP * sigma
        moved = replace(block, ground=block.ground | {p: replace(g, xyz=tuple(xyz))})
        for ph, x in column(_exterior(moved, models, kernels), STEP * sigma).items():
            cov[ph] += sigma ** 2 * np.outer(x, x)
    return cov


def solve(prob: Problem) -> Adjusted:
    adj = _solve(prob.block, prob.models, prob.kernels)
    adj.details = Details(prob.block, prob.models, prob.kernels)
    return adj


def _solve(block, models, kernels) -> Adjusted:
    f = block.camera.f_mm
    angles = block.options.angles
    coords = {}
    for m in models:
        T, _ = model_points(m, m.obs, f, kernels)
        c = {("pt", p): T[i] for i, p in enumerate(m.points)}
        c[("ph", m.left)] = np.zeros(3)
        c[("ph", m.right)] = m.ro.base
        coords[m.id] = c
    strips: dict[str, list] = {}
    for m in models:
        strips.setdefault(block.photos[m.left].strip, []).append(m.id)
    # 1. strips by successive connection; 2. strips joined into a block
    in_strip, strip_coords = {}, {}
    for s, mids in strips.items():
        sims, pos = _join(mids, coords, "model")
        in_strip.update(sims)
        strip_coords[s] = pos
    strip_ids = list(strips)
    strip_sims, block_pos = _join(strip_ids, strip_coords, "strip")
    # 3. the block onto the control
    control = block.control()
    full = [p for p, g in control.items() if None not in g.xyz and ("pt", p) in block_pos]
    src = np.array([block_pos[("pt", p)] for p in full])
    dst = np.array([control[p].xyz for p in full], dtype=float)
    to_ground = fit_similarity(src, dst)
    ground = {k: to_ground(x[None])[0] for k, x in block_pos.items()}
    # 4. polynomials, strip by strip (most control first)
    corrected: dict = {}
    residuals = []
    n_obs = n_coef = 0

    def strip_control(s):
        keys = [k for k in strip_coords[s]]
        ctl = {k: np.array(control[k[1]].xyz, dtype=object) for k in keys if k[0] == "pt" and k[1] in control}
        ties = {k: corrected[k] for k in keys if k in corrected and k not in ctl}
        return ctl, ties

    order = sorted(strip_ids, key=lambda s: -len(strip_control(s)[0]))
    for s in order:
        keys = list(strip_coords[s])
        g = np.array([ground[k] for k in keys])
        cents = [ground[("ph", m)] for m in sorted({k[1] for k in keys if k[0] == "ph"})]
        axis = cents[-1][:2] - cents[0][:2] if len(cents) > 1 else np.array([1.0, 0.0])
        axis = axis / np.linalg.norm(axis)
        R = np.array([[axis[0], axis[1], 0], [-axis[1], axis[0], 0], [0, 0, 1.0]])
        centre = g.mean(0)
        L = max(np.abs((g - centre) @ R.T)[:, 0].max(), 1.0)

        def reduce(x):
            return ((x - centre) @ R.T) / L

        def unreduce(p):
            return centre + (p * L) @ R

        ctl, ties = strip_control(s)
        rows_p, rows_t, w_p = [], [], []
        for k, target in list(ctl.items()) + list(ties.items()):
            tgt = np.array([np.nan if v is None else float(v) for v in target])
            filled = np.where(np.isfinite(tgt), tgt, ground[k])
            tgt_red = reduce(filled)
            rows_p.append(reduce(ground[k]))
            rows_t.append(tgt_red)
            w_p.append(np.isfinite(tgt))
        p = np.array(rows_p)
        t = np.array(rows_t)
        known = np.array(w_p)
        J = kernels.jacobian("strip_polynomial", "P", ("coef",), p=p, coef=np.zeros(11))  # P is affine in coef
        # planimetric equations where X and Y are known, height equations where Z is
        plan = known[:, 0] & known[:, 1]
        Jp = np.concatenate([J[plan, 0, :], J[plan, 1, :]])
        Jh = J[known[:, 2], 2, :]
        use = _select(Jp, np.concatenate([p[plan, 0], p[plan, 0]]), PLANIMETRIC_TERMS) \
            + _select(Jh, p[known[:, 2], 0], HEIGHT_TERMS)
        A = np.concatenate([Jp[:, use], Jh[:, use]])
        b = np.concatenate([(t - p)[plan, 0], (t - p)[plan, 1], (t - p)[known[:, 2], 2]])
        coef = np.zeros(11)
        if use:
            sol, *_ = np.linalg.lstsq(A, b, rcond=None)
            coef[use] = sol
            n_obs += A.shape[0]
            n_coef += len(use)
        (P,) = kernels.values("strip_polynomial", p=np.array([reduce(ground[k]) for k in keys]), coef=coef)
        for k, x in zip(keys, P):
            corrected.setdefault(k, unreduce(x))
        for k in ctl:
            tgt = np.array([np.nan if v is None else float(v) for v in ctl[k]])
            res = corrected[k] - tgt
            residuals.append(np.where(np.isfinite(res), res, 0.0))
    rms = float(np.sqrt(np.mean(np.square(residuals)))) if residuals else float("nan")
    points = {k[1]: x for k, x in corrected.items() if k[0] == "pt"}
    centres = {k[1]: x for k, x in corrected.items() if k[0] == "ph"}
    rot = {}
    for m in models:
        s = block.photos[m.left].strip
        total = in_strip[m.id].then(strip_sims[s]).then(to_ground)
        (a,) = kernels.values(f"angles_from_rotation_{angles}", M=total.R[None])
        rot[m.id] = a[0]
    photos = exterior_from_models(block, models, rot, centres, {p: np.full((3, 3), np.nan) for p in centres}, kernels)
    # closed form: no iterations to record
    return Adjusted(method="polynomial", points=points, point_cov={}, photos=photos, models={}, residuals=[],
                    sigma0=rms, redundancy=n_obs - n_coef, n_conditions=n_obs, n_unknowns=n_coef, history=[],
                    converged=True,
                    sigma0_note="RMS of the control residuals after the polynomial [m] (no stochastic model)")


METHOD = Method("polynomial", "partially dependent models (strip formation and second-degree polynomials)", solve,
                iterated=False)
