"""External reliability: what an undetected error of the size of an observation's minimal
detectable bias (runtime/quality/reliability.py, mdb) does to the adjusted unknowns.

For an error nabla in measurement j of condition group g the unknowns move by
du = X_g A_g e_j nabla, X_g = -(M^-1)[unknowns, correlates of g] of the bordered system
(runtime/solve/gauss_helmert.py influence: one solve per condition row, with the solve's
own factorisation). Reported per image coordinate: the largest shift of any ground point
and the shift of the projection centre of the observation's photo [m]. The shifts are
first order, at the adjusted solution.

Where it is computed: the developed method (its Solution keeps the engine and the last
linearisation), the rigorous method (Adjusted.solved: a batch per model,
one group over all the model's measurements, whose A carries the path through the re-solved
relative orientation; the MDB from its redundancy numbers, runtime/methods/rigorous.py
image_corrections) and the bundle (Adjusted.solved: its system as last factored, with every group
it adjusted, GNSS and IMU included, in the frame it adjusted in: the ideal frame of a camera
turned a quarter turn, the local frame of a block with a crs). With self-calibration their
measurements are the cameras' own (px or mm, as read; the bundle's in one batch per camera):
the error is then MDB-sized in the measurement's unit, DELTA0 sigma_j / sqrt(r_j) with the
measurement's own sigma and redundancy number, and the reported MDB is its length in the ideal
image, |G e_j| MDB_j (G = d ideal / d measured at the solution, the factor of the reported
residuals). The developed method holds its relative orientations exact (computed from the same
measurements beforehand, or re-solved from them with a self-calibration): an error's effect
through them is not in its engine, so its shifts are those of its own model. Other methods
have no corrections of the image coordinates (classical, polynomial) or keep no engine: the
columns stay empty and report.json says why. Each solve costs in proportion to the size of
the bordered system, so at most EXTERNAL_BUDGET / size condition rows (at least
EXTERNAL_MIN_ROWS) are solved for: the image points with the largest minimal detectable
biases first (the weakest: the others hide smaller errors). A block of the paper's size is
covered whole.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..kernels.evaluate import Kernels
from ..solve.gauss_helmert import GaussHelmert, influence, inverse_columns
from .reliability import ALPHA0, BETA0, DELTA0, MAX_LISTED, MIN_REDUNDANCY, mdb

#: Solves x size of the bordered system spent on external reliability (one solve per condition row):
#: about 10 s of the point elimination's solve; beyond it only the weakest image points.
EXTERNAL_BUDGET = 50_000_000
EXTERNAL_MIN_ROWS = 200
GROUP_CHUNK = 256   # condition groups solved for at a time


@dataclass
class External:
    """Per residual (the order of Adjusted.residuals), per coordinate x, y: the MDB [mm] and the
    largest shift of a ground point and of the photo's centre it causes [m]; NaN where not computed."""
    mdb_mm: np.ndarray          # (n, 2)
    point_m: np.ndarray         # (n, 2)
    point_id: list[list[str]]   # the point that moves most, per coordinate
    centre_m: np.ndarray        # (n, 2)
    available: bool
    note: str
    engine: object = None       # the _Engine it was computed with (runtime/quality/covariances.py reuses it)


@dataclass
class _Engine:
    gh: GaussHelmert
    batches: list
    batch: np.ndarray           # per residual: the batch of its condition group
    group: np.ndarray           # per residual: its condition group in that batch
    component: np.ndarray       # per residual (n, 2): its x, y among the group's measurements
    point_cols: dict[str, int]
    centre_cols: dict[str, int]
    swap: bool = False          # the engine's x, y are the residual's y, x (a quarter-turned ideal frame)
    # self-calibration: the measurements are the cameras' own (px or mm, as read). Per residual
    # d ideal / d measured (n, 2, 2) and the measurements' own redundancy numbers (n, 2); None:
    # the engine's measurements are the ideal image coordinates the residuals report
    factor: np.ndarray | None = None
    redundancy: np.ndarray | None = None
    sigma: np.ndarray | None = None   # the corrections' own sigmas where they are not sqrt(r) sigma_j

    def mdb(self) -> tuple[np.ndarray, np.ndarray]:
        """Self-calibration: the minimal detectable biases of the engine's measurements (n, 2, in
        their own units), DELTA0 sigma_j / sqrt(r_j) (DELTA0 sigma_e,j / r_j where the corrections'
        sigmas are given, the rigorous method's), and the same errors as reported (ideal mm):
        their length in the ideal image, |G e_j| MDB_j (G = factor). Both in the measurements'
        axes, which are the reported residuals' (the camera's own)."""
        n = len(self.group)
        own = np.full((n, 2), np.nan)
        for b in np.unique(self.batch):
            at = np.flatnonzero(self.batch == b)
            var = np.take_along_axis(np.diagonal(self.batches[b].S[self.group[at]], axis1=1, axis2=2),
                                     self.component[at], axis=1)
            r = self.redundancy[at]
            with np.errstate(divide="ignore", invalid="ignore"):
                m = DELTA0 * np.sqrt(var / r) if self.sigma is None else DELTA0 * self.sigma[at] / r
                own[at] = np.where(r >= MIN_REDUNDANCY, m, np.nan)
        return own, np.linalg.norm(self.factor, axis=1) * own


