"""OUT/covariances.json: the a-posteriori covariances a client or a regulator asks for, block
by block (never the full inverse): per photo the 6x6 of its exterior orientation, per point
the 3x3, per self-calibrated camera the covariance and the correlations of its estimated
parameters. Layout: docs/format.md.

Where each comes from:
- points: the adjustment's own 3x3 blocks (Adjusted.point_cov).
- photos, bundle: the 6x6 cofactor block of (X_S, Y_S, Z_S, angles), from the engine rebuilt
  at the solution (runtime/quality/external.py) by the adjustment's own selected inversion
  (GaussHelmert.cofactors); developed: the photo's centre and its first model's angles are
  unknowns, the photo's angles those of M0 (left photo) or M0 M_R (right photo, M_R of the
  relative orientation held fixed), so the 6x6 of (centre, model angles), from solving for
  those six columns only (gauss_helmert.cofactor_block), is propagated through the angles'
  Jacobian (the generated rotation kernels); any other method, or without an engine: the 6x6
  from the full correlation matrix when the adjustment formed it (small problems or
  --correlation), else only the centre's 3x3 (the file says which).
- cameras: from the full correlation matrix and the parameters' sigmas (small problems or
  --correlation); otherwise only the sigmas.
Every covariance is sigma0^2 times the cofactors, as everywhere in phototri.
"""

from __future__ import annotations

import numpy as np

from ...generated.python import ANGLE_NAMES
from ...generated.python.rotation import (
    angles_from_rotation_aok_jacobians,
    angles_from_rotation_opk_jacobians,
    rotation_aok,
    rotation_opk,
)
from ..io.block import cov_to_input_axes, natural_key
from ..kernels.evaluate import Kernels
from ..solve.gauss_helmert import cofactor_block
from . import external

ROT = {"aok": (rotation_aok, angles_from_rotation_aok_jacobians),
       "opk": (rotation_opk, angles_from_rotation_opk_jacobians)}


def _s2(adj) -> float:
    return adj.sigma0 ** 2 if np.isfinite(adj.sigma0) else 1.0


def right_angles_jacobian(angles_system: str, a0: np.ndarray, M_R: np.ndarray) -> np.ndarray:
    """d angles(M0(a0) M_R) / d a0 (3x3), by the generated Jacobians of both rotations."""
    rot, afr_j = ROT[angles_system]
    M0, dM0 = rot(np.asarray(a0, float))                         # dM0 (9, 3), row-major vec of M0
    dM = np.einsum("ikc,kj->ijc", dM0.reshape(3, 3, 3), M_R).reshape(9, 3)
    (dA,) = afr_j(M0 @ M_R)                                      # (3, 9)
    return dA @ dM


def _from_correlation(adj, labels: list[str]):
    """The covariance of the unknowns with these labels from the full correlation matrix and
    sigmas taken from it and ``sigmas`` (None when the matrix or a label is missing)."""
    if adj.correlation is None or not adj.labels:
        return None
    at = {lab: i for i, lab in enumerate(adj.labels)}
    if any(lab not in at for lab in labels):
        return None
    idx = [at[lab] for lab in labels]
    return np.asarray(adj.correlation)[np.ix_(idx, idx)]


def photo_blocks(res) -> tuple[dict[str, np.ndarray], str]:
    """{photo: 6x6 covariance of (X_S, Y_S, Z_S, angles), internal frame} and where they came
    from. With a crs the engine's blocks are the local frame's: turned into the grid by the
    frame's Jacobian at each photo."""
    blocks, source, from_engine = _photo_blocks(res)
    loc = res.adjusted.local
    if loc is None or not blocks:
        return blocks, source
    if not from_engine:   # the correlation route mixes the grid's centres with the local frame's angles
        return {}, ("the exterior orientation's 6x6 is not available for this adjustment in a local frame "
                    "(centres only)")
    kernels = Kernels()
    out = {}
    for ph, q in blocks.items():
        J = loc.photo_jacobian(ph, kernels)
        out[ph] = J @ q @ J.T
    return out, source + ", turned from the local frame into the grid"


