"""OUT/covariances.json: the a-posteriori covariances a client or a regulator asks for, block
by block (never the full inverse): per photo the 6x6 of its exterior orientation, per point
the 3x3, per self-calibrated camera the covariance and the correlations of its estimated
parameters. Layout: docs/format.md.

Where each comes from:
- points: the adjustment's own 3x3 blocks (Adjusted.point_cov).
- photos, bundle: the 6x6 cofactor block of (X_S, Y_S, Z_S, angles), from the engine rebuilt
  at the solution (runtime/quality/external.py) by the adjustment's own selected inversion
  (GaussHelmert.cofactors). The independent-model methods estimate the photo's centre and its
  first model's angles a0 (unknowns), the photo's angles are those of M0 (left photo) or M0 M_R
  (right photo): the 6x6 of (centre, a0), from solving for those six columns only, propagated
  through the angles' Jacobian (the generated rotation kernels). The developed and classical
  methods hold M_R exact against the measurements, as they do in the adjustment (the
  self-calibrating developed method re-solves it at the calibration: its right photos take the
  cameras' unknowns' cofactors through d rho / d c, _calibrated_right); the rigorous method (without self-calibration) re-solves M_R(rho) from the adjusted measurements,
  so its right photos take rho's cofactors and its covariance with the unknowns too
  (_rigorous_right). The polynomial method has no stochastic model: it propagates the image
  coordinates' a-priori covariances through itself by differences (methods/polynomial.py
  Details.photo_covariances), a priori. Any other method, or without an engine: the 6x6 from
  the full correlation matrix when the adjustment formed it (small problems or --correlation),
  else only the centre's 3x3 (the file says which).
- cameras: from the full correlation matrix and the parameters' sigmas (small problems or
  --correlation); otherwise only the sigmas.
Every covariance is sigma0^2 times the cofactors, as everywhere in phototri, but the polynomial
method's photos (a priori: its sigma0 is an RMS in metres).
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
from ..methods import rigorous
from ..solve.gauss_helmert import cofactor_block, correlate_blocks, inverse_columns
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


def product_angles_jacobians(angles_system: str, a0: np.ndarray, a_r: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """d angles(M0(a0) M_R(a_r)) / d a0 and / d a_r (3x3 each), by the generated Jacobians."""
    rot, afr_j = ROT[angles_system]
    M0, dM0 = rot(np.asarray(a0, float))
    MR, dMR = rot(np.asarray(a_r, float))
    dM_a0 = np.einsum("ikc,kj->ijc", dM0.reshape(3, 3, 3), MR).reshape(9, 3)
    dM_ar = np.einsum("ik,kjc->ijc", M0, dMR.reshape(3, 3, 3)).reshape(9, 3)
    (dA,) = afr_j(M0 @ MR)
    return dA @ dM_a0, dA @ dM_ar


def _first_model(res, ph):
    """The index and model whose estimate is the photo's attitude (runtime/methods/exterior.py: the
    first model it is in)."""
    return next((j, m) for j, m in enumerate(res.models) if ph in (m.left, m.right))


def _model_photo_blocks(res, gh, batches, right) -> dict[str, np.ndarray]:
    """An independent-model method's 6x6 per photo: the cofactors of its centre and its first model's
    angles a0 (unknowns, adj.labels), propagated to the photo's angles, M0(a0) for the model's left
    photo and M0 M_R for its right one. right(j, m, Q, X): the 6x6 of a right photo of model j from
    their cofactors Q and the bordered inverse's columns X of those six unknowns (M^-1[:, n_cond + cols])."""
    adj = res.adjusted
    names = ANGLE_NAMES[res.block.options.angles]
    at = {lab: i for i, lab in enumerate(adj.labels)}
    nc, out = gh.n_cond, {}
    photos = list(adj.photos)
    # the sparse QR factors once per solve of many columns: several photos at a time there; the
    # point elimination solves column by column, so one photo's six keep the columns small
    per = max(1, min(PHOTOS_PER_SOLVE, external.COLUMN_ENTRIES // (6 * (nc + gh.n_unknown)))) if gh.schur is None else 1
    for s in range(0, len(photos), per):
        part = [(ph, *_first_model(res, ph)) for ph in photos[s:s + per]]
        cols = [np.array([at[f"photo {ph} {c}"] for c in ("X_S", "Y_S", "Z_S")]
                         + [at[f"model {m.id} {c}"] for c in names], dtype=np.int64) for ph, _, m in part]
        X = np.concatenate([x for _, x in inverse_columns(gh, batches, nc + np.concatenate(cols), 6 * per)], axis=1)
        for k, ((ph, j, m), c) in enumerate(zip(part, cols)):
            Xk = X[:, 6 * k:6 * k + 6]
            Q = -Xk[nc + c]
            out[ph] = Q if ph == m.left else right(j, m, Q, Xk)
    return {ph: 0.5 * (q + q.T) for ph, q in out.items()}


PHOTOS_PER_SOLVE = 40


def _held_right(res):
    """A right photo's 6x6 with M_R held as the method holds it (the relative orientation exact)."""
    def right(j, m, Q, X):
        J = np.eye(6)
        J[3:, 3:] = right_angles_jacobian(res.block.options.angles, res.adjusted.models[m.id].values[3:6],
                                          m.ro.M_right)
        return J @ Q @ J.T
    return right


def _rigorous_right(res):
    """A right photo's 6x6 in the rigorous method: M_R(rho) with rho = rho(lambda_hat) re-solved from
    the adjusted measurements, so the angles move with rho too. To first order d rho = D (I - R_gh)
    eps (D = d rho / d lambda, R_gh = S A^T Q_KK A of the model's group), du = X A eps with
    X = -(M^-1)[u, K] (the model's correlates); since X A S R_gh^T = 0,

        Q(u, rho) = X A S D^T,   Q(rho) = D (S - R_gh S) D^T,

    and the photo's angles take d/d a0 and d/d rho's angles of angles(M0 M_R). With
    self-calibration rho takes the ideal coordinates at the calibration c, d ideal = G d lambda_hat
    + G_c dc (D = d rho / d ideal), dc = X_c A eps (X_c = -(M^-1)[c, K]; c uncorrelated with v):

        Q(u, ideal) = X A S G^T + Q(u, c) G_c^T,
        Q(ideal) = G (S - R_gh S) G^T + G S A^T X_c^T G_c^T + (its transpose) + G_c Q_cc G_c^T."""
    adj, s = res.adjusted, res.adjusted.solved
    det = adj.details
    cal = getattr(det, "ideal", None) is not None
    if cal:
        ccols = s.gh.n_cond + np.asarray(det.ideal.cols, dtype=np.int64)
        Xcal = np.concatenate([x for _, x in inverse_columns(s.gh, s.batches, ccols)], axis=1)   # M^-1[:, c]
        Q_cc = -Xcal[ccols]

    def right(j, m, Q_uu, X):
        b = s.batches[j]
        rows = s.gh.offsets[j] + np.arange(b.k)
        (Q_KK,) = correlate_blocks(s.gh, s.batches, [(j, 0)])
        A, S = b.A[0], b.S[0]
        D = det.drho[m.id].reshape(5, -1)[2:]                  # the right photo's angles in rho
        Xu = -X[rows].T                                          # -(M^-1)[cols, K]: (6, k)
        c = None
        if cal:
            _, Gm, Gc = det.ideal.ideal(det.lam[m.id], det.u, det.ideal.rows(m))
            c = (Gm, Gc, -Xcal[rows].T, Q_cc)                      # Xc = -(M^-1)[c, K]: (n_c, k)
        G, Gcb, Q_ideal = rigorous.ideal_cofactors(S, A, Q_KK, c)
        Q_ui = Xu @ A @ S if G is None else Xu @ A @ S @ G.T - X[ccols].T @ Gcb.T
        Q_ur, Q_rr = Q_ui @ D.T, D @ Q_ideal @ D.T
        Q = np.block([[Q_uu, Q_ur], [Q_ur.T, Q_rr]])
        J = np.zeros((6, 9))
        J[:3, :3] = np.eye(3)
        J[3:, 3:6], J[3:, 6:] = product_angles_jacobians(res.block.options.angles, adj.models[m.id].values[3:6],
                                                         det.rho[m.id][2:])
        return J @ Q @ J.T
    return right


def _calibrated_right(res):
    """A right photo's 6x6 in the self-calibrating developed method: M_R(rho) with rho = rho(c)
    re-solved from the measurements at the calibration c (held exact against the measurements'
    errors, as the method holds it), so the angles move with the cameras' unknowns c:
    d a_R = J_a0 d a0 + J_rho (d rho / d c) dc, from the joint cofactors of the centre, a0 and c
    (Q_uc = -(M^-1)[c, cols] from the same columns, Q_cc the cameras' own block), rho and
    d rho / d c as the last linearisation left them, where the cofactors are."""
    adj = res.adjusted
    cond = adj.details.conditions
    ccols = np.asarray(cond.ideal.cols, dtype=np.int64)
    drho_dc = cond.drho_dc   # (M, 5, nc)
    eng = external.of(res).engine
    Q_cc = cofactor_block(eng.gh, eng.batches, ccols)
    nc = eng.gh.n_cond

    def right(j, m, Q, X):
        Q_uc = -X[nc + ccols].T                                   # (6, n_c)
        full = np.block([[Q, Q_uc], [Q_uc.T, Q_cc]])
        J_a0, J_rho = product_angles_jacobians(res.block.options.angles, adj.models[m.id].values[3:6],
                                               cond.rho[j][2:])
        J = np.zeros((6, 6 + len(ccols)))
        J[:3, :3] = np.eye(3)
        J[3:, 3:6] = J_a0
        J[3:, 6:] = J_rho @ drho_dc[j][2:]
        return J @ full @ J.T
    return right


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
    if res.method == "developed" and eng is not None:
        # a self-calibrating developed method re-solves M_R from the calibration: its right photos'
        # angles move with the cameras' unknowns too
        cams = bool(adj.details.cams)
        q = _model_photo_blocks(res, eng.gh, eng.batches, _calibrated_right(res) if cams else _held_right(res))
        return {ph: s2 * b for ph, b in q.items()}, ("the developed method's cofactors of the photo's centre and its first model's angles, "
                     "propagated to the photo's angles" + (" with M_R re-solved at the estimated calibration (its "
                                                            "cofactors with the cameras' unknowns)" if cams else "")), True
    if res.method == "classical":
        q = _model_photo_blocks(res, adj.details.gh, adj.details.batches, _held_right(res))
        return ({ph: s2 * b for ph, b in q.items()},
                "the classical method's cofactors of the photo's centre and its first model's angles, propagated to "
                "the photo's angles with the relative orientation held exact (error-free)", True)
    if res.method == "rigorous" and adj.solved is not None:
        q = _model_photo_blocks(res, adj.solved.gh, adj.solved.batches, _rigorous_right(res))
        return ({ph: s2 * b for ph, b in q.items()},
                "the rigorous method's cofactors of the photo's centre and its first model's angles, propagated to "
                "the photo's angles with its relative orientation's own cofactors (M_R re-solved from the adjusted "
                "measurements" + (" at the estimated calibration" if adj.calibration else "") + ")", True)
    if res.method == "polynomial" and hasattr(adj.details, "photo_covariances"):
        q = adj.details.photo_covariances()
        if q:
            return (q, "the polynomial method's own propagation of the image coordinates' a-priori covariances (and "
                       "the weighted control's) through relative orientation, model formation, similarities and "
                       "polynomials, by differences of the method; a priori, not scaled by sigma0", True)
        return {}, "the polynomial method's propagation is not computed for a block of this size (centres only)", False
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
        centre = adj.photos[ph].centre_cov
        if q is not None and not np.all(np.isfinite(centre)):   # a method without its own (polynomial)
            centre = q[:3, :3]
        centre = cov_to_input_axes(axes, centre)
        ph_out[ph] = {"cov": None if q is None else q[np.ix_(swap, swap)].tolist(), "centre_cov": centre.tolist()}
    return {"format": "phototri covariances 1",
            "sigma0": adj.sigma0, "a_posteriori": "sigma0^2 times the cofactors",
            "axes": axes, "angles": b.options.angles_name,
            "photo_order": ["X_S", "Y_S", "Z_S", *names], "photo_units": ["m", "m", "m", "rad", "rad", "rad"],
            "photo_source": source, "photos": ph_out,
            "point_order": ["X", "Y", "Z"], "point_units": ["m", "m", "m"],
            "points": {p: cov_to_input_axes(axes, adj.point_cov[p]).tolist()
                       for p in sorted(adj.point_cov, key=natural_key)},
            "cameras": camera_blocks(res)}
