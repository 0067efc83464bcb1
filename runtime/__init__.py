"""The runtime: builds the generated C kernels, loads them into CasADi, and (in later
issues) forms the models and solves the adjustment."""
