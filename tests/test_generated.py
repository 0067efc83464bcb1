"""generated/ is exactly what derive/ and templates/ produce, whatever the hash seed, and
its files carry the banner and nothing that churns."""

from __future__ import annotations

import os
import re
import subprocess
import sys
from pathlib import Path

import pytest

from phototri.templates import render

ROOT = Path(__file__).resolve().parents[1]
GENERATED = ROOT / "generated"


@pytest.fixture(scope="module")
def regenerated(tmp_path_factory):
    """A fresh tree, generated in another process with another string-hash seed."""
    out = tmp_path_factory.mktemp("gen") / "generated"
    env = dict(os.environ, PYTHONHASHSEED="4242")
    subprocess.run([sys.executable, "-m", "phototri.templates.render", "--out", str(out)], env=env, check=True,
                   capture_output=True)
    return out


def test_generated_tree_is_current_and_deterministic(regenerated):
    files = {str(p.relative_to(regenerated)): p.read_text() for p in regenerated.rglob("*") if p.is_file()}
    problems = render.check_tree(files, GENERATED)
    assert not problems, "".join(problems)[:5000]


def test_check_mode_reports_a_stale_tree(regenerated, tmp_path):
    stale = tmp_path / "generated"
    subprocess.run(["cp", "-r", str(regenerated), str(stale)], check=True)
    p = stale / "c" / "model_point.c"
    p.write_text(p.read_text().replace("N*X1", "N*X1*1.0000001", 1))
    (stale / "c" / "old_kernel.c").write_text("")
    files = {str(q.relative_to(regenerated)): q.read_text() for q in regenerated.rglob("*") if q.is_file()}
    problems = "".join(render.check_tree(files, stale))
    assert "N*X1*1.0000001" in problems and "old_kernel.c" in problems


def test_every_file_names_its_source_and_no_timestamp():
    for p in GENERATED.rglob("*"):
        if not p.is_file() or p.name == "manifest.json" or "__pycache__" in p.parts:
            continue
        text = p.read_text()
        head = "\n".join(text.splitlines()[:3])
        assert re.search(r"generated from derive/\w+\.py by templates/[\w/.]+\.jinja; do not edit; run `make generate`",
                         head), p
        assert not re.search(r"20\d\d-\d\d-\d\d|\d\d:\d\d:\d\d", text), f"{p}: looks like a timestamp"
        assert "sympy" not in head.lower() or "version" not in head.lower()


def test_manifest_holds_the_tool_versions():
    import json

    import jinja2
    import sympy

    m = json.loads((GENERATED / "manifest.json").read_text())
    assert m["tools"]["sympy"] == sympy.__version__ and m["tools"]["jinja2"] == jinja2.__version__


def test_templates_use_strict_undefined():
    import jinja2

    env = render._env()
    assert env.undefined is jinja2.StrictUndefined
    with pytest.raises(jinja2.UndefinedError):
        env.from_string("{{ missing }}").render()
