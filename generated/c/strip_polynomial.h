/* generated from derive/strip_polynomial.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_STRIP_POLYNOMIAL_H
#define PHOTOTRI_STRIP_POLYNOMIAL_H

#include <stddef.h>

#ifndef PHOTOTRI_RESTRICT
#if defined(__cplusplus) && defined(_MSC_VER)
#define PHOTOTRI_RESTRICT __restrict
#elif defined(__cplusplus)
#define PHOTOTRI_RESTRICT __restrict__
#else
#define PHOTOTRI_RESTRICT restrict
#endif
#endif

/* The CasADi entry points follow CasADi's external-function ABI with casadi_real = double
 * and casadi_int = long long int (64-bit; casadi issue 2616), written out here so that
 * this header defines no casadi_* names of its own. */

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

/* phototri_strip_polynomial_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_strip_polynomial_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT p, const double *PHOTOTRI_RESTRICT coef, double *PHOTOTRI_RESTRICT P, double *PHOTOTRI_RESTRICT P_D_coef, double *PHOTOTRI_RESTRICT P_D_p);

/* CasADi external entry points (load with casadi.external("phototri_strip_polynomial_casadi", path)):
 * phototri_strip_polynomial_casadi: inputs p, coef, each argument as a column vector of
 * its values (a matrix in row-major order, as under Inputs); outputs P, the values as
 * column vectors (likewise). jac_phototri_strip_polynomial_casadi: inputs the same
 * arguments, then the nominal outputs out_P (ignored); outputs jac_P_p (3x3, 7 nonzeros),
 * jac_P_coef (3x11, 15 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and
 * every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_strip_polynomial_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_strip_polynomial_casadi_n_in(void);
long long int phototri_strip_polynomial_casadi_n_out(void);
const char *phototri_strip_polynomial_casadi_name_in(long long int i);
const char *phototri_strip_polynomial_casadi_name_out(long long int i);
const long long int *phototri_strip_polynomial_casadi_sparsity_in(long long int i);
const long long int *phototri_strip_polynomial_casadi_sparsity_out(long long int i);
int phototri_strip_polynomial_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_strip_polynomial_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_strip_polynomial_casadi_n_in(void);
long long int jac_phototri_strip_polynomial_casadi_n_out(void);
const char *jac_phototri_strip_polynomial_casadi_name_in(long long int i);
const char *jac_phototri_strip_polynomial_casadi_name_out(long long int i);
const long long int *jac_phototri_strip_polynomial_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_strip_polynomial_casadi_sparsity_out(long long int i);
int jac_phototri_strip_polynomial_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_STRIP_POLYNOMIAL_H */
