"""The sines and cosines the C kernels evaluate inline: reduction and polynomials.

About half of a kernel that takes angles is its sines and cosines (six pairs in the model
point, three in the absolute orientation; bench/trig_share.py). libm's ``sin``/``cos`` are
one call per angle, and around each call the caller saves and restores every live
floating-point register (all are call-clobbered on x86-64). The C kernels instead take
every angle that is not per point through ``phototri_sincos``, inlined where the angles
are first used (generated/c, rendered by templates/c/sincos.c.jinja; templates/lowering.py
places the calls), so that the angles' sines and cosines overlap one another and the
arithmetic. The numpy kernels keep numpy's own ``sin`` and ``cos``.

For |x| <= :data:`BOUND` (radians):

1. **Reduction** (Cody and Waite): none for |x| <= pi/4 (every angle of a near-vertical
   photo; r = x, the largest double not above pi/4 is ``SinCos.no_reduction``). Above it,
   r = x - k pi/2 with k = round(x 2/pi): k = +-1 and +-2 by comparisons up to 5 pi/4
   (``one_quarter``, ``two_quarters``; every angle in (-pi, pi]), so that r does not wait
   for the rounding of x 2/pi, beyond that by rounding. pi/2 is split into three parts,
   P1 + P2 + P3. P1 and P2 carry 33 significant bits, so k P1 and k P2 are exact for
   |k| < 2**20; the rounding error of (x - k P1) - k P2 is recovered exactly (Fast2Sum),
   so r has one rounding. k is rounded by the sum with 1.5 * 2**52 (round to nearest,
   the default mode, assumed).
2. **Polynomials** in z = r**2 on [0, (pi/4)**2]: sin r = r + r z S(z), cos r =
   1 - z/2 + z**2 C(z), S and C of degree 5, interpolating at the Chebyshev nodes of the
   interval (near-minimax; :func:`polynomial_error` gives their error before rounding),
   evaluated by Estrin's scheme (a shorter dependency chain than Horner's).
3. **Quadrant**: sin x = +-sin r or +-cos r as k mod 4 says.

Outside the bound, NaN and infinity go to libm. tests/test_trig.py asserts 1.5 ulp of the
true value (mpmath) over random angles and at the doubles nearest the multiples of pi/2.
Under ``-ffast-math`` (``__FAST_MATH__``), which may reassociate the reduction, or with
``PHOTOTRI_LIBM_TRIG`` defined, the kernels call libm.

Everything here is computed from pi at 60 digits by mpmath, so ``make generate`` gives the
same constants on every machine.
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import mpmath

#: Largest |x| (radians) the polynomial path takes; above it, libm. Far above any angle of
#: a photo; small enough that k fits the exact products (|k| < 2**20) with a wide margin.
BOUND = 1024.0

#: Sum that rounds a double below 2**51 to an integer in its low significand bits.
ROUNDER = 6755399441055744.0  # 1.5 * 2**52

DEGREE = 5
_DPS = 60


@dataclass(frozen=True)
class SinCos:
    bound: float
    no_reduction: float                # the largest double <= pi/4: |x| up to it is r = x
    one_quarter: float                 # ... <= 3 pi/4: |x| up to it has k = +-1
    two_quarters: float                # ... <= 5 pi/4: k = +-2
    rounder: float
    two_over_pi: float
    pio2: tuple[float, float, float]   # P1, P2 (33 significant bits each), P3
    sin: tuple[float, ...]             # S(z) = sin[0] + sin[1] z + ..., sin r = r + r z S(z)
    cos: tuple[float, ...]             # C(z), cos r = 1 - z/2 + z**2 C(z)


def _truncate(v: mpmath.mpf, bits: int) -> float:
    """v truncated to ``bits`` significant bits (exactly representable as a double)."""
    m, e = mpmath.frexp(v)          # v = m 2**e, 0.5 <= |m| < 1
    return float(mpmath.ldexp(mpmath.floor(mpmath.ldexp(m, bits)), e - bits))


def _below(v: mpmath.mpf) -> float:
    """The largest double not above v."""
    f = float(v)
    return math.nextafter(f, -math.inf) if f > v else f


def pio2_split() -> tuple[float, float, float]:
    with mpmath.workdps(_DPS):
        half_pi = mpmath.pi / 2
        p1 = _truncate(half_pi, 33)
        p2 = _truncate(half_pi - p1, 33)
        p3 = float(half_pi - p1 - p2)
    return p1, p2, p3


def _chebyshev_fit(f, degree: int, z_max) -> list:
    """Coefficients (ascending) of the polynomial interpolating f at the Chebyshev nodes."""
    n = degree + 1
    nodes = [z_max / 2 * (1 + mpmath.cos(mpmath.pi * (2 * k + 1) / (2 * n))) for k in range(n)]
    a = mpmath.matrix([[z ** j for j in range(n)] for z in nodes])
    return list(mpmath.lu_solve(a, mpmath.matrix([f(z) for z in nodes])))


def _sin_part(z):
    r = mpmath.sqrt(z)
    return (mpmath.sin(r) / r - 1) / z


def _cos_part(z):
    return (mpmath.cos(mpmath.sqrt(z)) - 1 + z / 2) / z ** 2


def sincos() -> SinCos:
    with mpmath.workdps(_DPS):
        z_max = (mpmath.pi / 4) ** 2
        s = tuple(float(c) for c in _chebyshev_fit(_sin_part, DEGREE, z_max))
        c = tuple(float(c) for c in _chebyshev_fit(_cos_part, DEGREE, z_max))
        two_over_pi = float(2 / mpmath.pi)
        edges = [_below(m * mpmath.pi / 4) for m in (1, 3, 5)]
    return SinCos(BOUND, *edges, ROUNDER, two_over_pi, pio2_split(), s, c)


def polynomial_error(samples: int = 2000) -> tuple[float, float]:
    """Largest relative error of the two polynomials (their double coefficients, evaluated
    exactly) on [-pi/4, pi/4]: the part of the error that is not the C code's rounding."""
    sc = sincos()
    worst_s = worst_c = mpmath.mpf(0)
    with mpmath.workdps(_DPS):
        for i in range(1, samples + 1):
            r = mpmath.pi / 4 * i / samples
            z = r * r
            s_poly = sum(mpmath.mpf(a) * z ** j for j, a in enumerate(sc.sin))
            c_poly = sum(mpmath.mpf(a) * z ** j for j, a in enumerate(sc.cos))
            worst_s = max(worst_s, abs((r + r * z * s_poly) / mpmath.sin(r) - 1))
            worst_c = max(worst_c, abs((1 - z / 2 + z * z * c_poly) / mpmath.cos(r) - 1))
    return float(worst_s), float(worst_c)
