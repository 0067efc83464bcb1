"""Self-calibration: each camera's estimated parameters as one parameter group, shared by
its photos, and the image observations that see them.

The measured coordinates (mm or px, as read) enter directly, through the camera model of
their photo's camera (derive/camera.py) applied to the ray of collinearity:

    xy_obs + v - camera(ray(P_G, P_S, angles), c) = 0,   ray = collinearity with f = 1, x0 = y0 = 0,

so d/d(P_S, angles, P_G) = J_camera,ray J_collinearity and d/dc = J_camera,c (the estimated
columns). The calibration unknowns are scaled (u_j = c_j / s_j, s_j the change of c_j
that moves an image corner by one unit of the camera), so that f in px and k3 share one
well-conditioned system; the report gives them in the model's own units. An a-priori sigma
(``sigma_k1``) makes the starting value of a parameter a weighted observation of it.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from scipy.linalg import null_space

from ...generated.python.additional_parameters import METADATA as AP_SETS
from ..io.cameras import CameraSpec
from ..io.block import covariances
from ..models.camera import project, rays, turn
from ..solve.gauss_helmert import Batch
from ..solve.groups import ParameterGroup, ParameterObservations, Parameters


def calibrating(block) -> bool:
    """True when some camera of the block estimates parameters or an additional-parameter set."""
    return any(c.estimate or c.ap_set for c in block.cameras.values())


def ap_label(spec: CameraSpec, name: str) -> str:
    """An additional parameter's name in reports: the set's name first (Ebner's b1 is not Metashape's b1)."""
    return f"{spec.ap_set}_{name}"


@dataclass(frozen=True)
class CameraUnknowns:
    """The estimated parameters of one camera: their group, scales and starting values."""

    spec: CameraSpec
    group: ParameterGroup
    index: tuple[int, ...]        # positions of the estimated parameters in the model's calibration
    scale: np.ndarray             # s_j: model units per unknown, the model's then the set's parameters
    ap: dict | None = None        # the additional-parameter set's METADATA, when estimated

    @property
    def n_model(self) -> int:
        return len(self.index)

    def values(self, u: np.ndarray) -> np.ndarray:
        """The camera's whole calibration vector at u (fixed parameters as given)."""
        c = np.array(self.spec.values, float)
        c[list(self.index)] = u[self.group.columns()[0][:self.n_model]] * self.scale[:self.n_model]
        return c

    def coefficients(self, u: np.ndarray) -> np.ndarray:
        """The additional parameters at u, in the camera's unit."""
        return u[self.group.columns()[0][self.n_model:]] * self.scale[self.n_model:]


def _scales(spec: CameraSpec, kernels, ap: dict | None) -> np.ndarray:
    """Per estimated parameter, the change that moves the format's corner by one camera unit."""
    half = np.array(spec.format) / 2 / spec.focal if spec.format else np.array([115.0, 115.0]) / spec.focal
    corner = np.array([[half[0], half[1]]]) * 0.9
    _, (J,) = project(kernels, spec, corner, jacobians=("calibration",))
    idx = [spec.parameters.index(p) for p in spec.estimate]
    effect = np.abs(J[0][:, idx]).max(axis=0)
    if ap is not None:
        reduced = corner * spec.focal
        _, (Ja,) = kernels.evaluate(ap["kernel"], (("dxy", ("coefficients",)),), reduced=reduced,
                                    b=np.array(spec.ap_b), coefficients=np.zeros(len(ap["parameters"])))
        effect = np.r_[effect, np.abs(Ja[0]).max(axis=0)]
    return 1.0 / np.where(effect > 0, effect, 1.0)


def add_cameras(par: Parameters, block, kernels) -> dict[str, CameraUnknowns]:
    """A parameter group per estimating camera ("camera NAME"), in block.toml order."""
    out = {}
    for name, spec in block.cameras.items():
        if not (spec.estimate or spec.ap_set):
            continue
        ap = AP_SETS[spec.ap_set] if spec.ap_set else None
        names = spec.estimate + (tuple(ap_label(spec, n) for n in ap["parameters"]) if ap else ())
        g = par.add(f"camera {name}", ("calibration",), names)
        index = tuple(spec.parameters.index(p) for p in spec.estimate)
        out[name] = CameraUnknowns(spec, g, index, _scales(spec, kernels, ap), ap)
    return out


