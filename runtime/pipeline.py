"""From a block to an adjusted block, by any method.

Common to every method: the models' measurements, their relative orientation (with the
image corrections of [ground]), model formation (eqs 13-15) and starting values from
the models. Then the chosen method adjusts (runtime/<method>.py, each returning a
result.Adjusted), and the block's check points and the mirrored-frame test are judged
the same way for all.
"""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from . import accuracy as acc_mod
# every method's module at import, not at dispatch: run()'s timings["adjustment"] should hold
# the adjustment, not the compilation of its module (2 ms for bundle.py without a .pyc, as
# under PYTHONDONTWRITEBYTECODE), the way developed's is already imported here
from . import bundle, classical, geometry, polynomial, reliability, rigorous
from .block import Block, to_input_axes
from .corrections import correct
from .developed import AdjustmentError, adjust
from .kernels import Kernels
from .models import StereoModel, build_models, model_points, orient_models
from .result import Adjusted, ModelElements, PhotoOrientation, Residual
from .start import Start, starting_values
from .stats import sigma0_test

ANGLE_NAMES = {"aok": ("alpha", "omega", "kappa"), "opk": ("omega", "phi", "kappa")}
CHECK_FLAG_SIGMAS = 4.0  # a check point's error beyond this many predicted sigmas is flagged
METHODS = ("developed", "classical", "bundle", "polynomial", "rigorous")


@dataclass
class Result:
    block: Block
    method: str
    models: list[StereoModel]
    start: Start
    adjusted: Adjusted
    check: dict
    chi2: dict
    flying_height: float
    warnings: list[str]
    timings: dict[str, float] = field(default_factory=dict)
    reliability: dict = field(default_factory=dict)   # what --snoop / --robust removed or down-weighted
    geometry: dict = field(default_factory=dict)      # conditioning of the unknowns (runtime/geometry.py)

    @property
    def angle_names(self):
        return ANGLE_NAMES[self.block.options.angles]

    @property
    def points(self):
        return self.adjusted.points

    @property
    def photos(self):
        return self.adjusted.photos


def start_control(block: Block) -> dict[str, np.ndarray]:
    """The control for the starting values: (X, Y, Z) per point, NaN where not given."""
    return {k: np.array(g.xyz, dtype=float) for k, g in block.control().items()}


