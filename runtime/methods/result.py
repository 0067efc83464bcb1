"""What every adjustment method returns, in one shape, so that the reports and the
experiment treat the methods alike. Coordinates in the internal (east, north, up) frame;
covariances a posteriori (sigma0^2 times the cofactors)."""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass, field

import numpy as np

from ..solve.iteration import Iteration


@dataclass
class PhotoOrientation:
    photo: str
    centre: np.ndarray                # internal frame [m]
    centre_cov: np.ndarray
    angles: np.ndarray                # in the block's system, w.r.t. the internal frame
    estimates: dict[str, np.ndarray] = field(default_factory=dict)  # per model, for IM methods
    discrepancy: float = 0.0          # largest difference between the estimates [rad]
    angles_sigma: np.ndarray | None = None


@dataclass
class ModelElements:
    """The seven elements of eq 19 and their sigmas."""

    values: np.ndarray    # X_H, Y_H, Z_H (internal frame), three angles, t
    sigmas: np.ndarray


@dataclass
class Residual:
    photo: str
    point: str
    model: str            # "" for a method without models
    v: np.ndarray         # (v_x, v_y) [mm]
    sigma_v: np.ndarray   # from the cofactors Q_vv, a priori [mm]
    r: np.ndarray | None = None   # redundancy numbers q_vv / q_ll of x and y (runtime/quality/reliability.py)
    scale: float = 1.0            # variance factor of the outlier test: 1 (Baarda's w), sigma0_hat (Pope's tau)

    @property
    def w(self) -> np.ndarray:
        """The outlier test's statistic, v / (scale sigma_v); NaN where an observation has no redundancy."""
        with np.errstate(divide="ignore", invalid="ignore"):
            return np.where(self.sigma_v > 1e-9, self.v / (self.scale * self.sigma_v), np.nan)


class Residuals(Sequence):
    """Adjusted.residuals of a method with many observations, from its arrays and its image
    observations (each with photo, point and model; one row of the arrays each): the records
    (one Residual each) are made when first read, once, so that the adjustment hands over
    its arrays (n, 2) without making ten thousand small objects the reports may never ask for."""

    def __init__(self, observations: Sequence, v: np.ndarray, sigma_v: np.ndarray, r: np.ndarray):
        self._args = (observations, v, sigma_v, r)
        self._n = len(observations)
        self._rows: list[Residual] | None = None

    def _all(self) -> list[Residual]:
        if self._rows is None:
            obs, v, sigma_v, r = self._args
            self._rows = list(map(Residual, [o.photo for o in obs], [o.point for o in obs],
                                  [o.model or "" for o in obs], list(v), list(sigma_v), list(r)))
        return self._rows

    def __len__(self) -> int:
        return self._n

    def __getitem__(self, i):
        return self._all()[i]

    def __iter__(self):
        return iter(self._all())


@dataclass
class Solved:
    """A method's system as last factored, for what propagates through it afterwards (external
    reliability, runtime/quality/external.py): its engine, the last linearisation, the batch of
    the image observations (one row per residual, x and y its measurements; with self-calibration
    the batch and row of each residual below) and the columns of the points and the projection
    centres (in the frame the method adjusted in)."""

    gh: object                    # runtime/solve/gauss_helmert.py GaussHelmert
    batches: list
    image_batch: int
    point_cols: dict[str, int]
    centre_cols: dict[str, int]
    # self-calibration (runtime/methods/calibration.py): the measurements are the cameras' own (px
    # or mm, as read), one image batch per camera part; per residual its batch and row there,
    # d ideal / d measured (n, 2, 2: what turns a correction into the reported ideal mm) and the
    # measurements' own redundancy numbers (n, 2). None: the residuals are image_batch's rows.
    batch: np.ndarray | None = None
    row: np.ndarray | None = None
    factor: np.ndarray | None = None
    redundancy: np.ndarray | None = None
    # per residual (n, 2): its x and y among its group's measurements; None: the group's first two
    # (the rigorous method's group is a whole model, four per point)
    component: np.ndarray | None = None
    # per residual (n, 2), self-calibration: the sigmas of the measurements' own corrections where
    # they are not sqrt(r) sigma (the rigorous method's); None: they are
    sigma: np.ndarray | None = None


@dataclass(kw_only=True)
class Adjusted:
    method: str
    points: dict[str, np.ndarray]
    point_cov: dict[str, np.ndarray]
    photos: dict[str, PhotoOrientation]
    models: dict[str, ModelElements]
    residuals: Sequence[Residual]      # a list, or Residuals
    sigma0: float
    redundancy: int
    n_conditions: int
    n_unknowns: int
    history: list[Iteration]          # per iteration, in stated units (runtime/solve/iteration.py)
    converged: bool
    omega: float = float("nan")       # v^T S^-1 v
    correlation: np.ndarray | None = None
    labels: list[str] = field(default_factory=list)
    sigma0_note: str = "a-posteriori unit-weight sigma divided by the a-priori one (dimensionless)"
    details: object = None            # the method's own solution object (e.g. developed.Solution)
    warnings: list[str] = field(default_factory=list)
    point_cofactor: dict[str, np.ndarray] = field(default_factory=dict)  # covariance / sigma0^2 (a priori)
    # "w": Baarda's w-test on the a-priori sigmas; "tau": Pope's tau-test on the residuals scaled
    # by sigma0_hat, for a method whose a-priori stochastic model is known to be incomplete
    outlier_test: str = "w"
    calibration: list = field(default_factory=list)   # runtime/methods/calibration.py Estimate, when estimated
    # with a crs: the solution in the local frame it was adjusted in, before its turn into the
    # grid (runtime/io/local_frame.py LocalSolution); None otherwise
    local: object = None
    solved: Solved | None = None       # the bundle's system as last factored
