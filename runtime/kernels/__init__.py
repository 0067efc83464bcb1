"""The generated kernels at run time: compiling the generated C (native) and calling it,
batched over points (evaluate)."""
