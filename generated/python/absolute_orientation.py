"""generated from derive/absolute_orientation.py by templates/python/family.py.jinja; do not edit; run `make generate`.

numpy kernels of the absolute_orientation family: Absolute (geodetic) orientation of a model (eqs 19-20).

Every function broadcasts over leading axes: an argument of size n has shape (..., n), a
3x3 matrix (..., 3, 3), a scalar (...); outputs likewise, a Jacobian block of an output of
size r w.r.t. c columns has shape (..., r, c). The dtype follows the inputs, so complex
inputs give complex-step derivatives. A kernel with per-point arguments evaluates the
points in chunks (see _support.prepare_batch), after the work on the shared arguments.
"""

import numpy as np
from numpy import arcsin, arctan2, cos, sin, sqrt  # noqa: F401

from ._support import prepare_batch


def absolute_orientation_aok(P_H, angles, t, P_G):
    """Model coordinates of a ground point and B_i (eqs 19-20), alpha-omega-kappa angles.

    T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
    20, with dT/d(angle_k) = T x (M0^T e_k), e_k the angle's axis. Angles: alpha-omega-kappa
    (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
    -sin], [0, 1, 0], [sin, 0, cos]]. Ground frame right-handed, metres.

    Args:
        P_H: (..., 3) [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
        angles: (..., 3) [rad] model rotation (alpha, omega, kappa): ground = M0 @ model
        t: (...) [model units per m] scale of the model
        P_G: (..., 3) [m] ground coordinates (X_G, Y_G, Z_G) of the point

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        B: (..., 3, 10) 3x10 Jacobian, row-major: [10*i + j] = d T[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
    """
    (P_H, angles, t, P_G,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, P_G,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'P_G'],
        [False, False, False, True])
    XH = P_H[..., 0]
    YH = P_H[..., 1]
    ZH = P_H[..., 2]
    alpha_0 = angles[..., 0]
    omega_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t0 = cos(alpha_0)
    t1 = cos(kappa_0)
    t2 = sin(omega_0)
    t3 = sin(alpha_0)
    t4 = sin(kappa_0)
    t5 = t3*t4
    a1_0 = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_0 = -t2*t7 - t6
    t8 = cos(omega_0)
    a3_0 = -t3*t8
    b1_0 = t4*t8
    b2_0 = t1*t8
    c1_0 = t2*t6 + t7
    c2_0 = t0*t1*t2 - t5
    c3_0 = t0*t8
    dX_dDX = a1_0*t_
    dX_dDY = b1_0*t_
    dX_dDZ = c1_0*t_
    dY_dDX = a2_0*t_
    dY_dDY = b2_0*t_
    dY_dDZ = c2_0*t_
    dZ_dDX = a3_0*t_
    dZ_dDY = -t_*t2
    dZ_dDZ = c3_0*t_
    T = np.empty((n,) + (3,), dtype)
    B = np.zeros((n,) + (3, 10), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XH
        DY = YG - YH
        DZ = ZG - ZH
        u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0
        u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0
        u3 = DX*a3_0 - DY*t2 + DZ*c3_0
        Xm = t_*u1
        Ym = t_*u2
        Zm = t_*u3
        dX_dalpha_0 = Ym*t2 + Zm*b2_0
        dX_domega_0 = Zm*t4
        dY_dalpha_0 = -Xm*t2 - Zm*b1_0
        dY_domega_0 = Zm*t1
        dZ_dalpha_0 = -Xm*b2_0 + Ym*b1_0
        dZ_domega_0 = -Xm*t4 - Ym*t1
        T[s, 0] = Xm
        T[s, 1] = Ym
        T[s, 2] = Zm
        B[s, 0, 0] = -dX_dDX
        B[s, 0, 1] = -dX_dDY
        B[s, 0, 2] = -dX_dDZ
        B[s, 0, 3] = dX_dalpha_0
        B[s, 0, 4] = dX_domega_0
        B[s, 0, 5] = Ym
        B[s, 0, 6] = u1
        B[s, 0, 7] = dX_dDX
        B[s, 0, 8] = dX_dDY
        B[s, 0, 9] = dX_dDZ
        B[s, 1, 0] = -dY_dDX
        B[s, 1, 1] = -dY_dDY
        B[s, 1, 2] = -dY_dDZ
        B[s, 1, 3] = dY_dalpha_0
        B[s, 1, 4] = dY_domega_0
        B[s, 1, 5] = -Xm
        B[s, 1, 6] = u2
        B[s, 1, 7] = dY_dDX
        B[s, 1, 8] = dY_dDY
        B[s, 1, 9] = dY_dDZ
        B[s, 2, 0] = -dZ_dDX
        B[s, 2, 1] = -dZ_dDY
        B[s, 2, 2] = -dZ_dDZ
        B[s, 2, 3] = dZ_dalpha_0
        B[s, 2, 4] = dZ_domega_0
        B[s, 2, 6] = u3
        B[s, 2, 7] = dZ_dDX
        B[s, 2, 8] = dZ_dDY
        B[s, 2, 9] = dZ_dDZ
    return T.reshape(shape + (3,)), B.reshape(shape + (3, 10))


def absolute_orientation_aok_jacobians(P_H, angles, t, P_G):
    """Every output of absolute_orientation_aok w.r.t. every argument (the blocks of jac_phototri_absolute_orientation_aok_casadi).

    Returns jac_T_P_H, jac_T_angles, jac_T_t, jac_T_P_G, each (..., rows, cols).
    """
    (P_H, angles, t, P_G,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, P_G,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'P_G'],
        [False, False, False, True])
    XH = P_H[..., 0]
    YH = P_H[..., 1]
    ZH = P_H[..., 2]
    alpha_0 = angles[..., 0]
    omega_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t0 = cos(alpha_0)
    t1 = cos(kappa_0)
    t2 = sin(omega_0)
    t3 = sin(alpha_0)
    t4 = sin(kappa_0)
    t5 = t3*t4
    a1_0 = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_0 = -t2*t7 - t6
    t8 = cos(omega_0)
    a3_0 = -t3*t8
    b1_0 = t4*t8
    b2_0 = t1*t8
    c1_0 = t2*t6 + t7
    c2_0 = t0*t1*t2 - t5
    c3_0 = t0*t8
    dX_dDX = a1_0*t_
    dX_dDY = b1_0*t_
    dX_dDZ = c1_0*t_
    dY_dDX = a2_0*t_
    dY_dDY = b2_0*t_
    dY_dDZ = c2_0*t_
    dZ_dDX = a3_0*t_
    dZ_dDY = -t_*t2
    dZ_dDZ = c3_0*t_
    jac_T_P_H = np.empty((n,) + (3, 3), dtype)
    jac_T_angles = np.zeros((n,) + (3, 3), dtype)
    jac_T_t = np.empty((n,) + (3, 1), dtype)
    jac_T_P_G = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XH
        DY = YG - YH
        DZ = ZG - ZH
        u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0
        u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0
        u3 = DX*a3_0 - DY*t2 + DZ*c3_0
        Xm = t_*u1
        Ym = t_*u2
        Zm = t_*u3
        dX_dalpha_0 = Ym*t2 + Zm*b2_0
        dX_domega_0 = Zm*t4
        dY_dalpha_0 = -Xm*t2 - Zm*b1_0
        dY_domega_0 = Zm*t1
        dZ_dalpha_0 = -Xm*b2_0 + Ym*b1_0
        dZ_domega_0 = -Xm*t4 - Ym*t1
        jac_T_P_H[s, 0, 0] = -dX_dDX
        jac_T_P_H[s, 0, 1] = -dX_dDY
        jac_T_P_H[s, 0, 2] = -dX_dDZ
        jac_T_P_H[s, 1, 0] = -dY_dDX
        jac_T_P_H[s, 1, 1] = -dY_dDY
        jac_T_P_H[s, 1, 2] = -dY_dDZ
        jac_T_P_H[s, 2, 0] = -dZ_dDX
        jac_T_P_H[s, 2, 1] = -dZ_dDY
        jac_T_P_H[s, 2, 2] = -dZ_dDZ
        jac_T_angles[s, 0, 0] = dX_dalpha_0
        jac_T_angles[s, 0, 1] = dX_domega_0
        jac_T_angles[s, 0, 2] = Ym
        jac_T_angles[s, 1, 0] = dY_dalpha_0
        jac_T_angles[s, 1, 1] = dY_domega_0
        jac_T_angles[s, 1, 2] = -Xm
        jac_T_angles[s, 2, 0] = dZ_dalpha_0
        jac_T_angles[s, 2, 1] = dZ_domega_0
        jac_T_t[s, 0, 0] = u1
        jac_T_t[s, 1, 0] = u2
        jac_T_t[s, 2, 0] = u3
        jac_T_P_G[s, 0, 0] = dX_dDX
        jac_T_P_G[s, 0, 1] = dX_dDY
        jac_T_P_G[s, 0, 2] = dX_dDZ
        jac_T_P_G[s, 1, 0] = dY_dDX
        jac_T_P_G[s, 1, 1] = dY_dDY
        jac_T_P_G[s, 1, 2] = dY_dDZ
        jac_T_P_G[s, 2, 0] = dZ_dDX
        jac_T_P_G[s, 2, 1] = dZ_dDY
        jac_T_P_G[s, 2, 2] = dZ_dDZ
    return jac_T_P_H.reshape(shape + (3, 3)), jac_T_angles.reshape(shape + (3, 3)), jac_T_t.reshape(shape + (3, 1)), jac_T_P_G.reshape(shape + (3, 3))


