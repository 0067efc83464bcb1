"""The generated C's sine and cosine (phototri_sincos, derive/trig.py) against mpmath.

The kernels take every angle's sine and cosine from it, so its error is their error in the
trigonometry: asserted here at 1.5 ulp of the true value over the angles a photo has, over
the whole polynomial range (|x| <= derive.trig.BOUND), and at the doubles nearest the
multiples of pi/2 (where the reduction cancels most), as the tests' and the runtime's
libraries are compiled (-O2) and with fused multiply-adds. Beyond the bound, and for NaN
and infinities, it hands over to libm, which the test checks by bit equality with numpy
(numpy's sin and cos are libm's here).
"""

from __future__ import annotations

import math

import mpmath
import numpy as np
import pytest
from phototri.derive import trig

ULP_BOUND = 1.5


def _ulps(x: np.ndarray, got: np.ndarray, fn) -> np.ndarray:
    """|got - fn(x)| in units of the last place of the true value (mpmath, 40 digits)."""
    out = np.empty(len(x))
    with mpmath.workdps(40):
        for k, (v, g) in enumerate(zip(x, got)):
            true = fn(mpmath.mpf(float(v)))
            out[k] = float(abs(mpmath.mpf(float(g)) - true)) / np.spacing(abs(float(true)))
    return out


@pytest.mark.parametrize("lo, hi", [(-0.8, 0.8), (-7.0, 7.0), (-trig.BOUND, trig.BOUND)])
def test_within_one_and_a_half_ulp(c_sincos_builds, lo, hi):
    assert c_sincos_builds.own  # the polynomial, not libm, is what is measured
    x = np.random.default_rng(11).uniform(lo, hi, 4000)
    s, c = c_sincos_builds(x)
    assert _ulps(x, s, mpmath.sin).max() <= ULP_BOUND
    assert _ulps(x, c, mpmath.cos).max() <= ULP_BOUND


def test_near_the_multiples_of_half_pi(c_sincos_builds):
    """The doubles on either side of k pi/2, k up to the bound: the reduced argument is a
    few ulp of pi/2 there, and the cancellation in x - k pi/2 is at its worst."""
    with mpmath.workdps(40):
        centres = [float(k * mpmath.pi / 2) for k in range(1, int(trig.BOUND / (math.pi / 2)) + 1)]
    x = np.array([v for c0 in centres for v in (np.nextafter(c0, -np.inf), c0, np.nextafter(c0, np.inf))])
    x = np.concatenate([x, -x])
    s, c = c_sincos_builds(x)
    assert _ulps(x, s, mpmath.sin).max() <= ULP_BOUND
    assert _ulps(x, c, mpmath.cos).max() <= ULP_BOUND


def test_exact_values_and_the_hand_over_to_libm(c_sincos_builds):
    s, c = c_sincos_builds(np.array([0.0, -0.0]))
    assert list(s) == [0.0, 0.0] and list(c) == [1.0, 1.0]
    big = np.array([trig.BOUND * 1.0000001, -2e5, 1e300, math.inf, -math.inf, math.nan])
    s, c = c_sincos_builds(big)
    with np.errstate(invalid="ignore"):  # sin(inf) is NaN, as libm's
        np.testing.assert_array_equal(s, np.sin(big))
        np.testing.assert_array_equal(c, np.cos(big))
    # just inside the bound the polynomial path is taken, and is still accurate
    inside = np.array([trig.BOUND, -trig.BOUND, np.nextafter(trig.BOUND, 0.0)])
    s, c = c_sincos_builds(inside)
    assert _ulps(inside, s, mpmath.sin).max() <= ULP_BOUND
    assert _ulps(inside, c, mpmath.cos).max() <= ULP_BOUND


def test_where_the_paths_meet(c_sincos_builds):
    """|x| up to the largest double below pi/4 is taken as it is; up to 3 pi/4 and 5 pi/4,
    k = +-1 and +-2 by a branch; beyond, k by rounding x 2/pi. The doubles on either side
    of each edge are accurate, and no reduction is what leaves x unchanged (so sin x for
    tiny x is x itself)."""
    sc = trig.sincos()
    x = []
    with mpmath.workdps(40):
        for m, edge in ((1, sc.no_reduction), (3, sc.one_quarter), (5, sc.two_quarters)):
            assert mpmath.mpf(edge) < m * mpmath.pi / 4 < mpmath.mpf(float(np.nextafter(edge, 10.0)))
            x += [np.nextafter(edge, 0.0), edge, np.nextafter(edge, 10.0), np.nextafter(np.nextafter(edge, 10.0), 10.0)]
    x = np.array(x)
    x = np.concatenate([x, -x])
    s, c = c_sincos_builds(x)
    assert _ulps(x, s, mpmath.sin).max() <= ULP_BOUND
    assert _ulps(x, c, mpmath.cos).max() <= ULP_BOUND
    tiny = np.array([1e-300, -3e-200, 1e-9])
    s, c = c_sincos_builds(tiny)
    assert list(s[:2]) == list(tiny[:2]) and list(c) == [1.0, 1.0, 1.0]


def test_derived_constants():
    """pi/2 in three parts, the first two of 33 significant bits (so that k P1 and k P2 are
    exact for |k| < 2**20); their sum is pi/2 to far below a double's precision; and the
    polynomials' own error is well under an ulp (the rest is the C's rounding)."""
    p1, p2, p3 = trig.pio2_split()
    for p in (p1, p2):
        m, _ = math.frexp(p)
        assert (m * 2 ** 33).is_integer()
    with mpmath.workdps(60):
        rest = abs(mpmath.mpf(p1) + mpmath.mpf(p2) + mpmath.mpf(p3) - mpmath.pi / 2)
    assert rest < 2.0 ** -53 * p3
    assert trig.BOUND * 2 / math.pi < 2 ** 20
    err_sin, err_cos = trig.polynomial_error(500)
    assert err_sin < 0.25 * 2.0 ** -53 and err_cos < 0.25 * 2.0 ** -53
