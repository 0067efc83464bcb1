"""generated from derive/rotation.py by templates/python/family.py.jinja; do not edit; run `make generate`.

numpy kernels of the rotation family: Rotation matrices of a photo or a model: the two angle systems, and their partials.

Every function broadcasts over leading axes: an argument of size n has shape (..., n), a
3x3 matrix (..., 3, 3), a scalar (...); outputs likewise, a Jacobian block of an output of
size r w.r.t. c columns has shape (..., r, c). The dtype follows the inputs, so complex
inputs give complex-step derivatives. A kernel with per-point arguments evaluates the
points in chunks (see _support.prepare_batch), after the work on the shared arguments.
"""

import numpy as np
from numpy import arcsin, arctan2, cos, sin, sqrt  # noqa: F401

from ._support import prepare


def rotation_aok(angles):
    """Direction-cosine matrix M of a photo or model, alpha-omega-kappa angles.

    alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha)
    = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]]. M maps camera (or model) coordinates to
    object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is
    element (i, j). Eq 13 (M), docs/paper.md 'Angles'.

    Args:
        angles: (..., 3) [rad] (alpha, omega, kappa)

    Returns:
        M: (..., 3, 3) 9 values [1]: direction-cosine matrix, row-major
        M_D_angles: (..., 9, 3) 9x3 Jacobian, row-major: [3*i + j] = d M[i] / d col j; 9x3: row 3*i + j is d M(i, j) / d(angles)
    """
    (angles,), shape, dtype = prepare(
        (angles,), ((3,),), ['angles'])
    alpha = angles[..., 0]
    omega = angles[..., 1]
    kappa = angles[..., 2]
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
    t6 = -t0*t1 + t2*t5
    t10 = t2*t9 + t8
    t13 = -t2*t8 - t9
    t15 = -t14*t2 + t5
    t16 = -t12*t3
    t17 = t0*t12
    t18 = t12*t4
    t19 = t1*t12
    M = np.zeros(shape + (3, 3), dtype)
    M[..., 0, 0] = -t6
    M[..., 0, 1] = t13
    M[..., 0, 2] = t16
    M[..., 1, 0] = t18
    M[..., 1, 1] = t19
    M[..., 1, 2] = -t2
    M[..., 2, 0] = t10
    M[..., 2, 1] = -t15
    M[..., 2, 2] = t17
    M_D_angles = np.zeros(shape + (9, 3), dtype)
    M_D_angles[..., 0, 0] = -t10
    M_D_angles[..., 0, 1] = da1_domega
    M_D_angles[..., 0, 2] = t13
    M_D_angles[..., 1, 0] = t15
    M_D_angles[..., 1, 1] = da2_domega
    M_D_angles[..., 1, 2] = t6
    M_D_angles[..., 2, 0] = -t17
    M_D_angles[..., 2, 1] = da3_domega
    M_D_angles[..., 3, 1] = db1_domega
    M_D_angles[..., 3, 2] = t19
    M_D_angles[..., 4, 1] = db2_domega
    M_D_angles[..., 4, 2] = -t18
    M_D_angles[..., 5, 1] = -t12
    M_D_angles[..., 6, 0] = -t6
    M_D_angles[..., 6, 1] = dc1_domega
    M_D_angles[..., 6, 2] = -t15
    M_D_angles[..., 7, 0] = t13
    M_D_angles[..., 7, 1] = dc2_domega
    M_D_angles[..., 7, 2] = -t10
    M_D_angles[..., 8, 0] = t16
    M_D_angles[..., 8, 1] = dc3_domega
    return M, M_D_angles


def rotation_aok_jacobians(angles):
    """Every output of rotation_aok w.r.t. every argument (the blocks of jac_phototri_rotation_aok_casadi).

    Returns jac_M_angles, each (..., rows, cols).
    """
    (angles,), shape, dtype = prepare(
        (angles,), ((3,),), ['angles'])
    alpha = angles[..., 0]
    omega = angles[..., 1]
    kappa = angles[..., 2]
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
    t6 = -t0*t1 + t2*t5
    t10 = t2*t9 + t8
    t13 = -t2*t8 - t9
    t15 = -t14*t2 + t5
    t16 = -t12*t3
    t17 = t0*t12
    t18 = t12*t4
    t19 = t1*t12
    jac_M_angles = np.zeros(shape + (9, 3), dtype)
    jac_M_angles[..., 0, 0] = -t10
    jac_M_angles[..., 0, 1] = da1_domega
    jac_M_angles[..., 0, 2] = t13
    jac_M_angles[..., 1, 0] = t15
    jac_M_angles[..., 1, 1] = da2_domega
    jac_M_angles[..., 1, 2] = t6
    jac_M_angles[..., 2, 0] = -t17
    jac_M_angles[..., 2, 1] = da3_domega
    jac_M_angles[..., 3, 1] = db1_domega
    jac_M_angles[..., 3, 2] = t19
    jac_M_angles[..., 4, 1] = db2_domega
    jac_M_angles[..., 4, 2] = -t18
    jac_M_angles[..., 5, 1] = -t12
    jac_M_angles[..., 6, 0] = -t6
    jac_M_angles[..., 6, 1] = dc1_domega
    jac_M_angles[..., 6, 2] = -t15
    jac_M_angles[..., 7, 0] = t13
    jac_M_angles[..., 7, 1] = dc2_domega
    jac_M_angles[..., 7, 2] = -t10
    jac_M_angles[..., 8, 0] = t16
    jac_M_angles[..., 8, 1] = dc3_domega
    return jac_M_angles,


