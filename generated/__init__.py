"""generated from derive/__init__.py by templates/generated_init.py.jinja; do not edit; run `make generate`.

Everything in this folder is emitted by ``make generate``: c/ (C99 kernels), python/
(numpy kernels), docs/ (the derivations), manifest.json (tool versions, kernel list).
"""

from pathlib import Path

#: Folder of the generated C sources and headers.
C_DIR = Path(__file__).resolve().parent / "c"
