/* generated from derive/absolute_orientation.py by templates/c/family.h.jinja; do not edit; run `make generate`. */
#ifndef PHOTOTRI_ABSOLUTE_ORIENTATION_H
#define PHOTOTRI_ABSOLUTE_ORIENTATION_H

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
 * phototri_absolute_orientation_aok: Model coordinates of a ground point and B_i (eqs 19-20), alpha-omega-kappa angles.
 *
 * T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
 * 20, with dT/d(angle_k) = T x (M0^T e_k), e_k the angle's axis. Angles: alpha-omega-kappa
 * (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
 * -sin], [0, 1, 0], [sin, 0, cos]]. Ground frame right-handed, metres.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (alpha, omega, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   P_G[3]         [m] ground coordinates (X_G, Y_G, Z_G) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   B[30]          3x10 Jacobian, row-major: [10*i + j] = d T[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
 * Operations: 17 add/sub, 44 mul, 6 sin/cos/atan
 */
void phototri_absolute_orientation_aok(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* phototri_absolute_orientation_aok over n points: per-point inputs (P_G) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 13 add/sub, 22 mul. */
void phototri_absolute_orientation_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* phototri_absolute_orientation_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_absolute_orientation_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* CasADi external entry points (load with casadi.external("phototri_absolute_orientation_aok_casadi", path)):
 * phototri_absolute_orientation_aok_casadi: inputs P_H, angles, t, P_G, each argument as a
 * column vector of its values (a matrix in row-major order, as under Inputs); outputs T,
 * the values as column vectors (likewise). jac_phototri_absolute_orientation_aok_casadi:
 * inputs the same arguments, then the nominal outputs out_T (ignored); outputs jac_T_P_H
 * (3x3, 9 nonzeros), jac_T_angles (3x3, 8 nonzeros), jac_T_t (3x1, 3 nonzeros), jac_T_P_G
 * (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_absolute_orientation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_absolute_orientation_aok_casadi_n_in(void);
long long int phototri_absolute_orientation_aok_casadi_n_out(void);
const char *phototri_absolute_orientation_aok_casadi_name_in(long long int i);
const char *phototri_absolute_orientation_aok_casadi_name_out(long long int i);
const long long int *phototri_absolute_orientation_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_absolute_orientation_aok_casadi_sparsity_out(long long int i);
int phototri_absolute_orientation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_absolute_orientation_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_absolute_orientation_aok_casadi_n_in(void);
long long int jac_phototri_absolute_orientation_aok_casadi_n_out(void);
const char *jac_phototri_absolute_orientation_aok_casadi_name_in(long long int i);
const char *jac_phototri_absolute_orientation_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_absolute_orientation_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_absolute_orientation_aok_casadi_sparsity_out(long long int i);
int jac_phototri_absolute_orientation_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

/**
 * phototri_ground_from_model_aok: Ground coordinates of a model point (eq 19 solved for P_G), alpha-omega-kappa angles.
 *
 * P_G = P_H + M0 T / t, the inverse of absolute_orientation_aok. Angles: alpha-omega-kappa
 * (the paper's system): M = R_y(alpha) R_x(omega) R_z(kappa), R_y(alpha) = [[cos, 0,
 * -sin], [0, 1, 0], [sin, 0, cos]].
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (alpha, omega, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   T[3]           [model units] model coordinates (X, Y, Z) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   P_G[3]         3 values [m]: ground coordinates (X_G, Y_G, Z_G)
 *   P_G_D_T[9]     3x3 Jacobian, row-major: [3*i + j] = d P_G[i] / d col j; 3x3: dP_G/d(X, Y, Z)
 * Operations: 13 add/sub, 34 mul, 1 div, 6 sin/cos/atan
 */
void phototri_ground_from_model_aok(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* phototri_ground_from_model_aok over n points: per-point inputs (T) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 9 add/sub, 21 mul. */
void phototri_ground_from_model_aok_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* phototri_ground_from_model_aok_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_ground_from_model_aok_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* CasADi external entry points (load with casadi.external("phototri_ground_from_model_aok_casadi", path)):
 * phototri_ground_from_model_aok_casadi: inputs P_H, angles, t, T, each argument as a
 * column vector of its values (a matrix in row-major order, as under Inputs); outputs P_G,
 * the values as column vectors (likewise). jac_phototri_ground_from_model_aok_casadi:
 * inputs the same arguments, then the nominal outputs out_P_G (ignored); outputs
 * jac_P_G_P_H (3x3, 3 nonzeros), jac_P_G_angles (3x3, 8 nonzeros), jac_P_G_t (3x1, 3
 * nonzeros), jac_P_G_T (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value
 * output o and every argument, each stored as its structural nonzeros in CasADi's
 * compressed-column order (column by column, rows ascending; the pattern is given by
 * _sparsity_out). A NULL arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays
 * (iw, w unused).
 */
int phototri_ground_from_model_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_ground_from_model_aok_casadi_n_in(void);
long long int phototri_ground_from_model_aok_casadi_n_out(void);
const char *phototri_ground_from_model_aok_casadi_name_in(long long int i);
const char *phototri_ground_from_model_aok_casadi_name_out(long long int i);
const long long int *phototri_ground_from_model_aok_casadi_sparsity_in(long long int i);
const long long int *phototri_ground_from_model_aok_casadi_sparsity_out(long long int i);
int phototri_ground_from_model_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_ground_from_model_aok_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_ground_from_model_aok_casadi_n_in(void);
long long int jac_phototri_ground_from_model_aok_casadi_n_out(void);
const char *jac_phototri_ground_from_model_aok_casadi_name_in(long long int i);
const char *jac_phototri_ground_from_model_aok_casadi_name_out(long long int i);
const long long int *jac_phototri_ground_from_model_aok_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_ground_from_model_aok_casadi_sparsity_out(long long int i);
int jac_phototri_ground_from_model_aok_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

/**
 * phototri_absolute_orientation_opk: Model coordinates of a ground point and B_i (eqs 19-20), omega-phi-kappa angles.
 *
 * T = t * M0^T (P_G - P_H), eq 19; B_i = dT/d(X_H, Y_H, Z_H, angles, t, X_G, Y_G, Z_G), eq
 * 20, with dT/d(angle_k) = T x (M0^T e_k), e_k the angle's axis. Angles: omega-phi-kappa
 * (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed. Ground frame
 * right-handed, metres.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (omega, phi, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   P_G[3]         [m] ground coordinates (X_G, Y_G, Z_G) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   T[3]           3 values [model units]: model coordinates (X, Y, Z)
 *   B[30]          3x10 Jacobian, row-major: [10*i + j] = d T[i] / d col j; 3x10: B_i of eq 20, columns X_H, Y_H, Z_H, the three angles, t, X_G, Y_G, Z_G
 * Operations: 17 add/sub, 44 mul, 6 sin/cos/atan
 */
void phototri_absolute_orientation_opk(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* phototri_absolute_orientation_opk over n points: per-point inputs (P_G) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 13 add/sub, 22 mul. */
void phototri_absolute_orientation_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* phototri_absolute_orientation_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_absolute_orientation_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT B);

/* CasADi external entry points (load with casadi.external("phototri_absolute_orientation_opk_casadi", path)):
 * phototri_absolute_orientation_opk_casadi: inputs P_H, angles, t, P_G, each argument as a
 * column vector of its values (a matrix in row-major order, as under Inputs); outputs T,
 * the values as column vectors (likewise). jac_phototri_absolute_orientation_opk_casadi:
 * inputs the same arguments, then the nominal outputs out_T (ignored); outputs jac_T_P_H
 * (3x3, 9 nonzeros), jac_T_angles (3x3, 8 nonzeros), jac_T_t (3x1, 3 nonzeros), jac_T_P_G
 * (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value output o and every
 * argument, each stored as its structural nonzeros in CasADi's compressed-column order
 * (column by column, rows ascending; the pattern is given by _sparsity_out). A NULL arg[k]
 * reads as zeros, a NULL res[k] is skipped; no work arrays (iw, w unused).
 */
int phototri_absolute_orientation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_absolute_orientation_opk_casadi_n_in(void);
long long int phototri_absolute_orientation_opk_casadi_n_out(void);
const char *phototri_absolute_orientation_opk_casadi_name_in(long long int i);
const char *phototri_absolute_orientation_opk_casadi_name_out(long long int i);
const long long int *phototri_absolute_orientation_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_absolute_orientation_opk_casadi_sparsity_out(long long int i);
int phototri_absolute_orientation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_absolute_orientation_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_absolute_orientation_opk_casadi_n_in(void);
long long int jac_phototri_absolute_orientation_opk_casadi_n_out(void);
const char *jac_phototri_absolute_orientation_opk_casadi_name_in(long long int i);
const char *jac_phototri_absolute_orientation_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_absolute_orientation_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_absolute_orientation_opk_casadi_sparsity_out(long long int i);
int jac_phototri_absolute_orientation_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

/**
 * phototri_ground_from_model_opk: Ground coordinates of a model point (eq 19 solved for P_G), omega-phi-kappa angles.
 *
 * P_G = P_H + M0 T / t, the inverse of absolute_orientation_opk. Angles: omega-phi-kappa
 * (Western practice): M = R_x(omega) R_y(phi) R_z(kappa), all right-handed.
 *
 * Inputs (const double *, row-major):
 *   P_H[3]         [m] ground coordinates (X_H, Y_H, Z_H) of the model origin
 *   angles[3]      [rad] model rotation (omega, phi, kappa): ground = M0 @ model
 *   t[1]           [model units per m] scale of the model
 *   T[3]           [model units] model coordinates (X, Y, Z) of the point (per point)
 * Outputs (double *, row-major, all written):
 *   P_G[3]         3 values [m]: ground coordinates (X_G, Y_G, Z_G)
 *   P_G_D_T[9]     3x3 Jacobian, row-major: [3*i + j] = d P_G[i] / d col j; 3x3: dP_G/d(X, Y, Z)
 * Operations: 13 add/sub, 34 mul, 1 div, 6 sin/cos/atan
 */
void phototri_ground_from_model_opk(const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* phototri_ground_from_model_opk over n points: per-point inputs (T) and all outputs are
 * arrays of n consecutive records of the sizes above (point-major); the other inputs are
 * shared by all n points and their work is done once. Operations per point: 9 add/sub, 21 mul. */
void phototri_ground_from_model_opk_batch(size_t n, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* phototri_ground_from_model_opk_batch over n_seg segments (a block's models, say) in one call: segment s
 * has counts[s] points; the per-point inputs and all outputs hold the segments' records
 * one segment after another, the shared inputs one record per segment. The same results,
 * bit for bit, as a _batch call per segment. */
void phototri_ground_from_model_opk_segments(size_t n_seg, const size_t *PHOTOTRI_RESTRICT counts, const double *PHOTOTRI_RESTRICT P_H, const double *PHOTOTRI_RESTRICT angles, const double *PHOTOTRI_RESTRICT t, const double *PHOTOTRI_RESTRICT T, double *PHOTOTRI_RESTRICT P_G, double *PHOTOTRI_RESTRICT P_G_D_T);

/* CasADi external entry points (load with casadi.external("phototri_ground_from_model_opk_casadi", path)):
 * phototri_ground_from_model_opk_casadi: inputs P_H, angles, t, T, each argument as a
 * column vector of its values (a matrix in row-major order, as under Inputs); outputs P_G,
 * the values as column vectors (likewise). jac_phototri_ground_from_model_opk_casadi:
 * inputs the same arguments, then the nominal outputs out_P_G (ignored); outputs
 * jac_P_G_P_H (3x3, 3 nonzeros), jac_P_G_angles (3x3, 8 nonzeros), jac_P_G_t (3x1, 3
 * nonzeros), jac_P_G_T (3x3, 9 nonzeros): jac_<o>_<arg> = d o / d arg for every value
 * output o and every argument, each stored as its structural nonzeros in CasADi's
 * compressed-column order (column by column, rows ascending; the pattern is given by
 * _sparsity_out). A NULL arg[k] reads as zeros, a NULL res[k] is skipped; no work arrays
 * (iw, w unused).
 */
int phototri_ground_from_model_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int phototri_ground_from_model_opk_casadi_n_in(void);
long long int phototri_ground_from_model_opk_casadi_n_out(void);
const char *phototri_ground_from_model_opk_casadi_name_in(long long int i);
const char *phototri_ground_from_model_opk_casadi_name_out(long long int i);
const long long int *phototri_ground_from_model_opk_casadi_sparsity_in(long long int i);
const long long int *phototri_ground_from_model_opk_casadi_sparsity_out(long long int i);
int phototri_ground_from_model_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);
int jac_phototri_ground_from_model_opk_casadi(const double **arg, double **res, long long int *iw, double *w, int mem);
long long int jac_phototri_ground_from_model_opk_casadi_n_in(void);
long long int jac_phototri_ground_from_model_opk_casadi_n_out(void);
const char *jac_phototri_ground_from_model_opk_casadi_name_in(long long int i);
const char *jac_phototri_ground_from_model_opk_casadi_name_out(long long int i);
const long long int *jac_phototri_ground_from_model_opk_casadi_sparsity_in(long long int i);
const long long int *jac_phototri_ground_from_model_opk_casadi_sparsity_out(long long int i);
int jac_phototri_ground_from_model_opk_casadi_work(long long int *sz_arg, long long int *sz_res, long long int *sz_iw, long long int *sz_w);

#ifdef __cplusplus
} /* extern "C" */
#endif

#endif /* PHOTOTRI_ABSOLUTE_ORIENTATION_H */
