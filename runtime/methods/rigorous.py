"""A rigorous independent-model method: the relative orientation's errors in the
stochastic model (beyond the paper).

The developed method holds each model's relative orientation rho exact: alpha-bar
(eq 16) has partials only w.r.t. a point's own four image coordinates. Here rho =
(by, bz, right angles) of the dependent pair (runtime/models/relative_orientation.py) is a
function of all the model's measurements lambda, through the normal equations of its
weighted least squares

    g(rho, lambda) = sum_i G_i F_i / q_i = 0,   G_i = dF_i/drho,  q_i = a_i S_i a_i^T,

with the weights q_i held fixed (computed once, at the measurements and the model's
first relative orientation), so by the implicit function theorem

    drho/dlambda_i = -(dg/drho)^-1 dg/dlambda_i,
    dg/drho = sum_i (G_i G_i^T + F_i d2F_i/drho2) / q_i,
    dg/dlambda_i = (F_i d2F_i/drho dlambda_i + G_i a_i^T) / q_i,

with the second derivatives from the generated coplanarity_dependent_gradient kernels.
A model's conditions then depend on all its measurements: one dense group per model in
the Gauss-Helmert engine (runtime/solve/gauss_helmert.py), Q no longer zero on its projection
centre's rows (the base depends on rho). Each iteration re-solves every relative
orientation at the adjusted measurements, so the conditions hold exactly at convergence.

Options:
* link_rotations: a photo shared by two models has one rotation in both: per junction,
  angles(M0_j M_R,j) - angles(M0_k) = 0 (model j's right photo is model k's left photo,
  whose rotation in the ground frame is M0_k), in model j's group.
* efficient_triangulation: the model point from the first-order corrected (optimal)
  image coordinates lambda* = lambda - S a^T F / q (the rays then intersect), in place
  of eq 13's point on the left ray, which carries the whole y-parallax noise of that ray.
With both, at zero noise, the cofactors of the ground points are the bundle's (each
model's measurements counted as that model's own).

The residuals are the whole corrections of the image coordinates, the Gauss-Helmert ones plus
the relative orientation's own least-squares part (image_corrections), with their cofactors and
redundancy numbers (docs/reliability.md).
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np
from scipy.linalg import block_diag

from ..errors import AdjustmentError
from ..models.relative_orientation import fixed_weights, orient_with_derivative
from ..solve.distances import DistanceGroup
from ..solve.gauss_helmert import Batch, GaussHelmert, correlate_blocks, correlation, inverse_columns, wants_full
from ..solve.groups import Linearisation, linearise
from ..solve.iteration import Quantity, Step, iterate
from . import calibration
from .accuracy import cofactor_blocks
from .developed import absolute_orientation, layout, poses, unknowns_from_start
from .exterior import exterior_from_models
from .interface import Method, Problem
from .result import Adjusted, ModelElements, Residual, Solved


def _rotation(angles, a, kernels):
    M, dM = kernels.values(f"rotation_{angles}", angles=a[None])[0][0], \
        kernels.jacobian(f"rotation_{angles}", "M", ("angles",), angles=a[None])[0]
    return M, dM.reshape(3, 3, 3).transpose(2, 0, 1)  # dM[k] = dM/da_k


@dataclass(frozen=True)
class Details:
    """What the rigorous method keeps beyond the common result."""

    rho: dict[str, np.ndarray]   # per model: the re-solved relative orientation (by, bz, three angles)
    lam: dict[str, np.ndarray]   # per model: the adjusted image coordinates (n, 4) [mm]
    # per model (5, n, 4): d rho / d lambda at the solution, what the right photo's attitude
    # M0 M_R(rho) owes the measurements (runtime/quality/covariances.py)
    drho: dict[str, np.ndarray] = field(default_factory=dict)
    # with self-calibration: the measurements' ideal coordinates (calibration.IdealCoordinates; drho
    # is then d rho / d ideal) and the solution u, where the calibration's unknowns are
    ideal: object = None
    u: np.ndarray | None = None


def ideal_cofactors(S: np.ndarray, A: np.ndarray, Q_KK: np.ndarray, cal=None):
    """The cofactors of the coordinates a model's relative orientation takes at the solution:
    the adjusted measurements, S - R_gh S (R_gh = S A^T Q_KK A); with self-calibration (cal as
    image_corrections' own) their ideal coordinates at the estimated calibration, G (S - R_gh S)
    G^T + G S A^T Xc^T Gc^T + (its transpose) + Gc Q_cc Gc^T. Returns (G, Gc, Q): G block
    diagonal (4 n, 4 n) and Gc (4 n, nc), None without self-calibration."""
    Q = S - S @ A.T @ Q_KK @ A @ S
    if cal is None:
        return None, None, Q
    G, Gc, Xc, Q_cc = cal
    Gb, Gcb = block_diag(*G), Gc.reshape(len(S), -1)
    cross = Gb @ S @ A.T @ Xc.T @ Gcb.T
    return Gb, Gcb, Gb @ Q @ Gb.T + cross + cross.T + Gcb @ Q_cc @ Gcb.T


def image_corrections(model, orient, batch, Q_KK, v: np.ndarray, cal=None):
    """The corrections of a model's image coordinates, their cofactors and redundancy numbers
    (docs/reliability.md, "The rigorous method"): e = v + v_ro, v the Gauss-Helmert correction
    (its conditions see a point through its three model coordinates only) and v_ro,i = -S_i a_i^T
    F_i / q_i the relative orientation's own least-squares correction (F_i the y-parallax left at
    the adjusted measurements, q_i = a_i S_i a_i^T). To first order e = -R eps for measurement
    errors eps, with

        R = R_gh + E C (I - R_gh),   R_gh = S A^T Q_KK A,   C = dF/dlambda + dF/drho drho/dlambda,
        E = blockdiag(S_i a_i^T / q_i),   Q_ee = R_gh S + E C (S - R_gh S) C^T E^T

    (v and v_ro uncorrelated: R_gh S (I - R_gh)^T = 0). The redundancy number r_j = R_jj is the
    share of an error in measurement j that shows in its own correction, so that the MDB
    delta0 sigma_e,j / r_j is Baarda's for the w-test e_j / sigma_e,j. All blocks are the model's
    own (E C is block diagonal by model).

    cal, with self-calibration: (G, Gc, Xc, Q_cc), d ideal / d measured per point (n, 4, 4), d ideal
    / d the cameras' unknowns (n, 4, nc), Xc = -(M^-1)[those unknowns, the model's correlates]
    (nc, k) and their cofactors (nc, nc). The measurements are the cameras' own, the relative
    orientation takes their ideal coordinates at the estimated calibration c, so a = a_ideal G and
    the ideal coordinates move by G d lambda_hat + Gc dc, dc = Xc A eps: C (I - R_gh) above becomes
    C_ideal (G (I - R_gh) + Gc Xc A), and Q_ee's second term takes the ideal coordinates'
    cofactors G (S - R_gh S) G^T + G S A^T Xc^T Gc^T + Gc Xc A S G^T + Gc Q_cc Gc^T (v is
    uncorrelated with c as with the unknowns). Returns e, diag(Q_ee), r, each (n, 4), in the
    measurements' units."""
    n = len(model.points)
    S, A = batch.S[0], batch.A[0]
    a_i, b, F = orient.a, orient.b, orient.F
    pts = np.repeat(np.arange(n), 4)
    C = b @ orient.drho.reshape(5, 4 * n)                                  # dF / d ideal
    C[pts, np.arange(4 * n)] += a_i.ravel()
    Si = S.reshape(n, 4, n, 4)[np.arange(n), :, np.arange(n), :]          # (n, 4, 4) each point's own
    a = a_i if cal is None else np.einsum("ni,nij->nj", a_i, cal[0])     # dF / d measured
    Sa = np.einsum("nij,nj->ni", Si, a)                                     # S_i a_i^T
    q = np.einsum("ni,ni->n", a, Sa)
    v_ro = -Sa * (F / q)[:, None]
    E = np.zeros((4 * n, n))
    E[np.arange(4 * n), pts] = (Sa / q[:, None]).ravel()
    R_gh = S @ A.T @ Q_KK @ A
    Qvv = R_gh @ S
    Gb, Gcb, Q_ideal = ideal_cofactors(S, A, Q_KK, cal)
    T = C - C @ R_gh if cal is None else C @ (Gb - Gb @ R_gh + Gcb @ cal[2] @ A)
    R = R_gh + E @ T
    EC = E @ C
    Qee = Qvv + EC @ Q_ideal @ EC.T
    return v + v_ro, np.diag(Qee).reshape(n, 4), np.diag(R).reshape(n, 4)