def ground_from_model_aok(P_H, angles, t, T):
    """Ground coordinates of a model point (eq 19 solved for P_G), alpha-omega-kappa angles.

    P_G = P_H + M0 T / t, the inverse of absolute_orientation_aok. Angles: alpha-omega-kappa
    (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
    -sin], [0, 1, 0], [sin, 0, cos]].

    Args:
        P_H: (..., 3) [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
        angles: (..., 3) [rad] model rotation (alpha, omega, kappa): ground = M0 @ model
        t: (...) [model units per m] scale of the model
        T: (..., 3) [model units] model coordinates (X, Y, Z) of the point

    Returns:
        P_G: (..., 3) 3 values [m]: ground coordinates (X_G, Y_G, Z_G)
        P_G_D_T: (..., 3, 3) 3x3 Jacobian, row-major: [3*i + j] = d P_G[i] / d col j; 3x3: dP_G/d(X, Y, Z)
    """
    (P_H, angles, t, T,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, T,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'T'],
        [False, False, False, True])
    XH = P_H[..., 0]
    YH = P_H[..., 1]
    ZH = P_H[..., 2]
    alpha_0 = angles[..., 0]
    omega_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t0 = cos(alpha_0)
    t1 = cos(kappa_0)
    t2 = sin(omega_0)
    t3 = sin(alpha_0)
    t4 = sin(kappa_0)
    t5 = t3*t4
    a1_0 = t0*t1 - t2*t5
    t6 = t0*t4
    t7 = t1*t3
    a2_0 = -t2*t7 - t6
    t8 = cos(omega_0)
    a3_0 = -t3*t8
    b1_0 = t4*t8
    b2_0 = t1*t8
    c1_0 = t2*t6 + t7
    c2_0 = t0*t1*t2 - t5
    c3_0 = t0*t8
    t9 = (1.0/t_)
    P_G = np.empty((n,) + (3,), dtype)
    P_G_D_T = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        Xm = T[s, 0]
        Ym = T[s, 1]
        Zm = T[s, 2]
        P_G[s, 0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*a3_0)
        P_G[s, 1] = YH + t9*(Xm*b1_0 + Ym*b2_0 - Zm*t2)
        P_G[s, 2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0)
        P_G_D_T[s, 0, 0] = a1_0*t9
        P_G_D_T[s, 0, 1] = a2_0*t9
        P_G_D_T[s, 0, 2] = a3_0*t9
        P_G_D_T[s, 1, 0] = b1_0*t9
        P_G_D_T[s, 1, 1] = b2_0*t9
        P_G_D_T[s, 1, 2] = -t2*t9
        P_G_D_T[s, 2, 0] = c1_0*t9
        P_G_D_T[s, 2, 1] = c2_0*t9
        P_G_D_T[s, 2, 2] = c3_0*t9
    return P_G.reshape(shape + (3,)), P_G_D_T.reshape(shape + (3, 3))