def angles_from_rotation_aok(M):
    """The alpha-omega-kappa angles of a rotation matrix (inverse of rotation_aok).

    alpha-omega-kappa (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha)
    = [[cos, 0, -sin], [0, 1, 0], [sin, 0, cos]]. M maps camera (or model) coordinates to
    object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is
    element (i, j). The middle angle is asin of one element, so it lies in [-pi/2, pi/2];
    the others come from atan2 and lie in (-pi, pi]. Undefined at gimbal lock (middle angle
    = +-pi/2).

    Args:
        M: (..., 3, 3) [1] rotation matrix, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).

    Returns:
        angles: (..., 3) 3 values [rad]: (alpha, omega, kappa)
    """
    (M,), shape, dtype = prepare(
        (M,), ((3, 3),), ['M'])
    a3 = M[..., 0, 2]
    b1 = M[..., 1, 0]
    b2 = M[..., 1, 1]
    b3 = M[..., 1, 2]
    c3 = M[..., 2, 2]
    angles = np.zeros(shape + (3,), dtype)
    angles[..., 0] = arctan2(-a3, c3)
    angles[..., 1] = -arcsin(b3)
    angles[..., 2] = arctan2(b1, b2)
    return angles,


def angles_from_rotation_aok_jacobians(M):
    """Every output of angles_from_rotation_aok w.r.t. every argument (the blocks of jac_phototri_angles_from_rotation_aok_casadi).

    Returns jac_angles_M, each (..., rows, cols).
    """
    (M,), shape, dtype = prepare(
        (M,), ((3, 3),), ['M'])
    a3 = M[..., 0, 2]
    b1 = M[..., 1, 0]
    b2 = M[..., 1, 1]
    b3 = M[..., 1, 2]
    c3 = M[..., 2, 2]
    t0 = (1.0/((a3*a3) + (c3*c3)))
    t1 = (1.0/((b1*b1) + (b2*b2)))
    jac_angles_M = np.zeros(shape + (3, 9), dtype)
    jac_angles_M[..., 0, 2] = -c3*t0
    jac_angles_M[..., 0, 8] = a3*t0
    jac_angles_M[..., 1, 5] = -1/sqrt((1 - (b3*b3)))
    jac_angles_M[..., 2, 3] = b2*t1
    jac_angles_M[..., 2, 4] = -b1*t1
    return jac_angles_M,


def rotation_opk(angles):
    """Direction-cosine matrix M of a photo or model, omega-phi-kappa angles.

    omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-
    handed. M maps camera (or model) coordinates to object coordinates: object = M @ camera.
    Angles in radians. Row-major: M[3*i + j] is element (i, j). Eq 13 (M), docs/paper.md
    'Angles'.

    Args:
        angles: (..., 3) [rad] (omega, phi, kappa)

    Returns:
        M: (..., 3, 3) 9 values [1]: direction-cosine matrix, row-major
        M_D_angles: (..., 9, 3) 9x3 Jacobian, row-major: [3*i + j] = d M[i] / d col j; 9x3: row 3*i + j is d M(i, j) / d(angles)
    """
    (angles,), shape, dtype = prepare(
        (angles,), ((3,),), ['angles'])
    omega = angles[..., 0]
    phi = angles[..., 1]
    kappa = angles[..., 2]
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
    t8 = t3*t5
    t11 = t10*t4 + t5*t9
    t12 = -t0*t3*t9 + t10*t5
    t14 = t0*t9 - t10*t8
    t15 = t0*t10 + t8*t9
    t16 = -t1*t10
    t17 = t1*t9
    M = np.zeros(shape + (3, 3), dtype)
    M[..., 0, 0] = t2
    M[..., 0, 1] = -t6
    M[..., 0, 2] = t3
    M[..., 1, 0] = t11
    M[..., 1, 1] = t14
    M[..., 1, 2] = t16
    M[..., 2, 0] = t12
    M[..., 2, 1] = t15
    M[..., 2, 2] = t17
    M_D_angles = np.zeros(shape + (9, 3), dtype)
    M_D_angles[..., 0, 1] = -t4
    M_D_angles[..., 0, 2] = -t6
    M_D_angles[..., 1, 1] = t8
    M_D_angles[..., 1, 2] = -t2
    M_D_angles[..., 2, 1] = t1
    M_D_angles[..., 3, 0] = -t12
    M_D_angles[..., 3, 1] = db1_dphi
    M_D_angles[..., 3, 2] = t14
    M_D_angles[..., 4, 0] = -t15
    M_D_angles[..., 4, 1] = db2_dphi
    M_D_angles[..., 4, 2] = -t11
    M_D_angles[..., 5, 0] = -t17
    M_D_angles[..., 5, 1] = db3_dphi
    M_D_angles[..., 6, 0] = t11
    M_D_angles[..., 6, 1] = dc1_dphi
    M_D_angles[..., 6, 2] = t15
    M_D_angles[..., 7, 0] = t14
    M_D_angles[..., 7, 1] = dc2_dphi
    M_D_angles[..., 7, 2] = -t12
    M_D_angles[..., 8, 0] = t16
    M_D_angles[..., 8, 1] = dc3_dphi
    return M, M_D_angles


