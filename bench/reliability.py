"""Monte Carlo of blunder detection by the outlier test (docs/reliability.md).

Each trial simulates a block (phototri simulate, the paper's geometry, image noise only),
puts one blunder of k sigma into a random image coordinate of a random row and adjusts
it; the blunder counts as detected when some test statistic exceeds the method's critical
value (Baarda's w for the bundle, Pope's tau for the developed method), located when the
largest one is on the blundered point, identified when it is the blundered coordinate
itself. The same figures are given for the trials whose blunder the geometry can reveal:
its minimal detectable bias delta0 sigma / sqrt(r) (Baarda; delta0 = 4.13 for alpha0 =
0.001 and power 0.80) is at most the blunder, i.e. r >= (4.13 / k)^2. A coordinate with a
smaller redundancy number r (the x-parallax of a point on two rays is its height) is
not checked by the block, whatever the test. Trials without a blunder give the
false-alarm rate (any statistic above the critical value in the block) and the
per-observation rate (to compare with the test's nominal alpha0).

    .venv/bin/python bench/reliability.py --trials 200 --method bundle|developed --json OUT.json
"""

from __future__ import annotations

import argparse
import json
import sys
import tempfile
from dataclasses import replace
from pathlib import Path

import numpy as np
from phototri.runtime import pipeline
from phototri.runtime.io.block import read_block
from phototri.runtime.kernels.evaluate import Kernels
from phototri.runtime.quality.reliability import CRITICAL_W, critical_value, test_name, tested
from phototri.runtime.sim.simulate import simulate

FIGURES = ("detected", "point_located", "identified")
DELTA0 = 4.13   # Baarda's non-centrality for alpha0 = 0.001 and power 0.80


def detectable(r: float, k_sigma: float) -> bool:
    """The blunder is at least the coordinate's minimal detectable bias."""
    return r > 0 and DELTA0 / np.sqrt(r) <= k_sigma


def block_for(seed: int, preset: str, tmp: Path):
    d = tmp / f"{preset}-{seed}"
    if not d.exists():
        simulate(d, preset=preset, seed=seed, distortion_mm=0.0, smear_mm=0.0)
    return read_block(d)


def trial(seed: int, k_sigma: float | None, preset: str, method: str, kernels, tmp: Path) -> dict:
    """One block; k_sigma None: no blunder."""
    block = block_for(seed, preset, tmp)
    rng = np.random.default_rng(10_000 + seed)
    target = None
    if k_sigma is not None:
        i = int(rng.integers(len(block.observations)))
        coord = "xy"[int(rng.integers(2))]
        o = block.observations[i]
        sign = 1.0 if rng.random() < 0.5 else -1.0
        o2 = replace(o, **{coord: getattr(o, coord) + sign * k_sigma * (o.sx if coord == "x" else o.sy)})
        obs = list(block.observations)
        obs[i] = o2
        block = replace(block, observations=obs, warnings=list(block.warnings))
        target = (o.photo, o.point, o.model or "", coord)
    res = pipeline.run(block, method=method, kernels=kernels)
    rows = tested(res)
    critical = critical_value(res.adjusted)
    over = [t for t in rows if abs(t["w"]) > critical]
    worst = max(rows, key=lambda t: abs(t["w"]))
    key = (worst["photo"], worst["point"], worst["model"], worst["coordinate"])
    r_target = next((t["r"] for t in rows if target and (t["photo"], t["point"], t["model"], t["coordinate"]) == target),
                    0.0)  # not tested: no redundancy, or the point is in no model
    # The independent-model methods meet a y-parallax blunder first in the relative orientation
    # (its own w-test on the y-parallaxes, reliability.orientation_warnings): a model's worst point
    # above the critical value counts there, before the adjustment.
    ro = [(float(np.nanmax(np.abs(m.ro.w_parallax))), m.points[int(np.nanargmax(np.abs(m.ro.w_parallax)))])
          for m in res.models if getattr(m.ro, "w_parallax", None) is not None]
    ro_over = [p for w, p in ro if w > CRITICAL_W]
    located = bool(over) and target is not None and key[1] == target[1]
    return {"seed": seed, "k": k_sigma, "n": len(rows), "n_over": len(over), "r": r_target, "critical": critical,
            "test": test_name(res.adjusted),
            "detected": bool(over), "identified": bool(over) and key == target, "point_located": located,
            "detected_by_either_stage": bool(over) or bool(ro_over),
            "located_by_either_stage": located or (target is not None and target[1] in ro_over)}


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--trials", type=int, default=100)
    ap.add_argument("--sigmas", type=float, nargs="+", default=[10, 20, 30, 50])
    ap.add_argument("--preset", default="paper-1")
    ap.add_argument("--method", default="bundle", choices=["developed", "bundle"])
    ap.add_argument("--json", help="write the figures here too")
    args = ap.parse_args(argv)
    kernels = Kernels()
    out = {"preset": args.preset, "method": args.method, "trials": args.trials,
           "blunders": {}, "no_blunder": {}}
    with tempfile.TemporaryDirectory() as t:
        tmp = Path(t)
        for k in args.sigmas:
            rs = [trial(s, k, args.preset, args.method, kernels, tmp) for s in range(1, args.trials + 1)]
            ok = [r for r in rs if detectable(r["r"], k)]
            fig = {f: sum(r[f] for r in rs) / len(rs) for f in FIGURES}
            fig.update({f"{f}_if_detectable": sum(r[f] for r in ok) / max(len(ok), 1) for f in FIGURES})
            fig["detectable_trials"] = len(ok)
            if args.method == "developed":
                fig.update({f: sum(r[f] for r in rs) / len(rs) for f in ("detected_by_either_stage",
                                                                        "located_by_either_stage")})
            out["blunders"][str(k)] = fig
            print(f"{k:g} sigma: " + ", ".join(f"{f} {v:.3g}" for f, v in out["blunders"][str(k)].items()),
                  flush=True)
        rs = [trial(s, None, args.preset, args.method, kernels, tmp) for s in range(1, args.trials + 1)]
        out["test"] = sorted({r["test"] for r in rs})
        out["critical_values"] = sorted({r["critical"] for r in rs})
        out["no_blunder"] = {"blocks_with_a_false_alarm": sum(r["detected"] for r in rs) / len(rs),
                             "blocks_with_a_false_alarm_either_stage":
                                 sum(r["detected_by_either_stage"] for r in rs) / len(rs),
                             "per_observation": sum(r["n_over"] for r in rs) / sum(r["n"] for r in rs),
                             "observations_per_block": sum(r["n"] for r in rs) / len(rs)}
        print("no blunder: " + json.dumps(out["no_blunder"]), flush=True)
    if args.json:
        Path(args.json).write_text(json.dumps(out, indent=2) + "\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