def ground_from_model_aok_jacobians(P_H, angles, t, T):
    """Every output of ground_from_model_aok w.r.t. every argument (the blocks of jac_phototri_ground_from_model_aok_casadi).

    Returns jac_P_G_P_H, jac_P_G_angles, jac_P_G_t, jac_P_G_T, each (..., rows, cols).
    """
    (P_H, angles, t, T,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, T,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'T'],
        [False, False, False, True])
    alpha_0 = angles[..., 0]
    omega_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t12 = cos(omega_0)
    t3 = sin(alpha_0)
    t4 = sin(kappa_0)
    t5 = t3*t4
    da1_0_domega_0 = -t12*t5
    t1 = cos(kappa_0)
    t8 = t1*t3
    da2_0_domega_0 = -t12*t8
    t2 = sin(omega_0)
    da3_0_domega_0 = t2*t3
    db1_0_domega_0 = -t2*t4
    db2_0_domega_0 = -t1*t2
    t0 = cos(alpha_0)
    t9 = t0*t4
    dc1_0_domega_0 = t12*t9
    t14 = t0*t1
    dc2_0_domega_0 = t12*t14
    dc3_0_domega_0 = -t0*t2
    t6 = -t0*t1 + t2*t5
    t10 = t2*t9 + t8
    t13 = -t2*t8 - t9
    t15 = -t14*t2 + t5
    t16 = -t12*t3
    t17 = t0*t12
    t18 = t12*t4
    t19 = t1*t12
    t21 = (1.0/t_)
    t25 = (1.0/(t_*t_))
    jac_P_G_P_H = np.zeros((n,) + (3, 3), dtype)
    jac_P_G_angles = np.zeros((n,) + (3, 3), dtype)
    jac_P_G_t = np.empty((n,) + (3, 1), dtype)
    jac_P_G_T = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        Xm = T[s, 0]
        Ym = T[s, 1]
        Zm = T[s, 2]
        t22 = Xm*t21
        t23 = Ym*t21
        t24 = Zm*t21
        jac_P_G_P_H[s, 0, 0] = 1
        jac_P_G_P_H[s, 1, 1] = 1
        jac_P_G_P_H[s, 2, 2] = 1
        jac_P_G_angles[s, 0, 0] = -t10*t22 + t15*t23 - t17*t24
        jac_P_G_angles[s, 0, 1] = da1_0_domega_0*t22 + da2_0_domega_0*t23 + da3_0_domega_0*t24
        jac_P_G_angles[s, 0, 2] = t13*t22 + t23*t6
        jac_P_G_angles[s, 1, 1] = db1_0_domega_0*t22 + db2_0_domega_0*t23 - t12*t24
        jac_P_G_angles[s, 1, 2] = -t18*t23 + t19*t22
        jac_P_G_angles[s, 2, 0] = t13*t23 + t16*t24 - t22*t6
        jac_P_G_angles[s, 2, 1] = dc1_0_domega_0*t22 + dc2_0_domega_0*t23 + dc3_0_domega_0*t24
        jac_P_G_angles[s, 2, 2] = -t10*t23 - t15*t22
        jac_P_G_t[s, 0, 0] = -t25*(-Xm*t6 + Ym*t13 + Zm*t16)
        jac_P_G_t[s, 1, 0] = -t25*(Xm*t18 + Ym*t19 - Zm*t2)
        jac_P_G_t[s, 2, 0] = -t25*(Xm*t10 - Ym*t15 + Zm*t17)
        jac_P_G_T[s, 0, 0] = -t21*t6
        jac_P_G_T[s, 0, 1] = t13*t21
        jac_P_G_T[s, 0, 2] = t16*t21
        jac_P_G_T[s, 1, 0] = t18*t21
        jac_P_G_T[s, 1, 1] = t19*t21
        jac_P_G_T[s, 1, 2] = -t2*t21
        jac_P_G_T[s, 2, 0] = t10*t21
        jac_P_G_T[s, 2, 1] = -t15*t21
        jac_P_G_T[s, 2, 2] = t17*t21
    return jac_P_G_P_H.reshape(shape + (3, 3)), jac_P_G_angles.reshape(shape + (3, 3)), jac_P_G_t.reshape(shape + (3, 1)), jac_P_G_T.reshape(shape + (3, 3))


