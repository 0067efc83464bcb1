"""generated from derive/coplanarity.py by templates/python/family.py.jinja; do not edit; run `make generate`.

numpy kernels of the coplanarity family: Coplanarity condition of one stereo pair (relative orientation).

Every function broadcasts over leading axes: an argument of size n has shape (..., n), a
3x3 matrix (..., 3, 3), a scalar (...); outputs likewise, a Jacobian block of an output of
size r w.r.t. c columns has shape (..., r, c). The dtype follows the inputs, so complex
inputs give complex-step derivatives. A kernel with per-point arguments evaluates the
points in chunks (see _support.prepare_batch), after the work on the shared arguments.
"""

import numpy as np
from numpy import arcsin, arctan2, cos, sin, sqrt  # noqa: F401

from ._support import prepare_batch


def coplanarity_independent_aok(obs, f, angles_left, angles_right, bx):
    """Coplanarity condition, independent pair (base along X, angles of both photos), alpha-omega-kappa.

    F = bx (Y1' Z2' - Z1' Y2'). Angles: alpha-omega-kappa (the paper's system): M =
    R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
    cos]].

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (alpha, omega, kappa)
        angles_right: (..., 3) [rad] right photo's angles (alpha, omega, kappa)
        bx: (...) [model units] base component along the model X axis (sets the scale)

    Returns:
        F: (...) 1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
        F_D_angles: (..., 1, 6) 1x6 Jacobian, row-major: [6*i + j] = d F[i] / d col j; 1x6: columns the left angles, then the right angles
        F_D_obs: (..., 1, 4) 1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
    """
    (obs, f, angles_left, angles_right, bx,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, bx,), ((4,), (), (3,), (3,), ()), ['obs', 'f', 'angles_left', 'angles_right', 'bx'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    t2 = sin(omega_l)
    t4 = sin(kappa_l)
    db1_l_domega_l = -t2*t4
    t1 = cos(kappa_l)
    db2_l_domega_l = -t1*t2
    t12 = cos(omega_l)
    t0 = cos(alpha_l)
    t9 = t0*t4
    dc1_l_domega_l = t12*t9
    t14 = t0*t1
    dc2_l_domega_l = t12*t14
    dc3_l_domega_l = -t0*t2
    t23 = sin(omega_r)
    t25 = sin(kappa_r)
    db1_r_domega_r = -t23*t25
    t22 = cos(kappa_r)
    db2_r_domega_r = -t22*t23
    t21 = cos(alpha_r)
    t30 = t21*t25
    t33 = cos(omega_r)
    dc1_r_domega_r = t30*t33
    t35 = t21*t22
    dc2_r_domega_r = t33*t35
    dc3_r_domega_r = -t21*t23
    t3 = sin(alpha_l)
    t8 = t1*t3
    t13 = -t2*t8 - t9
    t16 = -t12*t3
    t5 = t3*t4
    t6 = -t0*t1 + t2*t5
    t18 = t12*t4
    t19 = t1*t12
    t10 = t2*t9 + t8
    t15 = -t14*t2 + t5
    t17 = t0*t12
    t24 = sin(alpha_r)
    t26 = t24*t25
    t27 = -t21*t22 + t23*t26
    t29 = t22*t24
    t34 = -t23*t29 - t30
    t37 = -t24*t33
    t39 = t25*t33
    t40 = t22*t33
    t31 = t23*t30 + t29
    t36 = -t23*t35 + t26
    t38 = t21*t33
    F = np.empty((n,) + (), dtype)
    F_D_angles = np.empty((n,) + (1, 6), dtype)
    F_D_obs = np.empty((n,) + (1, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = -f_*t16 + t13*y - t6*x
        Y1 = f_*t2 + t18*x + t19*y
        dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12
        dY1_dkappa_l = -t18*y + t19*x
        Z1 = -f_*t17 + t10*x - t15*y
        dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_
        dZ1_dkappa_l = -t10*y - t15*x
        X2 = -f_*t37 - t27*xr + t34*yr
        Y2 = f_*t23 + t39*xr + t40*yr
        dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33
        dY2_dkappa_r = -t39*yr + t40*xr
        Z2 = -f_*t38 + t31*xr - t36*yr
        dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_
        dZ2_dkappa_r = -t31*yr - t36*xr
        t42 = Y2*bx_
        t43 = Y1*bx_
        t44 = Z1*bx_
        F[s] = bx_*(Y1*Z2 - Y2*Z1)
        F_D_angles[s, 0, 0] = -X1*t42
        F_D_angles[s, 0, 1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42
        F_D_angles[s, 0, 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42
        F_D_angles[s, 0, 3] = X2*t43
        F_D_angles[s, 0, 4] = -dY2_domega_r*t44 + dZ2_domega_r*t43
        F_D_angles[s, 0, 5] = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43
        F_D_obs[s, 0, 0] = Z2*bx_*t18 - t10*t42
        F_D_obs[s, 0, 1] = Z2*bx_*t19 + t15*t42
        F_D_obs[s, 0, 2] = t31*t43 - t39*t44
        F_D_obs[s, 0, 3] = -t36*t43 - t40*t44
    return F.reshape(shape + ()), F_D_angles.reshape(shape + (1, 6)), F_D_obs.reshape(shape + (1, 4))


def coplanarity_independent_aok_jacobians(obs, f, angles_left, angles_right, bx):
    """Every output of coplanarity_independent_aok w.r.t. every argument (the blocks of jac_phototri_coplanarity_independent_aok_casadi).

    Returns jac_F_obs, jac_F_f, jac_F_angles_left, jac_F_angles_right, jac_F_bx, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, bx,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, bx,), ((4,), (), (3,), (3,), ()), ['obs', 'f', 'angles_left', 'angles_right', 'bx'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    t2 = sin(omega_l)
    t4 = sin(kappa_l)
    db1_l_domega_l = -t2*t4
    t1 = cos(kappa_l)
    db2_l_domega_l = -t1*t2
    t12 = cos(omega_l)
    t0 = cos(alpha_l)
    t9 = t0*t4
    dc1_l_domega_l = t12*t9
    t14 = t0*t1
    dc2_l_domega_l = t12*t14
    dc3_l_domega_l = -t0*t2
    t23 = sin(omega_r)
    t25 = sin(kappa_r)
    db1_r_domega_r = -t23*t25
    t22 = cos(kappa_r)
    db2_r_domega_r = -t22*t23
    t21 = cos(alpha_r)
    t30 = t21*t25
    t33 = cos(omega_r)
    dc1_r_domega_r = t30*t33
    t35 = t21*t22
    dc2_r_domega_r = t33*t35
    dc3_r_domega_r = -t21*t23
    t3 = sin(alpha_l)
    t8 = t1*t3
    t13 = -t2*t8 - t9
    t16 = -t12*t3
    t5 = t3*t4
    t6 = -t0*t1 + t2*t5
    t18 = t12*t4
    t19 = t1*t12
    t10 = t2*t9 + t8
    t15 = -t14*t2 + t5
    t17 = t0*t12
    t24 = sin(alpha_r)
    t26 = t24*t25
    t27 = -t21*t22 + t23*t26
    t29 = t22*t24
    t34 = -t23*t29 - t30
    t37 = -t24*t33
    t39 = t25*t33
    t40 = t22*t33
    t31 = t23*t30 + t29
    t36 = -t23*t35 + t26
    t38 = t21*t33
    jac_F_obs = np.empty((n,) + (1, 4), dtype)
    jac_F_f = np.empty((n,) + (1, 1), dtype)
    jac_F_angles_left = np.empty((n,) + (1, 3), dtype)
    jac_F_angles_right = np.empty((n,) + (1, 3), dtype)
    jac_F_bx = np.empty((n,) + (1, 1), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = -f_*t16 + t13*y - t6*x
        Y1 = f_*t2 + t18*x + t19*y
        dY1_domega_l = db1_l_domega_l*x + db2_l_domega_l*y + f_*t12
        dY1_dkappa_l = -t18*y + t19*x
        Z1 = -f_*t17 + t10*x - t15*y
        dZ1_domega_l = dc1_l_domega_l*x + dc2_l_domega_l*y - dc3_l_domega_l*f_
        dZ1_dkappa_l = -t10*y - t15*x
        X2 = -f_*t37 - t27*xr + t34*yr
        Y2 = f_*t23 + t39*xr + t40*yr
        dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t33
        dY2_dkappa_r = -t39*yr + t40*xr
        Z2 = -f_*t38 + t31*xr - t36*yr
        dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_
        dZ2_dkappa_r = -t31*yr - t36*xr
        t42 = Y2*bx_
        t43 = Y1*bx_
        t44 = Z1*bx_
        jac_F_obs[s, 0, 0] = Z2*bx_*t18 - t10*t42
        jac_F_obs[s, 0, 1] = Z2*bx_*t19 + t15*t42
        jac_F_obs[s, 0, 2] = t31*t43 - t39*t44
        jac_F_obs[s, 0, 3] = -t36*t43 - t40*t44
        jac_F_f[s, 0, 0] = Y2*bx_*t17 - Z1*bx_*t23 + Z2*bx_*t2 - t38*t43
        jac_F_angles_left[s, 0, 0] = -X1*t42
        jac_F_angles_left[s, 0, 1] = Z2*bx_*dY1_domega_l - dZ1_domega_l*t42
        jac_F_angles_left[s, 0, 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t42
        jac_F_angles_right[s, 0, 0] = X2*t43
        jac_F_angles_right[s, 0, 1] = -dY2_domega_r*t44 + dZ2_domega_r*t43
        jac_F_angles_right[s, 0, 2] = -dY2_dkappa_r*t44 + dZ2_dkappa_r*t43
        jac_F_bx[s, 0, 0] = Y1*Z2 - Y2*Z1
    return jac_F_obs.reshape(shape + (1, 4)), jac_F_f.reshape(shape + (1, 1)), jac_F_angles_left.reshape(shape + (1, 3)), jac_F_angles_right.reshape(shape + (1, 3)), jac_F_bx.reshape(shape + (1, 1))


def coplanarity_dependent_aok(obs, f, angles_right, bx, byz):
    """Coplanarity condition, dependent pair (left photo fixed; by, bz, right angles), alpha-omega-kappa.

    F = b . (r1 x r2) with r1 = (x, y, -f). Angles: alpha-omega-kappa (the paper's system):
    M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
    cos]].

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_right: (..., 3) [rad] right photo's angles (alpha, omega, kappa)
        bx: (...) [model units] base component along X (fixed: sets the scale)
        byz: (..., 2) [model units] base components (by, bz)

    Returns:
        F: (...) 1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
        F_D_orientation: (..., 1, 5) 1x5 Jacobian, row-major: [5*i + j] = d F[i] / d col j; 1x5: columns by, bz, then the right angles
        F_D_obs: (..., 1, 4) 1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t12 = cos(omega_r)
    t3 = sin(alpha_r)
    t4 = sin(kappa_r)
    t5 = t3*t4
    da1_r_domega_r = -t12*t5
    t1 = cos(kappa_r)
    t8 = t1*t3
    da2_r_domega_r = -t12*t8
    t2 = sin(omega_r)
    da3_r_domega_r = t2*t3
    db1_r_domega_r = -t2*t4
    db2_r_domega_r = -t1*t2
    t0 = cos(alpha_r)
    t9 = t0*t4
    dc1_r_domega_r = t12*t9
    t14 = t0*t1
    dc2_r_domega_r = t12*t14
    dc3_r_domega_r = -t0*t2
    t13 = -t2*t8 - t9
    t16 = -t12*t3
    t6 = -t0*t1 + t2*t5
    t10 = t2*t9 + t8
    t15 = -t14*t2 + t5
    t17 = t0*t12
    t18 = t12*t4
    t19 = t1*t12
    F = np.empty((n,) + (), dtype)
    F_D_orientation = np.empty((n,) + (1, 5), dtype)
    F_D_obs = np.empty((n,) + (1, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = -f_*t16 + t13*yr - t6*xr
        dX2_dalpha_r = f_*t17 - t10*xr + t15*yr
        dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_
        dX2_dkappa_r = t13*xr + t6*yr
        Y2 = f_*t2 + t18*xr + t19*yr
        dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t12
        dY2_dkappa_r = -t18*yr + t19*xr
        Z2 = -f_*t17 + t10*xr - t15*yr
        dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_
        dZ2_dkappa_r = -t10*yr - t15*xr
        t21 = -X2*f_ - Z2*x
        t22 = -X2*y + Y2*x
        t23 = -by*f_ - bz*y
        t24 = bx_*y - by*x
        t25 = bx_*f_ + bz*x
        F[s] = bx_*(Y2*f_ + Z2*y) + by*t21 + bz*t22
        F_D_orientation[s, 0, 0] = t21
        F_D_orientation[s, 0, 1] = t22
        F_D_orientation[s, 0, 2] = X2*t24 + dX2_dalpha_r*t23
        F_D_orientation[s, 0, 3] = dX2_domega_r*t23 + dY2_domega_r*t25 + dZ2_domega_r*t24
        F_D_orientation[s, 0, 4] = dX2_dkappa_r*t23 + dY2_dkappa_r*t25 + dZ2_dkappa_r*t24
        F_D_obs[s, 0, 0] = Y2*bz - Z2*by
        F_D_obs[s, 0, 1] = -X2*bz + Z2*bx_
        F_D_obs[s, 0, 2] = t10*t24 + t18*t25 - t23*t6
        F_D_obs[s, 0, 3] = t13*t23 - t15*t24 + t19*t25
    return F.reshape(shape + ()), F_D_orientation.reshape(shape + (1, 5)), F_D_obs.reshape(shape + (1, 4))


def coplanarity_dependent_aok_jacobians(obs, f, angles_right, bx, byz):
    """Every output of coplanarity_dependent_aok w.r.t. every argument (the blocks of jac_phototri_coplanarity_dependent_aok_casadi).

    Returns jac_F_obs, jac_F_f, jac_F_angles_right, jac_F_bx, jac_F_byz, each (..., rows, cols).
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t12 = cos(omega_r)
    t3 = sin(alpha_r)
    t4 = sin(kappa_r)
    t5 = t3*t4
    da1_r_domega_r = -t12*t5
    t1 = cos(kappa_r)
    t8 = t1*t3
    da2_r_domega_r = -t12*t8
    t2 = sin(omega_r)
    da3_r_domega_r = t2*t3
    db1_r_domega_r = -t2*t4
    db2_r_domega_r = -t1*t2
    t0 = cos(alpha_r)
    t9 = t0*t4
    dc1_r_domega_r = t12*t9
    t14 = t0*t1
    dc2_r_domega_r = t12*t14
    dc3_r_domega_r = -t0*t2
    t13 = -t2*t8 - t9
    t16 = -t12*t3
    t6 = -t0*t1 + t2*t5
    t10 = t2*t9 + t8
    t15 = -t14*t2 + t5
    t17 = t0*t12
    t18 = t12*t4
    t19 = t1*t12
    jac_F_obs = np.empty((n,) + (1, 4), dtype)
    jac_F_f = np.empty((n,) + (1, 1), dtype)
    jac_F_angles_right = np.empty((n,) + (1, 3), dtype)
    jac_F_bx = np.empty((n,) + (1, 1), dtype)
    jac_F_byz = np.empty((n,) + (1, 2), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = -f_*t16 + t13*yr - t6*xr
        dX2_dalpha_r = f_*t17 - t10*xr + t15*yr
        dX2_domega_r = da1_r_domega_r*xr + da2_r_domega_r*yr - da3_r_domega_r*f_
        dX2_dkappa_r = t13*xr + t6*yr
        Y2 = f_*t2 + t18*xr + t19*yr
        dY2_domega_r = db1_r_domega_r*xr + db2_r_domega_r*yr + f_*t12
        dY2_dkappa_r = -t18*yr + t19*xr
        Z2 = -f_*t17 + t10*xr - t15*yr
        dZ2_domega_r = dc1_r_domega_r*xr + dc2_r_domega_r*yr - dc3_r_domega_r*f_
        dZ2_dkappa_r = -t10*yr - t15*xr
        t21 = -by*f_ - bz*y
        t22 = bx_*f_ + bz*x
        t23 = bx_*y - by*x
        jac_F_obs[s, 0, 0] = Y2*bz - Z2*by
        jac_F_obs[s, 0, 1] = -X2*bz + Z2*bx_
        jac_F_obs[s, 0, 2] = t10*t23 + t18*t22 - t21*t6
        jac_F_obs[s, 0, 3] = t13*t21 - t15*t23 + t19*t22
        jac_F_f[s, 0, 0] = -X2*by + Y2*bx_ - t16*t21 - t17*t23 + t2*t22
        jac_F_angles_right[s, 0, 0] = X2*t23 + dX2_dalpha_r*t21
        jac_F_angles_right[s, 0, 1] = dX2_domega_r*t21 + dY2_domega_r*t22 + dZ2_domega_r*t23
        jac_F_angles_right[s, 0, 2] = dX2_dkappa_r*t21 + dY2_dkappa_r*t22 + dZ2_dkappa_r*t23
        jac_F_bx[s, 0, 0] = Y2*f_ + Z2*y
        jac_F_byz[s, 0, 0] = -X2*f_ - Z2*x
        jac_F_byz[s, 0, 1] = -X2*y + Y2*x
    return jac_F_obs.reshape(shape + (1, 4)), jac_F_f.reshape(shape + (1, 1)), jac_F_angles_right.reshape(shape + (1, 3)), jac_F_bx.reshape(shape + (1, 1)), jac_F_byz.reshape(shape + (1, 2))


def coplanarity_dependent_gradient_aok(obs, f, angles_right, bx, byz):
    """Gradient of the dependent-pair coplanarity condition w.r.t. (by, bz, right angles) and its second derivatives, alpha-omega-kappa.

    G = dF/d(by, bz, angles_right) with F of coplanarity_dependent; G_D_orientation =
    d2F/drho2 (5x5, symmetric), G_D_obs = d2F/drho dlambda (5x4): the derivatives behind
    dg/drho and dg/dlambda of the relative orientation's normal equations. Angles: alpha-
    omega-kappa (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) =
    [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]].

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_right: (..., 3) [rad] right photo's angles (alpha, omega, kappa)
        bx: (...) [model units] base component along X (fixed: sets the scale)
        byz: (..., 2) [model units] base components (by, bz)

    Returns:
        G: (..., 5) 5 values [model units * mm^2 per unit of (by, bz, angles)]: dF/d(by, bz, angles_right)
        G_D_orientation: (..., 5, 5) 5x5 Jacobian, row-major: [5*i + j] = d G[i] / d col j; 5x5: columns by, bz, then the right angles
        G_D_obs: (..., 5, 4) 5x4 Jacobian, row-major: [4*i + j] = d G[i] / d col j; 5x4: columns x, y, x', y'
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t0 = cos(alpha_r)
    t4 = sin(kappa_r)
    t10 = t0*t4
    t2 = sin(omega_r)
    t1 = cos(kappa_r)
    t3 = sin(alpha_r)
    t9 = t1*t3
    t17 = t2*t9
    t18 = t10 + t17
    t14 = cos(omega_r)
    t28 = t14*t3
    t5 = t3*t4
    t6 = t2*t5
    t7 = -t0*t1 + t6
    t20 = t10*t14
    t22 = t0*t1
    t26 = t14*t22
    t33 = t0*t2
    t11 = t10*t2
    t12 = t11 + t9
    t23 = -t2*t22
    t24 = t23 + t5
    t15 = t14*t5
    t25 = -t14*t9
    t30 = t0*t14
    t32 = t2*t3
    t34 = t14*t4
    t35 = t2*t4
    t37 = t1*t14
    t39 = -t1*t2
    G = np.empty((n,) + (5,), dtype)
    G_D_orientation = np.zeros((n,) + (5, 5), dtype)
    G_D_obs = np.zeros((n,) + (5, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = f_*t28 - t18*yr - t7*xr
        ddX2_dalpha_r_dalpha_r = -f_*t28 + t18*yr + t7*xr
        ddX2_dalpha_r_domega_r = -f_*t33 - t20*xr - t26*yr
        ddX2_dalpha_r_dkappa_r = t12*yr + t24*xr
        ddX2_domega_r_domega_r = -f_*t28 + t17*yr + t6*xr
        ddX2_domega_r_dkappa_r = t15*yr + t25*xr
        t44 = f_*t30 - t12*xr + t24*yr
        t45 = -f_*t32 - t15*xr + t25*yr
        t46 = -t18*xr + t7*yr
        t47 = f_*t14 - t35*xr + t39*yr
        t48 = -t34*yr + t37*xr
        t50 = f_*t33 + t20*xr + t26*yr
        t51 = -t12*yr - t24*xr
        t52 = -by*f_ - bz*y
        t53 = bx_*y - by*x
        t54 = bx_*f_ + bz*x
        t55 = -X2*x - f_*t44
        t56 = -f_*t45 - t50*x
        t57 = -f_*t46 - t51*x
        t58 = -t44*y
        t59 = -t45*y + t47*x
        t60 = -t46*y + t48*x
        ddX2_dkappa_r_dkappa_r = t18*yr + t7*xr
        Y2 = f_*t2 + t34*xr + t37*yr
        ddY2_domega_r_domega_r = -f_*t2 - t34*xr - t37*yr
        ddY2_domega_r_dkappa_r = t35*yr + t39*xr
        ddY2_dkappa_r_dkappa_r = -t34*xr - t37*yr
        Z2 = -f_*t30 + t12*xr - t24*yr
        ddZ2_domega_r_domega_r = f_*t30 - t11*xr + t23*yr
        ddZ2_domega_r_dkappa_r = -t20*yr + t26*xr
        ddZ2_dkappa_r_dkappa_r = -t12*xr + t24*yr
        G[s, 0] = -X2*f_ - Z2*x
        G[s, 1] = -X2*y + Y2*x
        G[s, 2] = X2*t53 + t44*t52
        G[s, 3] = t45*t52 + t47*t54 + t50*t53
        G[s, 4] = t46*t52 + t48*t54 + t51*t53
        G_D_orientation[s, 0, 2] = t55
        G_D_orientation[s, 0, 3] = t56
        G_D_orientation[s, 0, 4] = t57
        G_D_orientation[s, 1, 2] = t58
        G_D_orientation[s, 1, 3] = t59
        G_D_orientation[s, 1, 4] = t60
        G_D_orientation[s, 2, 0] = t55
        G_D_orientation[s, 2, 1] = t58
        G_D_orientation[s, 2, 2] = ddX2_dalpha_r_dalpha_r*t52 + t44*t53
        G_D_orientation[s, 2, 3] = ddX2_dalpha_r_domega_r*t52 + t45*t53
        G_D_orientation[s, 2, 4] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53
        G_D_orientation[s, 3, 0] = t56
        G_D_orientation[s, 3, 1] = t59
        G_D_orientation[s, 3, 2] = ddX2_dalpha_r_domega_r*t52 + t45*t53
        G_D_orientation[s, 3, 3] = ddX2_domega_r_domega_r*t52 + ddY2_domega_r_domega_r*t54 + ddZ2_domega_r_domega_r*t53
        G_D_orientation[s, 3, 4] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53
        G_D_orientation[s, 4, 0] = t57
        G_D_orientation[s, 4, 1] = t60
        G_D_orientation[s, 4, 2] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53
        G_D_orientation[s, 4, 3] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53
        G_D_orientation[s, 4, 4] = ddX2_dkappa_r_dkappa_r*t52 + ddY2_dkappa_r_dkappa_r*t54 + ddZ2_dkappa_r_dkappa_r*t53
        G_D_obs[s, 0, 0] = -Z2
        G_D_obs[s, 0, 2] = f_*t7 - t12*x
        G_D_obs[s, 0, 3] = f_*t18 + t24*x
        G_D_obs[s, 1, 0] = Y2
        G_D_obs[s, 1, 1] = -X2
        G_D_obs[s, 1, 2] = t34*x + t7*y
        G_D_obs[s, 1, 3] = t18*y + t37*x
        G_D_obs[s, 2, 0] = -X2*by
        G_D_obs[s, 2, 1] = X2*bx_ - bz*t44
        G_D_obs[s, 2, 2] = -t12*t52 - t53*t7
        G_D_obs[s, 2, 3] = -t18*t53 + t24*t52
        G_D_obs[s, 3, 0] = -by*t50 + bz*t47
        G_D_obs[s, 3, 1] = bx_*t50 - bz*t45
        G_D_obs[s, 3, 2] = -t15*t52 + t20*t53 - t35*t54
        G_D_obs[s, 3, 3] = t25*t52 + t26*t53 + t39*t54
        G_D_obs[s, 4, 0] = -by*t51 + bz*t48
        G_D_obs[s, 4, 1] = bx_*t51 - bz*t46
        G_D_obs[s, 4, 2] = -t18*t52 - t24*t53 + t37*t54
        G_D_obs[s, 4, 3] = -t12*t53 - t34*t54 + t52*t7
    return G.reshape(shape + (5,)), G_D_orientation.reshape(shape + (5, 5)), G_D_obs.reshape(shape + (5, 4))


def coplanarity_dependent_gradient_aok_jacobians(obs, f, angles_right, bx, byz):
    """Every output of coplanarity_dependent_gradient_aok w.r.t. every argument (the blocks of jac_phototri_coplanarity_dependent_gradient_aok_casadi).

    Returns jac_G_obs, jac_G_f, jac_G_angles_right, jac_G_bx, jac_G_byz, each (..., rows, cols).
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t0 = cos(alpha_r)
    t4 = sin(kappa_r)
    t10 = t0*t4
    t2 = sin(omega_r)
    t1 = cos(kappa_r)
    t3 = sin(alpha_r)
    t9 = t1*t3
    t17 = t2*t9
    t18 = t10 + t17
    t14 = cos(omega_r)
    t28 = t14*t3
    t5 = t3*t4
    t6 = t2*t5
    t7 = -t0*t1 + t6
    t20 = t10*t14
    t22 = t0*t1
    t26 = t14*t22
    t33 = t0*t2
    t11 = t10*t2
    t12 = t11 + t9
    t23 = -t2*t22
    t24 = t23 + t5
    t15 = t14*t5
    t25 = -t14*t9
    t30 = t0*t14
    t32 = t2*t3
    t34 = t14*t4
    t35 = t2*t4
    t37 = t1*t14
    t39 = -t1*t2
    jac_G_obs = np.zeros((n,) + (5, 4), dtype)
    jac_G_f = np.empty((n,) + (5, 1), dtype)
    jac_G_angles_right = np.empty((n,) + (5, 3), dtype)
    jac_G_bx = np.zeros((n,) + (5, 1), dtype)
    jac_G_byz = np.zeros((n,) + (5, 2), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = f_*t28 - t18*yr - t7*xr
        ddX2_dalpha_r_dalpha_r = -f_*t28 + t18*yr + t7*xr
        ddX2_dalpha_r_domega_r = -f_*t33 - t20*xr - t26*yr
        ddX2_dalpha_r_dkappa_r = t12*yr + t24*xr
        ddX2_domega_r_domega_r = -f_*t28 + t17*yr + t6*xr
        ddX2_domega_r_dkappa_r = t15*yr + t25*xr
        t44 = f_*t30 - t12*xr + t24*yr
        t45 = -f_*t32 - t15*xr + t25*yr
        t46 = -t18*xr + t7*yr
        t47 = f_*t14 - t35*xr + t39*yr
        t48 = -t34*yr + t37*xr
        t50 = f_*t33 + t20*xr + t26*yr
        t51 = -t12*yr - t24*xr
        t52 = -by*f_ - bz*y
        t53 = bx_*y - by*x
        t54 = bx_*f_ + bz*x
        t55 = -X2*x - f_*t44
        t56 = -f_*t45 - t50*x
        t57 = -f_*t46 - t51*x
        t58 = -t44*y
        t59 = -t45*y + t47*x
        t60 = -t46*y + t48*x
        ddX2_dkappa_r_dkappa_r = t18*yr + t7*xr
        Y2 = f_*t2 + t34*xr + t37*yr
        ddY2_domega_r_domega_r = -f_*t2 - t34*xr - t37*yr
        ddY2_domega_r_dkappa_r = t35*yr + t39*xr
        ddY2_dkappa_r_dkappa_r = -t34*xr - t37*yr
        Z2 = -f_*t30 + t12*xr - t24*yr
        ddZ2_domega_r_domega_r = f_*t30 - t11*xr + t23*yr
        ddZ2_domega_r_dkappa_r = -t20*yr + t26*xr
        ddZ2_dkappa_r_dkappa_r = -t12*xr + t24*yr
        jac_G_obs[s, 0, 0] = -Z2
        jac_G_obs[s, 0, 2] = f_*t7 - t12*x
        jac_G_obs[s, 0, 3] = f_*t18 + t24*x
        jac_G_obs[s, 1, 0] = Y2
        jac_G_obs[s, 1, 1] = -X2
        jac_G_obs[s, 1, 2] = t34*x + t7*y
        jac_G_obs[s, 1, 3] = t18*y + t37*x
        jac_G_obs[s, 2, 0] = -X2*by
        jac_G_obs[s, 2, 1] = X2*bx_ - bz*t44
        jac_G_obs[s, 2, 2] = -t12*t52 - t53*t7
        jac_G_obs[s, 2, 3] = -t18*t53 + t24*t52
        jac_G_obs[s, 3, 0] = -by*t50 + bz*t47
        jac_G_obs[s, 3, 1] = bx_*t50 - bz*t45
        jac_G_obs[s, 3, 2] = -t15*t52 + t20*t53 - t35*t54
        jac_G_obs[s, 3, 3] = t25*t52 + t26*t53 + t39*t54
        jac_G_obs[s, 4, 0] = -by*t51 + bz*t48
        jac_G_obs[s, 4, 1] = bx_*t51 - bz*t46
        jac_G_obs[s, 4, 2] = -t18*t52 - t24*t53 + t37*t54
        jac_G_obs[s, 4, 3] = -t12*t53 - t34*t54 + t52*t7
        jac_G_f[s, 0, 0] = -X2 - f_*t28 + t30*x
        jac_G_f[s, 1, 0] = t2*x - t28*y
        jac_G_f[s, 2, 0] = -by*t44 + t28*t53 + t30*t52
        jac_G_f[s, 3, 0] = bx_*t47 - by*t45 + t14*t54 - t32*t52 + t33*t53
        jac_G_f[s, 4, 0] = bx_*t48 - by*t46
        jac_G_angles_right[s, 0, 0] = t55
        jac_G_angles_right[s, 0, 1] = t56
        jac_G_angles_right[s, 0, 2] = t57
        jac_G_angles_right[s, 1, 0] = t58
        jac_G_angles_right[s, 1, 1] = t59
        jac_G_angles_right[s, 1, 2] = t60
        jac_G_angles_right[s, 2, 0] = ddX2_dalpha_r_dalpha_r*t52 + t44*t53
        jac_G_angles_right[s, 2, 1] = ddX2_dalpha_r_domega_r*t52 + t45*t53
        jac_G_angles_right[s, 2, 2] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53
        jac_G_angles_right[s, 3, 0] = ddX2_dalpha_r_domega_r*t52 + t45*t53
        jac_G_angles_right[s, 3, 1] = ddX2_domega_r_domega_r*t52 + ddY2_domega_r_domega_r*t54 + ddZ2_domega_r_domega_r*t53
        jac_G_angles_right[s, 3, 2] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53
        jac_G_angles_right[s, 4, 0] = ddX2_dalpha_r_dkappa_r*t52 + t46*t53
        jac_G_angles_right[s, 4, 1] = ddX2_domega_r_dkappa_r*t52 + ddY2_domega_r_dkappa_r*t54 + ddZ2_domega_r_dkappa_r*t53
        jac_G_angles_right[s, 4, 2] = ddX2_dkappa_r_dkappa_r*t52 + ddY2_dkappa_r_dkappa_r*t54 + ddZ2_dkappa_r_dkappa_r*t53
        jac_G_bx[s, 2, 0] = X2*y
        jac_G_bx[s, 3, 0] = f_*t47 + t50*y
        jac_G_bx[s, 4, 0] = f_*t48 + t51*y
        jac_G_byz[s, 2, 0] = t55
        jac_G_byz[s, 2, 1] = t58
        jac_G_byz[s, 3, 0] = t56
        jac_G_byz[s, 3, 1] = t59
        jac_G_byz[s, 4, 0] = t57
        jac_G_byz[s, 4, 1] = t60
    return jac_G_obs.reshape(shape + (5, 4)), jac_G_f.reshape(shape + (5, 1)), jac_G_angles_right.reshape(shape + (5, 3)), jac_G_bx.reshape(shape + (5, 1)), jac_G_byz.reshape(shape + (5, 2))


def coplanarity_independent_opk(obs, f, angles_left, angles_right, bx):
    """Coplanarity condition, independent pair (base along X, angles of both photos), omega-phi-kappa.

    F = bx (Y1' Z2' - Z1' Y2'). Angles: omega-phi-kappa (Western practice): M = R_x(omega)
    R_y(phi) R_z(kappa), all right-handed.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (omega, phi, kappa)
        angles_right: (..., 3) [rad] right photo's angles (omega, phi, kappa)
        bx: (...) [model units] base component along the model X axis (sets the scale)

    Returns:
        F: (...) 1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
        F_D_angles: (..., 1, 6) 1x6 Jacobian, row-major: [6*i + j] = d F[i] / d col j; 1x6: columns the left angles, then the right angles
        F_D_obs: (..., 1, 4) 1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
    """
    (obs, f, angles_left, angles_right, bx,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, bx,), ((4,), (), (3,), (3,), ()), ['obs', 'f', 'angles_left', 'angles_right', 'bx'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    t10 = sin(omega_l)
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    t2 = t0*t1
    db1_l_dphi_l = t10*t2
    t5 = sin(kappa_l)
    t6 = t1*t5
    db2_l_dphi_l = -t10*t6
    t3 = sin(phi_l)
    db3_l_dphi_l = t10*t3
    t9 = cos(omega_l)
    dc1_l_dphi_l = -t2*t9
    dc2_l_dphi_l = t6*t9
    dc3_l_dphi_l = -t3*t9
    t18 = cos(kappa_r)
    t19 = cos(phi_r)
    t20 = t18*t19
    t28 = sin(omega_r)
    db1_r_dphi_r = t20*t28
    t23 = sin(kappa_r)
    t24 = t19*t23
    db2_r_dphi_r = -t24*t28
    t21 = sin(phi_r)
    db3_r_dphi_r = t21*t28
    t27 = cos(omega_r)
    dc1_r_dphi_r = -t20*t27
    dc2_r_dphi_r = t24*t27
    dc3_r_dphi_r = -t21*t27
    t4 = t0*t3
    t11 = t10*t4 + t5*t9
    t8 = t3*t5
    t14 = t0*t9 - t10*t8
    t16 = -t1*t10
    t12 = -t0*t3*t9 + t10*t5
    t15 = t0*t10 + t8*t9
    t17 = t1*t9
    t22 = t18*t21
    t29 = t22*t28 + t23*t27
    t26 = t21*t23
    t32 = t18*t27 - t26*t28
    t34 = -t19*t28
    t30 = -t18*t21*t27 + t23*t28
    t33 = t18*t28 + t26*t27
    t35 = t19*t27
    F = np.empty((n,) + (), dtype)
    F_D_angles = np.empty((n,) + (1, 6), dtype)
    F_D_obs = np.empty((n,) + (1, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        Y1 = -f_*t16 + t11*x + t14*y
        dY1_domega_l = f_*t17 - t12*x - t15*y
        dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_
        dY1_dkappa_l = -t11*y + t14*x
        Z1 = -f_*t17 + t12*x + t15*y
        dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_
        dZ1_dkappa_l = -t12*y + t15*x
        Y2 = -f_*t34 + t29*xr + t32*yr
        dY2_domega_r = f_*t35 - t30*xr - t33*yr
        dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_
        dY2_dkappa_r = -t29*yr + t32*xr
        Z2 = -f_*t35 + t30*xr + t33*yr
        dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_
        dZ2_dkappa_r = -t30*yr + t33*xr
        t36 = Y2*bx_
        t37 = Y1*bx_
        t38 = Z1*bx_
        F[s] = bx_*(Y1*Z2 - Y2*Z1)
        F_D_angles[s, 0, 0] = -Y1*t36 + Z2*bx_*dY1_domega_l
        F_D_angles[s, 0, 1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36
        F_D_angles[s, 0, 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36
        F_D_angles[s, 0, 3] = Y2*t37 - dY2_domega_r*t38
        F_D_angles[s, 0, 4] = -dY2_dphi_r*t38 + dZ2_dphi_r*t37
        F_D_angles[s, 0, 5] = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37
        F_D_obs[s, 0, 0] = Z2*bx_*t11 - t12*t36
        F_D_obs[s, 0, 1] = Z2*bx_*t14 - t15*t36
        F_D_obs[s, 0, 2] = -t29*t38 + t30*t37
        F_D_obs[s, 0, 3] = -t32*t38 + t33*t37
    return F.reshape(shape + ()), F_D_angles.reshape(shape + (1, 6)), F_D_obs.reshape(shape + (1, 4))


def coplanarity_independent_opk_jacobians(obs, f, angles_left, angles_right, bx):
    """Every output of coplanarity_independent_opk w.r.t. every argument (the blocks of jac_phototri_coplanarity_independent_opk_casadi).

    Returns jac_F_obs, jac_F_f, jac_F_angles_left, jac_F_angles_right, jac_F_bx, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, bx,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, bx,), ((4,), (), (3,), (3,), ()), ['obs', 'f', 'angles_left', 'angles_right', 'bx'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    t10 = sin(omega_l)
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    t2 = t0*t1
    db1_l_dphi_l = t10*t2
    t5 = sin(kappa_l)
    t6 = t1*t5
    db2_l_dphi_l = -t10*t6
    t3 = sin(phi_l)
    db3_l_dphi_l = t10*t3
    t9 = cos(omega_l)
    dc1_l_dphi_l = -t2*t9
    dc2_l_dphi_l = t6*t9
    dc3_l_dphi_l = -t3*t9
    t18 = cos(kappa_r)
    t19 = cos(phi_r)
    t20 = t18*t19
    t28 = sin(omega_r)
    db1_r_dphi_r = t20*t28
    t23 = sin(kappa_r)
    t24 = t19*t23
    db2_r_dphi_r = -t24*t28
    t21 = sin(phi_r)
    db3_r_dphi_r = t21*t28
    t27 = cos(omega_r)
    dc1_r_dphi_r = -t20*t27
    dc2_r_dphi_r = t24*t27
    dc3_r_dphi_r = -t21*t27
    t4 = t0*t3
    t11 = t10*t4 + t5*t9
    t8 = t3*t5
    t14 = t0*t9 - t10*t8
    t16 = -t1*t10
    t12 = -t0*t3*t9 + t10*t5
    t15 = t0*t10 + t8*t9
    t17 = t1*t9
    t22 = t18*t21
    t29 = t22*t28 + t23*t27
    t26 = t21*t23
    t32 = t18*t27 - t26*t28
    t34 = -t19*t28
    t30 = -t18*t21*t27 + t23*t28
    t33 = t18*t28 + t26*t27
    t35 = t19*t27
    jac_F_obs = np.empty((n,) + (1, 4), dtype)
    jac_F_f = np.empty((n,) + (1, 1), dtype)
    jac_F_angles_left = np.empty((n,) + (1, 3), dtype)
    jac_F_angles_right = np.empty((n,) + (1, 3), dtype)
    jac_F_bx = np.empty((n,) + (1, 1), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        Y1 = -f_*t16 + t11*x + t14*y
        dY1_domega_l = f_*t17 - t12*x - t15*y
        dY1_dphi_l = db1_l_dphi_l*x + db2_l_dphi_l*y - db3_l_dphi_l*f_
        dY1_dkappa_l = -t11*y + t14*x
        Z1 = -f_*t17 + t12*x + t15*y
        dZ1_dphi_l = dc1_l_dphi_l*x + dc2_l_dphi_l*y - dc3_l_dphi_l*f_
        dZ1_dkappa_l = -t12*y + t15*x
        Y2 = -f_*t34 + t29*xr + t32*yr
        dY2_domega_r = f_*t35 - t30*xr - t33*yr
        dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_
        dY2_dkappa_r = -t29*yr + t32*xr
        Z2 = -f_*t35 + t30*xr + t33*yr
        dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_
        dZ2_dkappa_r = -t30*yr + t33*xr
        t36 = Y2*bx_
        t37 = Y1*bx_
        t38 = Z1*bx_
        jac_F_obs[s, 0, 0] = Z2*bx_*t11 - t12*t36
        jac_F_obs[s, 0, 1] = Z2*bx_*t14 - t15*t36
        jac_F_obs[s, 0, 2] = -t29*t38 + t30*t37
        jac_F_obs[s, 0, 3] = -t32*t38 + t33*t37
        jac_F_f[s, 0, 0] = Y2*bx_*t17 + Z1*bx_*t34 - Z2*bx_*t16 - t35*t37
        jac_F_angles_left[s, 0, 0] = -Y1*t36 + Z2*bx_*dY1_domega_l
        jac_F_angles_left[s, 0, 1] = Z2*bx_*dY1_dphi_l - dZ1_dphi_l*t36
        jac_F_angles_left[s, 0, 2] = Z2*bx_*dY1_dkappa_l - dZ1_dkappa_l*t36
        jac_F_angles_right[s, 0, 0] = Y2*t37 - dY2_domega_r*t38
        jac_F_angles_right[s, 0, 1] = -dY2_dphi_r*t38 + dZ2_dphi_r*t37
        jac_F_angles_right[s, 0, 2] = -dY2_dkappa_r*t38 + dZ2_dkappa_r*t37
        jac_F_bx[s, 0, 0] = Y1*Z2 - Y2*Z1
    return jac_F_obs.reshape(shape + (1, 4)), jac_F_f.reshape(shape + (1, 1)), jac_F_angles_left.reshape(shape + (1, 3)), jac_F_angles_right.reshape(shape + (1, 3)), jac_F_bx.reshape(shape + (1, 1))


def coplanarity_dependent_opk(obs, f, angles_right, bx, byz):
    """Coplanarity condition, dependent pair (left photo fixed; by, bz, right angles), omega-phi-kappa.

    F = b . (r1 x r2) with r1 = (x, y, -f). Angles: omega-phi-kappa (Western practice): M =
    R_x(omega) R_y(phi) R_z(kappa), all right-handed.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_right: (..., 3) [rad] right photo's angles (omega, phi, kappa)
        bx: (...) [model units] base component along X (fixed: sets the scale)
        byz: (..., 2) [model units] base components (by, bz)

    Returns:
        F: (...) 1 values [model units * mm^2]: coplanarity misclosure b . (r1 x r2)
        F_D_orientation: (..., 1, 5) 1x5 Jacobian, row-major: [5*i + j] = d F[i] / d col j; 1x5: columns by, bz, then the right angles
        F_D_obs: (..., 1, 4) 1x4 Jacobian, row-major: [4*i + j] = d F[i] / d col j; 1x4: columns x, y, x', y'
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t10 = sin(omega_r)
    t0 = cos(kappa_r)
    t1 = cos(phi_r)
    t2 = t0*t1
    db1_r_dphi_r = t10*t2
    t5 = sin(kappa_r)
    t6 = t1*t5
    db2_r_dphi_r = -t10*t6
    t3 = sin(phi_r)
    db3_r_dphi_r = t10*t3
    t9 = cos(omega_r)
    dc1_r_dphi_r = -t2*t9
    dc2_r_dphi_r = t6*t9
    dc3_r_dphi_r = -t3*t9
    t4 = t0*t3
    t8 = t3*t5
    t11 = t10*t4 + t5*t9
    t14 = t0*t9 - t10*t8
    t16 = -t1*t10
    t12 = -t0*t3*t9 + t10*t5
    t15 = t0*t10 + t8*t9
    t17 = t1*t9
    F = np.empty((n,) + (), dtype)
    F_D_orientation = np.empty((n,) + (1, 5), dtype)
    F_D_obs = np.empty((n,) + (1, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = -f_*t3 + t2*xr - t6*yr
        dX2_dphi_r = -f_*t1 - t4*xr + t8*yr
        dX2_dkappa_r = -t2*yr - t6*xr
        Y2 = -f_*t16 + t11*xr + t14*yr
        dY2_domega_r = f_*t17 - t12*xr - t15*yr
        dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_
        dY2_dkappa_r = -t11*yr + t14*xr
        Z2 = -f_*t17 + t12*xr + t15*yr
        dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_
        dZ2_dkappa_r = -t12*yr + t15*xr
        t18 = -X2*f_ - Z2*x
        t19 = -X2*y + Y2*x
        t20 = bx_*f_ + bz*x
        t21 = bx_*y - by*x
        t22 = -by*f_ - bz*y
        F[s] = bx_*(Y2*f_ + Z2*y) + by*t18 + bz*t19
        F_D_orientation[s, 0, 0] = t18
        F_D_orientation[s, 0, 1] = t19
        F_D_orientation[s, 0, 2] = Y2*t21 + dY2_domega_r*t20
        F_D_orientation[s, 0, 3] = dX2_dphi_r*t22 + dY2_dphi_r*t20 + dZ2_dphi_r*t21
        F_D_orientation[s, 0, 4] = dX2_dkappa_r*t22 + dY2_dkappa_r*t20 + dZ2_dkappa_r*t21
        F_D_obs[s, 0, 0] = Y2*bz - Z2*by
        F_D_obs[s, 0, 1] = -X2*bz + Z2*bx_
        F_D_obs[s, 0, 2] = t11*t20 + t12*t21 + t2*t22
        F_D_obs[s, 0, 3] = t14*t20 + t15*t21 - t22*t6
    return F.reshape(shape + ()), F_D_orientation.reshape(shape + (1, 5)), F_D_obs.reshape(shape + (1, 4))


def coplanarity_dependent_opk_jacobians(obs, f, angles_right, bx, byz):
    """Every output of coplanarity_dependent_opk w.r.t. every argument (the blocks of jac_phototri_coplanarity_dependent_opk_casadi).

    Returns jac_F_obs, jac_F_f, jac_F_angles_right, jac_F_bx, jac_F_byz, each (..., rows, cols).
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t10 = sin(omega_r)
    t0 = cos(kappa_r)
    t1 = cos(phi_r)
    t2 = t0*t1
    db1_r_dphi_r = t10*t2
    t5 = sin(kappa_r)
    t6 = t1*t5
    db2_r_dphi_r = -t10*t6
    t3 = sin(phi_r)
    db3_r_dphi_r = t10*t3
    t9 = cos(omega_r)
    dc1_r_dphi_r = -t2*t9
    dc2_r_dphi_r = t6*t9
    dc3_r_dphi_r = -t3*t9
    t4 = t0*t3
    t8 = t3*t5
    t11 = t10*t4 + t5*t9
    t14 = t0*t9 - t10*t8
    t16 = -t1*t10
    t12 = -t0*t3*t9 + t10*t5
    t15 = t0*t10 + t8*t9
    t17 = t1*t9
    jac_F_obs = np.empty((n,) + (1, 4), dtype)
    jac_F_f = np.empty((n,) + (1, 1), dtype)
    jac_F_angles_right = np.empty((n,) + (1, 3), dtype)
    jac_F_bx = np.empty((n,) + (1, 1), dtype)
    jac_F_byz = np.empty((n,) + (1, 2), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = -f_*t3 + t2*xr - t6*yr
        dX2_dphi_r = -f_*t1 - t4*xr + t8*yr
        dX2_dkappa_r = -t2*yr - t6*xr
        Y2 = -f_*t16 + t11*xr + t14*yr
        dY2_domega_r = f_*t17 - t12*xr - t15*yr
        dY2_dphi_r = db1_r_dphi_r*xr + db2_r_dphi_r*yr - db3_r_dphi_r*f_
        dY2_dkappa_r = -t11*yr + t14*xr
        Z2 = -f_*t17 + t12*xr + t15*yr
        dZ2_dphi_r = dc1_r_dphi_r*xr + dc2_r_dphi_r*yr - dc3_r_dphi_r*f_
        dZ2_dkappa_r = -t12*yr + t15*xr
        t18 = -by*f_ - bz*y
        t19 = bx_*f_ + bz*x
        t20 = bx_*y - by*x
        jac_F_obs[s, 0, 0] = Y2*bz - Z2*by
        jac_F_obs[s, 0, 1] = -X2*bz + Z2*bx_
        jac_F_obs[s, 0, 2] = t11*t19 + t12*t20 + t18*t2
        jac_F_obs[s, 0, 3] = t14*t19 + t15*t20 - t18*t6
        jac_F_f[s, 0, 0] = -X2*by + Y2*bx_ - t16*t19 - t17*t20 - t18*t3
        jac_F_angles_right[s, 0, 0] = Y2*t20 + dY2_domega_r*t19
        jac_F_angles_right[s, 0, 1] = dX2_dphi_r*t18 + dY2_dphi_r*t19 + dZ2_dphi_r*t20
        jac_F_angles_right[s, 0, 2] = dX2_dkappa_r*t18 + dY2_dkappa_r*t19 + dZ2_dkappa_r*t20
        jac_F_bx[s, 0, 0] = Y2*f_ + Z2*y
        jac_F_byz[s, 0, 0] = -X2*f_ - Z2*x
        jac_F_byz[s, 0, 1] = -X2*y + Y2*x
    return jac_F_obs.reshape(shape + (1, 4)), jac_F_f.reshape(shape + (1, 1)), jac_F_angles_right.reshape(shape + (1, 3)), jac_F_bx.reshape(shape + (1, 1)), jac_F_byz.reshape(shape + (1, 2))


def coplanarity_dependent_gradient_opk(obs, f, angles_right, bx, byz):
    """Gradient of the dependent-pair coplanarity condition w.r.t. (by, bz, right angles) and its second derivatives, omega-phi-kappa.

    G = dF/d(by, bz, angles_right) with F of coplanarity_dependent; G_D_orientation =
    d2F/drho2 (5x5, symmetric), G_D_obs = d2F/drho dlambda (5x4): the derivatives behind
    dg/drho and dg/dlambda of the relative orientation's normal equations. Angles: omega-
    phi-kappa (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_right: (..., 3) [rad] right photo's angles (omega, phi, kappa)
        bx: (...) [model units] base component along X (fixed: sets the scale)
        byz: (..., 2) [model units] base components (by, bz)

    Returns:
        G: (..., 5) 5 values [model units * mm^2 per unit of (by, bz, angles)]: dF/d(by, bz, angles_right)
        G_D_orientation: (..., 5, 5) 5x5 Jacobian, row-major: [5*i + j] = d G[i] / d col j; 5x5: columns by, bz, then the right angles
        G_D_obs: (..., 5, 4) 5x4 Jacobian, row-major: [4*i + j] = d G[i] / d col j; 5x4: columns x, y, x', y'
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t11 = cos(omega_r)
    t0 = cos(kappa_r)
    t3 = sin(phi_r)
    t4 = t0*t3
    ddc1_r_dphi_r_dphi_r = t11*t4
    t1 = cos(phi_r)
    t2 = t0*t1
    t6 = sin(kappa_r)
    t7 = t1*t6
    t10 = t3*t6
    t12 = sin(omega_r)
    t13 = t12*t4
    t14 = t11*t6 + t13
    t18 = t10*t12
    t19 = -t0*t11 + t18
    t30 = t1*t12
    t15 = -t0*t11*t3 + t12*t6
    t17 = t12*t2
    t22 = t11*t2
    t23 = t10*t11
    t24 = t0*t12 + t23
    t26 = -t12*t7
    t27 = t11*t7
    t32 = t1*t11
    t34 = t12*t3
    t35 = t11*t3
    G = np.empty((n,) + (5,), dtype)
    G_D_orientation = np.zeros((n,) + (5, 5), dtype)
    G_D_obs = np.zeros((n,) + (5, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = -f_*t3 + t2*xr - t7*yr
        ddX2_dphi_r_dphi_r = f_*t3 - t2*xr + t7*yr
        ddX2_dphi_r_dkappa_r = t10*xr + t4*yr
        ddX2_dkappa_r_dkappa_r = -t2*xr + t7*yr
        Y2 = f_*t30 + t14*xr - t19*yr
        t38 = -f_*t1 + t10*yr - t4*xr
        t39 = -t2*yr - t7*xr
        t40 = f_*t32 - t15*xr - t24*yr
        t41 = -f_*t34 + t17*xr + t26*yr
        t42 = -t14*yr - t19*xr
        t44 = f_*t35 - t22*xr + t27*yr
        t45 = -t15*yr + t24*xr
        t46 = bx_*f_ + bz*x
        t47 = bx_*y - by*x
        t48 = -by*f_ - bz*y
        t49 = -Y2*x
        t50 = -f_*t38 - t44*x
        t51 = -f_*t39 - t45*x
        t52 = t40*x
        t53 = -t38*y + t41*x
        t54 = -t39*y + t42*x
        ddY2_domega_r_domega_r = -f_*t30 - t14*xr + t19*yr
        ddY2_domega_r_dphi_r = -f_*t35 + t22*xr - t27*yr
        ddY2_domega_r_dkappa_r = t15*yr - t24*xr
        ddY2_dphi_r_dphi_r = -f_*t30 - t13*xr + t18*yr
        ddY2_dphi_r_dkappa_r = -t17*yr + t26*xr
        ddY2_dkappa_r_dkappa_r = -t14*xr + t19*yr
        Z2 = -f_*t32 + t15*xr + t24*yr
        ddZ2_dphi_r_dphi_r = ddc1_r_dphi_r_dphi_r*xr + f_*t32 - t23*yr
        ddZ2_dphi_r_dkappa_r = t22*yr + t27*xr
        ddZ2_dkappa_r_dkappa_r = -t15*xr - t24*yr
        G[s, 0] = -X2*f_ - Z2*x
        G[s, 1] = -X2*y + Y2*x
        G[s, 2] = Y2*t47 + t40*t46
        G[s, 3] = t38*t48 + t41*t46 + t44*t47
        G[s, 4] = t39*t48 + t42*t46 + t45*t47
        G_D_orientation[s, 0, 2] = t49
        G_D_orientation[s, 0, 3] = t50
        G_D_orientation[s, 0, 4] = t51
        G_D_orientation[s, 1, 2] = t52
        G_D_orientation[s, 1, 3] = t53
        G_D_orientation[s, 1, 4] = t54
        G_D_orientation[s, 2, 0] = t49
        G_D_orientation[s, 2, 1] = t52
        G_D_orientation[s, 2, 2] = ddY2_domega_r_domega_r*t46 + t40*t47
        G_D_orientation[s, 2, 3] = ddY2_domega_r_dphi_r*t46 + t41*t47
        G_D_orientation[s, 2, 4] = ddY2_domega_r_dkappa_r*t46 + t42*t47
        G_D_orientation[s, 3, 0] = t50
        G_D_orientation[s, 3, 1] = t53
        G_D_orientation[s, 3, 2] = ddY2_domega_r_dphi_r*t46 + t41*t47
        G_D_orientation[s, 3, 3] = ddX2_dphi_r_dphi_r*t48 + ddY2_dphi_r_dphi_r*t46 + ddZ2_dphi_r_dphi_r*t47
        G_D_orientation[s, 3, 4] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47
        G_D_orientation[s, 4, 0] = t51
        G_D_orientation[s, 4, 1] = t54
        G_D_orientation[s, 4, 2] = ddY2_domega_r_dkappa_r*t46 + t42*t47
        G_D_orientation[s, 4, 3] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47
        G_D_orientation[s, 4, 4] = ddX2_dkappa_r_dkappa_r*t48 + ddY2_dkappa_r_dkappa_r*t46 + ddZ2_dkappa_r_dkappa_r*t47
        G_D_obs[s, 0, 0] = -Z2
        G_D_obs[s, 0, 2] = -f_*t2 - t15*x
        G_D_obs[s, 0, 3] = f_*t7 - t24*x
        G_D_obs[s, 1, 0] = Y2
        G_D_obs[s, 1, 1] = -X2
        G_D_obs[s, 1, 2] = t14*x - t2*y
        G_D_obs[s, 1, 3] = -t19*x + t7*y
        G_D_obs[s, 2, 0] = -Y2*by + bz*t40
        G_D_obs[s, 2, 1] = Y2*bx_
        G_D_obs[s, 2, 2] = t14*t47 - t15*t46
        G_D_obs[s, 2, 3] = -t19*t47 - t24*t46
        G_D_obs[s, 3, 0] = -by*t44 + bz*t41
        G_D_obs[s, 3, 1] = bx_*t44 - bz*t38
        G_D_obs[s, 3, 2] = t17*t46 - t22*t47 - t4*t48
        G_D_obs[s, 3, 3] = t10*t48 + t26*t46 + t27*t47
        G_D_obs[s, 4, 0] = -by*t45 + bz*t42
        G_D_obs[s, 4, 1] = bx_*t45 - bz*t39
        G_D_obs[s, 4, 2] = -t19*t46 + t24*t47 - t48*t7
        G_D_obs[s, 4, 3] = -t14*t46 - t15*t47 - t2*t48
    return G.reshape(shape + (5,)), G_D_orientation.reshape(shape + (5, 5)), G_D_obs.reshape(shape + (5, 4))


def coplanarity_dependent_gradient_opk_jacobians(obs, f, angles_right, bx, byz):
    """Every output of coplanarity_dependent_gradient_opk w.r.t. every argument (the blocks of jac_phototri_coplanarity_dependent_gradient_opk_casadi).

    Returns jac_G_obs, jac_G_f, jac_G_angles_right, jac_G_bx, jac_G_byz, each (..., rows, cols).
    """
    (obs, f, angles_right, bx, byz,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_right, bx, byz,), ((4,), (), (3,), (), (2,)), ['obs', 'f', 'angles_right', 'bx', 'byz'],
        [True, False, False, False, False])
    f_ = f
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx_ = bx
    by = byz[..., 0]
    bz = byz[..., 1]
    t11 = cos(omega_r)
    t0 = cos(kappa_r)
    t3 = sin(phi_r)
    t4 = t0*t3
    ddc1_r_dphi_r_dphi_r = t11*t4
    t1 = cos(phi_r)
    t2 = t0*t1
    t6 = sin(kappa_r)
    t7 = t1*t6
    t10 = t3*t6
    t12 = sin(omega_r)
    t13 = t12*t4
    t14 = t11*t6 + t13
    t18 = t10*t12
    t19 = -t0*t11 + t18
    t30 = t1*t12
    t15 = -t0*t11*t3 + t12*t6
    t17 = t12*t2
    t22 = t11*t2
    t23 = t10*t11
    t24 = t0*t12 + t23
    t26 = -t12*t7
    t27 = t11*t7
    t32 = t1*t11
    t34 = t12*t3
    t35 = t11*t3
    jac_G_obs = np.zeros((n,) + (5, 4), dtype)
    jac_G_f = np.empty((n,) + (5, 1), dtype)
    jac_G_angles_right = np.empty((n,) + (5, 3), dtype)
    jac_G_bx = np.zeros((n,) + (5, 1), dtype)
    jac_G_byz = np.zeros((n,) + (5, 2), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X2 = -f_*t3 + t2*xr - t7*yr
        ddX2_dphi_r_dphi_r = f_*t3 - t2*xr + t7*yr
        ddX2_dphi_r_dkappa_r = t10*xr + t4*yr
        ddX2_dkappa_r_dkappa_r = -t2*xr + t7*yr
        Y2 = f_*t30 + t14*xr - t19*yr
        t38 = -f_*t1 + t10*yr - t4*xr
        t39 = -t2*yr - t7*xr
        t40 = f_*t32 - t15*xr - t24*yr
        t41 = -f_*t34 + t17*xr + t26*yr
        t42 = -t14*yr - t19*xr
        t44 = f_*t35 - t22*xr + t27*yr
        t45 = -t15*yr + t24*xr
        t46 = bx_*f_ + bz*x
        t47 = bx_*y - by*x
        t48 = -by*f_ - bz*y
        t49 = -Y2*x
        t50 = -f_*t38 - t44*x
        t51 = -f_*t39 - t45*x
        t52 = t40*x
        t53 = -t38*y + t41*x
        t54 = -t39*y + t42*x
        ddY2_domega_r_domega_r = -f_*t30 - t14*xr + t19*yr
        ddY2_domega_r_dphi_r = -f_*t35 + t22*xr - t27*yr
        ddY2_domega_r_dkappa_r = t15*yr - t24*xr
        ddY2_dphi_r_dphi_r = -f_*t30 - t13*xr + t18*yr
        ddY2_dphi_r_dkappa_r = -t17*yr + t26*xr
        ddY2_dkappa_r_dkappa_r = -t14*xr + t19*yr
        Z2 = -f_*t32 + t15*xr + t24*yr
        ddZ2_dphi_r_dphi_r = ddc1_r_dphi_r_dphi_r*xr + f_*t32 - t23*yr
        ddZ2_dphi_r_dkappa_r = t22*yr + t27*xr
        ddZ2_dkappa_r_dkappa_r = -t15*xr - t24*yr
        jac_G_obs[s, 0, 0] = -Z2
        jac_G_obs[s, 0, 2] = -f_*t2 - t15*x
        jac_G_obs[s, 0, 3] = f_*t7 - t24*x
        jac_G_obs[s, 1, 0] = Y2
        jac_G_obs[s, 1, 1] = -X2
        jac_G_obs[s, 1, 2] = t14*x - t2*y
        jac_G_obs[s, 1, 3] = -t19*x + t7*y
        jac_G_obs[s, 2, 0] = -Y2*by + bz*t40
        jac_G_obs[s, 2, 1] = Y2*bx_
        jac_G_obs[s, 2, 2] = t14*t47 - t15*t46
        jac_G_obs[s, 2, 3] = -t19*t47 - t24*t46
        jac_G_obs[s, 3, 0] = -by*t44 + bz*t41
        jac_G_obs[s, 3, 1] = bx_*t44 - bz*t38
        jac_G_obs[s, 3, 2] = t17*t46 - t22*t47 - t4*t48
        jac_G_obs[s, 3, 3] = t10*t48 + t26*t46 + t27*t47
        jac_G_obs[s, 4, 0] = -by*t45 + bz*t42
        jac_G_obs[s, 4, 1] = bx_*t45 - bz*t39
        jac_G_obs[s, 4, 2] = -t19*t46 + t24*t47 - t48*t7
        jac_G_obs[s, 4, 3] = -t14*t46 - t15*t47 - t2*t48
        jac_G_f[s, 0, 0] = -X2 + f_*t3 + t32*x
        jac_G_f[s, 1, 0] = t3*y + t30*x
        jac_G_f[s, 2, 0] = bx_*t40 + t30*t47 + t32*t46
        jac_G_f[s, 3, 0] = bx_*t41 - by*t38 - t1*t48 - t34*t46 + t35*t47
        jac_G_f[s, 4, 0] = bx_*t42 - by*t39
        jac_G_angles_right[s, 0, 0] = t49
        jac_G_angles_right[s, 0, 1] = t50
        jac_G_angles_right[s, 0, 2] = t51
        jac_G_angles_right[s, 1, 0] = t52
        jac_G_angles_right[s, 1, 1] = t53
        jac_G_angles_right[s, 1, 2] = t54
        jac_G_angles_right[s, 2, 0] = ddY2_domega_r_domega_r*t46 + t40*t47
        jac_G_angles_right[s, 2, 1] = ddY2_domega_r_dphi_r*t46 + t41*t47
        jac_G_angles_right[s, 2, 2] = ddY2_domega_r_dkappa_r*t46 + t42*t47
        jac_G_angles_right[s, 3, 0] = ddY2_domega_r_dphi_r*t46 + t41*t47
        jac_G_angles_right[s, 3, 1] = ddX2_dphi_r_dphi_r*t48 + ddY2_dphi_r_dphi_r*t46 + ddZ2_dphi_r_dphi_r*t47
        jac_G_angles_right[s, 3, 2] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47
        jac_G_angles_right[s, 4, 0] = ddY2_domega_r_dkappa_r*t46 + t42*t47
        jac_G_angles_right[s, 4, 1] = ddX2_dphi_r_dkappa_r*t48 + ddY2_dphi_r_dkappa_r*t46 + ddZ2_dphi_r_dkappa_r*t47
        jac_G_angles_right[s, 4, 2] = ddX2_dkappa_r_dkappa_r*t48 + ddY2_dkappa_r_dkappa_r*t46 + ddZ2_dkappa_r_dkappa_r*t47
        jac_G_bx[s, 2, 0] = Y2*y + f_*t40
        jac_G_bx[s, 3, 0] = f_*t41 + t44*y
        jac_G_bx[s, 4, 0] = f_*t42 + t45*y
        jac_G_byz[s, 2, 0] = t49
        jac_G_byz[s, 2, 1] = t52
        jac_G_byz[s, 3, 0] = t50
        jac_G_byz[s, 3, 1] = t53
        jac_G_byz[s, 4, 0] = t51
        jac_G_byz[s, 4, 1] = t54
    return jac_G_obs.reshape(shape + (5, 4)), jac_G_f.reshape(shape + (5, 1)), jac_G_angles_right.reshape(shape + (5, 3)), jac_G_bx.reshape(shape + (5, 1)), jac_G_byz.reshape(shape + (5, 2))