def rotation_opk_jacobians(angles):
    """Every output of rotation_opk w.r.t. every argument (the blocks of jac_phototri_rotation_opk_casadi).

    Returns jac_M_angles, each (..., rows, cols).
    """
    (angles,), shape, dtype = prepare(
        (angles,), ((3,),), ['angles'])
    omega = angles[..., 0]
    phi = angles[..., 1]
    kappa = angles[..., 2]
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
    t8 = t3*t5
    t11 = t10*t4 + t5*t9
    t12 = -t0*t3*t9 + t10*t5
    t14 = t0*t9 - t10*t8
    t15 = t0*t10 + t8*t9
    t16 = -t1*t10
    t17 = t1*t9
    jac_M_angles = np.zeros(shape + (9, 3), dtype)
    jac_M_angles[..., 0, 1] = -t4
    jac_M_angles[..., 0, 2] = -t6
    jac_M_angles[..., 1, 1] = t8
    jac_M_angles[..., 1, 2] = -t2
    jac_M_angles[..., 2, 1] = t1
    jac_M_angles[..., 3, 0] = -t12
    jac_M_angles[..., 3, 1] = db1_dphi
    jac_M_angles[..., 3, 2] = t14
    jac_M_angles[..., 4, 0] = -t15
    jac_M_angles[..., 4, 1] = db2_dphi
    jac_M_angles[..., 4, 2] = -t11
    jac_M_angles[..., 5, 0] = -t17
    jac_M_angles[..., 5, 1] = db3_dphi
    jac_M_angles[..., 6, 0] = t11
    jac_M_angles[..., 6, 1] = dc1_dphi
    jac_M_angles[..., 6, 2] = t15
    jac_M_angles[..., 7, 0] = t14
    jac_M_angles[..., 7, 1] = dc2_dphi
    jac_M_angles[..., 7, 2] = -t12
    jac_M_angles[..., 8, 0] = t16
    jac_M_angles[..., 8, 1] = dc3_dphi
    return jac_M_angles,


def angles_from_rotation_opk(M):
    """The omega-phi-kappa angles of a rotation matrix (inverse of rotation_opk).

    omega-phi-kappa (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-
    handed. M maps camera (or model) coordinates to object coordinates: object = M @ camera.
    Angles in radians. Row-major: M[3*i + j] is element (i, j). The middle angle is asin of
    one element, so it lies in [-pi/2, pi/2]; the others come from atan2 and lie in (-pi,
    pi]. Undefined at gimbal lock (middle angle = +-pi/2).

    Args:
        M: (..., 3, 3) [1] rotation matrix, M maps camera (or model) coordinates to object coordinates: object = M @ camera. Angles in radians. Row-major: M[3*i + j] is element (i, j).

    Returns:
        angles: (..., 3) 3 values [rad]: (omega, phi, kappa)
    """
    (M,), shape, dtype = prepare(
        (M,), ((3, 3),), ['M'])
    a1 = M[..., 0, 0]
    a2 = M[..., 0, 1]
    a3 = M[..., 0, 2]
    b3 = M[..., 1, 2]
    c3 = M[..., 2, 2]
    angles = np.zeros(shape + (3,), dtype)
    angles[..., 0] = arctan2(-b3, c3)
    angles[..., 1] = arcsin(a3)
    angles[..., 2] = arctan2(-a2, a1)
    return angles,


def angles_from_rotation_opk_jacobians(M):
    """Every output of angles_from_rotation_opk w.r.t. every argument (the blocks of jac_phototri_angles_from_rotation_opk_casadi).

    Returns jac_angles_M, each (..., rows, cols).
    """
    (M,), shape, dtype = prepare(
        (M,), ((3, 3),), ['M'])
    a1 = M[..., 0, 0]
    a2 = M[..., 0, 1]
    a3 = M[..., 0, 2]
    b3 = M[..., 1, 2]
    c3 = M[..., 2, 2]
    t0 = (1.0/((b3*b3) + (c3*c3)))
    t1 = (1.0/((a1*a1) + (a2*a2)))
    jac_angles_M = np.zeros(shape + (3, 9), dtype)
    jac_angles_M[..., 0, 5] = -c3*t0
    jac_angles_M[..., 0, 8] = b3*t0
    jac_angles_M[..., 1, 2] = (1.0/sqrt((1 - (a3*a3))))
    jac_angles_M[..., 2, 0] = a2*t1
    jac_angles_M[..., 2, 1] = -a1*t1
    return jac_angles_M,