def start_values(cams: dict[str, CameraUnknowns], u: np.ndarray) -> None:
    for cu in cams.values():
        cols = cu.group.columns()[0]
        u[cols[:cu.n_model]] = np.array(cu.spec.values)[list(cu.index)] / cu.scale[:cu.n_model]
        u[cols[cu.n_model:]] = 0.0   # the additional parameters start at none


def priors(cams: dict[str, CameraUnknowns]) -> ParameterObservations:
    """The a-priori sigmas of block.toml as observations of the (scaled) unknowns."""
    rows = []
    for cu in cams.values():
        cols = cu.group.columns()[0]
        for j, p in enumerate(cu.spec.estimate):
            if p in cu.spec.priors:
                s = cu.scale[j]
                rows.append((int(cols[j]), cu.spec.value(p) / s, (cu.spec.priors[p] / s) ** 2))
    return ParameterObservations(rows)


def forward(kernels, spec: CameraSpec, cam: CameraUnknowns | None, ray, values, u):
    """Measured coordinates of rays through the camera model and, where estimated, the
    additional-parameter set on its distortion-free reduced coordinates (x right, y up:
    turned into a pixel frame's y down); d/d ray, d/d calibration, d/d set."""
    if cam is None or cam.ap is None:
        pred, (Jr, Jc) = project(kernels, spec, ray, values, jacobians=("ray", "calibration"))
        return pred, Jr, Jc, None
    args = {"ray": ray, "calibration": values}
    if spec.meta["uses_format"]:
        args["format"] = np.asarray(spec.format, float)
    (pred, red), (Jr, Jc, Rr, Rc) = kernels.evaluate(
        spec.meta["kernel"], (("xy", ("ray",)), ("xy", ("calibration",)), ("reduced", ("ray",)),
                              ("reduced", ("calibration",))), **args)
    (dxy,), (Jcoef, Jred) = kernels.evaluate(
        cam.ap["kernel"], (("dxy", ("coefficients",)), ("dxy", ("reduced",))), reduced=red,
        b=np.array(spec.ap_b), coefficients=cam.coefficients(u))
    S = np.diag([1.0, -1.0]) if spec.meta["y_down"] else np.eye(2)
    return pred + dxy @ S.T, Jr + S @ Jred @ Rr, Jc + S @ Jred @ Rc, S @ Jcoef


def camera_columns(cam: CameraUnknowns, Jc: np.ndarray, Ja: np.ndarray | None) -> np.ndarray:
    """d xy / d (the camera's scaled unknowns): the estimated model columns, then the set's."""
    parts = [Jc[:, :, list(cam.index)] * cam.scale[:cam.n_model]]
    if Ja is not None:
        parts.append(Ja * cam.scale[cam.n_model:])
    return np.concatenate(parts, axis=2)


