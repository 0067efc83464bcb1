"""The developed method: the Gauss-Helmert adjustment of independent models by correlates
(eqs 1-12, 19-20), with the model coordinates kept as functions of the image
coordinates (eqs 13-16).

Measurements lambda: each model's image coordinates (its own copy of each row, eq 18),
covariance S (absolute, mm^2), plus the coordinates of weighted or fixed control
(m^2; a fixed point has variance 0). The weight matrix of the corrections V is S^-1
(in the paper's notation P holds weights sigma0^2 / sigma^2 and R the correlations,
S = sigma0^2 P^-1/2 R P^-1/2, so R-bar = P^1/2 R^-1 P^1/2 / sigma0^2).

Unknowns U: every photo's projection centre P_S (the origin P_H of a model is the
centre of its left photo, so the right centre of model j and the origin of model j+1
share their columns), each model's three angles and scale t, every point's ground
coordinates. Conditions (eq 19), per model point and per right projection centre:

    Phi = T(lambda) - t M0^T (P_G - P_H) = 0,

with A = dPhi/dT = I, so Q = alpha S alpha^T per model point (eq 10 as corrected in
READING.md) and 0 for a projection centre; and per control coordinate
P_G - lambda_G = 0. The bordered system is solved in runtime/linalg.py.

Iterations re-evaluate T and alpha at the adjusted measurements lambda + V; they stop
when the RMS corrections M_x, M_y, M_z of the space coordinates (alpha V, in metres on
the ground) agree between two successive iterations and the unknowns no longer move
(the paper's criterion, tolerance options.tolerance_m).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from .block import Block
from .kernels import Kernels
from .linalg import KKT
from .models import StereoModel, model_points
from .start import Start


class AdjustmentError(Exception):
    pass


@dataclass
class Layout:
    """Column of every unknown and row of every condition."""

    photo_col: dict[str, int]
    model_col: dict[str, int]     # angles (3) then t (1)
    point_col: dict[str, int]
    n_unknown: int
    model_rows: dict[str, int]    # first row of a model's conditions: its points, then its right centre
    control_rows: list[tuple[int, str, int, float, float]]  # row, point, axis, observed value, variance
    n_cond: int


def layout(models: list[StereoModel], control: dict, block: Block) -> Layout:
    col = 0
    photo_col, model_col, point_col = {}, {}, {}
    for m in models:
        for p in (m.left, m.right):
            if p not in photo_col:
                photo_col[p] = col
                col += 3
    for m in models:
        model_col[m.id] = col
        col += 4
    for m in models:
        for p in m.points:
            if p not in point_col:
                point_col[p] = col
                col += 3
    row = 0
    model_rows = {}
    for m in models:
        model_rows[m.id] = row
        row += 3 * (len(m.points) + 1)
    control_rows = []
    for pid, g in sorted(control.items()):
        if pid not in point_col:
            continue
        for axis, value in enumerate(g.xyz):
            if value is None:
                continue
            sigma = g.sigma_z if axis == 2 else g.sigma_xy
            control_rows.append((row, pid, axis, value, sigma**2))
            row += 1
    return Layout(photo_col, model_col, point_col, col, model_rows, control_rows, row)


@dataclass
class Iteration:
    M: tuple[float, float, float]   # M_x, M_y, M_z [m]
    max_du: float
    sigma0: float


@dataclass
class Solution:
    layout: Layout
    u: np.ndarray
    lam: dict[str, np.ndarray]        # adjusted measurements per model (n, 4)
    v: dict[str, np.ndarray]          # corrections per model (n, 4)
    v_control: np.ndarray             # corrections of the control coordinates, per control row
    K: np.ndarray
    kkt: KKT
    iterations: list[Iteration]
    converged: bool
    sigma0: float
    redundancy: int
    omega: float
    history: list = field(default_factory=list)


def _unknowns(start: Start, lay: Layout, models, angles: str, kernels: Kernels) -> np.ndarray:
    u = np.zeros(lay.n_unknown)
    for p, c in lay.photo_col.items():
        u[c:c + 3] = start.centres[p]
    for m in models:
        c = lay.model_col[m.id]
        (a,) = kernels.values(f"angles_from_rotation_{angles}", M=start.M0[m.id][None])
        u[c:c + 3] = a[0]
        u[c + 3] = start.t[m.id]
    for p, c in lay.point_col.items():
        u[c:c + 3] = start.points[p]
    return u


def adjust(block: Block, models: list[StereoModel], start: Start, kernels: Kernels, log=None) -> Solution:
    angles = block.options.angles
    f = block.camera.f_mm
    control = block.control()
    lay = layout(models, control, block)
    u = _unknowns(start, lay, models, angles, kernels)
    lam = {m.id: m.obs.copy() for m in models}

    # Fixed positions of Q and B entries (the sparsity of the KKT matrix).
    rows, cols = [], []
    for m in models:
        r0 = lay.model_rows[m.id]
        P_H = lay.photo_col[m.left]
        mc = lay.model_col[m.id]
        for i, p in enumerate(m.points + [None]):
            r = r0 + 3 * i
            if p is not None:
                for a in range(3):
                    for b in range(3):
                        rows.append(r + a)
                        cols.append(r + b)
            pg = lay.point_col[p] if p is not None else lay.photo_col[m.right]
            ucols = [P_H, P_H + 1, P_H + 2, mc, mc + 1, mc + 2, mc + 3, pg, pg + 1, pg + 2]
            for a in range(3):
                rows += [r + a] * 10
                cols += [lay.n_cond + c for c in ucols]
    for r, pid, axis, _, var in lay.control_rows:
        rows += [r, r]
        cols += [r, lay.n_cond + lay.point_col[pid] + axis]
    kkt = KKT(lay.n_cond, lay.n_unknown, rows, cols)
    redundancy = lay.n_cond - lay.n_unknown
    if redundancy < 0:
        raise AdjustmentError(f"the adjustment has {lay.n_cond} conditions for {lay.n_unknown} unknowns: "
                              "too little control for the datum")

    history: list[Iteration] = []
    prev_M = None
    converged = False
    for it in range(1, block.options.max_iterations + 1):
        values = []
        W = np.zeros(lay.n_cond)
        alphas = {}
        for m in models:
            T, alpha = model_points(m, lam[m.id], f, kernels)
            alphas[m.id] = alpha
            mc = lay.model_col[m.id]
            P_H = u[lay.photo_col[m.left]:lay.photo_col[m.left] + 3]
            P_G = np.array([u[lay.point_col[p]:lay.point_col[p] + 3] for p in m.points]
                           + [u[lay.photo_col[m.right]:lay.photo_col[m.right] + 3]])
            ao = dict(P_H=P_H, angles=u[mc:mc + 3], t=u[mc + 3], P_G=P_G)
            (T_ao,) = kernels.values(f"absolute_orientation_{angles}", **ao)
            B = kernels.jacobian(f"absolute_orientation_{angles}", "T", ("P_H", "angles", "t", "P_G"), **ao)
            T_model = np.vstack([T + np.einsum("nij,nj->ni", alpha, m.obs - lam[m.id]), m.ro.base[None]])
            r0 = lay.model_rows[m.id]
            W[r0:r0 + T_model.size] = (T_model - T_ao).ravel()
            Q = np.einsum("nij,njk,nlk->nil", alpha, m.cov, alpha)
            for i in range(len(m.points) + 1):
                if i < len(m.points):
                    values.append(Q[i].ravel())
                values.append((-B[i]).ravel())
        for r, pid, axis, obs, var in lay.control_rows:
            W[r] = u[lay.point_col[pid] + axis] - obs
            values.append(np.array([var, 1.0]))
        kkt.set(np.concatenate(values))
        x = kkt.solve(np.concatenate([-W, np.zeros(lay.n_unknown)]))[:, 0]
        if not np.all(np.isfinite(x)):
            raise AdjustmentError("the normal equations are singular: the datum is not fixed (too little control, "
                                  "or a part of the block not connected to it)")
        K, du = x[:lay.n_cond], x[lay.n_cond:]
        u = u + du
        corr = []
        omega = 0.0
        for m in models:
            r0 = lay.model_rows[m.id]
            Ki = K[r0:r0 + 3 * len(m.points)].reshape(-1, 3)
            v = np.einsum("nkj,nik,ni->nj", m.cov, alphas[m.id], Ki)  # S alpha^T K
            lam[m.id] = m.obs + v
            omega += float(np.einsum("ni,nij,nj->", v, np.linalg.inv(m.cov), v))
            mc = lay.model_col[m.id]
            M0 = kernels.values(f"rotation_{angles}", angles=u[mc:mc + 3][None])[0][0]
            corr.append(np.einsum("ij,nj->ni", M0, np.einsum("nij,nj->ni", alphas[m.id], v)) / u[mc + 3])
        vc = np.array([-var * K[r] for r, _, _, _, var in lay.control_rows])
        for (r, _, _, _, var), vk in zip(lay.control_rows, vc):
            if var > 0:
                omega += vk * vk / var
        corr = np.vstack(corr)
        M = tuple(float(v) for v in np.sqrt(np.mean(corr**2, axis=0)))
        sigma0 = float(np.sqrt(omega / redundancy)) if redundancy else float("nan")
        max_du = float(np.abs(du[[c + k for c in lay.point_col.values() for k in range(3)]]).max())
        history.append(Iteration(M, max_du, sigma0))
        if log:
            log(f"iteration {it}: M_x {M[0]:.4f} M_y {M[1]:.4f} M_z {M[2]:.4f} m, max correction {max_du:.3g} m, "
                f"sigma0 {sigma0:.3f}")
        if not np.isfinite(max_du) or (it > 3 and max_du > 1e3 * max(history[0].max_du, 1.0)):
            raise AdjustmentError(f"the adjustment diverges (iteration {it}: corrections of {max_du:.3g} m)")
        if prev_M is not None and max(abs(a - b) for a, b in zip(M, prev_M)) < block.options.tolerance_m \
                and max_du < block.options.tolerance_m:
            converged = True
            break
        prev_M = M
    return Solution(lay, u, lam, {m.id: lam[m.id] - m.obs for m in models}, vc, K, kkt, history, converged,
                    sigma0, redundancy, omega)
