"""The developed method end to end, against known truth, against an independent NLP
formulation, and against the statistics it should obey."""

from __future__ import annotations

import csv
import json
import shutil
import subprocess
import sys
from pathlib import Path

import casadi as ca
import numpy as np
import pytest
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block, to_input_axes
from phototri.runtime.sim.simulate import simulate

ROOT = Path(__file__).resolve().parents[1]
BIN = Path(sys.executable).parent / "phototri"


def _block(tmp_path, name="b", **kw):
    d = tmp_path / name
    truth = simulate(d, **kw)
    return d, truth


def _exact(**kw):
    return dict(noise_mm=0.0, distortion_mm=0.0, smear_mm=0.0, **kw)


def _max_error(res, truth):
    axes = res.block.options.axes
    pts = max(np.abs(np.array(to_input_axes(axes, res.points[p])) - truth["points"][p]).max() for p in res.points)
    cen = max(np.abs(np.array(to_input_axes(axes, ph.centre)) - [truth["photos"][p][c] for c in "XYZ"]).max()
              for p, ph in res.photos.items())
    return max(pts, cen)


# -- no noise: the truth -----------------------------------------------------------------


@pytest.mark.parametrize("angles", ["alpha-omega-kappa", "omega-phi-kappa"])
@pytest.mark.parametrize("axes", ["east-north-up", "north-east-up"])
@pytest.mark.parametrize("shared_rows", [False, True])
def test_strip_without_noise_recovers_the_truth(tmp_path, angles, axes, shared_rows):
    d, truth = _block(tmp_path, **_exact(preset="paper-1", seed=11, angles=angles, axes=axes, shared_rows=shared_rows))
    res = pipeline.run(read_block(d))
    assert res.adjusted.converged
    assert _max_error(res, truth) < 1e-6
    # photo orientation in the block's angle system
    for p, ph in res.photos.items():
        assert np.abs(np.angle(np.exp(1j * (ph.angles - truth["photos"][p]["angles"])))).max() < 1e-9


@pytest.mark.parametrize("seed", [2, 3, 4])
def test_strip_flown_in_any_direction(tmp_path, seed):
    d, truth = _block(tmp_path, **_exact(preset="paper-2", seed=seed))
    headings = {round(float(np.angle(np.exp(1j * ph["angles"][2]))), 1) for ph in truth["photos"].values()}
    res = pipeline.run(read_block(d))
    assert _max_error(res, truth) < 1e-6, headings


@pytest.mark.parametrize("kw", [dict(), dict(angles="omega-phi-kappa", axes="north-east-up", shared_rows=True)])
def test_three_strip_block_without_noise_recovers_the_truth(tmp_path, kw):
    d, truth = _block(tmp_path, **_exact(preset="paper-1", seed=12, strips=3, models=4, **kw))
    res = pipeline.run(read_block(d))
    assert len(res.models) == 12
    assert _max_error(res, truth) < 1e-6


# -- the correlate solution is the NLP solution --------------------------------------------


def _sx_rotation(system, a):
    c, s = ca.cos, ca.sin
    if system == "aok":
        al, w, k = a[0], a[1], a[2]
        return ca.vertcat(
            ca.horzcat(c(al) * c(k) - s(al) * s(w) * s(k), -c(al) * s(k) - s(al) * s(w) * c(k), -s(al) * c(w)),
            ca.horzcat(c(w) * s(k), c(w) * c(k), -s(w)),
            ca.horzcat(s(al) * c(k) + c(al) * s(w) * s(k), -s(al) * s(k) + c(al) * s(w) * c(k), c(al) * c(w)))
    w, p, k = a[0], a[1], a[2]
    return ca.vertcat(
        ca.horzcat(c(p) * c(k), -c(p) * s(k), s(p)),
        ca.horzcat(c(w) * s(k) + s(w) * s(p) * c(k), c(w) * c(k) - s(w) * s(p) * s(k), -s(w) * c(p)),
        ca.horzcat(s(w) * s(k) - c(w) * s(p) * c(k), s(w) * c(k) + c(w) * s(p) * s(k), c(w) * c(p)))