class CalibratedImageGroup:
    """The image observations of photos whose camera is a model (measured units), one Batch
    per camera: collinearity's ray through the camera model, with the camera's estimated
    columns where it has any."""

    def __init__(self, measured, photos: ParameterGroup, points: ParameterGroup, angles: str, block,
                 cams: dict[str, CameraUnknowns], kernels):
        self.kernels, self.kernel = kernels, f"collinearity_{angles}"
        # the photos' rotations refer to the ideal frame, turned against the camera's (Block.turns)
        self.to_camera = turn(block.turns)
        self.parts = []
        for name, spec in block.cameras.items():
            obs = sorted((o for o in measured if block.photos[o.photo].camera == name), key=lambda o: o.photo)
            if not obs:
                continue
            order = sorted({o.photo for o in obs})
            counts = np.array([sum(1 for o in obs if o.photo == ph) for ph in order], dtype=np.int64)
            point_cols = points.columns([o.point for o in obs])
            photo_cols = photos.columns(order)
            cam = cams.get(name)
            cam_cols = np.repeat(cam.group.columns(), len(obs), axis=0) if cam else np.zeros((len(obs), 0), np.int64)
            cols = np.concatenate([np.repeat(photo_cols, counts, axis=0), point_cols, cam_cols], axis=1)
            xy = np.array([(o.x, o.y) for o in obs], dtype=float).reshape(-1, 2)
            cov = covariances(obs)
            eye = np.zeros((len(obs), 2, 2))
            eye[:, 0, 0] = eye[:, 1, 1] = 1.0
            self.parts.append(dict(spec=spec, cam=cam, obs=obs, counts=counts, point_cols=point_cols,
                                   photo_cols=photo_cols, cols=cols, xy=xy, cov=cov, eye=eye))
        self.observations = [o for p in self.parts for o in p["obs"]]
        self.cov = np.concatenate([p["cov"] for p in self.parts]) if self.parts else np.zeros((0, 2, 2))

    def linearise(self, u: np.ndarray) -> list[Batch]:
        out = []
        for p in self.parts:
            (ray,), (Jg,) = self.kernels.evaluate_segments(
                self.kernel, (("xy", ("P_S", "angles", "P_G")),), p["counts"], P_G=u[p["point_cols"]],
                P_S=u[p["photo_cols"][:, :3]], angles=u[p["photo_cols"][:, 3:6]], interior=np.array([1.0, 0.0, 0.0]))
            cam = p["cam"]
            values = cam.values(u) if cam else None
            pred, Jr, Jc, Ja = forward(self.kernels, p["spec"], cam, ray @ self.to_camera.T, values, u)
            J = Jr @ self.to_camera @ Jg
            if cam:
                J = np.concatenate([J, camera_columns(cam, Jc, Ja)], axis=2)
            out.append(Batch(p["cols"], -J, p["xy"] - pred, p["eye"], p["cov"], p["cov"]))
        return out

    def rows(self) -> tuple[np.ndarray, np.ndarray]:
        """Per observation (self.observations' order): its batch among linearise()'s and its row there."""
        n = [len(p["obs"]) for p in self.parts]
        return (np.repeat(np.arange(len(n), dtype=np.int64), n),
                np.concatenate([np.arange(k, dtype=np.int64) for k in n]) if n else np.zeros(0, np.int64))

    def ideal_factors(self, u: np.ndarray, F: float) -> np.ndarray:
        """Per observation, d ideal / d measured (F J_ray^-1) at u: the residuals in ideal mm."""
        out = []
        for p in self.parts:
            (ray,), _ = self.kernels.evaluate_segments(
                self.kernel, (), p["counts"], P_G=u[p["point_cols"]], P_S=u[p["photo_cols"][:, :3]],
                angles=u[p["photo_cols"][:, 3:6]], interior=np.array([1.0, 0.0, 0.0]))
            cam = p["cam"]
            _, (Jr,) = project(self.kernels, p["spec"], ray @ self.to_camera.T, cam.values(u) if cam else None)
            out.append(F * self.to_camera.T @ np.linalg.inv(Jr))
        return np.concatenate(out) if out else np.zeros((0, 2, 2))


@dataclass(frozen=True)
class Estimate:
    """One estimated parameter of one camera, in the model's units."""

    camera: str
    parameter: str
    unit: str
    start: float
    value: float
    sigma: float
    prior_sigma: float | None

    @property
    def t(self) -> float:
        """The test statistic value / sigma against zero (a parameter with a prior: against its prior)."""
        ref = self.start if self.prior_sigma is not None else 0.0
        return (self.value - ref) / self.sigma if self.sigma > 0 else float("inf")