def absolute_orientation_opk(P_H, angles, t, P_G):
    """Model coordinates of a ground point and B_i (eqs 19-20), omega-phi-kappa angles.

    T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
    20, with dT/d(angle_k) = T x (M0^T e_k), e_k the angle's axis. Angles: omega-phi-kappa
    (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed. Ground frame
    right-handed, metres.

    Args:
        P_H: (..., 3) [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
        angles: (..., 3) [rad] model rotation (omega, phi, kappa): ground = M0 @ model
        t: (...) [model units per m] scale of the model
        P_G: (..., 3) [m] ground coordinates (X_G, Y_G, Z_G) of the point

    Returns:
        T: (..., 3) 3 values [model units]: model coordinates (X, Y, Z)
        B: (..., 3, 10) 3x10 Jacobian, row-major: [10*i + j] = d T[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
    """
    (P_H, angles, t, P_G,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, P_G,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'P_G'],
        [False, False, False, True])
    XH = P_H[..., 0]
    YH = P_H[..., 1]
    ZH = P_H[..., 2]
    omega_0 = angles[..., 0]
    phi_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t0 = cos(kappa_0)
    t1 = cos(phi_0)
    a1_0 = t0*t1
    t2 = sin(kappa_0)
    a2_0 = -t1*t2
    t3 = sin(phi_0)
    t4 = cos(omega_0)
    t5 = t2*t4
    t6 = sin(omega_0)
    t7 = t0*t6
    b1_0 = t3*t7 + t5
    t8 = t2*t6
    b2_0 = t0*t4 - t3*t8
    b3_0 = -t1*t6
    c1_0 = -t0*t3*t4 + t8
    c2_0 = t3*t5 + t7
    c3_0 = t1*t4
    dX_dDX = a1_0*t_
    dX_dDY = b1_0*t_
    dX_dDZ = c1_0*t_
    dY_dDX = a2_0*t_
    dY_dDY = b2_0*t_
    dY_dDZ = c2_0*t_
    dZ_dDX = t_*t3
    dZ_dDY = b3_0*t_
    dZ_dDZ = c3_0*t_
    T = np.empty((n,) + (3,), dtype)
    B = np.zeros((n,) + (3, 10), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XH
        DY = YG - YH
        DZ = ZG - ZH
        u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0
        u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0
        u3 = DX*t3 + DY*b3_0 + DZ*c3_0
        Xm = t_*u1
        Ym = t_*u2
        Zm = t_*u3
        dX_domega_0 = Ym*t3 - Zm*a2_0
        dX_dphi_0 = -Zm*t0
        dY_domega_0 = -Xm*t3 + Zm*a1_0
        dY_dphi_0 = Zm*t2
        dZ_domega_0 = Xm*a2_0 - Ym*a1_0
        dZ_dphi_0 = Xm*t0 - Ym*t2
        T[s, 0] = Xm
        T[s, 1] = Ym
        T[s, 2] = Zm
        B[s, 0, 0] = -dX_dDX
        B[s, 0, 1] = -dX_dDY
        B[s, 0, 2] = -dX_dDZ
        B[s, 0, 3] = dX_domega_0
        B[s, 0, 4] = dX_dphi_0
        B[s, 0, 5] = Ym
        B[s, 0, 6] = u1
        B[s, 0, 7] = dX_dDX
        B[s, 0, 8] = dX_dDY
        B[s, 0, 9] = dX_dDZ
        B[s, 1, 0] = -dY_dDX
        B[s, 1, 1] = -dY_dDY
        B[s, 1, 2] = -dY_dDZ
        B[s, 1, 3] = dY_domega_0
        B[s, 1, 4] = dY_dphi_0
        B[s, 1, 5] = -Xm
        B[s, 1, 6] = u2
        B[s, 1, 7] = dY_dDX
        B[s, 1, 8] = dY_dDY
        B[s, 1, 9] = dY_dDZ
        B[s, 2, 0] = -dZ_dDX
        B[s, 2, 1] = -dZ_dDY
        B[s, 2, 2] = -dZ_dDZ
        B[s, 2, 3] = dZ_domega_0
        B[s, 2, 4] = dZ_dphi_0
        B[s, 2, 6] = u3
        B[s, 2, 7] = dZ_dDX
        B[s, 2, 8] = dZ_dDY
        B[s, 2, 9] = dZ_dDZ
    return T.reshape(shape + (3,)), B.reshape(shape + (3, 10))


def absolute_orientation_opk_jacobians(P_H, angles, t, P_G):
    """Every output of absolute_orientation_opk w.r.t. every argument (the blocks of jac_phototri_absolute_orientation_opk_casadi).

    Returns jac_T_P_H, jac_T_angles, jac_T_t, jac_T_P_G, each (..., rows, cols).
    """
    (P_H, angles, t, P_G,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, P_G,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'P_G'],
        [False, False, False, True])
    XH = P_H[..., 0]
    YH = P_H[..., 1]
    ZH = P_H[..., 2]
    omega_0 = angles[..., 0]
    phi_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t0 = cos(kappa_0)
    t1 = cos(phi_0)
    a1_0 = t0*t1
    t2 = sin(kappa_0)
    a2_0 = -t1*t2
    t3 = sin(phi_0)
    t4 = cos(omega_0)
    t5 = t2*t4
    t6 = sin(omega_0)
    t7 = t0*t6
    b1_0 = t3*t7 + t5
    t8 = t2*t6
    b2_0 = t0*t4 - t3*t8
    b3_0 = -t1*t6
    c1_0 = -t0*t3*t4 + t8
    c2_0 = t3*t5 + t7
    c3_0 = t1*t4
    dX_dDX = a1_0*t_
    dX_dDY = b1_0*t_
    dX_dDZ = c1_0*t_
    dY_dDX = a2_0*t_
    dY_dDY = b2_0*t_
    dY_dDZ = c2_0*t_
    dZ_dDX = t_*t3
    dZ_dDY = b3_0*t_
    dZ_dDZ = c3_0*t_
    jac_T_P_H = np.empty((n,) + (3, 3), dtype)
    jac_T_angles = np.zeros((n,) + (3, 3), dtype)
    jac_T_t = np.empty((n,) + (3, 1), dtype)
    jac_T_P_G = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        XG = P_G[s, 0]
        YG = P_G[s, 1]
        ZG = P_G[s, 2]
        DX = XG - XH
        DY = YG - YH
        DZ = ZG - ZH
        u1 = DX*a1_0 + DY*b1_0 + DZ*c1_0
        u2 = DX*a2_0 + DY*b2_0 + DZ*c2_0
        u3 = DX*t3 + DY*b3_0 + DZ*c3_0
        Xm = t_*u1
        Ym = t_*u2
        Zm = t_*u3
        dX_domega_0 = Ym*t3 - Zm*a2_0
        dX_dphi_0 = -Zm*t0
        dY_domega_0 = -Xm*t3 + Zm*a1_0
        dY_dphi_0 = Zm*t2
        dZ_domega_0 = Xm*a2_0 - Ym*a1_0
        dZ_dphi_0 = Xm*t0 - Ym*t2
        jac_T_P_H[s, 0, 0] = -dX_dDX
        jac_T_P_H[s, 0, 1] = -dX_dDY
        jac_T_P_H[s, 0, 2] = -dX_dDZ
        jac_T_P_H[s, 1, 0] = -dY_dDX
        jac_T_P_H[s, 1, 1] = -dY_dDY
        jac_T_P_H[s, 1, 2] = -dY_dDZ
        jac_T_P_H[s, 2, 0] = -dZ_dDX
        jac_T_P_H[s, 2, 1] = -dZ_dDY
        jac_T_P_H[s, 2, 2] = -dZ_dDZ
        jac_T_angles[s, 0, 0] = dX_domega_0
        jac_T_angles[s, 0, 1] = dX_dphi_0
        jac_T_angles[s, 0, 2] = Ym
        jac_T_angles[s, 1, 0] = dY_domega_0
        jac_T_angles[s, 1, 1] = dY_dphi_0
        jac_T_angles[s, 1, 2] = -Xm
        jac_T_angles[s, 2, 0] = dZ_domega_0
        jac_T_angles[s, 2, 1] = dZ_dphi_0
        jac_T_t[s, 0, 0] = u1
        jac_T_t[s, 1, 0] = u2
        jac_T_t[s, 2, 0] = u3
        jac_T_P_G[s, 0, 0] = dX_dDX
        jac_T_P_G[s, 0, 1] = dX_dDY
        jac_T_P_G[s, 0, 2] = dX_dDZ
        jac_T_P_G[s, 1, 0] = dY_dDX
        jac_T_P_G[s, 1, 1] = dY_dDY
        jac_T_P_G[s, 1, 2] = dY_dDZ
        jac_T_P_G[s, 2, 0] = dZ_dDX
        jac_T_P_G[s, 2, 1] = dZ_dDY
        jac_T_P_G[s, 2, 2] = dZ_dDZ
    return jac_T_P_H.reshape(shape + (3, 3)), jac_T_angles.reshape(shape + (3, 3)), jac_T_t.reshape(shape + (3, 1)), jac_T_P_G.reshape(shape + (3, 3))


