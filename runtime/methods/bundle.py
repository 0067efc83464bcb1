"""The bundle method: collinearity of every image observation (derive/collinearity.py).

Unknowns: every photo's exterior orientation (X_S, Y_S, Z_S, three angles) and every
point's ground coordinates; the interior orientation (f, x0, y0 of block.toml) is held
fixed. Measurements: every row of image_points.csv with its own sigmas and correlation
(a row that carries a model_id is that model's own measurement, so a point measured in
two models of the same photo is two observations), and the control coordinates (fixed or
weighted), on the same Gauss-Helmert engine with A = I:

    x_obs + v - x(P_G, P_S, angles; f, x0, y0) = 0.

Starting values come from the independent models (runtime/models/start.py): a photo's centre
and rotation from the models it belongs to, a point's from the models it is measured in;
what no model reaches (a single photo of a neighbouring strip, a point seen on photos that
share no model) by forward intersection and space resection, alternately, until nothing more
can be placed (runtime/models/intersection.py). Every observation of a point on two placed
photos at least, or of a control point on one, is used; the rest is listed with its reason
(Adjusted.details: the Placement).
"""

from __future__ import annotations

from operator import attrgetter

import numpy as np

from ...generated.python import ANGLE_NAMES
from ..errors import AdjustmentError
from ..io.block import covariances_of
from ..models.intersection import Placement, place
from ..solve.distances import DistanceGroup
from ..solve.gauss_helmert import Batch, GaussHelmert, correlation, wants_full
from ..solve.groups import ControlGroup, Linearisation, ParameterGroup, Parameters, Pose
from ..solve.iteration import Quantity, Step, iterate
from . import calibration
from .interface import Method, Problem
from .result import Adjusted, PhotoOrientation, Residuals, Solved


def coverage(block, models, start, kernels) -> Placement:
    """Every photo and point the bundle can reach, with starting values: the photos and
    points of the models, the control points with X, Y and Z at their given coordinates,
    and from these the rest by forward intersection and space resection, alternately
    (runtime/models/intersection.py); the image observations used and those left out."""
    cam = block.camera
    control = block.control()
    rot: dict[str, np.ndarray] = {}
    for m in models:
        for photo, R in ((m.left, np.eye(3)), (m.right, m.ro.M_right)):
            rot.setdefault(photo, start.M0[m.id] @ R)
    points = dict(start.points)
    for p, g in control.items():
        if None not in g.xyz:
            points.setdefault(p, np.array(g.xyz, dtype=float))
    centres = {ph: c for ph, c in start.centres.items() if ph in rot}
    return place(block.observations, cam.f_mm, cam.x0_mm, cam.y0_mm, centres, rot, points, control,
                 block.options.angles, kernels)


def starts(block, models, start, kernels):
    """What the bundle adjusts and from where (coverage()): the fixed control points, the
    starting centres, points and angles of the photos, the image observations used and the
    warnings for the photos left out. bench/peers.py poses its peers' problem from the same
    selection."""
    control = block.control()
    fixed = {p for p, g in control.items() if None not in g.xyz and g.sigma_xy == 0 and g.sigma_z == 0}
    c = coverage(block, models, start, kernels)
    return fixed, c.centres, c.points, c.angles, c.used, c.warnings