def estimates(cams: dict[str, CameraUnknowns], u: np.ndarray, cofactor: dict, s2: float) -> list[Estimate]:
    out = []
    for name, cu in cams.items():
        q = s2 * cofactor[(cu.group.kind, "calibration")]
        sig = np.sqrt(np.maximum(np.diag(q), 0.0)) * cu.scale
        vals = cu.values(u)
        for j, p in enumerate(cu.spec.estimate):
            k = cu.index[j]
            out.append(Estimate(name, p, cu.spec.meta["units"][k], cu.spec.values[k], float(vals[k]), float(sig[j]),
                                cu.spec.priors.get(p)))
        if cu.ap is not None:
            for j, (p, c) in enumerate(zip(cu.ap["parameters"], cu.coefficients(u))):
                out.append(Estimate(name, ap_label(cu.spec, p), cu.spec.unit, 0.0, float(c),
                                    float(sig[cu.n_model + j]), None))
    return out


def calibrated_specs(cams: dict[str, CameraUnknowns], u: np.ndarray) -> dict[str, tuple[float, ...]]:
    return {name: tuple(float(x) for x in cu.values(u)) for name, cu in cams.items()}


#: Correlations above this (in absolute value) are reported, the pair named.
CORRELATION_WARNING = 0.95


def joint_blocks(cams: dict[str, CameraUnknowns], photos: ParameterGroup) -> dict:
    """The cofactor blocks a calibration's report needs: each camera's own, and for each of its
    photos the joint block of calibration and exterior orientation (their correlations)."""
    out = {}
    for name, cu in cams.items():
        cols = cu.group.cols("calibration")
        out[(cu.group.kind, "calibration")] = cols
        for ph in photos.keys:
            out[("calibration+photo", f"{name}|{ph}")] = cols + photos.cols(ph)
    return out


def _corr(q: np.ndarray) -> np.ndarray:
    d = np.sqrt(np.maximum(np.diag(q), 1e-300))
    return q / np.outer(d, d)


def correlation_warnings(cams: dict[str, CameraUnknowns], cofactor: dict, photos: ParameterGroup,
                         angles: str) -> list[str]:
    out = []
    for name, cu in cams.items():
        names = cu.group.components
        c = _corr(cofactor[(cu.group.kind, "calibration")])
        for i in range(len(names)):
            for j in range(i + 1, len(names)):
                if abs(c[i, j]) > CORRELATION_WARNING:
                    out.append(f"camera '{name}': {names[i]} and {names[j]} correlate {c[i, j]:+.3f} "
                               f"(above {CORRELATION_WARNING}): the block hardly separates them")
        worst: dict[tuple[str, str], tuple[float, str]] = {}
        for key, q in cofactor.items():
            if key[0] != "calibration+photo" or not key[1].startswith(name + "|"):
                continue
            ph = key[1].split("|", 1)[1]
            c = _corr(q)
            k = len(names)
            for i, p in enumerate(names):
                for j, e in enumerate(photos.components):
                    r = c[i, k + j]
                    if abs(r) > abs(worst.get((p, e), (0.0, ""))[0]):
                        worst[(p, e)] = (float(r), ph)
        for (p, e), (r, ph) in worst.items():
            if abs(r) > CORRELATION_WARNING:
                out.append(f"camera '{name}': {p} correlates {r:+.3f} with {e} of photo '{ph}' (the largest over its "
                           f"photos; above {CORRELATION_WARNING}): the block hardly separates them")
    return out


#: A direction of the unknowns whose normalised normal-matrix eigenvalue is below this is
#: not determined by the block (the reduced normal matrix is scaled to unit diagonal).
RANK_TOLERANCE = 1e-9


