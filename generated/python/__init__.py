"""generated from derive/__init__.py by templates/python/__init__.py.jinja; do not edit; run `make generate`.

The generated numpy kernels, one module per family, and the signature of every kernel.

KERNELS maps a kernel's name to (module, args, outputs): args are (name, numpy trailing
dimensions, per_point) in call order; outputs are (name, numpy trailing dimensions, of,
wrt) in return order of the native function, where a Jacobian block is d(of)/d(wrt
args, columns concatenated) and a value has of = wrt = None.
"""

from . import rotation
from . import model_point
from . import absolute_orientation
from . import coplanarity
from . import collinearity
from . import strip_polynomial

KERNELS = {
    "rotation_aok": (
        rotation,
        (('angles', (3,), False),),
        (('M', (3, 3), None, None), ('M_D_angles', (9, 3), 'M', ('angles',))),
    ),
    "angles_from_rotation_aok": (
        rotation,
        (('M', (3, 3), False),),
        (('angles', (3,), None, None),),
    ),
    "rotation_opk": (
        rotation,
        (('angles', (3,), False),),
        (('M', (3, 3), None, None), ('M_D_angles', (9, 3), 'M', ('angles',))),
    ),
    "angles_from_rotation_opk": (
        rotation,
        (('M', (3, 3), False),),
        (('angles', (3,), None, None),),
    ),
    "model_point_aok": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_obs', (3, 4), 'T', ('obs',))),
    ),
    "model_point_full_aok": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_all', (3, 13), 'T', ('obs', 'angles_left', 'angles_right', 'base'))),
    ),
    "model_point_opk": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_obs', (3, 4), 'T', ('obs',))),
    ),
    "model_point_full_opk": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_all', (3, 13), 'T', ('obs', 'angles_left', 'angles_right', 'base'))),
    ),
    "model_point_rot": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('M_left', (3, 3), False), ('M_right', (3, 3), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_obs', (3, 4), 'T', ('obs',))),
    ),
    "model_point_rot_full": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('M_left', (3, 3), False), ('M_right', (3, 3), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_all', (3, 25), 'T', ('obs', 'M_left', 'M_right', 'base'))),
    ),
    "model_point_aok_closest": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_obs', (3, 4), 'T', ('obs',))),
    ),
    "model_point_full_aok_closest": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_all', (3, 13), 'T', ('obs', 'angles_left', 'angles_right', 'base'))),
    ),
    "model_point_opk_closest": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_obs', (3, 4), 'T', ('obs',))),
    ),
    "model_point_full_opk_closest": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_all', (3, 13), 'T', ('obs', 'angles_left', 'angles_right', 'base'))),
    ),
    "model_point_rot_closest": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('M_left', (3, 3), False), ('M_right', (3, 3), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_obs', (3, 4), 'T', ('obs',))),
    ),
    "model_point_rot_full_closest": (
        model_point,
        (('obs', (4,), True), ('f', (), False), ('M_left', (3, 3), False), ('M_right', (3, 3), False), ('base', (3,), False)),
        (('T', (3,), None, None), ('T_D_all', (3, 25), 'T', ('obs', 'M_left', 'M_right', 'base'))),
    ),
    "absolute_orientation_aok": (
        absolute_orientation,
        (('P_H', (3,), False), ('angles', (3,), False), ('t', (), False), ('P_G', (3,), True)),
        (('T', (3,), None, None), ('B', (3, 10), 'T', ('P_H', 'angles', 't', 'P_G'))),
    ),
    "ground_from_model_aok": (
        absolute_orientation,
        (('P_H', (3,), False), ('angles', (3,), False), ('t', (), False), ('T', (3,), True)),
        (('P_G', (3,), None, None), ('P_G_D_T', (3, 3), 'P_G', ('T',))),
    ),
    "absolute_orientation_opk": (
        absolute_orientation,
        (('P_H', (3,), False), ('angles', (3,), False), ('t', (), False), ('P_G', (3,), True)),
        (('T', (3,), None, None), ('B', (3, 10), 'T', ('P_H', 'angles', 't', 'P_G'))),
    ),
    "ground_from_model_opk": (
        absolute_orientation,
        (('P_H', (3,), False), ('angles', (3,), False), ('t', (), False), ('T', (3,), True)),
        (('P_G', (3,), None, None), ('P_G_D_T', (3, 3), 'P_G', ('T',))),
    ),
    "coplanarity_independent_aok": (
        coplanarity,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('bx', (), False)),
        (('F', (), None, None), ('F_D_angles', (1, 6), 'F', ('angles_left', 'angles_right')), ('F_D_obs', (1, 4), 'F', ('obs',))),
    ),
    "coplanarity_dependent_aok": (
        coplanarity,
        (('obs', (4,), True), ('f', (), False), ('angles_right', (3,), False), ('bx', (), False), ('byz', (2,), False)),
        (('F', (), None, None), ('F_D_orientation', (1, 5), 'F', ('byz', 'angles_right')), ('F_D_obs', (1, 4), 'F', ('obs',))),
    ),
    "coplanarity_dependent_gradient_aok": (
        coplanarity,
        (('obs', (4,), True), ('f', (), False), ('angles_right', (3,), False), ('bx', (), False), ('byz', (2,), False)),
        (('G', (5,), None, None), ('G_D_orientation', (5, 5), 'G', ('byz', 'angles_right')), ('G_D_obs', (5, 4), 'G', ('obs',))),
    ),
    "coplanarity_independent_opk": (
        coplanarity,
        (('obs', (4,), True), ('f', (), False), ('angles_left', (3,), False), ('angles_right', (3,), False), ('bx', (), False)),
        (('F', (), None, None), ('F_D_angles', (1, 6), 'F', ('angles_left', 'angles_right')), ('F_D_obs', (1, 4), 'F', ('obs',))),
    ),
    "coplanarity_dependent_opk": (
        coplanarity,
        (('obs', (4,), True), ('f', (), False), ('angles_right', (3,), False), ('bx', (), False), ('byz', (2,), False)),
        (('F', (), None, None), ('F_D_orientation', (1, 5), 'F', ('byz', 'angles_right')), ('F_D_obs', (1, 4), 'F', ('obs',))),
    ),
    "coplanarity_dependent_gradient_opk": (
        coplanarity,
        (('obs', (4,), True), ('f', (), False), ('angles_right', (3,), False), ('bx', (), False), ('byz', (2,), False)),
        (('G', (5,), None, None), ('G_D_orientation', (5, 5), 'G', ('byz', 'angles_right')), ('G_D_obs', (5, 4), 'G', ('obs',))),
    ),
    "collinearity_aok": (
        collinearity,
        (('P_G', (3,), True), ('P_S', (3,), False), ('angles', (3,), False), ('interior', (3,), False)),
        (('xy', (2,), None, None), ('xy_D_ground', (2, 3), 'xy', ('P_G',)), ('xy_D_exterior', (2, 6), 'xy', ('P_S', 'angles')), ('xy_D_interior', (2, 3), 'xy', ('interior',))),
    ),
    "collinearity_opk": (
        collinearity,
        (('P_G', (3,), True), ('P_S', (3,), False), ('angles', (3,), False), ('interior', (3,), False)),
        (('xy', (2,), None, None), ('xy_D_ground', (2, 3), 'xy', ('P_G',)), ('xy_D_exterior', (2, 6), 'xy', ('P_S', 'angles')), ('xy_D_interior', (2, 3), 'xy', ('interior',))),
    ),
    "strip_polynomial": (
        strip_polynomial,
        (('p', (3,), True), ('coef', (11,), False)),
        (('P', (3,), None, None), ('P_D_coef', (3, 11), 'P', ('coef',)), ('P_D_p', (3, 3), 'P', ('p',))),
    ),
}

__all__ = ["rotation", "model_point", "absolute_orientation", "coplanarity", "collinearity", "strip_polynomial", "KERNELS"]