def _developed(res) -> _Engine | None:
    sol = res.adjusted.details
    if not all(hasattr(sol, a) for a in ("gh", "batches", "point_rows", "layout")):
        return None
    group, comp, k = [], [], 0
    rs = res.adjusted.residuals
    for m in res.models:
        rows = sol.point_rows[m.id]
        for i, pt in enumerate(m.points):
            for side, photo in ((0, m.left), (1, m.right)):
                if k >= len(rs) or (rs[k].photo, rs[k].point, rs[k].model) != (photo, pt, m.id):
                    return None
                group.append(rows.start + i)
                comp.append((2 * side, 2 * side + 1))
                k += 1
    if k != len(rs):
        return None
    lay = sol.layout
    group, comp = np.array(group, dtype=np.int64), np.array(comp, dtype=np.int64)
    eng = _Engine(sol.gh, sol.batches, np.zeros(len(group), dtype=np.int64), group, comp, dict(lay.point_col),
                  dict(lay.photo_col), swap=res.block.turns % 2 == 1)
    if getattr(sol, "cams", None):
        # the conditions' measurements are the cameras' (developed.CalibratedModelConditions), G_lambda
        # their d ideal / d measured at the last linearisation (block diagonal by side), sol.qvv the
        # cofactors of their corrections
        G, b0 = sol.conditions.G_lambda, sol.batches[0]
        if G is None or not getattr(sol, "qvv", None):
            return None
        qvv = np.zeros((b0.n, 4))
        for m in res.models:
            qvv[sol.point_rows[m.id]] = sol.qvv[m.id]
        S = np.diagonal(b0.S, axis1=1, axis2=2)
        eng.factor = G[group[:, None, None], comp[:, :, None], comp[:, None, :]]
        eng.redundancy = np.clip(np.take_along_axis(qvv[group] / S[group], comp, axis=1), 0.0, 1.0)
        eng.swap = False   # the residuals are reported in the camera's own axes, as measured
    return eng


def local_frame(res) -> bool:
    """True when the block was adjusted in a local Cartesian frame and its results turned into
    the map grid afterwards (runtime/io/local_frame.py): the engine's unknowns are the local
    ones, kept in adj.local."""
    return getattr(res.adjusted, "local", None) is not None


def _solved(res) -> _Engine | None:
    """The bundle's or the rigorous method's system as last factored (Adjusted.solved: the bundle's
    image batch's rows are the residuals, or with self-calibration each residual's batch and row are
    given, as the rigorous method's model and component), with its GNSS, IMU, distance and control
    rows, in the frame it adjusted in (ideal, local)."""
    s = res.adjusted.solved
    if s is None:
        return None
    n = len(res.adjusted.residuals)
    comp = np.tile(np.array([0, 1], dtype=np.int64), (n, 1)) if s.component is None else s.component
    if s.batch is None:
        if s.batches[s.image_batch].n != n:
            return None
        return _Engine(s.gh, s.batches, np.full(n, s.image_batch, dtype=np.int64), np.arange(n), comp,
                       s.point_cols, s.centre_cols, swap=res.block.turns % 2 == 1)
    if len(s.batch) != n:
        return None
    if s.factor is None:   # the measurements are the ideal image coordinates the residuals report
        return _Engine(s.gh, s.batches, np.asarray(s.batch, dtype=np.int64), np.asarray(s.row, dtype=np.int64),
                       comp, s.point_cols, s.centre_cols, swap=res.block.turns % 2 == 1)
    return _Engine(s.gh, s.batches, np.asarray(s.batch, dtype=np.int64), np.asarray(s.row, dtype=np.int64), comp,
                   s.point_cols, s.centre_cols, factor=s.factor, redundancy=s.redundancy, sigma=s.sigma)


def engine_of(res, kernels) -> _Engine | None:
    if res.method == "developed":
        return _developed(res)
    if res.method in ("bundle", "rigorous"):
        return _solved(res)
    return None


