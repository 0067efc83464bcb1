"""Relative orientation of one stereo model from its image coordinates.

Dependent-pair parameterisation (derive/coplanarity.py): the model frame is the left
photo's camera frame (M_L = I), the base is (bx, by, bz) with bx fixed to the median
x-parallax x - x' [mm], so model coordinates come out at about photo scale (Z ~ -f);
the unknowns are by, bz and the right photo's three angles. Solved as a Gauss-Helmert
adjustment of the coplanarity conditions F_i(rho, lambda_i) = 0 with the image
coordinates' covariances, so each condition is weighted by its own q_i = A_i S_i A_i^T.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .kernels import Kernels


class OrientationError(Exception):
    pass


@dataclass
class RelativeOrientation:
    model: str
    bx: float
    byz: np.ndarray          # (by, bz)
    angles_right: np.ndarray  # right photo in the model frame, in the block's angle system
    M_right: np.ndarray      # 3x3, camera of the right photo -> model frame
    iterations: int
    y_parallax_rms_mm: float
    y_parallax_mm: np.ndarray  # per point, at the final orientation
    sigma0: float              # a-posteriori unit-weight sigma of the orientation (ratio to a priori)
    w_parallax: np.ndarray | None = None  # per point, the coplanarity misclosure standardized (w-test)

    @property
    def base(self) -> np.ndarray:
        return np.array([self.bx, *self.byz])


def orient(model: str, obs: np.ndarray, cov: np.ndarray, f: float, angles: str, kernels: Kernels,
           max_iterations: int = 30, tol: float = 1e-12) -> RelativeOrientation:
    """obs (n, 4) reduced image coordinates x, y, x', y' [mm]; cov (n, 4, 4) [mm^2]."""
    n = len(obs)
    if n < 5:
        raise OrientationError(f"model '{model}': {n} points measured on both photos; relative orientation "
                               "needs at least 5 (6 or more to check it)")
    parallax = obs[:, 0] - obs[:, 2]
    if np.median(parallax) <= 0:
        raise OrientationError(f"model '{model}': the x-parallaxes x - x' are negative (median "
                               f"{np.median(parallax):.1f} mm): left and right photo look swapped (models.csv)")
    bx = float(np.median(parallax))
    rho = np.zeros(5)
    lam = obs.copy()
    name = f"coplanarity_dependent_{angles}"
    for it in range(1, max_iterations + 1):
        args = dict(obs=lam, f=f, angles_right=rho[2:], bx=bx, byz=rho[:2])
        (F,), (A, B) = kernels.evaluate(name, (("F", ("obs",)), ("F", ("byz", "angles_right"))), **args)
        A, B = A[:, 0, :], B[:, 0, :]
        w = F + np.einsum("ij,ij->i", A, obs - lam)
        q = np.einsum("ij,ijk,ik->i", A, cov, A)
        N = B.T @ (B / q[:, None])
        if not np.all(np.isfinite(N)) or np.linalg.cond(N) > 1e14:
            raise OrientationError(f"model '{model}': singular geometry for relative orientation (points on a line "
                                   "or a degenerate configuration)")
        d = -np.linalg.solve(N, B.T @ (w / q))
        k = -(w + B @ d) / q
        lam = obs + np.einsum("ijk,ij->ik", cov, A * k[:, None])
        rho = rho + d
        if np.abs(d).max() < tol * max(1.0, np.abs(rho).max()) and it > 1:
            break
    else:
        raise OrientationError(f"model '{model}': relative orientation did not converge in {max_iterations} iterations")
    # residual y-parallax of each point: its misclosure in units of y' at the measured coordinates
    args = dict(obs=obs, f=f, angles_right=rho[2:], bx=bx, byz=rho[:2])
    (F,), (A, B_m) = kernels.evaluate(name, (("F", ("obs",)), ("F", ("byz", "angles_right"))), **args)
    A, B_m = A[:, 0, :], B_m[:, 0, :]
    py = F / A[:, 3]
    # the misclosure's cofactor q - b N^-1 b^T: standardized, a gross error names its point
    q_m = np.einsum("ij,ijk,ik->i", A, cov, A)
    q_e = q_m - np.einsum("ij,jk,ik->i", B_m, np.linalg.inv(B_m.T @ (B_m / q_m[:, None])), B_m)
    with np.errstate(divide="ignore", invalid="ignore"):
        w_par = np.where(q_e > 1e-9 * q_m, F / np.sqrt(np.abs(q_e)), np.nan)
    redundancy = n - 5
    omega = float(np.sum(k * k * q))
    M = kernels.values(f"rotation_{angles}", angles=rho[2:][None, :])[0][0]
    return RelativeOrientation(model, bx, rho[:2].copy(), rho[2:].copy(), M, it, float(np.sqrt(np.mean(py**2))),
                               py, float(np.sqrt(omega / redundancy)) if redundancy else float("nan"), w_par)
