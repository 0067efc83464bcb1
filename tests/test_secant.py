"""The secant step (runtime/solve/secant.py) on fixed-point maps whose answer is known."""

from __future__ import annotations

import numpy as np
import pytest
from phototri.runtime.solve.secant import Secant


def _linear(rates, seed=0):
    """g(x) = x* + R (x - x*), R symmetric with the given eigenvalues; x* and R's eigenvectors."""
    rng = np.random.default_rng(seed)
    Qm, _ = np.linalg.qr(rng.normal(size=(len(rates), len(rates))))
    R = Qm @ np.diag(rates) @ Qm.T
    xs = rng.normal(size=len(rates))
    return (lambda x: xs + R @ (x - xs)), xs, Qm


def _steps(g, x, secant, tol=1e-10, limit=200):
    for k in range(1, limit + 1):
        gx = g(x)
        if np.abs(gx - x).max() < tol:
            return k, gx
        x = secant.next(x, gx) if secant else gx
    raise AssertionError("no convergence")


def test_one_mode_lands_on_the_fixed_point():
    # an error along a single eigenvector (rate 0.4): the first step is the plain one, the
    # second lands on x*, with gamma = r / (r - 1)
    g, xs, Qm = _linear([0.4, 0.1, 0.0, 0.0])
    x0 = xs + Qm[:, 0]
    s = Secant(np.arange(4))
    x1 = s.next(x0, g(x0))
    assert s.gamma is None and np.array_equal(x1, g(x0))
    x2 = s.next(x1, g(x1))
    assert abs(s.gamma - 0.4 / (0.4 - 1)) < 1e-12
    assert np.abs(x2 - xs).max() < 1e-14 and np.abs(g(x1) - xs).max() > 0.1


@pytest.mark.parametrize("slow", [0.45, -0.45])
def test_a_slow_mode_among_fast_ones_takes_fewer_steps(slow):
    # (with two slow modes of 0.45 and -0.3 it is 16-24 steps against 26-29: one direction at a time)
    g, xs, _ = _linear([slow, 0.05, 0.01, 0.0, 0.0, 0.0], seed=3)
    x0 = xs + 1.0
    plain, xp = _steps(g, x0, None)
    fast, xf = _steps(g, x0, Secant(np.arange(6)))
    assert np.abs(xp - xs).max() < 1e-9 and np.abs(xf - xs).max() < 1e-9  # the same fixed point
    assert fast <= plain // 2, (fast, plain)


def test_no_step_while_the_iteration_does_not_contract():
    # steps shrink by less than half (and gamma = r / (r - 1) would be 0.41-0.44): the plain iteration goes on
    g, xs, _ = _linear([-0.8, -0.7])
    s = Secant(np.arange(2))
    x = xs + 1.0
    for _ in range(5):
        gx = g(x)
        nxt = s.next(x, gx)
        assert s.gamma is None and np.array_equal(nxt, gx)
        x = nxt


def test_gamma_beyond_the_limit_is_refused():
    # the step shrinks in its largest component (1 -> 0.5) but turns: gamma = 3.8
    n = 101
    x0, f0 = np.zeros(n), np.r_[1.0, np.full(n - 1, 0.4)]
    s = Secant(np.arange(n))
    s.next(x0, x0 + f0)
    x1 = x0 + f0
    g1 = x1 + 0.5
    assert np.array_equal(s.next(x1, g1), g1) and s.gamma is None
    # the same with the turn taken out is a step
    s = Secant(np.arange(n))
    s.next(x0, x0 + f0)
    s.next(x1, x1 + 0.4 * f0)
    assert s.gamma is not None and abs(s.gamma - 0.4 / (0.4 - 1)) < 1e-12


def test_gamma_comes_from_the_watched_part_and_moves_the_whole_state():
    # watched: the first component (rate 0.4); the second follows it at a tenth of its size
    s = Secant(np.array([0]))
    x0, g0 = np.array([1.0, 5.0]), np.array([0.0, 5.1])        # f = (-1, 0.1)
    s.next(x0, g0)
    x1, g1 = g0, np.array([-0.4, 5.3])                         # f = (-0.4, 0.2)
    nxt = s.next(x1, g1)
    gamma = (-0.4 + 1.0) * -0.4 / (0.6 * 0.6)                  # df f / df df on the watched part
    assert abs(s.gamma - gamma) < 1e-12
    assert np.allclose(nxt, g1 - gamma * (g1 - g0))
