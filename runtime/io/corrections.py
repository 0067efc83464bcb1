"""Classical corrections of image coordinates for ground coordinates given in a map
projection with heights (block.toml [ground] earth_curvature, refraction).

Both are radial about the principal point (near-vertical photography), with r the
radial distance [mm], f the focal length [mm], H the flying height above the ground
[m], Z_S and Z the heights of the projection centre and of the ground above sea level:

* earth curvature: a point on the curved earth images closer to the nadir than the same
  point on the map plane, by dr = r^3 H / (2 R f^2) (R = 6371 km); corrected outward.
* atmospheric refraction bends the rays away from the nadir, by dr = K (r + r^3 / f^2)
  with the ARDC model atmosphere (Bertram 1965), Z_S, Z in km,
      K = 2410 Z_S / (Z_S^2 - 6 Z_S + 250) - 2410 Z^2 / ((Z^2 - 6 Z + 250) Z_S)   [micro-radians];
  corrected inward.
"""

from __future__ import annotations

import numpy as np

EARTH_RADIUS_M = 6_371_000.0


def curvature_dr(r, f, H):
    return r**3 * H / (2 * EARTH_RADIUS_M * f**2)


def refraction_k(z_s_m, z_m):
    zs, z = z_s_m / 1000.0, z_m / 1000.0
    return (2410 * zs / (zs**2 - 6 * zs + 250) - 2410 * z**2 / ((z**2 - 6 * z + 250) * zs)) * 1e-6


def refraction_dr(r, f, z_s_m, z_m):
    return refraction_k(z_s_m, z_m) * (r + r**3 / f**2)


def correct(xy: np.ndarray, f: float, z_s: float, z_ground: float, curvature: bool, refraction: bool) -> np.ndarray:
    """Corrected image coordinates (n, 2) [mm], reduced to the principal point."""
    r = np.hypot(xy[:, 0], xy[:, 1])
    dr = np.zeros_like(r)
    if curvature:
        dr += curvature_dr(r, f, z_s - z_ground)
    if refraction:
        dr -= refraction_dr(r, f, z_s, z_ground)
    scale = np.where(r > 0, 1 + dr / np.where(r > 0, r, 1), 1.0)
    return xy * scale[:, None]