def ground_from_model_opk(P_H, angles, t, T):
    """Ground coordinates of a model point (eq 19 solved for P_G), omega-phi-kappa angles.

    P_G = P_H + M0 T / t, the inverse of absolute_orientation_opk. Angles: omega-phi-kappa
    (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.

    Args:
        P_H: (..., 3) [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
        angles: (..., 3) [rad] model rotation (omega, phi, kappa): ground = M0 @ model
        t: (...) [model units per m] scale of the model
        T: (..., 3) [model units] model coordinates (X, Y, Z) of the point

    Returns:
        P_G: (..., 3) 3 values [m]: ground coordinates (X_G, Y_G, Z_G)
        P_G_D_T: (..., 3, 3) 3x3 Jacobian, row-major: [3*i + j] = d P_G[i] / d col j; 3x3: dP_G/d(X, Y, Z)
    """
    (P_H, angles, t, T,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, T,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'T'],
        [False, False, False, True])
    XH = P_H[..., 0]
    YH = P_H[..., 1]
    ZH = P_H[..., 2]
    omega_0 = angles[..., 0]
    phi_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t0 = cos(kappa_0)
    t1 = cos(phi_0)
    a1_0 = t0*t1
    t2 = sin(kappa_0)
    a2_0 = -t1*t2
    t3 = sin(phi_0)
    t4 = cos(omega_0)
    t5 = t2*t4
    t6 = sin(omega_0)
    t7 = t0*t6
    b1_0 = t3*t7 + t5
    t8 = t2*t6
    b2_0 = t0*t4 - t3*t8
    b3_0 = -t1*t6
    c1_0 = -t0*t3*t4 + t8
    c2_0 = t3*t5 + t7
    c3_0 = t1*t4
    t9 = (1.0/t_)
    P_G = np.empty((n,) + (3,), dtype)
    P_G_D_T = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        Xm = T[s, 0]
        Ym = T[s, 1]
        Zm = T[s, 2]
        P_G[s, 0] = XH + t9*(Xm*a1_0 + Ym*a2_0 + Zm*t3)
        P_G[s, 1] = YH + t9*(Xm*b1_0 + Ym*b2_0 + Zm*b3_0)
        P_G[s, 2] = ZH + t9*(Xm*c1_0 + Ym*c2_0 + Zm*c3_0)
        P_G_D_T[s, 0, 0] = a1_0*t9
        P_G_D_T[s, 0, 1] = a2_0*t9
        P_G_D_T[s, 0, 2] = t3*t9
        P_G_D_T[s, 1, 0] = b1_0*t9
        P_G_D_T[s, 1, 1] = b2_0*t9
        P_G_D_T[s, 1, 2] = b3_0*t9
        P_G_D_T[s, 2, 0] = c1_0*t9
        P_G_D_T[s, 2, 1] = c2_0*t9
        P_G_D_T[s, 2, 2] = c3_0*t9
    return P_G.reshape(shape + (3,)), P_G_D_T.reshape(shape + (3, 3))


