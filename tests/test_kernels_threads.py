"""The runtime's batched C path split over threads: the same bits as one call."""

from __future__ import annotations

import numpy as np
import pytest
from aerial import inputs
from kernel_calls import KERNELS
from phototri.runtime.kernels import evaluate as K


@pytest.mark.parametrize("kernel", ["model_point_aok", "model_point_rot", "absolute_orientation_aok",
                                    "collinearity_aok"])
def test_threaded_batch_is_bit_identical(kernel, monkeypatch):
    if kernel not in KERNELS:
        pytest.skip(f"no kernel {kernel}")
    k = K.Kernels("batch")
    n = 3001
    args = inputs(kernel, n, np.random.default_rng(8))
    shared = {a: np.asarray(args[a])[0] for a, _, per_point in KERNELS[kernel][1] if not per_point}
    args = {**args, **shared}
    monkeypatch.setattr(K, "THREAD_MIN", 10**9)
    one = k._native(kernel, args, n)
    monkeypatch.setattr(K, "_threads", lambda m: 3)  # uneven parts, more than the cores
    split = k._native(kernel, args, n)
    for a, b in zip(one, split):
        assert np.array_equal(a, b)


def test_threaded_segments_are_bit_identical(monkeypatch):
    """evaluate_segments (the adjustments' stacked calls, one rotation per model) split into
    groups of whole segments per thread: the same bits as one thread."""
    kernel = "model_point_rot"
    k = K.Kernels("batch")
    counts = [7, 1, 300, 12, 0, 45, 90]
    n = sum(counts)
    args = inputs(kernel, n, np.random.default_rng(10))
    per = {a: pp for a, _, pp in KERNELS[kernel][1]}
    seg = {a: (np.asarray(args[a]) if per[a] else np.asarray(args[a])[:len(counts)]) for a in per}
    jac = ((KERNELS[kernel][2][0][0], (next(a for a in per if per[a]),)),)
    monkeypatch.setattr(K, "_threads", lambda m: 1)
    one = k.evaluate_segments(kernel, jac, counts, **seg)
    monkeypatch.setattr(K, "_threads", lambda m: 3)
    split = k.evaluate_segments(kernel, jac, counts, **seg)
    for a, b in zip(one[0] + one[1], split[0] + split[1]):
        assert np.array_equal(a, b)
    single = k.evaluate(kernel, jac, **{a: (np.asarray(x)[:7] if per[a] else np.asarray(x)[0]) for a, x in seg.items()})
    assert np.array_equal(single[0][0], one[0][0][:7])


@pytest.mark.parametrize("kernel", ["model_point_rot", "absolute_orientation_aok", "collinearity_aok",
                                    "rotation_aok", "angles_from_rotation_aok"])
def test_segments_are_the_per_segment_evaluations(kernel):
    """evaluate_segments in one C call (phototri_<name>_segments, or _rows for a kernel
    without per-point inputs), a shared argument given once for all segments or a row per
    segment: the bits of evaluate() segment by segment."""
    if kernel not in KERNELS:
        pytest.skip(f"no kernel {kernel}")
    k = K.Kernels("batch")
    table = KERNELS[kernel][1]
    batched = any(pp for _, _, pp in table)
    counts = [4, 0, 1, 70, 3] if batched else [1] * 9
    n = sum(counts)
    args = inputs(kernel, n, np.random.default_rng(11))
    seg = {a: (np.asarray(args[a]) if pp else np.asarray(args[a])[:len(counts)]) for a, _, pp in table}
    once = next((a for a, _, pp in table if not pp), None)
    if batched and once is not None:
        seg[once] = np.asarray(args[once])[0]  # common to every segment
    first = next(a for a, _, pp in table if pp or not batched)
    jac = ((KERNELS[kernel][2][0][0], (first,)),) if k._declared(kernel, KERNELS[kernel][2][0][0], (first,)) else ()
    got = k.evaluate_segments(kernel, jac, counts, **seg)
    start = np.concatenate([[0], np.cumsum(counts)])
    for s_, c in enumerate(counts):
        if not c:
            continue
        one = {a: (seg[a][start[s_]:start[s_ + 1]] if pp else seg[a] if batched and a == once else seg[a][s_])
               for a, _, pp in table}
        want = k.evaluate(kernel, jac, **one)
        rows = slice(start[s_], start[s_ + 1])
        for a, b in zip(got[0] + got[1], want[0] + want[1]):
            assert np.array_equal(a[rows], np.asarray(b).reshape(a[rows].shape)), f"{kernel} segment {s_}"


def test_contiguous_inputs_are_not_copied(monkeypatch):
    """An input that is already C-contiguous float64 goes to C as it is."""
    k = K.Kernels("batch")
    n = 50
    args = inputs("model_point_rot", n, np.random.default_rng(9))
    args = {a: (np.ascontiguousarray(args[a], dtype=np.float64) if per_point else np.asarray(args[a])[0])
            for a, _, per_point in KERNELS["model_point_rot"][1]}
    seen = []
    real = np.ascontiguousarray

    def spy(x, dtype=None):
        out = real(x, dtype=dtype)
        if isinstance(x, np.ndarray) and x.ndim:
            seen.append(np.shares_memory(out, x))
        return out

    monkeypatch.setattr(K.np, "ascontiguousarray", spy)
    k._native("model_point_rot", args, n)
    assert seen and all(seen)
