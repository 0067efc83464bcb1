/* generated from derive/collinearity.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_COLLINEARITY_H
#define PHOTOTRI_COLLINEARITY_H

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
 * phototri_collinearity_aok: Image coordinates of a ground point and their partials, alpha-omega-kappa angles.
 *
 * x = x0 - f u/w, y = y0 - f v/w, (u, v, w) = M^T (P_G - P_S). Angles: alpha-omega-kappa
 * (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
 * -sin], [0, 1, 0], [sin, 0, cos]].
 *
 * Inputs (const double *, row-major):
 *   P_G[3]         [m] ground point (X_G, Y_G, Z_G) (per point)
 *   P_S[3]         [m] projection centre (X_S, Y_S, Z_S)
 *   angles[3]      [rad] photo's rotation (alpha, omega, kappa)
 *   interior[3]    [mm] interior orientation (f, x0, y0)
 * Outputs (double *, row-major, all written):
 *   xy[2]          2 values [mm]: image coordinates (x, y)
 *   xy_D_ground[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns X_G, Y_G, Z_G
 *   xy_D_exterior[12] 2x6 Jacobian, row-major: [6*i + j] = d xy[i] / d col j; 2x6: columns X_S, Y_S, Z_S, then the three angles
 *   xy_D_interior[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns f, x0, y0
 * Operations: 36 add/sub, 96 mul, 2 div, 6 sin/cos/atan
 */
void phototri_collinearity_aok(const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior);

/* phototri_collinearity_aok over n points: per-point inputs (P_G) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 32 add/sub, 69 mul, 2 div. */
void phototri_collinearity_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior);

/* phototri_collinearity_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_collinearity_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior);

/* CasADi external entry points (load with casadi.external("phototri_collinearity_aok_casadi", path)):
 * phototri_collinearity_aok_casadi: inputs P_G, P_S, angles, interior, each argument as a
 * column vector of its values (a matrix in row-major order, as under Inputs); outputs xy,
 * the values as column vectors (likewise). jac_phototri_collinearity_aok_casadi: inputs
 * the same arguments, then the nominal outputs out_xy (ignored); outputs jac_xy_P_G (2x3,
 * 6 nonzeros), jac_xy_P_S (2x3, 6 nonzeros), jac_xy_angles (2x3, 6 nonzeros),
 * jac_xy_interior (2x3, 4 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o
 * and every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_collinearity_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_collinearity_aok_casadi_n_in(void);
long long int phototri_collinearity_aok_casadi_n_out(void);
const char *phototri_collinearity_aok_casadi_name_in(long long int i);
const char *phototri_collinearity_aok_casadi_name_out(long long int i);
const long long int *phototri_collinearity_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_collinearity_aok_casadi_sparsity_out(long long int i);
int phototri_collinearity_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_collinearity_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_collinearity_aok_casadi_n_in(void);
long long int jac_phototri_collinearity_aok_casadi_n_out(void);
const char *jac_phototri_collinearity_aok_casadi_name_in(long long int i);
const char *jac_phototri_collinearity_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_collinearity_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_collinearity_aok_casadi_sparsity_out(long long int i);
int jac_phototri_collinearity_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

/**
 * phototri_collinearity_opk: Image coordinates of a ground point and their partials, omega-phi-kappa angles.
 *
 * x = x0 - f u/w, y = y0 - f v/w, (u, v, w) = M^T (P_G - P_S). Angles: omega-phi-kappa
 * (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   P_G[3]         [m] ground point (X_G, Y_G, Z_G) (per point)
 *   P_S[3]         [m] projection centre (X_S, Y_S, Z_S)
 *   angles[3]      [rad] photo's rotation (omega, phi, kappa)
 *   interior[3]    [mm] interior orientation (f, x0, y0)
 * Outputs (double *, row-major, all written):
 *   xy[2]          2 values [mm]: image coordinates (x, y)
 *   xy_D_ground[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns X_G, Y_G, Z_G
 *   xy_D_exterior[12] 2x6 Jacobian, row-major: [6*i + j] = d xy[i] / d col j; 2x6: columns X_S, Y_S, Z_S, then the three angles
 *   xy_D_interior[6] 2x3 Jacobian, row-major: [3*i + j] = d xy[i] / d col j; 2x3: columns f, x0, y0
 * Operations: 36 add/sub, 96 mul, 2 div, 6 sin/cos/atan
 */
void phototri_collinearity_opk(const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior);

/* phototri_collinearity_opk over n points: per-point inputs (P_G) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 32 add/sub, 69 mul, 2 div. */
void phototri_collinearity_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior);

/* phototri_collinearity_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_collinearity_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_G, const double *PHOTOTRI_RESTRICT P_S, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT interior, double *PHOTOTRI_RESTRICT xy, double *PHOTOTRI_RESTRICT xy_D_ground, double *PHOTOTRI_RESTRICT xy_D_exterior, double *PHOTOTRI_RESTRICT xy_D_interior);

/* CasADi external entry points (load with casadi.external("phototri_collinearity_opk_casadi", path)):
 * phototri_collinearity_opk_casadi: inputs P_G, P_S, angles, interior, each argument as a
 * column vector of its values (a matrix in row-major order, as under Inputs); outputs xy,
 * the values as column vectors (likewise). jac_phototri_collinearity_opk_casadi: inputs
 * the same arguments, then the nominal outputs out_xy (ignored); outputs jac_xy_P_G (2x3,
 * 6 nonzeros), jac_xy_P_S (2x3, 6 nonzeros), jac_xy_angles (2x3, 6 nonzeros),
 * jac_xy_interior (2x3, 4 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o
 * and every argument, each stored as its structural nonzeros in CasADi's compressed-column
 * order (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL
 * arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_collinearity_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_collinearity_opk_casadi_n_in(void);
long long int phototri_collinearity_opk_casadi_n_out(void);
const char *phototri_collinearity_opk_casadi_name_in(long long int i);
const char *phototri_collinearity_opk_casadi_name_out(long long int i);
const long long int *phototri_collinearity_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_collinearity_opk_casadi_sparsity_out(long long int i);
int phototri_collinearity_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_collinearity_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_collinearity_opk_casadi_n_in(void);
long long int jac_phototri_collinearity_opk_casadi_n_out(void);
const char *jac_phototri_collinearity_opk_casadi_name_in(long long int i);
const char *jac_phototri_collinearity_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_collinearity_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_collinearity_opk_casadi_sparsity_out(long long int i);
int jac_phototri_collinearity_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_COLLINEARITY_H */