def prepare(block: Block, kernels: Kernels, log=None, timings=None):
    """Models, their relative orientation and model points, and the starting values."""
    timings = {} if timings is None else timings
    t0 = time.perf_counter()
    models, warnings = build_models(block)
    warnings = list(block.warnings) + warnings
    if block.shared_rows and block.options.shared_rows == "shared":
        raise AdjustmentError(
            "block.toml [options] shared_rows = \"shared\" asks for one measurement serving two models; with the "
            "relative orientation held fixed and the model point on the left ray (eq 14), the right photo's "
            "coordinates move a model point only along the left ray, so a tie point seen on three photos gives six "
            "conditions but five independent corrections: the developed adjustment is degenerate (AQA^T singular). "
            "Use shared_rows = \"copy\" (each model takes its own copy of the row, eq 18)")
    if block.shared_rows and len(block.models) > 1:
        warnings.append("image rows without model_id serve several models: for the independent-model methods each model takes its own copy of such "
                        "a row as its own measurement (eq 18); a row shared between models would make the developed "
                        "adjustment degenerate")
    orient_models(models, block, kernels)
    control = start_control(block)
    if block.options.earth_curvature or block.options.refraction:
        # the corrections need the flying height: take it from a first set of starting values
        T0 = {m.id: model_points(m, m.obs, block.camera.f_mm, kernels)[0] for m in models}
        first = starting_values(models, T0, control)
        z_ground = float(np.mean([x[2] for x in first.points.values()]))
        for m in models:
            for side, photo in ((0, m.left), (2, m.right)):
                m.obs[:, side:side + 2] = correct(m.obs[:, side:side + 2], block.camera.f_mm,
                                                  float(first.centres[photo][2]), z_ground,
                                                  block.options.earth_curvature, block.options.refraction)
        orient_models(models, block, kernels)
    warnings += reliability.orientation_warnings(models)
    for m in models:
        if log:
            log(f"model {m.id}: relative orientation in {m.ro.iterations} iterations, "
                f"y-parallax RMS {m.ro.y_parallax_rms_mm * 1000:.1f} um")
    timings["relative_orientation"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    T = {m.id: model_points(m, m.obs, block.camera.f_mm, kernels)[0] for m in models}
    timings["model_formation"] = time.perf_counter() - t0
    warnings += geometry.ray_warnings(models, T, block.camera.f_mm)
    t0 = time.perf_counter()
    start = starting_values(models, T, control)
    timings["starting_values"] = time.perf_counter() - t0
    warnings += start.warnings
    return models, start, warnings


def run(block: Block, method: str = "developed", kernels: Kernels | None = None, log=None,
        full_correlation: bool | None = None, link_rotations: bool = False,
        efficient_triangulation: bool = False) -> Result:
    if method not in METHODS:
        raise ValueError(f"unknown method {method!r} (expected one of {', '.join(METHODS)})")
    kernels = kernels or Kernels()
    timings: dict[str, float] = {}
    models, start, warnings = prepare(block, kernels, log, timings)
    t0 = time.perf_counter()
    if method == "developed":
        adj = developed(block, models, start, kernels, log, full_correlation)
    elif method == "classical":
        adj = classical.solve(block, models, start, kernels, log, full_correlation)
    elif method == "bundle":
        adj = bundle.solve(block, models, start, kernels, log, full_correlation)
    elif method == "rigorous":
        adj = rigorous.solve(block, models, start, kernels, log, full_correlation, link_rotations,
                             efficient_triangulation)
    else:
        adj = polynomial.solve(block, models, start, kernels, log)
    timings["adjustment"] = time.perf_counter() - t0
    warnings += adj.warnings
    if not adj.converged:
        weak = [w for w in warnings if geometry.WEAK_RAYS in w]
        raise AdjustmentError(f"the adjustment did not converge in {block.options.max_iterations} iterations "
                              "(options.max_iterations)" + (f"; weak geometry: {weak[0]}" if weak else ""))
    z_centres = np.mean([ph.centre[2] for ph in adj.photos.values()])
    z_ground = np.mean([x[2] for x in adj.points.values()])
    if z_centres < z_ground:
        raise AdjustmentError(f"the projection centres come out below the terrain (mean Z {z_centres:.1f} m against "
                              f"{z_ground:.1f} m): a mirrored solution. Are the ground axes right? block.toml [ground] "
                              f"axes = \"{block.options.axes}\" (the other choice: "
                              f"\"{'east-north-up' if block.options.axes == 'north-east-up' else 'north-east-up'}\")")
    H = float(z_centres - z_ground)
    check = check_points(block, adj, H)
    weak, conditioning = geometry.conditioning_warnings(adj)
    warnings += weak
    return Result(block, method, models, start, adj, check, sigma0_test(adj.sigma0, adj.redundancy), H,
                  warnings, timings, geometry=conditioning)


def developed(block, models, start, kernels, log, full_correlation) -> Adjusted:
    """The paper's developed method (runtime/developed.py) and its accuracy estimate."""
    sol = adjust(block, models, start, kernels, log=log)
    angle_names = ANGLE_NAMES[block.options.angles]
    acc = acc_mod.estimate(sol, models, kernels, block.camera.f_mm, angle_names, full_correlation)
    lay = sol.layout
    elements = {}
    for m in models:
        cols = lay.model_columns(m)
        elements[m.id] = ModelElements(sol.u[cols].copy(), np.sqrt(np.diag(acc.model_cov[m.id])))
    residuals = []
    # Pope's tau-test (runtime/reliability.py): the residuals are tested against sigma0_hat
    scale = sol.sigma0 if np.isfinite(sol.sigma0) and sol.sigma0 > 0 else 1.0
    for m in models:
        # a model's sigmas and redundancy numbers at once (per residual: 4e4 small calls at
        # 1600 models)
        v, q = sol.v[m.id], acc.qvv[m.id]
        sv = np.sqrt(np.maximum(q, 0))
        r = np.clip(q / np.diagonal(m.cov, axis1=1, axis2=2), 0.0, 1.0)
        for i, p in enumerate(m.points):
            residuals.append(Residual(m.left, p, m.id, v[i, 0:2], sv[i, 0:2], r[i, 0:2], scale))
            residuals.append(Residual(m.right, p, m.id, v[i, 2:4], sv[i, 2:4], r[i, 2:4], scale))
    return Adjusted(
        "developed", {p: sol.u[c:c + 3].copy() for p, c in lay.point_col.items()}, acc.point_cov,
        exterior_from_models(block, models, {m.id: sol.u[lay.model_col[m.id]:lay.model_col[m.id] + 3] for m in models},
                             {p: sol.u[c:c + 3].copy() for p, c in lay.photo_col.items()}, acc.photo_cov, kernels),
        elements, residuals, sol.sigma0, sol.redundancy, sol.gh.n_cond, lay.n_unknown,
        [{"M_x": it.M[0], "M_y": it.M[1], "M_z": it.M[2], "max_correction_m": it.max_du, "sigma0": it.sigma0}
         for it in sol.iterations],
        sol.converged, sol.omega, acc.correlation, acc.labels, details=sol, point_cofactor=acc.point_cofactor,
        outlier_test="tau")


def exterior_from_models(block, models, model_angles, centres, centre_cov, kernels,
                         right_rotations=None) -> dict[str, PhotoOrientation]:
    """Each photo's rotation from every model it is in: M = M0 (left photo) or M0 M_R (right);
    M_R from the models' relative orientation unless given per model."""
    angles = block.options.angles
    est: dict[str, dict[str, np.ndarray]] = {}
    if models:
        # every model's M0 in one call, then every photo's rotation (left M0, right M0 M_R) in
        # another: three kernel calls a model took about 30 ms of the 400-model developed
        # method's adjustment (profiled)
        one = np.ones(len(models), dtype=np.int64)
        (M0,), _ = kernels.evaluate_segments(f"rotation_{angles}", (), one,
                                             angles=np.array([model_angles[m.id] for m in models], dtype=float))
        MR = np.stack([right_rotations[m.id] if right_rotations else m.ro.M_right for m in models])
        M = np.stack([M0, M0 @ MR], axis=1).reshape(-1, 3, 3)  # (left, right) of each model in turn
        (a,), _ = kernels.evaluate_segments(f"angles_from_rotation_{angles}", (), np.ones(len(M), dtype=np.int64), M=M)
        for i, m in enumerate(models):
            est.setdefault(m.left, {})[m.id] = a[2 * i]
            est.setdefault(m.right, {})[m.id] = a[2 * i + 1]
    out = {}
    for p, centre in centres.items():
        e = est[p]
        vals = list(e.values())
        A = np.array(vals)
        # the largest difference of two models' angles for the photo, each wrapped to (-pi, pi]
        diff = float(np.abs(np.angle(np.exp(1j * (A[:, None] - A[None, :])))).max())
        out[p] = PhotoOrientation(p, centre, centre_cov[p], vals[0], e, diff)
    return out


def check_points(block: Block, adj: Adjusted, H: float) -> dict:
    rows = []
    for pid, g in sorted(block.check().items()):
        if pid not in adj.points:
            continue
        # errors and sigmas in the block's own ground axes
        d = to_input_axes(block.options.axes, adj.points[pid] - np.array(g.xyz))
        cov = adj.point_cov.get(pid)
        s = to_input_axes(block.options.axes, np.sqrt(np.diag(cov))) if cov is not None else np.full(3, np.nan)
        rows.append({"point_id": pid, "d": d, "sigma": s,
                     "flag": bool(np.any(np.abs(d) > CHECK_FLAG_SIGMAS * s)) if cov is not None else False})
    if not rows:
        return {"n": 0, "m_x": None, "m_y": None, "m_z": None, "m_z_over_H": None, "points": rows,
                "sigma": [None, None, None]}
    d = np.array([r["d"] for r in rows])
    s = np.array([r["sigma"] for r in rows])
    m = np.sqrt(np.mean(d**2, axis=0))
    sig = np.sqrt(np.mean(s**2, 0))
    return {"n": len(rows), "m_x": float(m[0]), "m_y": float(m[1]), "m_z": float(m[2]),
            "m_z_over_H": float(m[2] / H), "points": rows,
            "sigma": [float(v) if np.isfinite(v) else None for v in sig]}
