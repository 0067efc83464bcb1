"""The kernels against known geometry: a ground point through collinearity, model
formation and absolute orientation lands where it started; the model point lies on
the left ray; the two scales of eq 14 relate as model_point.py documents; the hard cases."""

from __future__ import annotations

import numpy as np
import pytest
from aerial import rotation, stereo
from kernel_calls import record
from phototri.generated.python import absolute_orientation as AO
from phototri.generated.python import collinearity as CL
from phototri.generated.python import coplanarity as CP
from phototri.generated.python import model_point as MP
from phototri.generated.python import rotation as R


def _blocks(rng, n, system):
    """Two photos of n ground points, in a Gauss-Krueger-sized right-handed frame [m]."""
    H = 1700.0
    f = 350.0
    S_left = np.array([4.5e6 + 1234.5, 5.6e5 - 987.25, H + 120.0])
    heading = rng.uniform(-np.pi, np.pi)  # strip flown in any direction
    B = 0.6 * 0.18 * H / (f / 1000)      # 60 % overlap of an 18 cm format
    S_right = S_left + B * np.array([np.cos(heading), np.sin(heading), 0.01])
    ang_l = np.array([0.02, -0.01, heading]) if system == "opk" else np.array([-0.01, 0.02, heading])
    ang_r = ang_l + np.array([0.015, 0.01, -0.02])
    centre = (S_left + S_right) / 2
    P = centre + np.stack([rng.uniform(-400, 400, n), rng.uniform(-400, 400, n), -H + rng.uniform(-50, 50, n) - 120], -1)
    interior = np.array([f, 0.0, 0.0])
    (xl,) = CL.__dict__[f"collinearity_{system}"](P, S_left, ang_l, interior)[:1]
    (xr,) = CL.__dict__[f"collinearity_{system}"](P, S_right, ang_r, interior)[:1]
    return dict(P=P, S_left=S_left, S_right=S_right, ang_l=ang_l, ang_r=ang_r, f=f, xl=xl, xr=xr)


@pytest.mark.parametrize("system", ["aok", "opk"])
@pytest.mark.parametrize("scale", ["", "_closest"])
def test_round_trip_ground_to_images_to_model_to_ground(system, scale):
    rng = np.random.default_rng(21)
    g = _blocks(rng, 200, system)
    # An arbitrary model frame: rotated by M0 and scaled by t from the ground, origin at S_L.
    ang0 = np.array([0.3, -0.2, 1.1])
    M0 = R.__dict__[f"rotation_{system}"](ang0)[0]
    t = 1 / 837.0
    ML = M0.T @ R.__dict__[f"rotation_{system}"](g["ang_l"])[0]
    MR = M0.T @ R.__dict__[f"rotation_{system}"](g["ang_r"])[0]
    (al,) = R.__dict__[f"angles_from_rotation_{system}"](ML)
    (ar,) = R.__dict__[f"angles_from_rotation_{system}"](MR)
    base = t * M0.T @ (g["S_right"] - g["S_left"])
    obs = np.concatenate([g["xl"], g["xr"]], -1)
    T, _ = MP.__dict__[f"model_point_{system}{scale}"](obs, g["f"], al, ar, base)
    P_back, _ = AO.__dict__[f"ground_from_model_{system}"](g["S_left"], ang0, t, T)
    assert np.abs(P_back - g["P"]).max() < 1e-9
    # and the forward condition (eq 19) holds: the model point is the orientation of the ground point
    T_fwd, _ = AO.__dict__[f"absolute_orientation_{system}"](g["S_left"], ang0, t, g["P"])
    assert np.abs(T_fwd - T).max() < 1e-9 * t * 2000
    # the rotation-matrix form gives the same point
    T_rot, _ = MP.__dict__[f"model_point_rot{scale}"](obs, g["f"], ML, MR, base)
    assert np.abs(T_rot - T).max() < 1e-12


