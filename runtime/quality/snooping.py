"""Gross-error handling by re-adjustment: iterative data snooping (--snoop) and the Danish
method (--robust), for the methods that correct the image coordinates (developed, bundle).

Both act on the block's image rows and re-run the whole pipeline, so relative orientation,
model formation and the starting values are redone without the suspect measurement. A
row without model_id serves several models; before it is touched it is split into one
copy per model (each model's own measurement, as the independent-model methods take it
anyway), so that only the copy that failed is removed or down-weighted.
"""

from __future__ import annotations

import math
from dataclasses import replace

from ..io.block import Block, ImageObs
from .reliability import critical_value, test_name, tested

MAX_REMOVED_SHARE = 0.1   # snooping stops after removing this share of the image rows
DANISH_ITERATIONS = 10
MIN_WEIGHT = 1e-8         # a down-weighted coordinate keeps at least this weight (sigma x 1e4)


class SnoopError(Exception):
    pass


def _split_shared(block: Block, obs: ImageObs) -> list[ImageObs]:
    """The rows standing for obs: itself, or one copy per model of its photo."""
    if obs.model is not None:
        return [obs]
    return [replace(obs, model=m.id) for m in block.models if obs.photo in (m.left, m.right)]


def _locate(block: Block, photo: str, point: str, model: str) -> tuple[list[ImageObs], int]:
    """The observations with one row split so that (photo, point, model) is a row of its own;
    and the index of that row."""
    want = model or None
    obs = list(block.observations)
    for i, o in enumerate(obs):
        if o.photo == photo and o.point == point and (o.model == want or (o.model is None and want is not None)):
            if o.model == want:
                return obs, i
            copies = _split_shared(block, o)
            obs[i:i + 1] = copies
            return obs, i + [c.model for c in copies].index(want)
    raise SnoopError(f"no image row for photo '{photo}', point '{point}', model '{model}'")


def _critical(res, critical):
    """The given critical value, or that of the result's outlier test (w or tau)."""
    return critical_value(res.adjusted) if critical is None else critical


def _worst(res, critical):
    rows = [t for t in tested(res) if abs(t["w"]) > critical]
    return max(rows, key=lambda t: abs(t["w"])) if rows else None


def snoop(block: Block, adjust, critical: float | None = None):
    """Remove the worst observation above the critical value and re-adjust, until none is
    left above it. adjust(block) -> pipeline.Result. The result's ``reliability`` lists
    every removal with its w."""
    limit = max(1, int(MAX_REMOVED_SHARE * len(block.observations)))
    entries = []
    res = adjust(block)
    while (worst := _worst(res, c := _critical(res, critical))) is not None:
        if len(entries) >= limit:
            res.warnings.append(f"data snooping stopped after removing {limit} image rows "
                                f"({MAX_REMOVED_SHARE:.0%}); observations still fail the {test_name(res.adjusted)}")
            break
        obs, i = _locate(block, worst["photo"], worst["point"], worst["model"])
        o = obs.pop(i)
        entries.append({"photo": o.photo, "point": o.point, "model": o.model or "", "line": o.line,
                        "coordinate": worst["coordinate"], "w": worst["w"], "v_mm": worst["v_mm"],
                        "why": f"removed image_points.csv line {o.line} (photo '{o.photo}', point '{o.point}'"
                               + (f", model '{o.model}'" if o.model else "")
                               + f"): |w| of {worst['coordinate']} = {abs(worst['w']):.2f} > {c}, "
                                 "the largest"})
        block = replace(block, observations=obs, warnings=list(block.warnings))
        res = adjust(block)
    c = _critical(res, critical)
    res.reliability = {"method": "data snooping", "critical_value": c, "entries": entries,
                       "note": f"{len(entries)} observations removed, one at a time, the worst |w| > {c} first"}
    return res


def robust(block: Block, adjust, critical: float | None = None):
    """The Danish method: after each adjustment, every image coordinate with |w| > c has its
    weight multiplied by exp(-|w| / c) (its sigma divided by the square root of that);
    repeat until no coordinate exceeds c or DANISH_ITERATIONS re-adjustments are done."""
    factors: dict[tuple, list[float]] = {}   # (photo, point, model) -> weight factors of x, y
    worst_w: dict[tuple, list[float]] = {}
    res = adjust(block)
    base = block
    critical = _critical(res, critical)  # the first adjustment's, held for the whole reweighting
    for it in range(DANISH_ITERATIONS):
        over = [t for t in tested(res) if abs(t["w"]) > critical]
        if not over:
            break
        for t in over:
            key = (t["photo"], t["point"], t["model"] or None)
            k = "xy".index(t["coordinate"])
            f = factors.setdefault(key, [1.0, 1.0])
            f[k] = max(MIN_WEIGHT, f[k] * math.exp(-abs(t["w"]) / critical))
            ww = worst_w.setdefault(key, [0.0, 0.0])
            ww[k] = max(ww[k], abs(t["w"]))
        obs = list(base.observations)
        for key in factors:
            if not any(o.photo == key[0] and o.point == key[1] and o.model == key[2] for o in obs):
                obs, _ = _locate(replace(base, observations=obs), *key[:2], key[2] or "")
        obs = [_weighted(o, factors.get((o.photo, o.point, o.model))) for o in obs]
        res = adjust(replace(base, observations=obs, warnings=list(base.warnings)))
    else:
        if any(abs(t["w"]) > critical for t in tested(res)):
            res.warnings.append(f"the Danish method did not settle in {DANISH_ITERATIONS} re-adjustments")
    entries = []
    for key, f in factors.items():
        for k in range(2):
            if f[k] < 1.0:
                entries.append({"photo": key[0], "point": key[1], "model": key[2] or "", "coordinate": "xy"[k],
                                "weight_factor": f[k], "max_w": worst_w[key][k],
                                "why": f"down-weighted {'xy'[k]} of photo '{key[0]}', point '{key[1]}'"
                                       + (f", model '{key[2]}'" if key[2] else "")
                                       + f" to {f[k]:.2g} of its weight: |w| reached {worst_w[key][k]:.2f} > "
                                         f"{critical}"})
    res.reliability = {"method": "Danish method", "critical_value": critical, "entries": entries,
                       "note": f"{len(entries)} image coordinates down-weighted by exp(-|w|/{critical}) per "
                               "re-adjustment while |w| exceeded the critical value"}
    return res


def _weighted(o: ImageObs, f) -> ImageObs:
    if f is None:
        return o
    return replace(o, sx=o.sx / math.sqrt(f[0]), sy=o.sy / math.sqrt(f[1]))
