"""The real UAV block imported from COLMAP: phototri's bundle beside pycolmap's bundle adjuster
on the same problem, timed side by side in one run, with the agreement of the two solutions.

    .venv/bin/python bench/pycolmap_uav.py [--reps 5] [--threads -1] [--tol 1e-12]

The block: tests/colmap_uav.py writes tests/data/uav-block as a COLMAP text model (Metashape's
published calibration as FULL_OPENCV, k4-k6 = 0; the poses in an arbitrary frame) and
OpenDroneMap's gcp_list.txt of the four markers; `phototri import colmap` turns it into a
block. The bench's copy of that block holds the markers fixed (sigma 0: the datum) and sets
`[ground] frame = "grid"`, so that phototri adjusts in the UTM grid's E, N, h as pycolmap does
(the import names EPSG:32639; without `frame = "grid"` phototri would adjust in a local
Cartesian frame, docs/format.md "Map projections").

The same problem in both: the calibration held fixed; every image observation phototri's
bundle uses (bundle.starts(): the tie points and the markers' measurements), each with one
sigma of 1 px (pycolmap: its pixel residuals with the trivial loss, every residual weighted
alike); the four markers fixed (pycolmap: constant 3D points with their observations); the
same starting values: phototri's bundle's own (from the imported block's models and
starting orientations, runtime/models/start.py and bundle.coverage()), handed to pycolmap
as its poses and points. phototri idealises each measurement through the camera model and
carries its 1 px covariance along (runtime/models/camera.py idealise()); pycolmap projects
into the distorted image. The two objectives are the same to first order in the residuals
(0.3 px here), not identically; the table gives the differences of the two solutions and
each one's cost in pycolmap's objective (0.5 sum of squared pixel residuals).

Every solver runs in a fresh process per repetition, interleaved: phototri's child reads
the block and runs pipeline.run(method="bundle"); pycolmap's reads the problem from an .npz
(numpy and pycolmap only), so that its peak memory is its own. Times, both from the same
starting values: to the solution, phototri's adjustment stage (bundle.solve) less the
placement of the starting values (bundle.coverage: pycolmap is handed its result) and less
the accuracy estimate (GaussHelmert.cofactors), against pycolmap's setup (building the
Reconstruction and the config) and solve; with the accuracy estimate, phototri's stage less
the placement against pycolmap's setup, solve and estimate_ba_covariance (the poses' 6 x 6
and the points' 3 x 3 conditional on the poses; phototri's: every photo's 6 x 6, every
point's marginal 3 x 3 and q_vv of every observation). phototri's per-observation Residual
records are made when the report first reads them (methods/result.py Residuals), outside
both. A third child runs phototri with the point elimination of the bordered system forced
(runtime/solve/schur.py) in place of the bundle's normal equations (runtime/solve/normal.py):
the gain of the route the runtime takes, measured in the same run. Medians of --reps; ratio =
pycolmap / phototri (> 1: phototri faster). Memory: each child's peak RSS (VmHWM) during the
adjustment (the peak reset at its start, clear_refs) and its growth over the RSS there; and
the process's peak (phototri's includes reading the block, its models and start). A benchmark
that prints a table; no test asserts a time.
"""

from __future__ import annotations

import argparse
import dataclasses
import importlib.util
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]

D = np.diag([1.0, -1.0, -1.0])   # COLMAP's camera axes are phototri's with y and z reversed (docs/colmap.md)


def rss_mb() -> float:
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def reset_peak() -> float:
    """Restart this process's peak RSS at its current RSS (Linux: clear_refs 5); returns that RSS."""
    with open("/proc/self/clear_refs", "w") as fh:
        fh.write("5")
    return rss_mb()


def peak_mb() -> float:
    """This process's peak RSS since its exec (VmHWM). Not ru_maxrss: Linux carries the
    peak of the forked parent's memory across the exec into it, a floor of the parent's size."""
    with open("/proc/self/status") as fh:
        return next(int(line.split()[1]) for line in fh if line.startswith("VmHWM:")) / 1024


