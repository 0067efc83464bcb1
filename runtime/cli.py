"""The ``phototri`` command line.

Exit status: 0 success, 2 bad input (one line per problem on stderr, nothing written),
1 a failure during the adjustment. No traceback unless --debug.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from .. import __version__
from ..generated import C_DIR
from . import pipeline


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


def _adjust(args) -> int:
    from . import output
    from .block import BlockError, read_block
    from .developed import AdjustmentError
    from .relative_orientation import OrientationError
    from . import snooping, validate
    from .start import StartError

    def say(msg):
        if not args.quiet:
            print(msg, file=sys.stderr)

    try:
        out = Path(args.out)
        output.check_destination(out, Path(args.block))
        block = read_block(args.block)
        validate.validate(block, args.method, args.snoop or args.robust)
        for w in block.warnings:
            say(f"warning: {w}")

        def adjust(b):
            return pipeline.run(b, method=args.method, log=say if sys.stderr.isatty() and not args.quiet else None,
                                full_correlation=True if args.correlation else None)

        res = snooping.snoop(block, adjust) if args.snoop else snooping.robust(block, adjust) if args.robust \
            else adjust(block)
        for w in res.warnings[len(block.warnings):]:
            say(f"warning: {w}")
        output.write(out, output.files(res))
    except (BlockError, output.OutputError) as e:
        for line in str(e).splitlines():
            print(f"phototri: {line}", file=sys.stderr)
        return 2
    except (OrientationError, StartError, AdjustmentError, snooping.SnoopError) as e:
        print(f"phototri: {e}", file=sys.stderr)
        return 1
    if not args.quiet:
        print(output.report_md(res, output.report_json(res)) if args.print_report else
              f"wrote {out}: {res.method}, sigma0 {res.adjusted.sigma0:.3f}, {len(res.adjusted.history)} iterations, "
              + (f"check m_x {res.check['m_x']:.3f} m_y {res.check['m_y']:.3f} m_z {res.check['m_z']:.3f} m"
                 if res.check["n"] else "no check points"))
    return 0


def main(argv=None) -> int:
    ap = argparse.ArgumentParser(prog="phototri", description="Rigorous aerial triangulation from independent models.")
    ap.add_argument("--version", action="version", version=f"phototri {__version__}")
    ap.add_argument("--debug", action="store_true", help="show tracebacks")
    sub = ap.add_subparsers(dest="command", required=True)
    sub.add_parser("kernels", help="list the generated kernels and their operation counts").set_defaults(run=_kernels)
    sub.add_parser("build", help="compile the generated C kernels; print the library's path").set_defaults(run=_build)
    p = sub.add_parser("adjust", help="adjust a block directory (docs/format.md)")
    p.add_argument("block", help="block directory")
    p.add_argument("-o", "--out", required=True, help="output directory (written whole, never inside BLOCK)")
    p.add_argument("--method", choices=list(pipeline.METHODS), default="developed",
                   help="developed (the paper's method, default), classical, bundle, polynomial")
    p.add_argument("--quiet", action="store_true", help="print nothing but errors")
    p.add_argument("--print-report", action="store_true", help="print report.md when done")
    p.add_argument("--correlation", action="store_true",
                   help="write the full correlation matrix of the unknowns (default: only up to 1500 unknowns)")
    g = p.add_mutually_exclusive_group()
    g.add_argument("--snoop", action="store_true",
                   help="data snooping: remove the worst observation failing the w-test, re-adjust, repeat "
                        "(developed and bundle)")
    g.add_argument("--robust", action="store_true",
                   help="the Danish method: down-weight observations failing the w-test, re-adjust, repeat "
                        "(developed and bundle)")
    p.set_defaults(run=_adjust)
    from . import simulate

    p = sub.add_parser("simulate", help="write a simulated block directory (the paper's settings, or a block)")
    simulate.add_arguments(p)
    p.set_defaults(run=simulate.run)
    from . import experiment

    p = sub.add_parser("experiment", help="the paper's experiment by Monte Carlo: every method on its three settings")
    experiment.add_arguments(p)
    p.set_defaults(run=experiment.run)
    args = ap.parse_args(argv)
    if args.debug:
        return args.run(args)
    try:
        return args.run(args)
    except KeyboardInterrupt:
        return 130
    except Exception as e:  # an unexpected failure: one line, not a traceback
        print(f"phototri: internal error: {type(e).__name__}: {e} (run with --debug for the traceback)",
              file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
