"""The core's vocabulary: parameter groups and observation groups.

A method's unknowns are parameter groups laid out one after another (Parameters): each
group is one kind of unknown ("photo", "model", "point", later a camera's calibration)
with the names of one member's components, so that the columns, the labels of the
unknowns and the cofactor blocks the accuracy estimate asks for all come from the layout.

A method's conditions are observation groups: each brings its kernel, its measurements and
their covariance, and the parameter groups it touches, and linearises itself at the
unknowns u into Batches (runtime/solve/gauss_helmert.py) of like condition groups. The
engine assembles its bordered system from the list of batches, whatever produced them.
Ground control is one such group for every method (ControlGroup); a new observation type
(GNSS-observed projection centres, priors on calibration parameters) is a new class with a
linearise(u) -> list[Batch], appended to a method's list of groups.
"""

from __future__ import annotations

from dataclasses import dataclass, field
from typing import Callable, Protocol

import numpy as np

from .gauss_helmert import Batch, q_of


@dataclass(frozen=True)
class ParameterGroup:
    """One kind of unknown: members (keys) of `size` unknowns each, consecutive columns
    from `first` in key order."""

    kind: str
    components: tuple[str, ...]
    keys: tuple[str, ...]
    first: int
    col: dict[str, int] = field(init=False, repr=False, compare=False)

    def __post_init__(self):
        object.__setattr__(self, "col", {k: self.first + i * self.size for i, k in enumerate(self.keys)})

    @property
    def size(self) -> int:
        return len(self.components)

    @property
    def n(self) -> int:
        """The number of columns of the group."""
        return self.size * len(self.keys)

    def cols(self, key: str) -> list[int]:
        c = self.col[key]
        return list(range(c, c + self.size))

    def columns(self, keys=None) -> np.ndarray:
        """The columns of the given members (all, in order, by default), (n, size)."""
        firsts = np.array([self.col[k] for k in (self.keys if keys is None else keys)], dtype=np.int64)
        return firsts.reshape(-1, 1) + np.arange(self.size)

    def values(self, u: np.ndarray) -> dict[str, np.ndarray]:
        """Every member's unknowns at u (copies)."""
        return {k: u[c:c + self.size].copy() for k, c in self.col.items()}


class Parameters:
    """The unknowns of an adjustment: parameter groups, one after another."""

    def __init__(self):
        self.groups: dict[str, ParameterGroup] = {}
        self.n = 0

    def add(self, kind: str, keys, components: tuple[str, ...]) -> ParameterGroup:
        g = ParameterGroup(kind, tuple(components), tuple(keys), self.n)
        self.groups[kind] = g
        self.n += g.n
        return g

    def __getitem__(self, kind: str) -> ParameterGroup:
        return self.groups[kind]

    def labels(self) -> list[str]:
        """'kind key component' for every unknown, in column order."""
        return [f"{g.kind} {k} {c}" for g in self.groups.values() for k in g.keys for c in g.components]

    def blocks(self, kinds=None) -> dict[tuple[str, str], list[int]]:
        """The columns of every member of the given kinds (all by default), keyed (kind, key):
        the cofactor blocks an accuracy estimate asks for."""
        return {(g.kind, k): list(range(c, c + len(g.components))) for g in self.groups.values()
                if kinds is None or g.kind in kinds for k, c in g.col.items()}


class ObservationGroup(Protocol):
    """A kind of observation: linearised at the unknowns u into Batches of like condition
    groups over the parameter groups it touches (none when it has no observations)."""

    def linearise(self, u: np.ndarray) -> list[Batch]: ...


def linearise(groups: list[ObservationGroup], u: np.ndarray) -> list[Batch]:
    """Every group's batches at u, in the order of the groups."""
    return [b for g in groups for b in g.linearise(u)]


class Linearisation:
    """An iteration's batches: first those at the starting values, which the engine is
    built from (its structure), then each iteration's groups re-linearised at its u."""

    def __init__(self, groups: list[ObservationGroup], u: np.ndarray):
        self.groups = groups
        self.first: list[Batch] | None = linearise(groups, u)

    def at(self, u: np.ndarray) -> list[Batch]:
        if self.first is not None:
            batches, self.first = self.first, None
            return batches
        return linearise(self.groups, u)


class ParameterObservations:
    """Observed values of single unknowns, u_c - (value + v) = 0 with v ~ (0, variance), a
    variance 0 an exact constraint: rows (unknown column, observed value, variance)."""

    def __init__(self, rows: list[tuple[int, float, float]]):
        self.rows = rows
        n = len(rows)
        self.cols = np.array([[c] for c, _, _ in rows], dtype=np.int64).reshape(n, 1)
        self.value = np.array([v for _, v, _ in rows], dtype=float)
        # only the misclosure depends on u: the other arrays are made once, shared by every Batch
        self._B, self._A = np.ones((n, 1, 1)), -np.ones((n, 1, 1))
        self._S = np.array([v for _, _, v in rows], dtype=float).reshape(n, 1, 1)
        self._q = q_of(self._A, self._S)

    def __len__(self) -> int:
        return len(self.rows)

    def linearise(self, u: np.ndarray) -> list[Batch]:
        if not self.rows:
            return []
        return [Batch(self.cols, self._B, (u[self.cols[:, 0]] - self.value)[:, None], self._A, self._S, self._q)]


class ControlGroup(ParameterObservations):
    """The given coordinates of control points as observations of their unknowns: sigma_xy
    for X and Y, sigma_z for Z, a variance 0 (fixed control) an exact constraint. Only
    points with unknowns enter. control: {point: object with xyz (None where not given),
    sigma_xy, sigma_z}."""

    def __init__(self, control: dict, points: ParameterGroup | dict[str, int]):
        col = points.col if isinstance(points, ParameterGroup) else points
        rows = []
        for pid, g in sorted(control.items()):
            if pid in col:
                for axis, value in enumerate(g.xyz):
                    if value is not None:
                        rows.append((col[pid] + axis, value, (g.sigma_z if axis == 2 else g.sigma_xy) ** 2))
        super().__init__(rows)


@dataclass(frozen=True)
class Pose:
    """Where a photo's exterior orientation is among a method's unknowns, for observations of
    it (runtime/methods/gnss.py): the columns of its projection centre and of the three
    angles a whose rotation M(a) times ``right`` (a factor that is not an unknown: I in the
    bundle, a right photo's relative rotation in the independent-model methods, or a
    function returning it as the method last re-solved it) is the photo's rotation, camera
    to ground."""

    centre: tuple[int, int, int]
    angles: tuple[int, int, int]
    right: np.ndarray | Callable[[], np.ndarray]
