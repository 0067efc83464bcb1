"""The chi-square quantiles of the global test (runtime/quality/stats.py) against tabulated values
(scipy.stats.chi2.ppf's, written down), and the quantile and the cdf each other's inverse
to rounding."""

from __future__ import annotations

import pytest
from phototri.runtime.quality.stats import chi2_cdf, chi2_quantile

TABLE = [(0.025, 10, 3.2469727802368413), (0.975, 10, 20.483177350807388), (0.95, 1, 3.841458820694124),
         (0.025, 1000, 914.257153799259), (0.975, 1000, 1089.5309127749135), (0.975, 97000, 97865.16732762227)]


@pytest.mark.parametrize("p, dof, expected", TABLE)
def test_chi2_quantile_against_the_table(p, dof, expected):
    q = chi2_quantile(p, dof)
    assert abs(q - expected) <= 1e-12 * expected
    assert abs(chi2_cdf(q, dof) - p) <= 1e-14
