"""Evaluating the generated kernels from the runtime, batched over points.

The runtime evaluates the generated C kernels through ``casadi.external`` on the
compiled library (runtime/native.py), mapped over the points of a call with
``Function.map``: per-point inputs are passed as columns, shared inputs (a model's
rotation) once. The Jacobian blocks come from the external's ``jac_`` entry point, the
generated derivatives. Where no C compiler is available, the generated numpy kernels do
the same work, and a warning says so.

Every call returns numpy arrays with a leading axis over the points:
``values(name, **args)`` the value outputs, ``jacobian(name, of, wrt, **args)`` the
block d(of)/d(wrt...) with shape (n, rows, cols).
"""

from __future__ import annotations

import warnings
from functools import lru_cache

import numpy as np

from ..generated.python import KERNELS
from . import native


class Kernels:
    def __init__(self, backend: str = "auto"):
        self.backend = backend
        if backend in ("auto", "casadi"):
            try:
                self.library = str(native.library_path())
                self.backend = "casadi"
            except native.BuildError as e:
                if backend == "casadi":
                    raise
                warnings.warn(f"{e}; using the generated numpy kernels instead", RuntimeWarning, stacklevel=2)
                self.backend = "numpy"

    # -- CasADi --------------------------------------------------------------------

    @lru_cache(maxsize=None)
    def _external(self, name: str):
        import casadi

        f = casadi.external(f"phototri_{name}_casadi", self.library)
        return f, f.jacobian()

    @lru_cache(maxsize=None)
    def _mapped(self, name: str, n: int):
        f, j = self._external(name)
        return f.map(n), j.map(n)

    def _columns(self, name: str, args: dict, n: int):
        """Inputs as CasADi wants them: per-point (size x n), shared (size x 1)."""
        _, table, _ = KERNELS[name]
        cols = []
        for a, dims, per_point in table:
            x = np.asarray(args[a], dtype=float)
            size = int(np.prod(dims)) if dims else 1
            cols.append(x.reshape(n, size).T if per_point else x.reshape(size, 1))
        return cols

    # -- public ---------------------------------------------------------------------

    def values(self, name: str, **args) -> list[np.ndarray]:
        """Value outputs of the kernel, each (n, *dims)."""
        module, table, outs = KERNELS[name]
        n = _count(table, args)
        if self.backend == "numpy":
            res = getattr(module, name)(*(_broadcast(args[a], dims, pp, n) for a, dims, pp in table))
            return [_leading(r, table) for r, o in zip(res, outs) if o[2] is None]
        fm, _ = self._mapped(name, n)
        res = fm(*self._columns(name, args, n))
        res = [res] if not isinstance(res, (list, tuple)) else res
        return [r.full().T.reshape((n,) + tuple(o[1])) for r, o in zip(res, [o for o in outs if o[2] is None])]

    def jacobian(self, name: str, of: str, wrt: tuple[str, ...], **args) -> np.ndarray:
        """d(of)/d(wrt args, columns concatenated), (n, rows, cols)."""
        module, table, outs = KERNELS[name]
        n = _count(table, args)
        arg_names = [a for a, _, _ in table]
        values = [o for o in outs if o[2] is None]
        rows = int(np.prod(next(o[1] for o in values if o[0] == of)) or 1)
        if self.backend == "numpy":
            blocks = getattr(module, name + "_jacobians")(*(_broadcast(args[a], d, pp, n) for a, d, pp in table))
            k0 = [o[0] for o in values].index(of) * len(table)
            picked = [_leading(blocks[k0 + arg_names.index(a)], table).reshape(n, rows, -1) for a in wrt]
            return np.concatenate(picked, axis=2)
        _, jm = self._mapped(name, n)
        nominal = [np.zeros((int(np.prod(o[1]) or 1), n)) for o in values]
        res = jm(*self._columns(name, args, n), *nominal)
        res = [res] if not isinstance(res, (list, tuple)) else res
        k0 = [o[0] for o in values].index(of) * len(table)
        picked = []
        for a in wrt:
            blk = res[k0 + arg_names.index(a)].full()  # rows x (cols * n), point-major blocks
            picked.append(blk.reshape(rows, n, -1).transpose(1, 0, 2))
        return np.concatenate(picked, axis=2)


def _count(table, args) -> int:
    for a, dims, per_point in table:
        if per_point:
            x = np.asarray(args[a])
            return x.shape[0] if x.ndim > len(dims) else 1
    return 1


def _leading(r, table):
    """A kernel without per-point inputs returns no leading axis: give it one, as CasADi's map does."""
    r = np.asarray(r)
    return r if any(pp for _, _, pp in table) else r[None]


def _broadcast(x, dims, per_point, n):
    x = np.asarray(x, dtype=float)
    return x if per_point else x.reshape(dims) if dims else x.reshape(())
