"""Weak geometry: near-parallel rays in a model, and badly determined unknowns after the solve.

Rays: a model point is the intersection of its two rays, the left one (x, y, -f) and the
right one M_R (x', y', -f) from the ends of the base. Where they meet at a small angle
the point's distance along them is hardly determined (the x-parallax of a point at a
great distance, or a point near the epipole); below MIN_RAY_ANGLE_DEG a warning names the
model and the point. Where the model point kernel returns a non-finite point, or the
rays are parallel to within NO_INTERSECTION_DEG (|r1 x r2| = 0: parallel rays, or a point
on the base line; the kernel then gives NaN or a point ~1e19 mm away), no method can use
the point: the run is refused, naming it.

Conditioning: after the solve, each point's 3x3 covariance (every method) and, where the
method forms it (small problems), the correlation matrix of all free unknowns. The
correlation matrix is the inverse of the equilibrated reduced normal matrix, so its
condition number is that of the normal system with every unknown scaled to unit
variance; a large one means some combination of unknowns is nearly undetermined, and the
eigenvector of its smallest eigenvalue names the unknowns in it (e.g. the block rolling
about a line of almost collinear control).
"""

from __future__ import annotations

import numpy as np

from ..errors import AdjustmentError

MIN_RAY_ANGLE_DEG = 1.0       # rays meeting at less than this: a weakly intersected model point
MAX_POINT_SIGMA_RATIO = 100.0  # a point's largest principal sigma over its smallest, beyond which it is weak
MAX_CORRELATION_CONDITION = 1e6  # condition number of the correlation matrix of the free unknowns
EXACT_DEPENDENCE = 1e-10      # eigenvalues below this times the largest: unknowns tied exactly by the method
NAMED_UNKNOWNS = 4            # unknowns named for a weak combination
MAX_RAY_WARNINGS = 20         # per model; the rest are counted
WEAK_RAYS = "its two rays meet at"
NO_INTERSECTION_DEG = 1e-6    # rays closer than this to parallel: the point lies beyond ~1e8 bases, undefined


class GeometryError(AdjustmentError):
    """A model point that does not exist: the run is refused (exit status 1)."""


def _angles(obs: np.ndarray, M_right: np.ndarray, f: float) -> np.ndarray:
    """Intersection angle [deg] of the rays of image rows obs (n, 4), each row's right ray
    turned by its M_right (n, 3, 3), between the lines (0 to 90)."""
    n = len(obs)
    r1 = np.column_stack([obs[:, 0], obs[:, 1], np.full(n, -f)])
    r2 = np.einsum("nij,nj->ni", M_right, np.column_stack([obs[:, 2], obs[:, 3], np.full(n, -f)]))
    c = np.einsum("ij,ij->i", r1, r2)
    s = np.linalg.norm(np.cross(r1, r2), axis=1)
    return np.degrees(np.arctan2(s, np.abs(c)))  # between the lines: a ray pair along the base may point either way


def ray_warnings(models, T: dict[str, np.ndarray], f: float, min_angle: float = MIN_RAY_ANGLE_DEG) -> list[str]:
    """Warnings for rays meeting at less than min_angle; GeometryError for a model point that
    does not exist (non-finite: parallel rays, or rays along the base). The angles of every
    model at once; only a model with such a point takes a Python round (a round per model
    would cost more than the angles themselves on a large block)."""
    out, bad = [], []
    if not models:
        return out
    counts = np.array([len(m.obs) for m in models], dtype=np.int64)
    first = np.concatenate([[0], np.cumsum(counts)])
    seg = np.repeat(np.arange(len(models)), counts)
    obs = np.concatenate([np.asarray(m.obs, dtype=float).reshape(-1, 4) for m in models])
    a_all = _angles(obs, np.array([m.ro.M_right for m in models], dtype=float).reshape(-1, 3, 3)[seg], f)
    T_all = np.concatenate([np.asarray(T[m.id], dtype=float).reshape(-1, 3) for m in models])
    # no intersection: a non-finite point, or rays parallel to rounding
    finite_all = np.all(np.isfinite(T_all), axis=1) & (a_all > NO_INTERSECTION_DEG)
    for j in np.unique(seg[~finite_all | (a_all < min_angle)]).tolist():  # in model order
        m, rows = models[j], slice(first[j], first[j + 1])
        a, finite = a_all[rows], finite_all[rows]
        for i in np.flatnonzero(~finite):
            bad.append(f"model '{m.id}': point '{m.points[i]}' has no intersection: its two rays are parallel or along "
                       f"the base (angle {a[i]:.3g} degrees; image_points.csv lines {m.rows[i][0]} and "
                       f"{m.rows[i][1]}): remove the point from this model or correct its image coordinates")
        weak = [i for i in np.argsort(a) if finite[i] and a[i] < min_angle]
        for i in weak[:MAX_RAY_WARNINGS]:
            out.append(f"model '{m.id}': point '{m.points[i]}': {WEAK_RAYS} {a[i]:.2f} degrees (below "
                       f"{min_angle:g}): a weak intersection, its distance along the rays is hardly determined "
                       f"(image_points.csv lines {m.rows[i][0]} and {m.rows[i][1]})")
        if len(weak) > MAX_RAY_WARNINGS:
            out.append(f"model '{m.id}': {len(weak) - MAX_RAY_WARNINGS} more points with rays meeting at less than "
                       f"{min_angle:g} degrees")
    if bad:
        raise GeometryError("; ".join(bad))
    return out


