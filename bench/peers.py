"""The peers of phototri's bundle method in bench/adjust.py: the same least-squares problem
(collinearity of every image observation, fixed control held, the interior orientation
held) handed to scipy.optimize.least_squares and to COLMAP's bundle adjuster (pycolmap).

`bundle_problem` rebuilds what runtime/methods/bundle.py adjusts from the same inputs -- the
same observations, the same starting values (photos from the models, points from
runtime/models/start.py), the same control -- as flat arrays; `scipy_bundle` and
`colmap_bundle` solve it and return the adjusted ground coordinates. Bench-only (scipy
and pycolmap are the bench extra, never runtime dependencies).

The ground frame is shifted by a whole-metre offset before the peers see it (UTM
coordinates of ~5e6 m cost a float64 peer seven digits); the offset is added back to
every point returned, so the coordinates compare with phototri's directly.
"""

from __future__ import annotations

import time
from dataclasses import dataclass

import numpy as np


@dataclass
class BundleProblem:
    angles: str                 # aok | opk
    interior: np.ndarray        # f, x0, y0 [mm]
    offset: np.ndarray          # subtracted from every ground coordinate below
    photos: list[str]
    centres: np.ndarray         # (n_photo, 3) start, offset frame
    rot: np.ndarray             # (n_photo, 3) start angles
    points: list[str]
    xyz: np.ndarray             # (n_point, 3) start, offset frame; fixed coordinates at their control value
    fixed: np.ndarray           # (n_point, 3) bool: the coordinate is fixed control (variance 0)
    weighted: list[tuple[int, int, float, float]]  # point index, axis, value (offset frame), sigma [m]
    obs_photo: np.ndarray       # (n_obs,) photo index
    obs_point: np.ndarray       # (n_obs,) point index
    xy: np.ndarray              # (n_obs, 2) measured image coordinates [mm]
    whiten: np.ndarray          # (n_obs, 2, 2) L^-1 with L L^T the observation's covariance
    uniform_sigma: float | None  # the common sigma [mm] if every observation has it (uncorrelated), else None

    @property
    def height_only(self) -> np.ndarray:
        """Indices of the points of which only Z is fixed (X, Y free)."""
        return np.flatnonzero(self.fixed[:, 2] & ~self.fixed[:, 0] & ~self.fixed[:, 1])


def bundle_problem(block, models, start, kernels) -> BundleProblem:
    """The bundle method's problem as runtime/methods/bundle.py sets it up (same selection of
    observations and the same starting values), in flat arrays."""
    from phototri.runtime.methods.bundle import starts

    angles = block.options.angles
    cam = block.camera
    control = block.control()
    fixed_pts, centres, points, photo_angles, use, _ = starts(block, models, start, kernels)
    photos = sorted({o.photo for o in use})
    pts = sorted({o.point for o in use})
    offset = np.round(np.mean([points[p] for p in pts], axis=0))
    xyz = np.array([points[p] for p in pts], float) - offset
    fixed = np.zeros((len(pts), 3), bool)
    weighted = []
    for i, p in enumerate(pts):
        g = control.get(p)
        if g is None:
            continue
        for axis, value in enumerate(g.xyz):
            if value is None:
                continue
            sigma = g.sigma_z if axis == 2 else g.sigma_xy
            if sigma == 0:
                fixed[i, axis] = True
                xyz[i, axis] = value - offset[axis]
            else:
                weighted.append((i, axis, value - offset[axis], sigma))
    ph_i, pt_i = {p: i for i, p in enumerate(photos)}, {p: i for i, p in enumerate(pts)}
    cov = np.array([[[o.sx**2, o.rho * o.sx * o.sy], [o.rho * o.sx * o.sy, o.sy**2]] for o in use])
    sig = {(o.sx, o.sy, o.rho) for o in use}
    uniform = next(iter(sig))[0] if len(sig) == 1 and next(iter(sig))[2] == 0 and \
        next(iter(sig))[0] == next(iter(sig))[1] else None
    return BundleProblem(angles, np.array([cam.f_mm, cam.x0_mm, cam.y0_mm]), offset, photos,
                         np.array([centres[p] for p in photos]) - offset, np.array([photo_angles[p] for p in photos]),
                         pts, xyz, fixed, weighted, np.array([ph_i[o.photo] for o in use]),
                         np.array([pt_i[o.point] for o in use]), np.array([[o.x, o.y] for o in use]),
                         np.linalg.inv(np.linalg.cholesky(cov)), uniform)