@pytest.mark.parametrize("system", ["aok", "opk"])
def test_model_point_lies_on_the_left_ray(system):
    g = stereo(np.random.default_rng(22), 500, system, noise_mm=0.02)
    T, _ = MP.__dict__[f"model_point_{system}"](g["obs"], g["f"], g["angles_left"], g["angles_right"], g["base"])
    ray = np.einsum("...ij,...j->...i", rotation(system, g["angles_left"]),
                    np.concatenate([g["obs"][:, :2], -g["f"][:, None]], -1))
    cross = np.cross(T, ray)
    assert np.abs(cross).max() < 1e-12 * np.abs(T).max() * np.abs(ray).max()
    assert (np.einsum("ij,ij->i", T, ray) > 0).all()  # in front of the camera


def test_paper_scale_against_closest_approach():
    """N^2 = N_c^2 + d^2 |r2|^2 / |r1 x r2|^2: equal when the rays meet, never smaller."""
    g = stereo(np.random.default_rng(23), 500, "aok", noise_mm=0.05)
    args = (g["obs"], g["f"], g["angles_left"], g["angles_right"], g["base"])
    Tp, _ = MP.model_point_aok(*args)
    Tc, _ = MP.model_point_aok_closest(*args)
    r1 = np.einsum("...ij,...j->...i", rotation("aok", g["angles_left"]),
                   np.concatenate([g["obs"][:, :2], -g["f"][:, None]], -1))
    r2 = np.einsum("...ij,...j->...i", rotation("aok", g["angles_right"]),
                   np.concatenate([g["obs"][:, 2:], -g["f"][:, None]], -1))
    Np, Nc = Tp[:, 0] / r1[:, 0], Tc[:, 0] / r1[:, 0]
    u = np.cross(r1, r2)
    d = np.einsum("ij,ij->i", g["base"], u) / np.linalg.norm(u, axis=1)  # distance between the rays
    pred = Nc**2 + d**2 * np.einsum("ij,ij->i", r2, r2) / np.einsum("ij,ij->i", u, u)
    assert np.allclose(Np**2, pred, rtol=1e-11)
    assert (Np >= np.abs(Nc) * (1 - 1e-15)).all()
    assert np.abs(d).max() > 0  # the noise did leave a y-parallax
    # with exact (noise-free) image coordinates the two scales agree
    g0 = stereo(np.random.default_rng(23), 200, "aok", noise_mm=0.0)
    a0 = (g0["obs"], g0["f"], g0["angles_left"], g0["angles_right"], g0["base"])
    assert np.abs(MP.model_point_aok(*a0)[0] - MP.model_point_aok_closest(*a0)[0]).max() < 1e-12


def test_point_behind_the_cameras_paper_scale_has_no_sign():
    """A ray pair that meets behind the cameras: the paper's N stays positive, N_c turns negative."""
    obs = np.array([10.0, 5.0, 30.0, 5.0])  # x-parallax of the wrong sign
    args = (obs, 150.0, np.zeros(3), np.zeros(3), np.array([1.0, 0, 0]))
    Tp, _ = MP.model_point_aok(*args)
    Tc, _ = MP.model_point_aok_closest(*args)
    assert Tp[2] < 0 < Tc[2]


@pytest.mark.parametrize("system", ["aok", "opk"])
def test_coplanarity_vanishes_on_exact_rays(system):
    g = stereo(np.random.default_rng(24), 300, system, base_along_x=True, noise_mm=0.0)
    F, *_ = CP.__dict__[f"coplanarity_independent_{system}"](g["obs"], g["f"], g["angles_left"],
                                                          g["angles_right"], g["base"][:, 0])
    scale = g["base"][:, 0] * (np.linalg.norm(g["obs"], axis=1) + g["f"]) ** 2
    assert np.abs(F / scale).max() < 1e-13
    gd = stereo(np.random.default_rng(25), 300, system, left_fixed=True, noise_mm=0.0)
    Fd, *_ = CP.__dict__[f"coplanarity_dependent_{system}"](gd["obs"], gd["f"], gd["angles_right"],
                                                         gd["base"][:, 0], gd["base"][:, 1:])
    assert np.abs(Fd / (gd["base"][:, 0] * (np.linalg.norm(gd["obs"], axis=1) + gd["f"]) ** 2)).max() < 1e-13