# --- the block ------------------------------------------------------------------------------

def write_block(tmp: Path) -> tuple[Path, Path]:
    """The imported block as the bench adjusts it (markers fixed, the grid frame) and the sparse model."""
    from phototri.runtime import cli

    # the test's converter of the real block into a COLMAP model, loaded by its path (its module
    # name is this script's), in the parent only: the children's memory is their solver's
    spec = importlib.util.spec_from_file_location("tests_colmap_uav", ROOT / "tests" / "colmap_uav.py")
    converter = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(converter)
    sparse, gcp = tmp / "sparse", tmp / "gcp_list.txt"
    converter.write_colmap(sparse)
    converter.write_gcp_list(gcp)
    block = tmp / "block"
    if cli.main(["import", "colmap", str(sparse), "-o", str(block), "--gcp", str(gcp), "--quiet"]) != 0:
        raise SystemExit("phototri import colmap failed")
    toml = (block / "block.toml").read_text()
    toml, n = re.subn(r"^(crs = .*)$", r'\1\nframe = "grid"', toml, flags=re.M)
    assert n == 1, "the imported block.toml names no crs"
    (block / "block.toml").write_text(toml)
    # the import refuses a gcp sigma of 0 (--gcp-sigma must be > 0): the datum is set here
    gp = (block / "ground_points.csv").read_text().splitlines()
    head = gp[0].split(",")
    ix, iz = head.index("sigma_xy"), head.index("sigma_z")
    rows = [r.split(",") for r in gp[1:]]
    for r in rows:
        r[ix] = r[iz] = "0"
    (block / "ground_points.csv").write_text("\n".join([gp[0]] + [",".join(r) for r in rows]) + "\n")
    return block, sparse


def write_problem(block_dir: Path, sparse: Path, out: Path) -> dict:
    """pycolmap's problem from phototri's bundle's own selection and starting values
    (bench/peers.py's route, for a pixel camera): poses in COLMAP's convention, the measured
    pixels, the fixed points, the camera of the sparse model. Returns a summary for the table."""
    import pycolmap

    from phototri.runtime import pipeline
    from phototri.runtime.io import colmap
    from phototri.runtime.io.block import read_block
    from phototri.runtime.kernels.evaluate import Kernels
    from phototri.runtime.methods.bundle import starts
    from phototri.runtime.models.camera import idealise

    kernels = Kernels()
    block = idealise(read_block(block_dir), kernels)
    models, start, _ = pipeline.prepare(block, kernels)
    fixed, centres, points, angles, use, _ = starts(block, models, start, kernels)
    # a fixed point starts where the models put it; phototri's bundle holds it at its control
    # value (a condition), pycolmap keeps a constant point where it is given (bench/peers.py)
    control = block.control()
    points = {p: np.array(control[p].xyz, float) if p in fixed else x for p, x in points.items()}
    photos, pts = sorted({o.photo for o in use}), sorted({o.point for o in use})
    row = {id(o): i for i, o in enumerate(block.observations)}
    measured = [block.measured[row[id(o)]] for o in use]
    sig = {(m.sx, m.sy, m.rho) for m in measured}
    if sig != {(1.0, 1.0, 0.0)}:
        raise SystemExit(f"the imported block's image sigmas are not all 1 px: {sorted(sig)[:3]}")
    theta = block.turns * np.pi / 2
    R, t = [], []
    offset = np.round(np.mean([points[p] for p in pts], axis=0))
    for ph in photos:
        a = np.array(angles[ph], float)
        a[2] -= theta     # the ideal frame's angles back to the camera's (pipeline.camera_frame)
        M = colmap.rotation_of(block.options.angles, a)
        Rc = D @ M.T
        R.append(Rc)
        t.append(-Rc @ (centres[ph] - offset))
    cam = next(iter(pycolmap.Reconstruction(str(sparse)).cameras.values()))
    ph_i, pt_i = {p: i for i, p in enumerate(photos)}, {p: i for i, p in enumerate(pts)}
    np.savez(out, model=cam.model.name, width=cam.width, height=cam.height, params=np.asarray(cam.params),
             photos=np.array(photos), points=np.array(pts), R=np.array(R), t=np.array(t), offset=offset,
             xyz=np.array([points[p] for p in pts]) - offset, fixed=np.array([p in fixed for p in pts]),
             obs_photo=np.array([ph_i[o.photo] for o in use]), obs_point=np.array([pt_i[o.point] for o in use]),
             uv=np.array([(m.x, m.y) for m in measured]))
    imported = {r[0]: np.array(r[1:4], float) for r in
                (line.split(",") for line in (block_dir / "start_orientations.csv").read_text().splitlines()[1:])}
    return {"camera": f"{cam.model.name} {cam.width}x{cam.height}", "photos": len(photos), "points": len(pts),
            "fixed": sorted(p for p in pts if p in fixed), "observations": len(use),
            "unknowns": 6 * len(photos) + 3 * (len(pts) - len(fixed)),
            "start_minus_imported_m": float(max(np.abs(centres[p] - imported[p]).max() for p in photos))}