def _photo_blocks(res) -> tuple[dict[str, np.ndarray], str, bool]:
    """The blocks, their source, and whether they come from the method's engine (the frame it
    adjusted in)."""
    adj = res.adjusted
    s2 = _s2(adj)
    eng = external.of(res).engine
    if res.method == "bundle" and eng is not None:
        groups = {("photo", ph): list(range(c, c + 6)) for ph, c in eng.centre_cols.items()}
        blocks, _, _ = eng.gh.cofactors(eng.batches, groups, False, set())
        return {ph: s2 * blocks[("photo", ph)] for ph in eng.centre_cols}, "the bundle's cofactor blocks", True
    # a self-calibrating developed method re-solves M_R from the calibration: its photos' angles
    # depend on the cameras' unknowns too, which this propagation leaves out; not given
    if res.method == "developed" and eng is not None and not adj.details.cams:
        lay = adj.details.layout
        out = {}
        for ph in adj.photos:
            m = next(m for m in res.models if ph in (m.left, m.right))
            cols = lay.photos.cols(ph) + lay.models.cols(m.id)[:3]
            q = cofactor_block(eng.gh, eng.batches, cols)
            J = np.eye(6)
            if ph != m.left:
                J[3:, 3:] = right_angles_jacobian(res.block.options.angles, adj.details.u[cols[3:]], m.ro.M_right)
            out[ph] = s2 * J @ q @ J.T
        return out, ("the developed method's cofactors of the photo's centre and its first model's angles, "
                     "propagated to the photo's angles"), True
    names = ANGLE_NAMES[res.block.options.angles]
    out = {}
    for ph, o in adj.photos.items():
        R = _from_correlation(adj, [f"photo {ph} {c}" for c in ("X_S", "Y_S", "Z_S", *names)])
        if R is None or o.angles_sigma is None:
            return {}, "the exterior orientation's 6x6 is not available for this adjustment (centres only)", False
        s = np.concatenate([np.sqrt(np.clip(np.diag(o.centre_cov), 0, None)), o.angles_sigma])
        out[ph] = R * np.outer(s, s)
    return out, "the full correlation matrix and the a-posteriori sigmas", False


def camera_blocks(res) -> dict[str, dict]:
    """Per self-calibrated camera: its parameters, units, values, sigmas, and covariance and
    correlation when the full correlation matrix is at hand."""
    out = {}
    for e in res.adjusted.calibration:
        c = out.setdefault(e.camera, {"parameters": [], "units": [], "values": [], "sigmas": []})
        c["parameters"].append(e.parameter)
        c["units"].append(e.unit)
        c["values"].append(e.value)
        c["sigmas"].append(e.sigma)
    for name, c in out.items():
        R = _from_correlation(res.adjusted, [f"camera {name} calibration {p}" for p in c["parameters"]])
        s = np.array(c["sigmas"])
        c["correlation"] = None if R is None else R.tolist()
        c["cov"] = None if R is None else (R * np.outer(s, s)).tolist()
        c["note"] = ("" if R is not None else
                     "the correlations need the full correlation matrix: adjust with --correlation")
    return out


def covariances_json(res) -> dict:
    b, adj = res.block, res.adjusted
    axes = b.options.axes
    names = ANGLE_NAMES[b.options.angles]
    swap = np.array([1, 0, 2, 3, 4, 5]) if axes == "north-east-up" else np.arange(6)
    photos, source = photo_blocks(res)
    ph_out = {}
    for ph in sorted(adj.photos, key=natural_key):
        q = photos.get(ph)
        ph_out[ph] = {"cov": None if q is None else q[np.ix_(swap, swap)].tolist(),
                      "centre_cov": cov_to_input_axes(axes, adj.photos[ph].centre_cov).tolist()}
    return {"format": "phototri covariances 1",
            "sigma0": adj.sigma0, "a_posteriori": "sigma0^2 times the cofactors",
            "axes": axes, "angles": b.options.angles_name,
            "photo_order": ["X_S", "Y_S", "Z_S", *names], "photo_units": ["m", "m", "m", "rad", "rad", "rad"],
            "photo_source": source, "photos": ph_out,
            "point_order": ["X", "Y", "Z"], "point_units": ["m", "m", "m"],
            "points": {p: cov_to_input_axes(axes, adj.point_cov[p]).tolist()
                       for p in sorted(adj.point_cov, key=natural_key)},
            "cameras": camera_blocks(res)}