def external(res, kernels) -> External:
    rs = res.adjusted.residuals
    n = len(rs)
    m = np.array([mdb(r) for r in rs]).reshape(n, 2)
    point = np.full((n, 2), np.nan)
    centre = np.full((n, 2), np.nan)
    who = [["", ""] for _ in range(n)]
    eng = engine_of(res, kernels) if n else None
    if eng is None:
        if res.method in ("classical", "polynomial"):
            why = f"the {res.method} method has no corrections of the image coordinates"
        else:
            why = f"not computed: this {res.method} adjustment keeps no engine to propagate an error through"
        return External(m, point, who, centre, False, why)
    if eng.factor is not None:
        # self-calibration: the error is MDB-sized in the measurement's own unit; reported in ideal mm
        m_eng, m = eng.mdb()
    else:
        # the engine's measurement order: a quarter-turned block reports x and y swapped (pipeline.camera_frame)
        m_eng = m[:, ::-1] if eng.swap else m
    finite = np.isfinite(m_eng)
    # the weakest first, by the reported (ideal mm) MDB: comparable across cameras of other units
    order = np.argsort(-np.where(np.isfinite(m), m, -np.inf).max(axis=1), kind="stable")
    chosen = [i for i in order if finite[i].any()]
    size = eng.gh.n_cond + eng.gh.n_unknown
    limit = max(EXTERNAL_MIN_ROWS, EXTERNAL_BUDGET // size)
    of_group: dict[tuple[int, int], list[int]] = {}   # the residuals of each group solved for, weakest first
    rows = 0
    for i in chosen:
        key = (int(eng.batch[i]), int(eng.group[i]))
        if key not in of_group:
            k_rows = eng.batches[key[0]].k
            if rows + k_rows > limit:
                break
            rows += k_rows
        of_group.setdefault(key, []).append(i)
    done = sum(len(v) for v in of_group.values())
    limited = done < len(chosen)
    names = sorted(eng.point_cols)
    pcols = np.array([eng.point_cols[p] + k for p in names for k in range(3)], dtype=np.int64)
    photos = sorted(eng.centre_cols)
    ccols = np.array([eng.centre_cols[p] + k for p in photos for k in range(3)], dtype=np.int64)
    photo_at = {p: i for i, p in enumerate(photos)}
    np_ = len(pcols)
    for bi in sorted({b for b, _ in of_group}):
        A = eng.batches[bi].A
        groups = np.array(sorted(g for b, g in of_group if b == bi), dtype=np.int64)
        # a chunk of groups at a time: their columns of the inverse are (chunk, k, unknowns) and
        # are reduced to the two largest shifts at once
        for s in range(0, len(groups), GROUP_CHUNK):
            part = groups[s:s + GROUP_CHUNK]
            X = _influence(eng, bi, part, np.concatenate([pcols, ccols]))
            for g, Xg in zip(part.tolist(), X):
                for i in of_group[(bi, g)]:
                    for c in range(2):
                        if not finite[i, c]:
                            continue
                        du = Xg.T @ A[g][:, eng.component[i, c]] * m_eng[i, c]
                        d = np.linalg.norm(du[:np_].reshape(-1, 3), axis=1)
                        out = 1 - c if eng.swap else c
                        point[i, out] = float(d.max())
                        who[i][out] = names[int(d.argmax())]
                        ph = photo_at.get(rs[i].photo)
                        if ph is not None:
                            centre[i, out] = float(np.linalg.norm(du[np_ + 3 * ph:np_ + 3 * ph + 3]))
    note = ("first-order effect of an error of the size of the MDB on the adjusted unknowns"
            + ("; the MDB in the measurement's own unit (self-calibration), reported in ideal mm"
               if eng.factor is not None else "")
            + ("; the relative orientations held exact, as the method holds them (an error's effect through "
               "them left out)" if res.method == "developed" else "")
            + (f"; computed for the {done} image rows with the largest MDBs only (a budget of "
               f"{EXTERNAL_BUDGET:.0e} solves x size of the system)" if limited else ""))
    return External(m, point, who, centre, True, note, eng)


#: Entries of the bordered inverse's columns held at once where the sparse QR solves them (it
#: factors once per solve of many columns): 160 MB.
COLUMN_ENTRIES = 20_000_000


def _influence(eng: _Engine, batch: int, groups: np.ndarray, cols: np.ndarray) -> np.ndarray:
    """gauss_helmert.influence; on the sparse QR (no point elimination, the rigorous method) as many
    columns a solve as COLUMN_ENTRIES allows, not influence's few."""
    gh = eng.gh
    if gh.schur is not None:
        return influence(gh, eng.batches, batch, groups, cols)
    b, nc = eng.batches[batch], gh.n_cond
    rows = (gh.offsets[batch] + groups[:, None] * b.k + np.arange(b.k)).ravel()
    chunk = max(32, COLUMN_ENTRIES // (nc + gh.n_unknown))
    out = np.concatenate([-X[nc + cols].T for _, X in inverse_columns(gh, eng.batches, rows, chunk)])
    return out.reshape(len(groups), b.k, len(cols))


def of(res) -> External:
    """The result's external reliability, computed once (output.files and report_json both ask)."""
    if getattr(res, "external", None) is None:
        res.external = external(res, getattr(res, "kernels", None) or Kernels())
    return res.external


def weakest(res, n: int | None = None) -> list[dict]:
    """Image coordinates by the largest shift of a ground point their MDB causes (worst first);
    without external reliability, by the MDB itself."""
    e = of(res)
    out = []
    for i, r in enumerate(res.adjusted.residuals):
        for c, coord in enumerate("xy"):
            if not np.isfinite(e.mdb_mm[i, c]):
                continue
            out.append({"photo": r.photo, "point": r.point, "model": r.model, "coordinate": coord,
                        "r": float(r.r[c]), "mdb_mm": float(e.mdb_mm[i, c]),
                        "ext_point_m": float(e.point_m[i, c]) if np.isfinite(e.point_m[i, c]) else None,
                        "moves_point": e.point_id[i][c],
                        "ext_centre_m": float(e.centre_m[i, c]) if np.isfinite(e.centre_m[i, c]) else None})
    by = "ext_point_m" if e.available else "mdb_mm"
    out.sort(key=lambda t: (t[by] is None, -(t[by] or 0.0)))
    return out if n is None else out[:n]


def report(res) -> dict:
    """report.json reliability.external."""
    e = of(res)
    m = e.mdb_mm[np.isfinite(e.mdb_mm)]
    p = e.point_m[np.isfinite(e.point_m)]
    return {"alpha0": ALPHA0, "beta0": BETA0, "delta0": DELTA0, "available": e.available, "note": e.note,
            "mdb_mm": {"min": float(m.min()), "median": float(np.median(m)), "max": float(m.max())} if len(m) else None,
            "redundancy_numbers": any(r.r is not None for r in res.adjusted.residuals),
            "unchecked": int(sum(np.sum(np.asarray(r.r) < MIN_REDUNDANCY) for r in res.adjusted.residuals
                                 if r.r is not None)),
            "ext_point_m": {"median": float(np.median(p)), "max": float(p.max())} if len(p) else None,
            "weakest": weakest(res, MAX_LISTED)}


def report_md(rep: dict) -> list[str]:
    """report.md's lines on internal and external reliability, from report()'s dictionary."""
    if not rep["redundancy_numbers"]:
        return [f"- minimal detectable bias and external reliability: none, this method gives no redundancy numbers "
                "of the image coordinates"]
    L = [f"- minimal detectable bias (Baarda; alpha0 = {rep['alpha0']}, power beta0 = {rep['beta0']}, "
         f"delta0 = {rep['delta0']:.2f}; MDB = delta0 sigma / sqrt(r))"
         + (f": {rep['mdb_mm']['min'] * 1000:.1f} to {rep['mdb_mm']['max'] * 1000:.1f} um, median "
            f"{rep['mdb_mm']['median'] * 1000:.1f} um" if rep["mdb_mm"] else ": no observation is checked")
         + (f"; {rep['unchecked']} image coordinates unchecked (r < {MIN_REDUNDANCY:g}: any error there is absorbed)"
            if rep["unchecked"] else "")]
    if rep["ext_point_m"]:
        L.append(f"- external reliability ({rep['note']}): the largest shift of a ground point "
                 f"{rep['ext_point_m']['max']:.3f} m, "
                 f"median over the observations {rep['ext_point_m']['median']:.3f} m")
    else:
        L.append(f"- external reliability: {rep['note']}")
    w = [t for t in rep["weakest"] if t["ext_point_m"] is not None] or rep["weakest"]
    if w:
        L += ["", f"The weakest observations (an error of their MDB would go undetected and move the block most; "
                  f"at most {MAX_LISTED}):", "",
              "| photo | point | model | coordinate | r | MDB [um] | largest point shift [m] | point moved | "
              "photo centre shift [m] |", "|---|---|---|---|---|---|---|---|---|"]
        L += [f"| {t['photo']} | {t['point']} | {t['model']} | {t['coordinate']} | {t['r']:.3f} | "
              f"{t['mdb_mm'] * 1000:.1f} | {_f(t['ext_point_m'])} | {t['moves_point']} | {_f(t['ext_centre_m'])} |"
              for t in w[:MAX_LISTED]]
        L.append("")
    return L


def _f(v) -> str:
    return "" if v is None else f"{v:.3f}"