# --- the children ---------------------------------------------------------------------------

def child_phototri(block_dir: str, out: str, route: str = "default") -> None:
    """route "point": the point elimination of the bordered system forced (runtime/solve/schur.py),
    where the runtime takes the bundle's normal equations (runtime/solve/normal.py)."""
    from phototri.runtime import pipeline
    from phototri.runtime.io.block import read_block
    from phototri.runtime.kernels.evaluate import Kernels
    from phototri.runtime.methods import bundle, registry
    from phototri.runtime.solve import gauss_helmert as GH
    from phototri.runtime.solve import normal

    if route == "point":
        normal.DENSE_CAMERA_VARIABLES = 0

    spent = {"accuracy": 0.0, "placement": 0.0, "solve": 0.0}

    def timed(name, fn):
        def w(*a, **k):
            t = time.perf_counter()
            try:
                return fn(*a, **k)
            finally:
                spent[name] += time.perf_counter() - t
        return w

    memory = {}

    def measured(solve):
        def w(prob):
            memory["process_peak_mb"] = peak_mb()     # so far: the block read, idealised, its models and start
            memory["rss_before_mb"] = reset_peak()
            c0 = time.process_time()
            try:
                return solve(prob)
            finally:
                memory["peak_mb"] = peak_mb()
                memory["cpu"] = time.process_time() - c0
        return w

    m = registry.METHODS["bundle"]
    registry.METHODS["bundle"] = dataclasses.replace(m, solve=measured(m.solve))
    GH.GaussHelmert.cofactors = timed("accuracy", GH.GaussHelmert.cofactors)
    GH.GaussHelmert.solve = timed("solve", GH.GaussHelmert.solve)
    bundle.coverage = timed("placement", bundle.coverage)
    block, kernels = read_block(block_dir), Kernels()
    res = pipeline.run(block, method="bundle", kernels=kernels, full_correlation=False)
    memory["process_peak_mb"] = max(memory["process_peak_mb"], peak_mb())
    rec = {"adjustment": res.timings["adjustment"], **spent, **memory, **phototri_record(res)}
    Path(out).write_text(json.dumps(rec))


def phototri_record(res) -> dict:
    """What the table needs of phototri's result: its figures, and each photo's centre and M."""
    from phototri.runtime.io.colmap import rotation_of

    adj = res.adjusted
    return {"sigma0": adj.sigma0, "cost": adj.omega / 2, "redundancy": adj.redundancy,
            "iterations": len(adj.history), "converged": bool(adj.converged),
            "photos": {p: [*map(float, o.centre), *rotation_of(res.block.options.angles, o.angles).ravel().tolist()]
                       for p, o in adj.photos.items()},
            "points": {p: [float(x) for x in v] for p, v in adj.points.items()}}


