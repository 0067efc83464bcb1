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

with A = dPhi/dlambda = alpha_i (eq 16), so Q = alpha S alpha^T per model point (eq 10
as corrected in READING.md) and 0 for a projection centre; and per control coordinate
P_G - lambda_G = 0. runtime/gauss_helmert.py solves them.

Iterations re-evaluate T and alpha at the adjusted measurements lambda + V; they stop
when the RMS corrections M_x, M_y, M_z of the space coordinates (alpha V, in metres on
the ground) agree between two successive iterations and the unknowns no longer move
(the paper's criterion, tolerance options.tolerance_m).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .block import Block
from .gauss_helmert import Batch, GaussHelmert, control_batch, control_rows
from .kernels import Kernels
from .models import StereoModel, model_points
from .start import Start


class AdjustmentError(Exception):
    pass


@dataclass
class Layout:
    """Column of every unknown; the control coordinates that enter as measurements."""

    photo_col: dict[str, int]
    model_col: dict[str, int]     # angles (3) then t (1)
    point_col: dict[str, int]
    n_unknown: int
    control: list[tuple[int, float, float]]  # column, observed value, variance (gauss_helmert.control_rows)

    def model_columns(self, m: StereoModel) -> list[int]:
        """The unknowns of eq 20 but the point's: X_H, Y_H, Z_H, the angles, t."""
        ph, mc = self.photo_col[m.left], self.model_col[m.id]
        return [ph, ph + 1, ph + 2, mc, mc + 1, mc + 2, mc + 3]


def layout(models: list[StereoModel], control: dict) -> Layout:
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
    return Layout(photo_col, model_col, point_col, col, control_rows(control, point_col))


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
    gh: GaussHelmert
    batches: list[Batch]              # the last linearisation
    point_batch: dict[str, int]       # index of each model's point batch in batches
    iterations: list[Iteration]
    converged: bool
    sigma0: float
    redundancy: int
    omega: float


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


def absolute_orientation(m: StereoModel, lay: Layout, u: np.ndarray, angles: str, kernels):
    """Eq 19 for a model's points and its right projection centre, at the unknowns u:
    the model coordinates (n + 1, 3) and B_i (eq 20, (n + 1, 3, 10))."""
    mcols = lay.model_columns(m)
    mc = lay.model_col[m.id]
    P_G = np.array([u[lay.point_col[p]:lay.point_col[p] + 3] for p in m.points]
                   + [u[lay.photo_col[m.right]:lay.photo_col[m.right] + 3]])
    ao = dict(P_H=u[mcols[0]:mcols[0] + 3], angles=u[mc:mc + 3], t=u[mc + 3], P_G=P_G)
    (T_ao,), (B,) = kernels.evaluate(f"absolute_orientation_{angles}",
                                     (("T", ("P_H", "angles", "t", "P_G")),), **ao)
    return T_ao, B


def _batches(models, lay: Layout, u, lam, f, angles, kernels):
    """The linearised conditions at (u, lam): per model its points and its right centre,
    then the control coordinates."""
    batches, point_batch, alphas = [], {}, {}
    for m in models:
        T, alpha = model_points(m, lam[m.id], f, kernels)
        alphas[m.id] = alpha
        mcols = lay.model_columns(m)
        T_ao, B = absolute_orientation(m, lay, u, angles, kernels)
        cols = np.array([mcols + [c, c + 1, c + 2] for c in
                         [lay.point_col[p] for p in m.points] + [lay.photo_col[m.right]]])
        n = len(m.points)
        W = T + np.einsum("nij,nj->ni", alpha, m.obs - lam[m.id]) - T_ao[:n]
        point_batch[m.id] = len(batches)
        batches.append(Batch(cols[:n], -B[:n], W, alpha, m.cov))
        batches.append(Batch(cols[n:], -B[n:], m.ro.base[None] - T_ao[n:]))
    if lay.control:
        batches.append(control_batch(lay.control, u))
    return batches, point_batch, alphas


def adjust(block: Block, models: list[StereoModel], start: Start, kernels: Kernels, log=None) -> Solution:
    angles = block.options.angles
    f = block.camera.f_mm
    lay = layout(models, block.control())
    u = _unknowns(start, lay, models, angles, kernels)
    lam = {m.id: m.obs.copy() for m in models}
    batches, point_batch, alphas = _batches(models, lay, u, lam, f, angles, kernels)
    gh = GaussHelmert(batches, lay.n_unknown)
    if gh.redundancy < 0:
        raise AdjustmentError(f"the adjustment has {gh.n_cond} conditions for {lay.n_unknown} unknowns: "
                              "too little control for the datum")
    history: list[Iteration] = []
    prev_M = None
    converged = False
    for it in range(1, block.options.max_iterations + 1):
        if it > 1:
            batches, point_batch, alphas = _batches(models, lay, u, lam, f, angles, kernels)
        try:
            du, Ks = gh.solve(batches)
        except np.linalg.LinAlgError:
            raise AdjustmentError("the normal equations are singular: the datum is not fixed (too little control, "
                                  "or a part of the block not connected to it)") from None
        u = u + du
        corr = []
        for m in models:
            i = point_batch[m.id]
            v = gh.corrections(batches[i], Ks[i])
            lam[m.id] = m.obs + v
            mc = lay.model_col[m.id]
            M0 = kernels.values(f"rotation_{angles}", angles=u[mc:mc + 3][None])[0][0]
            corr.append(np.einsum("ij,nj->ni", M0, np.einsum("nij,nj->ni", alphas[m.id], v)) / u[mc + 3])
        omega = gh.omega(batches, Ks)
        corr = np.vstack(corr)
        M = tuple(float(x) for x in np.sqrt(np.mean(corr**2, axis=0)))
        sigma0 = float(np.sqrt(omega / gh.redundancy)) if gh.redundancy else float("nan")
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
    return Solution(lay, u, lam, {m.id: lam[m.id] - m.obs for m in models}, gh, batches, point_batch,
                    history, converged, sigma0, gh.redundancy, omega)