def determinability(batches, par: Parameters, cams: dict[str, CameraUnknowns]) -> str | None:
    """A calibration the block cannot determine, named with what it trades with; None if
    every calibration direction is determined.

    The normal matrix of the first linearisation (weights Q^-1) is reduced to the photos and
    cameras by eliminating every point (3 x 3 blocks; a fixed control coordinate is a weight
    of 1e12 of its variance unit); conditions without measurements (the developed method's
    projection centres, on photo and model unknowns only) are exact: the reduced matrix is
    taken on their null space, since a penalty weight would swamp the diagonal the test
    scales by. A null direction of that matrix, scaled to unit diagonal, that moves a
    calibration parameter is reported with the parameter it moves most and the kind of
    exterior-orientation unknown that compensates it."""
    if not cams:
        return None
    point_g = par["point"]
    p0, npts = point_g.first, len(point_g.keys)
    other = np.array([c for c in range(par.n) if not p0 <= c < p0 + 3 * npts], dtype=np.int64)
    where = np.full(par.n, -1, dtype=np.int64)
    where[other] = np.arange(len(other))
    m = len(other)
    Npp = np.zeros((npts, 3, 3))
    Npo = np.zeros((npts, 3, m))
    Noo = np.zeros((m, m))
    exact = []
    for b in batches:
        if b.A is None:
            rows = np.zeros((b.n * b.k, m))
            oc = where[b.cols]
            np.add.at(rows, (np.repeat(np.arange(b.n * b.k), b.cols.shape[1]),
                             np.broadcast_to(oc[:, None, :], b.B.shape).ravel()), b.B.ravel())
            exact.append(rows)
            continue
        W = np.linalg.inv(b.Q() + np.eye(b.k) * 1e-12)
        is_point = (b.cols[0] >= p0) & (b.cols[0] < p0 + 3 * npts)
        P, O = b.B[:, :, is_point], b.B[:, :, ~is_point]
        oc = where[b.cols[:, ~is_point]]
        WO = W @ O
        np.add.at(Noo, (oc[:, :, None], oc[:, None, :]), np.swapaxes(O, 1, 2) @ WO)
        if P.shape[2] == 3:
            pid = (b.cols[:, is_point][:, 0] - p0) // 3
            np.add.at(Npp, pid, np.swapaxes(P, 1, 2) @ W @ P)
            contrib = np.swapaxes(P, 1, 2) @ WO                      # (n, 3, c)
            for j in range(oc.shape[1]):
                np.add.at(Npo, (pid, slice(None), oc[:, j]), contrib[:, :, j])
        elif P.shape[2] == 1:                                       # control: one coordinate a row
            c = b.cols[:, is_point][:, 0] - p0
            np.add.at(Npp, (c // 3, c % 3, c % 3), (W[:, 0, 0] * P[:, 0, 0] ** 2))
    ok = np.abs(np.linalg.det(Npp)) > 0
    X = np.linalg.solve(Npp[ok], Npo[ok])
    N = Noo - np.einsum("pim,pin->mn", Npo[ok], X)
    C = np.vstack(exact) if exact else np.zeros((0, m))
    diag = np.diag(N)
    # an unknown only the exact conditions touch (the last photo's centre) is scaled by them
    d = np.sqrt(np.where(diag > 1e-14 * diag.max(), diag, np.maximum((C**2).sum(axis=0), 1e-300)))
    Ns = N / np.outer(d, d)
    Z = null_space(C / d) if len(C) else np.eye(m)
    lam, Y = np.linalg.eigh(Z.T @ Ns @ Z)
    V = Z @ Y
    labels = [par.labels()[c] for c in other]
    cal = np.array([lab.startswith("camera ") for lab in labels])
    for i in np.flatnonzero(lam < RANK_TOLERANCE * lam.max()):
        v = V[:, i]
        if np.abs(v[cal]).max() < 0.05:
            continue  # a datum defect: the engine names it
        j = np.flatnonzero(cal)[np.argmax(np.abs(v[cal]))]
        moving = [labels[k].split()[-1] for k in np.flatnonzero(cal) if abs(v[k]) > 0.1]
        share: dict[str, float] = {}
        for k in np.flatnonzero(~cal):
            share[labels[k].split()[-1]] = share.get(labels[k].split()[-1], 0.0) + v[k] ** 2
        partner = max(share, key=share.get) if share else "nothing"
        camera, parameter = labels[j].split()[1], labels[j].split()[-1]
        hint = ("; a flat block of vertical photos separates f from the heights only with oblique photos, "
                "GNSS-observed centres or control at very different heights" if parameter in ("f", "fx", "fy")
                and partner == "Z_S" else "")
        others = [p for p in moving if p != parameter]
        return (f"the block cannot determine {parameter} of camera '{camera}'"
                + (f" (nor {', '.join(others)})" if others else "")
                + f": it trades with the photos' {partner} (reduced normal matrix condition "
                f"{lam.max() / max(lam[i], 1e-300):.1e}){hint}; remove it from block.toml [{cams[camera].spec.table}] "
                f"estimate or give it an a-priori sigma (sigma_{parameter})")
    return None



class IdealCoordinates:
    """An independent-model method's measurements as the ideal image coordinates its model
    functions take: lambda_ideal = F R ray(lambda, c), the ray through the inverse of the
    photo's camera model (and its additional-parameter set) at the current calibration, R
    the ideal frame's quarter turn. Per model point (x, y, x', y'), stacked model by model:
    the measured coordinates and their covariance, the camera of each side, and the partials
    d ideal / d measured (block diagonal, 4 x 4) and d ideal / d the cameras' unknowns."""

    def __init__(self, block, models, cams: dict[str, CameraUnknowns], kernels):
        self.kernels, self.cams, self.block = kernels, cams, block
        self.F = block.camera.f_mm
        self.R = turn(-block.turns)
        measured = {o.line: o for o in block.measured}
        rows = [(m, li, ri) for m in models for li, ri in m.rows]
        counts = [len(m.rows) for m in models]
        self.first = dict(zip((m.id for m in models), np.concatenate([[0], np.cumsum(counts)[:-1]]).astype(int)))
        left, right = [measured[li] for _, li, _ in rows], [measured[ri] for _, _, ri in rows]
        self.obs = np.array([(a.x, a.y, b.x, b.y) for a, b in zip(left, right)], float).reshape(-1, 4)
        self.cov = np.zeros((len(rows), 4, 4))
        self.cov[:, :2, :2], self.cov[:, 2:, 2:] = covariances(left), covariances(right)
        self.side_camera = [np.array([block.photos[m.left].camera for m, _, _ in rows]),
                            np.array([block.photos[m.right].camera for m, _, _ in rows])]
        self.cols = np.concatenate([cu.group.columns()[0] for cu in cams.values()]).astype(np.int64)
        self.offset, k = {}, 0
        for name, cu in cams.items():
            self.offset[name] = k
            k += cu.group.size

    def rows(self, model) -> slice:
        return slice(self.first[model.id], self.first[model.id] + len(model.rows))

    def ideal(self, lam: np.ndarray, u: np.ndarray, rows: slice = slice(None)):
        """Ideal coordinates (n, 4) of the measurements lam (the stacked rows ``rows``), d ideal /
        d lam (n, 4, 4) and d ideal / d the cameras' unknowns (n, 4, len(cols))."""
        n = len(lam)
        ideal = np.zeros((n, 4))
        Gm = np.zeros((n, 4, 4))
        Gc = np.zeros((n, 4, len(self.cols)))
        for side in (0, 1):
            s = slice(2 * side, 2 * side + 2)
            cams = self.side_camera[side][rows]
            for name in np.unique(cams):
                idx = np.flatnonzero(cams == name)
                spec, cu = self.block.cameras[name], self.cams.get(name)
                values = cu.values(u) if cu else None
                # the inverse of the whole forward model: an additional-parameter set moves it too
                ray, _ = rays(self.kernels, spec, lam[idx, s], values,
                              model=lambda r, spec=spec, cu=cu, values=values: forward(self.kernels, spec, cu, r,
                                                                                        values, u)[:2])
                _, Jr, Jc, Ja = forward(self.kernels, spec, cu, ray, values, u)
                inv = self.F * self.R @ np.linalg.inv(Jr)
                ideal[idx, s] = self.F * ray @ self.R.T
                Gm[idx, s, s] = inv
                if cu:
                    k = self.offset[name]
                    Gc[idx, s, k:k + cu.group.size] = -inv @ camera_columns(cu, Jc, Ja)
        return ideal, Gm, Gc
