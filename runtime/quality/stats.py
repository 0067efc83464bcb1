"""The chi-square distribution, for the global test of sigma0, and Pope's tau distribution,
for the outlier test with an estimated variance factor (no SciPy needed)."""

from __future__ import annotations

import math


def _gamma_p(a: float, x: float) -> float:
    """Regularized lower incomplete gamma P(a, x) (series below a + 1, continued fraction above)."""
    if x <= 0:
        return 0.0
    lg = math.lgamma(a)
    if x < a + 1:
        term = total = 1.0 / a
        k = a
        for _ in range(10000):
            k += 1
            term *= x / k
            total += term
            if abs(term) < abs(total) * 1e-15:
                break
        return total * math.exp(-x + a * math.log(x) - lg)
    # Lentz's continued fraction for Q(a, x)
    b = x + 1 - a
    c = 1 / 1e-300
    d = 1 / b
    h = d
    for i in range(1, 10000):
        an = -i * (i - a)
        b += 2
        d = an * d + b
        d = 1e-300 if abs(d) < 1e-300 else d
        c = b + an / c
        c = 1e-300 if abs(c) < 1e-300 else c
        d = 1 / d
        delta = d * c
        h *= delta
        if abs(delta - 1) < 1e-15:
            break
    return 1.0 - math.exp(-x + a * math.log(x) - lg) * h


def chi2_cdf(x: float, dof: int) -> float:
    return _gamma_p(dof / 2.0, x / 2.0)


def chi2_quantile(p: float, dof: int) -> float:
    lo, hi = 0.0, max(10.0 * dof, 100.0)
    while chi2_cdf(hi, dof) < p:
        hi *= 2
    for _ in range(200):
        mid = (lo + hi) / 2
        if mid == lo or mid == hi:  # adjacent floats: no further step changes lo or hi (cdf(lo) < p <= cdf(hi))
            break
        if chi2_cdf(mid, dof) < p:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2


def sigma0_test(sigma0: float, redundancy: int, alpha: float = 0.05) -> dict:
    """Two-sided global test of H0: sigma0 = 1, on redundancy * sigma0^2 ~ chi2(redundancy)."""
    if redundancy <= 0:
        return {"alpha": alpha, "statistic": None, "lower": None, "upper": None, "passed": None}
    stat = redundancy * sigma0**2
    lo, hi = chi2_quantile(alpha / 2, redundancy), chi2_quantile(1 - alpha / 2, redundancy)
    return {"alpha": alpha, "statistic": stat, "lower": lo, "upper": hi, "passed": bool(lo <= stat <= hi),
            "p_value": 2 * min(chi2_cdf(stat, redundancy), 1 - chi2_cdf(stat, redundancy))}


def _betacf(a: float, b: float, x: float) -> float:
    """Continued fraction of the regularized incomplete beta function (modified Lentz)."""
    tiny = 1e-300
    c, d = 1.0, 1.0 - (a + b) * x / (a + 1)
    d = 1 / (tiny if abs(d) < tiny else d)
    h = d
    for m in range(1, 10000):
        for num in (m * (b - m) * x / ((a + 2 * m - 1) * (a + 2 * m)),
                    -(a + m) * (a + b + m) * x / ((a + 2 * m) * (a + 2 * m + 1))):
            d = 1 + num * d
            d = 1 / (tiny if abs(d) < tiny else d)
            c = 1 + num / c
            c = tiny if abs(c) < tiny else c
            h *= d * c
        if abs(d * c - 1) < 1e-15:
            break
    return h


def beta_cdf(x: float, a: float, b: float) -> float:
    """Regularized incomplete beta I_x(a, b)."""
    if x <= 0:
        return 0.0
    if x >= 1:
        return 1.0
    front = math.exp(math.lgamma(a + b) - math.lgamma(a) - math.lgamma(b) + a * math.log(x) + b * math.log1p(-x))
    if x < (a + 1) / (a + b + 2):
        return front * _betacf(a, b, x) / a
    return 1.0 - front * _betacf(b, a, 1 - x) / b


def tau_critical(redundancy: int, alpha: float) -> float:
    """Two-sided critical value of Pope's tau test: tau_i = v_i / (sigma0_hat sqrt(q_vv,i)) with
    sigma0_hat from the same adjustment (redundancy f) has tau^2 / f ~ Beta(1/2, (f - 1) / 2), so
    |tau| <= sqrt(f); for large f it tends to the normal quantile."""
    f = redundancy
    if f < 2:
        return float("inf")  # too little redundancy for the test
    lo, hi = 0.0, math.sqrt(f)
    for _ in range(200):
        mid = (lo + hi) / 2
        if 1 - beta_cdf(mid * mid / f, 0.5, (f - 1) / 2) > alpha:
            lo = mid
        else:
            hi = mid
    return (lo + hi) / 2