def reconstruction(pb, R, t, xyz):
    """A pycolmap.Reconstruction of the problem at the poses (R, t) and points xyz (bench/peers.py's
    rig-and-frame route, pycolmap 4.2.1), and the 3D point ids."""
    import pycolmap

    rec = pycolmap.Reconstruction()
    cam = pycolmap.Camera(camera_id=1, model=str(pb["model"]), width=int(pb["width"]), height=int(pb["height"]),
                          params=pb["params"].tolist())
    rec.add_camera(cam)
    rig = pycolmap.Rig(rig_id=1)
    rig.add_ref_sensor(cam.sensor_id)
    rec.add_rig(rig)
    obs_photo, obs_point, uv = pb["obs_photo"], pb["obs_point"], pb["uv"]
    order = np.argsort(obs_photo, kind="stable")
    bounds = np.searchsorted(obs_photo[order], np.arange(len(pb["photos"]) + 1))
    tracks = [pycolmap.Track() for _ in range(len(xyz))]
    for i, name in enumerate(pb["photos"]):
        idx = order[bounds[i]:bounds[i + 1]]
        image = pycolmap.Image(name=str(name), keypoints=uv[idx], camera_id=1, image_id=i + 1)
        frame = pycolmap.Frame(frame_id=i + 1, rig_id=1)
        frame.add_data_id(image.data_id)
        frame.rig_from_world = pycolmap.Rigid3d(pycolmap.Rotation3d(R[i]), t[i])
        image.frame_id = i + 1
        rec.add_frame(frame)
        rec.add_image(image)
        rec.register_frame(i + 1)
        for k, j in enumerate(obs_point[idx]):
            tracks[j].add_element(i + 1, k)
    return rec, [rec.add_point3D(xyz[j], tracks[j]) for j in range(len(xyz))]


def child_colmap(npz: str, out: str, threads: int, tol: float) -> None:
    import pycolmap  # noqa: F401  (imported before the peak is reset, as phototri's modules are)

    pb = dict(np.load(npz))
    process_peak = peak_mb()
    before = reset_peak()
    rec = colmap_solve(pb, threads, tol)
    peak = peak_mb()
    rec.update(rss_before_mb=before, peak_mb=peak, process_peak_mb=max(process_peak, peak))
    Path(out).write_text(json.dumps(rec))


def colmap_solve(pb: dict, threads: int = -1, tol: float = 1e-12) -> dict:
    """pycolmap's bundle adjuster on the problem (write_problem's arrays), timed; its figures and solution."""
    import pycolmap

    t0, c0 = time.perf_counter(), time.process_time()
    rec, pid = reconstruction(pb, pb["R"], pb["t"], pb["xyz"])
    config = pycolmap.BundleAdjustmentConfig()
    for iid in rec.reg_image_ids():
        config.add_image(iid)
    config.set_constant_cam_intrinsics(1)
    for j in np.flatnonzero(pb["fixed"]):
        config.add_constant_point(pid[j])
    opts = pycolmap.BundleAdjustmentOptions()
    opts.refine_focal_length = opts.refine_principal_point = opts.refine_extra_params = False
    opts.print_summary = False
    opts.ceres.loss_function_type = pycolmap.LossFunctionType.TRIVIAL
    so = opts.ceres.solver_options
    so.function_tolerance = so.gradient_tolerance = so.parameter_tolerance = tol
    so.max_num_iterations = 200
    so.num_threads = threads
    t_setup = time.perf_counter() - t0
    # the Ceres adjuster (what create_default_bundle_adjuster builds by default), whose problem
    # the covariance estimate takes
    ba = pycolmap.create_default_ceres_bundle_adjuster(opts, config, rec)
    summary = ba.solve()
    t_solve = time.perf_counter() - t0 - t_setup
    cpu = time.process_time() - c0
    t1, c1 = time.perf_counter(), time.process_time()
    co = pycolmap.BACovarianceOptions()
    co.params = pycolmap.BACovarianceOptionsParams.POSES_AND_POINTS
    cov = pycolmap.estimate_ba_covariance(co, rec, ba)
    t_cov, cpu_cov = time.perf_counter() - t1, time.process_time() - c1
    if cov is None:
        raise SystemExit("pycolmap's covariance estimate failed")
    cs = summary.ceres_summary
    poses = [rec.image(i + 1).cam_from_world() for i in range(len(pb["photos"]))]
    return {"setup": t_setup, "solve": t_solve, "cpu": cpu, "covariance": t_cov, "cpu_covariance": cpu_cov,
            "cost": float(cs.final_cost), "initial_cost": float(cs.initial_cost),
            "iterations": int(cs.num_successful_steps + cs.num_unsuccessful_steps),
            "converged": "CONVERGENCE" in str(cs.termination_type), "message": cs.message,
            "linear_solver": str(cs.linear_solver_type_used).split(".")[-1], "threads": int(cs.num_threads_used),
            "R": [p.rotation.matrix().tolist() for p in poses], "t": [p.translation.tolist() for p in poses],
            "xyz": [rec.point3D(i).xyz.tolist() for i in pid]}


