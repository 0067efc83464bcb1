"""Every photo's exterior orientation from the models it belongs to: the independent-model
methods estimate each model's rotation M0 (eq 19), the photos' rotations follow from the
models' relative orientation."""

from __future__ import annotations

import numpy as np

from .result import PhotoOrientation


def exterior_from_models(block, models, model_angles, centres, centre_cov, kernels,
                         right_rotations=None) -> dict[str, PhotoOrientation]:
    """Each photo's rotation from every model it is in: M = M0 (left photo) or M0 M_R (right);
    M_R from the models' relative orientation unless given per model."""
    angles = block.options.angles
    est: dict[str, dict[str, np.ndarray]] = {}
    if models:
        # every model's M0 in one call, then every photo's rotation (left M0, right M0 M_R) in
        # another, not three kernel calls a model
        one = np.ones(len(models), dtype=np.int64)
        (M0,), _ = kernels.evaluate_segments(f"rotation_{angles}", (), one,
                                             angles=np.array([model_angles[m.id] for m in models], dtype=float))
        MR = np.stack([right_rotations[m.id] if right_rotations else m.ro.M_right for m in models])
        M = np.stack([M0, M0 @ MR], axis=1).reshape(-1, 3, 3)  # (left, right) of each model in turn
        (a,), _ = kernels.evaluate_segments(f"angles_from_rotation_{angles}", (), np.ones(len(M), dtype=np.int64), M=M)
        for i, m in enumerate(models):
            est.setdefault(m.left, {})[m.id] = a[2 * i]
            est.setdefault(m.right, {})[m.id] = a[2 * i + 1]
    out = {}
    for p, centre in centres.items():
        e = est[p]
        vals = list(e.values())
        A = np.array(vals)
        # the largest difference of two models' angles for the photo, each wrapped to (-pi, pi]
        diff = float(np.abs(np.angle(np.exp(1j * (A[:, None] - A[None, :])))).max())
        out[p] = PhotoOrientation(p, centre, centre_cov[p], vals[0], e, diff)
    return out
