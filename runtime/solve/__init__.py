"""The Gauss-Helmert engine (eqs 1-12) and its linear algebra: the bordered system, the
elimination of the points, the factorisation of the reduced system, the iteration driver."""
