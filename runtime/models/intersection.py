"""Starting values for what the models do not reach: points by forward intersection, photos
by space resection, alternating until nothing more can be placed.

The models (runtime/models/start.py) place the photos they join and the points measured in
them. A point seen on two photos that share no model (a photo of the neighbouring strip, a
photo two stations on) and a photo in no model (a single photo beside a strip) get their
starting values here: a point from the rays of the photos already placed, a photo from
the points already placed, each newly placed one making more of the others placeable. What
cannot be placed is returned with the reason, for the report.

Conventions (derive/rotation.py, derive/collinearity.py): the ray of an image point (x, y),
reduced to the principal point, is M @ (x, y, -f) in the ground frame; the camera looks
down its -z axis.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from ..errors import AdjustmentError

MIN_RESECTION = 4           # points with starting values a resection needs
MIN_ANGLE = np.radians(1.0)  # rays meeting at less than this give no usable intersection
MIN_SLOPE = 0.05            # a single ray this close to the vertical (tan) does not fix a height from X, Y


def _linear_start(xy: np.ndarray, Q: np.ndarray, f: float):
    """R = M^T and t = -R S (Q reduced to its centroid) from d_i x (R Q_i + t) = 0: two
    independent rows a point, so at least 6 points not in a plane."""
    d = np.column_stack([xy, np.full(len(xy), -f)])
    rows = []
    for di, Xi in zip(d, Q):
        cx = np.array([[0, -di[2], di[1]], [di[2], 0, -di[0]], [-di[1], di[0], 0]])
        rows.append(cx @ np.hstack([np.kron(np.eye(3), Xi[None, :]), np.eye(3)]))
    _, _, Vt = np.linalg.svd(np.vstack(rows))
    R, t = Vt[-1][:9].reshape(3, 3), Vt[-1][9:]
    U, s, Wt = np.linalg.svd(R)
    R, t = U @ Wt, t / s.mean()
    if np.linalg.det(R) < 0:
        R, t = -R, -t
    if np.mean((Q @ R.T + t)[:, 2]) > 0:  # the points must be in front of the camera (w < 0: below it)
        R, t = np.diag([-1.0, -1.0, 1.0]) @ R, np.diag([-1.0, -1.0, 1.0]) @ t
    return -R.T @ t, R.T


def _vertical_start(xy: np.ndarray, Q: np.ndarray, f: float):
    """A near-vertical photo: ground X, Y = S_xy + (h / f) R_z(kappa) (x, y), a plane
    similarity from two points on; what the linear start cannot do on flat terrain."""
    a = xy - xy.mean(0)
    b = Q[:, :2] - Q[:, :2].mean(0)
    za, zb = a[:, 0] + 1j * a[:, 1], b[:, 0] + 1j * b[:, 1]
    sr = np.vdot(za, zb) / np.vdot(za, za).real  # scale * exp(i kappa), least squares
    kappa, scale = np.angle(sr), abs(sr)
    c, s = np.cos(kappa), np.sin(kappa)
    M = np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])
    shift = (Q[:, 0].mean() + 1j * Q[:, 1].mean()) - sr * (xy[:, 0].mean() + 1j * xy[:, 1].mean())
    centre = np.array([shift.real, shift.imag, Q[:, 2].mean() + scale * f])
    return centre, M


def _rms(xy, P, S, a, f, angles, kernels) -> float:
    (pred,) = kernels.values(f"collinearity_{angles}", P_G=P, P_S=S, angles=a, interior=np.array([f, 0.0, 0.0]))
    return float(np.sqrt(np.mean((xy - pred) ** 2)))


def resection(xy: np.ndarray, P: np.ndarray, f: float, angles: str, kernels, iterations: int = 30):
    """Exterior orientation (centre, angles) of a photo from image points xy (n, 2) [mm,
    reduced to the principal point] of ground points P (n, 3): Gauss-Newton on
    collinearity from the better of two starts, the linear one (6 points and more) and a
    vertical photo's plane similarity. Raises AdjustmentError when neither converges in
    front of the camera."""
    n = len(xy)
    if n < MIN_RESECTION:
        raise AdjustmentError(f"space resection needs at least {MIN_RESECTION} points with starting values, got {n}")
    c = P.mean(0)
    Q = P - c
    starts = [_vertical_start(xy, Q, f)]
    if n >= 6:
        starts.insert(0, _linear_start(xy, Q, f))
    best = None
    for S, M in starts:
        (a,) = kernels.values(f"angles_from_rotation_{angles}", M=M[None])
        S, a = S + c, a[0]
        rms = _rms(xy, P, S, a, f, angles, kernels)
        for _ in range(iterations):
            args = dict(P_G=P, P_S=S, angles=a, interior=np.array([f, 0.0, 0.0]))
            (pred,), (J,) = kernels.evaluate(f"collinearity_{angles}", (("xy", ("P_S", "angles")),), **args)
            step, *_ = np.linalg.lstsq(J.reshape(-1, 6), (xy - pred).ravel(), rcond=None)
            for _ in range(20):  # halved until the reprojection error does not grow
                new = _rms(xy, P, S + step[:3], a + step[3:], f, angles, kernels)
                if np.isfinite(new) and new <= rms * (1 + 1e-12) + 1e-15:
                    break
                step = step / 2
            else:
                break
            S, a, rms = S + step[:3], a + step[3:], new
            if np.abs(step).max() < 1e-10:
                break
        (Mt,) = kernels.values(f"rotation_{angles}", angles=a[None])
        in_front = bool(np.all(((P - S) @ Mt[0])[:, 2] < 0))
        if in_front and np.isfinite(rms) and (best is None or rms < best[0]):
            best = (rms, S, a)
    if best is None:
        raise AdjustmentError("the space resection found no orientation with the points in front of the camera")
    return best[1], best[2]


def intersect(S: np.ndarray, D: np.ndarray):
    """The point nearest (least squares) to the rays S_i + lambda D_i, (n, 3) each, and the
    smallest eigenvalue of sum (I - u u^T) (u = D / |D|): 1 - cos of the angle between two
    rays, 0 for parallel ones."""
    u = D / np.linalg.norm(D, axis=1, keepdims=True)
    N = np.eye(3) * len(u) - u.T @ u
    rhs = (S - u * np.sum(u * S, axis=1, keepdims=True)).sum(0)
    return np.linalg.solve(N, rhs), float(np.linalg.eigvalsh(N)[0])


@dataclass
class Excluded:
    """An image observation the bundle does not use, and why."""

    photo: str
    point: str
    model: str
    line: int
    reason: str


@dataclass
class Placement:
    """Starting values of every photo and point that could be placed, what was left out,
    and how each new one came (for the log)."""

    centres: dict[str, np.ndarray]
    angles: dict[str, np.ndarray]
    points: dict[str, np.ndarray]
    used: list = field(default_factory=list)       # the image observations the bundle takes
    excluded: list[Excluded] = field(default_factory=list)
    resected: list[str] = field(default_factory=list)
    intersected: list[str] = field(default_factory=list)
    warnings: list[str] = field(default_factory=list)


def _single_ray(S, D, g):
    """A control point on one ray: where the ray meets its given height, or passes its
    given X, Y; None where that is undetermined (a ray too near the vertical for X, Y)."""
    x, y, z = g.xyz
    if x is None:
        return None if abs(D[2]) < 1e-12 else S + D * (z - S[2]) / D[2]
    h = D[:2] @ D[:2]
    if h < (MIN_SLOPE * D[2]) ** 2:
        return None
    return S + D * (D[:2] @ (np.array([x, y]) - S[:2])) / h


def place(observations, f: float, x0: float, y0: float, centres: dict, rotations: dict, points: dict,
          control: dict, angles: str, kernels) -> Placement:
    """observations: ImageObs rows (x, y in the ideal camera's mm, not reduced); centres,
    rotations (M): the photos the models place; points: the points with starting values
    (model points, control); control: {point: GroundPoint}, every given coordinate.
    Returns the placement of everything reachable and the observations used: those of a
    placed photo on a placed point that is on two placed photos at least, or is control."""
    centres = dict(centres)
    rot = dict(rotations)
    points = dict(points)
    photo_angles: dict[str, np.ndarray] = {}
    have = sorted(rot)
    if have:
        (a,), _ = kernels.evaluate_segments(f"angles_from_rotation_{angles}", (), np.ones(len(have), dtype=np.int64),
                                            M=np.stack([rot[ph] for ph in have]))
        photo_angles = dict(zip(have, a))

    def xy(o):
        return (o.x - x0, o.y - y0)

    of_photo: dict[str, list] = {}
    of_point: dict[str, list] = {}
    for o in observations:
        of_photo.setdefault(o.photo, []).append(o)
        of_point.setdefault(o.point, []).append(o)
    out = Placement(centres, photo_angles, points)
    failed: dict[str, str] = {}     # photo -> why its resection failed (tried again when more points come)
    weak: dict[str, str] = {}       # point -> why its rays do not place it
    while True:
        changed = False
        for p in sorted(set(of_point) - set(points)):
            rays = [o for o in of_point[p] if o.photo in centres]
            photos = {o.photo for o in rays}
            if not photos or (len(photos) < 2 and p not in control):
                continue
            S = np.array([centres[o.photo] for o in rays])
            D = np.array([rot[o.photo] @ np.append(xy(o), -f) for o in rays])
            if len(photos) >= 2:
                X, small = intersect(S, D)
                if small < 1 - np.cos(MIN_ANGLE):
                    weak[p] = f"its rays from photos {', '.join(sorted(photos))} meet at less than 1 degree"
                    continue
            else:
                X = _single_ray(S[0], D[0], control[p])
                if X is None:
                    weak[p] = (f"planimetric control on one ray only (photo {rays[0].photo}), too near the vertical "
                               "to give its height")
                    continue
            if np.any(np.sum((X - S) * D, axis=1) <= 0):
                weak[p] = f"its rays from photos {', '.join(sorted(photos))} meet behind a camera"
                continue
            points[p] = X
            weak.pop(p, None)
            out.intersected.append(p)
            changed = True
        for ph in sorted(set(of_photo) - set(centres)):
            mine = [o for o in of_photo[ph] if o.point in points]
            if len(mine) < MIN_RESECTION or failed.get(ph) == len(mine):
                continue
            try:
                centres[ph], photo_angles[ph] = resection(np.array([xy(o) for o in mine]),
                                                          np.array([points[o.point] for o in mine]), f, angles,
                                                          kernels)
            except (AdjustmentError, np.linalg.LinAlgError):
                failed[ph] = len(mine)
                continue
            (M,) = kernels.values(f"rotation_{angles}", angles=photo_angles[ph][None])
            rot[ph] = M[0]
            out.resected.append(ph)
            changed = True
        if not changed:
            break
    on_photos: dict[str, set] = {}   # each point's placed photos, in one pass
    for o in observations:
        if o.photo in centres:
            on_photos.setdefault(o.point, set()).add(o.photo)
    for ph in sorted(set(of_photo) - set(centres)):
        n = sum(o.point in points for o in of_photo[ph])
        why = (f"the space resection failed on its {n} points with starting values" if ph in failed else
               f"it is in no model and sees only {n} points with starting values (a space resection needs "
               f"{MIN_RESECTION})")
        out.warnings.append(f"photo '{ph}': {why}; left out of the bundle")
        for o in of_photo[ph]:
            out.excluded.append(Excluded(o.photo, o.point, o.model or "", o.line, f"photo '{ph}': {why}"))
    for o in observations:
        if o.photo not in centres:
            continue
        p = o.point
        if p in points and (len(on_photos[p]) >= 2 or p in control):  # o's photo is placed: p in on_photos
            out.used.append(o)
            continue
        everywhere = {q.photo for q in of_point[p]}
        if p in weak:
            why = weak[p]
        elif len(everywhere) < 2:
            why = f"point '{p}' is seen on this photo only"
        else:
            why = (f"point '{p}' has no other ray: its other photos ({', '.join(sorted(everywhere - {o.photo}))}) "
                   "are not placed")
        out.excluded.append(Excluded(o.photo, o.point, o.model or "", o.line, why))
    return out
