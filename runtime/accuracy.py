"""The rigorous accuracy estimate: cofactors of the unknowns and of the corrections.

From the inverse of the bordered normal matrix (runtime/linalg.py): its lower-right block
is -Q_uu, the cofactor matrix of the unknowns (their covariance for sigma0 = 1), and its
upper-left block is Q_KK, so that the cofactors of the image corrections are
Q_vv = S alpha^T Q_KK alpha S. Only the blocks asked for are kept: the 3x3 block of a
point or a projection centre, the 7x7 block of a model's elements; the full correlation
matrix only for small problems (or on request). Standard deviations are a posteriori:
sigma = sigma0 * sqrt(cofactor).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .developed import Solution
from .models import StereoModel, model_points

FULL_CORRELATION_LIMIT = 1500  # unknowns


@dataclass
class Accuracy:
    point_cov: dict[str, np.ndarray]    # 3x3, m^2, internal frame
    photo_cov: dict[str, np.ndarray]    # 3x3
    model_cov: dict[str, np.ndarray]    # 7x7: X_H, Y_H, Z_H, angles, t
    qvv: dict[str, np.ndarray]          # per model (n, 4): cofactor diagonal of the image corrections
    correlation: np.ndarray | None      # of all unknowns, when small
    labels: list[str]


def unknown_labels(sol: Solution, angle_names: tuple[str, str, str]) -> list[str]:
    labels = [""] * sol.layout.n_unknown
    for p, c in sol.layout.photo_col.items():
        for k, a in enumerate("XYZ"):
            labels[c + k] = f"photo {p} {a}_S"
    for m, c in sol.layout.model_col.items():
        for k, a in enumerate(angle_names + ("t",)):
            labels[c + k] = f"model {m} {a}"
    for p, c in sol.layout.point_col.items():
        for k, a in enumerate("XYZ"):
            labels[c + k] = f"point {p} {a}"
    return labels


def estimate(sol: Solution, models: list[StereoModel], kernels, f: float, angle_names, full: bool | None = None):
    lay = sol.layout
    nc = lay.n_cond
    s2 = sol.sigma0**2 if np.isfinite(sol.sigma0) else 1.0
    want_full = lay.n_unknown <= FULL_CORRELATION_LIMIT if full is None else full
    groups = {("point", p): [c, c + 1, c + 2] for p, c in lay.point_col.items()}
    groups.update({("photo", p): [c, c + 1, c + 2] for p, c in lay.photo_col.items()})
    for m in models:
        pc, mc = lay.photo_col[m.left], lay.model_col[m.id]
        groups[("model", m.id)] = [pc, pc + 1, pc + 2, mc, mc + 1, mc + 2, mc + 3]
    owner = {}
    for key, cols in groups.items():
        for c in cols:
            owner.setdefault(c, []).append(key)
    blocks = {key: np.zeros((len(cols), len(cols))) for key, cols in groups.items()}
    full_q = np.zeros((lay.n_unknown, lay.n_unknown)) if want_full else None
    # One pass over the inverse: the unknowns' columns (Q_uu) and the model points'
    # condition rows (Q_KK), a chunk of columns at a time.
    cond_rows = {m.id: np.arange(lay.model_rows[m.id], lay.model_rows[m.id] + 3 * len(m.points)) for m in models}
    qkk = {m.id: np.zeros((len(m.points), 3, 3)) for m in models}
    row_owner = {int(r): (m.id, *divmod(int(r) - lay.model_rows[m.id], 3)) for m in models for r in cond_rows[m.id]}
    wanted = np.concatenate([nc + np.arange(lay.n_unknown)] + list(cond_rows.values()))
    for idx, X in sol.kkt.inverse_columns(wanted):
        for j, col in enumerate(idx):
            col = int(col)
            if col >= nc:
                c = col - nc
                Xu = -X[nc:, j]   # column c of Q_uu
                for key in owner.get(c, []):
                    g = groups[key]
                    blocks[key][:, g.index(c)] = Xu[g]
                if full_q is not None:
                    full_q[:, c] = Xu
            else:
                mid, i, a = row_owner[col]
                r0 = lay.model_rows[mid] + 3 * i
                qkk[mid][i, :, a] = X[r0:r0 + 3, j]
    qvv = {}
    for m in models:
        _, alpha = model_points(m, sol.lam[m.id], f, kernels)
        SA = np.einsum("nij,nkj->nik", m.cov, alpha)                 # S alpha^T  (n, 4, 3)
        qvv[m.id] = np.einsum("nik,nkl,nil->ni", SA, qkk[m.id], SA)  # diagonal of S a^T Qkk a S
    corr = None
    if full_q is not None:
        d = np.sqrt(np.maximum(np.diag(full_q), 1e-300))
        corr = full_q / np.outer(d, d)
    cov = {k: s2 * b for k, b in blocks.items()}
    return Accuracy({k[1]: v for k, v in cov.items() if k[0] == "point"},
                    {k[1]: v for k, v in cov.items() if k[0] == "photo"},
                    {k[1]: v for k, v in cov.items() if k[0] == "model"},
                    qvv, corr, unknown_labels(sol, angle_names))