def test_coplanarity_is_proportional_to_y_parallax():
    """Normal case: F = bx (Y1 Z2 - Z1 Y2) = bx f (y' - y) for y-parallax q = y' - y."""
    obs = np.array([10.0, 20.0, -62.0, 20.5])
    F, *_ = CP.coplanarity_independent_aok(obs, 150.0, np.zeros(3), np.zeros(3), 1.0)
    assert F == pytest.approx(1.0 * 150.0 * (20.5 - 20.0))


# Hard cases ------------------------------------------------------------------------


def test_nearly_parallel_rays_stay_finite_and_differentiable():
    """A point 10^4 bases away: rays 1e-4 rad apart. Values and alpha_i stay finite and
    alpha_i matches central differences to the (worse) conditioning of the geometry."""
    f = 150.0
    P = np.array([0.5, 0.3, -1.0e4])
    obs = np.array([-f * P[0] / P[2], -f * P[1] / P[2], -f * (P[0] - 1.0) / P[2], -f * P[1] / P[2]])
    args = [np.zeros(3), np.zeros(3), np.array([1.0, 0, 0])]
    T, J = MP.model_point_aok(obs, f, *args)
    assert np.allclose(T, P, rtol=1e-9)
    assert np.isfinite(J).all()
    h = 1e-6
    D = np.stack([(MP.model_point_aok(obs + h * e, f, *args)[0] - MP.model_point_aok(obs - h * e, f, *args)[0])
                  / (2 * h) for e in np.eye(4)], -1)
    assert np.abs(J - D).max() / np.abs(J).max() < 1e-6


@pytest.mark.parametrize("scale", ["", "_closest"])
def test_epipolar_plane_through_the_base_in_closed_form(scale):
    """y = y' = 0 in vertical photos with the base along X: the epipolar plane through
    both principal points, where u = r1 x r2 and v = b x r2 lie along Y. A legitimate
    point with a closed form: N = bx / (x - x'), T = N (x, 0, -f), and since |u|^2 and
    |v|^2 are even in y and y', dN/dy = dN/dy' = 0, so dT/dy = (0, N, 0) and dT/dy' = 0;
    F = bx f (y' - y) with dF/d(x, y, x', y') = bx f (0, -1, 0, 1). (The Jacobians at
    such points against complex step: test_jacobians.py, epipolar_plane.)"""
    rng = np.random.default_rng(32)
    n, f, bx = 50, rng.uniform(100, 350, 50), rng.uniform(0.5, 1.5, 50)
    x = rng.uniform(-90, 90, n)
    xr = x - rng.uniform(60, 80, n)
    obs = np.stack([x, np.zeros(n), xr, np.zeros(n)], -1)
    zero = np.zeros((n, 3))
    base = np.stack([bx, np.zeros(n), np.zeros(n)], -1)
    T, J = MP.__dict__[f"model_point_aok{scale}"](obs, f, zero, zero, base)
    N = bx / (x - xr)
    assert np.allclose(T, N[:, None] * np.stack([x, np.zeros(n), -f], -1), rtol=1e-14, atol=0)
    dN_dx, dN_dxr = -N / (x - xr), N / (x - xr)
    r1 = np.stack([x, np.zeros(n), -f], -1)
    expected = np.zeros((n, 3, 4))
    expected[:, :, 0] = N[:, None] * np.array([1.0, 0, 0]) + dN_dx[:, None] * r1
    expected[:, 1, 1] = N
    expected[:, :, 2] = dN_dxr[:, None] * r1
    assert np.allclose(J, expected, rtol=1e-13, atol=1e-13 * np.abs(expected).max())
    assert (J[:, :, 3] == 0).all() and (J[:, [0, 2], 1] == 0).all()
    F, dF, dFo = CP.coplanarity_independent_aok(obs, f, zero, zero, bx)
    assert (F == 0).all()
    assert np.allclose(dFo[:, 0, :], (bx * f)[:, None] * np.array([0.0, -1, 0, 1]), rtol=1e-15, atol=0)
    # tilting the left photo about X (omega_L, aok's second angle) turns its ray by
    # dr1/domega = (0, f, 0) out of the plane: dF/domega_L = bx f Z2 = -bx f^2
    assert np.allclose(dF[:, 0, 1], -bx * f**2, rtol=1e-14, atol=0)


