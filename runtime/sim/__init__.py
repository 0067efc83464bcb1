"""Simulated blocks (the paper's settings) and the paper's experiment by Monte Carlo."""