# --- the parent -----------------------------------------------------------------------------

def run_child(args: list[str], out: Path) -> dict:
    subprocess.run([sys.executable, __file__, "--child", *args, str(out)], check=True)
    return json.loads(out.read_text())


def pixel_cost(pb, R, t, xyz) -> float:
    """0.5 sum of squared pixel residuals (pycolmap's objective) of a solution."""
    import pycolmap

    cam = pycolmap.Camera(model=str(pb["model"]), width=int(pb["width"]), height=int(pb["height"]),
                          params=pb["params"].tolist())
    i, j = pb["obs_photo"], pb["obs_point"]
    Xc = np.einsum("nij,nj->ni", R[i], xyz[j]) + t[i]
    return float(0.5 * np.sum((cam.img_from_cam(Xc) - pb["uv"]) ** 2))


def phototri_solution(rec, pb):
    """phototri's photos and points in the problem's arrays (COLMAP poses, offset frame)."""
    R = np.array([D @ np.reshape(rec["photos"][p][3:], (3, 3)).T for p in pb["photos"]])
    C = np.array([rec["photos"][p][:3] for p in pb["photos"]]) - pb["offset"]
    return R, -np.einsum("nij,nj->ni", R, C), np.array([rec["points"][p] for p in pb["points"]]) - pb["offset"]


def angles(R, system):
    from phototri.runtime.io.colmap import angles_of
    return np.array([angles_of(system, r.T @ D) for r in R])


