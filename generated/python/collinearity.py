"""generated from derive/collinearity.py by templates/python/family.py.jinja; do not edit; run `make generate`.

numpy kernels of the collinearity family: Collinearity: image coordinates of a ground point (the bundle method).

Every function broadcasts over leading axes: an argument of size n has shape (..., n), a
3x3 matrix (..., 3, 3), a scalar (...); outputs likewise, a Jacobian block of an output of
size r w.r.t. c columns has shape (..., r, c). The dtype follows the inputs, so complex
inputs give complex-step derivatives. A kernel with per-point arguments evaluates the
points in chunks (see _support.prepare_batch), after the work on the shared arguments.
"""

import numpy as np
from numpy import arcsin, arctan2, cos, sin, sqrt  # noqa: F401

from ._support import prepare_batch


def collinearity_aok(P_G, P_S, angles, interior):
    """Image coordinates of a ground point and their partials, alpha-omega-kappa angles.

    x = x0 - f u/w, y = y0 - f v/w, (u, v, w) = M^T (P_G - P_S). Angles: alpha-omega-kappa
    (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
    -sin], [0, 1, 0], [sin, 0, cos]].

    Args:
        P_G: (..., 3) [m] ground point (X_G, Y_G, Z_G)
        P_S: (..., 3) [m] projection centre (X_S, Y_S, Z_S)
        angles: (..., 3) [rad] photo's rotation (alpha, omega, kappa)
        interior: (..., 3) [mm] interior orientation (f, x0, y0)

    Returns:
        xy: (..., 2) 2 values [mm]: image coordinates (x, y)
        xy_D_ground: (..., 2, 3) 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns X_G, Y_G, Z_G
        xy_D_exterior: (..., 2, 6) 2x6 Jacobian, row-major: [6*i + j] = d xy[i] / d col j; 2x6: columns X_S, Y_S, Z_S, then the three angles
        xy_D_interior: (..., 2, 3) 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns f, x0, y0
    """
    (P_G, P_S, angles, interior,), shape, dtype, n, chunks = prepare_batch(
        (P_G, P_S, angles, interior,), ((3,), (3,), (3,), (3,)), ['P_G', 'P_S', 'angles', 'interior'],
        [True, False, False, False])
    XS = P_S[..., 0]
    YS = P_S[..., 1]
    ZS = P_S[..., 2]
    alpha = angles[..., 0]
    omega = angles[..., 1]
    kappa = angles[..., 2]
    f = interior[..., 0]
    x0 = interior[..., 1]
    y0 = interior[..., 2]
    t12 = cos(omega)
    t3 = sin(alpha)
    t4 = sin(kappa)
    t5 = t3*t4
    da1_domega = -t12*t5
    t1 = cos(kappa)
    t8 = t1*t3
    da2_domega = -t12*t8
    t2 = sin(omega)
    da3_domega = t2*t3
    db1_domega = -t2*t4
    db2_domega = -t1*t2
    t0 = cos(alpha)
    t9 = t0*t4
    dc1_domega = t12*t9
    t14 = t0*t1
    dc2_domega = t12*t14
    dc3_domega = -t0*t2
    t10 = t2*t9 + t8
    t18 = t12*t4
    t6 = -t0*t1 + t2*t5
    t13 = -t2*t8 - t9
    t15 = -t14*t2 + t5
    t19 = t1*t12
    t16 = -t12*t3
    t17 = t0*t12
    xy = np.empty((n,) + (2,), dtype)
    xy_D_ground = np.empty((n,) + (2, 3), dtype)
    xy_D_exterior = np.empty((n,) + (2, 6), dtype)
    xy_D_interior = np.zeros((n,) + (2, 3), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XS
        DY = YG - YS
        DZ = ZG - ZS
        u = -DX*t6 + DY*t18 + DZ*t10
        du_dalpha = -DX*t10 - DZ*t6
        du_domega = DX*da1_domega + DY*db1_domega + DZ*dc1_domega
        du_dkappa = DX*t13 + DY*t19 - DZ*t15
        dv_dalpha = DX*t15 + DZ*t13
        dv_domega = DX*da2_domega + DY*db2_domega + DZ*dc2_domega
        dv_dkappa = DX*t6 - DY*t18 - DZ*t10
        w = DX*t16 - DY*t2 + DZ*t17
        dw_dalpha = -DX*t17 + DZ*t16
        dw_domega = DX*da3_domega - DY*t12 + DZ*dc3_domega
        t21 = (1.0/w)
        t22 = t21*u
        t23 = du_dkappa*t21
        t24 = f*t21
        t25 = (1.0/(w*w))
        t26 = -f*t16*t25*u - t24*t6
        t27 = f*t2*t25*u + t18*t24
        t28 = -f*t17*t25*u + t10*t24
        t29 = -du_dkappa*f*t16*t25 + t13*t24
        t30 = du_dkappa*f*t2*t25 + t19*t24
        t31 = -du_dkappa*f*t17*t25 - t15*t24
        xy[s, 0] = -f*t22 + x0
        xy[s, 1] = -f*t23 + y0
        xy_D_ground[s, 0, 0] = -t26
        xy_D_ground[s, 0, 1] = -t27
        xy_D_ground[s, 0, 2] = -t28
        xy_D_ground[s, 1, 0] = -t29
        xy_D_ground[s, 1, 1] = -t30
        xy_D_ground[s, 1, 2] = -t31
        xy_D_exterior[s, 0, 0] = t26
        xy_D_exterior[s, 0, 1] = t27
        xy_D_exterior[s, 0, 2] = t28
        xy_D_exterior[s, 0, 3] = -du_dalpha*t24 + dw_dalpha*f*t25*u
        xy_D_exterior[s, 0, 4] = -du_domega*t24 + dw_domega*f*t25*u
        xy_D_exterior[s, 0, 5] = -du_dkappa*t24
        xy_D_exterior[s, 1, 0] = t29
        xy_D_exterior[s, 1, 1] = t30
        xy_D_exterior[s, 1, 2] = t31
        xy_D_exterior[s, 1, 3] = du_dkappa*dw_dalpha*f*t25 - dv_dalpha*t24
        xy_D_exterior[s, 1, 4] = du_dkappa*dw_domega*f*t25 - dv_domega*t24
        xy_D_exterior[s, 1, 5] = -dv_dkappa*t24
        xy_D_interior[s, 0, 0] = -t22
        xy_D_interior[s, 0, 1] = 1
        xy_D_interior[s, 1, 0] = -t23
        xy_D_interior[s, 1, 2] = 1
    return xy.reshape(shape + (2,)), xy_D_ground.reshape(shape + (2, 3)), xy_D_exterior.reshape(shape + (2, 6)), xy_D_interior.reshape(shape + (2, 3))


def collinearity_aok_jacobians(P_G, P_S, angles, interior):
    """Every output of collinearity_aok w.r.t. every argument (the blocks of jac_phototri_collinearity_aok_casadi).

    Returns jac_xy_P_G, jac_xy_P_S, jac_xy_angles, jac_xy_interior, each (..., rows, cols).
    """
    (P_G, P_S, angles, interior,), shape, dtype, n, chunks = prepare_batch(
        (P_G, P_S, angles, interior,), ((3,), (3,), (3,), (3,)), ['P_G', 'P_S', 'angles', 'interior'],
        [True, False, False, False])
    XS = P_S[..., 0]
    YS = P_S[..., 1]
    ZS = P_S[..., 2]
    alpha = angles[..., 0]
    omega = angles[..., 1]
    kappa = angles[..., 2]
    f = interior[..., 0]
    t12 = cos(omega)
    t3 = sin(alpha)
    t4 = sin(kappa)
    t5 = t3*t4
    da1_domega = -t12*t5
    t1 = cos(kappa)
    t8 = t1*t3
    da2_domega = -t12*t8
    t2 = sin(omega)
    da3_domega = t2*t3
    db1_domega = -t2*t4
    db2_domega = -t1*t2
    t0 = cos(alpha)
    t9 = t0*t4
    dc1_domega = t12*t9
    t14 = t0*t1
    dc2_domega = t12*t14
    dc3_domega = -t0*t2
    t10 = t2*t9 + t8
    t18 = t12*t4
    t6 = -t0*t1 + t2*t5
    t13 = -t2*t8 - t9
    t15 = -t14*t2 + t5
    t19 = t1*t12
    t16 = -t12*t3
    t17 = t0*t12
    jac_xy_P_G = np.empty((n,) + (2, 3), dtype)
    jac_xy_P_S = np.empty((n,) + (2, 3), dtype)
    jac_xy_angles = np.empty((n,) + (2, 3), dtype)
    jac_xy_interior = np.zeros((n,) + (2, 3), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XS
        DY = YG - YS
        DZ = ZG - ZS
        u = -DX*t6 + DY*t18 + DZ*t10
        du_dalpha = -DX*t10 - DZ*t6
        du_domega = DX*da1_domega + DY*db1_domega + DZ*dc1_domega
        du_dkappa = DX*t13 + DY*t19 - DZ*t15
        dv_dalpha = DX*t15 + DZ*t13
        dv_domega = DX*da2_domega + DY*db2_domega + DZ*dc2_domega
        dv_dkappa = DX*t6 - DY*t18 - DZ*t10
        w = DX*t16 - DY*t2 + DZ*t17
        dw_dalpha = -DX*t17 + DZ*t16
        dw_domega = DX*da3_domega - DY*t12 + DZ*dc3_domega
        t21 = (1.0/w)
        t22 = f*t21
        t23 = (1.0/(w*w))
        t24 = -f*t16*t23*u - t22*t6
        t25 = f*t2*t23*u + t18*t22
        t26 = -f*t17*t23*u + t10*t22
        t27 = -du_dkappa*f*t16*t23 + t13*t22
        t28 = du_dkappa*f*t2*t23 + t19*t22
        t29 = -du_dkappa*f*t17*t23 - t15*t22
        jac_xy_P_G[s, 0, 0] = -t24
        jac_xy_P_G[s, 0, 1] = -t25
        jac_xy_P_G[s, 0, 2] = -t26
        jac_xy_P_G[s, 1, 0] = -t27
        jac_xy_P_G[s, 1, 1] = -t28
        jac_xy_P_G[s, 1, 2] = -t29
        jac_xy_P_S[s, 0, 0] = t24
        jac_xy_P_S[s, 0, 1] = t25
        jac_xy_P_S[s, 0, 2] = t26
        jac_xy_P_S[s, 1, 0] = t27
        jac_xy_P_S[s, 1, 1] = t28
        jac_xy_P_S[s, 1, 2] = t29
        jac_xy_angles[s, 0, 0] = -du_dalpha*t22 + dw_dalpha*f*t23*u
        jac_xy_angles[s, 0, 1] = -du_domega*t22 + dw_domega*f*t23*u
        jac_xy_angles[s, 0, 2] = -du_dkappa*t22
        jac_xy_angles[s, 1, 0] = du_dkappa*dw_dalpha*f*t23 - dv_dalpha*t22
        jac_xy_angles[s, 1, 1] = du_dkappa*dw_domega*f*t23 - dv_domega*t22
        jac_xy_angles[s, 1, 2] = -dv_dkappa*t22
        jac_xy_interior[s, 0, 0] = -t21*u
        jac_xy_interior[s, 0, 1] = 1
        jac_xy_interior[s, 1, 0] = -du_dkappa*t21
        jac_xy_interior[s, 1, 2] = 1
    return jac_xy_P_G.reshape(shape + (2, 3)), jac_xy_P_S.reshape(shape + (2, 3)), jac_xy_angles.reshape(shape + (2, 3)), jac_xy_interior.reshape(shape + (2, 3))


def collinearity_opk(P_G, P_S, angles, interior):
    """Image coordinates of a ground point and their partials, omega-phi-kappa angles.

    x = x0 - f u/w, y = y0 - f v/w, (u, v, w) = M^T (P_G - P_S). Angles: omega-phi-kappa
    (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.

    Args:
        P_G: (..., 3) [m] ground point (X_G, Y_G, Z_G)
        P_S: (..., 3) [m] projection centre (X_S, Y_S, Z_S)
        angles: (..., 3) [rad] photo's rotation (omega, phi, kappa)
        interior: (..., 3) [mm] interior orientation (f, x0, y0)

    Returns:
        xy: (..., 2) 2 values [mm]: image coordinates (x, y)
        xy_D_ground: (..., 2, 3) 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns X_G, Y_G, Z_G
        xy_D_exterior: (..., 2, 6) 2x6 Jacobian, row-major: [6*i + j] = d xy[i] / d col j; 2x6: columns X_S, Y_S, Z_S, then the three angles
        xy_D_interior: (..., 2, 3) 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns f, x0, y0
    """
    (P_G, P_S, angles, interior,), shape, dtype, n, chunks = prepare_batch(
        (P_G, P_S, angles, interior,), ((3,), (3,), (3,), (3,)), ['P_G', 'P_S', 'angles', 'interior'],
        [True, False, False, False])
    XS = P_S[..., 0]
    YS = P_S[..., 1]
    ZS = P_S[..., 2]
    omega = angles[..., 0]
    phi = angles[..., 1]
    kappa = angles[..., 2]
    f = interior[..., 0]
    x0 = interior[..., 1]
    y0 = interior[..., 2]
    t10 = sin(omega)
    t0 = cos(kappa)
    t1 = cos(phi)
    t2 = t0*t1
    db1_dphi = t10*t2
    t5 = sin(kappa)
    t6 = t1*t5
    db2_dphi = -t10*t6
    t3 = sin(phi)
    db3_dphi = t10*t3
    t9 = cos(omega)
    dc1_dphi = -t2*t9
    dc2_dphi = t6*t9
    dc3_dphi = -t3*t9
    t4 = t0*t3
    t11 = t10*t4 + t5*t9
    t12 = -t0*t3*t9 + t10*t5
    t8 = t3*t5
    t14 = t0*t9 - t10*t8
    t15 = t0*t10 + t8*t9
    t16 = -t1*t10
    t17 = t1*t9
    xy = np.empty((n,) + (2,), dtype)
    xy_D_ground = np.empty((n,) + (2, 3), dtype)
    xy_D_exterior = np.empty((n,) + (2, 6), dtype)
    xy_D_interior = np.zeros((n,) + (2, 3), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XS
        DY = YG - YS
        DZ = ZG - ZS
        u = DX*t2 + DY*t11 + DZ*t12
        du_domega = -DY*t12 + DZ*t11
        du_dphi = -DX*t4 + DY*db1_dphi + DZ*dc1_dphi
        du_dkappa = -DX*t6 + DY*t14 + DZ*t15
        dv_domega = -DY*t15 + DZ*t14
        dv_dphi = DX*t8 + DY*db2_dphi + DZ*dc2_dphi
        dv_dkappa = -DX*t2 - DY*t11 - DZ*t12
        w = DX*t3 + DY*t16 + DZ*t17
        dw_domega = -DY*t17 + DZ*t16
        dw_dphi = DX*t1 + DY*db3_dphi + DZ*dc3_dphi
        t18 = (1.0/w)
        t19 = t18*u
        t20 = du_dkappa*t18
        t21 = f*t18
        t22 = (1.0/(w*w))
        t23 = -f*t22*t3*u + t2*t21
        t24 = -f*t16*t22*u + t11*t21
        t25 = -f*t17*t22*u + t12*t21
        t26 = -du_dkappa*f*t22*t3 - t21*t6
        t27 = -du_dkappa*f*t16*t22 + t14*t21
        t28 = -du_dkappa*f*t17*t22 + t15*t21
        xy[s, 0] = -f*t19 + x0
        xy[s, 1] = -f*t20 + y0
        xy_D_ground[s, 0, 0] = -t23
        xy_D_ground[s, 0, 1] = -t24
        xy_D_ground[s, 0, 2] = -t25
        xy_D_ground[s, 1, 0] = -t26
        xy_D_ground[s, 1, 1] = -t27
        xy_D_ground[s, 1, 2] = -t28
        xy_D_exterior[s, 0, 0] = t23
        xy_D_exterior[s, 0, 1] = t24
        xy_D_exterior[s, 0, 2] = t25
        xy_D_exterior[s, 0, 3] = -du_domega*t21 + dw_domega*f*t22*u
        xy_D_exterior[s, 0, 4] = -du_dphi*t21 + dw_dphi*f*t22*u
        xy_D_exterior[s, 0, 5] = -du_dkappa*t21
        xy_D_exterior[s, 1, 0] = t26
        xy_D_exterior[s, 1, 1] = t27
        xy_D_exterior[s, 1, 2] = t28
        xy_D_exterior[s, 1, 3] = du_dkappa*dw_domega*f*t22 - dv_domega*t21
        xy_D_exterior[s, 1, 4] = du_dkappa*dw_dphi*f*t22 - dv_dphi*t21
        xy_D_exterior[s, 1, 5] = -dv_dkappa*t21
        xy_D_interior[s, 0, 0] = -t19
        xy_D_interior[s, 0, 1] = 1
        xy_D_interior[s, 1, 0] = -t20
        xy_D_interior[s, 1, 2] = 1
    return xy.reshape(shape + (2,)), xy_D_ground.reshape(shape + (2, 3)), xy_D_exterior.reshape(shape + (2, 6)), xy_D_interior.reshape(shape + (2, 3))


def collinearity_opk_jacobians(P_G, P_S, angles, interior):
    """Every output of collinearity_opk w.r.t. every argument (the blocks of jac_phototri_collinearity_opk_casadi).

    Returns jac_xy_P_G, jac_xy_P_S, jac_xy_angles, jac_xy_interior, each (..., rows, cols).
    """
    (P_G, P_S, angles, interior,), shape, dtype, n, chunks = prepare_batch(
        (P_G, P_S, angles, interior,), ((3,), (3,), (3,), (3,)), ['P_G', 'P_S', 'angles', 'interior'],
        [True, False, False, False])
    XS = P_S[..., 0]
    YS = P_S[..., 1]
    ZS = P_S[..., 2]
    omega = angles[..., 0]
    phi = angles[..., 1]
    kappa = angles[..., 2]
    f = interior[..., 0]
    t10 = sin(omega)
    t0 = cos(kappa)
    t1 = cos(phi)
    t2 = t0*t1
    db1_dphi = t10*t2
    t5 = sin(kappa)
    t6 = t1*t5
    db2_dphi = -t10*t6
    t3 = sin(phi)
    db3_dphi = t10*t3
    t9 = cos(omega)
    dc1_dphi = -t2*t9
    dc2_dphi = t6*t9
    dc3_dphi = -t3*t9
    t4 = t0*t3
    t11 = t10*t4 + t5*t9
    t12 = -t0*t3*t9 + t10*t5
    t8 = t3*t5
    t14 = t0*t9 - t10*t8
    t15 = t0*t10 + t8*t9
    t16 = -t1*t10
    t17 = t1*t9
    jac_xy_P_G = np.empty((n,) + (2, 3), dtype)
    jac_xy_P_S = np.empty((n,) + (2, 3), dtype)
    jac_xy_angles = np.empty((n,) + (2, 3), dtype)
    jac_xy_interior = np.zeros((n,) + (2, 3), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XS
        DY = YG - YS
        DZ = ZG - ZS
        u = DX*t2 + DY*t11 + DZ*t12
        du_domega = -DY*t12 + DZ*t11
        du_dphi = -DX*t4 + DY*db1_dphi + DZ*dc1_dphi
        du_dkappa = -DX*t6 + DY*t14 + DZ*t15
        dv_domega = -DY*t15 + DZ*t14
        dv_dphi = DX*t8 + DY*db2_dphi + DZ*dc2_dphi
        dv_dkappa = -DX*t2 - DY*t11 - DZ*t12
        w = DX*t3 + DY*t16 + DZ*t17
        dw_domega = -DY*t17 + DZ*t16
        dw_dphi = DX*t1 + DY*db3_dphi + DZ*dc3_dphi
        t18 = (1.0/w)
        t19 = f*t18
        t20 = (1.0/(w*w))
        t21 = -f*t20*t3*u + t19*t2
        t22 = -f*t16*t20*u + t11*t19
        t23 = -f*t17*t20*u + t12*t19
        t24 = -du_dkappa*f*t20*t3 - t19*t6
        t25 = -du_dkappa*f*t16*t20 + t14*t19
        t26 = -du_dkappa*f*t17*t20 + t15*t19
        jac_xy_P_G[s, 0, 0] = -t21
        jac_xy_P_G[s, 0, 1] = -t22
        jac_xy_P_G[s, 0, 2] = -t23
        jac_xy_P_G[s, 1, 0] = -t24
        jac_xy_P_G[s, 1, 1] = -t25
        jac_xy_P_G[s, 1, 2] = -t26
        jac_xy_P_S[s, 0, 0] = t21
        jac_xy_P_S[s, 0, 1] = t22
        jac_xy_P_S[s, 0, 2] = t23
        jac_xy_P_S[s, 1, 0] = t24
        jac_xy_P_S[s, 1, 1] = t25
        jac_xy_P_S[s, 1, 2] = t26
        jac_xy_angles[s, 0, 0] = -du_domega*t19 + dw_domega*f*t20*u
        jac_xy_angles[s, 0, 1] = -du_dphi*t19 + dw_dphi*f*t20*u
        jac_xy_angles[s, 0, 2] = -du_dkappa*t19
        jac_xy_angles[s, 1, 0] = du_dkappa*dw_domega*f*t20 - dv_domega*t19
        jac_xy_angles[s, 1, 1] = du_dkappa*dw_dphi*f*t20 - dv_dphi*t19
        jac_xy_angles[s, 1, 2] = -dv_dkappa*t19
        jac_xy_interior[s, 0, 0] = -t18*u
        jac_xy_interior[s, 0, 1] = 1
        jac_xy_interior[s, 1, 0] = -du_dkappa*t18
        jac_xy_interior[s, 1, 2] = 1
    return jac_xy_P_G.reshape(shape + (2, 3)), jac_xy_P_S.reshape(shape + (2, 3)), jac_xy_angles.reshape(shape + (2, 3)), jac_xy_interior.reshape(shape + (2, 3))
