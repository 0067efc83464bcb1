"""A secant step for an iteration that converges linearly: one-step Anderson acceleration
(Anderson 1965; Walker and Ni 2011, m = 1).

The developed method's Gauss-Newton iteration x -> g(x) converges linearly where its
conditions keep large correlates: the exact relative orientations of a long block gather
the image errors from model to model, and the second derivatives of the conditions,
weighted by those correlates, are what Gauss-Newton leaves out. The last two steps show
the slowest direction of the error: with f = g(x) - x,

    x_next = g_k - gamma (g_k - g_(k-1)),   gamma = df . f_k / df . df,   df = f_k - f_(k-1),

removes the part of f_k along df (for a linear map and an error along one eigenvector the
step lands on the fixed point; after a plain step of rate r, gamma = r / (r - 1)). The
fixed point is g's own, so the solution is the same; only the path to it is shorter.
gamma is fitted on the watched components (one unit: metres on the ground) and applied
to all of them.

The step is taken only once the iteration contracts (the watched step at most half the
one before, in its largest component) and for |gamma| <= 1; otherwise x_next = g_k, the
plain iteration."""

from __future__ import annotations

import numpy as np

#: The step is taken only where the watched step shrank by at least this factor ...
CONTRACTION = 0.5
#: ... and the extrapolation is at most this many times the last change of g.
GAMMA_MAX = 1.0


class Secant:
    """The iteration's last step, and the next point from it. watch: the indices of the flat
    state that gamma is fitted on."""

    def __init__(self, watch: np.ndarray):
        self.watch = watch
        self._prev: tuple[np.ndarray, np.ndarray] | None = None  # f and g of the step before
        self.gamma: float | None = None                           # of the last step taken, for the log

    def next(self, x: np.ndarray, g: np.ndarray) -> np.ndarray:
        """The next point after the iteration took x to g."""
        f = g - x
        prev, self._prev = self._prev, (f, g)
        self.gamma = None
        if prev is None:
            return g
        w = self.watch
        fw, pw = f[w], prev[0][w]
        if not np.abs(fw).max(initial=0.0) <= CONTRACTION * np.abs(pw).max(initial=0.0):
            return g
        df = fw - pw
        dd = float(df @ df)
        if not dd > 0.0:
            return g
        gamma = float(df @ fw) / dd
        if not abs(gamma) <= GAMMA_MAX:
            return g
        self.gamma = gamma
        return g - gamma * (g - prev[1])