def test_rays_on_the_base_line_have_no_intersection():
    """A point *on* the base line itself (both rays along the base) has no intersection:
    the kernel returns non-finite values, which the runtime must refuse."""
    # rays along the base: the image point is at the epipole (x -> infinity in a vertical
    # photo), here reached by rotating both photos so that the rays lie on the base
    rays_on_base = np.array([0.0, 0.0, 0.0, 0.0])
    with np.errstate(all="ignore"):
        T, _ = MP.model_point_aok(rays_on_base, 150.0, np.array([np.pi / 2, 0, 0]), np.array([np.pi / 2, 0, 0]),
                                  np.array([1.0, 0, 0]))
    assert not np.isfinite(T).all()


@pytest.mark.parametrize("system", ["aok", "opk"])
@pytest.mark.parametrize("scale", ["", "_closest"])
def test_rotation_form_full_jacobian_chains_to_the_angles(system, scale):
    """model_point_rot_full's T_D_all, chained with rotation_<system>'s M_D_angles, is
    model_point_full_<system>'s T_D_all (same point, columns obs, angles, base)."""
    g = stereo(np.random.default_rng(33), 300, system)
    rot = R.__dict__[f"rotation_{system}"]
    ML, dML = rot(g["angles_left"])
    MR, dMR = rot(g["angles_right"])
    T, Jm = MP.__dict__[f"model_point_rot_full{scale}"](g["obs"], g["f"], ML, MR, g["base"])
    Ta, Ja = MP.__dict__[f"model_point_full_{system}{scale}"](g["obs"], g["f"], g["angles_left"],
                                                              g["angles_right"], g["base"])
    assert Jm.shape == (300, 3, 25)
    chained = np.concatenate([Jm[..., :4], Jm[..., 4:13] @ dML, Jm[..., 13:22] @ dMR, Jm[..., 22:]], -1)
    assert np.allclose(T, Ta, rtol=1e-13, atol=0)
    # Per column, relative to the column (or to its chained terms, if larger). The two
    # routes round independently: each agrees with complex step to about 1e-13 per
    # column (test_jacobians.py), and an entry well below its column's largest loses
    # digits to the cancellation in dN/d(angles); a wrong column would be off by O(1).
    terms = np.concatenate([np.abs(Jm[..., :4]), np.abs(Jm[..., 4:13]) @ np.abs(dML),
                            np.abs(Jm[..., 13:22]) @ np.abs(dMR), np.abs(Jm[..., 22:])], -1)
    err = np.abs(chained - Ja) / np.maximum(np.abs(Ja), terms).max(axis=1, keepdims=True)
    record(f"chain rot_full{scale} to {system} angles", err.max(), "300 points")
    assert err.max() < 1e-11


def test_strip_polynomial_planimetry_is_conformal():
    """The planimetric part is an analytic function of x + iy: Cauchy-Riemann holds for
    every coefficient set, and the identity coefficients leave the strip unchanged."""
    from phototri.generated.python import strip_polynomial as SP

    rng = np.random.default_rng(31)
    p = rng.uniform(-1, 1, (300, 3))
    coef = rng.normal(0, 0.01, (300, 11))
    _, _, J = SP.strip_polynomial(p, coef)
    assert np.allclose(J[:, 0, 0], J[:, 1, 1], atol=1e-15) and np.allclose(J[:, 0, 1], -J[:, 1, 0], atol=1e-15)
    P, _, _ = SP.strip_polynomial(p, np.zeros(11))
    assert np.array_equal(P, p)
    # a pure second-degree term: (a3 + i a4)(x + iy)^2 and c3 x^2 + c4 x y
    c = np.zeros(11)
    c[[4, 5, 9, 10]] = [0.1, 0.2, 0.3, 0.4]
    P, _, _ = SP.strip_polynomial(p, c)
    w = (p[:, 0] + 1j * p[:, 1]) + (0.1 + 0.2j) * (p[:, 0] + 1j * p[:, 1]) ** 2
    assert np.allclose(P[:, 0] + 1j * P[:, 1], w, atol=1e-15)
    assert np.allclose(P[:, 2], p[:, 2] + 0.3 * p[:, 0] ** 2 + 0.4 * p[:, 0] * p[:, 1], atol=1e-15)