def _rotation(angles: str, a: np.ndarray) -> np.ndarray:
    from phototri.generated.python import rotation
    return getattr(rotation, f"rotation_{angles}")(a)[0]


def scipy_bundle(pb: BundleProblem, analytic: bool = False, tol: float = 1e-8, lsmr_tol: float = 1e-10) -> tuple[dict, dict]:
    """scipy.optimize.least_squares, method 'trf', on the whitened collinearity residuals
    (and the weighted control's): with `jac_sparsity` (finite differences grouped by the
    sparsity, the usual way) or, `analytic`, the generated kernel's Jacobian as a sparse
    matrix. Fixed control coordinates are not unknowns."""
    import scipy.sparse as sp
    from phototri.generated.python import collinearity
    from scipy.optimize import least_squares

    t0 = time.perf_counter()
    kernel = getattr(collinearity, f"collinearity_{pb.angles}")
    n_ph, n_obs = len(pb.photos), len(pb.xy)
    free = np.flatnonzero(~pb.fixed.ravel())            # flat indices into xyz of the free coordinates
    col_of = np.full(pb.xyz.size, -1)
    col_of[free] = 6 * n_ph + np.arange(len(free))
    f, x0, y0 = pb.interior
    W = pb.whiten
    wi = np.array([i for i, _, _, _ in pb.weighted], int)
    wa = np.array([a for _, a, _, _ in pb.weighted], int)
    wv = np.array([v for _, _, v, _ in pb.weighted])
    ws = np.array([s for _, _, _, s in pb.weighted])

    def unpack(x):
        ext = x[:6 * n_ph].reshape(n_ph, 6)
        P = pb.xyz.copy().ravel()
        P[free] = x[6 * n_ph:]
        return ext, P.reshape(-1, 3)

    def fun(x):
        ext, P = unpack(x)
        M = _rotation(pb.angles, ext[:, 3:])[pb.obs_photo]
        uvw = np.einsum("nji,nj->ni", M, P[pb.obs_point] - ext[pb.obs_photo, :3])   # M^T (P_G - P_S)
        pred = np.column_stack([x0 - f * uvw[:, 0] / uvw[:, 2], y0 - f * uvw[:, 1] / uvw[:, 2]])
        r = np.einsum("nij,nj->ni", W, pred - pb.xy).ravel()
        if len(wi):
            r = np.concatenate([r, (P[wi, wa] - wv) / ws])
        return r

    # the structure: 2 rows per observation on its photo's 6 and its point's free coordinates
    rows, cols = [], []
    pcols = col_of.reshape(-1, 3)[pb.obs_point]                          # (n_obs, 3), -1 where fixed
    ecols = 6 * pb.obs_photo[:, None] + np.arange(6)
    allc = np.hstack([ecols, pcols])                                       # (n_obs, 9)
    for k in range(2):
        rows.append(np.repeat(2 * np.arange(n_obs) + k, 9))
        cols.append(allc.ravel())
    rows, cols = np.concatenate(rows), np.concatenate(cols)
    keep = cols >= 0
    n_res = 2 * n_obs + len(wi)
    wrows = 2 * n_obs + np.arange(len(wi))
    wcols = col_of[3 * wi + wa] if len(wi) else np.zeros(0, int)
    rows = np.concatenate([rows[keep], wrows[wcols >= 0]])
    cols = np.concatenate([cols[keep], wcols[wcols >= 0]])
    n_x = 6 * n_ph + len(free)
    sparsity = sp.csr_matrix((np.ones(len(rows)), (rows, cols)), shape=(n_res, n_x))

    def jac(x):
        ext, P = unpack(x)
        _, dG, dE, _ = kernel(P[pb.obs_point], ext[pb.obs_photo, :3], ext[pb.obs_photo, 3:],
                              np.broadcast_to(pb.interior, (n_obs, 3)))
        J = np.einsum("nij,njk->nik", W, np.concatenate([dE, dG], axis=2))   # (n_obs, 2, 9)
        vals = np.concatenate([J[:, 0, :].ravel(), J[:, 1, :].ravel()])[keep]
        vals = np.concatenate([vals, (1.0 / ws)[wcols >= 0]])
        return sp.csr_matrix((vals, (rows, cols)), shape=(n_res, n_x))

    x_start = np.concatenate([np.hstack([pb.centres, pb.rot]).ravel(), pb.xyz.ravel()[free]])
    t_setup = time.perf_counter() - t0
    kw = dict(jac=jac) if analytic else dict(jac_sparsity=sparsity)
    # x_scale "jac" as in scipy's bundle-adjustment example; LSMR's own tolerances (1e-6
    # by default) tightened, else its inexact steps stop 0.3 mm short on the 4-model block
    sol = least_squares(fun, x_start, method="trf", x_scale="jac", ftol=tol, xtol=tol, gtol=tol,
                           tr_solver="lsmr", tr_options={"atol": lsmr_tol, "btol": lsmr_tol}, **kw)
    _, P = unpack(sol.x)
    out = {p: P[i] + pb.offset for i, p in enumerate(pb.points)}
    dof = n_res - n_x
    info = {"setup_s": t_setup, "solve_s": time.perf_counter() - t0 - t_setup, "success": bool(sol.success),
            "nfev": int(sol.nfev), "njev": int(sol.njev or 0), "status": int(sol.status),
            "sigma0": float(np.sqrt(2 * sol.cost / dof)) if dof > 0 else float("nan")}
    return out, info


