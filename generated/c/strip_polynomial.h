/* generated from derive/strip_polynomial.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_STRIP_POLYNOMIAL_H
#define PHOTOTRI_STRIP_POLYNOMIAL_H

#include <stddef.h>

#ifndef PHOTOTRI_RESTRICT
#ifdef __cplusplus
#define PHOTOTRI_RESTRICT __restrict__
#else
#define PHOTOTRI_RESTRICT restrict
#endif
#endif

/* CasADi's external-function ABI: casadi_int must be long long int (casadi issue 2616). */
#ifndef casadi_real
#define casadi_real double
#endif
#ifndef casadi_int
#define casadi_int long long int
#endif

#ifdef __cplusplus
extern "C" {
#endif

/**
 * phototri_strip_polynomial: Second-degree (conformal planimetric, quadratic height) correction of strip coordinates.
 *
 * X + iY = x + iy + (a0 + i b0) + (a1 + i a2)(x + iy) + (a3 + i a4)(x + iy)^2; Z = z + c0
 * + c1 x + c2 y + c3 x^2 + c4 x y. Coefficients (a0, b0, a1, a2, a3, a4, c0, c1, c2, c3,
 * c4); x, y, z reduced strip coordinates.
 *
 * Inputs (const double *, row-major):
 *   p[3]           [reduced strip units] strip coordinates (x, y, z) (per point)
 *   coef[11]       [1] polynomial coefficients (a0, b0, a1, a2, a3, a4, c0, c1, c2, c3, c4)
 * Outputs (double *, row-major, all written):
 *   P[3]           3 values [reduced strip units]: corrected coordinates (X, Y, Z)
 *   P_D_coef[33]   3x11 Jacobian, row-major: [11*i + j] = d P[i] / d col j; 3x11: columns in coefficient order
 *   P_D_p[9]       3x3 Jacobian, row-major: [3*i + j] = d P[i] / d col j; 3x3: columns x, y, z
 * Operations: 26 add/sub, 27 mul
 */
void phototri_strip_polynomial(const double *PHOTOTRI_RESTRICT p, const double *PHOTOTRI_RESTRICT coef, double *PHOTOTRI_RESTRICT P, double *PHOTOTRI_RESTRICT P_D_coef, double *PHOTOTRI_RESTRICT P_D_p);

/* phototri_strip_polynomial over n points: per-point inputs (p) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 26 add/sub, 27 mul. */
void phototri_strip_polynomial_batch(size_t n, const double *PHOTOTRI_RESTRICT p, const double *PHOTOTRI_RESTRICT coef, double *PHOTOTRI_RESTRICT P, double *PHOTOTRI_RESTRICT P_D_coef, double *PHOTOTRI_RESTRICT P_D_p);

/* CasADi external phototri_strip_polynomial_casadi: inputs p, coef (column vectors), outputs
 * P (the values); jac_phototri_strip_polynomial_casadi returns the generated Jacobian
 * blocks with their sparsity. Load with casadi.external("phototri_strip_polynomial_casadi", path). */
int phototri_strip_polynomial_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int phototri_strip_polynomial_casadi_n_in(void);
casadi_int phototri_strip_polynomial_casadi_n_out(void);
const char *phototri_strip_polynomial_casadi_name_in(casadi_int i);
const char *phototri_strip_polynomial_casadi_name_out(casadi_int i);
const casadi_int *phototri_strip_polynomial_casadi_sparsity_in(casadi_int i);
const casadi_int *phototri_strip_polynomial_casadi_sparsity_out(casadi_int i);
int phototri_strip_polynomial_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);
int jac_phototri_strip_polynomial_casadi(const casadi_real **arg, casadi_real **res, casadi_int *iw, casadi_real *w, int mem);
casadi_int jac_phototri_strip_polynomial_casadi_n_in(void);
casadi_int jac_phototri_strip_polynomial_casadi_n_out(void);
const char *jac_phototri_strip_polynomial_casadi_name_in(casadi_int i);
const char *jac_phototri_strip_polynomial_casadi_name_out(casadi_int i);
const casadi_int *jac_phototri_strip_polynomial_casadi_sparsity_in(casadi_int i);
const casadi_int *jac_phototri_strip_polynomial_casadi_sparsity_out(casadi_int i);
int jac_phototri_strip_polynomial_casadi_work(casadi_int *sz_arg, casadi_int *sz_res, casadi_int *sz_iw, casadi_int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_STRIP_POLYNOMIAL_H */