class OrientedModels:
    """The rigorous method's observation group: per model, the conditions of eq 19 for its
    points and right projection centre, with the model coordinates functions of the image
    coordinates both directly and through the model's relative orientation re-solved from
    them (orient_with_derivative()), so that A holds both (the relative orientation in the stochastic
    model); with link_rotations, the rotation of a photo shared by two models is one. It
    holds the adjusted measurements lam at which it is linearised, and keeps each model's
    orientation of the last linearisation (orients: F, q, rho)."""

    def __init__(self, models, lay, f: float, angles: str, kernels, links: dict, efficient_triangulation: bool,
                 ideal: calibration.IdealCoordinates | None = None):
        self.models, self.lay, self.f, self.angles, self.kernels = models, lay, f, angles, kernels
        self.links, self.efficient_triangulation = links, efficient_triangulation
        # self-calibration: the measurements as measured; every linearisation takes their ideal
        # coordinates at the current calibration (runtime/methods/calibration.py)
        self.ideal = ideal
        self.meas = {m.id: ideal.obs[ideal.rows(m)] if ideal else m.obs for m in models}
        self.meas_cov = {m.id: ideal.cov[ideal.rows(m)] if ideal else m.cov for m in models}
        self.lam = {m.id: self.meas[m.id].copy() for m in models}
        self.rho = {m.id: np.concatenate([m.ro.byz, m.ro.angles_right]) for m in models}
        self.q_fixed = {m.id: fixed_weights(m, f, angles, kernels) for m in models}
        self.S = {}
        for m in models:
            n = len(m.points)
            self.S[m.id] = np.zeros((4 * n, 4 * n))
            for i in range(n):
                self.S[m.id][4 * i:4 * i + 4, 4 * i:4 * i + 4] = self.meas_cov[m.id][i]
        self.orients = {}

    def linearise(self, u: np.ndarray) -> list[Batch]:
        batches, orients = [], {}
        for m in self.models:
            n = len(m.points)
            cov = m.cov
            if self.ideal is not None:
                ideal, Gm, Gc = self.ideal.ideal(self.lam[m.id], u, self.ideal.rows(m))
                cov = Gm @ self.meas_cov[m.id] @ np.swapaxes(Gm, 1, 2)
            else:
                ideal = self.lam[m.id]
            o = orient_with_derivative(m, ideal, self.f, self.angles, self.kernels, self.rho[m.id], m.ro.bx,
                                       self.q_fixed[m.id])
            orients[m.id] = o
            self.rho[m.id] = o.rho  # the next linearisation's starting orientation
            r = o.rho
            base = np.array([m.ro.bx, r[0], r[1]])
            obs = ideal
            if self.efficient_triangulation:
                q_now = np.einsum("ij,ijk,ik->i", o.a, cov, o.a)
                corr = np.einsum("nij,nj->ni", cov, o.a) * (o.F / q_now)[:, None]   # S a^T F / q
                obs_t = obs - corr
            else:
                obs_t = obs
            margs = dict(obs=obs_t, f=self.f, angles_left=np.zeros(3), angles_right=r[2:], base=base)
            (T,), (J,) = self.kernels.evaluate(f"model_point_full_{self.angles}",
                                               (("T", ("obs", "angles_right", "base")),), **margs)
            J_obs, J_rho = J[:, :, :4], np.concatenate([J[:, :, 8:10], J[:, :, 4:7]], axis=2)  # by, bz, angles
            if self.efficient_triangulation:
                SA = np.einsum("nij,nj->ni", cov, o.a) / q_now[:, None]           # S a^T / q  (n, 4)
                P = np.eye(4)[None] - np.einsum("ni,nj->nij", SA, o.a)          # d lambda*/d lambda
                J_rho = J_rho - np.einsum("nij,nj,nk->nik", J_obs, SA, o.b)
                J_obs = np.einsum("nij,njk->nik", J_obs, P)
            drho = o.drho.reshape(5, 4 * n)
            rows_A = []
            for i in range(n):
                Ai = J_rho[i] @ drho
                Ai[:, 4 * i:4 * i + 4] += J_obs[i]
                rows_A.append(Ai)
            dbase = np.zeros((3, 5))
            dbase[1, 0] = dbase[2, 1] = 1.0
            rows_A.append(dbase @ drho)
            # absolute orientation of the model's points and right centre (eq 19)
            mcols = self.lay.model_columns(m)
            mc = self.lay.model_col[m.id]
            T_ao, B_ao = absolute_orientation(m, self.lay, u, self.angles, self.kernels)
            targets = [self.lay.point_col[p] for p in m.points] + [self.lay.photo_col[m.right]]
            cols = list(mcols) + [c + k for c in targets for k in range(3)]
            W_rows = list(T) + [base]
            k_rows = 3 * (n + 1)
            link = self.links.get(m.id)
            if link is not None:
                cols += [self.lay.model_col[link.id] + k for k in range(3)]
                k_rows += 3
            B = np.zeros((k_rows, len(cols)))
            for i in range(n + 1):
                B[3 * i:3 * i + 3, :7] = -B_ao[i, :, :7]
                B[3 * i:3 * i + 3, 7 + 3 * i:10 + 3 * i] = -B_ao[i, :, 7:]
            W = (np.array(W_rows) - T_ao).ravel()
            A = np.vstack(rows_A)
            if link is not None:
                M0, dM0 = _rotation(self.angles, u[mc:mc + 3], self.kernels)
                MR, dMR = _rotation(self.angles, r[2:], self.kernels)
                Mt = M0 @ MR
                (a_t,) = self.kernels.values(f"angles_from_rotation_{self.angles}", M=Mt[None])
                dA = self.kernels.jacobian(f"angles_from_rotation_{self.angles}", "angles", ("M",),
                                           M=Mt[None])[0]  # 3x9
                d_a0 = np.stack([(dM0[k] @ MR).ravel() for k in range(3)], axis=1)          # 9x3
                d_rho = np.zeros((9, 5))
                d_rho[:, 2:] = np.stack([(M0 @ dMR[k]).ravel() for k in range(3)], axis=1)
                lk = self.lay.model_col[link.id]
                diff = np.angle(np.exp(1j * (a_t[0] - u[lk:lk + 3])))
                B[-3:, 3:6] = dA @ d_a0
                B[-3:, -3:] = -np.eye(3)
                A = np.vstack([A, dA @ d_rho @ drho])
                W = np.concatenate([W, diff])
            if self.ideal is not None:
                # the chain rule through the cameras: A on the measurements, B on the calibration
                G = np.zeros((4 * n, 4 * n))
                for i in range(n):
                    G[4 * i:4 * i + 4, 4 * i:4 * i + 4] = Gm[i]
                cols += [int(c) for c in self.ideal.cols]
                B = np.hstack([B, A @ Gc.reshape(4 * n, -1)])
                A = A @ G
            W = W + A @ (self.meas[m.id] - self.lam[m.id]).ravel()
            batches.append(Batch(np.array([cols]), B[None], W[None], A[None], self.S[m.id][None]))
        self.orients = orients
        return batches


