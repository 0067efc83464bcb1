"""The developed method end to end: block -> models -> relative orientation -> model
formation -> starting values -> adjustment -> accuracy -> exterior orientation and
check points. Each step lives in its own module; this one only strings them together
and collects what the reports print."""

from __future__ import annotations

import time
from dataclasses import dataclass, field

import numpy as np

from . import accuracy as acc_mod
from .block import Block, to_input_axes
from .corrections import correct
from .developed import AdjustmentError, Solution, adjust
from .kernels import Kernels
from .models import StereoModel, build_models, model_points, orient_models
from .start import Start, starting_values
from .stats import sigma0_test

ANGLE_NAMES = {"aok": ("alpha", "omega", "kappa"), "opk": ("omega", "phi", "kappa")}
CHECK_FLAG_SIGMAS = 4.0  # a check point's error beyond this many predicted sigmas is flagged


@dataclass
class PhotoOrientation:
    photo: str
    centre: np.ndarray              # internal frame
    centre_cov: np.ndarray
    angles: np.ndarray              # in the block's system, w.r.t. the internal (east, north, up) frame
    estimates: dict[str, np.ndarray]  # angles per model the photo belongs to
    discrepancy: float              # largest difference between those estimates [rad]


@dataclass
class Result:
    block: Block
    models: list[StereoModel]
    start: Start
    solution: Solution
    accuracy: acc_mod.Accuracy
    points: dict[str, np.ndarray]
    photos: dict[str, PhotoOrientation]
    check: dict
    chi2: dict
    flying_height: float
    warnings: list[str]
    timings: dict[str, float] = field(default_factory=dict)

    @property
    def angle_names(self):
        return ANGLE_NAMES[self.block.options.angles]


def run(block: Block, kernels: Kernels | None = None, log=None, full_correlation: bool | None = None) -> Result:
    kernels = kernels or Kernels()
    timings = {}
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
    if block.shared_rows:
        warnings.append("image rows without model_id serve several models: each model takes its own copy of such "
                        "a row as its own measurement (eq 18); a row shared between models would make the developed "
                        "adjustment degenerate")
    orient_models(models, block, kernels)
    if block.options.earth_curvature or block.options.refraction:
        # the corrections need the flying height: take it from a first set of starting values
        T0 = {m.id: model_points(m, m.obs, block.camera.f_mm, kernels)[0] for m in models}
        first = starting_values(models, T0, {k: np.array(g.xyz) for k, g in block.control().items()
                                             if None not in g.xyz})
        z_ground = float(np.mean([x[2] for x in first.points.values()]))
        for m in models:
            for side, photo in ((0, m.left), (2, m.right)):
                m.obs[:, side:side + 2] = correct(m.obs[:, side:side + 2], block.camera.f_mm,
                                                  float(first.centres[photo][2]), z_ground,
                                                  block.options.earth_curvature, block.options.refraction)
        orient_models(models, block, kernels)
    for m in models:
        if log:
            log(f"model {m.id}: relative orientation in {m.ro.iterations} iterations, "
                f"y-parallax RMS {m.ro.y_parallax_rms_mm * 1000:.1f} um")
    timings["relative_orientation"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    T = {m.id: model_points(m, m.obs, block.camera.f_mm, kernels)[0] for m in models}
    timings["model_formation"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    full_control = {k: np.array(g.xyz) for k, g in block.control().items() if None not in g.xyz}
    start = starting_values(models, T, full_control)
    timings["starting_values"] = time.perf_counter() - t0
    t0 = time.perf_counter()
    sol = adjust(block, models, start, kernels, log=log)
    timings["adjustment"] = time.perf_counter() - t0
    if not sol.converged:
        raise AdjustmentError(f"the adjustment did not converge in {block.options.max_iterations} iterations "
                              "(options.max_iterations)")
    t0 = time.perf_counter()
    angle_names = ANGLE_NAMES[block.options.angles]
    accuracy = acc_mod.estimate(sol, models, kernels, block.camera.f_mm, angle_names, full_correlation)
    timings["accuracy"] = time.perf_counter() - t0

    lay = sol.layout
    points = {p: sol.u[c:c + 3].copy() for p, c in lay.point_col.items()}
    photos = _exterior(block, models, sol, accuracy, kernels)
    z_centres = np.mean([ph.centre[2] for ph in photos.values()])
    z_ground = np.mean([x[2] for x in points.values()])
    if z_centres < z_ground:
        raise AdjustmentError(f"the projection centres come out below the terrain (mean Z {z_centres:.1f} m against "
                              f"{z_ground:.1f} m): a mirrored solution. Are the ground axes right? block.toml [ground] "
                              f"axes = \"{block.options.axes}\" (the other choice: "
                              f"\"{'east-north-up' if block.options.axes == 'north-east-up' else 'north-east-up'}\")")
    H = float(z_centres - z_ground)
    check = _check_points(block, points, accuracy, H)
    return Result(block, models, start, sol, accuracy, points, photos, check,
                  sigma0_test(sol.sigma0, sol.redundancy), H, warnings, timings)


def _exterior(block, models, sol, accuracy, kernels) -> dict[str, PhotoOrientation]:
    angles = block.options.angles
    lay = sol.layout
    est: dict[str, dict[str, np.ndarray]] = {}
    for m in models:
        mc = lay.model_col[m.id]
        (M0,) = kernels.values(f"rotation_{angles}", angles=sol.u[mc:mc + 3][None])[:1]
        M0 = M0[0]
        for photo, R in ((m.left, np.eye(3)), (m.right, m.ro.M_right)):
            (a,) = kernels.values(f"angles_from_rotation_{angles}", M=(M0 @ R)[None])
            est.setdefault(photo, {})[m.id] = a[0]
    out = {}
    for p, c in lay.photo_col.items():
        e = est[p]
        vals = list(e.values())
        diff = max((float(np.abs(np.angle(np.exp(1j * (a - b)))).max()) for a in vals for b in vals), default=0.0)
        out[p] = PhotoOrientation(p, sol.u[c:c + 3].copy(), accuracy.photo_cov[p], vals[0], e, diff)
    return out


def _check_points(block: Block, points, accuracy, H: float) -> dict:
    rows = []
    for pid, g in sorted(block.check().items()):
        if pid not in points:
            continue
        # errors and sigmas in the block's own ground axes
        d = to_input_axes(block.options.axes, points[pid] - np.array(g.xyz))
        s = to_input_axes(block.options.axes, np.sqrt(np.diag(accuracy.point_cov[pid])))
        rows.append({"point_id": pid, "d": d, "sigma": s, "flag": bool(np.any(np.abs(d) > CHECK_FLAG_SIGMAS * s))})
    if not rows:
        return {"n": 0, "m_x": None, "m_y": None, "m_z": None, "m_z_over_H": None, "points": rows,
                "sigma": [None, None, None]}
    d = np.array([r["d"] for r in rows])
    s = np.array([r["sigma"] for r in rows])
    m = np.sqrt(np.mean(d**2, axis=0))
    return {"n": len(rows), "m_x": float(m[0]), "m_y": float(m[1]), "m_z": float(m[2]),
            "m_z_over_H": float(m[2] / H), "points": rows, "sigma": [float(v) for v in np.sqrt(np.mean(s**2, 0))]}
