"""Expression printers of the backends: C99 and numpy.

Both print integer and half-integer powers as multiplications, divisions and square
roots (``pow`` is slow and, for complex-step differentiation, not always analytic),
and rename symbols that would clash with a parameter, a keyword or a libm function.
"""

from __future__ import annotations

import keyword

import sympy as sp
from sympy.printing.c import C99CodePrinter
from sympy.printing.numpy import NumPyPrinter

# Names a generated local must not take: libm's Bessel functions (declared by glibc's
# <math.h> in C++ and GNU modes), the loop variables, C/C++ keywords we could meet.
C_RESERVED = {"y0", "y1", "yn", "j0", "j1", "jn", "i", "n", "j", "m", "i0", "gamma", "exp", "log", "pow", "int",
              "double", "const", "this", "new", "delete", "register", "arg", "res", "iw", "w", "mem"}
PY_RESERVED = set(keyword.kwlist) | {"np", "shape", "dtype", "sqrt", "sin", "cos", "arcsin", "arctan2",
                                     "n", "s", "chunks"}


def local_names(symbols, params, reserved) -> dict[sp.Symbol, str]:
    """A valid, clash-free local identifier for each symbol."""
    taken = set(params) | reserved
    out = {}
    for s in symbols:
        name = str(s)
        while name in taken:
            name += "_"
        out[s] = name
    return out


def _power_parts(base_str: str, p: sp.Rational, sqrt_fn: str, root: str | None = None) -> str | None:
    """x**p for integer or half-integer p as products, one division and one sqrt
    (``root``: the name holding sqrt(x), computed elsewhere)."""
    if not p.is_Rational or p.q not in (1, 2) or abs(p) > 8:
        return None
    k = abs(p.p) // p.q if p.q == 1 else abs(p.p) // 2
    factors = [base_str] * k
    if p.q == 2:
        factors.append(root or f"{sqrt_fn}({base_str})")
    prod = "*".join(factors) if factors else "1"
    if len(factors) > 1:
        prod = f"({prod})"
    return f"(1.0/{prod})" if p < 0 else prod


class CPrinter(C99CodePrinter):
    """``roots``: {base: C name} of square roots computed elsewhere (the batch loops' root
    pass); sqrt(base) prints as the name, the rest of the power as without it.
    ``trig``: {argument: (sines' array, cosines' array, index)} of the sines and cosines
    phototri_sincos takes (templates/lowering.py); they print as PHOTOTRI_TRIG(array,
    index, libm call), which is one or the other (templates/c/sincos.c.jinja). The others
    print as libm calls."""

    def __init__(self, names: dict[sp.Symbol, str], roots: dict[sp.Expr, str] | None = None,
                 trig: dict[sp.Expr, tuple[str, str, int]] | None = None):
        super().__init__()
        self._names = names
        self._roots = roots or {}
        self._trig = trig or {}

    def _trig_lane(self, expr, which: int):
        call = self._print_Function(expr)
        lanes = self._trig.get(expr.args[0])
        return f"PHOTOTRI_TRIG({lanes[which]}, {lanes[2]}, {call})" if lanes else call

    def _print_sin(self, expr):
        return self._trig_lane(expr, 0)

    def _print_cos(self, expr):
        return self._trig_lane(expr, 1)

    def _print_Symbol(self, expr):
        return self._names.get(expr, str(expr))

    def _print_Pow(self, expr):
        b, p = expr.args
        out = _power_parts(self.parenthesize(b, 100), p, "sqrt", self._roots.get(b))
        return out if out is not None else super()._print_Pow(expr)

    def _print_Rational(self, expr):
        return f"({float(expr.p)!r}/{float(expr.q)!r})"

    def _print_Integer(self, expr):
        return f"{float(expr.p)!r}" if expr.p not in (0, 1, -1) else super()._print_Integer(expr)


class PyPrinter(NumPyPrinter):
    def __init__(self, names: dict[sp.Symbol, str]):
        super().__init__({"fully_qualified_modules": False, "allow_unknown_functions": False})
        self._names = names

    def _print_Symbol(self, expr):
        return self._names.get(expr, str(expr))

    def _print_Pow(self, expr, rational=False):
        b, p = expr.args
        out = _power_parts(self.parenthesize(b, 100), p, "sqrt")
        return out if out is not None else super()._print_Pow(expr, rational)

    def _print_Rational(self, expr):
        return f"({expr.p}/{expr.q})"
