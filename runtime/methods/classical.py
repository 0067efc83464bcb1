"""The classical independent-model method (the paper's and PAT-M's): the model
coordinates are taken as if they were measured, with equal weights.

Measurements: the model coordinates of every model point and of both projection centres
(the left at the origin, the right at the base), each with the same a-priori sigma,
block.toml's sigma_mm in model units (the models are formed at photo scale: the base
component bx is the x-parallax in mm, so a model unit is about a millimetre of the photo).
Unknowns: the seven elements of every model (eq 19: X_H, Y_H, Z_H, angles, t), the ground
coordinates of every point and of every projection centre. Condition per model point
T_obs + v - t M0^T (P_G - P_H) = 0: the same Gauss-Helmert engine with A = I.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ...generated.python import ANGLE_NAMES
from ..errors import AdjustmentError
from ..models.formation import model_points
from ..solve.distances import DistanceGroup
from ..solve.gauss_helmert import Batch, GaussHelmert, correlation, wants_full
from ..solve.groups import ControlGroup, Linearisation, Parameters
from ..solve.iteration import Step, iterate
from .exterior import exterior_from_models
from .interface import Method, Problem
from .result import Adjusted, ModelElements


class ModelCoordinates:
    """The classical method's observation group: the model coordinates of every model
    point and of both projection centres as measurements (equal weights, sigma_mm in model
    units), T_obs + v - t M0^T (P_G - P_H) = 0 with A = I, over the model, point and photo
    groups. One Batch per model; every model's targets stacked so that the linearisation of
    all models is one kernel call."""

    def __init__(self, models, par: Parameters, f: float, angles: str, sigma2: float, kernels):
        self.kernel, self.kernels = f"absolute_orientation_{angles}", kernels
        observed = [np.vstack([model_points(m, m.obs, f, kernels)[0], np.zeros(3), m.ro.base]) for m in models]
        # every model's targets: its points, then both projection centres
        self.counts = np.array([len(m.points) + 2 for m in models], dtype=np.int64)
        self.first = np.concatenate([[0], np.cumsum(self.counts)])
        points, photos = par["point"], par["photo"]
        self.tcols = np.concatenate([np.concatenate([points.columns(m.points), photos.columns([m.left, m.right])])
                                     for m in models])
        self.mcols = par["model"].columns([m.id for m in models])
        self.cols = np.concatenate([np.repeat(self.mcols, self.counts, axis=0), self.tcols], axis=1)
        self.obs = np.concatenate(observed)
        self.eye = np.broadcast_to(np.eye(3), (len(self.obs), 3, 3)).copy()
        self.S = np.broadcast_to(sigma2 * np.eye(3), (len(self.obs), 3, 3)).copy()

    def linearise(self, u: np.ndarray) -> list[Batch]:
        m = self.mcols
        (T_ao,), (B,) = self.kernels.evaluate_segments(
            self.kernel, (("T", ("P_H", "angles", "t", "P_G")),), self.counts,
            P_H=u[m[:, :3]], angles=u[m[:, 3:6]], t=u[m[:, 6]], P_G=u[self.tcols])
        W = self.obs - T_ao
        return [Batch(self.cols[a:b], -B[a:b], W[a:b], self.eye[a:b], self.S[a:b])
                for a, b in zip(self.first[:-1], self.first[1:])]


@dataclass(frozen=True)
class Details:
    """The classical method's system as last factored (covariances.json propagates its photos'
    exterior orientation through it)."""

    gh: GaussHelmert
    batches: list


SIGMA0_NOTE = "a-posteriori sigma of a model coordinate divided by sigma_mm (model units: about mm at photo scale)"


def solve(prob: Problem) -> Adjusted:
    block, models, start, kernels = prob.block, prob.models, prob.start, prob.kernels
    angles = block.options.angles
    f = block.camera.f_mm
    sigma2 = block.camera.sigma_mm**2
    par = Parameters()
    model_col = par.add("model", [m.id for m in models], ("X_H", "Y_H", "Z_H") + ANGLE_NAMES[angles] + ("t",)).col
    point_col = par.add("point", dict.fromkeys(p for m in models for p in m.points), ("X", "Y", "Z")).col
    photo_col = par.add("photo", dict.fromkeys(p for m in models for p in (m.left, m.right)), ("X_S", "Y_S", "Z_S")).col
    n_unknown = par.n
    u = np.zeros(n_unknown)
    for m in models:
        c = model_col[m.id]
        u[c:c + 3] = start.P_H[m.id]
        (a,) = kernels.values(f"angles_from_rotation_{angles}", M=start.M0[m.id][None])
        u[c + 3:c + 6] = a[0]
        u[c + 6] = start.t[m.id]
    for p, c in point_col.items():
        u[c:c + 3] = start.points[p]
    for p, c in photo_col.items():
        u[c:c + 3] = start.centres[p]
    coords = ModelCoordinates(models, par, f, angles, sigma2, kernels)
    groups = [coords, ControlGroup(block.control(), par["point"]), DistanceGroup(block.distances, par["point"])]
    counts, mcols = coords.counts, coords.mcols

    lin = Linearisation(groups, u)
    # the projection centres, like the points, are three unknowns each that only their own
    # conditions (and the model's elements) involve: both are eliminated as clusters
    # a distance joins two points: those stay in the reduced system (as in the bundle)
    joined = {p for d in block.distances for p in (d.a, d.b)}
    gh = GaussHelmert(lin.first, n_unknown, points=[c for p, c in point_col.items() if p not in joined]
                      + list(photo_col.values()))
    if gh.redundancy < 0:
        raise AdjustmentError("too little control for the datum")
    point_cols = np.array([c + k for c in point_col.values() for k in range(3)])
    seg = np.repeat(np.arange(len(models)), counts)
    bs = omega = sigma0 = None

    def step() -> Step:
        nonlocal u, bs, omega, sigma0
        bs = lin.at(u)
        du, Ks, omega = gh.step(bs)
        u = u + du
        (M0,), _ = kernels.evaluate_segments(f"rotation_{angles}", (), np.ones(len(models)), angles=u[mcols[:, 3:6]])
        v = np.concatenate([gh.corrections(b, K) for b, K in zip(bs, Ks[:len(models)])])
        resid = np.einsum("nij,nj->ni", M0[seg], v) / u[mcols[:, 6]][seg][:, None]  # model-coordinate residuals in m
        sigma0 = float(np.sqrt(omega / gh.redundancy)) if gh.redundancy else float("nan")
        M = tuple(float(x) for x in np.sqrt(np.mean(resid ** 2, axis=0)))
        return Step(u[point_cols].reshape(-1, 3), float(np.abs(du[point_cols]).max()), sigma0, M)

    out = iterate(step, u[point_cols], block.options.max_iterations, block.options.tolerance_m, prob.log)

    groups = par.blocks(("point",)) | par.blocks(("photo",)) | par.blocks(("model",))
    want_full = wants_full(n_unknown, prob.full_correlation)
    blocks, full_q, _ = gh.cofactors(bs, groups, want_full, set())
    s2 = sigma0**2 if np.isfinite(sigma0) else 1.0
    cov = {k: s2 * b for k, b in blocks.items()}
    corr = correlation(full_q)
    labels = par.labels()
    photos = exterior_from_models(block, models, {m.id: u[model_col[m.id] + 3:model_col[m.id] + 6] for m in models},
                                  {p: u[c:c + 3].copy() for p, c in photo_col.items()},
                                  {p: cov[("photo", p)] for p in photo_col}, kernels)
    elements = {m.id: ModelElements(u[model_col[m.id]:model_col[m.id] + 7].copy(),
                                    np.sqrt(np.diag(cov[("model", m.id)]))) for m in models}
    return Adjusted(method="classical", points={p: u[c:c + 3].copy() for p, c in point_col.items()},
                    point_cov={p: cov[("point", p)] for p in point_col}, photos=photos, models=elements, residuals=[],
                    sigma0=sigma0, redundancy=gh.redundancy, n_conditions=gh.n_cond, n_unknowns=n_unknown,
                    history=out.history, converged=out.converged, omega=omega, correlation=corr, labels=labels,
                    sigma0_note=SIGMA0_NOTE, point_cofactor={p: blocks[("point", p)] for p in point_col},
                    details=Details(gh, bs))


METHOD = Method("classical", "classical independent-model adjustment (model coordinates as measurements)", solve)
