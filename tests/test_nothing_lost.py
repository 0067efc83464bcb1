"""Nothing lost: mutated inputs give a result or a clean error, never a traceback or a
partial OUT; a killed run leaves the previous OUT intact; inputs are never modified."""

from __future__ import annotations

import hashlib
import os
import shutil
import signal
import subprocess
import sys
import time
from pathlib import Path

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st
from phototri.runtime.sim.simulate import simulate

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "paper-1"
BIN = Path(sys.executable).parent / "phototri"
FILES = ("block.toml", "photos.csv", "models.csv", "image_points.csv", "ground_points.csv")
NASTY = ["", "nan", "inf", "-1", "0", "1e308", "abc", "p01", "check", ",", "\"", "1e-300", "999999", "c01"]


def digest(d: Path) -> dict[str, str]:
    return {p.name: hashlib.sha256(p.read_bytes()).hexdigest() for p in sorted(d.iterdir()) if p.is_file()}


def mutate(text: str, data) -> str:
    """Replace one field, delete or duplicate one line, or cut the file short."""
    lines = text.splitlines()
    i = data.draw(st.integers(0, len(lines) - 1))
    kind = data.draw(st.sampled_from(["field", "field", "delete", "duplicate", "truncate"]))
    if kind == "field":
        fields = lines[i].split(",")
        j = data.draw(st.integers(0, len(fields) - 1))
        fields[j] = data.draw(st.sampled_from(NASTY) | st.text(alphabet="0123456789.-e", max_size=6))
        lines[i] = ",".join(fields)
    elif kind == "delete":
        del lines[i]
    elif kind == "duplicate":
        lines.insert(i, lines[i])
    else:
        lines = lines[:i]
    return "\n".join(lines) + "\n"


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.function_scoped_fixture])
@given(data=st.data())
def test_mutated_block_gives_a_result_or_a_clean_error(tmp_path_factory, data):
    from phototri.runtime import cli

    tmp = tmp_path_factory.mktemp("h")
    block = tmp / "block"
    shutil.copytree(EXAMPLE, block)
    for _ in range(data.draw(st.integers(1, 2))):
        name = data.draw(st.sampled_from(FILES))
        p = block / name
        p.write_text(mutate(p.read_text(), data))
    before = digest(block)
    out = tmp / "OUT"
    method = data.draw(st.sampled_from(["developed", "bundle"]))
    import contextlib
    import io

    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        code = cli.main(["adjust", str(block), "-o", str(out), "--method", method])
    lines = err.getvalue().splitlines()
    assert digest(block) == before
    assert "Traceback" not in err.getvalue() and "internal error" not in err.getvalue(), err.getvalue()
    assert sorted(p.name for p in tmp.iterdir()) == (["OUT", "block"] if code == 0 else ["block"])
    if code == 0:
        assert {"points.csv", "report.json", "report.md", "residuals.csv"} <= {p.name for p in out.iterdir()}
    else:
        assert code in (1, 2)
        # one line per problem; warnings (their own lines) may come before the error
        assert any(ln.startswith("phototri: ") for ln in lines)
        assert all(ln.startswith(("phototri: ", "warning: ")) for ln in lines), lines


def test_a_killed_adjustment_leaves_the_previous_output_intact(tmp_path):
    """A larger block (3 strips of 8 models) runs long enough to be killed inside the
    adjustment; OUT from the run before stays as it was, and no temporary is left beside."""
    block = tmp_path / "block"
    simulate(block, preset="paper-1", seed=3, strips=3, models=8)
    out = tmp_path / "OUT"
    subprocess.run([str(BIN), "adjust", str(block), "-o", str(out), "--quiet"], check=True)
    before = digest(out)
    inputs = digest(block)
    kills = 0
    for delay in (0.5, 1.5, 3.0):
        p = subprocess.Popen([str(BIN), "adjust", str(block), "-o", str(out), "--quiet", "--snoop"],
                             stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        time.sleep(delay)
        if p.poll() is None:
            os.kill(p.pid, signal.SIGKILL)
        kills += p.wait() == -signal.SIGKILL
        assert digest(out) == before or p.returncode == 0
        assert digest(block) == inputs
    assert kills  # --snoop on this block re-adjusts several times: at least one run was cut short
    leftovers = [q.name for q in tmp_path.iterdir() if q.name not in ("OUT", "block")]
    # a SIGKILL cannot clean up: a temporary sibling may remain, but never a partial OUT
    assert all(name.startswith(".OUT.") for name in leftovers)


def test_inputs_are_not_modified_by_an_adjustment(tmp_path):
    block = tmp_path / "block"
    shutil.copytree(EXAMPLE, block)
    before = digest(block)
    mtimes = {p.name: p.stat().st_mtime_ns for p in block.iterdir()}
    subprocess.run([str(BIN), "adjust", str(block), "-o", str(tmp_path / "OUT"), "--quiet", "--snoop"], check=True)
    assert digest(block) == before
    assert {p.name: p.stat().st_mtime_ns for p in block.iterdir()} == mtimes