class ImageGroup:
    """The image observations of the bundle: collinearity (derive/collinearity.py) of every
    observation with its own sigmas and correlation, x_obs + v - x(P_G, P_S, angles; f, x0,
    y0) = 0 with A = I, over the photo group (X_S, Y_S, Z_S, angles) and the point group;
    the interior orientation held fixed. Stacked photo by photo, so that the linearisation
    is one kernel call and one Batch."""

    def __init__(self, observations, photos: ParameterGroup, points: ParameterGroup, angles: str,
                 interior: np.ndarray, kernels):
        observations = list(observations)
        names = [o.photo for o in observations]
        order = sorted(set(names))
        at = {ph: i for i, ph in enumerate(order)}
        of_photo = np.fromiter(map(at.__getitem__, names), np.int64, len(names))
        ordered = bool(np.all(of_photo[1:] >= of_photo[:-1]))   # image_points.csv photo by photo
        self.observations = observations if ordered else \
            [observations[i] for i in np.argsort(of_photo, kind="stable").tolist()]
        self.counts = np.bincount(of_photo, minlength=len(order))
        obs = self.observations
        first = np.fromiter(map(points.col.__getitem__, map(attrgetter("point"), obs)), np.int64, len(obs))
        self.point_cols = first[:, None] + np.arange(3)
        self.photo_cols = photos.columns(order)
        self.cols = np.concatenate([np.repeat(self.photo_cols, self.counts, axis=0), self.point_cols], axis=1)
        # a list of floats a field: numpy reads them faster than one tuple an observation
        self.xy = np.array([[o.x for o in obs], [o.y for o in obs]], dtype=float).T.copy()
        self.cov = covariances_of(np.array([[o.sx for o in obs], [o.sy for o in obs], [o.rho for o in obs]], dtype=float).T)
        self.eye = np.zeros((len(self.xy), 2, 2))
        self.eye[:, 0, 0] = self.eye[:, 1, 1] = 1.0
        self.kernel, self.interior, self.kernels = f"collinearity_{angles}", interior, kernels

    def linearise(self, u: np.ndarray) -> list[Batch]:
        (pred,), (J,) = self.kernels.evaluate_segments(
            self.kernel, (("xy", ("P_S", "angles", "P_G")),), self.counts, P_G=u[self.point_cols],
            P_S=u[self.photo_cols[:, :3]], angles=u[self.photo_cols[:, 3:6]], interior=self.interior)
        # Q = A S A^T with A = I: the covariance itself, the same every iteration
        return [Batch(self.cols, -J, self.xy - pred, self.eye, self.cov, self.cov)]


