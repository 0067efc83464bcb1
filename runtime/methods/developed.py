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
as corrected in docs/paper.md) and 0 for a projection centre; and per control coordinate
P_G - lambda_G = 0. runtime/solve/gauss_helmert.py solves them.

Iterations re-evaluate T and alpha at the adjusted measurements lambda + V; they stop
when the RMS corrections M_x, M_y, M_z of the space coordinates (alpha V, in metres on
the ground) agree between two successive iterations and the unknowns no longer move
(the paper's criterion, tolerance options.tolerance_m). Between iterations a secant step
(runtime/solve/secant.py, options.accelerate) shortens the way where the iteration converges
slowly; the criterion is the plain step's, so the solution is the paper's.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ...generated.python import ANGLE_NAMES
from ..errors import AdjustmentError
from ..io.block import Block
from ..kernels.evaluate import Kernels
from ..models.formation import StereoModel
from ..models.relative_orientation import fixed_weights, orient_with_derivative
from ..models.start import Start
from ..solve.distances import DistanceGroup
from ..solve.gauss_helmert import Batch, GaussHelmert, corrections_of
from ..solve.groups import ControlGroup, Linearisation, Parameters, Pose
from ..solve.iteration import Iteration, Step, iterate
from ..solve.secant import Secant
from . import accuracy, calibration
from .exterior import exterior_from_models
from .interface import Method, Problem
from .result import Adjusted, ModelElements, Residual


class Layout:
    """The developed method's unknowns as parameter groups: every photo's projection centre
    (the origin P_H of a model is the centre of its left photo, so the right centre of model
    j and the origin of model j + 1 share their columns), every model's angles and scale t,
    every point's ground coordinates; and the control that enters as measurements."""

    def __init__(self, models: list[StereoModel], control: dict, angle_names: tuple[str, str, str]):
        self.parameters = Parameters()
        photos = dict.fromkeys(p for m in models for p in (m.left, m.right))
        self.photos = self.parameters.add("photo", photos, ("X_S", "Y_S", "Z_S"))
        self.models = self.parameters.add("model", [m.id for m in models], angle_names + ("t",))
        self.points = self.parameters.add("point", dict.fromkeys(p for m in models for p in m.points), ("X", "Y", "Z"))
        self.control = ControlGroup(control, self.points)

    @property
    def photo_col(self) -> dict[str, int]:
        return self.photos.col

    @property
    def model_col(self) -> dict[str, int]:
        return self.models.col

    @property
    def point_col(self) -> dict[str, int]:
        return self.points.col

    @property
    def n_unknown(self) -> int:
        return self.parameters.n

    def model_columns(self, m: StereoModel) -> list[int]:
        """The unknowns of eq 20 but the point's: X_H, Y_H, Z_H, the angles, t."""
        return self.photos.cols(m.left) + self.models.cols(m.id)


def layout(models: list[StereoModel], control: dict, angles: str) -> Layout:
    return Layout(models, control, ANGLE_NAMES[angles])


def poses(lay: Layout, models: list[StereoModel], right) -> dict[str, Pose]:
    """Every photo's exterior orientation among the unknowns, for observations of it (GNSS, IMU):
    its centre, and the rotation of the first model it is the left photo of (M0), else of the
    model it is the right photo of (M0 M_right). right(j): model j's M_right as the method
    last formed it (re-solved by a self-calibration or the rigorous method, which makes it a
    function of the measurements: that dependence is not carried into the GNSS and IMU rows)."""
    out: dict[str, Pose] = {}
    for m in models:
        out.setdefault(m.left, Pose(tuple(lay.photos.cols(m.left)), tuple(lay.models.cols(m.id)[:3]), np.eye(3)))
    for j, m in enumerate(models):
        out.setdefault(m.right, Pose(tuple(lay.photos.cols(m.right)), tuple(lay.models.cols(m.id)[:3]),
                                     lambda j=j: right(j)))
    return out


@dataclass
class Solution:
    layout: Layout
    u: np.ndarray
    lam: dict[str, np.ndarray]        # adjusted measurements per model (n, 4)
    v: dict[str, np.ndarray]          # corrections per model (n, 4)
    gh: GaussHelmert
    batches: list[Batch]              # the last linearisation (ModelConditions' batches first)
    point_rows: dict[str, slice]      # each model's rows in batches[0]
    iterations: list[Iteration]       # the driver's record (runtime/solve/iteration.py)
    converged: bool
    sigma0: float
    redundancy: int
    omega: float
    cams: dict                        # self-calibration: the cameras' unknowns (calibration.CameraUnknowns)
    conditions: ModelConditions       # the point conditions as last linearised
    extras: list = field(default_factory=list)   # Problem.extra attached to the layout (runtime/methods/gnss.py)
    # per model (n, 4): the cofactors of the corrections, in the measurements' units (solve() sets
    # them from the accuracy estimate; external reliability of a self-calibration needs them)
    qvv: dict = field(default_factory=dict)


def unknowns_from_start(start: Start, lay: Layout, models, angles: str, kernels: Kernels) -> np.ndarray:
    u = np.zeros(lay.n_unknown)
    for p, c in lay.photo_col.items():
        u[c:c + 3] = start.centres[p]
    (a,), _ = kernels.evaluate_segments(f"angles_from_rotation_{angles}", (), np.ones(len(models)),
                                        M=np.array([start.M0[m.id] for m in models]))
    for m, am in zip(models, a):
        c = lay.model_col[m.id]
        u[c:c + 3] = am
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


class ModelConditions:
    """The observation group of the developed method: the conditions of eq 19 for every
    model's points (their model coordinates as functions of the image coordinates, eqs
    13-16, A = alpha_i) and for every model's right projection centre (no measurements
    behind it), over the photo, model and point groups. It holds the adjusted measurements
    lam at which it is linearised (Gauss-Helmert: T and alpha re-evaluated at lambda + V).

    The models' points are stacked one after another (model j's rows first[j]:first[j + 1])
    with the index arrays of their unknowns, so that the linearisation of all models is one
    kernel call per kind and one Batch of each kind: the solve, omega and the accuracy
    estimate then make a numpy call per batch, not one per model."""

    def __init__(self, models: list[StereoModel], lay: Layout, f: float, angles: str, kernels: Kernels):
        self.f, self.kernels = f, kernels
        self.ao = f"absolute_orientation_{angles}"
        self.counts = np.array([len(m.points) for m in models], dtype=np.int64)
        self.first = np.concatenate([[0], np.cumsum(self.counts)])
        self.seg = np.repeat(np.arange(len(models)), self.counts)
        self.obs = np.concatenate([m.obs for m in models]).reshape(-1, 4)
        self.cov = np.concatenate([m.cov for m in models]).reshape(-1, 4, 4)
        self.M_right = np.array([m.ro.M_right for m in models])
        self.base = np.array([m.ro.base for m in models])
        self.mcols = np.array([lay.model_columns(m) for m in models], dtype=np.int64)  # (M, 7)
        # absolute orientation: every model's points, then every model's right projection centre
        self.point_cols = lay.points.columns([p for m in models for p in m.points])     # (N, 3)
        self.centre_cols = lay.photos.columns([m.right for m in models])                # (M, 3)
        self.cols = np.concatenate([self.mcols[self.seg], self.point_cols], axis=1)      # (N, 10)
        self.centre_batch_cols = np.concatenate([self.mcols, self.centre_cols], axis=1)  # (M, 10)
        self.ones = np.ones(len(models), dtype=np.int64)
        self.lam = self.obs.copy()

    def linearise(self, u: np.ndarray) -> list[Batch]:
        """One batch of every model's points, one of every model's right projection centre."""
        (T,), (alpha,) = self.kernels.evaluate_segments(
            "model_point_rot", (("T", ("obs",)),), self.counts, obs=self.lam, f=self.f, M_left=np.eye(3),
            M_right=self.M_right, base=self.base)
        (T_ao, B), (T_c, B_c) = self.absolute(u)
        W = T + np.einsum("nij,nj->ni", alpha, self.obs - self.lam) - T_ao
        return [Batch(self.cols, -B, W, alpha, self.cov), Batch(self.centre_batch_cols, -B_c, self.base - T_c)]

    def absolute(self, u: np.ndarray):
        """Eq 19's right side and B (eq 20) at u: of every model's points, and of every model's
        right projection centre."""
        wrt = (("T", ("P_H", "angles", "t", "P_G")),)
        P_H, ang, t = u[self.mcols[:, :3]], u[self.mcols[:, 3:6]], u[self.mcols[:, 6]]
        (T_ao,), (B,) = self.kernels.evaluate_segments(self.ao, wrt, self.counts, P_H=P_H, angles=ang, t=t,
                                                       P_G=u[self.point_cols])
        (T_c,), (B_c,) = self.kernels.evaluate_segments(self.ao, wrt, self.ones, P_H=P_H, angles=ang, t=t,
                                                        P_G=u[self.centre_cols])
        return (T_ao, B), (T_c, B_c)


class CalibratedModelConditions(ModelConditions):
    """ModelConditions with the cameras' calibration among the unknowns (self-calibration).

    The measurements lambda enter as measured (mm or px); the model-point function (eqs
    13-15) takes their ideal coordinates at the current calibration c
    (calibration.IdealCoordinates). The relative orientation stays exact, as in the paper's
    method, but is a function of the measurements corrected by the calibration: rho(c) is
    re-solved from the ideal coordinates of the measurements at every linearisation. So

        A = alpha G_lambda,   dPhi/dc = alpha G_c + (dT/drho) (drho/dideal) G_c(measurements),

    and for a right projection centre dPhi/dc = dbase/drho drho/dc. Without the second term
    the orientation would keep the distortion it absorbed at the nominal calibration and bias
    the estimate."""

    def __init__(self, models: list[StereoModel], lay: Layout, f: float, angles: str, kernels: Kernels,
                 ideal: calibration.IdealCoordinates):
        super().__init__(models, lay, f, angles, kernels)
        self.models, self.angles, self.ideal = models, angles, ideal
        self.obs, self.cov = ideal.obs, ideal.cov          # as measured, in the cameras' units
        self.lam = self.obs.copy()
        self.q_fixed = [fixed_weights(m, f, angles, kernels) for m in models]
        self.rho = np.array([np.concatenate([m.ro.byz, m.ro.angles_right]) for m in models])
        nc = len(ideal.cols)
        self.cols = np.concatenate([self.cols, np.broadcast_to(ideal.cols, (len(self.cols), nc))], axis=1)
        self.centre_batch_cols = np.concatenate(
            [self.centre_batch_cols, np.broadcast_to(ideal.cols, (len(models), nc))], axis=1)
        self.G_lambda = None   # d ideal / d lambda at the last linearisation (reported residuals)
        self.drho_dc = None    # d rho / d c there, (M, 5, nc)

    def orientations(self, u: np.ndarray) -> np.ndarray:
        """Every model's rho at the calibration in u and drho/dc, (M, 5, nc)."""
        meas, _, Gc = self.ideal.ideal(self.obs, u)
        drho_dc = np.zeros((len(self.models), 5, len(self.ideal.cols)))
        for j, m in enumerate(self.models):
            rows = slice(self.first[j], self.first[j + 1])
            o = orient_with_derivative(m, meas[rows], self.f, self.angles, self.kernels, self.rho[j], m.ro.bx,
                                       self.q_fixed[j])
            self.rho[j] = o.rho
            drho_dc[j] = np.einsum("kni,nic->kc", o.drho, Gc[rows])
        return drho_dc

    def linearise(self, u: np.ndarray) -> list[Batch]:
        # kept with rho: the right photos' attitudes owe the calibration this (runtime/quality/covariances.py)
        self.drho_dc = drho_dc = self.orientations(u)
        ideal, Gm, Gc = self.ideal.ideal(self.lam, u)
        self.G_lambda = Gm
        self.base = np.column_stack([self.base[:, 0], self.rho[:, :2]])
        (self.M_right,), _ = self.kernels.evaluate_segments(f"rotation_{self.angles}", (), self.ones,
                                                            angles=self.rho[:, 2:])
        (T,), (J,) = self.kernels.evaluate_segments(
            f"model_point_full_{self.angles}", (("T", ("obs", "angles_right", "base")),), self.counts, obs=ideal,
            f=self.f, angles_left=np.zeros(3), angles_right=self.rho[:, 2:], base=self.base)
        J_obs, J_rho = J[:, :, :4], np.concatenate([J[:, :, 8:10], J[:, :, 4:7]], axis=2)  # by, bz, angles
        alpha = np.einsum("nij,njk->nik", J_obs, Gm)
        dT_dc = np.einsum("nij,njc->nic", J_obs, Gc) + np.einsum("nik,nkc->nic", J_rho, drho_dc[self.seg])
        (T_ao, B), (T_c, B_c) = self.absolute(u)
        W = T + np.einsum("nij,nj->ni", alpha, self.obs - self.lam) - T_ao
        dbase_dc = np.concatenate([np.zeros((len(self.models), 1, drho_dc.shape[2])), drho_dc[:, :2]], axis=1)
        return [Batch(self.cols, np.concatenate([-B, dT_dc], axis=2), W, alpha, self.cov),
                Batch(self.centre_batch_cols, np.concatenate([-B_c, dbase_dc], axis=2), self.base - T_c)]


def adjust(block: Block, models: list[StereoModel], start: Start, kernels: Kernels, log=None,
           extra=()) -> Solution:
    angles = block.options.angles
    lay = layout(models, block.control(), angles)
    cams = calibration.add_cameras(lay.parameters, block, kernels) if calibration.calibrating(block) else {}
    if cams:
        ideal = calibration.IdealCoordinates(block, models, cams, kernels)
        st = CalibratedModelConditions(models, lay, block.camera.f_mm, angles, kernels, ideal)
    else:
        st = ModelConditions(models, lay, block.camera.f_mm, angles, kernels)
    # the conditions linearise first: the GNSS and IMU rows then see their M_right of that linearisation
    extras = [e.attach(lay.parameters, poses(lay, models, lambda j: st.M_right[j]), angles, kernels) for e in extra]
    u = unknowns_from_start(start, lay, models, angles, kernels)
    calibration.start_values(cams, u)
    for x in extras:
        x.start_values(u)
    groups = [st, lay.control, DistanceGroup(block.distances, lay.points)] + ([calibration.priors(cams)] if cams else [])
    groups += [g for x in extras for g in x.groups]
    lin = Linearisation(groups, u)
    undetermined = calibration.determinability(lin.first, lay.parameters, cams)
    if undetermined:
        raise AdjustmentError(undetermined)
    gh = GaussHelmert(lin.first, lay.n_unknown, points=list(lay.point_col.values()))
    if gh.redundancy < 0:
        raise AdjustmentError(f"the adjustment has {gh.n_cond} conditions for {lay.n_unknown} unknowns: "
                              "too little control for the datum")
    point_unknowns = lay.points.columns().ravel()
    # options.accelerate: the iteration's fixed point by fewer steps (runtime/solve/secant.py);
    # the stopping rule is always the plain step's, and the last step is a plain one
    secant = Secant(point_unknowns) if block.options.accelerate else None
    batches = omega = sigma0 = v = x = None

    def step() -> Step:
        nonlocal u, batches, omega, sigma0, v, x
        batches = lin.at(u)
        du, Ks, omega = gh.step(batches)
        x = np.concatenate([u, (st.lam - st.obs).ravel()]) if secant is not None else None  # the secant's state
        u = u + du
        alpha = batches[0].A
        v = corrections_of(st.cov, alpha, Ks[0])
        st.lam = st.obs + v
        (M0,), _ = kernels.evaluate_segments(f"rotation_{angles}", (), st.ones, angles=u[st.mcols[:, 3:6]])
        t = u[st.mcols[:, 6]]
        # the paper's M_x, M_y, M_z: the corrections of the space coordinates (alpha V) on the ground
        corr = np.einsum("nij,nj->ni", M0[st.seg], np.einsum("nij,nj->ni", alpha, v)) / t[st.seg][:, None]
        M = tuple(float(x) for x in np.sqrt(np.mean(corr**2, axis=0)))
        sigma0 = float(np.sqrt(omega / gh.redundancy)) if gh.redundancy else float("nan")
        return Step(u[point_unknowns].reshape(-1, 3), float(np.abs(du[point_unknowns]).max()), sigma0, M)

    def extrapolate() -> None:
        nonlocal u
        if secant is None:
            return
        nxt = secant.next(x, np.concatenate([u, v.ravel()]))
        u, st.lam = nxt[:len(u)], st.obs + nxt[len(u):].reshape(v.shape)
        if log and secant.gamma is not None:
            log(f"  secant step, gamma {secant.gamma:.4f}")

    u_start = u.copy()
    try:
        out = iterate(step, u[point_unknowns], block.options.max_iterations, block.options.tolerance_m, log,
                      extrapolate)
    except AdjustmentError as e:
        if not cams:
            raise
        raise AdjustmentError(diverged(cams, lay, u_start, u, e)) from e
    lam_d = {m.id: st.lam[st.first[j]:st.first[j + 1]].copy() for j, m in enumerate(models)}
    rows = {m.id: slice(int(st.first[j]), int(st.first[j + 1])) for j, m in enumerate(models)}
    v_d = {m.id: st.lam[rows[m.id]] - st.obs[rows[m.id]] for m in models}
    return Solution(lay, u, lam_d, v_d, gh, batches, rows, out.history, out.converged, sigma0, gh.redundancy,
                    omega, cams, st, extras)


def diverged(cams: dict, lay: Layout, u_start: np.ndarray, u: np.ndarray, error: Exception) -> str:
    """The one line for a self-calibration that ran away: the parameter that moved most (in
    the scaled unknowns' unit, its effect at the format's corner) and the remedies."""
    cal = np.concatenate([cu.group.columns()[0] for cu in cams.values()])
    j = int(cal[np.argmax(np.abs(u[cal] - u_start[cal]))])
    _, camera, _, parameter = lay.parameters.labels()[j].split()
    unit = cams[camera].spec.unit
    return (f"the developed method's self-calibration diverged ({error}): {parameter} of camera '{camera}' had "
            f"moved the format's corner by {abs(u[j] - u_start[j]):.3g} {unit} from its start; with the relative "
            f"orientations held exact the block hardly determines it: remove it from estimate, give it an a-priori "
            f"sigma (sigma_{parameter}) or adjust by the bundle or the rigorous method")


def solve(prob: Problem) -> Adjusted:
    """The paper's developed method and its accuracy estimate (runtime/methods/accuracy.py)."""
    block, models, kernels = prob.block, prob.models, prob.kernels
    sol = adjust(block, models, prob.start, kernels, log=prob.log, extra=prob.extra)
    lay = sol.layout
    asked = calibration.joint_blocks(sol.cams, lay.photos)
    for x in sol.extras:
        asked |= x.blocks()
    acc = accuracy.estimate(sol, models, prob.full_correlation, asked)
    sol.qvv = acc.qvv
    elements = {m.id: ModelElements(sol.u[lay.model_columns(m)].copy(), np.sqrt(np.diag(acc.model_cov[m.id])))
                for m in models}
    residuals = []
    # Pope's tau-test (runtime/quality/reliability.py): the residuals are tested against sigma0_hat
    scale = sol.sigma0 if np.isfinite(sol.sigma0) and sol.sigma0 > 0 else 1.0
    Gm = sol.conditions.G_lambda if sol.cams else None
    for m in models:
        # a model's sigmas and redundancy numbers at once, not per residual
        v, q = sol.v[m.id], acc.qvv[m.id]
        ll = np.diagonal(m.cov, axis1=1, axis2=2)
        if Gm is not None:   # measured units -> ideal mm, as every method reports them
            G = Gm[sol.point_rows[m.id]]
            v, q = np.einsum("nij,nj->ni", G, v), np.einsum("nij,nj->ni", G**2, q)
            # the measurements' own redundancy numbers, in the ideal axes: q_ll by the same factor
            # at the estimated calibration (m.cov is the idealisation's, at the given one)
            ll = np.einsum("nij,nj->ni", G**2, np.diagonal(sol.batches[0].S[sol.point_rows[m.id]], axis1=1, axis2=2))
        sv = np.sqrt(np.maximum(q, 0))
        r = np.clip(q / ll, 0.0, 1.0)
        for i, pt in enumerate(m.points):
            residuals.append(Residual(m.left, pt, m.id, v[i, 0:2], sv[i, 0:2], r[i, 0:2], scale))
            residuals.append(Residual(m.right, pt, m.id, v[i, 2:4], sv[i, 2:4], r[i, 2:4], scale))
    photos = exterior_from_models(block, models, {m.id: sol.u[lay.model_col[m.id]:lay.model_col[m.id] + 3]
                                                  for m in models},
                                  {ph: sol.u[c:c + 3].copy() for ph, c in lay.photo_col.items()}, acc.photo_cov, kernels,
                                  {m.id: sol.conditions.M_right[j] for j, m in enumerate(models)} if sol.cams else None)
    s2 = sol.sigma0**2 if np.isfinite(sol.sigma0) else 1.0
    for x in sol.extras:
        x.finish(sol.u, acc.cofactor, s2)
    return Adjusted(
        method="developed", points={pt: sol.u[c:c + 3].copy() for pt, c in lay.point_col.items()},
        point_cov=acc.point_cov, photos=photos, models=elements, residuals=residuals, sigma0=sol.sigma0,
        redundancy=sol.redundancy, n_conditions=sol.gh.n_cond, n_unknowns=lay.n_unknown, history=sol.iterations,
        converged=sol.converged, omega=sol.omega, correlation=acc.correlation, labels=acc.labels, details=sol,
        point_cofactor=acc.point_cofactor, outlier_test="tau",
        calibration=calibration.estimates(sol.cams, sol.u, acc.cofactor, s2),
        warnings=calibration.correlation_warnings(sol.cams, acc.cofactor, lay.photos, block.options.angles))


METHOD = Method("developed", "developed independent-model adjustment (functional model of the model coordinates kept)",
                solve, calibrates=True, extra=True)
