"""The runtime: reads a block, forms its models, adjusts it by any method and reports.

Packages, in the direction the data flows (each imports only from those before it):
io (the block), kernels (the generated code), solve (the Gauss-Helmert engine), models
(relative orientation, model formation, starting values), methods (one module each),
quality (tests and reliability), then pipeline.py (a block to a result), report (the
outputs), sim (simulation and the experiment) and cli.py."""

# numpy imports numpy.ma lazily, on the first call of np.median or np.unique: it comes with
# the runtime's other imports instead, so that the first adjustment in a process does not
# pay for it inside its relative orientation (a large share of a small block's time)
import numpy.ma  # noqa: E402,F401