def solve(prob: Problem) -> Adjusted:
    block, models, start, kernels = prob.block, prob.models, prob.start, prob.kernels
    angles = block.options.angles
    cam = block.camera
    cover = coverage(block, models, start, kernels)
    centres, points, photo_angles, use, warnings = cover.centres, cover.points, cover.angles, cover.used, cover.warnings
    if cover.excluded:
        warnings = warnings + [f"{len(cover.excluded)} image observations are left out of the bundle, each with its "
                               "reason in report.md (Observations left out) and report.json (excluded)"]
    par = Parameters()
    photo_g = par.add("photo", sorted({o.photo for o in use}), ("X_S", "Y_S", "Z_S") + ANGLE_NAMES[angles])
    point_g = par.add("point", sorted({o.point for o in use}), ("X", "Y", "Z"))
    photo_col, point_col, n_unknown = photo_g.col, point_g.col, par.n
    u = np.zeros(n_unknown)
    for photo, c in photo_col.items():
        u[c:c + 3], u[c + 3:c + 6] = centres[photo], photo_angles[photo]
    for p, c in point_col.items():
        u[c:c + 3] = points[p]
    unused = [d for d in block.distances if d.a not in point_col or d.b not in point_col]
    warnings = warnings + [f"distances.csv:{d.line}: the distance {d.a}-{d.b} joins a point left out of the bundle; "
                           "not used" for d in unused]
    cams = calibration.add_cameras(par, block, kernels) if calibration.calibrating(block) else {}
    poses = {ph: Pose(tuple(range(c, c + 3)), tuple(range(c + 3, c + 6)), np.eye(3)) for ph, c in photo_col.items()}
    extras = [e.attach(par, poses, angles, kernels) for e in prob.extra]
    n_unknown = par.n
    u = np.concatenate([u, np.zeros(n_unknown - len(u))])
    calibration.start_values(cams, u)
    for x in extras:
        x.start_values(u)
    if cams:
        # the measurements as read, through their cameras' models (runtime/methods/calibration.py)
        row = {id(o): i for i, o in enumerate(block.observations)}
        images = calibration.CalibratedImageGroup([block.measured[row[id(o)]] for o in use], photo_g, point_g,
                                                  angles, block, cams, kernels)
        groups = [images, ControlGroup(block.control(), point_g), calibration.priors(cams),
                  DistanceGroup(block.distances, point_g)]
        ideal_of = {(o.photo, o.point, o.model): o for o in use}
        stacked = [ideal_of[(o.photo, o.point, o.model)] for o in images.observations]
    else:
        images = ImageGroup(use, photo_g, point_g, angles, np.array([cam.f_mm, cam.x0_mm, cam.y0_mm]), kernels)
        groups = [images, ControlGroup(block.control(), point_g), DistanceGroup(block.distances, point_g)]
        stacked = images.observations
    groups += [g for x in extras for g in x.groups]
    cov_all = images.cov
    image_batches = set(range(len(images.parts))) if cams else {0}

    lin = Linearisation(groups, u)
    undetermined = calibration.determinability(lin.first, par, cams)
    if undetermined:
        raise AdjustmentError(undetermined)
    # a distance joins two points, which the point elimination does not cover: they stay in
    # the reduced system with the photos, so that the other points are still eliminated
    joined = {p for d in block.distances for p in (d.a, d.b)}
    gh = GaussHelmert(lin.first, n_unknown, points=[c for p, c in point_col.items() if p not in joined])
    if gh.redundancy < 0:
        raise AdjustmentError("too little control for the datum")
    point_cols = (np.fromiter(point_col.values(), np.int64, len(point_col))[:, None] + np.arange(3)).ravel()
    bs = omega = sigma0 = v_all = None

    def step() -> Step:
        nonlocal u, bs, omega, sigma0, v_all
        bs = lin.at(u)
        du, Ks, omega = gh.step(bs)
        u = u + du
        sigma0 = float(np.sqrt(omega / gh.redundancy)) if gh.redundancy else float("nan")
        v_all = np.concatenate([gh.corrections(bs[i], Ks[i]) for i in sorted(image_batches)])
        rms = np.sqrt(np.add.reduce(v_all**2, axis=0) / len(v_all))  # np.mean's sum and division
        return Step(u[point_cols].reshape(-1, 3), float(np.abs(du[point_cols]).max()), sigma0,
                    quantities={"image_correction_rms_mm": Quantity("mm", ("x", "y"), tuple(float(x) for x in rms))})

    out = iterate(step, u[point_cols], block.options.max_iterations, block.options.tolerance_m, prob.log)
    want_full = wants_full(n_unknown, prob.full_correlation)
    asked = par.blocks(("point",)) | par.blocks(("photo",)) | calibration.joint_blocks(cams, photo_g)
    for x in extras:
        asked |= x.blocks()
    blocks, full_q, qvv = gh.cofactors(bs, asked, want_full, image_batches)
    s2 = sigma0**2 if np.isfinite(sigma0) else 1.0
    v = v_all  # the corrections of the last iteration's bs and Ks: the adjusted ones
    q_v = np.concatenate([qvv[i] for i in sorted(image_batches)])
    sigma_v = np.sqrt(np.maximum(q_v, 0))
    q_l = np.diagonal(cov_all, axis1=1, axis2=2)
    r = r_measured = np.clip(q_v / q_l, 0.0, 1.0)
    estimates, warnings = [], warnings + []
    if cams:
        # residuals reported in the ideal image coordinates (mm at the reference focal length) like
        # every other method's, and so are the redundancy numbers (pipeline.camera_frame turns
        # them with the residuals); the measurements' own stay with the engine (Solved)
        G = images.ideal_factors(u, cam.f_mm)
        v = np.einsum("nij,nj->ni", G, v)
        sigma_v = np.sqrt(np.einsum("nij,nj->ni", G**2, sigma_v**2))
        r = np.clip(np.einsum("nij,nj->ni", G**2, q_v) / np.einsum("nij,nj->ni", G**2, q_l), 0.0, 1.0)
        estimates = calibration.estimates(cams, u, blocks, s2)
        warnings += calibration.correlation_warnings(cams, blocks, photo_g, angles)
    for x in extras:
        x.finish(u, blocks, s2)
    residuals = Residuals(stacked, v, sigma_v, r)
    photos = {}
    for ph, c in photo_col.items():
        q = s2 * blocks[("photo", ph)]
        photos[ph] = PhotoOrientation(ph, u[c:c + 3].copy(), q[:3, :3], u[c + 3:c + 6].copy(),
                                      angles_sigma=np.sqrt(np.diag(q[3:, 3:])))
    corr = correlation(full_q)
    labels = par.labels()
    # self-calibration: the measurements in the cameras' units over several batches, each residual's
    # batch, row, d ideal / d measured and own redundancy numbers with them
    solved = Solved(gh, bs, 0, dict(point_col), dict(photo_col), *images.rows(), G, r_measured) if cams else \
        Solved(gh, bs, 0, dict(point_col), dict(photo_col))
    return Adjusted(method="bundle", points={p: u[c:c + 3].copy() for p, c in point_col.items()},
                    point_cov={p: s2 * blocks[("point", p)] for p in point_col}, photos=photos, models={},
                    residuals=residuals, sigma0=sigma0, redundancy=gh.redundancy, n_conditions=gh.n_cond,
                    n_unknowns=n_unknown, history=out.history, converged=out.converged, omega=omega, correlation=corr,
                    labels=labels, warnings=warnings, point_cofactor={p: blocks[("point", p)] for p in point_col},
                    calibration=estimates, details=cover, solved=solved)


METHOD = Method("bundle", "bundle adjustment (collinearity)", solve, calibrates=True, extra=True)
