"""generated from derive/model_point.py by templates/python/family.py.jinja; do not edit; run `make generate`.

numpy kernels of the model_point family: Model point of a stereo pair from the four image coordinates (eqs 13-16).

Every function broadcasts over leading axes: an argument of size n has shape (..., n), a
3x3 matrix (..., 3, 3), a scalar (...); outputs likewise, a Jacobian block of an output of
size r w.r.t. c columns has shape (..., r, c). The dtype follows the inputs, so complex
inputs give complex-step derivatives. A kernel with per-point arguments evaluates the
points in chunks (see _support.prepare_batch), after the work on the shared arguments.
"""

import numpy as np
from numpy import arcsin, arctan2, cos, sin, sqrt  # noqa: F401

from ._support import prepare_batch


def model_point_aok(obs, f, angles_left, angles_right, base):
    """Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), alpha-omega-kappa angles, paper scale.

    Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
    x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
    of the base. Angles: alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega)
    R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]].

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (alpha, omega, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (alpha, omega, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_obs: (..., 3, 4) 3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    T = np.empty((n,) + (3,), dtype)
    T_D_obs = np.empty((n,) + (3, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_obs[s, 0, 2] = X1*dN_dxr
        T_D_obs[s, 0, 3] = X1*dN_dyr
        T_D_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_obs[s, 1, 2] = Y1*dN_dxr
        T_D_obs[s, 1, 3] = Y1*dN_dyr
        T_D_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_obs[s, 2, 2] = Z1*dN_dxr
        T_D_obs[s, 2, 3] = Z1*dN_dyr
    return T.reshape(shape + (3,)), T_D_obs.reshape(shape + (3, 4))


def model_point_aok_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_aok w.r.t. every argument (the blocks of jac_phototri_model_point_aok_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        dX1_domega_l = -Y1*t3
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dkappa_l = -Y1*c3_l - Z1*t2
        dY1_domega_l = X1*t3 - Z1*t0
        dY1_dkappa_l = X1*c3_l - Z1*a3_l
        dZ1_domega_l = Y1*t0
        dZ1_dkappa_l = X1*t2 + Y1*a3_l
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11
        dN_domega_r = g1*t9 + g3*t12
        dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held
        dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1
        dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = N*t2 + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = -N*Z1 + X1*dN_dalpha_l
        jac_T_angles_left[s, 0, 1] = N*dX1_domega_l + X1*dN_domega_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = Y1*dN_dalpha_l
        jac_T_angles_left[s, 1, 1] = N*dY1_domega_l + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*X1 + Z1*dN_dalpha_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_domega_l + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = -X1*g2
        jac_T_angles_right[s, 0, 1] = X1*dN_domega_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = -Y1*g2
        jac_T_angles_right[s, 1, 1] = Y1*dN_domega_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = -Z1*g2
        jac_T_angles_right[s, 2, 1] = Z1*dN_domega_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_full_aok(obs, f, angles_left, angles_right, base):
    """Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), alpha-omega-kappa angles, paper scale.

    Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
    x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
    of the base. Angles: alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega)
    R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]].

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (alpha, omega, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (alpha, omega, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_all: (..., 3, 13) 3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    T = np.empty((n,) + (3,), dtype)
    T_D_all = np.empty((n,) + (3, 13), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        dX1_domega_l = -Y1*t3
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dkappa_l = -Y1*c3_l - Z1*t2
        dY1_domega_l = X1*t3 - Z1*t0
        dY1_dkappa_l = X1*c3_l - Z1*a3_l
        dZ1_domega_l = Y1*t0
        dZ1_dkappa_l = X1*t2 + Y1*a3_l
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_domega_r = g1*t9 + g3*t12
        dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1
        dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        t19 = N*X1
        t20 = N*Z1
        T[s, 0] = t19
        T[s, 1] = N*Y1
        T[s, 2] = t20
        T_D_all[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_all[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_all[s, 0, 2] = X1*dN_dxr
        T_D_all[s, 0, 3] = X1*dN_dyr
        T_D_all[s, 0, 4] = X1*dN_dalpha_l - t20
        T_D_all[s, 0, 5] = N*dX1_domega_l + X1*dN_domega_l
        T_D_all[s, 0, 6] = N*dX1_dkappa_l + X1*dN_dkappa_l
        T_D_all[s, 0, 7] = -X1*g2
        T_D_all[s, 0, 8] = X1*dN_domega_r
        T_D_all[s, 0, 9] = X1*dN_dkappa_r
        T_D_all[s, 0, 10] = X1*dN_dbx
        T_D_all[s, 0, 11] = X1*dN_dby
        T_D_all[s, 0, 12] = X1*dN_dbz
        T_D_all[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_all[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_all[s, 1, 2] = Y1*dN_dxr
        T_D_all[s, 1, 3] = Y1*dN_dyr
        T_D_all[s, 1, 4] = Y1*dN_dalpha_l
        T_D_all[s, 1, 5] = N*dY1_domega_l + Y1*dN_domega_l
        T_D_all[s, 1, 6] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        T_D_all[s, 1, 7] = -Y1*g2
        T_D_all[s, 1, 8] = Y1*dN_domega_r
        T_D_all[s, 1, 9] = Y1*dN_dkappa_r
        T_D_all[s, 1, 10] = Y1*dN_dbx
        T_D_all[s, 1, 11] = Y1*dN_dby
        T_D_all[s, 1, 12] = Y1*dN_dbz
        T_D_all[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_all[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_all[s, 2, 2] = Z1*dN_dxr
        T_D_all[s, 2, 3] = Z1*dN_dyr
        T_D_all[s, 2, 4] = Z1*dN_dalpha_l + t19
        T_D_all[s, 2, 5] = N*dZ1_domega_l + Z1*dN_domega_l
        T_D_all[s, 2, 6] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        T_D_all[s, 2, 7] = -Z1*g2
        T_D_all[s, 2, 8] = Z1*dN_domega_r
        T_D_all[s, 2, 9] = Z1*dN_dkappa_r
        T_D_all[s, 2, 10] = Z1*dN_dbx
        T_D_all[s, 2, 11] = Z1*dN_dby
        T_D_all[s, 2, 12] = Z1*dN_dbz
    return T.reshape(shape + (3,)), T_D_all.reshape(shape + (3, 13))


def model_point_full_aok_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_full_aok w.r.t. every argument (the blocks of jac_phototri_model_point_full_aok_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        dX1_domega_l = -Y1*t3
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dkappa_l = -Y1*c3_l - Z1*t2
        dY1_domega_l = X1*t3 - Z1*t0
        dY1_dkappa_l = X1*c3_l - Z1*a3_l
        dZ1_domega_l = Y1*t0
        dZ1_dkappa_l = X1*t2 + Y1*a3_l
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11
        dN_domega_r = g1*t9 + g3*t12
        dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held
        dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1
        dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = N*t2 + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = -N*Z1 + X1*dN_dalpha_l
        jac_T_angles_left[s, 0, 1] = N*dX1_domega_l + X1*dN_domega_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = Y1*dN_dalpha_l
        jac_T_angles_left[s, 1, 1] = N*dY1_domega_l + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*X1 + Z1*dN_dalpha_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_domega_l + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = -X1*g2
        jac_T_angles_right[s, 0, 1] = X1*dN_domega_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = -Y1*g2
        jac_T_angles_right[s, 1, 1] = Y1*dN_domega_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = -Z1*g2
        jac_T_angles_right[s, 2, 1] = Z1*dN_domega_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_opk(obs, f, angles_left, angles_right, base):
    """Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), omega-phi-kappa angles, paper scale.

    Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
    x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
    of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi)
    R_z(kappa), all right-handed.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (omega, phi, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (omega, phi, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_obs: (..., 3, 4) 3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    T = np.empty((n,) + (3,), dtype)
    T_D_obs = np.empty((n,) + (3, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_obs[s, 0, 2] = X1*dN_dxr
        T_D_obs[s, 0, 3] = X1*dN_dyr
        T_D_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_obs[s, 1, 2] = Y1*dN_dxr
        T_D_obs[s, 1, 3] = Y1*dN_dyr
        T_D_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_obs[s, 2, 2] = Z1*dN_dxr
        T_D_obs[s, 2, 3] = Z1*dN_dyr
    return T.reshape(shape + (3,)), T_D_obs.reshape(shape + (3, 4))


def model_point_opk_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_opk w.r.t. every argument (the blocks of jac_phototri_model_point_opk_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dphi_l = -Y1*t6 + Z1*t4
        dX1_dkappa_l = -Y1*c3_l + Z1*b3_l
        dY1_dphi_l = X1*t6
        dY1_dkappa_l = X1*c3_l - Z1*t3
        dZ1_dphi_l = -X1*t4
        dZ1_dkappa_l = -X1*b3_l + Y1*t3
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12
        dN_dphi_r = g2*t13 + g3*t15
        dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held
        dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1
        dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*t3 + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = X1*dN_domega_l
        jac_T_angles_left[s, 0, 1] = N*dX1_dphi_l + X1*dN_dphi_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = -N*Z1 + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 1] = N*dY1_dphi_l + Y1*dN_dphi_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*Y1 + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_dphi_l + Z1*dN_dphi_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = X1*g1
        jac_T_angles_right[s, 0, 1] = X1*dN_dphi_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = Y1*g1
        jac_T_angles_right[s, 1, 1] = Y1*dN_dphi_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = Z1*g1
        jac_T_angles_right[s, 2, 1] = Z1*dN_dphi_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_full_opk(obs, f, angles_left, angles_right, base):
    """Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), omega-phi-kappa angles, paper scale.

    Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
    x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
    of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi)
    R_z(kappa), all right-handed.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (omega, phi, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (omega, phi, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_all: (..., 3, 13) 3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    T = np.empty((n,) + (3,), dtype)
    T_D_all = np.empty((n,) + (3, 13), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dphi_l = -Y1*t6 + Z1*t4
        dX1_dkappa_l = -Y1*c3_l + Z1*b3_l
        dY1_dphi_l = X1*t6
        dY1_dkappa_l = X1*c3_l - Z1*t3
        dZ1_dphi_l = -X1*t4
        dZ1_dkappa_l = -X1*b3_l + Y1*t3
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_dphi_r = g2*t13 + g3*t15
        dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1
        dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        t19 = N*Y1
        t20 = N*Z1
        T[s, 0] = N*X1
        T[s, 1] = t19
        T[s, 2] = t20
        T_D_all[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_all[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_all[s, 0, 2] = X1*dN_dxr
        T_D_all[s, 0, 3] = X1*dN_dyr
        T_D_all[s, 0, 4] = X1*dN_domega_l
        T_D_all[s, 0, 5] = N*dX1_dphi_l + X1*dN_dphi_l
        T_D_all[s, 0, 6] = N*dX1_dkappa_l + X1*dN_dkappa_l
        T_D_all[s, 0, 7] = X1*g1
        T_D_all[s, 0, 8] = X1*dN_dphi_r
        T_D_all[s, 0, 9] = X1*dN_dkappa_r
        T_D_all[s, 0, 10] = X1*dN_dbx
        T_D_all[s, 0, 11] = X1*dN_dby
        T_D_all[s, 0, 12] = X1*dN_dbz
        T_D_all[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_all[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_all[s, 1, 2] = Y1*dN_dxr
        T_D_all[s, 1, 3] = Y1*dN_dyr
        T_D_all[s, 1, 4] = Y1*dN_domega_l - t20
        T_D_all[s, 1, 5] = N*dY1_dphi_l + Y1*dN_dphi_l
        T_D_all[s, 1, 6] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        T_D_all[s, 1, 7] = Y1*g1
        T_D_all[s, 1, 8] = Y1*dN_dphi_r
        T_D_all[s, 1, 9] = Y1*dN_dkappa_r
        T_D_all[s, 1, 10] = Y1*dN_dbx
        T_D_all[s, 1, 11] = Y1*dN_dby
        T_D_all[s, 1, 12] = Y1*dN_dbz
        T_D_all[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_all[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_all[s, 2, 2] = Z1*dN_dxr
        T_D_all[s, 2, 3] = Z1*dN_dyr
        T_D_all[s, 2, 4] = Z1*dN_domega_l + t19
        T_D_all[s, 2, 5] = N*dZ1_dphi_l + Z1*dN_dphi_l
        T_D_all[s, 2, 6] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        T_D_all[s, 2, 7] = Z1*g1
        T_D_all[s, 2, 8] = Z1*dN_dphi_r
        T_D_all[s, 2, 9] = Z1*dN_dkappa_r
        T_D_all[s, 2, 10] = Z1*dN_dbx
        T_D_all[s, 2, 11] = Z1*dN_dby
        T_D_all[s, 2, 12] = Z1*dN_dbz
    return T.reshape(shape + (3,)), T_D_all.reshape(shape + (3, 13))


def model_point_full_opk_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_full_opk w.r.t. every argument (the blocks of jac_phototri_model_point_full_opk_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dphi_l = -Y1*t6 + Z1*t4
        dX1_dkappa_l = -Y1*c3_l + Z1*b3_l
        dY1_dphi_l = X1*t6
        dY1_dkappa_l = X1*c3_l - Z1*t3
        dZ1_dphi_l = -X1*t4
        dZ1_dkappa_l = -X1*b3_l + Y1*t3
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t18 = N*m
        q1 = t18*u1
        q2 = t18*u2
        q3 = t18*u3
        nX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        nY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        nZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12
        dN_dphi_r = g2*t13 + g3*t15
        dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held
        dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1
        dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*t3 + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = X1*dN_domega_l
        jac_T_angles_left[s, 0, 1] = N*dX1_dphi_l + X1*dN_dphi_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = -N*Z1 + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 1] = N*dY1_dphi_l + Y1*dN_dphi_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*Y1 + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_dphi_l + Z1*dN_dphi_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = X1*g1
        jac_T_angles_right[s, 0, 1] = X1*dN_dphi_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = Y1*g1
        jac_T_angles_right[s, 1, 1] = Y1*dN_dphi_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = Z1*g1
        jac_T_angles_right[s, 2, 1] = Z1*dN_dphi_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_rot(obs, f, M_left, M_right, base):
    """Model point and alpha_i (eqs 13-16) from the two rotation matrices, paper scale.

    Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
    x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
    of the base. The rotations belong to the model: compute them once with rotation_aok /
    rotation_opk, then call this per point (no sines or cosines).

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        M_left: (..., 3, 3) [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        M_right: (..., 3, 3) [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_obs: (..., 3, 4) 3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    T = np.empty((n,) + (3,), dtype)
    T_D_obs = np.empty((n,) + (3, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t0 = N*m
        q1 = t0*u1
        q2 = t0*u2
        q3 = t0*u3
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_obs[s, 0, 2] = X1*dN_dxr
        T_D_obs[s, 0, 3] = X1*dN_dyr
        T_D_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_obs[s, 1, 2] = Y1*dN_dxr
        T_D_obs[s, 1, 3] = Y1*dN_dyr
        T_D_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_obs[s, 2, 2] = Z1*dN_dxr
        T_D_obs[s, 2, 3] = Z1*dN_dyr
    return T.reshape(shape + (3,)), T_D_obs.reshape(shape + (3, 4))


def model_point_rot_jacobians(obs, f, M_left, M_right, base):
    """Every output of model_point_rot w.r.t. every argument (the blocks of jac_phototri_model_point_rot_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_M_left, jac_T_M_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_M_left = np.empty((n,) + (3, 9), dtype)
    jac_T_M_right = np.empty((n,) + (3, 9), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t0 = N*m
        q1 = t0*u1
        q2 = t0*u2
        q3 = t0*u3
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2
        dN_da1_l = dN_dX1*x
        dN_da2_l = dN_dX1*y
        dN_da3_l = -dN_dX1*f_
        dN_db1_l = dN_dY1*x
        dN_db2_l = dN_dY1*y
        dN_db3_l = -dN_dY1*f_
        dN_dc1_l = dN_dZ1*x
        dN_dc2_l = dN_dZ1*y
        dN_dc3_l = -dN_dZ1*f_
        dN_da1_r = dN_dX2*xr
        dN_da2_r = dN_dX2*yr
        dN_da3_r = -dN_dX2*f_
        dN_db1_r = dN_dY2*xr
        dN_db2_r = dN_dY2*yr
        dN_db3_r = -dN_dY2*f_
        dN_dc1_r = dN_dZ2*xr
        dN_dc2_r = dN_dZ2*yr
        dN_dc3_r = -dN_dZ2*f_
        t1 = N*x
        t2 = N*y
        t3 = N*f_
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_M_left[s, 0, 0] = X1*dN_da1_l + t1
        jac_T_M_left[s, 0, 1] = X1*dN_da2_l + t2
        jac_T_M_left[s, 0, 2] = X1*dN_da3_l - t3
        jac_T_M_left[s, 0, 3] = X1*dN_db1_l
        jac_T_M_left[s, 0, 4] = X1*dN_db2_l
        jac_T_M_left[s, 0, 5] = X1*dN_db3_l
        jac_T_M_left[s, 0, 6] = X1*dN_dc1_l
        jac_T_M_left[s, 0, 7] = X1*dN_dc2_l
        jac_T_M_left[s, 0, 8] = X1*dN_dc3_l
        jac_T_M_left[s, 1, 0] = Y1*dN_da1_l
        jac_T_M_left[s, 1, 1] = Y1*dN_da2_l
        jac_T_M_left[s, 1, 2] = Y1*dN_da3_l
        jac_T_M_left[s, 1, 3] = Y1*dN_db1_l + t1
        jac_T_M_left[s, 1, 4] = Y1*dN_db2_l + t2
        jac_T_M_left[s, 1, 5] = Y1*dN_db3_l - t3
        jac_T_M_left[s, 1, 6] = Y1*dN_dc1_l
        jac_T_M_left[s, 1, 7] = Y1*dN_dc2_l
        jac_T_M_left[s, 1, 8] = Y1*dN_dc3_l
        jac_T_M_left[s, 2, 0] = Z1*dN_da1_l
        jac_T_M_left[s, 2, 1] = Z1*dN_da2_l
        jac_T_M_left[s, 2, 2] = Z1*dN_da3_l
        jac_T_M_left[s, 2, 3] = Z1*dN_db1_l
        jac_T_M_left[s, 2, 4] = Z1*dN_db2_l
        jac_T_M_left[s, 2, 5] = Z1*dN_db3_l
        jac_T_M_left[s, 2, 6] = Z1*dN_dc1_l + t1
        jac_T_M_left[s, 2, 7] = Z1*dN_dc2_l + t2
        jac_T_M_left[s, 2, 8] = Z1*dN_dc3_l - t3
        jac_T_M_right[s, 0, 0] = X1*dN_da1_r
        jac_T_M_right[s, 0, 1] = X1*dN_da2_r
        jac_T_M_right[s, 0, 2] = X1*dN_da3_r
        jac_T_M_right[s, 0, 3] = X1*dN_db1_r
        jac_T_M_right[s, 0, 4] = X1*dN_db2_r
        jac_T_M_right[s, 0, 5] = X1*dN_db3_r
        jac_T_M_right[s, 0, 6] = X1*dN_dc1_r
        jac_T_M_right[s, 0, 7] = X1*dN_dc2_r
        jac_T_M_right[s, 0, 8] = X1*dN_dc3_r
        jac_T_M_right[s, 1, 0] = Y1*dN_da1_r
        jac_T_M_right[s, 1, 1] = Y1*dN_da2_r
        jac_T_M_right[s, 1, 2] = Y1*dN_da3_r
        jac_T_M_right[s, 1, 3] = Y1*dN_db1_r
        jac_T_M_right[s, 1, 4] = Y1*dN_db2_r
        jac_T_M_right[s, 1, 5] = Y1*dN_db3_r
        jac_T_M_right[s, 1, 6] = Y1*dN_dc1_r
        jac_T_M_right[s, 1, 7] = Y1*dN_dc2_r
        jac_T_M_right[s, 1, 8] = Y1*dN_dc3_r
        jac_T_M_right[s, 2, 0] = Z1*dN_da1_r
        jac_T_M_right[s, 2, 1] = Z1*dN_da2_r
        jac_T_M_right[s, 2, 2] = Z1*dN_da3_r
        jac_T_M_right[s, 2, 3] = Z1*dN_db1_r
        jac_T_M_right[s, 2, 4] = Z1*dN_db2_r
        jac_T_M_right[s, 2, 5] = Z1*dN_db3_r
        jac_T_M_right[s, 2, 6] = Z1*dN_dc1_r
        jac_T_M_right[s, 2, 7] = Z1*dN_dc2_r
        jac_T_M_right[s, 2, 8] = Z1*dN_dc3_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_M_left.reshape(shape + (3, 9)), jac_T_M_right.reshape(shape + (3, 9)), jac_T_base.reshape(shape + (3, 3))


def model_point_rot_full(obs, f, M_left, M_right, base):
    """Model point and its Jacobian w.r.t. the image coordinates, both rotation matrices and the base (eqs 13-16), paper scale.

    Model point T = N r1 of eqs 13-15 with the scale of eq 14 as printed: N = |b x r2| / |r1
    x r2| (unsigned). Model frame: origin at the left projection centre, right-handed, units
    of the base. The rotations belong to the model: compute them once with rotation_aok /
    rotation_opk, then call this per point (no sines or cosines). T_D_all takes the nine
    elements of each matrix as independent variables, so dT/d(angles_left) = T_D_all[:,
    4:13] M_D_angles(left) and dT/d(angles_right) = T_D_all[:, 13:22] M_D_angles(right),
    with M_D_angles from rotation_aok / rotation_opk once per model.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        M_left: (..., 3, 3) [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        M_right: (..., 3, 3) [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_all: (..., 3, 25) 3x25 Jacobian, row-major: [25*i + j] = d T[i] / d col j; 3x25: columns x, y, x', y', the nine elements of M_left (row-major), the nine of M_right, X0, Y0, Z0
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    T = np.empty((n,) + (3,), dtype)
    T_D_all = np.empty((n,) + (3, 25), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t0 = N*m
        q1 = t0*u1
        q2 = t0*u2
        q3 = t0*u3
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        dN_da1_l = dN_dX1*x
        dN_da2_l = dN_dX1*y
        dN_da3_l = -dN_dX1*f_
        dN_db1_l = dN_dY1*x
        dN_db2_l = dN_dY1*y
        dN_db3_l = -dN_dY1*f_
        dN_dc1_l = dN_dZ1*x
        dN_dc2_l = dN_dZ1*y
        dN_dc3_l = -dN_dZ1*f_
        dN_da1_r = dN_dX2*xr
        dN_da2_r = dN_dX2*yr
        dN_da3_r = -dN_dX2*f_
        dN_db1_r = dN_dY2*xr
        dN_db2_r = dN_dY2*yr
        dN_db3_r = -dN_dY2*f_
        dN_dc1_r = dN_dZ2*xr
        dN_dc2_r = dN_dZ2*yr
        dN_dc3_r = -dN_dZ2*f_
        t1 = N*x
        t2 = N*y
        t3 = N*f_
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_all[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_all[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_all[s, 0, 2] = X1*dN_dxr
        T_D_all[s, 0, 3] = X1*dN_dyr
        T_D_all[s, 0, 4] = X1*dN_da1_l + t1
        T_D_all[s, 0, 5] = X1*dN_da2_l + t2
        T_D_all[s, 0, 6] = X1*dN_da3_l - t3
        T_D_all[s, 0, 7] = X1*dN_db1_l
        T_D_all[s, 0, 8] = X1*dN_db2_l
        T_D_all[s, 0, 9] = X1*dN_db3_l
        T_D_all[s, 0, 10] = X1*dN_dc1_l
        T_D_all[s, 0, 11] = X1*dN_dc2_l
        T_D_all[s, 0, 12] = X1*dN_dc3_l
        T_D_all[s, 0, 13] = X1*dN_da1_r
        T_D_all[s, 0, 14] = X1*dN_da2_r
        T_D_all[s, 0, 15] = X1*dN_da3_r
        T_D_all[s, 0, 16] = X1*dN_db1_r
        T_D_all[s, 0, 17] = X1*dN_db2_r
        T_D_all[s, 0, 18] = X1*dN_db3_r
        T_D_all[s, 0, 19] = X1*dN_dc1_r
        T_D_all[s, 0, 20] = X1*dN_dc2_r
        T_D_all[s, 0, 21] = X1*dN_dc3_r
        T_D_all[s, 0, 22] = X1*dN_dbx
        T_D_all[s, 0, 23] = X1*dN_dby
        T_D_all[s, 0, 24] = X1*dN_dbz
        T_D_all[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_all[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_all[s, 1, 2] = Y1*dN_dxr
        T_D_all[s, 1, 3] = Y1*dN_dyr
        T_D_all[s, 1, 4] = Y1*dN_da1_l
        T_D_all[s, 1, 5] = Y1*dN_da2_l
        T_D_all[s, 1, 6] = Y1*dN_da3_l
        T_D_all[s, 1, 7] = Y1*dN_db1_l + t1
        T_D_all[s, 1, 8] = Y1*dN_db2_l + t2
        T_D_all[s, 1, 9] = Y1*dN_db3_l - t3
        T_D_all[s, 1, 10] = Y1*dN_dc1_l
        T_D_all[s, 1, 11] = Y1*dN_dc2_l
        T_D_all[s, 1, 12] = Y1*dN_dc3_l
        T_D_all[s, 1, 13] = Y1*dN_da1_r
        T_D_all[s, 1, 14] = Y1*dN_da2_r
        T_D_all[s, 1, 15] = Y1*dN_da3_r
        T_D_all[s, 1, 16] = Y1*dN_db1_r
        T_D_all[s, 1, 17] = Y1*dN_db2_r
        T_D_all[s, 1, 18] = Y1*dN_db3_r
        T_D_all[s, 1, 19] = Y1*dN_dc1_r
        T_D_all[s, 1, 20] = Y1*dN_dc2_r
        T_D_all[s, 1, 21] = Y1*dN_dc3_r
        T_D_all[s, 1, 22] = Y1*dN_dbx
        T_D_all[s, 1, 23] = Y1*dN_dby
        T_D_all[s, 1, 24] = Y1*dN_dbz
        T_D_all[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_all[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_all[s, 2, 2] = Z1*dN_dxr
        T_D_all[s, 2, 3] = Z1*dN_dyr
        T_D_all[s, 2, 4] = Z1*dN_da1_l
        T_D_all[s, 2, 5] = Z1*dN_da2_l
        T_D_all[s, 2, 6] = Z1*dN_da3_l
        T_D_all[s, 2, 7] = Z1*dN_db1_l
        T_D_all[s, 2, 8] = Z1*dN_db2_l
        T_D_all[s, 2, 9] = Z1*dN_db3_l
        T_D_all[s, 2, 10] = Z1*dN_dc1_l + t1
        T_D_all[s, 2, 11] = Z1*dN_dc2_l + t2
        T_D_all[s, 2, 12] = Z1*dN_dc3_l - t3
        T_D_all[s, 2, 13] = Z1*dN_da1_r
        T_D_all[s, 2, 14] = Z1*dN_da2_r
        T_D_all[s, 2, 15] = Z1*dN_da3_r
        T_D_all[s, 2, 16] = Z1*dN_db1_r
        T_D_all[s, 2, 17] = Z1*dN_db2_r
        T_D_all[s, 2, 18] = Z1*dN_db3_r
        T_D_all[s, 2, 19] = Z1*dN_dc1_r
        T_D_all[s, 2, 20] = Z1*dN_dc2_r
        T_D_all[s, 2, 21] = Z1*dN_dc3_r
        T_D_all[s, 2, 22] = Z1*dN_dbx
        T_D_all[s, 2, 23] = Z1*dN_dby
        T_D_all[s, 2, 24] = Z1*dN_dbz
    return T.reshape(shape + (3,)), T_D_all.reshape(shape + (3, 25))


def model_point_rot_full_jacobians(obs, f, M_left, M_right, base):
    """Every output of model_point_rot_full w.r.t. every argument (the blocks of jac_phototri_model_point_rot_full_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_M_left, jac_T_M_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_M_left = np.empty((n,) + (3, 9), dtype)
    jac_T_M_right = np.empty((n,) + (3, 9), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        V = (v1*v1) + (v2*v2) + (v3*v3)
        P = U*V
        s_ = sqrt(P)
        r = (1.0/P)
        w = r*s_
        N = V*w
        m = V*r
        p1 = v1*w
        p2 = v2*w
        p3 = v3*w
        t0 = N*m
        q1 = t0*u1
        q2 = t0*u2
        q3 = t0*u3
        dN_dX1 = -Y2*q3 + Z2*q2
        dN_dY1 = X2*q3 - Z2*q1
        dN_dZ1 = -X2*q2 + Y2*q1
        dN_dbx = Y2*p3 - Z2*p2
        dN_dby = -X2*p3 + Z2*p1
        dN_dbz = X2*p2 - Y2*p1
        dN_dX2 = Y1*q3 - Z1*q2 - by*p3 + bz*p2
        dN_dY2 = -X1*q3 + Z1*q1 + bx*p3 - bz*p1
        dN_dZ2 = X1*q2 - Y1*q1 - bx*p2 + by*p1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2
        dN_da1_l = dN_dX1*x
        dN_da2_l = dN_dX1*y
        dN_da3_l = -dN_dX1*f_
        dN_db1_l = dN_dY1*x
        dN_db2_l = dN_dY1*y
        dN_db3_l = -dN_dY1*f_
        dN_dc1_l = dN_dZ1*x
        dN_dc2_l = dN_dZ1*y
        dN_dc3_l = -dN_dZ1*f_
        dN_da1_r = dN_dX2*xr
        dN_da2_r = dN_dX2*yr
        dN_da3_r = -dN_dX2*f_
        dN_db1_r = dN_dY2*xr
        dN_db2_r = dN_dY2*yr
        dN_db3_r = -dN_dY2*f_
        dN_dc1_r = dN_dZ2*xr
        dN_dc2_r = dN_dZ2*yr
        dN_dc3_r = -dN_dZ2*f_
        t1 = N*x
        t2 = N*y
        t3 = N*f_
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_M_left[s, 0, 0] = X1*dN_da1_l + t1
        jac_T_M_left[s, 0, 1] = X1*dN_da2_l + t2
        jac_T_M_left[s, 0, 2] = X1*dN_da3_l - t3
        jac_T_M_left[s, 0, 3] = X1*dN_db1_l
        jac_T_M_left[s, 0, 4] = X1*dN_db2_l
        jac_T_M_left[s, 0, 5] = X1*dN_db3_l
        jac_T_M_left[s, 0, 6] = X1*dN_dc1_l
        jac_T_M_left[s, 0, 7] = X1*dN_dc2_l
        jac_T_M_left[s, 0, 8] = X1*dN_dc3_l
        jac_T_M_left[s, 1, 0] = Y1*dN_da1_l
        jac_T_M_left[s, 1, 1] = Y1*dN_da2_l
        jac_T_M_left[s, 1, 2] = Y1*dN_da3_l
        jac_T_M_left[s, 1, 3] = Y1*dN_db1_l + t1
        jac_T_M_left[s, 1, 4] = Y1*dN_db2_l + t2
        jac_T_M_left[s, 1, 5] = Y1*dN_db3_l - t3
        jac_T_M_left[s, 1, 6] = Y1*dN_dc1_l
        jac_T_M_left[s, 1, 7] = Y1*dN_dc2_l
        jac_T_M_left[s, 1, 8] = Y1*dN_dc3_l
        jac_T_M_left[s, 2, 0] = Z1*dN_da1_l
        jac_T_M_left[s, 2, 1] = Z1*dN_da2_l
        jac_T_M_left[s, 2, 2] = Z1*dN_da3_l
        jac_T_M_left[s, 2, 3] = Z1*dN_db1_l
        jac_T_M_left[s, 2, 4] = Z1*dN_db2_l
        jac_T_M_left[s, 2, 5] = Z1*dN_db3_l
        jac_T_M_left[s, 2, 6] = Z1*dN_dc1_l + t1
        jac_T_M_left[s, 2, 7] = Z1*dN_dc2_l + t2
        jac_T_M_left[s, 2, 8] = Z1*dN_dc3_l - t3
        jac_T_M_right[s, 0, 0] = X1*dN_da1_r
        jac_T_M_right[s, 0, 1] = X1*dN_da2_r
        jac_T_M_right[s, 0, 2] = X1*dN_da3_r
        jac_T_M_right[s, 0, 3] = X1*dN_db1_r
        jac_T_M_right[s, 0, 4] = X1*dN_db2_r
        jac_T_M_right[s, 0, 5] = X1*dN_db3_r
        jac_T_M_right[s, 0, 6] = X1*dN_dc1_r
        jac_T_M_right[s, 0, 7] = X1*dN_dc2_r
        jac_T_M_right[s, 0, 8] = X1*dN_dc3_r
        jac_T_M_right[s, 1, 0] = Y1*dN_da1_r
        jac_T_M_right[s, 1, 1] = Y1*dN_da2_r
        jac_T_M_right[s, 1, 2] = Y1*dN_da3_r
        jac_T_M_right[s, 1, 3] = Y1*dN_db1_r
        jac_T_M_right[s, 1, 4] = Y1*dN_db2_r
        jac_T_M_right[s, 1, 5] = Y1*dN_db3_r
        jac_T_M_right[s, 1, 6] = Y1*dN_dc1_r
        jac_T_M_right[s, 1, 7] = Y1*dN_dc2_r
        jac_T_M_right[s, 1, 8] = Y1*dN_dc3_r
        jac_T_M_right[s, 2, 0] = Z1*dN_da1_r
        jac_T_M_right[s, 2, 1] = Z1*dN_da2_r
        jac_T_M_right[s, 2, 2] = Z1*dN_da3_r
        jac_T_M_right[s, 2, 3] = Z1*dN_db1_r
        jac_T_M_right[s, 2, 4] = Z1*dN_db2_r
        jac_T_M_right[s, 2, 5] = Z1*dN_db3_r
        jac_T_M_right[s, 2, 6] = Z1*dN_dc1_r
        jac_T_M_right[s, 2, 7] = Z1*dN_dc2_r
        jac_T_M_right[s, 2, 8] = Z1*dN_dc3_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_M_left.reshape(shape + (3, 9)), jac_T_M_right.reshape(shape + (3, 9)), jac_T_base.reshape(shape + (3, 3))


def model_point_aok_closest(obs, f, angles_left, angles_right, base):
    """Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), alpha-omega-kappa angles, closest scale.

    Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
    r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
    handed, units of the base. Angles: alpha-omega-kappa (the paper's system): M =
    R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
    cos]].

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (alpha, omega, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (alpha, omega, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_obs: (..., 3, 4) 3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    T = np.empty((n,) + (3,), dtype)
    T_D_obs = np.empty((n,) + (3, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_obs[s, 0, 2] = X1*dN_dxr
        T_D_obs[s, 0, 3] = X1*dN_dyr
        T_D_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_obs[s, 1, 2] = Y1*dN_dxr
        T_D_obs[s, 1, 3] = Y1*dN_dyr
        T_D_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_obs[s, 2, 2] = Z1*dN_dxr
        T_D_obs[s, 2, 3] = Z1*dN_dyr
    return T.reshape(shape + (3,)), T_D_obs.reshape(shape + (3, 4))


def model_point_aok_closest_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_aok_closest w.r.t. every argument (the blocks of jac_phototri_model_point_aok_closest_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        dX1_domega_l = -Y1*t3
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dkappa_l = -Y1*c3_l - Z1*t2
        dY1_domega_l = X1*t3 - Z1*t0
        dY1_dkappa_l = X1*c3_l - Z1*a3_l
        dZ1_domega_l = Y1*t0
        dZ1_dkappa_l = X1*t2 + Y1*a3_l
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11
        dN_domega_r = g1*t9 + g3*t12
        dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held
        dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1
        dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = N*t2 + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = -N*Z1 + X1*dN_dalpha_l
        jac_T_angles_left[s, 0, 1] = N*dX1_domega_l + X1*dN_domega_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = Y1*dN_dalpha_l
        jac_T_angles_left[s, 1, 1] = N*dY1_domega_l + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*X1 + Z1*dN_dalpha_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_domega_l + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = -X1*g2
        jac_T_angles_right[s, 0, 1] = X1*dN_domega_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = -Y1*g2
        jac_T_angles_right[s, 1, 1] = Y1*dN_domega_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = -Z1*g2
        jac_T_angles_right[s, 2, 1] = Z1*dN_domega_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_full_aok_closest(obs, f, angles_left, angles_right, base):
    """Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), alpha-omega-kappa angles, closest scale.

    Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
    r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
    handed, units of the base. Angles: alpha-omega-kappa (the paper's system): M =
    R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0, -sin], [0, 1, 0], [sin, 0,
    cos]].

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (alpha, omega, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (alpha, omega, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_all: (..., 3, 13) 3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    T = np.empty((n,) + (3,), dtype)
    T_D_all = np.empty((n,) + (3, 13), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        dX1_domega_l = -Y1*t3
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dkappa_l = -Y1*c3_l - Z1*t2
        dY1_domega_l = X1*t3 - Z1*t0
        dY1_dkappa_l = X1*c3_l - Z1*a3_l
        dZ1_domega_l = Y1*t0
        dZ1_dkappa_l = X1*t2 + Y1*a3_l
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_domega_r = g1*t9 + g3*t12
        dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1
        dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        t19 = N*X1
        t20 = N*Z1
        T[s, 0] = t19
        T[s, 1] = N*Y1
        T[s, 2] = t20
        T_D_all[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_all[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_all[s, 0, 2] = X1*dN_dxr
        T_D_all[s, 0, 3] = X1*dN_dyr
        T_D_all[s, 0, 4] = X1*dN_dalpha_l - t20
        T_D_all[s, 0, 5] = N*dX1_domega_l + X1*dN_domega_l
        T_D_all[s, 0, 6] = N*dX1_dkappa_l + X1*dN_dkappa_l
        T_D_all[s, 0, 7] = -X1*g2
        T_D_all[s, 0, 8] = X1*dN_domega_r
        T_D_all[s, 0, 9] = X1*dN_dkappa_r
        T_D_all[s, 0, 10] = X1*dN_dbx
        T_D_all[s, 0, 11] = X1*dN_dby
        T_D_all[s, 0, 12] = X1*dN_dbz
        T_D_all[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_all[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_all[s, 1, 2] = Y1*dN_dxr
        T_D_all[s, 1, 3] = Y1*dN_dyr
        T_D_all[s, 1, 4] = Y1*dN_dalpha_l
        T_D_all[s, 1, 5] = N*dY1_domega_l + Y1*dN_domega_l
        T_D_all[s, 1, 6] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        T_D_all[s, 1, 7] = -Y1*g2
        T_D_all[s, 1, 8] = Y1*dN_domega_r
        T_D_all[s, 1, 9] = Y1*dN_dkappa_r
        T_D_all[s, 1, 10] = Y1*dN_dbx
        T_D_all[s, 1, 11] = Y1*dN_dby
        T_D_all[s, 1, 12] = Y1*dN_dbz
        T_D_all[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_all[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_all[s, 2, 2] = Z1*dN_dxr
        T_D_all[s, 2, 3] = Z1*dN_dyr
        T_D_all[s, 2, 4] = Z1*dN_dalpha_l + t19
        T_D_all[s, 2, 5] = N*dZ1_domega_l + Z1*dN_domega_l
        T_D_all[s, 2, 6] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        T_D_all[s, 2, 7] = -Z1*g2
        T_D_all[s, 2, 8] = Z1*dN_domega_r
        T_D_all[s, 2, 9] = Z1*dN_dkappa_r
        T_D_all[s, 2, 10] = Z1*dN_dbx
        T_D_all[s, 2, 11] = Z1*dN_dby
        T_D_all[s, 2, 12] = Z1*dN_dbz
    return T.reshape(shape + (3,)), T_D_all.reshape(shape + (3, 13))


def model_point_full_aok_closest_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_full_aok_closest w.r.t. every argument (the blocks of jac_phototri_model_point_full_aok_closest_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    alpha_l = angles_left[..., 0]
    omega_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    alpha_r = angles_right[..., 0]
    omega_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(alpha_l)
    t1 = cos(kappa_l)
    t2 = sin(omega_l)
    t3 = sin(alpha_l)
    t4 = sin(kappa_l)
    t5 = t3*t4
    a1_l = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_l = -t2*t7 - t6
    t8 = cos(omega_l)
    a3_l = -t3*t8
    b1_l = t4*t8
    b2_l = t1*t8
    c1_l = t2*t6 + t7
    c2_l = t0*t1*t2 - t5
    c3_l = t0*t8
    t10 = cos(kappa_r)
    t11 = sin(omega_r)
    t12 = sin(alpha_r)
    t13 = sin(kappa_r)
    t14 = t12*t13
    t9 = cos(alpha_r)
    a1_r = t10*t9 - t11*t14
    t15 = t13*t9
    t16 = t10*t12
    a2_r = -t11*t16 - t15
    t17 = cos(omega_r)
    a3_r = -t12*t17
    b1_r = t13*t17
    b2_r = t10*t17
    c1_r = t11*t15 + t16
    c2_r = t10*t11*t9 - t14
    c3_r = t17*t9
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y + f_*t2
        dX1_domega_l = -Y1*t3
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dkappa_l = -Y1*c3_l - Z1*t2
        dY1_domega_l = X1*t3 - Z1*t0
        dY1_dkappa_l = X1*c3_l - Z1*a3_l
        dZ1_domega_l = Y1*t0
        dZ1_dkappa_l = X1*t2 + Y1*a3_l
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr + f_*t11
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -a3_r*nX2 - c3_r*nZ2 + nY2*t11
        dN_domega_r = g1*t9 + g3*t12
        dN_dkappa_r = a3_r*g1 + c3_r*g3 - g2*t11
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -a3_l*dN_dX1 - c3_l*dN_dZ1 + dN_dY1*t2 + dN_df_held
        dN_dalpha_l = X1*dN_dZ1 - Z1*dN_dX1
        dN_domega_l = dN_dX1*dX1_domega_l + dN_dY1*dY1_domega_l + dN_dZ1*dZ1_domega_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = N*t2 + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = -N*Z1 + X1*dN_dalpha_l
        jac_T_angles_left[s, 0, 1] = N*dX1_domega_l + X1*dN_domega_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = Y1*dN_dalpha_l
        jac_T_angles_left[s, 1, 1] = N*dY1_domega_l + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*X1 + Z1*dN_dalpha_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_domega_l + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = -X1*g2
        jac_T_angles_right[s, 0, 1] = X1*dN_domega_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = -Y1*g2
        jac_T_angles_right[s, 1, 1] = Y1*dN_domega_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = -Z1*g2
        jac_T_angles_right[s, 2, 1] = Z1*dN_domega_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_opk_closest(obs, f, angles_left, angles_right, base):
    """Model point and alpha_i = dT/d(x, y, x', y') (eqs 13-16), omega-phi-kappa angles, closest scale.

    Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
    r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
    handed, units of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega)
    R_y(phi) R_z(kappa), all right-handed.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (omega, phi, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (omega, phi, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_obs: (..., 3, 4) 3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    T = np.empty((n,) + (3,), dtype)
    T_D_obs = np.empty((n,) + (3, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_obs[s, 0, 2] = X1*dN_dxr
        T_D_obs[s, 0, 3] = X1*dN_dyr
        T_D_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_obs[s, 1, 2] = Y1*dN_dxr
        T_D_obs[s, 1, 3] = Y1*dN_dyr
        T_D_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_obs[s, 2, 2] = Z1*dN_dxr
        T_D_obs[s, 2, 3] = Z1*dN_dyr
    return T.reshape(shape + (3,)), T_D_obs.reshape(shape + (3, 4))


def model_point_opk_closest_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_opk_closest w.r.t. every argument (the blocks of jac_phototri_model_point_opk_closest_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dphi_l = -Y1*t6 + Z1*t4
        dX1_dkappa_l = -Y1*c3_l + Z1*b3_l
        dY1_dphi_l = X1*t6
        dY1_dkappa_l = X1*c3_l - Z1*t3
        dZ1_dphi_l = -X1*t4
        dZ1_dkappa_l = -X1*b3_l + Y1*t3
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12
        dN_dphi_r = g2*t13 + g3*t15
        dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held
        dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1
        dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*t3 + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = X1*dN_domega_l
        jac_T_angles_left[s, 0, 1] = N*dX1_dphi_l + X1*dN_dphi_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = -N*Z1 + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 1] = N*dY1_dphi_l + Y1*dN_dphi_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*Y1 + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_dphi_l + Z1*dN_dphi_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = X1*g1
        jac_T_angles_right[s, 0, 1] = X1*dN_dphi_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = Y1*g1
        jac_T_angles_right[s, 1, 1] = Y1*dN_dphi_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = Z1*g1
        jac_T_angles_right[s, 2, 1] = Z1*dN_dphi_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_full_opk_closest(obs, f, angles_left, angles_right, base):
    """Model point and its Jacobian w.r.t. the image coordinates and the relative orientation (eqs 13-16), omega-phi-kappa angles, closest scale.

    Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
    r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
    handed, units of the base. Angles: omega-phi-kappa (Western practice): M = R_x(omega)
    R_y(phi) R_z(kappa), all right-handed.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        angles_left: (..., 3) [rad] left photo's angles (omega, phi, kappa) in the model frame
        angles_right: (..., 3) [rad] right photo's angles (omega, phi, kappa) in the model frame
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_all: (..., 3, 13) 3x13 Jacobian, row-major: [13*i + j] = d T[i] / d col j; 3x13: columns x, y, x', y', the left angles, the right angles, X0, Y0, Z0
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    T = np.empty((n,) + (3,), dtype)
    T_D_all = np.empty((n,) + (3, 13), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dphi_l = -Y1*t6 + Z1*t4
        dX1_dkappa_l = -Y1*c3_l + Z1*b3_l
        dY1_dphi_l = X1*t6
        dY1_dkappa_l = X1*c3_l - Z1*t3
        dZ1_dphi_l = -X1*t4
        dZ1_dkappa_l = -X1*b3_l + Y1*t3
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_dphi_r = g2*t13 + g3*t15
        dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1
        dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        t19 = N*Y1
        t20 = N*Z1
        T[s, 0] = N*X1
        T[s, 1] = t19
        T[s, 2] = t20
        T_D_all[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_all[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_all[s, 0, 2] = X1*dN_dxr
        T_D_all[s, 0, 3] = X1*dN_dyr
        T_D_all[s, 0, 4] = X1*dN_domega_l
        T_D_all[s, 0, 5] = N*dX1_dphi_l + X1*dN_dphi_l
        T_D_all[s, 0, 6] = N*dX1_dkappa_l + X1*dN_dkappa_l
        T_D_all[s, 0, 7] = X1*g1
        T_D_all[s, 0, 8] = X1*dN_dphi_r
        T_D_all[s, 0, 9] = X1*dN_dkappa_r
        T_D_all[s, 0, 10] = X1*dN_dbx
        T_D_all[s, 0, 11] = X1*dN_dby
        T_D_all[s, 0, 12] = X1*dN_dbz
        T_D_all[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_all[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_all[s, 1, 2] = Y1*dN_dxr
        T_D_all[s, 1, 3] = Y1*dN_dyr
        T_D_all[s, 1, 4] = Y1*dN_domega_l - t20
        T_D_all[s, 1, 5] = N*dY1_dphi_l + Y1*dN_dphi_l
        T_D_all[s, 1, 6] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        T_D_all[s, 1, 7] = Y1*g1
        T_D_all[s, 1, 8] = Y1*dN_dphi_r
        T_D_all[s, 1, 9] = Y1*dN_dkappa_r
        T_D_all[s, 1, 10] = Y1*dN_dbx
        T_D_all[s, 1, 11] = Y1*dN_dby
        T_D_all[s, 1, 12] = Y1*dN_dbz
        T_D_all[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_all[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_all[s, 2, 2] = Z1*dN_dxr
        T_D_all[s, 2, 3] = Z1*dN_dyr
        T_D_all[s, 2, 4] = Z1*dN_domega_l + t19
        T_D_all[s, 2, 5] = N*dZ1_dphi_l + Z1*dN_dphi_l
        T_D_all[s, 2, 6] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        T_D_all[s, 2, 7] = Z1*g1
        T_D_all[s, 2, 8] = Z1*dN_dphi_r
        T_D_all[s, 2, 9] = Z1*dN_dkappa_r
        T_D_all[s, 2, 10] = Z1*dN_dbx
        T_D_all[s, 2, 11] = Z1*dN_dby
        T_D_all[s, 2, 12] = Z1*dN_dbz
    return T.reshape(shape + (3,)), T_D_all.reshape(shape + (3, 13))


def model_point_full_opk_closest_jacobians(obs, f, angles_left, angles_right, base):
    """Every output of model_point_full_opk_closest w.r.t. every argument (the blocks of jac_phototri_model_point_full_opk_closest_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_angles_left, jac_T_angles_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, angles_left, angles_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, angles_left, angles_right, base,), ((4,), (), (3,), (3,), (3,)), ['obs', 'f', 'angles_left', 'angles_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    omega_l = angles_left[..., 0]
    phi_l = angles_left[..., 1]
    kappa_l = angles_left[..., 2]
    omega_r = angles_right[..., 0]
    phi_r = angles_right[..., 1]
    kappa_r = angles_right[..., 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    t0 = cos(kappa_l)
    t1 = cos(phi_l)
    a1_l = t0*t1
    t2 = sin(kappa_l)
    a2_l = -t1*t2
    t3 = sin(phi_l)
    t4 = cos(omega_l)
    t5 = t2*t4
    t6 = sin(omega_l)
    t7 = t0*t6
    b1_l = t3*t7 + t5
    t8 = t2*t6
    b2_l = t0*t4 - t3*t8
    b3_l = -t1*t6
    c1_l = -t0*t3*t4 + t8
    c2_l = t3*t5 + t7
    c3_l = t1*t4
    t10 = cos(phi_r)
    t9 = cos(kappa_r)
    a1_r = t10*t9
    t11 = sin(kappa_r)
    a2_r = -t10*t11
    t12 = sin(phi_r)
    t13 = cos(omega_r)
    t14 = t11*t13
    t15 = sin(omega_r)
    t16 = t15*t9
    b1_r = t12*t16 + t14
    t17 = t11*t15
    b2_r = -t12*t17 + t13*t9
    b3_r = -t10*t15
    c1_r = -t12*t13*t9 + t17
    c2_r = t12*t14 + t16
    c3_r = t10*t13
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_angles_left = np.empty((n,) + (3, 3), dtype)
    jac_T_angles_right = np.empty((n,) + (3, 3), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - f_*t3
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        dX1_dphi_l = -Y1*t6 + Z1*t4
        dX1_dkappa_l = -Y1*c3_l + Z1*b3_l
        dY1_dphi_l = X1*t6
        dY1_dkappa_l = X1*c3_l - Z1*t3
        dZ1_dphi_l = -X1*t4
        dZ1_dkappa_l = -X1*b3_l + Y1*t3
        X2 = a1_r*xr + a2_r*yr - f_*t12
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t18 = 2*N
        h1 = -k1*t18 + v1*w
        h2 = -k2*t18 + v2*w
        h3 = -k3*t18 + v3*w
        nX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        nY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        nZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        g1 = Y2*nZ2 - Z2*nY2
        g2 = -X2*nZ2 + Z2*nX2
        g3 = X2*nY2 - Y2*nX2
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dxr = a1_r*nX2 + b1_r*nY2 + c1_r*nZ2
        dN_dyr = a2_r*nX2 + b2_r*nY2 + c2_r*nZ2
        dN_df_held = -b3_r*nY2 - c3_r*nZ2 - nX2*t12
        dN_dphi_r = g2*t13 + g3*t15
        dN_dkappa_r = b3_r*g2 + c3_r*g3 + g1*t12
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_df = -b3_l*dN_dY1 - c3_l*dN_dZ1 - dN_dX1*t3 + dN_df_held
        dN_domega_l = Y1*dN_dZ1 - Z1*dN_dY1
        dN_dphi_l = dN_dX1*dX1_dphi_l + dN_dY1*dY1_dphi_l + dN_dZ1*dZ1_dphi_l
        dN_dkappa_l = dN_dX1*dX1_dkappa_l + dN_dY1*dY1_dkappa_l + dN_dZ1*dZ1_dkappa_l
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*t3 + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_angles_left[s, 0, 0] = X1*dN_domega_l
        jac_T_angles_left[s, 0, 1] = N*dX1_dphi_l + X1*dN_dphi_l
        jac_T_angles_left[s, 0, 2] = N*dX1_dkappa_l + X1*dN_dkappa_l
        jac_T_angles_left[s, 1, 0] = -N*Z1 + Y1*dN_domega_l
        jac_T_angles_left[s, 1, 1] = N*dY1_dphi_l + Y1*dN_dphi_l
        jac_T_angles_left[s, 1, 2] = N*dY1_dkappa_l + Y1*dN_dkappa_l
        jac_T_angles_left[s, 2, 0] = N*Y1 + Z1*dN_domega_l
        jac_T_angles_left[s, 2, 1] = N*dZ1_dphi_l + Z1*dN_dphi_l
        jac_T_angles_left[s, 2, 2] = N*dZ1_dkappa_l + Z1*dN_dkappa_l
        jac_T_angles_right[s, 0, 0] = X1*g1
        jac_T_angles_right[s, 0, 1] = X1*dN_dphi_r
        jac_T_angles_right[s, 0, 2] = X1*dN_dkappa_r
        jac_T_angles_right[s, 1, 0] = Y1*g1
        jac_T_angles_right[s, 1, 1] = Y1*dN_dphi_r
        jac_T_angles_right[s, 1, 2] = Y1*dN_dkappa_r
        jac_T_angles_right[s, 2, 0] = Z1*g1
        jac_T_angles_right[s, 2, 1] = Z1*dN_dphi_r
        jac_T_angles_right[s, 2, 2] = Z1*dN_dkappa_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_angles_left.reshape(shape + (3, 3)), jac_T_angles_right.reshape(shape + (3, 3)), jac_T_base.reshape(shape + (3, 3))


def model_point_rot_closest(obs, f, M_left, M_right, base):
    """Model point and alpha_i (eqs 13-16) from the two rotation matrices, closest scale.

    Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
    r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
    handed, units of the base. The rotations belong to the model: compute them once with
    rotation_aok / rotation_opk, then call this per point (no sines or cosines).

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        M_left: (..., 3, 3) [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        M_right: (..., 3, 3) [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_obs: (..., 3, 4) 3x4 Jacobian, row-major: [4*i + j] = d T[i] / d col j; 3x4: alpha_i of eq 16, columns x, y, x', y'
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    T = np.empty((n,) + (3,), dtype)
    T_D_obs = np.empty((n,) + (3, 4), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t0 = 2*N
        h1 = -k1*t0 + v1*w
        h2 = -k2*t0 + v2*w
        h3 = -k3*t0 + v3*w
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_obs[s, 0, 2] = X1*dN_dxr
        T_D_obs[s, 0, 3] = X1*dN_dyr
        T_D_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_obs[s, 1, 2] = Y1*dN_dxr
        T_D_obs[s, 1, 3] = Y1*dN_dyr
        T_D_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_obs[s, 2, 2] = Z1*dN_dxr
        T_D_obs[s, 2, 3] = Z1*dN_dyr
    return T.reshape(shape + (3,)), T_D_obs.reshape(shape + (3, 4))


def model_point_rot_closest_jacobians(obs, f, M_left, M_right, base):
    """Every output of model_point_rot_closest w.r.t. every argument (the blocks of jac_phototri_model_point_rot_closest_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_M_left, jac_T_M_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_M_left = np.empty((n,) + (3, 9), dtype)
    jac_T_M_right = np.empty((n,) + (3, 9), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t0 = 2*N
        h1 = -k1*t0 + v1*w
        h2 = -k2*t0 + v2*w
        h3 = -k3*t0 + v3*w
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2
        dN_da1_l = dN_dX1*x
        dN_da2_l = dN_dX1*y
        dN_da3_l = -dN_dX1*f_
        dN_db1_l = dN_dY1*x
        dN_db2_l = dN_dY1*y
        dN_db3_l = -dN_dY1*f_
        dN_dc1_l = dN_dZ1*x
        dN_dc2_l = dN_dZ1*y
        dN_dc3_l = -dN_dZ1*f_
        dN_da1_r = dN_dX2*xr
        dN_da2_r = dN_dX2*yr
        dN_da3_r = -dN_dX2*f_
        dN_db1_r = dN_dY2*xr
        dN_db2_r = dN_dY2*yr
        dN_db3_r = -dN_dY2*f_
        dN_dc1_r = dN_dZ2*xr
        dN_dc2_r = dN_dZ2*yr
        dN_dc3_r = -dN_dZ2*f_
        t1 = N*x
        t2 = N*y
        t3 = N*f_
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_M_left[s, 0, 0] = X1*dN_da1_l + t1
        jac_T_M_left[s, 0, 1] = X1*dN_da2_l + t2
        jac_T_M_left[s, 0, 2] = X1*dN_da3_l - t3
        jac_T_M_left[s, 0, 3] = X1*dN_db1_l
        jac_T_M_left[s, 0, 4] = X1*dN_db2_l
        jac_T_M_left[s, 0, 5] = X1*dN_db3_l
        jac_T_M_left[s, 0, 6] = X1*dN_dc1_l
        jac_T_M_left[s, 0, 7] = X1*dN_dc2_l
        jac_T_M_left[s, 0, 8] = X1*dN_dc3_l
        jac_T_M_left[s, 1, 0] = Y1*dN_da1_l
        jac_T_M_left[s, 1, 1] = Y1*dN_da2_l
        jac_T_M_left[s, 1, 2] = Y1*dN_da3_l
        jac_T_M_left[s, 1, 3] = Y1*dN_db1_l + t1
        jac_T_M_left[s, 1, 4] = Y1*dN_db2_l + t2
        jac_T_M_left[s, 1, 5] = Y1*dN_db3_l - t3
        jac_T_M_left[s, 1, 6] = Y1*dN_dc1_l
        jac_T_M_left[s, 1, 7] = Y1*dN_dc2_l
        jac_T_M_left[s, 1, 8] = Y1*dN_dc3_l
        jac_T_M_left[s, 2, 0] = Z1*dN_da1_l
        jac_T_M_left[s, 2, 1] = Z1*dN_da2_l
        jac_T_M_left[s, 2, 2] = Z1*dN_da3_l
        jac_T_M_left[s, 2, 3] = Z1*dN_db1_l
        jac_T_M_left[s, 2, 4] = Z1*dN_db2_l
        jac_T_M_left[s, 2, 5] = Z1*dN_db3_l
        jac_T_M_left[s, 2, 6] = Z1*dN_dc1_l + t1
        jac_T_M_left[s, 2, 7] = Z1*dN_dc2_l + t2
        jac_T_M_left[s, 2, 8] = Z1*dN_dc3_l - t3
        jac_T_M_right[s, 0, 0] = X1*dN_da1_r
        jac_T_M_right[s, 0, 1] = X1*dN_da2_r
        jac_T_M_right[s, 0, 2] = X1*dN_da3_r
        jac_T_M_right[s, 0, 3] = X1*dN_db1_r
        jac_T_M_right[s, 0, 4] = X1*dN_db2_r
        jac_T_M_right[s, 0, 5] = X1*dN_db3_r
        jac_T_M_right[s, 0, 6] = X1*dN_dc1_r
        jac_T_M_right[s, 0, 7] = X1*dN_dc2_r
        jac_T_M_right[s, 0, 8] = X1*dN_dc3_r
        jac_T_M_right[s, 1, 0] = Y1*dN_da1_r
        jac_T_M_right[s, 1, 1] = Y1*dN_da2_r
        jac_T_M_right[s, 1, 2] = Y1*dN_da3_r
        jac_T_M_right[s, 1, 3] = Y1*dN_db1_r
        jac_T_M_right[s, 1, 4] = Y1*dN_db2_r
        jac_T_M_right[s, 1, 5] = Y1*dN_db3_r
        jac_T_M_right[s, 1, 6] = Y1*dN_dc1_r
        jac_T_M_right[s, 1, 7] = Y1*dN_dc2_r
        jac_T_M_right[s, 1, 8] = Y1*dN_dc3_r
        jac_T_M_right[s, 2, 0] = Z1*dN_da1_r
        jac_T_M_right[s, 2, 1] = Z1*dN_da2_r
        jac_T_M_right[s, 2, 2] = Z1*dN_da3_r
        jac_T_M_right[s, 2, 3] = Z1*dN_db1_r
        jac_T_M_right[s, 2, 4] = Z1*dN_db2_r
        jac_T_M_right[s, 2, 5] = Z1*dN_db3_r
        jac_T_M_right[s, 2, 6] = Z1*dN_dc1_r
        jac_T_M_right[s, 2, 7] = Z1*dN_dc2_r
        jac_T_M_right[s, 2, 8] = Z1*dN_dc3_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_M_left.reshape(shape + (3, 9)), jac_T_M_right.reshape(shape + (3, 9)), jac_T_base.reshape(shape + (3, 3))


def model_point_rot_full_closest(obs, f, M_left, M_right, base):
    """Model point and its Jacobian w.r.t. the image coordinates, both rotation matrices and the base (eqs 13-16), closest scale.

    Model point T = N r1 of eqs 13-15 with the scale of signed closest approach: N = ((b x
    r2).(r1 x r2)) / |r1 x r2|^2. Model frame: origin at the left projection centre, right-
    handed, units of the base. The rotations belong to the model: compute them once with
    rotation_aok / rotation_opk, then call this per point (no sines or cosines). T_D_all
    takes the nine elements of each matrix as independent variables, so dT/d(angles_left) =
    T_D_all[:, 4:13] M_D_angles(left) and dT/d(angles_right) = T_D_all[:, 13:22]
    M_D_angles(right), with M_D_angles from rotation_aok / rotation_opk once per model.

    Args:
        obs: (..., 4) [mm] image coordinates (x, y) of the left and (x', y') of the right photo, reduced to the principal point, diapositive sign
        f: (...) [mm] focal length (principal distance), the same for both photos
        M_left: (..., 3, 3) [1] left photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        M_right: (..., 3, 3) [1] right photo's rotation matrix in the model frame, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).
        base: (..., 3) [model units] base (X0, Y0, Z0): the right projection centre in the model frame

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        T_D_all: (..., 3, 25) 3x25 Jacobian, row-major: [25*i + j] = d T[i] / d col j; 3x25: columns x, y, x', y', the nine elements of M_left (row-major), the nine of M_right, X0, Y0, Z0
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    T = np.empty((n,) + (3,), dtype)
    T_D_all = np.empty((n,) + (3, 25), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t0 = 2*N
        h1 = -k1*t0 + v1*w
        h2 = -k2*t0 + v2*w
        h3 = -k3*t0 + v3*w
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        dN_da1_l = dN_dX1*x
        dN_da2_l = dN_dX1*y
        dN_da3_l = -dN_dX1*f_
        dN_db1_l = dN_dY1*x
        dN_db2_l = dN_dY1*y
        dN_db3_l = -dN_dY1*f_
        dN_dc1_l = dN_dZ1*x
        dN_dc2_l = dN_dZ1*y
        dN_dc3_l = -dN_dZ1*f_
        dN_da1_r = dN_dX2*xr
        dN_da2_r = dN_dX2*yr
        dN_da3_r = -dN_dX2*f_
        dN_db1_r = dN_dY2*xr
        dN_db2_r = dN_dY2*yr
        dN_db3_r = -dN_dY2*f_
        dN_dc1_r = dN_dZ2*xr
        dN_dc2_r = dN_dZ2*yr
        dN_dc3_r = -dN_dZ2*f_
        t1 = N*x
        t2 = N*y
        t3 = N*f_
        T[s, 0] = N*X1
        T[s, 1] = N*Y1
        T[s, 2] = N*Z1
        T_D_all[s, 0, 0] = N*a1_l + X1*dN_dx
        T_D_all[s, 0, 1] = N*a2_l + X1*dN_dy
        T_D_all[s, 0, 2] = X1*dN_dxr
        T_D_all[s, 0, 3] = X1*dN_dyr
        T_D_all[s, 0, 4] = X1*dN_da1_l + t1
        T_D_all[s, 0, 5] = X1*dN_da2_l + t2
        T_D_all[s, 0, 6] = X1*dN_da3_l - t3
        T_D_all[s, 0, 7] = X1*dN_db1_l
        T_D_all[s, 0, 8] = X1*dN_db2_l
        T_D_all[s, 0, 9] = X1*dN_db3_l
        T_D_all[s, 0, 10] = X1*dN_dc1_l
        T_D_all[s, 0, 11] = X1*dN_dc2_l
        T_D_all[s, 0, 12] = X1*dN_dc3_l
        T_D_all[s, 0, 13] = X1*dN_da1_r
        T_D_all[s, 0, 14] = X1*dN_da2_r
        T_D_all[s, 0, 15] = X1*dN_da3_r
        T_D_all[s, 0, 16] = X1*dN_db1_r
        T_D_all[s, 0, 17] = X1*dN_db2_r
        T_D_all[s, 0, 18] = X1*dN_db3_r
        T_D_all[s, 0, 19] = X1*dN_dc1_r
        T_D_all[s, 0, 20] = X1*dN_dc2_r
        T_D_all[s, 0, 21] = X1*dN_dc3_r
        T_D_all[s, 0, 22] = X1*dN_dbx
        T_D_all[s, 0, 23] = X1*dN_dby
        T_D_all[s, 0, 24] = X1*dN_dbz
        T_D_all[s, 1, 0] = N*b1_l + Y1*dN_dx
        T_D_all[s, 1, 1] = N*b2_l + Y1*dN_dy
        T_D_all[s, 1, 2] = Y1*dN_dxr
        T_D_all[s, 1, 3] = Y1*dN_dyr
        T_D_all[s, 1, 4] = Y1*dN_da1_l
        T_D_all[s, 1, 5] = Y1*dN_da2_l
        T_D_all[s, 1, 6] = Y1*dN_da3_l
        T_D_all[s, 1, 7] = Y1*dN_db1_l + t1
        T_D_all[s, 1, 8] = Y1*dN_db2_l + t2
        T_D_all[s, 1, 9] = Y1*dN_db3_l - t3
        T_D_all[s, 1, 10] = Y1*dN_dc1_l
        T_D_all[s, 1, 11] = Y1*dN_dc2_l
        T_D_all[s, 1, 12] = Y1*dN_dc3_l
        T_D_all[s, 1, 13] = Y1*dN_da1_r
        T_D_all[s, 1, 14] = Y1*dN_da2_r
        T_D_all[s, 1, 15] = Y1*dN_da3_r
        T_D_all[s, 1, 16] = Y1*dN_db1_r
        T_D_all[s, 1, 17] = Y1*dN_db2_r
        T_D_all[s, 1, 18] = Y1*dN_db3_r
        T_D_all[s, 1, 19] = Y1*dN_dc1_r
        T_D_all[s, 1, 20] = Y1*dN_dc2_r
        T_D_all[s, 1, 21] = Y1*dN_dc3_r
        T_D_all[s, 1, 22] = Y1*dN_dbx
        T_D_all[s, 1, 23] = Y1*dN_dby
        T_D_all[s, 1, 24] = Y1*dN_dbz
        T_D_all[s, 2, 0] = N*c1_l + Z1*dN_dx
        T_D_all[s, 2, 1] = N*c2_l + Z1*dN_dy
        T_D_all[s, 2, 2] = Z1*dN_dxr
        T_D_all[s, 2, 3] = Z1*dN_dyr
        T_D_all[s, 2, 4] = Z1*dN_da1_l
        T_D_all[s, 2, 5] = Z1*dN_da2_l
        T_D_all[s, 2, 6] = Z1*dN_da3_l
        T_D_all[s, 2, 7] = Z1*dN_db1_l
        T_D_all[s, 2, 8] = Z1*dN_db2_l
        T_D_all[s, 2, 9] = Z1*dN_db3_l
        T_D_all[s, 2, 10] = Z1*dN_dc1_l + t1
        T_D_all[s, 2, 11] = Z1*dN_dc2_l + t2
        T_D_all[s, 2, 12] = Z1*dN_dc3_l - t3
        T_D_all[s, 2, 13] = Z1*dN_da1_r
        T_D_all[s, 2, 14] = Z1*dN_da2_r
        T_D_all[s, 2, 15] = Z1*dN_da3_r
        T_D_all[s, 2, 16] = Z1*dN_db1_r
        T_D_all[s, 2, 17] = Z1*dN_db2_r
        T_D_all[s, 2, 18] = Z1*dN_db3_r
        T_D_all[s, 2, 19] = Z1*dN_dc1_r
        T_D_all[s, 2, 20] = Z1*dN_dc2_r
        T_D_all[s, 2, 21] = Z1*dN_dc3_r
        T_D_all[s, 2, 22] = Z1*dN_dbx
        T_D_all[s, 2, 23] = Z1*dN_dby
        T_D_all[s, 2, 24] = Z1*dN_dbz
    return T.reshape(shape + (3,)), T_D_all.reshape(shape + (3, 25))


def model_point_rot_full_closest_jacobians(obs, f, M_left, M_right, base):
    """Every output of model_point_rot_full_closest w.r.t. every argument (the blocks of jac_phototri_model_point_rot_full_closest_casadi).

    Returns jac_T_obs, jac_T_f, jac_T_M_left, jac_T_M_right, jac_T_base, each (..., rows, cols).
    """
    (obs, f, M_left, M_right, base,), shape, dtype, n, chunks = prepare_batch(
        (obs, f, M_left, M_right, base,), ((4,), (), (3, 3), (3, 3), (3,)), ['obs', 'f', 'M_left', 'M_right', 'base'],
        [True, False, False, False, False])
    f_ = f
    a1_l = M_left[..., 0, 0]
    a2_l = M_left[..., 0, 1]
    a3_l = M_left[..., 0, 2]
    b1_l = M_left[..., 1, 0]
    b2_l = M_left[..., 1, 1]
    b3_l = M_left[..., 1, 2]
    c1_l = M_left[..., 2, 0]
    c2_l = M_left[..., 2, 1]
    c3_l = M_left[..., 2, 2]
    a1_r = M_right[..., 0, 0]
    a2_r = M_right[..., 0, 1]
    a3_r = M_right[..., 0, 2]
    b1_r = M_right[..., 1, 0]
    b2_r = M_right[..., 1, 1]
    b3_r = M_right[..., 1, 2]
    c1_r = M_right[..., 2, 0]
    c2_r = M_right[..., 2, 1]
    c3_r = M_right[..., 2, 2]
    bx = base[..., 0]
    by = base[..., 1]
    bz = base[..., 2]
    jac_T_obs = np.empty((n,) + (3, 4), dtype)
    jac_T_f = np.empty((n,) + (3, 1), dtype)
    jac_T_M_left = np.empty((n,) + (3, 9), dtype)
    jac_T_M_right = np.empty((n,) + (3, 9), dtype)
    jac_T_base = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        x = obs[s, 0]
        y = obs[s, 1]
        xr = obs[s, 2]
        yr = obs[s, 3]
        X1 = a1_l*x + a2_l*y - a3_l*f_
        Y1 = b1_l*x + b2_l*y - b3_l*f_
        Z1 = c1_l*x + c2_l*y - c3_l*f_
        X2 = a1_r*xr + a2_r*yr - a3_r*f_
        Y2 = b1_r*xr + b2_r*yr - b3_r*f_
        Z2 = c1_r*xr + c2_r*yr - c3_r*f_
        u1 = Y1*Z2 - Y2*Z1
        u2 = -X1*Z2 + X2*Z1
        u3 = X1*Y2 - X2*Y1
        v1 = -Y2*bz + Z2*by
        v2 = X2*bz - Z2*bx
        v3 = -X2*by + Y2*bx
        U = (u1*u1) + (u2*u2) + (u3*u3)
        w = (1.0/U)
        N = w*(u1*v1 + u2*v2 + u3*v3)
        k1 = u1*w
        k2 = u2*w
        k3 = u3*w
        t0 = 2*N
        h1 = -k1*t0 + v1*w
        h2 = -k2*t0 + v2*w
        h3 = -k3*t0 + v3*w
        dN_dX1 = Y2*h3 - Z2*h2
        dN_dY1 = -X2*h3 + Z2*h1
        dN_dZ1 = X2*h2 - Y2*h1
        dN_dbx = Y2*k3 - Z2*k2
        dN_dby = -X2*k3 + Z2*k1
        dN_dbz = X2*k2 - Y2*k1
        dN_dX2 = -Y1*h3 + Z1*h2 - by*k3 + bz*k2
        dN_dY2 = X1*h3 - Z1*h1 + bx*k3 - bz*k1
        dN_dZ2 = -X1*h2 + Y1*h1 - bx*k2 + by*k1
        dN_dx = a1_l*dN_dX1 + b1_l*dN_dY1 + c1_l*dN_dZ1
        dN_dy = a2_l*dN_dX1 + b2_l*dN_dY1 + c2_l*dN_dZ1
        dN_dxr = a1_r*dN_dX2 + b1_r*dN_dY2 + c1_r*dN_dZ2
        dN_dyr = a2_r*dN_dX2 + b2_r*dN_dY2 + c2_r*dN_dZ2
        dN_df = -a3_l*dN_dX1 - a3_r*dN_dX2 - b3_l*dN_dY1 - b3_r*dN_dY2 - c3_l*dN_dZ1 - c3_r*dN_dZ2
        dN_da1_l = dN_dX1*x
        dN_da2_l = dN_dX1*y
        dN_da3_l = -dN_dX1*f_
        dN_db1_l = dN_dY1*x
        dN_db2_l = dN_dY1*y
        dN_db3_l = -dN_dY1*f_
        dN_dc1_l = dN_dZ1*x
        dN_dc2_l = dN_dZ1*y
        dN_dc3_l = -dN_dZ1*f_
        dN_da1_r = dN_dX2*xr
        dN_da2_r = dN_dX2*yr
        dN_da3_r = -dN_dX2*f_
        dN_db1_r = dN_dY2*xr
        dN_db2_r = dN_dY2*yr
        dN_db3_r = -dN_dY2*f_
        dN_dc1_r = dN_dZ2*xr
        dN_dc2_r = dN_dZ2*yr
        dN_dc3_r = -dN_dZ2*f_
        t1 = N*x
        t2 = N*y
        t3 = N*f_
        jac_T_obs[s, 0, 0] = N*a1_l + X1*dN_dx
        jac_T_obs[s, 0, 1] = N*a2_l + X1*dN_dy
        jac_T_obs[s, 0, 2] = X1*dN_dxr
        jac_T_obs[s, 0, 3] = X1*dN_dyr
        jac_T_obs[s, 1, 0] = N*b1_l + Y1*dN_dx
        jac_T_obs[s, 1, 1] = N*b2_l + Y1*dN_dy
        jac_T_obs[s, 1, 2] = Y1*dN_dxr
        jac_T_obs[s, 1, 3] = Y1*dN_dyr
        jac_T_obs[s, 2, 0] = N*c1_l + Z1*dN_dx
        jac_T_obs[s, 2, 1] = N*c2_l + Z1*dN_dy
        jac_T_obs[s, 2, 2] = Z1*dN_dxr
        jac_T_obs[s, 2, 3] = Z1*dN_dyr
        jac_T_f[s, 0, 0] = -N*a3_l + X1*dN_df
        jac_T_f[s, 1, 0] = -N*b3_l + Y1*dN_df
        jac_T_f[s, 2, 0] = -N*c3_l + Z1*dN_df
        jac_T_M_left[s, 0, 0] = X1*dN_da1_l + t1
        jac_T_M_left[s, 0, 1] = X1*dN_da2_l + t2
        jac_T_M_left[s, 0, 2] = X1*dN_da3_l - t3
        jac_T_M_left[s, 0, 3] = X1*dN_db1_l
        jac_T_M_left[s, 0, 4] = X1*dN_db2_l
        jac_T_M_left[s, 0, 5] = X1*dN_db3_l
        jac_T_M_left[s, 0, 6] = X1*dN_dc1_l
        jac_T_M_left[s, 0, 7] = X1*dN_dc2_l
        jac_T_M_left[s, 0, 8] = X1*dN_dc3_l
        jac_T_M_left[s, 1, 0] = Y1*dN_da1_l
        jac_T_M_left[s, 1, 1] = Y1*dN_da2_l
        jac_T_M_left[s, 1, 2] = Y1*dN_da3_l
        jac_T_M_left[s, 1, 3] = Y1*dN_db1_l + t1
        jac_T_M_left[s, 1, 4] = Y1*dN_db2_l + t2
        jac_T_M_left[s, 1, 5] = Y1*dN_db3_l - t3
        jac_T_M_left[s, 1, 6] = Y1*dN_dc1_l
        jac_T_M_left[s, 1, 7] = Y1*dN_dc2_l
        jac_T_M_left[s, 1, 8] = Y1*dN_dc3_l
        jac_T_M_left[s, 2, 0] = Z1*dN_da1_l
        jac_T_M_left[s, 2, 1] = Z1*dN_da2_l
        jac_T_M_left[s, 2, 2] = Z1*dN_da3_l
        jac_T_M_left[s, 2, 3] = Z1*dN_db1_l
        jac_T_M_left[s, 2, 4] = Z1*dN_db2_l
        jac_T_M_left[s, 2, 5] = Z1*dN_db3_l
        jac_T_M_left[s, 2, 6] = Z1*dN_dc1_l + t1
        jac_T_M_left[s, 2, 7] = Z1*dN_dc2_l + t2
        jac_T_M_left[s, 2, 8] = Z1*dN_dc3_l - t3
        jac_T_M_right[s, 0, 0] = X1*dN_da1_r
        jac_T_M_right[s, 0, 1] = X1*dN_da2_r
        jac_T_M_right[s, 0, 2] = X1*dN_da3_r
        jac_T_M_right[s, 0, 3] = X1*dN_db1_r
        jac_T_M_right[s, 0, 4] = X1*dN_db2_r
        jac_T_M_right[s, 0, 5] = X1*dN_db3_r
        jac_T_M_right[s, 0, 6] = X1*dN_dc1_r
        jac_T_M_right[s, 0, 7] = X1*dN_dc2_r
        jac_T_M_right[s, 0, 8] = X1*dN_dc3_r
        jac_T_M_right[s, 1, 0] = Y1*dN_da1_r
        jac_T_M_right[s, 1, 1] = Y1*dN_da2_r
        jac_T_M_right[s, 1, 2] = Y1*dN_da3_r
        jac_T_M_right[s, 1, 3] = Y1*dN_db1_r
        jac_T_M_right[s, 1, 4] = Y1*dN_db2_r
        jac_T_M_right[s, 1, 5] = Y1*dN_db3_r
        jac_T_M_right[s, 1, 6] = Y1*dN_dc1_r
        jac_T_M_right[s, 1, 7] = Y1*dN_dc2_r
        jac_T_M_right[s, 1, 8] = Y1*dN_dc3_r
        jac_T_M_right[s, 2, 0] = Z1*dN_da1_r
        jac_T_M_right[s, 2, 1] = Z1*dN_da2_r
        jac_T_M_right[s, 2, 2] = Z1*dN_da3_r
        jac_T_M_right[s, 2, 3] = Z1*dN_db1_r
        jac_T_M_right[s, 2, 4] = Z1*dN_db2_r
        jac_T_M_right[s, 2, 5] = Z1*dN_db3_r
        jac_T_M_right[s, 2, 6] = Z1*dN_dc1_r
        jac_T_M_right[s, 2, 7] = Z1*dN_dc2_r
        jac_T_M_right[s, 2, 8] = Z1*dN_dc3_r
        jac_T_base[s, 0, 0] = X1*dN_dbx
        jac_T_base[s, 0, 1] = X1*dN_dby
        jac_T_base[s, 0, 2] = X1*dN_dbz
        jac_T_base[s, 1, 0] = Y1*dN_dbx
        jac_T_base[s, 1, 1] = Y1*dN_dby
        jac_T_base[s, 1, 2] = Y1*dN_dbz
        jac_T_base[s, 2, 0] = Z1*dN_dbx
        jac_T_base[s, 2, 1] = Z1*dN_dby
        jac_T_base[s, 2, 2] = Z1*dN_dbz
    return jac_T_obs.reshape(shape + (3, 4)), jac_T_f.reshape(shape + (3, 1)), jac_T_M_left.reshape(shape + (3, 9)), jac_T_M_right.reshape(shape + (3, 9)), jac_T_base.reshape(shape + (3, 3))