# COLMAP's camera: pixels of PIXEL_MM, y down, z forward. phototri's camera frame has z
# pointing away from the scene (the image plane at z = -f), so COLMAP's axes are
# phototri's with y and z reversed: X_colmap = D M^T (P - S), D = diag(1, -1, -1).
# Then u = s (x - x0) + c, v = s (y0 - y) + c for an image point (x, y) [mm], s = 1/PIXEL_MM.
PIXEL_MM = 0.01
FRAME_PX = 23000           # a 230 mm frame
D = np.diag([1.0, -1.0, -1.0])
# Height-only control (Z fixed, X and Y free) has no counterpart in COLMAP's config: a
# point is constant or free. It is held by a virtual camera per such point, fixed, level
# with the point at HEIGHT_DEPTH_M from it and looking along -X: its v residual is
# HEIGHT_FY_PX dZ / HEIGHT_DEPTH_M (weight ~1e5 that of a photo observation on the
# ground, i.e. Z held to ~10 um), its u residual scaled by a negligible focal length so
# X and Y stay free.
HEIGHT_DEPTH_M = 1000.0
HEIGHT_FY_PX = 5e7
HEIGHT_FX_PX = 1e-6


def to_colmap_uv(pb: BundleProblem, xy: np.ndarray) -> np.ndarray:
    s = 1.0 / PIXEL_MM
    return np.column_stack([s * (xy[:, 0] - pb.interior[1]) + FRAME_PX / 2,
                            s * (pb.interior[2] - xy[:, 1]) + FRAME_PX / 2])


