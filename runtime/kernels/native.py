"""Compile the generated C kernels into one shared library, for casadi.external and ctypes.

The library is built once per content: its file name carries a hash of the sources,
the compiler and the flags, so a stale build is never loaded. It goes to
``$PHOTOTRI_BUILD_DIR`` if set, else ``~/.cache/phototri``. The build is written to a
temporary name and renamed, so a concurrent or interrupted build never leaves a
half-written library behind.
"""

from __future__ import annotations

import hashlib
import os
import shutil
import subprocess
import tempfile
from pathlib import Path

from ...generated import C_DIR

CFLAGS = ("-std=c99", "-O2", "-fPIC", "-shared")


class BuildError(RuntimeError):
    pass


def compiler() -> str | None:
    """The C compiler to use: $CC, else cc or gcc on PATH (None when there is none)."""
    for cand in (os.environ.get("CC"), "cc", "gcc"):
        if cand and shutil.which(cand):
            return cand
    return None


def sources() -> list[Path]:
    return sorted(C_DIR.glob("*.c"))


def build_dir() -> Path:
    return Path(os.environ.get("PHOTOTRI_BUILD_DIR") or Path.home() / ".cache" / "phototri")


def library_path(cc: str | None = None, flags: tuple[str, ...] = CFLAGS) -> Path:
    """Path of the compiled kernel library, building it if needed."""
    cc = cc or compiler()
    if cc is None:
        raise BuildError("no C compiler found (set CC, or install gcc): the generated C kernels cannot be built")
    h = hashlib.sha256()
    for p in sources() + sorted(C_DIR.glob("*.h")):
        h.update(p.name.encode())
        h.update(p.read_bytes())
    h.update(" ".join((cc,) + tuple(flags)).encode())
    out = build_dir() / f"libphototri_kernels-{h.hexdigest()[:16]}.so"
    if out.exists():
        return out
    out.parent.mkdir(parents=True, exist_ok=True)
    fd, tmp = tempfile.mkstemp(prefix=out.name + ".", dir=out.parent)
    os.close(fd)
    try:
        cmd = [cc, *flags, "-I", str(C_DIR), *map(str, sources()), "-o", tmp, "-lm"]
        r = subprocess.run(cmd, capture_output=True, text=True)
        if r.returncode != 0:
            raise BuildError(f"building the kernels failed: {' '.join(cmd)}\n{r.stderr}")
        os.replace(tmp, out)
    finally:
        if os.path.exists(tmp):
            os.unlink(tmp)
    return out


def casadi_function(kernel: str, library: Path | None = None):
    """The generated kernel as a casadi.Function (casadi.external on the compiled library).

    ``kernel`` is the name without prefix, e.g. "model_point_aok"; the Function's
    Jacobian is the generated one (jac_phototri_<kernel>_casadi), not CasADi's AD.
    """
    import casadi

    return casadi.external(f"phototri_{kernel}_casadi", str(library or library_path()))
