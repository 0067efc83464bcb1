"""The ``phototri`` command line."""

from __future__ import annotations

import argparse
import json
import sys

from .. import __version__
from ..generated import C_DIR


def _kernels(args) -> int:
    manifest = json.loads((C_DIR.parent / "manifest.json").read_text())
    for name, meta in manifest["kernels"].items():
        batch = " (+ _batch)" if meta["batched"] else ""
        print(f"{name}{batch}: {meta['ops_text']}")
    return 0


def _build(args) -> int:
    from .native import BuildError, library_path

    try:
        print(library_path())
    except BuildError as e:
        print(f"phototri: {e}", file=sys.stderr)
        return 1
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="phototri", description="Rigorous aerial triangulation from independent models.")
    ap.add_argument("--version", action="version", version=f"phototri {__version__}")
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("kernels", help="list the generated kernels and their operation counts").set_defaults(run=_kernels)
    sub.add_parser("build", help="compile the generated C kernels; print the library's path").set_defaults(run=_build)
    args = ap.parse_args(argv)
    return args.run(args)


if __name__ == "__main__":
    sys.exit(main())