def colmap_bundle(pb: BundleProblem, tol: float = 1e-12, threads: int = -1) -> tuple[dict, dict]:
    """COLMAP's (Ceres) bundle adjuster on the same block: one PINHOLE camera with f and the
    principal point held, fixed control as constant points, height-only control by the
    virtual cameras above. Weighted control or unequal image sigmas have no counterpart
    (COLMAP weights every observation alike): refused."""
    import pycolmap

    if pb.weighted:
        raise ValueError("weighted control has no counterpart in COLMAP's bundle adjuster")
    if pb.uniform_sigma is None:
        raise ValueError("COLMAP weighs every observation alike: the block's image sigmas differ")
    t0 = time.perf_counter()
    s = 1.0 / PIXEL_MM
    f = pb.interior[0] * s
    rec = pycolmap.Reconstruction()
    cam = pycolmap.Camera(camera_id=1, model="PINHOLE", width=FRAME_PX, height=FRAME_PX,
                          params=[f, f, FRAME_PX / 2, FRAME_PX / 2])
    rec.add_camera(cam)
    rig = pycolmap.Rig(rig_id=1)
    rig.add_ref_sensor(cam.sensor_id)
    rec.add_rig(rig)
    M = _rotation(pb.angles, pb.rot)
    uv = to_colmap_uv(pb, pb.xy)
    order = np.argsort(pb.obs_photo, kind="stable")
    bounds = np.searchsorted(pb.obs_photo[order], np.arange(len(pb.photos) + 1))
    tracks = [pycolmap.Track() for _ in pb.points]
    for i in range(len(pb.photos)):
        idx = order[bounds[i]:bounds[i + 1]]
        R = D @ M[i].T
        image = pycolmap.Image(name=pb.photos[i], keypoints=uv[idx], camera_id=1, image_id=i + 1)
        frame = pycolmap.Frame(frame_id=i + 1, rig_id=1)
        frame.add_data_id(image.data_id)
        frame.rig_from_world = pycolmap.Rigid3d(pycolmap.Rotation3d(R), -R @ pb.centres[i])
        image.frame_id = i + 1
        rec.add_frame(frame)
        rec.add_image(image)
        rec.register_frame(i + 1)
        for k, j in enumerate(pb.obs_point[idx]):
            tracks[j].add_element(i + 1, k)
    heights = pb.height_only
    partly = pb.fixed.any(axis=1) & ~pb.fixed.all(axis=1)
    partly[heights] = False
    if partly.any():  # COLMAP would leave such a point free where phototri holds it
        raise ValueError("COLMAP peer: control fixed in X and Y only (or one of them) has no counterpart here")
    if len(heights):
        hcam = pycolmap.Camera(camera_id=2, model="PINHOLE", width=FRAME_PX, height=FRAME_PX,
                               params=[HEIGHT_FX_PX, HEIGHT_FY_PX, FRAME_PX / 2, FRAME_PX / 2])
        rec.add_camera(hcam)
        hrig = pycolmap.Rig(rig_id=2)
        hrig.add_ref_sensor(hcam.sensor_id)
        rec.add_rig(hrig)
        # camera x = world Y, camera y (down) = -Z, camera z (forward) = -X
        R = np.array([[0.0, 1.0, 0.0], [0.0, 0.0, -1.0], [-1.0, 0.0, 0.0]])
        for k, j in enumerate(heights):
            iid = len(pb.photos) + 1 + k
            centre = pb.xyz[j] + np.array([HEIGHT_DEPTH_M, 0.0, 0.0])
            image = pycolmap.Image(name=f"height {pb.points[j]}", keypoints=np.array([[FRAME_PX / 2, FRAME_PX / 2]]),
                                   camera_id=2, image_id=iid)
            frame = pycolmap.Frame(frame_id=iid, rig_id=2)
            frame.add_data_id(image.data_id)
            frame.rig_from_world = pycolmap.Rigid3d(pycolmap.Rotation3d(R), -R @ centre)
            image.frame_id = iid
            rec.add_frame(frame)
            rec.add_image(image)
            rec.register_frame(iid)
            tracks[j].add_element(iid, 0)
    pid = [rec.add_point3D(pb.xyz[j], tracks[j]) for j in range(len(pb.points))]
    config = pycolmap.BundleAdjustmentConfig()
    for iid in rec.reg_image_ids():
        config.add_image(iid)
    config.set_constant_cam_intrinsics(1)
    if len(heights):
        config.set_constant_cam_intrinsics(2)
        for k in range(len(heights)):
            config.set_constant_rig_from_world_pose(len(pb.photos) + 1 + k)
    for j in np.flatnonzero(pb.fixed.all(axis=1)):
        config.add_constant_point(pid[j])
    opts = pycolmap.BundleAdjustmentOptions()
    opts.refine_focal_length = False
    opts.refine_principal_point = False
    opts.refine_extra_params = False
    opts.print_summary = False
    so = opts.ceres.solver_options
    so.function_tolerance = tol
    so.gradient_tolerance = tol
    so.parameter_tolerance = tol
    so.max_num_iterations = 200
    so.num_threads = threads
    t_setup = time.perf_counter() - t0
    ba = pycolmap.create_default_bundle_adjuster(opts, config, rec)
    summary = ba.solve()
    t_solve = time.perf_counter() - t0 - t_setup
    out = {p: np.asarray(rec.point3D(pid[j]).xyz) + pb.offset for j, p in enumerate(pb.points)}
    cs = summary.ceres_summary
    # sigma0 as phototri's: the photo observations only (each virtual camera adds 2 residuals, ~0 cost),
    # in units of the a-priori sigma
    n_res = 2 * len(pb.xy)
    dof = n_res - 6 * len(pb.photos) - int((~pb.fixed).sum())
    sigma_px = pb.uniform_sigma / PIXEL_MM
    info = {"setup_s": t_setup, "solve_s": t_solve, "converged": "CONVERGENCE" in str(cs.termination_type),
            "message": cs.message, "iterations": int(cs.num_successful_steps + cs.num_unsuccessful_steps),
            "linear_solver": str(cs.linear_solver_type_used).split(".")[-1], "threads": int(cs.num_threads_used),
            "sigma0": float(np.sqrt(2 * cs.final_cost / dof)) / sigma_px if dof > 0 else float("nan")}
    return out, info