def agreement(ph: dict, co: dict, pb: dict, system: str) -> dict:
    """phototri's solution (phototri_record) against pycolmap's (colmap_solve): the largest
    differences of centres [m], points [m] and angles [rad], and the cost in pycolmap's
    objective of the start and of each solution."""
    R_p, t_p, X_p = phototri_solution(ph, pb)
    R_c, t_c, X_c = np.array(co["R"]), np.array(co["t"]), np.array(co["xyz"])
    C_p, C_c = -np.einsum("nji,nj->ni", R_p, t_p), -np.einsum("nji,nj->ni", R_c, t_c)
    dang = np.angle(np.exp(1j * (angles(R_p, system) - angles(R_c, system))))
    return {"centres_m": float(np.abs(C_p - C_c).max()), "points_m": float(np.abs(X_p - X_c).max()),
            "angles_rad": float(np.abs(dang).max()), "start_cost": pixel_cost(pb, pb["R"], pb["t"], pb["xyz"]),
            "cost_phototri": pixel_cost(pb, R_p, t_p, X_p), "cost_pycolmap": pixel_cost(pb, R_c, t_c, X_c)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--threads", type=int, default=-1, help="Ceres' num_threads (-1: all cores)")
    ap.add_argument("--tol", type=float, default=1e-12, help="Ceres' function, gradient and parameter tolerance")
    ap.add_argument("--child", nargs="+")
    a = ap.parse_args()
    if a.child:
        kind, *rest = a.child
        if kind == "colmap":
            return child_colmap(rest[0], rest[1], a.threads, a.tol)
        return child_phototri(*rest, route="point" if kind == "phototri-point" else "default")
    from phototri.runtime.io.block import read_block

    with tempfile.TemporaryDirectory() as tmp:
        tmp = Path(tmp)
        block, sparse = write_block(tmp)
        summary = write_problem(block, sparse, tmp / "problem.npz")
        system = read_block(block).options.angles
        pb = dict(np.load(tmp / "problem.npz"))
        runs = {"phototri": [], "pycolmap": [], "phototri-point": []}
        for k in range(a.reps):
            runs["phototri"].append(run_child(["phototri", str(block)], tmp / f"phototri{k}.json"))
            runs["pycolmap"].append(run_child(["colmap", str(tmp / "problem.npz")], tmp / f"colmap{k}.json"))
            runs["phototri-point"].append(run_child(["phototri-point", str(block)], tmp / f"point{k}.json"))
    ph, co = runs["phototri"][-1], runs["pycolmap"][-1]
    agree = agreement(ph, co, pb, system)
    dof = ph["redundancy"]
    med = lambda rs, f: statistics.median(f(r) for r in rs)  # noqa: E731
    # phototri from the starting values (its bundle stage less the placement, which computes
    # the starting values pycolmap is handed) to the solution, and with the accuracy estimate;
    # pycolmap's setup and solve, and with its covariance estimate
    t_ph = med(runs["phototri"], lambda r: r["adjustment"])
    t_ph_acc = med(runs["phototri"], lambda r: r["adjustment"] - r["placement"])
    t_ph_sol = med(runs["phototri"], lambda r: r["adjustment"] - r["placement"] - r["accuracy"])
    t_co_sol = med(runs["pycolmap"], lambda r: r["setup"] + r["solve"])
    t_co_acc = med(runs["pycolmap"], lambda r: r["setup"] + r["solve"] + r["covariance"])

    print(f"The UAV block imported from COLMAP (tests/colmap_uav.py; phototri import colmap), calibration fixed "
          f"({summary['camera']}), [ground] frame = \"grid\" (both adjust in UTM E, N, h), markers "
          f"{', '.join(summary['fixed'])} fixed; {summary['photos']} photos, {summary['points']} points, "
          f"{summary['observations']} image observations at 1 px, {summary['unknowns']} unknowns, redundancy {dof}.")
    print(f"Starting values: phototri's bundle's (its models' and bundle.coverage()'s), handed to pycolmap; their "
          f"centres lie within {summary['start_minus_imported_m']:.3f} m of the imported start "
          f"(start_orientations.csv). Ceres: tolerances {a.tol:g}, {co['linear_solver']}, {co['threads']} thread(s), "
          f"trivial loss. {a.reps} fresh processes per solver, interleaved; medians.\n")
    each_p = ", ".join(f"{r['adjustment'] - r['placement']:.3f}" for r in runs["phototri"])
    each_c = ", ".join(f"{r['setup'] + r['solve'] + r['covariance']:.3f}" for r in runs["pycolmap"])
    print("| | phototri bundle | pycolmap bundle adjuster |")
    print("|---|---:|---:|")
    print(f"| converged, iterations | {ph['converged']}, {ph['iterations']} | {co['converged']}, {co['iterations']} |")
    print(f"| sigma0 (own objective; a priori 1 px) | {ph['sigma0']:.5f} | {np.sqrt(2 * co['cost'] / dof):.5f} |")
    print(f"| final cost, own objective | {ph['cost']:.4f} (ideal coordinates, propagated 1 px) | "
          f"{co['cost']:.4f} (px) |")
    print(f"| final cost in pycolmap's objective, 0.5 sum v^2 [px^2] (start {agree['start_cost']:.1f}) | "
          f"{agree['cost_phototri']:.4f} | {agree['cost_pycolmap']:.4f} |")
    print(f"| from the starting values to the solution, median [s] | {t_ph_sol:.3f} (set-up, iterations, results) | "
          f"{t_co_sol:.3f} (setup {med(runs['pycolmap'], lambda r: r['setup']):.3f}, "
          f"solve {med(runs['pycolmap'], lambda r: r['solve']):.3f}) |")
    print(f"| the same with the accuracy estimate, median [s] | {t_ph_acc:.3f} (+ 6x6 of every photo, 3x3 of every "
          f"point, q_vv of every observation) | {t_co_acc:.3f} (+ estimate_ba_covariance: 6x6 of every pose, 3x3 "
          f"of every point conditional on the poses) |")
    print(f"| the whole bundle stage with the placement of the starting values, median [s] | {t_ph:.3f} | |")
    print(f"| CPU time from the starting values with the accuracy estimate, median [s] | "
          f"{med(runs['phototri'], lambda r: r['cpu'] - r['placement']):.3f} | "
          f"{med(runs['pycolmap'], lambda r: r['cpu'] + r['cpu_covariance']):.3f} |")
    print(f"| each run with the accuracy estimate [s] | {each_p} | {each_c} |")
    pt = runs["phototri-point"]
    print(f"| phototri with the point elimination forced (runtime/solve/schur.py), median [s] | to the solution "
          f"{med(pt, lambda r: r['adjustment'] - r['placement'] - r['accuracy']):.3f}, with the accuracy estimate "
          f"{med(pt, lambda r: r['adjustment'] - r['placement']):.3f} | |")
    parts = {k: med(runs["phototri"], lambda r, k=k: r[k]) for k in ("placement", "solve", "accuracy")}
    rest = med(runs["phototri"], lambda r: r["adjustment"] - r["placement"] - r["solve"] - r["accuracy"])
    print(f"| phototri's bundle stage by part, median [s] | placement {parts['placement']:.3f}, GaussHelmert.solve "
          f"{parts['solve']:.3f}, accuracy {parts['accuracy']:.3f}, linearisation and the rest {rest:.3f} | |")
    mem = {(who, k): med(runs[who], lambda r, k=k: r[k]) for who in runs
           for k in ("rss_before_mb", "peak_mb", "process_peak_mb")}
    print("| memory, median [MB]: peak RSS during the adjustment (its growth over the RSS at its start); the "
          "process's peak | " + " | ".join(f"{mem[w, 'peak_mb']:.0f} (+{mem[w, 'peak_mb'] - mem[w, 'rss_before_mb']:.0f}); "
                                            f"{mem[w, 'process_peak_mb']:.0f}" for w in ("phototri", "pycolmap")) + " |")
    print(f"\nratio pycolmap / phototri (> 1: phototri faster; target >= 1.0): to the solution {t_co_sol / t_ph_sol:.2f}, "
          f"with the accuracy estimate {t_co_acc / t_ph_acc:.2f}; phototri's whole bundle stage against pycolmap with "
          f"its covariance {t_co_acc / t_ph:.2f}")
    print(f"ratio point elimination / normal equations (phototri's two routes; > 1: the normal equations faster): to "
          f"the solution {med(pt, lambda r: r['adjustment'] - r['placement'] - r['accuracy']) / t_ph_sol:.2f}, with the "
          f"accuracy estimate {med(pt, lambda r: r['adjustment'] - r['placement']) / t_ph_acc:.2f}")
    print(f"agreement (phototri - pycolmap, max abs): centres {agree['centres_m']:.2e} m, points "
          f"{agree['points_m']:.2e} m, angles {agree['angles_rad'] * 1e3:.2e} mrad (omega-phi-kappa of the camera frame)")


if __name__ == "__main__":
    main()
