"""generated from derive/strip_polynomial.py by templates/python/family.py.jinja; do not edit; run `make generate`.

numpy kernels of the strip_polynomial family: Second-degree polynomial correction of strip coordinates (partially dependent models).

Every function broadcasts over leading axes: an argument of size n has shape (..., n), a
3x3 matrix (..., 3, 3), a scalar (...); outputs likewise, a Jacobian block of an output of
size r w.r.t. c columns has shape (..., r, c). The dtype follows the inputs, so complex
inputs give complex-step derivatives. A kernel with per-point arguments evaluates the
points in chunks (see _support.prepare_batch), after the work on the shared arguments.
"""

import numpy as np
from numpy import arcsin, arctan2, cos, sin, sqrt  # noqa: F401

from ._support import prepare_batch


def strip_polynomial(p, coef):
    """Second-degree (conformal planimetric, quadratic height) correction of strip coordinates.

    X + iY = x + iy + (a0 + i b0) + (a1 + i a2)(x + iy) + (a3 + i a4)(x + iy)^2; Z = z + c0
    + c1 x + c2 y + c3 x^2 + c4 x y. Coefficients (a0, b0, a1, a2, a3, a4, c0, c1, c2, c3,
    c4); x, y, z reduced strip coordinates.

    Args:
        p: (..., 3) [reduced strip units] strip coordinates (x, y, z)
        coef: (..., 11) [1] polynomial coefficients (a0, b0, a1, a2, a3, a4, c0, c1, c2, c3, c4)

    Returns:
        P: (..., 3) 3 values [reduced strip units]: corrected coordinates (X, Y, Z)
        P_D_coef: (..., 3, 11) 3x11 Jacobian, row-major: [11*i + j] = d P[i] / d col j; 3x11: columns in coefficient order
        P_D_p: (..., 3, 3) 3x3 Jacobian, row-major: [3*i + j] = d P[i] / d col j; 3x3: columns x, y, z
    """
    (p, coef,), shape, dtype, n, chunks = prepare_batch(
        (p, coef,), ((3,), (11,)), ['p', 'coef'],
        [True, False])
    a0 = coef[..., 0]
    b0 = coef[..., 1]
    a1 = coef[..., 2]
    a2 = coef[..., 3]
    a3 = coef[..., 4]
    a4 = coef[..., 5]
    c0 = coef[..., 6]
    c1 = coef[..., 7]
    c2 = coef[..., 8]
    c3 = coef[..., 9]
    c4 = coef[..., 10]
    P = np.empty((n,) + (3,), dtype)
    P_D_coef = np.zeros((n,) + (3, 11), dtype)
    P_D_p = np.zeros((n,) + (3, 3), dtype)
    for s in chunks:
        xs = p[s, 0]
        ys = p[s, 1]
        zs = p[s, 2]
        t0 = (xs*xs)
        t1 = (ys*ys)
        t2 = xs*ys
        t3 = 2*t2
        t4 = t0 - t1
        t5 = 2*ys
        t6 = 2*xs
        t7 = a1 + a3*t6 - a4*t5 + 1
        t8 = a2 + a3*t5 + a4*t6
        P[s, 0] = a0 + a1*xs - a2*ys + a3*t0 - a3*t1 - a4*t3 + xs
        P[s, 1] = a1*ys + a2*xs + a3*t3 + a4*t0 - a4*t1 + b0 + ys
        P[s, 2] = c0 + c1*xs + c2*ys + c3*t0 + c4*t2 + zs
        P_D_coef[s, 0, 0] = 1
        P_D_coef[s, 0, 2] = xs
        P_D_coef[s, 0, 3] = -ys
        P_D_coef[s, 0, 4] = t4
        P_D_coef[s, 0, 5] = -t3
        P_D_coef[s, 1, 1] = 1
        P_D_coef[s, 1, 2] = ys
        P_D_coef[s, 1, 3] = xs
        P_D_coef[s, 1, 4] = t3
        P_D_coef[s, 1, 5] = t4
        P_D_coef[s, 2, 6] = 1
        P_D_coef[s, 2, 7] = xs
        P_D_coef[s, 2, 8] = ys
        P_D_coef[s, 2, 9] = t0
        P_D_coef[s, 2, 10] = t2
        P_D_p[s, 0, 0] = t7
        P_D_p[s, 0, 1] = -t8
        P_D_p[s, 1, 0] = t8
        P_D_p[s, 1, 1] = t7
        P_D_p[s, 2, 0] = c1 + c3*t6 + c4*ys
        P_D_p[s, 2, 1] = c2 + c4*xs
        P_D_p[s, 2, 2] = 1
    return P.reshape(shape + (3,)), P_D_coef.reshape(shape + (3, 11)), P_D_p.reshape(shape + (3, 3))


def strip_polynomial_jacobians(p, coef):
    """Every output of strip_polynomial w.r.t. every argument (the blocks of jac_phototri_strip_polynomial_casadi).

    Returns jac_P_p, jac_P_coef, each (..., rows, cols).
    """
    (p, coef,), shape, dtype, n, chunks = prepare_batch(
        (p, coef,), ((3,), (11,)), ['p', 'coef'],
        [True, False])
    a1 = coef[..., 2]
    a2 = coef[..., 3]
    a3 = coef[..., 4]
    a4 = coef[..., 5]
    c1 = coef[..., 7]
    c2 = coef[..., 8]
    c3 = coef[..., 9]
    c4 = coef[..., 10]
    jac_P_p = np.zeros((n,) + (3, 3), dtype)
    jac_P_coef = np.zeros((n,) + (3, 11), dtype)
    for s in chunks:
        xs = p[s, 0]
        ys = p[s, 1]
        t0 = 2*ys
        t1 = 2*xs
        t2 = a1 + a3*t1 - a4*t0 + 1
        t3 = a2 + a3*t0 + a4*t1
        t4 = (xs*xs)
        t5 = t4 - (ys*ys)
        t6 = xs*ys
        t7 = 2*t6
        jac_P_p[s, 0, 0] = t2
        jac_P_p[s, 0, 1] = -t3
        jac_P_p[s, 1, 0] = t3
        jac_P_p[s, 1, 1] = t2
        jac_P_p[s, 2, 0] = c1 + c3*t1 + c4*ys
        jac_P_p[s, 2, 1] = c2 + c4*xs
        jac_P_p[s, 2, 2] = 1
        jac_P_coef[s, 0, 0] = 1
        jac_P_coef[s, 0, 2] = xs
        jac_P_coef[s, 0, 3] = -ys
        jac_P_coef[s, 0, 4] = t5
        jac_P_coef[s, 0, 5] = -t7
        jac_P_coef[s, 1, 1] = 1
        jac_P_coef[s, 1, 2] = ys
        jac_P_coef[s, 1, 3] = xs
        jac_P_coef[s, 1, 4] = t7
        jac_P_coef[s, 1, 5] = t5
        jac_P_coef[s, 2, 6] = 1
        jac_P_coef[s, 2, 7] = xs
        jac_P_coef[s, 2, 8] = ys
        jac_P_coef[s, 2, 9] = t4
        jac_P_coef[s, 2, 10] = t6
    return jac_P_p.reshape(shape + (3, 3)), jac_P_coef.reshape(shape + (3, 11))
