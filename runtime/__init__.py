"""The runtime: builds the generated C kernels, loads them into CasADi, and (in later
issues) forms the models and solves the adjustment."""

# numpy imports numpy.ma lazily, on the first call of np.median or np.unique (11 ms, a third
# of a 4-model adjustment): it comes with the runtime's other imports instead, so that the
# first adjustment in a process does not pay for it inside its relative orientation
import numpy.ma  # noqa: E402,F401