def solve(prob: Problem) -> Adjusted:
    block, models, start, kernels = prob.block, prob.models, prob.start, prob.kernels
    link_rotations, efficient_triangulation = prob.link_rotations, prob.efficient_triangulation
    angles = block.options.angles
    f = block.camera.f_mm
    lay = layout(models, block.control(), angles)
    cams = calibration.add_cameras(lay.parameters, block, kernels) if calibration.calibrating(block) else {}
    ideal = calibration.IdealCoordinates(block, models, cams, kernels) if cams else None
    left_of = {m.left: m for m in models}
    links = {m.id: left_of[m.right] for m in models if link_rotations and m.right in left_of}
    cond = OrientedModels(models, lay, f, angles, kernels, links, efficient_triangulation, ideal)

    def right(j: int) -> np.ndarray:
        """Model j's right rotation as cond last re-solved it (it linearises before the GNSS and IMU rows)."""
        return kernels.values(f"rotation_{angles}", angles=cond.rho[models[j].id][2:][None])[0][0]

    extras = [e.attach(lay.parameters, poses(lay, models, right), angles, kernels) for e in prob.extra]
    u = unknowns_from_start(start, lay, models, angles, kernels)
    calibration.start_values(cams, u)
    for x in extras:
        x.start_values(u)
    groups = [cond, lay.control, DistanceGroup(block.distances, lay.points)] + ([calibration.priors(cams)] if cams else [])
    groups += [g for x in extras for g in x.groups]
    lam = cond.lam

    lin = Linearisation(groups, u)
    undetermined = calibration.determinability(lin.first, lay.parameters, cams)
    if undetermined:
        raise AdjustmentError(undetermined)
    gh = GaussHelmert(lin.first, lay.n_unknown)
    if gh.redundancy < 0:
        raise AdjustmentError("too little control for the datum")
    point_cols = np.array([c + k for c in lay.point_col.values() for k in range(3)])
    redundancy = gh.redundancy + sum(len(m.points) - 5 for m in models)
    def step() -> Step:
        nonlocal u
        batches = lin.at(u)
        orients = cond.orients
        du, Ks, omega_gh = gh.step(batches)
        u = u + du
        for m, b, K in zip(models, batches, Ks):
            lam[m.id] = cond.meas[m.id] + gh.corrections(b, K)[0].reshape(-1, 4)
        # The conditions constrain a model point only through its three coordinates; the
        # coplanarity misfit left at the adjusted measurements (the y-parallaxes, sum F^2/q,
        # with n - 5 redundancy per model) belongs to the same least squares: count both.
        omega_ro = sum(float(np.sum(orients[m.id].F**2 / orients[m.id].q)) for m in models)
        omega = omega_gh + omega_ro
        sigma0 = float(np.sqrt(omega / redundancy)) if redundancy else float("nan")
        v_all = np.vstack([lam[m.id] - cond.meas[m.id] for m in models])
        rms = tuple(float(x) for x in np.sqrt(np.mean(v_all ** 2, axis=0)))
        return Step(u[point_cols].reshape(-1, 3), float(np.abs(du[point_cols]).max()), sigma0,
                    quantities={"image_correction_rms_mm": Quantity("mm", ("x", "y", "x'", "y'"), rms)})

    out = iterate(step, u[point_cols], block.options.max_iterations, block.options.tolerance_m, prob.log)
    # accuracy: the last linearisation at the solution
    batches = linearise(groups, u)
    orients = cond.orients
    omega_ro = sum(float(np.sum(orients[m.id].F**2 / orients[m.id].q)) for m in models)
    omega = gh.omega(batches, gh.solve(batches)[1]) + omega_ro
    sigma0 = float(np.sqrt(omega / redundancy)) if redundancy else float("nan")
    groups = cofactor_blocks(lay, models) | calibration.joint_blocks(cams, lay.photos)
    for x in extras:
        groups |= x.blocks()
    want_full = wants_full(lay.n_unknown, prob.full_correlation)
    # the corrections' cofactors from each model's whole Q_KK below (image_corrections), not here
    blocks, full_q, _ = gh.cofactors(batches, groups, want_full, set())
    s2 = sigma0**2 if np.isfinite(sigma0) else 1.0
    cov = {k: s2 * b for k, b in blocks.items()}
    for x in extras:
        x.finish(u, blocks, s2)
    residuals = []
    # the image coordinates' corrections with the relative orientation's own part, their cofactors
    # and redundancy numbers (image_corrections); each model's whole Q_KK, and with self-calibration
    # the cameras' unknowns' columns of the bordered inverse
    Q_KK = correlate_blocks(gh, batches, [(i, 0) for i in range(len(models))])
    if ideal is not None:
        ccols = gh.n_cond + ideal.cols
        Xcal = np.concatenate([x for _, x in inverse_columns(gh, batches, ccols)], axis=1)   # M^-1[:, c]
        Q_cc = -Xcal[ccols]
    comp, at, factor, r_own, s_own = [], [], [], [], []
    for i, m in enumerate(models):
        v = (lam[m.id] - cond.meas[m.id])
        cal = None
        if ideal is not None:
            _, Gm, Gc = ideal.ideal(lam[m.id], u, ideal.rows(m))
            rows = gh.offsets[i] + np.arange(batches[i].k)
            cal = (Gm, Gc, -Xcal[rows].T, Q_cc)
        v, q, r = image_corrections(m, orients[m.id], batches[i], Q_KK[i], v, cal)
        r = np.clip(r, 0.0, 1.0)
        if ideal is not None:   # measured units -> ideal mm (and the ideal axes), as every method reports them
            s_ll = np.diagonal(cond.meas_cov[m.id], axis1=1, axis2=2)
            r_own.append(r)
            s_own.append(np.sqrt(np.maximum(q, 0)))
            factor.append(Gm)
            v = np.einsum("nij,nj->ni", Gm, v)
            r = np.einsum("nij,nj->ni", Gm**2, r * s_ll) / np.einsum("nij,nj->ni", Gm**2, s_ll)
            q = np.einsum("nij,nj->ni", Gm**2, q)
        for j, p in enumerate(m.points):
            for side, photo in ((0, m.left), (1, m.right)):
                sl = slice(2 * side, 2 * side + 2)
                residuals.append(Residual(photo, p, m.id, v[j, sl], np.sqrt(np.maximum(q[j, sl], 0)), r[j, sl]))
                comp.append((4 * j + 2 * side, 4 * j + 2 * side + 1))
                at.append(i)
    # external reliability (runtime/quality/external.py): each model is a batch of one group over
    # all its measurements; the residual's x and y are two of them; with self-calibration in the
    # cameras' units, with the factor to ideal mm and the measurements' own r and sigma_e
    comp = np.array(comp, dtype=np.int64).reshape(-1, 2)
    cal_rows = {}
    if ideal is not None:
        G_all, r_all, s_all = (np.concatenate(x) for x in (factor, r_own, s_own))
        first = np.concatenate([[0], np.cumsum([len(m.points) for m in models])[:-1]])
        point = first[np.array(at, dtype=np.int64)] + comp[:, 0] // 4
        side = comp[:, :1] % 4 + np.arange(2)
        cal_rows = dict(factor=G_all[point[:, None, None], side[:, :, None], side[:, None, :]],
                        redundancy=np.take_along_axis(r_all[point], side, axis=1),
                        sigma=np.take_along_axis(s_all[point], side, axis=1))
    solved = Solved(gh, batches, 0, dict(lay.point_col), dict(lay.photo_col), batch=np.array(at, dtype=np.int64),
                    row=np.zeros(len(at), dtype=np.int64), component=comp, **cal_rows)
    corr = correlation(full_q)

    # exterior orientation: the models' rotations with their re-solved relative orientations
    right = {m.id: kernels.values(f"rotation_{angles}", angles=orients[m.id].rho[2:][None])[0][0] for m in models}
    photos = exterior_from_models(block, models, {m.id: u[lay.model_col[m.id]:lay.model_col[m.id] + 3]
                                                  for m in models},
                                  {p: u[c:c + 3].copy() for p, c in lay.photo_col.items()},
                                  {p: cov[("photo", p)] for p in lay.photo_col}, kernels, right)
    elements = {m.id: ModelElements(u[lay.model_columns(m)].copy(), np.sqrt(np.diag(cov[("model", m.id)])))
                for m in models}
    details = Details({m.id: orients[m.id].rho for m in models}, lam, {m.id: orients[m.id].drho for m in models},
                      ideal, u.copy() if ideal is not None else None)
    return Adjusted(method="rigorous", points={p: u[c:c + 3].copy() for p, c in lay.point_col.items()},
                    point_cov={p: cov[("point", p)] for p in lay.point_col}, photos=photos, models=elements,
                    residuals=residuals, sigma0=sigma0, redundancy=redundancy, n_conditions=gh.n_cond,
                    n_unknowns=lay.n_unknown, history=out.history, converged=out.converged, omega=omega,
                    correlation=corr, labels=lay.parameters.labels(), details=details,
                    point_cofactor={p: blocks[("point", p)] for p in lay.point_col},
                    calibration=calibration.estimates(cams, u, blocks, s2),
                    warnings=calibration.correlation_warnings(cams, blocks, lay.photos, angles), solved=solved)


METHOD = Method("rigorous", "rigorous independent-model adjustment (relative orientation in the stochastic model)",
                solve, calibrates=True, extra=True)
