"""The check points: the adjusted coordinates against the given ones, in the block's own
ground axes, with the predicted sigmas, and the RMS errors m_x, m_y, m_z of the paper's
table."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..io.block import to_input_axes

#: A check point's error beyond this many predicted sigmas is flagged.
CHECK_FLAG_SIGMAS = 4.0


@dataclass(frozen=True)
class CheckPoint:
    point_id: str
    d: np.ndarray        # adjusted minus given [m], the block's axes
    sigma: np.ndarray    # predicted sigmas [m] (NaN without a covariance)
    flag: bool           # an error beyond CHECK_FLAG_SIGMAS predicted sigmas


@dataclass(frozen=True)
class CheckPoints:
    points: list[CheckPoint]
    m: tuple[float, float, float] | None     # RMS error per axis [m]; None without check points
    m_z_over_H: float | None
    sigma: tuple[float | None, float | None, float | None]  # RMS of the predicted sigmas [m]

    @property
    def n(self) -> int:
        return len(self.points)

    @property
    def m_x(self) -> float | None:
        return None if self.m is None else self.m[0]

    @property
    def m_y(self) -> float | None:
        return None if self.m is None else self.m[1]

    @property
    def m_z(self) -> float | None:
        return None if self.m is None else self.m[2]

    @property
    def flagged(self) -> list[str]:
        return [r.point_id for r in self.points if r.flag]


def check_points(block, adj, H: float) -> CheckPoints:
    """The block's check points that the adjustment has, H the flying height [m]."""
    rows = []
    for pid, g in sorted(block.check().items()):
        if pid not in adj.points:
            continue
        d = to_input_axes(block.options.axes, adj.points[pid] - np.array(g.xyz))
        cov = adj.point_cov.get(pid)
        s = to_input_axes(block.options.axes, np.sqrt(np.diag(cov))) if cov is not None else np.full(3, np.nan)
        rows.append(CheckPoint(pid, d, s, bool(np.any(np.abs(d) > CHECK_FLAG_SIGMAS * s)) if cov is not None else False))
    if not rows:
        return CheckPoints(rows, None, None, (None, None, None))
    m = np.sqrt(np.mean(np.array([r.d for r in rows])**2, axis=0))
    sig = np.sqrt(np.mean(np.array([r.sigma for r in rows])**2, 0))
    return CheckPoints(rows, tuple(float(x) for x in m), float(m[2] / H),
                       tuple(float(v) if np.isfinite(v) else None for v in sig))
