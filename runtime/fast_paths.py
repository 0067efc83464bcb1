"""The optional fast paths: ENABLED unless PHOTOTRI_FAST_PATHS=0 is in the environment when
this module is first imported (or ENABLED is set to False, as tests/test_fast_paths_off.py
does). Each replaces a general route by a faster one that gives the same solution to
rounding; off, every adjustment takes the general routes, as a check on the fast ones
(slow: the cofactors then cost quadratic in the block, so for small blocks):

* the point elimination (schur.PointSchur: its levels or fronts, the null space, the
  clusters' structured inverses) -> the sparse QR of the whole bordered system (KKT);
* the cofactors from the point elimination or gauss_helmert._cofactors_schur -> a solve
  for every column asked (GaussHelmert.cofactors_by_columns);
* the Cholesky elimination of a matrix known to be definite (BlockTridiagonal,
  multifrontal.Multifrontal: the starting values' reduced system) -> the LU path;
* the generated C kernels (kernels.Kernels, backend "auto") -> the generated numpy kernels.

The developed method's secant step is not among them: it is the block's own option
(options.accelerate), and changes the path of the iteration, not how a step is solved.
"""

import os

ENABLED = os.environ.get("PHOTOTRI_FAST_PATHS", "1") != "0"
