"""The chi-square quantiles of the global test (runtime/quality/stats.py) against tabulated values
(SciPy's chi2.ppf, written down here: SciPy is no test dependency), and the bisection's
early stop: the quantile is where it would have stopped anyway, between adjacent floats."""

from __future__ import annotations

import math

import pytest
from phototri.runtime.quality.stats import chi2_cdf, chi2_quantile

TABLE = [(0.025, 10, 3.2469727802368413), (0.975, 10, 20.483177350807388), (0.95, 1, 3.841458820694124),
         (0.025, 1000, 914.257153799259), (0.975, 1000, 1089.5309127749135), (0.975, 97000, 97865.16732762227)]


@pytest.mark.parametrize("p, dof, expected", TABLE)
def test_chi2_quantile_against_the_table(p, dof, expected):
    q = chi2_quantile(p, dof)
    assert abs(q - expected) <= 1e-12 * expected
    # converged: the next float below has a cdf under p, the one above at or over it
    assert chi2_cdf(math.nextafter(q, 0.0), dof) < p <= chi2_cdf(math.nextafter(q, math.inf), dof)