def ground_from_model_opk_jacobians(P_H, angles, t, T):
    """Every output of ground_from_model_opk w.r.t. every argument (the blocks of jac_phototri_ground_from_model_opk_casadi).

    Returns jac_P_G_P_H, jac_P_G_angles, jac_P_G_t, jac_P_G_T, each (..., rows, cols).
    """
    (P_H, angles, t, T,), shape, dtype, n, chunks = prepare_batch(
        (P_H, angles, t, T,), ((3,), (3,), (), (3,)), ['P_H', 'angles', 't', 'T'],
        [False, False, False, True])
    omega_0 = angles[..., 0]
    phi_0 = angles[..., 1]
    kappa_0 = angles[..., 2]
    t_ = t
    t10 = sin(omega_0)
    t0 = cos(kappa_0)
    t1 = cos(phi_0)
    t2 = t0*t1
    db1_0_dphi_0 = t10*t2
    t5 = sin(kappa_0)
    t6 = t1*t5
    db2_0_dphi_0 = -t10*t6
    t3 = sin(phi_0)
    db3_0_dphi_0 = t10*t3
    t9 = cos(omega_0)
    dc1_0_dphi_0 = -t2*t9
    dc2_0_dphi_0 = t6*t9
    dc3_0_dphi_0 = -t3*t9
    t4 = t0*t3
    t8 = t3*t5
    t11 = t10*t4 + t5*t9
    t12 = -t0*t3*t9 + t10*t5
    t14 = t0*t9 - t10*t8
    t15 = t0*t10 + t8*t9
    t16 = -t1*t10
    t17 = t1*t9
    t18 = (1.0/t_)
    t22 = (1.0/(t_*t_))
    jac_P_G_P_H = np.zeros((n,) + (3, 3), dtype)
    jac_P_G_angles = np.zeros((n,) + (3, 3), dtype)
    jac_P_G_t = np.empty((n,) + (3, 1), dtype)
    jac_P_G_T = np.empty((n,) + (3, 3), dtype)
    for s in chunks:
        Xm = T[s, 0]
        Ym = T[s, 1]
        Zm = T[s, 2]
        t19 = Xm*t18
        t20 = Ym*t18
        t21 = Zm*t18
        jac_P_G_P_H[s, 0, 0] = 1
        jac_P_G_P_H[s, 1, 1] = 1
        jac_P_G_P_H[s, 2, 2] = 1
        jac_P_G_angles[s, 0, 1] = t1*t21 - t19*t4 + t20*t8
        jac_P_G_angles[s, 0, 2] = -t19*t6 - t2*t20
        jac_P_G_angles[s, 1, 0] = -t12*t19 - t15*t20 - t17*t21
        jac_P_G_angles[s, 1, 1] = db1_0_dphi_0*t19 + db2_0_dphi_0*t20 + db3_0_dphi_0*t21
        jac_P_G_angles[s, 1, 2] = -t11*t20 + t14*t19
        jac_P_G_angles[s, 2, 0] = t11*t19 + t14*t20 + t16*t21
        jac_P_G_angles[s, 2, 1] = dc1_0_dphi_0*t19 + dc2_0_dphi_0*t20 + dc3_0_dphi_0*t21
        jac_P_G_angles[s, 2, 2] = -t12*t20 + t15*t19
        jac_P_G_t[s, 0, 0] = -t22*(Xm*t2 - Ym*t6 + Zm*t3)
        jac_P_G_t[s, 1, 0] = -t22*(Xm*t11 + Ym*t14 + Zm*t16)
        jac_P_G_t[s, 2, 0] = -t22*(Xm*t12 + Ym*t15 + Zm*t17)
        jac_P_G_T[s, 0, 0] = t18*t2
        jac_P_G_T[s, 0, 1] = -t18*t6
        jac_P_G_T[s, 0, 2] = t18*t3
        jac_P_G_T[s, 1, 0] = t11*t18
        jac_P_G_T[s, 1, 1] = t14*t18
        jac_P_G_T[s, 1, 2] = t16*t18
        jac_P_G_T[s, 2, 0] = t12*t18
        jac_P_G_T[s, 2, 1] = t15*t18
        jac_P_G_T[s, 2, 2] = t17*t18
    return jac_P_G_P_H.reshape(shape + (3, 3)), jac_P_G_angles.reshape(shape + (3, 3)), jac_P_G_t.reshape(shape + (3, 1)), jac_P_G_T.reshape(shape + (3, 3))