def point_conditioning(adj, max_ratio: float = MAX_POINT_SIGMA_RATIO) -> list[dict]:
    """Points whose covariance is nearly singular: largest over smallest principal sigma."""
    out = []
    if not adj.point_cov:
        return out
    names = list(adj.point_cov)
    covs = np.array([np.asarray(adj.point_cov[p], dtype=float) for p in names]).reshape(-1, 3, 3)
    # fixed (control with sigma 0) or not estimated: left out
    ok = np.all(np.isfinite(covs), axis=(1, 2)) & np.all(np.diagonal(covs, axis1=1, axis2=2) > 0, axis=1)
    idx = np.flatnonzero(ok)
    if len(idx) == 0:
        return out
    lam_all, vec_all = np.linalg.eigh(0.5 * (covs[idx] + np.swapaxes(covs[idx], 1, 2)))  # all points at once
    lo, hi = lam_all[:, 0], lam_all[:, -1]
    with np.errstate(divide="ignore", invalid="ignore"):
        weak = (lo <= 0) | (np.sqrt(hi / lo) > max_ratio)  # only these take a Python round
    for j in np.flatnonzero(weak).tolist():
        i, lam, vec = int(idx[j]), lam_all[j], vec_all[j]
        ratio = float(np.sqrt(lam[-1] / lam[0])) if lam[0] > 0 else None  # None: singular
        if ratio is None or ratio > max_ratio:
            out.append({"point": names[i], "sigma_ratio": ratio, "sigma_max_m": float(np.sqrt(max(lam[-1], 0))),
                        "sigma_min_m": float(np.sqrt(max(lam[0], 0))), "direction": vec[:, -1].tolist()})
    return sorted(out, key=lambda d: -(d["sigma_ratio"] or np.inf))


def system_conditioning(adj, max_condition: float = MAX_CORRELATION_CONDITION) -> dict | None:
    """The condition number of the correlation matrix of the free unknowns (None without one),
    and the unknowns of its weakest combination."""
    if adj.correlation is None or not adj.labels:
        return None
    C = np.asarray(adj.correlation, dtype=float)
    ok = np.abs(np.diag(C)) > 0.5  # a fixed unknown's row is 0
    if ok.sum() < 2 or not np.all(np.isfinite(C[np.ix_(ok, ok)])):
        return None
    labels = [lab for lab, k in zip(adj.labels, ok) if k]
    lam, vec = np.linalg.eigh(C[np.ix_(ok, ok)])
    # the developed and rigorous methods hold each model's relative orientation fixed, so a
    # right projection centre is an exact function of the model's other elements: those
    # null directions are the method's, not the block's geometry
    exact = int(np.sum(lam < EXACT_DEPENDENCE * lam[-1]))
    if exact >= len(lam):
        return None
    cond = float(lam[-1] / lam[exact])
    v = vec[:, exact]
    top = np.argsort(-np.abs(v))[:NAMED_UNKNOWNS]
    return {"condition": cond, "limit": max_condition, "weak": cond > max_condition, "exact_dependencies": exact,
            "unknowns": [{"unknown": labels[i], "weight": float(v[i])} for i in top]}


def conditioning_warnings(adj) -> tuple[list[str], dict]:
    """Warnings for badly conditioned unknowns after the solve, and the report's section."""
    out = []
    pts = point_conditioning(adj)
    for d in pts[:MAX_RAY_WARNINGS]:
        dx, dy, dz = d["direction"]
        out.append(f"point '{d['point']}': badly determined, its sigmas along the principal axes range from "
                   f"{d['sigma_min_m']:.3g} m to {d['sigma_max_m']:.3g} m (ratio "
                   f"{'singular' if d['sigma_ratio'] is None else format(d['sigma_ratio'], '.0f')}, above "
                   f"{MAX_POINT_SIGMA_RATIO:g}; weakest direction ({dx:+.2f}, {dy:+.2f}, {dz:+.2f}) in the internal "
                   "frame)")
    if len(pts) > MAX_RAY_WARNINGS:
        out.append(f"{len(pts) - MAX_RAY_WARNINGS} more badly determined points")
    sysc = system_conditioning(adj)
    if sysc is not None and sysc["weak"]:
        names = ", ".join(f"{u['unknown']} ({u['weight']:+.2f})" for u in sysc["unknowns"])
        out.append(f"the normal system is badly conditioned: the correlation matrix of the unknowns has condition "
                   f"number {sysc['condition']:.2g} (above {MAX_CORRELATION_CONDITION:.0e}); its weakest "
                   f"combination is mostly {names}")
    return out, {"points": pts, "system": sysc}
