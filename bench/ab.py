"""An A/B of two commits, side by side in the same run: bench/adjust.py (phototri's own
methods, no peers) and bench/kernels_py.py of a base commit against the working tree,
round by round with the order alternating, so that a slow spell of this shared machine
falls on both.

    .venv/bin/python bench/ab.py --base a261b03 [--sizes 400,1600] [--methods developed,classical,bundle]
                                 [--rounds 3] [--kernels-reps 5] [--kernels-n 1000000]

Each side runs its own bench scripts on its own package: the base as a git worktree in
build/ab/, put first on PYTHONPATH (the child prints which tree it imported). Prints per
size and method the median total time of each side and the ratio head / base, and the
same for the Python kernel paths.
"""

from __future__ import annotations

import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import tempfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
#: bench/adjust.py's stages shown: the whole run first
STAGES = ("total", "relative_orientation", "starting_values", "solve", "accuracy", "assembly")


def base_tree(rev: str) -> Path:
    """The base commit as a worktree, and a folder that holds it under the name phototri."""
    sha = subprocess.run(["git", "rev-parse", rev], cwd=ROOT, check=True, capture_output=True, text=True).stdout.strip()
    tree = ROOT / "build" / "ab" / f"tree-{sha[:12]}"
    if not tree.exists():
        subprocess.run(["git", "worktree", "add", "--detach", str(tree), sha], cwd=ROOT, check=True,
                       capture_output=True)
    pkg = ROOT / "build" / "ab" / f"pkg-{sha[:12]}"
    pkg.mkdir(parents=True, exist_ok=True)
    link = pkg / "phototri"
    if not link.exists():
        link.symlink_to(tree, target_is_directory=True)
    return tree, pkg


def env_for(pkg: Path | None) -> dict:
    env = dict(os.environ)
    if pkg is not None:
        env["PYTHONPATH"] = str(pkg) + (os.pathsep + env["PYTHONPATH"] if env.get("PYTHONPATH") else "")
    return env


def imported_from(env: dict) -> str:
    return subprocess.run([sys.executable, "-c", "import phototri, os; print(os.path.realpath(phototri.__file__))"],
                          env=env, check=True, capture_output=True, text=True).stdout.strip()


def adjust_round(tree: Path, env: dict, sizes: str, methods: str, cache: str) -> dict:
    with tempfile.TemporaryDirectory() as tmp:
        out = Path(tmp) / "adjust.json"
        subprocess.run([sys.executable, str(tree / "bench" / "adjust.py"), "--sizes", sizes, "--methods", methods,
                        "--peers", "", "--reps", "1", "--reps-large", "1", "--cache", cache,
                        "--json", str(out), "--png", str(Path(tmp) / "adjust.png")],
                       env=env, check=True, capture_output=True, text=True)
        return json.loads(out.read_text())["table"]


def kernels_round(tree: Path, env: dict, reps: int, n: int) -> dict[str, float]:
    r = subprocess.run([sys.executable, str(tree / "bench" / "kernels_py.py"), "--reps", str(reps), "--n", str(n)],
                       env=env, check=True, capture_output=True, text=True)
    rows = {}
    for line in r.stdout.splitlines():
        m = re.match(r"\|\s*([^|]+?)\s*\|\s*([0-9.]+)\s*\|", line)
        if m:
            rows[m.group(1)] = float(m.group(2))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--base", required=True, help="the commit to compare the working tree with")
    ap.add_argument("--sizes", default="400,1600")
    ap.add_argument("--methods", default="developed,classical,bundle")
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--kernels-reps", type=int, default=5, help="repetitions of bench/kernels_py.py per round (0: skip)")
    ap.add_argument("--kernels-n", type=int, default=1_000_000, help="points of bench/kernels_py.py")
    ap.add_argument("--cache", default=os.path.join(tempfile.gettempdir(), "phototri-bench-blocks"))
    a = ap.parse_args()
    tree, pkg = base_tree(a.base)
    sides = {"base": (tree, env_for(pkg)), "head": (ROOT, env_for(None))}
    for name, (t, env) in sides.items():
        print(f"# {name}: bench scripts of {t}, package {imported_from(env)}", flush=True)
    runs = {name: [] for name in sides}
    kern = {name: [] for name in sides}
    for k in range(a.rounds):
        order = list(sides) if k % 2 == 0 else list(reversed(sides))
        for name in order:
            t, env = sides[name]
            runs[name].append(adjust_round(t, env, a.sizes, a.methods, a.cache))
            if a.kernels_reps:
                kern[name].append(kernels_round(t, env, a.kernels_reps, a.kernels_n))
            print(f"# round {k + 1} {name} done", flush=True)
    print(f"\n## bench/adjust.py, seconds (median of {a.rounds} rounds): base / head (head / base)\n")
    print("| block | method | " + " | ".join(STAGES) + " |\n|---|---|" + "---|" * len(STAGES))
    for key in runs["base"][0]:
        cells = []
        for stage in STAGES:
            b = statistics.median(r[key][stage] for r in runs["base"])
            h = statistics.median(r[key][stage] for r in runs["head"])
            cells.append(f"{b:.3f} / {h:.3f} ({h / b:.2f})")
        n, m = key.split(" ", 1)
        print(f"| {n} models | {m} | " + " | ".join(cells) + " |")
    if a.kernels_reps:
        print(f"\n## bench/kernels_py.py, seconds (median of {a.rounds} rounds of {a.kernels_reps})\n")
        print("| path | base | head | head / base |\n|---|---|---|---|")
        for path in kern["base"][0]:
            if all(path in r for r in kern["head"]):
                b = statistics.median(r[path] for r in kern["base"])
                h = statistics.median(r[path] for r in kern["head"])
                print(f"| {path} | {b:.4f} | {h:.4f} | {h / b:.3f} |")


if __name__ == "__main__":
    main()
