"""Rotation matrices: the conventions of derive/rotation.py, tested."""

from __future__ import annotations

import numpy as np
import pytest
from aerial import rot_aok, rot_opk
from phototri.generated.python import rotation as R

rng = np.random.default_rng(11)
ANGLES = np.concatenate([rng.uniform(-0.1, 0.1, (500, 3)), rng.uniform(-1.2, 1.2, (500, 3))])


@pytest.mark.parametrize("kernel", [R.rotation_aok, R.rotation_opk])
def test_orthonormal_with_determinant_one(kernel):
    M, _ = kernel(ANGLES)
    assert np.abs(np.einsum("...ki,...kj->...ij", M, M) - np.eye(3)).max() < 1e-15
    assert np.abs(np.linalg.det(M) - 1).max() < 1e-15


def test_alpha_omega_kappa_is_the_matrix_printed_in_reading():
    M, _ = R.rotation_aok(ANGLES)
    assert np.abs(M - rot_aok(*ANGLES.T)).max() < 1e-15


def test_alpha_is_a_negative_rotation_about_y():
    """R_y(alpha) of the paper has -sin(alpha) at (0, 2): the opposite of the right-handed R_y."""
    M, _ = R.rotation_aok(np.array([0.3, 0.0, 0.0]))
    assert M[0, 2] == pytest.approx(-np.sin(0.3))
    M2, _ = R.rotation_opk(np.array([0.0, 0.3, 0.0]))
    assert M2[0, 2] == pytest.approx(np.sin(0.3))


def test_omega_phi_kappa_is_kraus_camera_to_object():
    M, _ = R.rotation_opk(ANGLES)
    assert np.abs(M - rot_opk(*ANGLES.T)).max() < 1e-15
    # camera to object: the camera's z axis (its optical axis, up) seen in the object frame is column 3
    w, p, k = 0.0, 0.2, 0.0
    M, _ = R.rotation_opk(np.array([w, p, k]))
    assert np.allclose(M @ [0, 0, 1], [np.sin(p), 0, np.cos(p)])


@pytest.mark.parametrize("system", ["aok", "opk"])
def test_angles_from_rotation_inverts_rotation(system):
    fwd = getattr(R, f"rotation_{system}")
    inv = getattr(R, f"angles_from_rotation_{system}")
    (back,) = inv(fwd(ANGLES)[0])
    assert np.abs(back - ANGLES).max() < 1e-13


@pytest.mark.parametrize("system", ["aok", "opk"])
@pytest.mark.parametrize("kappa", [np.pi - 1e-9, -np.pi + 1e-9, np.pi])
def test_kappa_near_pi(system, kappa):
    """A strip flown the other way: the swing is near +-pi; matrix, inverse and partials hold."""
    fwd = getattr(R, f"rotation_{system}")
    inv = getattr(R, f"angles_from_rotation_{system}")
    a = np.array([0.05, -0.03, kappa])
    M, dM = fwd(a)
    (back,) = inv(M)
    # the swing comes back modulo 2 pi, in (-pi, pi]
    assert np.allclose(np.angle(np.exp(1j * (back - a))), 0, atol=1e-12)
    h = 1e-20
    for j in range(3):
        e = np.zeros(3)
        e[j] = h
        assert np.allclose(fwd(a + 1j * e)[0].imag.ravel() / h, dM[:, j], rtol=0, atol=1e-14)
