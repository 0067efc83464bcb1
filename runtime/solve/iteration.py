"""The one iteration driver of every iterated method, and its record per iteration.

Each method supplies a step: one linearisation and solve at the current values, which
updates the method's state and reports a Step. The driver keeps the record, logs it,
detects divergence and applies the one stopping rule:

    converged at iteration i >= 2  when  max_correction_m < tolerance_m
                                   and   |criterion_i - criterion_(i-1)| < tolerance_m

where the criterion is the paper's (M_x, M_y, M_z: the RMS corrections of the space
coordinates, in metres on the ground) for the methods that have it, and absent for the
others (the bound on the largest correction alone). A largest correction that is not
finite, or that grows past DIVERGENCE_FACTOR times the first iteration's (at least 1 m),
stops every method with an AdjustmentError.

Units are in the field names: metres on the ground for ground_change_m and
max_correction_m; a method's own quantities carry their unit in their name and in
Quantity.unit (image corrections in mm, model residuals in m).
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable

import numpy as np

from ..errors import AdjustmentError

#: Divergence: the largest correction beyond this many times the first one's (or 1 m).
DIVERGENCE_FACTOR = 1e3
#: Divergence is judged from this iteration on: the first steps from rough starting values
#: may grow before they shrink.
DIVERGENCE_FROM = 4


@dataclass(frozen=True)
class Quantity:
    """A method's own RMS quantity of an iteration, per component."""

    unit: str
    axes: tuple[str, ...]
    values: tuple[float, ...]

    def to_json(self) -> dict:
        return {"unit": self.unit, **dict(zip(self.axes, self.values))}


@dataclass(frozen=True)
class GroundChange:
    """The change of the points' ground coordinates since the previous iteration [m]:
    the RMS and the largest absolute value per axis (X, Y, Z of the internal frame)."""

    rms: tuple[float, float, float]
    largest: tuple[float, float, float]

    @staticmethod
    def of(delta: np.ndarray) -> "GroundChange":
        d = np.asarray(delta, dtype=float).reshape(-1, 3)
        if not len(d):
            return GroundChange((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
        return GroundChange(tuple(float(x) for x in np.sqrt(np.mean(d**2, axis=0))),
                            tuple(float(x) for x in np.abs(d).max(axis=0)))

    def to_json(self) -> dict:
        return {"rms": list(self.rms), "largest": list(self.largest)}


@dataclass(frozen=True)
class Step:
    """What a method's step reports: the points' ground coordinates after it (n, 3) [m],
    the largest correction of a ground coordinate by this step's solve [m], sigma0, the
    paper's criterion (M_x, M_y, M_z [m]) where the method has it, and its own quantities
    by name."""

    ground: np.ndarray
    max_correction_m: float
    sigma0: float
    criterion_m: tuple[float, float, float] | None = None
    quantities: dict[str, Quantity] = field(default_factory=dict)


@dataclass(frozen=True)
class Iteration:
    """The record of one iteration, in stated units (report.json's history)."""

    number: int
    ground_change_m: GroundChange
    max_correction_m: float
    sigma0: float
    criterion_m: tuple[float, float, float] | None = None   # M_x, M_y, M_z [m], where the method has them
    quantities: dict[str, Quantity] = field(default_factory=dict)

    def to_json(self) -> dict:
        out = {"iteration": self.number, "ground_change_m": self.ground_change_m.to_json(),
               "max_correction_m": self.max_correction_m, "sigma0": self.sigma0}
        if self.criterion_m is not None:
            out["criterion_m"] = dict(zip(("M_x", "M_y", "M_z"), self.criterion_m))
        return out | {k: q.to_json() for k, q in self.quantities.items()}

    def line(self) -> str:
        g = self.ground_change_m.rms
        crit = "" if self.criterion_m is None else "M_x {:.4f} M_y {:.4f} M_z {:.4f} m, ".format(*self.criterion_m)
        own = "".join(f", {k} " + " ".join(f"{a} {v:.4g}" for a, v in zip(q.axes, q.values))
                      for k, q in self.quantities.items())
        return (f"iteration {self.number}: {crit}ground change RMS X {g[0]:.4f} Y {g[1]:.4f} Z {g[2]:.4f} m, "
                f"max correction {self.max_correction_m:.3g} m, sigma0 {self.sigma0:.3f}{own}")


@dataclass(frozen=True)
class Outcome:
    history: list[Iteration]
    converged: bool


def iterate(step: Callable[[], Step], start_ground: np.ndarray, max_iterations: int, tolerance_m: float,
            log=None, between: Callable[[], None] | None = None) -> Outcome:
    """Run step() until the stopping rule holds or max_iterations; between() (a secant
    step, for example) runs after every iteration that is neither converged nor the last.
    start_ground: the points' starting ground coordinates (n, 3), from which the first
    iteration's ground change is counted."""
    history: list[Iteration] = []
    prev = None
    first_max = None
    ground = np.asarray(start_ground, dtype=float).reshape(-1, 3)
    for it in range(1, max_iterations + 1):
        s = step()
        rec = Iteration(it, GroundChange.of(s.ground - ground), s.max_correction_m, s.sigma0,
                        s.criterion_m, s.quantities)
        ground = s.ground
        history.append(rec)
        if log:
            log(rec.line())
        first_max = s.max_correction_m if first_max is None else first_max
        if not np.isfinite(s.max_correction_m) or (
                it >= DIVERGENCE_FROM and s.max_correction_m > DIVERGENCE_FACTOR * max(first_max, 1.0)):
            raise AdjustmentError(f"the adjustment diverges (iteration {it}: corrections of "
                                  f"{s.max_correction_m:.3g} m)")
        if it > 1 and s.max_correction_m < tolerance_m and (
                s.criterion_m is None or max(abs(a - b) for a, b in zip(s.criterion_m, prev)) < tolerance_m):
            return Outcome(history, True)
        prev = s.criterion_m
        if between is not None and it < max_iterations:
            between()
    return Outcome(history, False)


def table(history: list[Iteration]) -> tuple[list[str], list[list[str]]]:
    """The iteration history as a table (header, rows of text), the same in every report:
    the ground change, the largest correction, the paper's criterion where the method has
    it, the method's own quantities, sigma0; every column with its unit."""
    header = ["iteration", "ground change RMS X, Y, Z [m]", "largest ground change [m]", "max correction [m]"]
    crit = any(h.criterion_m is not None for h in history)
    if crit:
        header.append("M_x, M_y, M_z [m]")
    own = list(dict.fromkeys(k for h in history for k in h.quantities))
    for k in own:
        q = next(h.quantities[k] for h in history if k in h.quantities)
        name = k.removesuffix(f"_{q.unit}").replace("_", " ").replace("rms", "RMS")
        header.append(f"{name} {', '.join(q.axes)} [{q.unit}]")
    header.append("sigma0")

    def three(v, fmt="{:.4f}"):
        return ", ".join(fmt.format(x) for x in v)

    rows = []
    for h in history:
        g = h.ground_change_m
        r = [str(h.number), three(g.rms), f"{max(g.largest):.3g}", f"{h.max_correction_m:.2e}"]
        if crit:
            r.append(three(h.criterion_m) if h.criterion_m is not None else "")
        r += [three(h.quantities[k].values, "{:.4g}") if k in h.quantities else "" for k in own]
        r.append(f"{h.sigma0:.3f}")
        rows.append(r)
    return header, rows