@pytest.mark.parametrize("angles", ["alpha-omega-kappa", "omega-phi-kappa"])
def test_correlate_solution_equals_the_constrained_nlp_by_ipopt(tmp_path, angles):
    """min V^T S^-1 V subject to every condition, written here from eqs 13-15 and 19 in CasADi
    SX (not through the generated kernels), solved by IPOPT from the starting values; unequal
    and correlated image sigmas so that the weight matrix matters."""
    d, _ = _block(tmp_path, preset="paper-1", seed=21, angles=angles)
    rng = np.random.default_rng(0)
    rows = list(csv.DictReader(open(d / "image_points.csv")))
    for r in rows:
        r["sigma_x_mm"] = f"{rng.uniform(0.003, 0.008):.4f}"
        r["sigma_y_mm"] = f"{rng.uniform(0.003, 0.008):.4f}"
        r["rho_xy"] = f"{rng.uniform(-0.5, 0.5):.3f}"
    with open(d / "image_points.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    block = read_block(d)
    res = pipeline.run(block)
    system = block.options.angles
    offset = np.mean([g.xyz for g in block.control().values()], axis=0)  # reduce coordinates for IPOPT
    f = block.camera.f_mm
    sym, x0, obj, g = [], [], 0, []

    def var(n, init):
        v = ca.SX.sym(f"v{len(sym)}", n)
        sym.append(v)
        x0.extend(np.ravel(init))
        return v

    centre = {p: var(3, res.start.centres[p] - offset) for p in res.photos}
    point = {p: var(3, res.start.points[p] - offset) for p in res.points if p not in block.control()}
    for p, gp in block.control().items():
        if p in res.points:
            point[p] = ca.DM(np.array(gp.xyz) - offset)
    for m in res.models:
        from phototri.generated.python.rotation import angles_from_rotation_aok, angles_from_rotation_opk
        a0 = (angles_from_rotation_aok if system == "aok" else angles_from_rotation_opk)(res.start.M0[m.id])[0]
        ang = var(3, a0)
        t = var(1, res.start.t[m.id])
        V = var(4 * len(m.points), np.zeros(4 * len(m.points)))
        M0 = _sx_rotation(system, ang)
        MR = ca.DM(m.ro.M_right)
        b = ca.DM(m.ro.base)
        PH = centre[m.left]
        for i, p in enumerate(m.points):
            v = V[4 * i:4 * i + 4]
            lam = ca.DM(m.obs[i]) + v
            obj += ca.mtimes([v.T, ca.DM(np.linalg.inv(m.cov[i])), v])
            r1 = ca.vertcat(lam[0], lam[1], -f)
            r2 = ca.mtimes(MR, ca.vertcat(lam[2], lam[3], -f))
            N = ca.norm_2(ca.cross(b, r2)) / ca.norm_2(ca.cross(r1, r2))
            g.append(N * r1 - t * ca.mtimes(M0.T, point[p] - PH))
        g.append(b - t * ca.mtimes(M0.T, centre[m.right] - PH))
    x = ca.vertcat(*sym)
    nlp = {"x": x, "f": obj, "g": ca.vertcat(*g)}
    solver = ca.nlpsol("s", "ipopt", nlp, {"ipopt.print_level": 0, "print_time": False, "ipopt.tol": 1e-14,
                                           "ipopt.constr_viol_tol": 1e-12, "ipopt.max_iter": 200})
    sol = solver(x0=x0, lbg=0, ubg=0)
    assert solver.stats()["success"]
    xs = sol["x"].full().ravel()
    k = 0
    values = {}
    for v in sym:
        values[id(v)] = xs[k:k + v.numel()]
        k += v.numel()
    worst = 0.0
    for p, v in point.items():
        if isinstance(v, ca.SX):
            worst = max(worst, np.abs(values[id(v)] + offset - res.points[p]).max())
    for p, v in centre.items():
        worst = max(worst, np.abs(values[id(v)] + offset - res.photos[p].centre).max())
    assert worst < 1e-6
    assert float(sol["f"]) == pytest.approx(res.adjusted.omega, rel=1e-6)


def test_corrections_satisfy_the_optimality_condition_of_the_weight_matrix(tmp_path):
    """At the solution S^-1 v = alpha^T K for every model point (the Lagrange condition of
    V^T S^-1 V = min, eq 8): with correlated, unequal sigmas this fails if R-bar is built
    with the weights the wrong way round (P^-1/2 as weights, or S in place of S^-1)."""
    d, _ = _block(tmp_path, preset="paper-1", seed=22)
    rows = list(csv.DictReader(open(d / "image_points.csv")))
    for i, r in enumerate(rows):
        r["sigma_x_mm"], r["sigma_y_mm"], r["rho_xy"] = ("0.004", "0.009", "0.6") if i % 2 else ("0.007", "0.003", "-0.4")
    with open(d / "image_points.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    res = pipeline.run(read_block(d))
    from phototri.runtime.models.formation import model_points

    worst = 0.0
    for m in res.models:
        _, alpha = model_points(m, res.adjusted.details.lam[m.id], 350.0, pipeline.Kernels())
        g = np.linalg.solve(m.cov, res.adjusted.details.v[m.id][..., None])[..., 0]  # S^-1 v, (n, 4)
        for i in range(len(m.points)):
            K, *_ = np.linalg.lstsq(alpha[i].T, g[i], rcond=None)
            worst = max(worst, np.abs(alpha[i].T @ K - g[i]).max() / max(np.abs(g[i]).max(), 1e-300))
    assert worst < 1e-6
    assert any(np.abs(res.adjusted.details.v[m.id]).max() > 1e-4 for m in res.models)  # there were corrections


# -- statistics ------------------------------------------------------------------------


def test_predicted_sigmas_and_sigma0_over_50_seeds(tmp_path):
    """paper-1 with image noise only (0.005 mm), seeds 1-50: the predicted sigma of the check
    points (a posteriori) agrees with the RMS of their errors within 25 % per axis. sigma0:
    the paper holds each relative orientation exact, so its errors are outside the stochastic
    model and sigma0 comes out above 1; measured at mean 1.40, sd 0.24 (range 0.93-2.08) by
    bench/sigma0.py over these seeds, and asserted as that band."""
    s0, err, sig = [], [], []
    for seed in range(1, 51):
        d, _ = _block(tmp_path, f"s{seed}", preset="paper-1", seed=seed, distortion_mm=0.0, smear_mm=0.0)
        res = pipeline.run(read_block(d))
        s0.append(res.adjusted.sigma0)
        err += [p.d for p in res.check.points]
        sig += [p.sigma for p in res.check.points]
    ratio = np.sqrt(np.mean(np.square(err), 0)) / np.sqrt(np.mean(np.square(sig), 0))
    assert np.all(np.abs(ratio - 1) < 0.25), ratio
    assert 1.25 < np.mean(s0) < 1.55 and 0.15 < np.std(s0) < 0.35, (np.mean(s0), np.std(s0))


# -- invariances -------------------------------------------------------------------------


def test_row_order_and_angle_system_do_not_change_the_ground_coordinates(tmp_path):
    d, _ = _block(tmp_path, preset="paper-1", seed=31)
    ref = pipeline.run(read_block(d)).points
    shuffled = tmp_path / "shuffled"
    shutil.copytree(d, shuffled)
    rng = np.random.default_rng(1)
    for name in ("image_points.csv", "ground_points.csv", "photos.csv"):
        lines = (shuffled / name).read_text().splitlines()
        body = lines[1:]
        rng.shuffle(body)
        (shuffled / name).write_text("\n".join([lines[0]] + body) + "\n")
    # keep the strip's photo order (it defines the default models), shuffle the rest
    (shuffled / "photos.csv").write_text((d / "photos.csv").read_text())
    res = pipeline.run(read_block(shuffled)).points
    assert max(np.abs(res[p] - ref[p]).max() for p in ref) < 1e-9
    opk = tmp_path / "opk"
    shutil.copytree(d, opk)
    toml = (opk / "block.toml").read_text().replace('"alpha-omega-kappa"', '"omega-phi-kappa"')
    (opk / "block.toml").write_text(toml)
    res = pipeline.run(read_block(opk)).points
    assert max(np.abs(res[p] - ref[p]).max() for p in ref) < 1e-6


# -- command line, real data, refusals --------------------------------------------------


def test_adjust_example_from_the_command_line_writes_every_file(tmp_path):
    out = tmp_path / "out"
    r = subprocess.run([str(BIN), "adjust", str(ROOT / "examples" / "paper-1"), "-o", str(out)],
                       capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    for name in ("points.csv", "photos.csv", "models.csv", "residuals.csv", "report.json", "report.md",
                 "correlation.csv"):
        assert (out / name).stat().st_size > 0, name
    rep = json.loads((out / "report.json").read_text())
    for key in ("method", "converged", "iterations", "sigma0", "redundancy", "check"):
        assert key in rep
    assert rep["method"] == "developed" and rep["converged"] and rep["check"]["n"] == 9
    header = (out / "points.csv").read_text().splitlines()[0]
    assert header.startswith("point_id,X,Y,Z,sigma_X,sigma_Y,sigma_Z,role")


def test_real_whu_block(tmp_path):
    """Two strips of film photos measured by people (tests/data/whu-block/SOURCE.md)."""
    res = pipeline.run(read_block(ROOT / "tests" / "data" / "whu-block"))
    assert res.adjusted.converged and res.check.n == 3
    # measured: m_x 0.051, m_y 0.175, m_z 0.161 m at H = 390 m; guard against a regression
    assert res.check.m_x < 0.1 and res.check.m_y < 0.25 and res.check.m_z < 0.25
    assert 300 < res.flying_height < 500


def test_mirrored_ground_axes_are_detected(tmp_path):
    d = tmp_path / "whu"
    shutil.copytree(ROOT / "tests" / "data" / "whu-block", d)
    (d / "block.toml").write_text((d / "block.toml").read_text().replace('"north-east-up"', '"east-north-up"'))
    r = subprocess.run([str(BIN), "adjust", str(d), "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert r.returncode == 1
    assert "below the terrain" in r.stderr and 'axes = "east-north-up"' in r.stderr
    assert not (tmp_path / "out").exists()


def test_output_inside_the_input_is_refused(tmp_path):
    d, _ = _block(tmp_path, preset="paper-1", seed=1)
    before = sorted(p.name for p in d.iterdir())
    r = subprocess.run([str(BIN), "adjust", str(d), "-o", str(d / "out")], capture_output=True, text=True)
    assert r.returncode == 2 and "inside, the input block directory" in r.stderr
    assert sorted(p.name for p in d.iterdir()) == before


def test_earth_curvature_and_refraction_textbook_values():
    from phototri.runtime.io import corrections as C

    # r = 100 mm, f = 150 mm, H = 3000 m: about 10 um of earth curvature (Kraus, vol. 1)
    assert C.curvature_dr(100.0, 150.0, 3000.0) == pytest.approx(1e6 * 3000 / (2 * 6.371e6 * 150**2))
    assert 0.0104 < C.curvature_dr(100.0, 150.0, 3000.0) < 0.0105
    # ARDC atmosphere, camera at 3 km over sea-level ground: K = 30 micro-radians
    assert C.refraction_k(3000.0, 0.0) == pytest.approx(2410 * 3 / 241 * 1e-6)


@pytest.mark.parametrize("option", ["earth_curvature", "refraction"])
def test_image_corrections_are_applied_with_the_right_sign(tmp_path, option):
    """Image coordinates displaced the way the earth's curvature (inward) or refraction
    (outward) displaces them: with the option the truth comes back, without it does not."""
    from phototri.runtime.io import corrections as C

    d, truth = _block(tmp_path, **_exact(preset="paper-1", seed=41))
    f, z_ground = 350.0, np.mean([v[2] for v in truth["points"].values()])
    rows = list(csv.DictReader(open(d / "image_points.csv")))
    toml = (d / "block.toml").read_text()
    x0 = float(toml.split("x0_mm = ")[1].split()[0])
    y0 = float(toml.split("y0_mm = ")[1].split()[0])
    for r in rows:
        x, y = float(r["x_mm"]) - x0, float(r["y_mm"]) - y0
        rr = np.hypot(x, y)
        zs = truth["photos"][r["photo_id"]]["Z"]
        dr = -C.curvature_dr(rr, f, zs - z_ground) if option == "earth_curvature" else C.refraction_dr(rr, f, zs, z_ground)
        r["x_mm"], r["y_mm"] = repr(float(x0 + x * (1 + dr / rr))), repr(float(y0 + y * (1 + dr / rr)))
    with open(d / "image_points.csv", "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    without = _max_error(pipeline.run(read_block(d)), truth)
    (d / "block.toml").write_text(toml.replace(f"{option} = false", f"{option} = true"))
    with_it = _max_error(pipeline.run(read_block(d)), truth)
    assert with_it < 0.05 * without and with_it < 0.02, (with_it, without)


def _edit_csv(path, edit):
    rows = list(csv.DictReader(open(path)))
    rows = edit(rows)
    with open(path, "w", newline="") as fh:
        w = csv.DictWriter(fh, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


def test_a_mistyped_check_coordinate_stands_out(tmp_path):
    d, _ = _block(tmp_path, preset="paper-1", seed=51)

    def typo(rows):
        r = next(r for r in rows if r["role"] == "check")
        r["Z"] = repr(float(r["Z"]) + 2.0)  # 2 m off: a typing error
        typo.point = r["point_id"]
        return rows

    _edit_csv(d / "ground_points.csv", typo)
    res = pipeline.run(read_block(d))
    flagged = [p.point_id for p in res.check.points if p.flag]
    assert flagged == [typo.point]


def test_shared_measurements_are_refused_when_asked_for(tmp_path):
    d, _ = _block(tmp_path, preset="paper-1", seed=52, shared_rows=True)
    (d / "block.toml").write_text((d / "block.toml").read_text().replace("[options]", '[options]\nshared_rows = "shared"'))
    r = subprocess.run([str(BIN), "adjust", str(d), "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert r.returncode == 1 and "degenerate" in r.stderr and 'shared_rows = "copy"' in r.stderr
    assert not (tmp_path / "out").exists()


def test_swapped_left_and_right_photo_is_named(tmp_path):
    d, _ = _block(tmp_path, preset="paper-1", seed=53)

    def swap(rows):
        rows[1]["left_photo"], rows[1]["right_photo"] = rows[1]["right_photo"], rows[1]["left_photo"]
        swap.model = rows[1]["model_id"]
        return rows

    _edit_csv(d / "models.csv", swap)
    r = subprocess.run([str(BIN), "adjust", str(d), "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert r.returncode == 1 and f"model '{swap.model}'" in r.stderr and "swapped" in r.stderr


def test_iteration_limit_stops_with_a_message(tmp_path):
    d, _ = _block(tmp_path, preset="paper-1", seed=54)
    (d / "block.toml").write_text((d / "block.toml").read_text().replace("[options]", "[options]\nmax_iterations = 1"))
    r = subprocess.run([str(BIN), "adjust", str(d), "-o", str(tmp_path / "out")], capture_output=True, text=True)
    assert r.returncode == 1 and "did not converge in 1 iterations" in r.stderr


def test_the_secant_step_takes_fewer_iterations_to_the_same_solution(tmp_path):
    """A block whose plain iteration converges slowly (two strips of 15 models, five times
    the preset's unmodelled distortion, which the exact relative orientations gather): the
    secant step (options.accelerate, the default) reaches the plain iteration's solution in
    fewer iterations; accelerate = false is the plain iteration, step for step."""
    d, _ = _block(tmp_path, preset="paper-1", seed=1, strips=2, models=15, distortion_mm=0.05)
    fast = pipeline.run(read_block(d))
    toml = d / "block.toml"
    toml.write_text(toml.read_text().replace("[options]", "[options]\naccelerate = false"))
    plain = pipeline.run(read_block(d))
    its = len(fast.adjusted.history), len(plain.adjusted.history)
    assert fast.adjusted.converged and plain.adjusted.converged
    assert its[0] <= its[1] - 2, its  # 7 against 10
    # the first two iterations are the same steps (the secant needs two); then the fast one leads
    for a, b in zip(fast.adjusted.history[:2], plain.adjusted.history[:2]):
        assert a.max_correction_m == pytest.approx(b.max_correction_m, rel=1e-9)
    assert fast.adjusted.history[2].max_correction_m < 0.8 * plain.adjusted.history[2].max_correction_m
    # the same solution, to within the iterations' tolerance (1e-4 m), and the same accuracy estimate
    assert max(np.abs(fast.points[p] - plain.points[p]).max() for p in plain.points) < 1e-4
    assert fast.adjusted.sigma0 == pytest.approx(plain.adjusted.sigma0, rel=1e-6)
    for p in plain.points:
        a, b = fast.adjusted.point_cov[p], plain.adjusted.point_cov[p]
        assert np.abs(a - b).max() <= 1e-6 * np.abs(np.diag(b)).max()  # (0 for fixed control)


def test_a_photo_in_two_models_reports_both_estimates(tmp_path):
    d, truth = _block(tmp_path, preset="paper-1", seed=55)
    res = pipeline.run(read_block(d))
    inner = [ph for ph in res.photos.values() if len(ph.estimates) == 2]
    assert len(inner) == 3
    for ph in inner:
        a, b = ph.estimates.values()
        assert ph.discrepancy == pytest.approx(np.abs(np.angle(np.exp(1j * (a - b)))).max())
        assert 0 < ph.discrepancy < 1e-3  # noise-sized, not zero


def test_numpy_kernels_give_the_same_adjustment_as_the_casadi_externals(tmp_path):
    """The three routes to the generated code (batched C entry points, casadi.external,
    numpy where no compiler is available) give the same adjustment."""
    from phototri.runtime.kernels.evaluate import Kernels

    d, _ = _block(tmp_path, preset="paper-2", seed=61)
    block = read_block(d)
    a = pipeline.run(block, kernels=Kernels("casadi"))
    assert Kernels().backend == "batch"
    for other in (Kernels("batch"), Kernels("numpy")):
        b = pipeline.run(block, kernels=other)
        # the same iterations in another rounding: agreement far below the iteration tolerance (1e-4 m)
        assert a.adjusted.sigma0 == pytest.approx(b.adjusted.sigma0, rel=1e-8)
        assert max(np.abs(a.points[p] - b.points[p]).max() for p in a.points) < 1e-7


def test_no_compiler_falls_back_to_numpy_with_a_warning(tmp_path, monkeypatch):
    from phototri.runtime.kernels.evaluate import Kernels

    monkeypatch.setenv("PHOTOTRI_BUILD_DIR", str(tmp_path))
    monkeypatch.setenv("PATH", str(tmp_path))
    monkeypatch.delenv("CC", raising=False)
    with pytest.warns(RuntimeWarning, match="numpy kernels"):
        k = Kernels()
    assert k.backend == "numpy"
